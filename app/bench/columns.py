"""What a page receives of a run: its columns in the schema's units, the units it may show them in, the
plots a projector shows, and the run's events; the same for the figures (``plots.py``), the page and the
tests."""

from model.compare import COMPARED
from model.schema import RPM

PLOTTED = ("time_s", *COMPARED, "slip", "motor_current_A")
"""The columns the run plots draw: every channel a recording is compared on, the slip and the motor's current."""
ENERGY_SPLIT = (
    ("energy_brake_J", "figures.brake_work", "#8c564b"),
    ("energy_hydraulic_loss_J", "figures.hydraulic_loss", "#9467bd"),
    ("energy_clutch_loss_J", "figures.clutch_loss", "#bcbd22"),
    ("energy_friction_loss_J", "figures.friction_loss", "#7f7f7f"),
    ("energy_shafts_J", "figures.shaft_energy", "#c49c94"),
    ("energy_kinetic_J", "figures.kinetic_energy", "#aec7e8"),
)
"""Where the energy goes, stacked: (column, legend's catalogue key, colour)."""
ENERGY_IN = "energy_in_J"
"""Motor work plus the kinetic and spring energy at the start: what the stack adds up to while energy closes."""
SHAFT_ENERGY = "energy_shafts_J"
"""The compliant shafts' share: the energy in their twist and what their damping has lost."""
STACKED = tuple(column for column, _, _ in ENERGY_SPLIT)
SENT = (*PLOTTED, "fill", "fluid_torque_Nm", "hydraulic_loss_W", *STACKED, ENERGY_IN)
"""The columns a page receives: the plotted ones, and what the energy plot, the power flow, the schematic and
the operating point show."""
UNITS = {"speed": {"rpm": 1.0, "rad/s": 1.0 / RPM}, "torque": {"N m": 1.0, "daN m": 0.1}}
"""Unit kind -> {unit: factor from the schema's unit}."""
DEFAULT_UNITS = {"speed": "rpm", "torque": "N m"}
PRESENTED = {"braking": ("speeds", "torques", "temperature"), "locked_start": ("speeds", "torques")}
"""The run plots a projector shows for a mode (``presentation mode``); the others show ``PRESENTED_ELSE``."""
PRESENTED_ELSE = ("speeds", "torques")
BENCH_STATE = ("motor_on", "clutch_engaged", "brake_locked", "plug_melted", "relay_tripped")
"""What the schematic shows of the bench's discrete state."""


def run_data(result=None, columns=SENT):
    """``columns`` of a model Result or a dict of columns (empty without one), ``ENERGY_IN`` computed."""
    if result is None:
        return {name: [] for name in columns}
    derived = {
        ENERGY_IN: lambda: result["energy_motor_J"] + result["energy_kinetic_J"][0] + result["energy_spring_J"][0],
        SHAFT_ENERGY: lambda: result["energy_spring_J"] + result["energy_damping_loss_J"],
    }
    return {name: derived[name]() if name in derived else result[name] for name in columns}


def event_data(events):
    """A run's logged events: when, the mark's label (its catalogue key, and a setting's changes, which keep
    their identifiers in every language), and the bench state after each (for the schematic)."""
    return {
        "time_s": [event["time_s"] for event in events],
        "word": [event["label"].id for event in events],
        "changes": [event["label"].values.get("changes", "") for event in events],
        **{name: [event["modes"][name] for event in events] for name in BENCH_STATE},
    }
