"""The bench's state layout and right-hand side, compiled.

The physics stays in the small pure functions of ``coupling``, ``motor``,
``relay`` and ``thermal``; this module compiles them (``compiled.jit``) and
assembles the whole bench of Fig. 4 in [1] around them, so the integrators
run at machine speed while the same functions remain callable from Python.

Layout: the state vector (``STATE``; its ``clock`` is the time [s], a state so that the torque
ripples' phase is in it and the right-hand side stays autonomous), the packed parameter array
(``PACKED_PARAMETERS``), the discrete modes (``MODES``), the observed torques
(``OBSERVED``) and the switching functions (``EVENTS``).  Each is indexed by
name through its ``layout`` (``y[S.fill]``, ``p[P.Phi]``), so an index always
follows its name.  The friction elements (clutch, brake) are hybrid: stuck,
or slipping in a stored direction, switched by events.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import collections

import numpy as np

from . import characteristic, coupling, drivetrain, motor, relay, thermal
from .compiled import jit
from .parameters import FRICTION_PARAMETERS

_circulating_area = jit(coupling.circulating_area)
_inner_radius_sq = jit(coupling.inner_radius_sq)
_fluid_acceleration = jit(coupling.fluid_acceleration)
_fluid_torque = jit(coupling.fluid_torque)
_loss_power = jit(coupling.loss_power)
_induction_circuit = jit(motor.induction_circuit)
_constant_torque = jit(motor.constant_torque)
_relay_heating_rate = jit(relay.heating_rate)
_oil_temperature_rate = jit(thermal.oil_temperature_rate)
_drain_rate = jit(thermal.drain_rate)
_table_loss_coefficient = jit(characteristic.table_loss_coefficient)
_friction_torque = jit(drivetrain.friction_torque)
_shaft_torque = jit(drivetrain.shaft_torque)


def layout(names):
    """Each name's position in ``names``, as attributes: ``layout(("a", "b")).b == 1``.

    Parameters
    ----------
    names : sequence of str
        Names, each a valid identifier.

    Returns
    -------
    tuple
        A named tuple of the positions 0, 1, ...
    """
    return collections.namedtuple("Layout", names)(*range(len(names)))


STATE = (
    "fluid_velocity",
    "motor_speed",
    "pump_speed",
    "turbine_speed",
    "oil_temperature",
    "fill",
    "energy_motor",
    "energy_brake",
    "energy_hydraulic_loss",
    "energy_clutch_loss",
    "relay_heat",
    "clock",
    "armature_speed",
    "flywheel_speed",
    "drive_twist",
    "driven_twist",
    "energy_friction_loss",
    "energy_damping_loss",
)
S = layout(STATE)
N_STATE = len(STATE)

PACKED_PARAMETERS = (
    "rho",
    "r1",
    "r2",
    "A2",
    "Phi",
    "L",
    "J1",
    "J2",
    "J_flywheel",
    "J_motor",
    "J_armature",
    "motor_model",
    "motor_torque",
    "motor_voltage",
    "motor_frequency",
    "motor_pole_pairs",
    "Rs",
    "Rr",
    "Ls",
    "Lr",
    "Lm",
    "clutch_capacity",
    "brake_torque",
    "brake_lock_torque",
    "motor_ripple",
    "motor_ripple_frequency",
    "load_ripple",
    "load_ripple_frequency",
    "shafts",
    "drive_stiffness",
    "drive_damping",
    "driven_stiffness",
    "driven_damping",
    *FRICTION_PARAMETERS,
    "heat_capacity",
    "cooling_conductance",
    "ambient_temperature",
    "plug_temperature",
    "drain_time",
    "relay_time_constant",
    "relay_current",
    "coupling",
    "characteristic",
    "table_service_fill",
    "table_fill_exponent",
    "table_points",
)
P = layout(PACKED_PARAMETERS)
TABLE_SLIPS = len(PACKED_PARAMETERS)
"""Where the packed characteristic table starts: ``MAX_POINTS`` slips, then as many capacity factors."""
TABLE_FACTORS = TABLE_SLIPS + characteristic.MAX_POINTS
N_PACKED = TABLE_FACTORS + characteristic.MAX_POINTS
CHARACTERISTIC_TABLE = 1.0
"""``characteristic`` packed: 1 for a capacity-factor table, 0 for the paper's loop."""
COUPLING_RIGID = 1.0
"""``coupling`` packed: 1 for a rigid shaft in place of the fluid coupling, 0 for the fluid."""
SHAFTS_COMPLIANT = 1.0
"""``shafts`` packed: 1 for compliant shafts either side of the coupling, 0 for rigid ones."""
RELAY_OFF = 0.0
"""``relay_time_constant`` packed, from ``relay_class`` (``relay.time_constant``) [s]: 0 when the relay is off."""
MOTOR_CONSTANT = 1.0

MODES = (
    "motor_on",
    "clutch_engaged",
    "clutch_slip",
    "brake_locked",
    "brake_slip",
    "plug_melted",
    "drained",
    "relay_tripped",
)
M = layout(MODES)

OBSERVED = (
    "motor_torque",
    "pump_torque",
    "fluid_torque",
    "brake_torque",
    "turbine_torque",
    "loss_power",
    "motor_current",
    "clutch_torque",
)
OBS = layout(OBSERVED)
N_OBS = len(OBSERVED)

EVENTS = ("clutch", "brake", "plug", "drain", "relay")
EV = layout(EVENTS)
N_EVENTS = len(EVENTS)

EMPTY_FILL = 1e-4
"""Below this fill a draining coupling is taken as empty."""
_RELAY_TRIP = relay.TRIP_LEVEL


@jit
def motor_drive(speed, p, m):
    """Motor air-gap torque and stator current: zero when switched off.

    Parameters
    ----------
    speed : float
        Motor speed [rad/s].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``MODES``).

    Returns
    -------
    torque : float
        Air-gap torque [N m].
    current : float
        Stator line current [A]; NaN for the constant-torque motor, which has no circuit.
    """
    if m[M.motor_on] == 0:
        return 0.0, 0.0
    if p[P.motor_model] == MOTOR_CONSTANT:
        return _constant_torque(speed, p[P.motor_torque], p[P.motor_frequency], p[P.motor_pole_pairs]), np.nan
    return _induction_circuit(
        speed,
        p[P.motor_voltage],
        p[P.motor_frequency],
        p[P.motor_pole_pairs],
        p[P.Rs],
        p[P.Rr],
        p[P.Ls],
        p[P.Lr],
        p[P.Lm],
    )


@jit
def relay_on(p):
    """Whether the overload relay watches the current (on, and a motor with a circuit).

    Parameters
    ----------
    p : numpy.ndarray
        The packed parameters.

    Returns
    -------
    bool
        True unless ``relay_class`` is off or the motor is the constant-torque one.
    """
    return p[P.relay_time_constant] != RELAY_OFF and p[P.motor_model] != MOTOR_CONSTANT


@jit
def loss_coefficient(w1, w2, r1e_sq, area, fill, p):
    """Loss coefficient of Eq. (16): ``L``, or the packed table's (``characteristic``).

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    r1e_sq : float
        Squared inner turning radius at ``fill`` [m^2].
    area : float
        Circulating section at ``fill`` [m^2].
    fill : float
        Oil fill [-].
    p : numpy.ndarray
        The packed parameters.

    Returns
    -------
    float
        Loss coefficient [-].
    """
    if p[P.characteristic] != CHARACTERISTIC_TABLE:
        return p[P.L]
    n = int(p[P.table_points])
    return _table_loss_coefficient(
        w1,
        w2,
        r1e_sq,
        p[P.r2],
        area,
        fill,
        p[TABLE_SLIPS : TABLE_SLIPS + n],
        p[TABLE_FACTORS : TABLE_FACTORS + n],
        p[P.table_service_fill],
        p[P.table_fill_exponent],
        p[P.L],
    )


@jit
def ripple(amplitude, frequency, time):
    """The factor ``1 + a sin(2 pi f t)`` of a torque with a ripple of relative ``amplitude`` [-] at
    ``frequency`` [Hz], at ``time`` [s]."""
    return 1.0 + amplitude * np.sin(2.0 * np.pi * frequency * time)


@jit
def brake_capacity(p, m):
    """Friction torque the brake can exert in its present mode.

    Parameters
    ----------
    p : numpy.ndarray
        The packed parameters.
    m : numpy.ndarray
        The discrete modes.

    Returns
    -------
    float
        ``brake_lock_torque`` when locked, else ``brake_torque`` [N m].
    """
    return p[P.brake_lock_torque] if m[M.brake_locked] else p[P.brake_torque]


@jit
def slipping_brake(y, p, m):
    """The torque [N m] of the slipping brake: its capacity with the load's ripple.  A held brake's
    reaction has none: it is whatever holds the turbine."""
    return brake_capacity(p, m) * ripple(p[P.load_ripple], p[P.load_ripple_frequency], y[S.clock])


@jit
def compliant(p):
    """Whether the shafts either side of the coupling are compliant (``shafts``)."""
    return p[P.shafts] == SHAFTS_COMPLIANT


BODIES = 5
"""The bodies of the line, in order: motor rotor, clutch armature, pump side, turbine wheel, flywheel (with the
brake disc).  On rigid shafts the armature turns with the pump and the flywheel with the turbine wheel."""


@jit
def evaluate(y, p, m, dydt, obs):
    """Fill ``dydt`` with the state derivatives and ``obs`` with the torques.

    The line is a chain of ``BODIES`` joined by links: the clutch, the drive shaft, the coupling, the driven
    shaft, and the brake to the frame.  The pump and the turbine follow Eqs. (14)-(15) of [1], the fluid
    Eq. (16).  A link is rigid (a stuck clutch, a rigid shaft or coupling) or carries a known torque: a
    slipping element its capacity in its stored direction, the fluid its torque, a compliant shaft its
    spring and damper (``drivetrain``).  Rigidly joined bodies move as one, the torque in a rigid link
    being its reaction; a held brake holds its group still.  Each of motor, pump and turbine loses its
    bearings' friction.  The motor's torque and the slipping brake's carry their ripples.

    Torque meter 4 sits between the clutch and the pump, meter 7 between the turbine wheel and the
    flywheel.  A compliant shaft's meter reads its twist.  On rigid shafts meter 4 reads the clutch's torque,
    the armature counted with the pump as in [1]; meter 7 reads the fluid's torque less the wheel's inertia
    torque and friction.

    Parameters
    ----------
    y : numpy.ndarray
        The state (``STATE``, indexed by ``S``), each in its unit: speeds [rad/s], ``c2`` [m/s],
        temperature [degC], fill [-], energies [J], clock [s], twists [rad].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``MODES``, indexed by ``M``): 0 or 1, a slip its direction -1, 0 or 1.
    dydt : numpy.ndarray
        Receives the time derivatives of ``y``, each in its unit per second.
    obs : numpy.ndarray
        Receives the observed quantities (``OBSERVED``, indexed by ``OBS``): torques [N m],
        loss power [W], motor current [A].
    """
    c2, fill = y[S.fluid_velocity], y[S.fill]
    springs = compliant(p)
    speed = np.empty(BODIES)
    speed[0], speed[2], speed[3] = y[S.motor_speed], y[S.pump_speed], y[S.turbine_speed]
    speed[1] = y[S.armature_speed] if springs else speed[2]
    speed[4] = y[S.flywheel_speed] if springs else speed[3]
    rho, r2 = p[P.rho], p[P.r2]
    area = _circulating_area(p[P.A2], fill)
    r1e_sq = _inner_radius_sq(p[P.r1], r2, fill)
    drive, current = motor_drive(speed[0], p, m)
    drive *= ripple(p[P.motor_ripple], p[P.motor_ripple_frequency], y[S.clock])
    fluid_link = p[P.coupling] != COUPLING_RIGID
    fluid = loss = loss_coefficient_now = 0.0
    if fluid_link:
        fluid = _fluid_torque(c2, speed[2], speed[3], rho, area, r1e_sq, r2)
        loss_coefficient_now = loss_coefficient(speed[2], speed[3], r1e_sq, area, fill, p)
        loss = _loss_power(c2, speed[2], speed[3], rho, area, r1e_sq, r2, loss_coefficient_now)

    inertia = np.empty(BODIES)
    inertia[0], inertia[1], inertia[2] = p[P.J_motor], p[P.J_armature], p[P.J1] - p[P.J_armature]
    inertia[3], inertia[4] = p[P.J2] - p[P.J_flywheel], p[P.J_flywheel]
    friction = np.zeros(BODIES)
    friction[0] = _friction_torque(speed[0], p[P.motor_friction], p[P.motor_viscous])
    friction[2] = _friction_torque(speed[2], p[P.pump_friction], p[P.pump_viscous])
    friction[3] = _friction_torque(speed[3], p[P.turbine_friction], p[P.turbine_viscous])
    net = -friction
    net[0] += drive

    # The links between bodies i and i + 1: rigid, or carrying ``link[i]`` from i to i + 1.
    rigid = np.zeros(BODIES - 1, dtype=np.bool_)
    link = np.zeros(BODIES - 1)
    if m[M.clutch_engaged] == 0:
        link[0] = 0.0
    elif m[M.clutch_slip] != 0:
        link[0] = m[M.clutch_slip] * p[P.clutch_capacity]
    else:
        rigid[0] = True
    if springs:
        link[1] = _shaft_torque(y[S.drive_twist], speed[1] - speed[2], p[P.drive_stiffness], p[P.drive_damping])
        link[3] = _shaft_torque(y[S.driven_twist], speed[3] - speed[4], p[P.driven_stiffness], p[P.driven_damping])
    else:
        rigid[1] = rigid[3] = True
    if fluid_link:
        link[2] = fluid
    else:
        rigid[2] = True
    for i in range(BODIES - 1):
        if not rigid[i]:
            net[i] -= link[i]
            net[i + 1] += link[i]
    held = m[M.brake_slip] == 0
    brake = 0.0
    if not held:
        brake = m[M.brake_slip] * slipping_brake(y, p, m)
        net[BODIES - 1] -= brake

    acceleration = np.empty(BODIES)
    first = 0
    for last in range(BODIES):
        if last < BODIES - 1 and rigid[last]:
            continue
        if last == BODIES - 1 and held:
            group = 0.0
            brake = net[first : last + 1].sum()
        else:
            group = net[first : last + 1].sum() / inertia[first : last + 1].sum()
        passed = 0.0
        for i in range(first, last + 1):
            acceleration[i] = group
            if i < last:
                passed += net[i] - inertia[i] * group
                link[i] = passed
        first = last + 1

    if m[M.plug_melted] == 1 and m[M.drained] == 0 and fluid_link:
        dfill = _drain_rate(fill, p[P.drain_time])
    else:
        dfill = 0.0
    dydt[S.fluid_velocity] = (
        _fluid_acceleration(c2, speed[2], speed[3], r1e_sq, r2, p[P.Phi], loss_coefficient_now) if fluid_link else 0.0
    )
    dydt[S.oil_temperature] = _oil_temperature_rate(
        y[S.oil_temperature], loss, p[P.heat_capacity], p[P.cooling_conductance], p[P.ambient_temperature]
    )
    dydt[S.fill] = dfill
    # Oil leaving through the plug carries its share of the circulation's kinetic energy.
    dydt[S.energy_hydraulic_loss] = loss - 0.5 * rho * p[P.A2] * p[P.Phi] * c2 * c2 * dfill
    dydt[S.motor_speed] = acceleration[0]
    dydt[S.armature_speed] = acceleration[1]
    dydt[S.pump_speed] = acceleration[2]
    dydt[S.turbine_speed] = acceleration[3]
    dydt[S.flywheel_speed] = acceleration[4]
    dydt[S.drive_twist] = speed[1] - speed[2]
    dydt[S.driven_twist] = speed[3] - speed[4]
    dydt[S.energy_motor] = drive * speed[0]
    dydt[S.energy_brake] = brake * speed[4]
    dydt[S.energy_clutch_loss] = link[0] * (speed[0] - speed[1])
    dydt[S.energy_friction_loss] = (friction * speed).sum()
    dydt[S.energy_damping_loss] = (
        p[P.drive_damping] * dydt[S.drive_twist] ** 2 + p[P.driven_damping] * dydt[S.driven_twist] ** 2
    )
    dydt[S.clock] = 1.0
    if relay_on(p):
        dydt[S.relay_heat] = _relay_heating_rate(y[S.relay_heat], current, p[P.relay_current], p[P.relay_time_constant])
    else:
        dydt[S.relay_heat] = 0.0
    obs[OBS.motor_torque] = drive
    obs[OBS.clutch_torque] = link[0]
    obs[OBS.pump_torque] = p[P.drive_stiffness] * y[S.drive_twist] if springs else link[0]
    obs[OBS.fluid_torque] = link[2]
    obs[OBS.brake_torque] = brake
    obs[OBS.turbine_torque] = p[P.driven_stiffness] * y[S.driven_twist] if springs else link[3]
    obs[OBS.loss_power] = loss
    obs[OBS.motor_current] = current


@jit
def event_values(y, p, m, g):
    """Fill ``g`` with the switching functions; an armed event fires when its value turns negative.

    A stuck element breaks away when its required torque exceeds its
    capacity; a slipping one ends when its relative speed reaches zero.

    Parameters
    ----------
    y : numpy.ndarray
        The state (``STATE``, indexed by ``S``), each in its unit: speeds [rad/s], ``c2`` [m/s],
        temperature [degC], fill [-], energies [J], clock [s].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``MODES``, indexed by ``M``): 0 or 1, a slip its direction -1, 0 or 1.
    g : numpy.ndarray
        Receives one value per event (``EVENTS``, indexed by ``EV``), in the unit of what it compares.
    """
    dydt = np.empty(N_STATE)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    g[:] = 1.0
    if m[M.clutch_engaged] == 1:
        if m[M.clutch_slip] == 0:
            g[EV.clutch] = p[P.clutch_capacity] - abs(obs[OBS.clutch_torque])
        else:
            g[EV.clutch] = m[M.clutch_slip] * (y[S.motor_speed] - y[S.armature_speed])
    if m[M.brake_slip] == 0:
        g[EV.brake] = brake_capacity(p, m) - abs(obs[OBS.brake_torque])
    else:
        g[EV.brake] = m[M.brake_slip] * y[S.flywheel_speed]
    if m[M.plug_melted] == 0:
        g[EV.plug] = p[P.plug_temperature] - y[S.oil_temperature]
    elif m[M.drained] == 0:
        g[EV.drain] = y[S.fill] - EMPTY_FILL
    if relay_on(p) and m[M.motor_on] == 1:
        g[EV.relay] = _RELAY_TRIP - y[S.relay_heat]


@jit
def record(y, p, m, row):
    """Fill ``row`` with the state and the observed torques.

    Parameters
    ----------
    y : numpy.ndarray
        The state (``STATE``, indexed by ``S``), each in its unit: speeds [rad/s], ``c2`` [m/s],
        temperature [degC], fill [-], energies [J], clock [s].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``MODES``, indexed by ``M``): 0 or 1, a slip its direction -1, 0 or 1.
    row : numpy.ndarray
        Receives ``[state..., observed...]``, the time excluded.
    """
    dydt = np.empty(N_STATE)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    row[:N_STATE] = y
    row[N_STATE:] = obs
