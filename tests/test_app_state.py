"""The dashboard's state driven directly, without a browser."""

import io

import numpy as np
import pandas as pd
import pytest

from app.state import MAX_TICK, BenchSession
from model import simulate
from model.schema import REQUIRED_COLUMNS


class Clock:
    """A wall clock the test moves by hand."""

    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    return Clock()


@pytest.fixture
def session(clock):
    return BenchSession(clock=clock)


def play_for(session, clock, seconds, step=0.05):
    rows = 0
    for _ in range(round(seconds / step)):
        clock.now += step
        chunk = session.tick()
        rows += len(chunk) if chunk is not None else 0
    return rows


def test_opens_on_a_ready_default_run(session):
    expected = simulate("braking", sample_interval=0.01)
    assert session.mode == "Braking" and session.status == "finished"
    np.testing.assert_allclose(session.run["turbine_torque_Nm"], expected["turbine_torque_Nm"])
    assert session.error == "" and session.warnings == []


def test_play_streams_in_scaled_real_time(session, clock):
    session.play()
    assert session.status == "playing" and session.time == 0.0
    rows = play_for(session, clock, 1.0)
    assert session.time == pytest.approx(1.0) and rows == 100
    session.playback = 4.0
    play_for(session, clock, 0.5)
    assert session.time == pytest.approx(3.0)
    clock.now += 60.0
    session.tick()
    assert session.time == pytest.approx(3.0 + 4.0 * MAX_TICK), "a stalled browser does not cause a burst"


def test_pause_stops_and_play_resumes(session, clock):
    session.play()
    play_for(session, clock, 0.5)
    session.pause()
    clock.now += 5.0
    assert session.tick() is None and session.time == pytest.approx(0.5)
    session.play()
    play_for(session, clock, 0.5)
    assert session.time == pytest.approx(1.0)


def test_run_finishes_at_the_scenario_end(session, clock):
    session.playback = 10.0
    session.play()
    play_for(session, clock, 1.0)
    assert session.status == "finished" and session.time == pytest.approx(6.0)
    assert len(session.run) == 601
    assert session.run["turbine_speed_rpm"][-1] == 0.0


def test_parameter_change_recomputes_and_keeps_a_ghost(session):
    before = session.run
    session.fill_percent = 60.0
    assert session.status == "finished"
    expected = simulate("braking", fill=0.6, sample_interval=0.01)
    np.testing.assert_allclose(session.run["turbine_torque_Nm"], expected["turbine_torque_Nm"])
    np.testing.assert_allclose(session.ghost["turbine_torque_Nm"], before["turbine_torque_Nm"])
    assert session.run["turbine_torque_Nm"][-1] < before["turbine_torque_Nm"][-1]


@pytest.mark.parametrize("field, value, message", [
    ("fill_percent", 150.0, "Oil fill = 150.0 is outside its valid range [0, 100] %"),
    ("fill_percent", -5.0, "Oil fill = -5.0 is outside its valid range [0, 100] %"),
    ("J1", -1.0, "J1 = -1.0 is outside its valid range [0.0001, 100] kg m^2"),
    ("J2", 0.1, "J_flywheel = 0.25 kg m^2 must be smaller than J2 = 0.1 kg m^2"),
    ("brake_torque", -3.0, "Brake torque = -3.0 is outside its valid range [0, 10000] N m"),
    ("playback", 20.0, "Playback speed = 20.0 is outside its valid range [0.1, 10] x"),
])
def test_bad_input_gets_a_message_and_keeps_the_last_good_run(session, field, value, message):
    good = getattr(session, field)
    revision = session.revision
    run = session.run["turbine_torque_Nm"].copy()
    setattr(session, field, value)
    assert message in session.error
    assert getattr(session, field) == good
    assert session.revision == revision
    np.testing.assert_array_equal(session.run["turbine_torque_Nm"], run)


def test_over_fill_is_a_warning(session):
    session.fill_percent = 90.0
    assert any("fill 90 % is above the 80 % maximum" in warning for warning in session.warnings)
    session.fill_percent = 80.0
    assert session.warnings == []


def test_bench_actions_act_at_the_present_time(clock):
    session = BenchSession(clock=clock, mode="Run-up")
    session.play()
    play_for(session, clock, 3.0)
    session.act("brake_lock")
    play_for(session, clock, 1.5)
    held = [e for e in session.run.events if e["label"] == "turbine held"]
    user = [e for e in session.run.events if e["source"] == "user"]
    assert user[0]["action"] == "brake_lock" and user[0]["time_s"] == pytest.approx(3.0)
    assert held and held[0]["time_s"] > 3.0
    assert session.run["turbine_speed_rpm"][-1] == 0.0
    assert session.bench["brake_locked"] == 1


def test_live_brake_torque_change_while_playing(clock):
    session = BenchSession(clock=clock, mode="Run-up")
    session.playback = 10.0
    session.play()
    play_for(session, clock, 0.3)
    session.brake_torque = 15.0
    assert session.status == "playing"
    play_for(session, clock, 1.0)
    assert session.status == "finished"
    assert session.run["turbine_torque_Nm"][-1] == pytest.approx(15.0, rel=1e-3)


def test_inertia_change_while_playing_recomputes(session, clock):
    session.play()
    play_for(session, clock, 0.5)
    session.J1 = 0.08
    assert session.status == "finished" and len(session.run) == 601


def test_manual_bench_replays_its_actions_on_recompute(clock):
    session = BenchSession(clock=clock, mode="Manual bench")
    assert session.status == "paused" and session.time == 0.0
    session.play()
    session.act("motor_on")
    play_for(session, clock, 1.0)
    session.act("clutch_engage")
    play_for(session, clock, 2.0)
    session.pause()
    pump_before = session.run["pump_speed_rpm"][-1]
    session.fill_percent = 50.0
    assert session.status == "paused" and session.time == pytest.approx(3.0)
    assert [e["action"] for e in session.run.events if e["source"] == "scenario"] == ["motor_on", "clutch_engage"]
    assert session.run["pump_speed_rpm"][-1] > 1000.0 and session.run["pump_speed_rpm"][-1] != pump_before


def test_csv_download_is_the_schema(session):
    frame = pd.read_csv(io.StringIO(session.csv()))
    assert tuple(frame.columns[:len(REQUIRED_COLUMNS)]) == REQUIRED_COLUMNS
    assert len(frame) == len(session.run) and session.csv_filename() == "braking-run.csv"


def test_mode_change_and_reset(session):
    session.mode = "Mode 2"
    assert session.status == "finished" and session.run.scenario == "mode2"
    assert session.ghost.scenario == "braking"
    session.reset()
    assert session.status == "ready" and session.time == 0.0 and len(session.run) == 1


def test_acting_on_a_finished_run_explains(session):
    session.act("motor_off")
    assert "finished" in session.error


def test_characteristic_has_the_operating_point(session):
    curve, point, pump_rpm = session.characteristic()
    assert pump_rpm == pytest.approx(1089, abs=1)
    assert point["slip"] == 1.0
    assert point["torque_Nm"] == pytest.approx(np.interp(1.0, curve["slip"], curve["torque_Nm"]), rel=1e-6)


def test_rejected_url_values_are_reported(session):
    session.reject_url({"fill": "lots"})
    assert "fill = 'lots'" in session.error
