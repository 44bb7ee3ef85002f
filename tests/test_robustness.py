"""No valid input hangs or crashes the simulator.

Random parameter sets across the ranges that ``python -m model params`` publishes, in every built-in
mode: each run either ends with finite values and its energy balance closed to 0.05 %, within a few
seconds, or is refused with a one-line message that names a parameter.  The cases the random search
first found are kept as named tests beside it.
"""

import math
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from model import ModelInputError, simulate
from model.parameters import SELECTORS, describe, parameter_names

MODES = ("mode1", "mode2", "mode3", "mode4", "braking", "runup", "locked_start")
WALL_LIMIT_S = 10.0
"""Generous for a loaded machine: the step budget refuses a stiff bench in well under a second here."""
ENERGY_TOLERANCE = 5e-4
DERIVED = {"r1": ("r2", 0.05, 0.95), "J_flywheel": ("J2", 0.0, 0.99), "Lm": ("Ls", 0.5, 0.999)}
"""Parameters drawn as a share of another, so that most draws keep the rules between values."""


@pytest.fixture(scope="module", autouse=True)
def compiled():
    """The bench compiled (or loaded from its cache) before any run is timed."""
    simulate("runup", duration=0.1)


def _number(name):
    low, high = describe(name)["min"], describe(name)["max"]
    if name == "motor_pole_pairs":
        return st.integers(int(low), int(high)).map(float)
    if low > 0.0 and high / low > 100.0:  # wide ranges: every decade equally likely
        return st.floats(math.log(low), math.log(high)).map(lambda x: min(high, max(low, math.exp(x))))
    return st.floats(low, high)


@st.composite
def parameter_sets(draw):
    values = {name: draw(_number(name)) for name in parameter_names() if name not in DERIVED and name not in SELECTORS}
    values.update({name: draw(st.sampled_from(describe(name)["choices"])) for name in SELECTORS})
    if values["coupling"] == "rigid" and draw(st.integers(0, 3)):
        values["coupling"] = "fluid"  # most modes start the shafts apart, which a rigid shaft refuses
    values["Ls"] = values["Lr"] = min(values["Ls"], values["Lr"])
    for name, (base, low, high) in DERIVED.items():
        share = draw(st.floats(low, high)) * values[base]
        values[name] = min(describe(name)["max"], max(describe(name)["min"], share))
    return values


def outcome(mode, values):
    """``"ran"`` after the checks of a finished run, or the message of a refusal."""
    start = time.perf_counter()
    try:
        result = simulate(mode, **values)
    except ModelInputError as refusal:
        message = str(refusal)
        assert "\n" not in message, message
        assert any(name in message for name in parameter_names()), f"names no parameter: {message}"
        return message
    finally:
        assert time.perf_counter() - start < WALL_LIMIT_S, f"{mode} took {time.perf_counter() - start:.1f} s"
    for name, column in result.columns.items():
        if name == "motor_current_A" and values.get("motor_model") == "constant":
            assert np.isnan(column[result["motor_torque_Nm"] != 0.0]).all(), "a constant motor has no circuit"
        elif name != "slip":  # slip is undefined, NaN, while the pump stands still
            assert np.isfinite(column).all(), f"{mode}: {name} is not finite"
    energies = ("energy_motor_J", "energy_brake_J", "energy_hydraulic_loss_J", "energy_kinetic_J")
    scale = max(float(np.max(np.abs(result[name]))) for name in energies)
    residual = float(np.max(np.abs(result.energy_residual())))
    assert residual <= ENERGY_TOLERANCE * scale + 1e-9, f"{mode}: energy residual {residual:g} J of {scale:g} J"
    return "ran"


@settings(
    max_examples=1000, derandomize=True, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow]
)
@given(mode=st.sampled_from(MODES), values=parameter_sets())
def test_every_valid_input_runs_or_is_refused_by_name(mode, values):
    outcome(mode, values)


@pytest.mark.parametrize(
    "values",
    [
        {"motor_frequency": 1.0, "motor_pole_pairs": 12.0},  # motor stiffness near 1e7 1/s
        {"J_motor": 1e-4, "Rr": 1e-3, "motor_frequency": 2.0, "motor_pole_pairs": 12.0},
    ],
)
def test_a_stiff_motor_is_refused_at_once_naming_what_to_change(values):
    start = time.perf_counter()
    with pytest.raises(
        ModelInputError,
        match=r"too stiff to simulate at t = .* s: the motor has a time constant "
        r"of .* raise J_motor",
    ):
        simulate("runup", **values)
    assert time.perf_counter() - start < WALL_LIMIT_S


def test_a_tiny_pump_inertia_behind_a_strong_clutch_runs():
    assert outcome("mode1", {"J1": 1.2e-4, "clutch_capacity": 4500.0}) == "ran"


def test_a_breakaway_and_restick_inside_one_step_is_seen():
    held = simulate("runup", brake_torque=1000.0, sample_interval=1e-4, duration=1.0)
    peak = float(held["fluid_torque_Nm"].max())
    for margin in (1e-3, 1e-5):  # the fluid torque tops the brake's by this much, for about a millisecond
        result = simulate("runup", brake_torque=peak - margin, duration=1.0)
        labels = [event["label"] for event in result.events if event["action"] == "brake"]
        assert labels == ["turbine turning", "turbine held"], (margin, labels)
    assert [e for e in simulate("runup", brake_torque=peak + 1e-3, duration=1.0).events if e["action"] == "brake"] == []


@pytest.mark.parametrize("mode", ["mode1", "mode2"])
def test_a_constant_torque_motor_with_nothing_to_drive_stops_at_its_synchronous_speed(mode):
    result = simulate(mode, motor_model="constant", duration=0.9)
    assert result["motor_speed_rpm"].max() <= 1500.0 + 1e-9
    assert result["motor_speed_rpm"][-1] == pytest.approx(1500.0, abs=1.0)


def test_modes_1_and_2_start_the_motor_at_its_own_no_load_speed():
    result = simulate("mode2", motor_pole_pairs=3.0, duration=0.5)
    assert result["motor_speed_rpm"][0] == pytest.approx(1000.0)
    assert abs(result["motor_torque_Nm"][0]) < 1e-9, "not braking at 1500 rpm, above its synchronous speed"


def test_pole_pairs_are_whole():
    with pytest.raises(ModelInputError, match="motor_pole_pairs = 2.5 must be a whole number"):
        simulate("runup", motor_pole_pairs=2.5)
