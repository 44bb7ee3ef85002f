"""Compiled right-hand side and integrators of the bench.

The physics stays in the small pure functions of ``coupling``, ``motor`` and
``thermal``; this module compiles them with numba and assembles the whole
bench of Fig. 4 in [1] around them, so the simulator runs at machine speed
while the same functions remain callable from plain Python.

Layout: the state vector (``C2`` ... ``E_CLUTCH``), the packed parameter
array (``PACKED_PARAMETERS``), the discrete modes (``MODE_*``) and the
observed torques (``OBS_*``).  The friction elements (clutch, brake) are
hybrid: stuck, or slipping in a stored direction, switched by events.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import math

import numba
import numpy as np

from . import coupling, motor, relay, thermal

jit = numba.njit(cache=True)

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

STATE = ("fluid_velocity", "motor_speed", "pump_speed", "turbine_speed", "oil_temperature", "fill",
         "energy_motor", "energy_brake", "energy_hydraulic_loss", "energy_clutch_loss", "relay_heat")
C2, WM, W1, W2, TOIL, FILL, E_MOTOR, E_BRAKE, E_HYDRAULIC, E_CLUTCH, RELAY = range(len(STATE))
N_STATE = len(STATE)

PACKED_PARAMETERS = ("rho", "r1", "r2", "A2", "Phi", "L", "J1", "J2", "J_flywheel", "J_motor",
                     "motor_model", "motor_torque", "motor_voltage", "motor_frequency",
                     "motor_pole_pairs", "Rs", "Rr", "Ls", "Lr", "Lm", "clutch_capacity",
                     "brake_torque", "brake_lock_torque", "heat_capacity", "cooling_conductance",
                     "ambient_temperature", "plug_temperature", "drain_time", "relay_time_constant", "relay_current",
                     "coupling")
(P_RHO, P_R1, P_R2, P_A2, P_PHI, P_L, P_J1, P_J2, P_JFLY, P_JMOTOR, P_MOTOR_MODEL, P_MOTOR_TORQUE,
 P_VOLTAGE, P_FREQUENCY, P_POLE_PAIRS, P_RS, P_RR, P_LS, P_LR, P_LM, P_CLUTCH_CAPACITY,
 P_BRAKE_TORQUE, P_BRAKE_LOCK_TORQUE, P_HEAT_CAPACITY, P_COOLING, P_AMBIENT, P_PLUG,
 P_DRAIN_TIME, P_RELAY_TAU, P_RELAY_CURRENT, P_COUPLING) = range(len(PACKED_PARAMETERS))
COUPLING_RIGID = 1.0
"""``coupling`` packed: 1 for a rigid shaft in place of the fluid coupling, 0 for the fluid."""
RELAY_OFF = 0.0
"""``relay_time_constant`` packed, from ``relay_class`` (``relay.time_constant``) [s]: 0 when the relay is off."""
MOTOR_CONSTANT = 1.0

MODES = ("motor_on", "clutch_engaged", "clutch_slip", "brake_locked", "brake_slip", "plug_melted", "drained",
         "relay_tripped")
(MODE_MOTOR_ON, MODE_CLUTCH, MODE_CLUTCH_SLIP, MODE_BRAKE_LOCKED, MODE_BRAKE_SLIP, MODE_PLUG, MODE_DRAINED,
 MODE_RELAY_TRIPPED) = range(len(MODES))

OBSERVED = ("motor_torque", "pump_torque", "fluid_torque", "brake_torque", "turbine_torque", "loss_power",
            "motor_current")
OBS_MOTOR, OBS_PUMP, OBS_FLUID, OBS_BRAKE, OBS_TURBINE, OBS_LOSS, OBS_CURRENT = range(len(OBSERVED))
N_OBS = len(OBSERVED)

EVENTS = ("clutch", "brake", "plug", "drain", "relay")
EV_CLUTCH, EV_BRAKE, EV_PLUG, EV_DRAIN, EV_RELAY = range(len(EVENTS))
N_EVENTS = len(EVENTS)

EMPTY_FILL = 1e-4
"""Below this fill a draining coupling is taken as empty."""
_RELAY_TRIP = relay.TRIP_LEVEL

STATUS_DONE, STATUS_EVENT, STATUS_STEP_UNDERFLOW, STATUS_STEP_BUDGET = 0, 1, 2, 3


@jit
def motor_drive(speed, p, m):
    """Motor air-gap torque [N m] and stator current [A] at ``speed`` [rad/s]: zero when switched off; the
    constant-torque motor has no circuit, so its current is NaN."""
    if m[MODE_MOTOR_ON] == 0:
        return 0.0, 0.0
    if p[P_MOTOR_MODEL] == MOTOR_CONSTANT:
        return _constant_torque(speed, p[P_MOTOR_TORQUE], p[P_FREQUENCY], p[P_POLE_PAIRS]), np.nan
    return _induction_circuit(speed, p[P_VOLTAGE], p[P_FREQUENCY], p[P_POLE_PAIRS],
                              p[P_RS], p[P_RR], p[P_LS], p[P_LR], p[P_LM])


@jit
def relay_on(p):
    """Whether the overload relay watches the current (on, and a motor with a circuit)."""
    return p[P_RELAY_TAU] != RELAY_OFF and p[P_MOTOR_MODEL] != MOTOR_CONSTANT


@jit
def brake_capacity(p, m):
    """Friction torque [N m] the brake can exert in its present mode."""
    return p[P_BRAKE_LOCK_TORQUE] if m[MODE_BRAKE_LOCKED] else p[P_BRAKE_TORQUE]


@jit
def evaluate(y, p, m, dydt, obs):
    """Fill ``dydt`` with the state derivatives and ``obs`` with the torques.

    Pump and turbine follow Eqs. (14)-(15) of [1], the fluid Eq. (16).  A
    stuck clutch makes motor and pump one body; its torque is then the
    constraint reaction.  A stuck brake holds the turbine with the reaction
    ``M_b = M_fluid``.  A slipping element transmits its capacity in its
    stored direction.  Torque meter 7 sits between turbine wheel and
    flywheel, so it reads the fluid torque less the wheel's inertia torque.
    """
    c2, wm, w1, w2, fill = y[C2], y[WM], y[W1], y[W2], y[FILL]
    rho, r2 = p[P_RHO], p[P_R2]
    area = _circulating_area(p[P_A2], fill)
    r1e_sq = _inner_radius_sq(p[P_R1], r2, fill)
    drive, current = motor_drive(wm, p, m)
    if p[P_COUPLING] == COUPLING_RIGID:
        _evaluate_rigid(y, p, m, drive, current, dydt, obs)
        return
    fluid = _fluid_torque(c2, w1, w2, rho, area, r1e_sq, r2)
    loss = _loss_power(c2, w1, w2, rho, area, r1e_sq, r2, p[P_L])
    j_motor, j_pump, j_turbine = p[P_JMOTOR], p[P_J1], p[P_J2]

    if m[MODE_CLUTCH] == 0:
        clutch = 0.0
        dwm = drive / j_motor
        dw1 = -fluid / j_pump
    elif m[MODE_CLUTCH_SLIP] == 0:
        dwm = (drive - fluid) / (j_motor + j_pump)
        dw1 = dwm
        clutch = drive - j_motor * dwm
    else:
        clutch = m[MODE_CLUTCH_SLIP] * p[P_CLUTCH_CAPACITY]
        dwm = (drive - clutch) / j_motor
        dw1 = (clutch - fluid) / j_pump

    if m[MODE_BRAKE_SLIP] == 0:
        brake = fluid
        dw2 = 0.0
    else:
        brake = m[MODE_BRAKE_SLIP] * brake_capacity(p, m)
        dw2 = (fluid - brake) / j_turbine

    if m[MODE_PLUG] == 1 and m[MODE_DRAINED] == 0:
        dfill = _drain_rate(fill, p[P_DRAIN_TIME])
    else:
        dfill = 0.0

    dydt[C2] = _fluid_acceleration(c2, w1, w2, r1e_sq, r2, p[P_PHI], p[P_L])
    dydt[TOIL] = _oil_temperature_rate(y[TOIL], loss, p[P_HEAT_CAPACITY], p[P_COOLING], p[P_AMBIENT])
    dydt[FILL] = dfill
    # Oil leaving through the plug carries its share of the circulation's kinetic energy.
    dydt[E_HYDRAULIC] = loss - 0.5 * rho * p[P_A2] * p[P_PHI] * c2 * c2 * dfill
    _shafts(y, p, drive, current, clutch, fluid, brake, dwm, dw1, dw2, loss, dydt, obs)


@jit
def _shafts(y, p, drive, current, clutch, shaft, brake, dwm, dw1, dw2, loss, dydt, obs):
    """The shafts' and the relay's derivatives and the observed torques, the pump-to-turbine torque
    being ``shaft``."""
    wm, w1, w2 = y[WM], y[W1], y[W2]
    dydt[WM] = dwm
    dydt[W1] = dw1
    dydt[W2] = dw2
    dydt[E_MOTOR] = drive * wm
    dydt[E_BRAKE] = brake * w2
    dydt[E_CLUTCH] = clutch * (wm - w1)
    if relay_on(p):
        dydt[RELAY] = _relay_heating_rate(y[RELAY], current, p[P_RELAY_CURRENT], p[P_RELAY_TAU])
    else:
        dydt[RELAY] = 0.0
    obs[OBS_MOTOR] = drive
    obs[OBS_PUMP] = clutch
    obs[OBS_FLUID] = shaft
    obs[OBS_BRAKE] = brake
    obs[OBS_TURBINE] = shaft - (p[P_J2] - p[P_JFLY]) * dw2
    obs[OBS_LOSS] = loss
    obs[OBS_CURRENT] = current


@jit
def _evaluate_rigid(y, p, m, drive, current, dydt, obs):
    """``evaluate`` with a rigid shaft in place of the coupling: pump and turbine turn as one body, and
    the torque between them (reported as the fluid torque) is the shaft's reaction.  No oil moves."""
    j_motor, j_pump, j_turbine = p[P_JMOTOR], p[P_J1], p[P_J2]
    clutch_open = m[MODE_CLUTCH] == 0
    clutch_stuck = m[MODE_CLUTCH] == 1 and m[MODE_CLUTCH_SLIP] == 0
    if m[MODE_BRAKE_SLIP] == 0:
        # The brake holds the whole line: the pump stands with the turbine, and with it a stuck clutch's motor.
        dw1 = dw2 = 0.0
        if clutch_open:
            clutch, dwm = 0.0, drive / j_motor
        elif clutch_stuck:
            clutch, dwm = drive, 0.0
        else:
            clutch = m[MODE_CLUTCH_SLIP] * p[P_CLUTCH_CAPACITY]
            dwm = (drive - clutch) / j_motor
        shaft = brake = clutch
    else:
        brake = m[MODE_BRAKE_SLIP] * brake_capacity(p, m)
        if clutch_open:
            clutch, dwm = 0.0, drive / j_motor
            dw1 = -brake / (j_pump + j_turbine)
        elif clutch_stuck:
            dwm = (drive - brake) / (j_motor + j_pump + j_turbine)
            dw1 = dwm
            clutch = drive - j_motor * dwm
        else:
            clutch = m[MODE_CLUTCH_SLIP] * p[P_CLUTCH_CAPACITY]
            dwm = (drive - clutch) / j_motor
            dw1 = (clutch - brake) / (j_pump + j_turbine)
        dw2 = dw1
        shaft = clutch - j_pump * dw1
    dydt[C2] = 0.0
    dydt[TOIL] = _oil_temperature_rate(y[TOIL], 0.0, p[P_HEAT_CAPACITY], p[P_COOLING], p[P_AMBIENT])
    dydt[FILL] = 0.0
    dydt[E_HYDRAULIC] = 0.0
    _shafts(y, p, drive, current, clutch, shaft, brake, dwm, dw1, dw2, 0.0, dydt, obs)


@jit
def event_values(y, p, m, g):
    """Fill ``g`` with the switching functions; an armed event fires when its value turns negative.

    A stuck element breaks away when its required torque exceeds its
    capacity; a slipping one ends when its relative speed reaches zero.
    """
    dydt = np.empty(N_STATE)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    g[:] = 1.0
    if m[MODE_CLUTCH] == 1:
        if m[MODE_CLUTCH_SLIP] == 0:
            g[EV_CLUTCH] = p[P_CLUTCH_CAPACITY] - abs(obs[OBS_PUMP])
        else:
            g[EV_CLUTCH] = m[MODE_CLUTCH_SLIP] * (y[WM] - y[W1])
    if m[MODE_BRAKE_SLIP] == 0:
        g[EV_BRAKE] = brake_capacity(p, m) - abs(obs[OBS_FLUID])
    else:
        g[EV_BRAKE] = m[MODE_BRAKE_SLIP] * y[W2]
    if m[MODE_PLUG] == 0:
        g[EV_PLUG] = p[P_PLUG] - y[TOIL]
    elif m[MODE_DRAINED] == 0:
        g[EV_DRAIN] = y[FILL] - EMPTY_FILL
    if relay_on(p) and m[MODE_MOTOR_ON] == 1:
        g[EV_RELAY] = _RELAY_TRIP - y[RELAY]


@jit
def record(y, p, m, row):
    """Fill ``row`` with the state and the observed torques."""
    dydt = np.empty(N_STATE)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    row[:N_STATE] = y
    row[N_STATE:] = obs


@jit
def _arm(g, armed):
    for k in range(N_EVENTS):
        if g[k] > 0.0:
            armed[k] = True


# Dormand-Prince 5(4) coefficients [2] and Hairer's 4th-order dense output [3].
# [2] J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6 (1980) 19-26.
# [3] E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary Differential
#     Equations I, 2nd ed., Springer 1993, section II.6 (code DOPRI5).
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
E1, E3, E4, E5, E6, E7 = 71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40
D1, D3, D4, D5, D6, D7 = (-12715105075 / 11282082432, 87487479700 / 32700410799,
                          -10690763975 / 1880347072, 701980252875 / 199316789632,
                          -1453857185 / 822651844, 69997945 / 29380423)


@jit
def _dense(r, theta, out):
    """Hairer's continuous extension of DOPRI5 at ``theta`` in [0, 1] of the step."""
    s = 1.0 - theta
    out[:] = r[0] + theta * (r[1] + s * (r[2] + theta * (r[3] + s * r[4])))


@jit
def _first_root(r, h, t_new, p, m, armed, g_end, theta_end, y_mid, g_mid):
    """The first armed event whose switching function is negative at ``theta_end`` of the step, and the
    fraction of the step just past its root (bisection on the dense output ``r``); ``(-1, theta_end)``
    if none is."""
    event = -1
    first = theta_end
    for k in range(N_EVENTS):
        if not (armed[k] and g_end[k] < 0.0):
            continue
        lo, hi = 0.0, theta_end
        for _ in range(200):
            if (hi - lo) * h <= 1e-13 * max(1.0, abs(t_new)):
                break
            mid = 0.5 * (lo + hi)
            _dense(r, mid, y_mid)
            event_values(y_mid, p, m, g_mid)
            if g_mid[k] < 0.0:
                hi = mid
            else:
                lo = mid
        if event < 0 or hi < first:
            first = hi
            event = k
    return event, first


GRAZING = 0.25
"""A parabola's minimum below this share of its three values' spread is looked for on the dense output."""


@jit
def _dip(g_start, g_mid, g_end):
    """Where a parabola through a switching function's values at the start, middle and end of a step has
    its minimum, if that lies inside the step and near or below zero; else -1."""
    curvature = 2.0 * (g_start - 2.0 * g_mid + g_end)
    if curvature <= 0.0:
        return -1.0
    theta = 0.5 * (3.0 * g_start - 4.0 * g_mid + g_end) / curvature
    if not 0.0 < theta < 1.0:
        return -1.0
    lowest = g_start + theta * (4.0 * g_mid - 3.0 * g_start - g_end) + theta * theta * curvature
    spread = max(g_start, g_mid, g_end) - min(g_start, g_mid, g_end)
    return theta if lowest < GRAZING * spread else -1.0


@jit
def _lowest(r, k, theta, p, m, y_mid, g_mid):
    """The fraction of the step where switching function ``k`` is lowest near ``theta`` (golden-section
    search of the dense output ``r`` over the half step around it); leaves its values in ``g_mid``."""
    lo, hi = max(0.0, theta - 0.25), min(1.0, theta + 0.25)
    ratio = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(40):
        a = hi - ratio * (hi - lo)
        b = lo + ratio * (hi - lo)
        _dense(r, a, y_mid)
        event_values(y_mid, p, m, g_mid)
        g_a = g_mid[k]
        _dense(r, b, y_mid)
        event_values(y_mid, p, m, g_mid)
        if g_a < g_mid[k]:
            hi = b
        else:
            lo = a
    best = 0.5 * (lo + hi)
    _dense(r, best, y_mid)
    event_values(y_mid, p, m, g_mid)
    return best


@jit
def integrate_adaptive(t, y, t_end, h, rtol, atol, h_max, p, m, armed, sample_times, samples, max_steps):
    """Advance ``y`` in place from ``t`` towards ``t_end`` with error-controlled DOPRI5.

    Rows of ``samples`` receive the state and torques at ``sample_times``
    (which lie in ``(t, t_end]``) by dense output.  Integration stops early at
    the first armed event, located by bisection on the dense output and
    reported just past its root.  A switching function is also looked at in
    the middle of each step, and where a parabola through its three values
    dips below zero, so that a breakaway and re-stick inside one step is not
    missed.  A step with a non-finite value is rejected; after ``max_steps``
    attempts the run stops with ``STATUS_STEP_BUDGET``.  Returns ``(status,
    t, h, n_samples, event, n_steps)``.
    """
    n = y.size
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    k5 = np.empty(n)
    k6 = np.empty(n)
    k7 = np.empty(n)
    obs = np.empty(N_OBS)
    y_new = np.empty(n)
    tmp = np.empty(n)
    r = np.empty((5, n))
    g_new = np.empty(N_EVENTS)
    g_mid = np.empty(N_EVENTS)
    g_old = np.empty(N_EVENTS)
    g_half = np.empty(N_EVENTS)
    g_dip = np.empty(N_EVENTS)
    y_mid = np.empty(n)
    n_samples = 0
    n_steps = 0
    attempts = 0
    evaluate(y, p, m, k1, obs)
    event_values(y, p, m, g_old)
    while t_end - t > 1e-12 * max(1.0, abs(t_end)):
        h = min(h, h_max, t_end - t)
        if h <= 1e-13 * max(1.0, abs(t)):
            return STATUS_STEP_UNDERFLOW, t, h, n_samples, -1, n_steps
        attempts += 1
        if attempts > max_steps:
            return STATUS_STEP_BUDGET, t, h, n_samples, -1, n_steps
        tmp[:] = y + h * A21 * k1
        evaluate(tmp, p, m, k2, obs)
        tmp[:] = y + h * (A31 * k1 + A32 * k2)
        evaluate(tmp, p, m, k3, obs)
        tmp[:] = y + h * (A41 * k1 + A42 * k2 + A43 * k3)
        evaluate(tmp, p, m, k4, obs)
        tmp[:] = y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4)
        evaluate(tmp, p, m, k5, obs)
        tmp[:] = y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5)
        evaluate(tmp, p, m, k6, obs)
        y_new[:] = y + h * (B1 * k1 + B3 * k3 + B4 * k4 + B5 * k5 + B6 * k6)
        evaluate(y_new, p, m, k7, obs)
        err_sq = 0.0
        for i in range(n):
            e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
            scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
            err_sq += (e / scale) ** 2
        err = np.sqrt(err_sq / n)
        if not np.isfinite(err):
            h *= 0.2
            continue
        if err > 1.0:
            h *= max(0.2, 0.9 * err ** -0.2)
            continue
        n_steps += 1
        r[0] = y
        r[1] = y_new - y
        r[2] = h * k1 - r[1]
        r[3] = r[1] - h * k7 - r[2]
        r[4] = h * (D1 * k1 + D3 * k3 + D4 * k4 + D5 * k5 + D6 * k6 + D7 * k7)
        t_new = t + h
        event_values(y_new, p, m, g_new)
        event, theta_end = _first_root(r, h, t_new, p, m, armed, g_new, 1.0, y_mid, g_mid)
        if np.any(armed):
            _dense(r, 0.5, y_mid)
            event_values(y_mid, p, m, g_half)
            early, theta = _first_root(r, h, t_new, p, m, armed, g_half, 0.5, y_mid, g_mid)
            if early >= 0 and theta < theta_end:
                event, theta_end = early, theta
            for k in range(N_EVENTS):
                if not (armed[k] and g_half[k] >= 0.0 and g_new[k] >= 0.0):
                    continue
                theta = _dip(g_old[k], g_half[k], g_new[k])
                if 0.0 < theta < theta_end:
                    theta = _lowest(r, k, theta, p, m, y_mid, g_dip)
                    early, theta = _first_root(r, h, t_new, p, m, armed, g_dip, theta, y_mid, g_mid)
                    if early >= 0 and theta < theta_end:
                        event, theta_end = early, theta
        if event >= 0:
            t_new = t + theta_end * h
            _dense(r, theta_end, y_new)
        while n_samples < sample_times.size and sample_times[n_samples] <= t_new:
            _dense(r, (sample_times[n_samples] - t) / h, y_mid)
            record(y_mid, p, m, samples[n_samples])
            n_samples += 1
        t = t_new
        y[:] = y_new
        if event >= 0:
            return STATUS_EVENT, t, h, n_samples, event, n_steps
        _arm(g_new, armed)
        g_old[:] = g_new
        k1[:] = k7
        h *= min(5.0, max(0.2, 0.9 * err ** -0.2)) if err > 0.0 else 5.0
    while n_samples < sample_times.size and sample_times[n_samples] <= t_end:
        record(y, p, m, samples[n_samples])
        n_samples += 1
    return STATUS_DONE, t, h, n_samples, -1, n_steps


@jit
def paper_step(y, h, p, m, y_new):
    """One step of the explicit scheme of Eq. (18) in [1] applied to the bench.

    The fluid velocity is advanced first from the old state; the speeds,
    temperature, fill and energies are then advanced with the new fluid
    velocity, as Eq. (18) evaluates ``F_{i+1} = x_{i+1} (y - a^2 z)``.  Each
    update is explicit, so the scheme is first order.  (The x-line of Eq. (18)
    as printed lacks the ``x_i +`` of its forward difference; see
    ``dimensionless.paper_scheme``.)
    """
    n = y.size
    dydt = np.empty(n)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    y_new[:] = y
    y_new[C2] = y[C2] + h * dydt[C2]
    evaluate(y_new, p, m, dydt, obs)
    for i in range(n):
        if i != C2:
            y_new[i] = y[i] + h * dydt[i]


@jit
def integrate_paper(t, y, t_end, dt, p, m, armed, sample_times, samples):
    """Advance ``y`` in place with fixed steps ``dt`` of ``paper_step``.

    Samples are interpolated linearly, and an armed event stops the run at
    the end of the step where it fired (first order, like the scheme).
    Returns the same tuple as ``integrate_adaptive``.
    """
    n = y.size
    y_new = np.empty(n)
    y_mid = np.empty(n)
    g_new = np.empty(N_EVENTS)
    n_samples = 0
    n_steps = 0
    while t < t_end:
        h = min(dt, t_end - t)
        if t_end - t - h < 1e-9 * dt:
            h = t_end - t
        paper_step(y, h, p, m, y_new)
        n_steps += 1
        t_new = t_end if h == t_end - t else t + h
        while n_samples < sample_times.size and sample_times[n_samples] <= t_new:
            theta = (sample_times[n_samples] - t) / h
            y_mid[:] = y + theta * (y_new - y)
            record(y_mid, p, m, samples[n_samples])
            n_samples += 1
        t = t_new
        y[:] = y_new
        event_values(y, p, m, g_new)
        for k in range(N_EVENTS):
            if armed[k] and g_new[k] < 0.0:
                return STATUS_EVENT, t, dt, n_samples, k, n_steps
        _arm(g_new, armed)
    return STATUS_DONE, t, dt, n_samples, -1, n_steps
