"""Draw ``assets/modes.png`` (speeds and torques of the built-in scenarios) and
``assets/characteristics.png`` (the paper's characteristic beside the example table).

    python -m pip install -e '.[docs]' && python assets/make_figures.py
"""

from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from model import BUILTIN_NAMES, characteristic, load_scenario, make_parameters, simulate  # noqa: E402

HERE = Path(__file__).parent
CHARACTERISTICS = {"paper": "paper's loop (L = 2)", "example": "table 'example' (derived)"}


def modes():
    rows = -(-len(BUILTIN_NAMES) // 4)
    figure, axes = plt.subplots(rows, 4, figsize=(19, 4 * rows), sharex=False, constrained_layout=True)
    for ax in axes.flat[len(BUILTIN_NAMES) :]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, BUILTIN_NAMES, strict=False):
        result = simulate(name)
        t = result["time_s"]
        for column, label in (
            ("motor_speed_rpm", "motor"),
            ("pump_speed_rpm", "pump"),
            ("turbine_speed_rpm", "turbine"),
        ):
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


def characteristics():
    figure, (steady, start) = plt.subplots(1, 2, figsize=(13, 4.5), constrained_layout=True)
    slips = np.linspace(0.0, 1.0, 201)
    current = start.twinx()
    for (name, label), colour in zip(CHARACTERISTICS.items(), ("k", "tab:blue"), strict=True):
        curve = characteristic(make_parameters(characteristic=name), pump_speed_rpm=1436.0, slips=slips)
        steady.plot(curve["slip"], curve["torque_Nm"], color=colour, label=label)
        run = simulate("locked_start", characteristic=name, duration=120.0, sample_interval=0.1)
        start.plot(run["time_s"], run["motor_speed_rpm"], color=colour, label=f"motor speed, {label}")
        current.plot(run["time_s"], run["motor_current_A"], color=colour, ls="--", label=f"current, {label}")
        for event in run.events:
            if event["label"] == "relay tripped":
                start.axvline(event["time_s"], color=colour, lw=0.8, ls=":")
    steady.axhline(26.6, color="0.6", lw=0.8, ls=":")
    steady.set(xlabel="slip [-]", ylabel="steady torque [N m]", title="Steady characteristic at 1436 rpm, 80 % fill")
    steady.legend(fontsize=9)
    start.set(
        xlabel="time [s]",
        ylabel="motor speed [rpm]",
        title="Locked start: motor speed (solid), current (dashed), relay trip (dotted)",
    )
    current.set_ylabel("motor current [A]")
    figure.savefig(HERE / "characteristics.png", dpi=80)


if __name__ == "__main__":
    modes()
    characteristics()
