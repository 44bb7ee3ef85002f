"""Time ``frequency_response`` for 200 frequencies against the bare linear algebra of its matrices.

The baseline solves ``(j w I - A) x = B`` frequency by frequency with NumPy for the same ``A, B, C, D``
(``response.linearised``, computed once), so the ratio is what the linearisation, the operating point
and the table cost over that.  Both are timed in this one process, interleaved; the medians, their ratio
and the load average are printed.  The budget is 50 ms for 200 frequencies (issue 21).

    python benchmarks/bench_response.py [--repeats N]
"""

import argparse
import os
import statistics
import time

import numpy as np

from model import frequency_response, make_parameters
from model.response import linearised

FREQUENCIES = np.logspace(-2, 2, 200)


def bare(a, b, c, d):
    """The transfer at ``FREQUENCIES``, one solve per frequency."""
    eye = np.eye(a.shape[0])
    return [(c @ np.linalg.solve(2j * np.pi * f * eye - a, b)).item() + d for f in FREQUENCIES]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    args = parser.parse_args()
    frequency_response(frequencies=FREQUENCIES)  # compile and import outside the timing
    matrices = linearised(make_parameters(), "motor_torque", "turbine_speed_rpm")
    ours, base = [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        frequency_response(frequencies=FREQUENCIES)
        ours.append(time.perf_counter() - start)
        start = time.perf_counter()
        bare(*matrices)
        base.append(time.perf_counter() - start)
    load = os.getloadavg()[0]
    ours_median, base_median = statistics.median(ours), statistics.median(base)
    print(f"frequency_response, 200 frequencies, {args.repeats} repeats each, interleaved (load average {load:.2f})")
    print(f"  model.frequency_response        median {1e3 * ours_median:7.2f} ms   (budget 50 ms)")
    print(f"  a NumPy solve per frequency     median {1e3 * base_median:7.2f} ms")
    print(f"  ratio {ours_median / base_median:.2f}x")


if __name__ == "__main__":
    main()
