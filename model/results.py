"""A run's output in the project's column schema (``schema.COLUMNS``)."""

import copy

import numpy as np

from . import bench
from .bench import OBS, S
from .coupling import circulating_area, fluid_kinetic_energy
from .relay import TRIP_LEVEL
from .schema import COLUMN_NAMES, CSV_FLOAT_FORMAT, RPM


def _columns(rows, params):
    """Schema columns from raw rows ``[time, state..., observed...]``."""
    state = rows[:, 1 : 1 + bench.N_STATE]
    obs = rows[:, 1 + bench.N_STATE :]
    c2, wm, wa, w1, w2, wf, fill = (
        state[:, i]
        for i in (
            S.fluid_velocity,
            S.motor_speed,
            S.armature_speed,
            S.pump_speed,
            S.turbine_speed,
            S.flywheel_speed,
            S.fill,
        )
    )
    ja, jf = params.J_armature, params.J_flywheel
    shafts = params.J_motor * wm**2 + ja * wa**2 + (params.J1 - ja) * w1**2 + (params.J2 - jf) * w2**2 + jf * wf**2
    kinetic = 0.5 * shafts + fluid_kinetic_energy(c2, params.rho, circulating_area(params.A2, fill), params.Phi)
    spring = 0.5 * (
        params.drive_stiffness * state[:, S.drive_twist] ** 2 + params.driven_stiffness * state[:, S.driven_twist] ** 2
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        slip = np.where(np.abs(w1) > 1e-9, 1.0 - w2 / w1, np.nan)
    return {
        "time_s": rows[:, 0],
        "motor_speed_rpm": wm * RPM,
        "pump_speed_rpm": w1 * RPM,
        "turbine_speed_rpm": w2 * RPM,
        "fluid_velocity_m_s": c2,
        "motor_torque_Nm": obs[:, OBS.motor_torque],
        "pump_torque_Nm": obs[:, OBS.pump_torque],
        "turbine_torque_Nm": obs[:, OBS.turbine_torque],
        "brake_torque_Nm": obs[:, OBS.brake_torque],
        "oil_temperature_C": state[:, S.oil_temperature],
        "energy_motor_J": state[:, S.energy_motor],
        "energy_brake_J": state[:, S.energy_brake],
        "energy_hydraulic_loss_J": state[:, S.energy_hydraulic_loss],
        "energy_clutch_loss_J": state[:, S.energy_clutch_loss],
        "energy_kinetic_J": kinetic,
        "fluid_torque_Nm": obs[:, OBS.fluid_torque],
        "slip": slip,
        "fill": fill,
        "hydraulic_loss_W": obs[:, OBS.loss_power],
        "motor_current_A": obs[:, OBS.motor_current],
        "relay_thermal_state": state[:, S.relay_heat] / TRIP_LEVEL,
        "flywheel_speed_rpm": wf * RPM,
        "energy_friction_loss_J": state[:, S.energy_friction_loss],
        "energy_damping_loss_J": state[:, S.energy_damping_loss],
        "energy_spring_J": spring,
    }


class Result:
    """Rows of a run with their parameters, bench events and warnings.

    ``result["turbine_speed_rpm"]`` is a column as a NumPy array, in the unit of
    ``schema.COLUMNS``; ``len(result)`` is the number of rows; ``to_frame()``
    gives a pandas DataFrame in schema order.

    Parameters
    ----------
    rows : numpy.ndarray
        Raw rows ``[time, state..., observed...]`` as the simulator records them.
    params : BenchParameters
        The parameters of the run.
    scenario : str, default ""
        The scenario's name.
    events : sequence of dict, default ()
        Each event's ``time_s`` [s], ``action``, ``label``, ``source``
        (``scenario``, ``user`` or ``bench``) and ``modes`` after it.
    warnings : sequence of str, default ()
        Over-fill, plug and relay warnings.

    Attributes
    ----------
    columns : dict of numpy.ndarray
        Every schema column by name.
    parameters : dict
        ``{name: value}`` of the run's parameters.
    scenario : str
        The scenario's name.
    events : list of dict
        What happened, in time order.
    warnings : list of str
        Warnings of the run.
    """

    def __init__(self, rows, params, scenario="", events=(), warnings=()):
        self.columns = _columns(np.asarray(rows, dtype=float).reshape(-1, 1 + bench.N_STATE + bench.N_OBS), params)
        self.parameters = params.as_dict()
        self.scenario = scenario
        self.events = list(events)
        self.warnings = list(warnings)

    def __getitem__(self, name):
        return self.columns[name]

    def __len__(self):
        return len(self.columns["time_s"])

    def until(self, time):
        """The rows and events up to a time.

        Parameters
        ----------
        time : float
            Simulated time [s], included.

        Returns
        -------
        Result
            The head of this run.
        """
        head = copy.copy(self)
        count = int(np.searchsorted(self.columns["time_s"], time + 1e-9, side="right"))
        head.columns = {name: values[:count] for name, values in self.columns.items()}
        head.events = [event for event in self.events if event["time_s"] <= time + 1e-9]
        return head

    def row(self, index):
        """One row.

        Parameters
        ----------
        index : int
            Row number, from 0 (negative counts from the end).

        Returns
        -------
        dict of float
            ``{column: value}`` in the schema's units.
        """
        return {name: float(values[index]) for name, values in self.columns.items()}

    def to_frame(self):
        """The run as a table.

        Returns
        -------
        pandas.DataFrame
            The schema's columns, in order, in their units.
        """
        import pandas as pd

        return pd.DataFrame({name: self.columns[name] for name in COLUMN_NAMES})

    def to_csv(self, path_or_buffer):
        """Write the run as CSV in the project's schema (``.`` decimals, comma separated).

        Parameters
        ----------
        path_or_buffer : str, pathlib.Path or file
            Where to write, as for ``pandas.DataFrame.to_csv``.
        """
        self.to_frame().to_csv(path_or_buffer, index=False, float_format=CSV_FLOAT_FORMAT)

    def energy_residual(self):
        """The energy balance's residual at every row.

        Meaningful for a Result that starts at t = 0 (``Simulator.result()``).

        Returns
        -------
        numpy.ndarray
            Motor work less the brake's, hydraulic, clutch, friction and damping losses and the kinetic and
            spring energy gained [J]; zero up to the integration error.
        """
        c = self.columns
        return (
            c["energy_motor_J"]
            - c["energy_brake_J"]
            - c["energy_hydraulic_loss_J"]
            - c["energy_clutch_loss_J"]
            - c["energy_friction_loss_J"]
            - c["energy_damping_loss_J"]
            - (c["energy_kinetic_J"] - c["energy_kinetic_J"][0])
            - (c["energy_spring_J"] - c["energy_spring_J"][0])
        )
