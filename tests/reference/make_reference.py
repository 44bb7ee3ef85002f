"""Write the high-accuracy reference runs kept as test data in ``tests/data``.

An independent implementation of the bench equations: written from the
paper's Eqs. (9), (14)-(16), the equivalent circuit of the motor in complex
phasors and the partial-fill model, with no import from ``model``.  It is
integrated by SciPy's DOP853 at rtol = atol = 1e-12, with the brake's
break-away located by a SciPy event.  Run it again only when the physics or
the parameter set below is meant to change:

    python tests/reference/make_reference.py
"""

import json
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

DATA = Path(__file__).resolve().parents[1] / "data"
PARAMETERS = {
    "rho": 800.0, "r1": 0.06, "r2": 0.135, "A2": 7.7e-3, "Phi": 0.30, "L": 2.0,
    "J1": 0.06, "J2": 0.35, "J_flywheel": 0.25, "J_motor": 0.0131, "fill": 0.8,
    "motor_voltage": 400.0, "motor_frequency": 50.0, "motor_pole_pairs": 2.0,
    "Rs": 1.405, "Rr": 1.395, "Ls": 0.178039, "Lr": 0.178039, "Lm": 0.1722,
    "heat_capacity": 11000.0, "cooling_conductance": 3.5, "ambient_temperature": 25.0,
}
P = PARAMETERS
AREA = P["fill"] * P["A2"]
R_IN_SQ = P["r2"] ** 2 - P["fill"] * (P["r2"] ** 2 - P["r1"] ** 2)
R_OUT_SQ = P["r2"] ** 2
CASES = {"runup": {"brake_torque": 26.6}, "reverse_flow": {"brake_torque": 0.0}}
RPM = 60.0 / (2.0 * np.pi)
TIMES = {"runup": np.round(np.arange(0.0, 5.0 + 1e-9, 0.05), 10),
         "reverse_flow": np.round(np.arange(0.0, 3.0 + 1e-9, 0.05), 10)}


def motor(w):
    """Induction motor torque from the per-phase equivalent circuit in complex phasors."""
    w_e = 2 * np.pi * P["motor_frequency"]
    w_sync = w_e / P["motor_pole_pairs"]
    s = (w_sync - w) / w_sync
    z_rotor = P["Rr"] / s + 1j * w_e * (P["Lr"] - P["Lm"])
    z_mag = 1j * w_e * P["Lm"]
    z_total = P["Rs"] + 1j * w_e * (P["Ls"] - P["Lm"]) + z_mag * z_rotor / (z_mag + z_rotor)
    i_rotor = (P["motor_voltage"] / np.sqrt(3)) / z_total * z_mag / (z_mag + z_rotor)
    return 3 * abs(i_rotor) ** 2 * P["Rr"] / s / w_sync


def fluid(c2, w1, w2):
    """Fluid torque and loss power: momentum balance with the radii swapped when c2 < 0."""
    if c2 >= 0:
        torque = P["rho"] * AREA * c2 * (R_OUT_SQ * w1 - R_IN_SQ * w2)
    else:
        torque = P["rho"] * AREA * (-c2) * (R_IN_SQ * w1 - R_OUT_SQ * w2)
    loss = 0.5 * P["rho"] * AREA * abs(c2) * ((R_IN_SQ + R_OUT_SQ) * (w1 - w2) ** 2 + P["L"] * c2 ** 2)
    dc2 = 0.5 * ((R_OUT_SQ - R_IN_SQ) * (w1 ** 2 - w2 ** 2) - P["L"] * c2 * abs(c2)) / P["Phi"]
    return torque, loss, dc2


def bench(drive_on, turbine_turning, load):
    """Right-hand side for a pump locked to the motor rotor; state c2, w1, w2, T, E_motor, E_loss."""
    j_pump = P["J1"] + P["J_motor"]

    def rhs(t, y):
        c2, w1, w2, temperature = y[:4]
        torque, loss, dc2 = fluid(c2, w1, w2)
        drive = motor(w1) if drive_on else 0.0
        dw2 = (torque - load) / P["J2"] if turbine_turning else 0.0
        d_temperature = (loss - P["cooling_conductance"] * (temperature - P["ambient_temperature"]))
        return [dc2, (drive - torque) / j_pump, dw2, d_temperature / P["heat_capacity"], drive * w1, loss]

    return rhs


def observe(rhs, t, y, turbine_turning):
    torque, _, _ = fluid(*y[:3])
    dw2 = rhs(t, y)[2]
    meter = torque - (P["J2"] - P["J_flywheel"]) * dw2 if turbine_turning else torque
    return meter


def run(name, y0, phases):
    """Integrate the phases in turn; each is ``(rhs, turbine_turning, event or None)``."""
    t_end = TIMES[name][-1]
    rows, t0, y = [], 0.0, np.array(y0, dtype=float)
    for rhs, turning, event in phases:
        grid = TIMES[name][TIMES[name] >= t0]
        solution = solve_ivp(rhs, (t0, t_end), y, method="DOP853", rtol=1e-12, atol=1e-12,
                             dense_output=True, events=event)
        t_stop = solution.t[-1]
        for t in grid[grid <= t_stop]:
            state = solution.sol(t)
            rows.append([t, state[1] * RPM, state[2] * RPM, state[0], observe(rhs, t, state, turning),
                         state[3], state[4], state[5]])
        t0, y = t_stop, solution.y[:, -1]
        if t_stop >= t_end:
            break
    header = ("time_s,pump_speed_rpm,turbine_speed_rpm,fluid_velocity_m_s,turbine_torque_Nm,"
              "oil_temperature_C,energy_motor_J,energy_hydraulic_loss_J")
    np.savetxt(DATA / f"reference_{name}.csv", np.array(rows), delimiter=",", header=header, comments="",
               fmt="%.12g")


def main():
    DATA.mkdir(exist_ok=True)
    held = bench(True, False, 0.0)

    def breakaway(t, y):
        return fluid(*y[:3])[0] - CASES["runup"]["brake_torque"]

    breakaway.terminal = True
    breakaway.direction = 1
    start = [0.0, 0.0, 0.0, P["ambient_temperature"], 0.0, 0.0]
    run("runup", start, [(held, False, breakaway), (bench(True, True, CASES["runup"]["brake_torque"]), True, None)])
    coast = [0.0, 0.0, 1400.0 / RPM, P["ambient_temperature"], 0.0, 0.0]
    run("reverse_flow", coast, [(bench(False, True, CASES["reverse_flow"]["brake_torque"]), True, None)])
    cases = {name: {**PARAMETERS, **extra} for name, extra in CASES.items()}
    (DATA / "reference_parameters.json").write_text(json.dumps(cases, indent=2) + "\n")


if __name__ == "__main__":
    main()
