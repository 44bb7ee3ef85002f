"""No valid input hangs or crashes the simulator.

Random parameter sets across the ranges that ``python -m model params`` publishes, in every built-in
mode: each run either ends with finite values and its energy balance closed to what the integrator's
tolerances allow, within a few seconds, or is refused with a one-line message that names a parameter.  The
cases the random search first found are kept as named tests beside it.  The draws are numpy's, each from its
own seed: hypothesis spent some 20 ms drawing each set, a fifth of the time of 1000 runs.
"""

import inspect
import math
import time

import numpy as np
import pytest

from model import ModelInputError, simulate
from model.parameters import SELECTORS, describe, parameter_names
from model.scenario import BUILTIN_NAMES, load_scenario

WALL_LIMIT_S = 10.0
"""Generous for a loaded machine: the step budget refuses a stiff bench in well under a second here."""
DRAWS = 400
"""Random runs, each drawn from its own seed.  The plug's draining oil left out of the energy balance failed
11 runs of 1000: a fault so rare is met in 400 with a probability of 0.98."""
LONGEST_S = 6.0
"""Random runs end by then [s]: every mode's scripted actions are over by 4 s, and with random parameters
what follows from them nearly always comes sooner (of 1000 runs, 43 melted the plug and 150 tripped the
relay by 6 s, against 45 and 154 in the modes' full lengths, up to 40 s, in 60 % of the time)."""
DERIVED = {"r1": ("r2", 0.05, 0.95), "J_flywheel": ("J2", 0.0, 0.99), "Lm": ("Ls", 0.5, 0.999)}
"""Parameters drawn as a share of another, so that most draws keep the rules between values."""
RIPPLES = ("motor_ripple", "load_ripple")
RIPPLE_ONE_IN = 4
"""Each ripple is drawn in one run of four and is 0 in the others: up to 500 Hz, it holds the integrator to
steps of a fraction of its period, and a run takes several times as long."""
AT_AN_END_ONE_IN = 10
"""A number is one end of its range in one draw of ten: there the bench degenerates (no oil, no clutch, no
flywheel, no cooling), as a uniform draw would never find."""
RTOL, ATOL = (inspect.signature(simulate).parameters[name].default for name in ("rtol", "atol"))
ENERGIES = (
    "energy_motor_J",
    "energy_brake_J",
    "energy_hydraulic_loss_J",
    "energy_clutch_loss_J",
    "energy_friction_loss_J",
    "energy_damping_loss_J",
    "energy_kinetic_J",
    "energy_spring_J",
)
"""The terms of ``Result.energy_residual``."""
STEPS_OF_ERROR = 50
"""Steps' worth of local error the energy balance may gather over a run: the worst of 1000 runs gathered 13
(a 6 mJ run of mode 3); the clutch's loss 0.1 % short fails 40 runs of the 400."""


@pytest.fixture(scope="module", autouse=True)
def compiled():
    """The bench compiled (or loaded from its cache) before any run is timed."""
    simulate("runup", duration=0.1)


def _number(rng, name):
    low, high = describe(name)["min"], describe(name)["max"]
    if rng.integers(AT_AN_END_ONE_IN) == 0:
        return float(rng.choice([low, high]))
    if name == "motor_pole_pairs":
        return float(rng.integers(int(low), int(high) + 1))
    if low > 0.0 and high / low > 100.0:  # wide ranges: every decade equally likely
        return min(high, max(low, math.exp(rng.uniform(math.log(low), math.log(high)))))
    return float(rng.uniform(low, high))


def draw(index):
    """The mode and parameter set of random run ``index``, the same on every machine."""
    rng = np.random.default_rng([20260101, index])
    mode = str(rng.choice(BUILTIN_NAMES))
    values = {name: _number(rng, name) for name in parameter_names() if name not in DERIVED and name not in SELECTORS}
    values.update({name: str(rng.choice(describe(name)["choices"])) for name in SELECTORS})
    if values["coupling"] == "rigid" and rng.integers(4):
        values["coupling"] = "fluid"  # most modes start the shafts apart, which a rigid shaft refuses
    values["Ls"] = values["Lr"] = min(values["Ls"], values["Lr"])
    for name, (base, low, high) in DERIVED.items():
        share = rng.uniform(low, high) * values[base]
        values[name] = min(describe(name)["max"], max(describe(name)["min"], share))
    for name in RIPPLES:
        if rng.integers(RIPPLE_ONE_IN):
            values[name] = 0.0
    return mode, values


def energy_tolerance(result):
    """What the integrator's error control lets the energy balance miss by [J].

    A step is accepted when each state's error is about ``ATOL + RTOL |y|`` at most, the energies' in
    joules, and the kinetic energy's follows from the speeds' to the same relative tolerance; a run's
    steps add their errors, STEPS_OF_ERROR of them here.  ATOL sets the floor: a micro-joule run closes its
    balance to some 1e-8 J, not to a share of its energy.
    """
    return STEPS_OF_ERROR * sum(ATOL + RTOL * float(np.max(np.abs(result[name]))) for name in ENERGIES)


def outcome(mode, values, duration=None):
    """``"ran"`` after the checks of a finished run (``duration`` [s] long, by default the mode's), or the
    message of a refusal."""
    start = time.perf_counter()
    try:
        result = simulate(mode, duration=duration, **values)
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
    residual = float(np.max(np.abs(result.energy_residual())))
    tolerance = energy_tolerance(result)
    assert residual <= tolerance, f"{mode}: energy residual {residual:g} J, more than {tolerance:g} J"
    return "ran"


@pytest.mark.parametrize("index", range(DRAWS))
def test_every_valid_input_runs_or_is_refused_by_name(index):
    mode, values = draw(index)
    outcome(mode, values, min(LONGEST_S, load_scenario(mode).duration))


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
