"""Draw ``assets/modes.png``: speeds and torques of the six built-in scenarios.

    python -m pip install -e '.[docs]' && python assets/make_figures.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from model import BUILTIN_NAMES, load_scenario, simulate  # noqa: E402

HERE = Path(__file__).parent


def main():
    figure, axes = plt.subplots(2, 3, figsize=(15, 8), sharex=False, constrained_layout=True)
    for ax, name in zip(axes.flat, BUILTIN_NAMES, strict=True):
        result = simulate(name)
        t = result["time_s"]
        for column, label in (("motor_speed_rpm", "motor"), ("pump_speed_rpm", "pump"),
                              ("turbine_speed_rpm", "turbine")):
            ax.plot(t, result[column], label=f"n {label}")
        ax.set_ylabel("speed [rpm]")
        ax.set_xlabel("time [s]")
        torque = ax.twinx()
        torque.plot(t, result["pump_torque_Nm"], "k--", lw=1, label="M_P")
        torque.plot(t, result["turbine_torque_Nm"], "r-", lw=1.5, label="M_T")
        torque.set_ylabel("torque [N m]")
        for event in result.events:
            if event["source"] == "scenario":
                ax.axvline(event["time_s"], color="0.6", lw=0.8, ls=":")
        ax.set_title(load_scenario(name).title, fontsize=10)
        if name == BUILTIN_NAMES[0]:
            lines = ax.get_lines()[:3] + torque.get_lines()
            ax.legend(lines, [line.get_label() for line in lines], loc="center right", fontsize=8)
    figure.savefig(HERE / "modes.png", dpi=80)


if __name__ == "__main__":
    main()
