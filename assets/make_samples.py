"""Write the sample recordings in assets/: SYNTHETIC, made by the simulator with hidden parameters and noise.

    python assets/make_samples.py

``synthetic-braking.csv`` is written as a European recorder would: semicolons,
decimal commas, a units row, torques in daN m.  ``synthetic-mode2-ms.csv`` as a
real-time analyzer export: a metadata preamble, time in ms, units in brackets.
Neither is a measurement.
"""

from pathlib import Path

import numpy as np

from model import simulate

HERE = Path(__file__).parent
HIDDEN = {"L": 2.3, "Phi": 0.28, "J2": 0.38, "fill": 0.78}
"""The parameters the samples were made with, for checking a fit against."""
NOISE = {"speed_rpm": 2.0, "torque_Nm": 0.4}


def noisy(result, columns, rng):
    out = {}
    for column in columns:
        sigma = NOISE["speed_rpm"] if column.endswith("_rpm") else NOISE["torque_Nm"]
        out[column] = result[column] + rng.normal(0.0, sigma, len(result))
    return out


def braking(rng):
    result = simulate("braking", sample_interval=0.01, **HIDDEN)
    keep = result["time_s"] >= 0.5  # the recorder was started half a second into the run
    columns = ("motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm", "pump_torque_Nm", "turbine_torque_Nm")
    values = noisy(result, columns, rng)
    lines = ["Time;Motor speed;Pump speed;Turbine speed;M_P;M_T", "s;rpm;rpm;rpm;daNm;daNm"]
    for i in np.flatnonzero(keep):
        cells = [result["time_s"][i] - 0.5, *(values[c][i] * (0.1 if c.endswith("Nm") else 1.0) for c in columns)]
        lines.append(";".join(f"{v:.4f}".replace(".", ",") for v in cells))
    (HERE / "synthetic-braking.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")


def mode2(rng):
    result = simulate("mode2", sample_interval=0.005, **HIDDEN)
    columns = ("pump_speed_rpm", "turbine_speed_rpm", "pump_torque_Nm", "turbine_torque_Nm")
    values = noisy(result, columns, rng)
    lines = [
        "# SYNTHETIC recording: made by the fluid-coupling simulator with hidden parameters and sensor noise",
        "Recorder,Real-time analyzer (bench item 12)",
        "Test,Start-up mode 2",
        "Sample rate,200 Hz",
        "",
        "Time [ms],Pump speed [rpm],Turbine speed [rpm],Pump torque [N.m],Turbine torque [N.m]",
    ]
    for i in range(len(result)):
        cells = [1000.0 * result["time_s"][i], *(values[c][i] for c in columns)]
        lines.append(",".join(f"{v:.3f}" for v in cells))
    (HERE / "synthetic-mode2-ms.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")


def main():
    rng = np.random.default_rng(2014)
    braking(rng)
    mode2(rng)


if __name__ == "__main__":
    main()
