"""Bad input gets a clear error that names the field and its valid range."""

import re

import pytest

from model import ModelInputError, Simulator, simulate
from model.scenario import read_scenario_file

GOOD = """
duration = 2.0
[initial]
motor = "on"
clutch = "engaged"
brake = "released"
[[events]]
time = 0.5
action = "brake_lock"
"""


def scenario_file(tmp_path, text):
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    "overrides, pattern",
    [
        ({"J1": -0.1}, r"J1 = -0.1 is outside its valid range \[0.0001, 100\] kg m\^2"),
        ({"J_motor": -1}, r"J_motor .* outside its valid range"),
        ({"fill": 1.2}, r"fill = 1.2 is outside its valid range \[0, 1\]"),
        ({"fill": -0.01}, r"fill = -0.01 is outside"),
        ({"r1": 0.2}, r"r1 = 0.2 m must be smaller than r2 = 0.135 m"),
        ({"r1": 0.135}, r"r1 = 0.135 m must be smaller than r2"),
        ({"flil": 0.5}, r"unknown parameter 'flil'; known: rho, r1"),
        ({"fill": "lots"}, r"fill must be a number in \[0, 1\], not 'lots'"),
        ({"fill": float("nan")}, r"fill = nan is outside"),
        ({"motor_model": "diesel"}, r"motor_model = 'diesel' is not valid; motor_model must be one of 'induction'"),
        ({"J_flywheel": 0.5}, r"J_flywheel = 0.5 kg m\^2 must be smaller than J2 = 0.35"),
    ],
)
def test_bad_parameters(overrides, pattern):
    with pytest.raises(ModelInputError, match=pattern):
        simulate("runup", duration=0.1, **overrides)


def test_good_scenario_file_runs(tmp_path):
    result = simulate(scenario_file(tmp_path, GOOD))
    assert [e["label"] for e in result.events if e["source"] == "scenario"] == ["brake lock"]


@pytest.mark.parametrize(
    "change, pattern",
    [
        (
            ('action = "brake_lock"', 'action = "brake_smash"'),
            r"events\[0\].action 'brake_smash' is not a known action; actions: motor_on",
        ),
        (("time = 0.5", "time = -1"), r"events\[0\].time = -1 is outside its valid range \[0, 3600\] s"),
        (("time = 0.5", 'time = "soon"'), r"events\[0\].time must be a number"),
        (("duration = 2.0", "duration = 0"), r"duration must be positive"),
        (("duration = 2.0", ""), r"duration is missing"),
        (('motor = "on"', 'motor = "maybe"'), r"initial.motor must be one of 'on', 'off', not 'maybe'"),
        (('motor = "on"', 'motor = "on"\nspeed = 3'), r"initial.speed is not a known field"),
        (("duration = 2.0", "duration = 2.0\ncolour = 1"), r"colour is not a known scenario field"),
        (
            ("duration = 2.0", "duration = 2.0\n[parameters]\nfill = 3"),
            r"parameters: fill = 3 is outside its valid range \[0, 1\]",
        ),
        (('action = "brake_lock"', 'action = "set"\nJ2 = 1.0'), r"events\[0\].J2 cannot change during a run"),
        (('action = "brake_lock"', 'action = "set"'), r"action 'set' needs at least one parameter"),
        (('action = "brake_lock"', 'action = "brake_lock"\nfill = 0.5'), r"action 'brake_lock' takes no values"),
        (("[[events]]", "[initial.x]"), r"initial"),
        (("duration = 2.0", "duration = 2.0 ="), r"case.toml is not valid TOML"),
    ],
)
def test_bad_scenarios(tmp_path, change, pattern):
    with pytest.raises(ModelInputError, match=pattern):
        read_scenario_file(scenario_file(tmp_path, GOOD.replace(*change)))


def test_events_out_of_order(tmp_path):
    text = GOOD + '\n[[events]]\ntime = 0.2\naction = "brake_release"\n'
    with pytest.raises(
        ModelInputError,
        match=re.escape("events[1].time = 0.2 s is earlier than events[0].time = 0.5 s: events must be in time order"),
    ):
        read_scenario_file(scenario_file(tmp_path, text))


def test_unknown_scenario_and_missing_file(tmp_path):
    with pytest.raises(ModelInputError, match="unknown scenario 'mode9'"):
        simulate("mode9")
    with pytest.raises(ModelInputError, match="cannot read scenario file"):
        simulate(tmp_path / "absent.toml")


def test_bad_action_at_run_time_leaves_the_bench_unchanged():
    simulator = Simulator("runup")
    simulator.advance(1.0)
    before = simulator.state
    with pytest.raises(ModelInputError, match="unknown action 'explode'"):
        simulator.apply("explode")
    with pytest.raises(ModelInputError, match="rho cannot change during a run"):
        simulator.apply("set", rho=900.0)
    for choice in ({"coupling": "rigid"}, {"characteristic": "example"}):
        with pytest.raises(ModelInputError, match=f"{next(iter(choice))} cannot change during a run"):
            simulator.apply("set", **choice)
    with pytest.raises(ModelInputError, match="brake_torque = -5 is outside"):
        simulator.apply("set", brake_torque=-5)
    assert simulator.state == before


@pytest.mark.parametrize(
    "options, pattern",
    [
        ({"method": "rk4"}, "method must be one of adaptive, paper"),
        ({"sample_interval": 0}, r"sample_interval must be a number in \(0, 10\]"),
        ({"duration": -1}, r"duration must be a number"),
    ],
)
def test_bad_run_options(options, pattern):
    with pytest.raises(ModelInputError, match=pattern):
        simulate("runup", **options)


def test_over_fill_warns():
    result = simulate("runup", duration=0.1, fill=0.9)
    assert any("fill 90 % is above the 80 % maximum" in warning for warning in result.warnings)
    assert not simulate("runup", duration=0.1).warnings
