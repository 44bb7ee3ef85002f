"""Time a 3-parameter fit (L, Phi, J2) to a noisy 10-s run-up recording.

    python benchmarks/bench_fit.py [--repeats N]

The recording is simulated with known parameters, sampled at 100 Hz, with
3 rpm and 0.5 N m of Gaussian sensor noise; every fit starts from the defaults.
"""

import argparse
import statistics
import time

import numpy as np

from model import simulate
from model.fit import fit
from model.importer import Recording

TRUTH = {"L": 2.4, "Phi": 0.26, "J2": 0.42}
NOISE = {"pump_speed_rpm": 3.0, "turbine_speed_rpm": 3.0, "pump_torque_Nm": 0.5, "turbine_torque_Nm": 0.5}


def recording(seed):
    result = simulate("runup", duration=10.0, sample_interval=0.01, **TRUTH)
    rng = np.random.default_rng(seed)
    columns = {"time_s": result["time_s"]}
    columns.update({c: result[c] + rng.normal(0.0, s, len(result)) for c, s in NOISE.items()})
    return Recording(columns, {c: c for c in columns}, [])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    fit(recording(0), "runup", list(TRUTH))
    times, errors, evaluations = [], [], []
    for seed in range(args.repeats):
        data = recording(seed)
        start = time.perf_counter()
        result = fit(data, "runup", list(TRUTH))
        times.append(time.perf_counter() - start)
        evaluations.append(result.evaluations)
        errors.append(max(abs(result.values[n] / v - 1.0) for n, v in TRUTH.items()))
    print(f"3-parameter fit to a 10-s recording, {args.repeats} noisy recordings:")
    print(f"  median {statistics.median(times):.3f} s, max {max(times):.3f} s   (budget 5 s)")
    print(f"  median {statistics.median(evaluations):.0f} simulations; worst parameter error {100 * max(errors):.2f} %")


if __name__ == "__main__":
    main()
