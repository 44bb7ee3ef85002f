"""Time ``simulate("runup", duration=10, brake_torque=26.6)`` against a plain SciPy version.

The baseline integrates the same equations, the same eleven states (the
motor's overload relay among them) and the same events with
``scipy.integrate.solve_ivp(method="RK45")`` and a pure-Python right-hand
side built from the model's own uncompiled physics functions
(``model.coupling``, ``model.motor``, ``model.thermal``, ``model.relay``,
``model.drivetrain``'s bearing friction).  Both use
rtol = 1e-6, atol = 1e-8 and write rows every 10 ms; their accuracy is the
largest turbine-speed error against a run at rtol = 1e-12.  Both are timed
in this one process, interleaved, and the medians and their ratio printed, with
the model's run on compliant shafts (``shafts="compliant"``) beside them against
the same rigid baseline.

    python benchmarks/bench_simulate.py [--repeats N]
"""

import argparse
import os
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

from model import coupling, make_parameters, motor, relay, simulate, thermal
from model.drivetrain import friction_torque

DURATION, LOAD, RTOL, ATOL = 10.0, 26.6, 1e-6, 1e-8
TIMES = np.round(np.arange(0.0, DURATION + 1e-9, 0.01), 10)


def baseline(params):
    """Run-up with the plain solver: turbine held by the brake until the fluid torque exceeds the load."""
    p = params

    def forces(y):
        c2, wm, w1, w2 = y[:4]
        fill = y[5]
        area = coupling.circulating_area(p.A2, fill)
        r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, fill)
        fluid = coupling.fluid_torque(c2, w1, w2, p.rho, area, r1e_sq, p.r2)
        loss = coupling.loss_power(c2, w1, w2, p.rho, area, r1e_sq, p.r2, p.L)
        drive = motor.induction_torque(
            wm, p.motor_voltage, p.motor_frequency, p.motor_pole_pairs, p.Rs, p.Rr, p.Ls, p.Lr, p.Lm
        )
        return fluid, loss, drive, r1e_sq

    relay_tau = relay.time_constant(float(p.relay_class))

    def rhs(t, y, turning):
        c2, wm, w1, w2, temperature = y[:5]
        fluid, loss, drive, r1e_sq = forces(y)
        bearings = friction_torque(wm, p.motor_friction, p.motor_viscous) + friction_torque(
            w1, p.pump_friction, p.pump_viscous
        )
        dw = (drive - fluid - bearings) / (p.J_motor + p.J1)
        brake = LOAD if turning else fluid
        dw2 = (fluid - friction_torque(w2, p.turbine_friction, p.turbine_viscous) - brake) / p.J2 if turning else 0.0
        current = motor.stator_current(
            wm, p.motor_voltage, p.motor_frequency, p.motor_pole_pairs, p.Rs, p.Rr, p.Ls, p.Lr, p.Lm
        )
        return [
            coupling.fluid_acceleration(c2, w1, w2, r1e_sq, p.r2, p.Phi, p.L),
            dw,
            dw,
            dw2,
            thermal.oil_temperature_rate(
                temperature, loss, p.heat_capacity, p.cooling_conductance, p.ambient_temperature
            ),
            0.0,
            drive * wm,
            brake * w2,
            loss,
            0.0,
            relay.heating_rate(y[10], current, p.relay_current, relay_tau),
        ]

    def breakaway(t, y, turning):
        return LOAD - abs(forces(y)[0])

    breakaway.terminal = True
    breakaway.direction = -1
    y0 = np.zeros(11)
    y0[4], y0[5] = p.ambient_temperature, p.fill
    held = solve_ivp(
        rhs,
        (0.0, DURATION),
        y0,
        method="RK45",
        rtol=RTOL,
        atol=ATOL,
        args=(False,),
        events=breakaway,
        dense_output=True,
    )
    t_break = held.t[-1]
    turning = solve_ivp(
        rhs, (t_break, DURATION), held.y[:, -1], method="RK45", rtol=RTOL, atol=ATOL, args=(True,), dense_output=True
    )
    before = TIMES <= t_break
    return np.concatenate([held.sol(TIMES[before])[3], turning.sol(TIMES[~before])[3]]) * 30 / np.pi


def ours(rtol=RTOL, shafts="rigid"):
    run = simulate("runup", duration=DURATION, brake_torque=LOAD, rtol=rtol, atol=ATOL, shafts=shafts)
    return run["turbine_speed_rpm"]


def timed(function, *args):
    start = time.perf_counter()
    function(*args)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    params = make_parameters(brake_torque=LOAD)
    reference = simulate("runup", duration=DURATION, brake_torque=LOAD, rtol=1e-12, atol=1e-12)["turbine_speed_rpm"]
    error_ours = np.max(np.abs(ours() - reference))
    error_base = np.max(np.abs(baseline(params) - reference))
    error_compliant = np.max(np.abs(ours(shafts="compliant") - reference))
    ours_times, base_times, compliant_times = [], [], []
    for _ in range(args.repeats):
        ours_times.append(timed(ours))
        base_times.append(timed(baseline, params))
        compliant_times.append(timed(ours, RTOL, "compliant"))
    ours_median, base_median = statistics.median(ours_times), statistics.median(base_times)
    compliant_median = statistics.median(compliant_times)
    print(f"simulate('runup', duration=10, brake_torque=26.6), {args.repeats} repeats each, interleaved")
    print(f"  load average {' '.join(f'{load:.2f}' for load in os.getloadavg())}")
    print(f"  model (numba DOPRI5)        median {1e3 * ours_median:8.2f} ms   max |error| {error_ours:.2e} rpm")
    print(f"  plain solve_ivp RK45 Python median {1e3 * base_median:8.2f} ms   max |error| {error_base:.2e} rpm")
    print(
        f"  model, compliant shafts     median {1e3 * compliant_median:8.2f} ms   off rigid {error_compliant:.2e} rpm"
    )
    print(f"  speed-up {base_median / ours_median:.1f}x; compliant {base_median / compliant_median:.1f}x")


if __name__ == "__main__":
    main()
