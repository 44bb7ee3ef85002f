"""The one column schema of a run: simulator output, CSV downloads and uploads."""

import math

RPM = 30.0 / math.pi
"""Revolutions per minute in one radian per second: the schema's speeds are in rpm, the physics' in rad/s."""

COLUMNS = (
    ("time_s", "s", "Time since the start of the run"),
    ("motor_speed_rpm", "rpm", "Motor speed (tachometer 1)"),
    ("pump_speed_rpm", "rpm", "Pump speed"),
    ("turbine_speed_rpm", "rpm", "Turbine speed (tachometer 10)"),
    ("fluid_velocity_m_s", "m/s", "Meridian fluid velocity c2 at the turbine inlet"),
    ("motor_torque_Nm", "N m", "Motor air-gap torque"),
    ("pump_torque_Nm", "N m", "Pump shaft torque M_P (torque meter 4)"),
    ("turbine_torque_Nm", "N m", "Turbine shaft torque M_T between turbine and flywheel (torque meter 7)"),
    ("brake_torque_Nm", "N m", "Brake torque opposing the turbine side, reaction when held"),
    ("oil_temperature_C", "degC", "Oil and casing temperature"),
    ("energy_motor_J", "J", "Work done by the motor since t = 0"),
    ("energy_brake_J", "J", "Energy dissipated in the brake"),
    ("energy_hydraulic_loss_J", "J", "Energy lost in the fluid (Eq. 9) and with drained oil"),
    ("energy_clutch_loss_J", "J", "Energy dissipated by clutch slip"),
    ("energy_kinetic_J", "J", "Kinetic energy of the shafts and the circulating oil"),
    ("fluid_torque_Nm", "N m", "Torque carried by the fluid from pump to turbine"),
    ("slip", "-", "Coupling slip 1 - w2/w1 (empty while the pump is at rest)"),
    ("fill", "-", "Oil fill as a fraction of the working space"),
    ("hydraulic_loss_W", "W", "Hydraulic loss power, Eq. (9)"),
    ("motor_current_A", "A", "Motor stator line current (empty for the constant-torque motor)"),
    ("relay_thermal_state", "-", "Overload relay's thermal state, 1 at its trip"),
    ("flywheel_speed_rpm", "rpm", "Flywheel speed, beyond torque meter 7 (the turbine's on rigid shafts)"),
    ("energy_friction_loss_J", "J", "Energy lost in the bearings and to windage"),
    ("energy_damping_loss_J", "J", "Energy lost in the compliant shafts' damping"),
    ("energy_spring_J", "J", "Energy stored in the compliant shafts' twist"),
)

COLUMN_NAMES = tuple(name for name, _, _ in COLUMNS)
REQUIRED_COLUMNS = COLUMN_NAMES[:15]
"""The columns every run yields and every CSV of the project carries first."""
UNITS = {name: unit for name, unit, _ in COLUMNS}
CSV_FLOAT_FORMAT = "%.9g"
"""How the project's CSV files write numbers: nine significant digits."""
