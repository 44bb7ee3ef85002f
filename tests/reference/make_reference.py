"""Write the high-accuracy reference runs kept as test data in ``tests/data``.

An independent implementation of the bench, with no import from ``model``: the paper's Eqs. (9),
(14)-(16) with the partial-fill ring and the reversed stream, the motor's equivalent circuit in complex
phasors, a friction clutch and brake that stick or slip, and a lumped oil temperature with a fusible plug
that lets the oil drain exponentially.  Each smooth phase is integrated by SciPy's DOP853 at rtol = atol =
1e-12.  A phase ends at a scheduled action or at a switch located as a SciPy event: a stuck clutch or
turbine breaking away, a slipping one sticking, the plug melting, the coupling running empty.  Run it again
only when the physics or the cases below are meant to change:

    python tests/reference/make_reference.py

It writes ``reference_<case>.csv`` (a row every 0.05 s; a row at an action's time shows the bench just
before the action), and by case ``reference_parameters.json`` (every parameter), ``reference_scenarios.json``
(the case as a scenario table for ``model.simulate``) and ``reference_events.json`` (the located switches).
"""

import json
import math
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

DATA = Path(__file__).resolve().parents[1] / "data"
PARAMETERS = {
    "rho": 800.0,
    "r1": 0.06,
    "r2": 0.135,
    "A2": 7.7e-3,
    "Phi": 0.30,
    "L": 2.0,
    "J1": 0.06,
    "J2": 0.35,
    "J_flywheel": 0.25,
    "J_motor": 0.0131,
    "fill": 0.8,
    "motor_voltage": 400.0,
    "motor_frequency": 50.0,
    "motor_pole_pairs": 2.0,
    "Rs": 1.405,
    "Rr": 1.395,
    "Ls": 0.178039,
    "Lr": 0.178039,
    "Lm": 0.1722,
    "heat_capacity": 11000.0,
    "cooling_conductance": 3.5,
    "ambient_temperature": 25.0,
    "clutch_capacity": 120.0,
    "brake_torque": 26.6,
    "brake_lock_torque": 250.0,
    "plug_temperature": 140.0,
    "drain_time": 2.0,
    "relay_class": "off",
    "motor_friction": 0.0,
    "motor_viscous": 0.0,
    "pump_friction": 0.0,
    "pump_viscous": 0.0,
    "turbine_friction": 0.0,
    "turbine_viscous": 0.0,
}
CREEP_SPEED = 0.1
"""Speed [rad/s] over which a bearing's Coulomb friction rounds off through zero: ``tanh(w / 0.1)``."""
STEP_ON = [{"time": 0.0, "action": "motor_on"}]
CASES = {
    "runup": {
        "duration": 5.0,
        "parameters": {},
        "initial": {"motor": "off", "clutch": "engaged", "brake": "released"},
        "events": STEP_ON,
    },
    "reverse_flow": {
        "duration": 3.0,
        "parameters": {"brake_torque": 0.0},
        "initial": {"motor": "off", "clutch": "engaged", "brake": "released", "turbine_speed_rpm": 1400.0},
        "events": [],
    },
    # The flywheel spun backwards faster than the pump turns: the coupling brakes it through slip 2, where
    # the heads of Eq. (16) cancel, and slip 1, where it stops, then drives it forwards (issue 21, D3).
    "backwards": {
        "duration": 4.0,
        "parameters": {"brake_torque": 10.0},
        "initial": {
            "motor": "on",
            "clutch": "engaged",
            "brake": "released",
            "motor_speed_rpm": 1436.0,
            "pump_speed_rpm": 1436.0,
            "turbine_speed_rpm": -1800.0,
        },
        "events": [],
    },
    # Engaged onto a running motor the clutch slips, then locks; the brake locks and the stalled coupling's
    # torque breaks the clutch away; released, the turbine runs up and the clutch locks again.
    "clutch": {
        "duration": 6.0,
        "parameters": {"clutch_capacity": 60.0},
        "initial": {"motor": "on", "clutch": "released", "brake": "released", "motor_speed_rpm": 1500.0},
        "events": [
            {"time": 0.5, "action": "clutch_engage"},
            {"time": 2.5, "action": "brake_lock"},
            {"time": 4.0, "action": "brake_release"},
        ],
    },
    # A weak lock lets the run-up's torque break the turbine away; a firm one brakes it to rest and holds it.
    "brake": {
        "duration": 6.0,
        "parameters": {"brake_lock_torque": 50.0},
        "initial": {"motor": "off", "clutch": "engaged", "brake": "locked"},
        "events": [
            *STEP_ON,
            {"time": 3.0, "action": "set", "brake_lock_torque": 250.0},
            {"time": 4.5, "action": "brake_release"},
        ],
    },
    "fill": {
        "duration": 5.0,
        "parameters": {},
        "initial": {"motor": "off", "clutch": "engaged", "brake": "released"},
        "events": [*STEP_ON, {"time": 1.0, "action": "set", "fill": 0.6}, {"time": 2.0, "action": "set", "fill": 0.8}],
    },
    # Bearings and windage on every shaft (issue 21, D4): the run-up, then the load taken off, when the
    # turbine's own friction keeps the coupling slipping.
    "friction": {
        "duration": 6.0,
        "parameters": {
            "motor_friction": 0.05,
            "motor_viscous": 9e-4,
            "pump_friction": 0.1,
            "pump_viscous": 2e-4,
            "turbine_friction": 0.05,
            "turbine_viscous": 2e-4,
        },
        "initial": {"motor": "off", "clutch": "engaged", "brake": "released"},
        "events": [*STEP_ON, {"time": 3.0, "action": "set", "brake_torque": 0.0}],
    },
    # Hot oil in a stalled coupling reaches the plug, which melts; the oil drains and the motor runs free.
    "drain": {
        "duration": 9.0,
        "parameters": {"drain_time": 0.5},
        "initial": {"motor": "off", "clutch": "engaged", "brake": "locked", "oil_temperature_C": 137.0},
        "events": STEP_ON,
    },
}
SAMPLE = 0.05
MAX_STEP = 0.05
"""Longest step [s]: the free motor's 16 ms time constant once the coupling has drained would let DOP853 step
past its stability limit, where its error estimate misses wobbles of 1e-5 rpm."""
RPM = 60.0 / (2.0 * math.pi)
EMPTY_FILL = 1e-4
"""Fill below which the draining coupling counts as empty (the model's threshold)."""
C2, WM, W1, W2, TEMP, FILL, E_MOTOR, E_BRAKE, E_HYD, E_CLUTCH = range(10)
INTACT, DRAINING, DRAINED = range(3)
COLUMNS = (
    "time_s",
    "motor_speed_rpm",
    "pump_speed_rpm",
    "turbine_speed_rpm",
    "fluid_velocity_m_s",
    "pump_torque_Nm",
    "turbine_torque_Nm",
    "oil_temperature_C",
    "fill",
    "energy_motor_J",
    "energy_brake_J",
    "energy_hydraulic_loss_J",
    "energy_clutch_loss_J",
)


def motor(p, w):
    """Induction motor air-gap torque in complex phasors: the rotor branch's power ``|I_r|^2 Rr / s`` over the
    synchronous speed, the branch ``Rr / s + j X_lr`` taken as the admittance ``s / (Rr + j s X_lr)`` so that
    zero slip needs no special case."""
    w_e = 2 * math.pi * p["motor_frequency"]
    w_sync = w_e / p["motor_pole_pairs"]
    s = (w_sync - w) / w_sync
    branch = p["Rr"] + 1j * s * w_e * (p["Lr"] - p["Lm"])
    z_air = 1 / (1 / (1j * w_e * p["Lm"]) + s / branch)
    v_air = p["motor_voltage"] / math.sqrt(3) * z_air / (p["Rs"] + 1j * w_e * (p["Ls"] - p["Lm"]) + z_air)
    return 3 * abs(v_air) ** 2 * s * p["Rr"] / abs(branch) ** 2 / w_sync


def kinetic(p, c2, fill):
    """Kinetic energy of the circulating ring, Eq. (1) with the section ``fill A2``."""
    return 0.5 * p["rho"] * fill * p["A2"] * p["Phi"] * c2 * c2


def fluid(p, c2, w1, w2, fill):
    """Fluid torque, loss power and dc2/dt of the oil ring at ``fill``: the momentum balance with the radii
    swapped when the stream reverses (c2 < 0)."""
    area = fill * p["A2"]
    r_out_sq = p["r2"] ** 2
    r_in_sq = r_out_sq - fill * (r_out_sq - p["r1"] ** 2)
    flow = p["rho"] * area * abs(c2)
    torque = flow * (r_out_sq * w1 - r_in_sq * w2) if c2 >= 0 else flow * (r_in_sq * w1 - r_out_sq * w2)
    loss = 0.5 * flow * ((r_in_sq + r_out_sq) * (w1 - w2) ** 2 + p["L"] * c2**2)
    dc2 = 0.5 * ((r_out_sq - r_in_sq) * (w1**2 - w2**2) - p["L"] * c2 * abs(c2)) / p["Phi"]
    return torque, loss, dc2


def fluid_torque(p, y):
    return fluid(p, y[C2], y[W1], y[W2], y[FILL])[0]


def brake_capacity(p, mode):
    return p["brake_lock_torque"] if mode["locked"] else p["brake_torque"]


def friction(p, body, w):
    """A body's bearing and windage friction: viscous, and Coulomb rounded off through rest."""
    return p[f"{body}_viscous"] * w + p[f"{body}_friction"] * math.tanh(w / CREEP_SPEED)


def rates(p, mode, y):
    """dy/dt, the clutch torque and torque meter 7's reading.

    ``mode["clutch"]`` is None when released, 0 when stuck and the slip's sign when slipping; ``mode["turbine"]``
    is 0 when the brake holds the turbine and the sign of its speed when it turns.
    """
    c2, wm, w1, w2, temperature, fill = y[: FILL + 1]
    torque, loss, dc2 = fluid(p, c2, w1, w2, fill)
    drive = motor(p, wm) if mode["motor"] else 0.0
    f_motor, f_pump, f_turbine = friction(p, "motor", wm), friction(p, "pump", w1), friction(p, "turbine", w2)
    jm, j1 = p["J_motor"], p["J1"]
    if mode["clutch"] == 0:
        # One body: a single acceleration keeps the two speeds equal to the last bit.
        dwm = dw1 = (drive - f_motor - torque - f_pump) / (jm + j1)
        clutch = drive - f_motor - jm * dwm
    else:
        clutch = 0.0 if mode["clutch"] is None else mode["clutch"] * p["clutch_capacity"]
        dwm, dw1 = (drive - f_motor - clutch) / jm, (clutch - torque - f_pump) / j1
    if mode["turbine"] == 0:
        brake, dw2 = torque, 0.0
    else:
        brake = mode["turbine"] * brake_capacity(p, mode)
        dw2 = (torque - f_turbine - brake) / p["J2"]
    dfill = -fill / p["drain_time"] if mode["plug"] == DRAINING else 0.0
    # The oil leaving through the plug takes its kinetic energy with it.
    outflow = -kinetic(p, c2, dfill)
    d_temperature = (loss - p["cooling_conductance"] * (temperature - p["ambient_temperature"])) / p["heat_capacity"]
    dydt = [dc2, dwm, dw1, dw2, d_temperature, dfill, drive * wm, brake * w2, loss + outflow, clutch * (wm - w1)]
    return dydt, clutch, torque - f_turbine - (p["J2"] - p["J_flywheel"]) * dw2


class Switch:
    """A terminal SciPy event: ``test(y)``, positive while the bench stays in its mode, falls through zero."""

    terminal = True
    direction = -1

    def __init__(self, label, test):
        self.label, self.test = label, test

    def __call__(self, t, y):
        return self.test(y)


def switches(p, mode):
    """The events that end the present mode."""
    events = []
    if mode["clutch"] == 0:
        events.append(Switch("clutch slipping", lambda y: p["clutch_capacity"] - abs(rates(p, mode, y)[1])))
    elif mode["clutch"] is not None:
        events.append(Switch("clutch locked", lambda y: mode["clutch"] * (y[WM] - y[W1])))
    if mode["turbine"] == 0:
        events.append(Switch("turbine turning", lambda y: brake_capacity(p, mode) - abs(fluid_torque(p, y))))
    else:
        events.append(Switch("turbine held", lambda y: mode["turbine"] * y[W2]))
    if mode["plug"] == INTACT:
        events.append(Switch("fusible plug melted", lambda y: p["plug_temperature"] - y[TEMP]))
    elif mode["plug"] == DRAINING:
        events.append(Switch("coupling drained", lambda y: y[FILL] - EMPTY_FILL))
    return events


def settle(p, y, mode):
    """Stick or slip for clutch and brake: an element slips with its relative speed; at rest relative to its
    partner it sticks if its capacity covers the torque sticking needs, else slips in that torque's sense."""
    mode = dict(mode, clutch=0 if mode["clutch"] is not None else None, turbine=0)
    if mode["clutch"] is not None:
        clutch = rates(p, mode, y)[1]
        if y[WM] != y[W1]:
            mode["clutch"] = math.copysign(1.0, y[WM] - y[W1])
        elif abs(clutch) > p["clutch_capacity"]:
            mode["clutch"] = math.copysign(1.0, clutch)
    torque = fluid_torque(p, y)
    if y[W2] != 0.0:
        mode["turbine"] = math.copysign(1.0, y[W2])
    elif abs(torque) > brake_capacity(p, mode):
        mode["turbine"] = math.copysign(1.0, torque)
    return mode


def switch(p, y, mode, label):
    """The state and mode just after the event ``label``, and the label of what happened."""
    y = y.copy()
    if label == "clutch slipping":
        return y, dict(mode, clutch=math.copysign(1.0, rates(p, mode, y)[1])), label
    if label == "turbine turning":
        return y, dict(mode, turbine=math.copysign(1.0, fluid_torque(p, y))), label
    if label == "clutch locked":
        # Sticking conserves the angular momentum; the kinetic energy it costs is clutch friction.
        jm, j1 = p["J_motor"], p["J1"]
        w = (jm * y[WM] + j1 * y[W1]) / (jm + j1)
        y[E_CLUTCH] += 0.5 * (jm * y[WM] ** 2 + j1 * y[W1] ** 2 - (jm + j1) * w**2)
        y[WM] = y[W1] = w
        mode = settle(p, y, mode)
        return y, mode, label if mode["clutch"] == 0 else "clutch slipping"
    if label == "turbine held":
        y[E_BRAKE] += 0.5 * p["J2"] * y[W2] ** 2
        y[W2] = 0.0
        mode = settle(p, y, mode)
        return y, mode, label if mode["turbine"] == 0 else "turbine turning"
    if label == "fusible plug melted":
        return y, dict(mode, plug=DRAINING), label
    y[E_HYD] += kinetic(p, y[C2], y[FILL])
    y[FILL] = 0.0
    return y, settle(p, y, dict(mode, plug=DRAINED)), label


def refill(p, y, fill):
    """The state just after the fill is set: fresh oil joins at rest and shares the stream's momentum, the
    kinetic energy lost in mixing being a hydraulic loss; oil let out takes its kinetic energy with it."""
    y = y.copy()
    before = kinetic(p, y[C2], y[FILL])
    if fill > y[FILL]:
        y[C2] *= y[FILL] / fill
    y[E_HYD] += before - kinetic(p, y[C2], fill)
    y[FILL] = fill
    return y


def act(p, y, mode, event):
    """Parameters, state and mode after a scheduled action."""
    action = event["action"]
    if action == "set":
        values = {name: value for name, value in event.items() if name not in ("time", "action")}
        if "fill" in values:
            y = refill(p, y, values["fill"])
        p = {**p, **values}
    elif action in ("motor_on", "motor_off"):
        mode = dict(mode, motor=action == "motor_on")
    elif action in ("clutch_engage", "clutch_release"):
        mode = dict(mode, clutch=0 if action == "clutch_engage" else None)
    else:
        mode = dict(mode, locked=action == "brake_lock")
    return p, y, settle(p, y, mode)


def start(p, initial):
    """The state and mode at t = 0."""
    y = np.zeros(10)
    y[WM], y[W1], y[W2] = (
        initial.get(name, 0.0) / RPM for name in ("motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm")
    )
    y[C2] = initial.get("fluid_velocity_m_s", 0.0)
    y[TEMP] = initial.get("oil_temperature_C", p["ambient_temperature"])
    y[FILL] = p["fill"]
    mode = {
        "motor": initial["motor"] == "on",
        "clutch": 0 if initial["clutch"] == "engaged" else None,
        "locked": initial["brake"] == "locked",
        "turbine": 0,
        "plug": INTACT,
    }
    return y, settle(p, y, mode)


def row(p, mode, t, y):
    _, clutch, meter = rates(p, mode, y)
    return [
        t,
        y[WM] * RPM,
        y[W1] * RPM,
        y[W2] * RPM,
        y[C2],
        clutch,
        meter,
        y[TEMP],
        y[FILL],
        y[E_MOTOR],
        y[E_BRAKE],
        y[E_HYD],
        y[E_CLUTCH],
    ]


def integrate(p, mode, t0, t1, y):
    """One smooth phase from ``t0`` towards ``t1``, ended early by the first switch."""
    events = switches(p, mode)
    solution = solve_ivp(
        lambda t, z: rates(p, mode, z)[0],
        (t0, t1),
        y,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        max_step=MAX_STEP,
        dense_output=True,
        events=events,
    )
    fired = [event.label for event, times in zip(events, solution.t_events, strict=True) if times.size]
    return solution, fired[0] if fired else None


def run(case):
    """The rows of ``case`` as an array, and its located switches as ``{"time_s", "label"}``."""
    p = {**PARAMETERS, **case["parameters"]}
    y, mode = start(p, case["initial"])
    times = np.round(np.arange(0.0, case["duration"] + 1e-9, SAMPLE), 10)
    rows, log, t = [row(p, mode, 0.0, y)], [], 0.0
    actions = list(case["events"])
    while True:
        while actions and actions[0]["time"] <= t:
            p, y, mode = act(p, y, mode, actions.pop(0))
        if t >= case["duration"]:
            return np.array(rows), log
        solution, label = integrate(p, mode, t, actions[0]["time"] if actions else case["duration"], y)
        t_stop = solution.t[-1]
        rows += [row(p, mode, s, solution.sol(s)) for s in times[(times > t) & (times <= t_stop)]]
        y, t = solution.y[:, -1], t_stop
        if label:
            y, mode, label = switch(p, y, mode, label)
            log.append({"time_s": t, "label": label})


def main():
    DATA.mkdir(exist_ok=True)
    events = {}
    for name, case in CASES.items():
        rows, events[name] = run(case)
        np.savetxt(
            DATA / f"reference_{name}.csv", rows, delimiter=",", header=",".join(COLUMNS), comments="", fmt="%.12g"
        )
    tables = {
        "parameters": {name: {**PARAMETERS, **case["parameters"]} for name, case in CASES.items()},
        "scenarios": CASES,
        "events": events,
    }
    for kind, table in tables.items():
        (DATA / f"reference_{kind}.json").write_text(json.dumps(table, indent=2) + "\n")


if __name__ == "__main__":
    main()
