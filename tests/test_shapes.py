"""The curve shapes the paper reports in its section 5."""

import numpy as np
import pytest

from model import load_scenario, simulate


def event_time(scenario, action):
    return next(event.time for event in load_scenario(scenario).events if event.action == action)


def window(result, start, stop):
    t = result["time_s"]
    return (t >= start) & (t < stop)


@pytest.mark.parametrize("mode", ["mode1", "mode3"])
def test_blocked_start_rises_holds_falls_settles(mode):
    result = simulate(mode)
    torque = result["turbine_torque_Nm"]
    released = event_time(mode, "brake_release")
    blocked = window(result, released - 2.0, released)
    assert np.all(result["turbine_speed_rpm"][result["time_s"] < released] == 0.0)
    held = torque[blocked]
    assert held.mean() > 2.5 * result.parameters["brake_torque"], "M_T rises to the stall torque"
    assert np.ptp(held) < 0.01 * held.mean(), "M_T holds while the turbine is blocked"
    after = torque[window(result, released, released + 1.0)]
    assert np.all(np.diff(after) < 1e-6), "M_T falls after the release"
    assert after[-1] < 0.6 * held.mean()
    assert torque[-1] == pytest.approx(result.parameters["brake_torque"], rel=1e-3), "and settles at the load"


@pytest.mark.parametrize("mode", ["mode2", "mode4"])
def test_free_start_peaks_falls_settles(mode):
    result = simulate(mode)
    torque = result["turbine_torque_Nm"]
    start = load_scenario(mode).events[-1].time
    after = window(result, start, result["time_s"][-1] + 1)
    peak_index = np.argmax(np.where(after, torque, -np.inf))
    load = result.parameters["brake_torque"]
    assert torque[peak_index] > 1.8 * load, "M_T grows to a peak"
    falling = torque[peak_index : peak_index + 100]
    assert np.all(np.diff(falling) < 1e-6), "then decreases"
    assert torque[-1] == pytest.approx(load, rel=1e-3), "then settles at the load"
    assert np.ptp(torque[-50:]) < 1e-3 * load


def test_braking_stops_the_turbine_and_settles_at_the_braking_torque():
    result = simulate("braking")
    locked = event_time("braking", "brake_lock")
    t, speed, torque = result["time_s"], result["turbine_speed_rpm"], result["turbine_torque_Nm"]
    before = t < locked
    assert np.all(speed[before] > 1300.0) and np.ptp(torque[before]) < 1e-6
    braking = window(result, locked, locked + 1.0)
    assert np.all(np.diff(speed[braking]) <= 0.0), "the turbine speed falls"
    assert speed[-1] == 0.0, "to zero"
    assert torque[-1] > 3 * torque[0], "while M_T rises"
    assert torque[-1] == pytest.approx(result["brake_torque_Nm"][-1], rel=1e-9), "to the braking torque"
    assert np.ptp(torque[-100:]) < 1e-3 * torque[-1], "and settles"
