"""The dashboard's state driven directly, without a browser: the session computes, the test plays."""

import contextlib
import dataclasses
import io
import signal

import numpy as np
import pandas as pd
import pytest
from scipy.integrate import cumulative_trapezoid

from app.bench.state import CHECKPOINT_INTERVAL, MANUAL_HORIZON, BenchSession, scenario_for
from app.i18n import render
from app.widgets import Controls
from model import characteristic, relay, simulate
from model.scenario import Event
from model.schema import REQUIRED_COLUMNS, RPM

RTOL = 1e-6
"""The integrator's relative tolerance: acting mid-run stops a step at the action, a run from scratch does not."""


def with_events(mode, *events):
    base = scenario_for(mode)
    return dataclasses.replace(base, events=tuple(sorted((*base.events, *events), key=lambda e: e.time)))


def assert_run_matches(run, expected, column="turbine_speed_rpm", scale=None):
    assert len(run) == len(expected)
    scale = scale or max(1.0, float(np.max(np.abs(expected[column]))))
    np.testing.assert_allclose(run[column], expected[column], rtol=0, atol=RTOL * scale * 10)


@pytest.fixture
def session():
    return BenchSession()


def test_opens_on_the_whole_default_run(session):
    expected = simulate("braking", sample_interval=0.01)
    assert session.mode == "braking" and session.status == "finished" and session.keep_until is None
    np.testing.assert_array_equal(session.run["turbine_torque_Nm"], expected["turbine_torque_Nm"])
    assert session.error == "" and session.warnings == [] and session.time == 6.0


def test_the_browser_reports_its_playback(session):
    revision = session.revision
    session.play(0.0)
    assert session.status == "playing" and session.time == 0.0
    session.pause(2.5)
    assert session.status == "paused" and session.time == 2.5
    session.play(2.5)
    session.finish()
    assert session.status == "finished" and session.time == 6.0
    assert session.revision == revision, "playing costs the server no new run"


def test_acting_mid_run_equals_a_scenario_with_that_event():
    session = BenchSession(mode="runup")
    before = session.run
    session.play(0.0)
    session.act("brake_lock", 3.0)
    assert session.keep_until == 3.0 and session.status == "playing" and session.error == ""
    expected = simulate(with_events("runup", Event(3.0, "brake_lock")))
    assert_run_matches(session.run, expected)
    shown = before["time_s"] <= 3.0
    np.testing.assert_allclose(
        session.run["turbine_speed_rpm"][shown], before["turbine_speed_rpm"][shown], rtol=RTOL, atol=1e-6
    )
    user = [e for e in session.run.events if e["source"] == "user"]
    held = [e for e in session.run.events if e["label"] == "turbine held"]
    assert [(e["action"], e["time_s"]) for e in user] == [("brake_lock", 3.0)]
    assert held and held[0]["time_s"] > 3.0 and session.run["turbine_speed_rpm"][-1] == 0.0


def test_a_live_change_waits_for_the_browsers_time_then_acts_there():
    session = BenchSession(mode="runup")
    session.play(0.0)
    hold, revision = session.hold, session.revision
    session.brake_torque = 15.0
    assert session.hold == hold + 1 and session.revision == revision, "nothing is computed before the time"
    session.held("playing", 0.3)
    assert session.keep_until == 0.3 and session.status == "playing"
    expected = simulate(with_events("runup", Event(0.3, "set", {"brake_torque": 15.0})))
    assert_run_matches(session.run, expected)
    assert session.run["turbine_torque_Nm"][-1] == pytest.approx(15.0, rel=1e-3)


def test_a_change_held_by_a_paused_browser_recomputes_the_whole_run():
    session = BenchSession(mode="runup")
    session.play(0.0)
    session.fill_percent = 60.0
    session.held("paused", 1.2)
    assert session.status == "finished" and session.keep_until is None
    assert_run_matches(session.run, simulate("runup", fill=0.6))


def pump_momentum_error(run, j1):
    """How far the pump's speeds miss (J_motor + J1) dw/dt = M_motor - M_fluid - M_bearings of the stuck
    motor-and-pump body, integrated from the run's torques, as a share of the largest change of speed; each
    bearing's friction is ``b w + M_c tanh(w / 0.1)``."""
    time, speed, p = run["time_s"], run["pump_speed_rpm"] / RPM, run.parameters
    bearings = sum(
        p[f"{body}_viscous"] * speed + p[f"{body}_friction"] * np.tanh(speed / 0.1) for body in ("motor", "pump")
    )
    rate = (run["motor_torque_Nm"] - run["fluid_torque_Nm"] - bearings) / (p["J_motor"] + j1)
    predicted = speed[0] + cumulative_trapezoid(rate, time, initial=0.0)
    assert np.all(run["motor_speed_rpm"] == run["pump_speed_rpm"]), "the clutch stays stuck"
    return np.max(np.abs(speed - predicted)) / np.max(np.abs(speed - speed[0]))


def test_an_inertia_change_while_playing_recomputes_the_run_with_it(session):
    """J1 is not live: the browser is asked where it is, then the whole run is computed anew with the new J1."""
    session.play(0.0)
    before, hold, revision = session.run, session.hold, session.revision
    assert pump_momentum_error(before, 0.06) < 1e-3
    session.J1 = 0.08
    assert session.hold == hold + 1 and session.revision == revision, "nothing is computed before the time"
    session.held("playing", 0.5)
    assert session.status == "finished" and session.revision == revision + 1
    assert session.run.parameters["J1"] == 0.08 and session.keep_until is None
    # The pump slows after the brake locks as the new inertia says, not as the old one did.
    assert pump_momentum_error(session.run, 0.08) < 1e-3
    assert pump_momentum_error(session.run, 0.06) > 0.1
    assert_run_matches(session.run, simulate("braking", J1=0.08), "pump_speed_rpm")
    assert session.ghost, "the browser keeps what it showed as the ghost"


def test_parameter_change_recomputes_and_keeps_a_ghost(session):
    before = session.run
    session.fill_percent = 60.0
    assert session.status == "finished" and session.keep_until is None
    np.testing.assert_array_equal(session.run["turbine_torque_Nm"], simulate("braking", fill=0.6)["turbine_torque_Nm"])
    assert session.ghost
    assert session.run["turbine_torque_Nm"][-1] < before["turbine_torque_Nm"][-1]


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("fill_percent", 150.0, "Oil fill = 150.0 is outside its valid range [0, 100] %"),
        ("fill_percent", -5.0, "Oil fill = -5.0 is outside its valid range [0, 100] %"),
        ("fill_percent", float("nan"), "Oil fill = nan is outside its valid range [0, 100] %"),
        ("J1", -1.0, "J1, pump side = -1.0 is outside its valid range [0.0001, 100] kg·m²"),
        ("J2", 0.1, "J_flywheel = 0.25 kg m^2 must be smaller than J2 = 0.1 kg m^2"),
        ("brake_torque", -3.0, "Brake torque = -3.0 is outside its valid range [0, 10000] N·m"),
        ("playback", 20.0, "Playback speed = 20.0 is outside its valid range [0.1, 10] × real time"),
    ],
)
def test_bad_input_gets_a_message_and_keeps_the_last_good_run(session, field, value, message):
    good = getattr(session, field)
    revision = session.revision
    run = session.run["turbine_torque_Nm"].copy()
    setattr(session, field, value)
    assert message in session.error
    assert getattr(session, field) == good
    assert session.revision == revision
    np.testing.assert_array_equal(session.run["turbine_torque_Nm"], run)


@pytest.mark.parametrize("time", [-1.0, 7.0, float("nan"), "soon", None, True])
def test_a_bad_playback_time_is_refused_with_a_message(session, time):
    session.play(0.0)
    session.act("brake_release", time)
    assert "playback time" in session.error and "is outside the run [0, 6] s" in session.error
    assert session.user_actions == 0


def test_over_fill_is_a_warning(session):
    session.fill_percent = 90.0
    assert any("fill 90 % is above the 80 % maximum" in warning for warning in session.warnings)
    session.fill_percent = 80.0
    assert session.warnings == []


def test_a_refused_live_change_leaves_the_run_and_says_why():
    session = BenchSession(mode="manual")
    session.play(0.0)
    for action in ("motor_on", "clutch_engage", "brake_lock"):
        session.act(action, 0.0)
    tripped = next(e["time_s"] for e in session.run.events if e["label"] == "relay tripped")
    run = session.run
    session.act("motor_on", tripped + 1.0)
    assert "the overload relay tripped and is still hot" in session.error
    assert session.user_actions == 3 and session.keep_until == tripped + 1.0
    kept = len(run)
    np.testing.assert_allclose(session.run["relay_thermal_state"][:kept], run["relay_thermal_state"], rtol=RTOL)


def test_manual_bench_is_computed_a_horizon_ahead_and_extended():
    session = BenchSession(mode="manual")
    assert session.status == "paused" and session.time == 0.0 and session.computed_until == MANUAL_HORIZON
    session.play(0.0)
    session.act("motor_on", 0.0)
    session.act("clutch_engage", 1.0)
    assert session.computed_until == 1.0 + MANUAL_HORIZON
    session.extend(55.0)
    assert session.keep_until == 1.0 + MANUAL_HORIZON and session.computed_until == 55.0 + MANUAL_HORIZON
    session.act("brake_lock", 2.5 * CHECKPOINT_INTERVAL + 0.3)
    expected = simulate(
        with_events(
            "manual",
            Event(0.0, "motor_on"),
            Event(1.0, "clutch_engage"),
            Event(2.5 * CHECKPOINT_INTERVAL + 0.3, "brake_lock"),
        ),
        duration=session.computed_until,
        sample_interval=0.05,
    )
    assert_run_matches(session.run, expected, "pump_speed_rpm")
    assert session.run["turbine_speed_rpm"][-1] == 0.0


BROWSER_TIME = 0.05000000000186446
"""A playback time a browser reported (a clock's rounding past the first manual sample): the server once
computed for ever on it."""


@contextlib.contextmanager
def within(seconds):
    """Fails, instead of hanging, if the block takes more than ``seconds``."""

    def interrupt(*_):
        raise TimeoutError(f"still computing after {seconds} s")

    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_a_manual_run_goes_on_from_a_time_just_past_a_sample():
    session = BenchSession(mode="manual")
    session.play(0.0)
    with within(20):
        session.extend(BROWSER_TIME)
        assert session.computed_until == pytest.approx(BROWSER_TIME + MANUAL_HORIZON, abs=1e-9)
        session.act("motor_on", BROWSER_TIME)
        session.fill_percent = 60.0  # recomputes, replaying the action at its time
    expected = simulate(
        with_events("manual", Event(BROWSER_TIME, "motor_on")),
        duration=session.computed_until,
        sample_interval=0.05,
        fill=0.6,
    )
    assert_run_matches(session.run, expected, "motor_speed_rpm")
    assert session.run["motor_speed_rpm"][-1] > 1400.0


def test_manual_bench_replays_its_actions_on_recompute():
    session = BenchSession(mode="manual")
    session.play(0.0)
    session.act("motor_on", 0.0)
    session.act("clutch_engage", 1.0)
    session.pause(3.0)
    pump_before = session.run.until(3.0)["pump_speed_rpm"][-1]
    session.fill_percent = 50.0
    assert session.status == "paused" and session.time == 3.0
    assert [e["action"] for e in session.run.events if e["source"] == "scenario"] == ["motor_on", "clutch_engage"]
    pump_after = session.run.until(3.0)["pump_speed_rpm"][-1]
    assert pump_after > 1000.0 and pump_after != pump_before


def test_reset_and_replay_forget_the_actions(session):
    session.play(0.0)
    session.act("brake_release", 2.0)
    assert session.user_actions == 1
    session.finish()
    revision = session.revision
    session.play(6.0)
    assert session.user_actions == 0 and session.revision == revision + 1 and session.status == "playing"
    assert session.keep_until is None and session.time == 0.0 and not session.ghost
    np.testing.assert_array_equal(session.run["turbine_speed_rpm"], simulate("braking")["turbine_speed_rpm"])
    session.reset()
    assert session.status == "ready" and session.revision == revision + 1, "nothing to recompute"


def test_csv_download_is_the_run_as_far_as_played(session):
    frame = pd.read_csv(io.StringIO(session.csv()))
    assert tuple(frame.columns[: len(REQUIRED_COLUMNS)]) == REQUIRED_COLUMNS
    assert len(frame) == len(session.run) == 601 and session.csv_filename() == "braking-run.csv"
    session.play(0.0)
    session.pause(2.0)
    assert len(pd.read_csv(io.StringIO(session.csv()))) == 201


def test_mode_change(session):
    session.mode = "mode2"
    assert session.status == "finished" and session.run.scenario == "mode2"
    assert session.ghost


def test_acting_on_a_finished_run_explains(session):
    session.act("motor_off", 6.0)
    assert "finished" in session.error


def test_characteristic_scales_with_the_pump_speed_squared(session):
    slips = np.linspace(0.0, 1.0, 11)
    curve = session.steady_curves(slips)
    at_stall = characteristic(pump_speed_rpm=1089.0, slips=slips)
    np.testing.assert_allclose(curve["torque_Nm"] * (1089.0 / 1000.0) ** 2, at_stall["torque_Nm"], rtol=1e-12)


def test_a_link_is_checked_value_by_value():
    session = BenchSession.from_link(
        {"mode": "Run-up", "fill_percent": "60", "J1": "lots", "playback": "1e999", "torque_unit": "kN"},
        names={"fill_percent": "fill", "playback": "speed"},
    )
    assert session.mode == "runup" and session.fill_percent == 60.0 and session.J1 == 0.06
    assert session.error == (
        "The link holds values that could not be used: J1 = 'lots' is not a number; "
        "speed = '1e999' is outside its valid range [0.1, 10] × real time; "
        "torque_unit = 'kN' is not one of N m, daN m"
    )
    np.testing.assert_array_equal(session.run["turbine_speed_rpm"], simulate("runup", fill=0.6)["turbine_speed_rpm"])


def test_a_link_breaking_a_rule_between_values_keeps_the_defaults():
    session = BenchSession.from_link({"J2": "0.1", "speed_unit": "rad/s"})
    assert session.J2 == 0.35 and session.speed_unit == "rad/s"
    assert "J_flywheel = 0.25 kg m^2 must be smaller than J2 = 0.1 kg m^2" in session.error


def test_an_input_that_does_nothing_in_the_set_up_is_disabled_saying_why_in_the_pages_language():
    state = BenchSession()
    controls = Controls(state=state)
    box, slider = controls.widgets["motor_torque"]
    assert state.motor_model == "induction"
    assert box.disabled and slider.disabled and "constant-torque motor only" in box.description
    state.motor_model = "constant"
    assert not box.disabled and not slider.disabled and box.description is None
    state.motor_model = "induction"
    controls.relabel("fr")
    assert box.disabled and "moteur à couple constant" in box.description


def test_the_loss_coefficient_is_disabled_under_a_table_which_truly_ignores_it():
    state = BenchSession()
    controls = Controls(state=state)
    box, slider = controls.widgets["L"]
    assert not box.disabled and box.description is None, "the paper's loop uses L"
    state.characteristic = "example"
    assert box.disabled and slider.disabled and "paper's loop only" in box.description
    # What makes it right: under the table, L changes nothing in the run.
    runs = [simulate("braking", characteristic="example", L=value) for value in (1.0, 4.0)]
    np.testing.assert_array_equal(runs[0]["turbine_torque_Nm"], runs[1]["turbine_torque_Nm"])


def test_a_rigid_shaft_turns_pump_and_turbine_as_one():
    session = BenchSession(mode="runup")
    fluid = session.run
    assert np.max(np.abs(fluid["pump_speed_rpm"] - fluid["turbine_speed_rpm"])) > 100.0, "the coupling slips"
    session.coupling = "rigid"
    run = session.run
    assert session.error == "" and run.parameters["coupling"] == "rigid"
    np.testing.assert_allclose(run["turbine_speed_rpm"], run["pump_speed_rpm"], rtol=0, atol=1e-6)
    assert run["pump_speed_rpm"].max() > 1000.0, "and they run up"
    expected = simulate("runup", coupling="rigid", sample_interval=0.01)
    for name in ("pump_speed_rpm", "turbine_speed_rpm", "motor_current_A"):
        np.testing.assert_array_equal(run[name], expected[name])


def test_the_coupling_chosen_while_playing_recomputes_the_whole_run():
    """The coupling is not live (model.parameters.is_live): the whole run is computed anew with it."""
    session = BenchSession(mode="runup")
    session.play(0.0)
    session.coupling = "rigid"
    session.held("playing", 3.0)
    assert session.error == "" and session.status == "finished" and session.keep_until is None
    np.testing.assert_array_equal(
        session.run["turbine_speed_rpm"], simulate("runup", coupling="rigid")["turbine_speed_rpm"]
    )


def test_a_rigid_shaft_under_a_steady_start_is_refused_saying_why():
    """Braking starts in steady running, the coupling slipping, which no rigid shaft can: the model refuses it,
    and the dashboard says so in its own words, in the page's language."""
    session = BenchSession()
    before = session.run
    session.coupling = "rigid"
    assert session.coupling == "fluid" and session.run is before, "the last good run stays"
    assert session.error.startswith("Braking starts the pump and the turbine at different speeds (or in steady running")
    assert "arbre rigide" in render(session.error, "fr")
    session.mode = "runup"
    session.coupling = "rigid"
    session.mode = "braking"
    assert session.mode == "runup" and session.coupling == "rigid" and "rigid shaft" in session.error
    assert session.run.parameters["coupling"] == "rigid"
    linked = BenchSession.from_link({"mode": "braking", "coupling": "rigid"})
    assert linked.mode == "braking" and linked.coupling == "fluid" and "rigid shaft" in linked.error


def relay_trips(run):
    return "event.relay_tripped" in [event["label"].id for event in run.events]


def test_the_relay_class_decides_whether_a_long_overload_trips():
    """The locked start holds the turbine for 40 s: the motor draws several times its rated current."""
    session = BenchSession(mode="locked_start")
    assert session.relay_class == "10" and session.trip_current == relay.trip_current(7.8)
    expected = simulate("locked_start", relay_class="10", sample_interval=0.01)
    assert relay_trips(session.run) and relay_trips(expected)
    np.testing.assert_array_equal(session.run["motor_current_A"], expected["motor_current_A"])
    assert np.nanmax(expected["motor_current_A"]) > 2 * session.trip_current, "overloaded"
    session.relay_class = "off"
    assert session.error == "" and session.trip_current is None
    expected = simulate("locked_start", relay_class="off", sample_interval=0.01)
    assert not relay_trips(session.run) and not relay_trips(expected)
    np.testing.assert_array_equal(session.run["motor_current_A"], expected["motor_current_A"])
    assert np.all(expected["motor_current_A"][expected["time_s"] > 30.0] > session.run.parameters["relay_current"])


def test_the_relay_class_is_disabled_with_the_constant_torque_motor_which_truly_ignores_it():
    state = BenchSession(mode="locked_start")
    controls = Controls(state=state)
    (choice,) = controls.widgets["relay_class"]
    assert not choice.disabled and choice.description is None
    state.motor_model = "constant"
    assert choice.disabled and "no current" in choice.description
    assert not state.has_current and state.trip_current is None
    running = state.run["motor_speed_rpm"] > 0.0
    assert running.any() and np.all(np.isnan(state.run["motor_current_A"][running])), "no current to draw"
    runs = [simulate("locked_start", motor_model="constant", relay_class=name) for name in ("10", "off")]
    np.testing.assert_array_equal(runs[0]["motor_speed_rpm"], runs[1]["motor_speed_rpm"])
    assert not relay_trips(runs[0])
