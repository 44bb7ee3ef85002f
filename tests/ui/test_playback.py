"""The browser plays what the server computed: nothing is sent while it plays, and acting mid-run is exact."""

import dataclasses

import numpy as np
import pytest

from app.bench.state import scenario_for
from model import simulate
from model.scenario import Event
from tests.ui.conftest import LIVE, column, live, named, wait_for_data

COUNT_SENT = """
window.__sent = [];
const NativeWebSocket = window.WebSocket;
window.WebSocket = class extends NativeWebSocket {
  send(data) { window.__sent.push(typeof data === "string" ? data : "<binary>"); return super.send(data); }
};
"""
PLOTTED = ("turbine_speed_rpm", "pump_speed_rpm", "turbine_torque_Nm", "fluid_velocity_m_s")


def with_events(mode, *events):
    base = scenario_for(mode)
    return dataclasses.replace(base, events=tuple(sorted((*base.events, *events), key=lambda e: e.time)))


def live_rows(page):
    return page.evaluate(f"() => {LIVE}.data.time_s.length")


def event_time(page, key, changes=""):
    """When the run's event ``key`` (its catalogue key, with a setting's ``changes``) happened [s]."""
    return page.evaluate(
        f"""() => {{ const events = {named("run_events")}.data;
      return events.time_s[Array.from(events.word).findIndex((word, index) =>
        word === '{key}' && events.changes[index] === '{changes}')]; }}"""
    )


def play_to_the_end(page, rows):
    page.wait_for_function(f"() => {LIVE}.data.time_s.length === {rows}", timeout=30_000)
    page.get_by_text("Finished", exact=True).wait_for()


def watch_what_is_shown(page):
    """From now on, keep a copy of the curves as shown at the moment a run arrives from the server."""
    copies = ", ".join(f"'{name}': Array.from({live(name)}.data.{name})" for name in PLOTTED)
    page.evaluate(f"""() => {{ {named("run_rows")}.change.connect(() => {{
      window.__shown = {{ {copies}, time_s: Array.from({LIVE}.data.time_s) }}; }}); }}""")


def assert_shown_equals(page, expected, shown_before):
    """The browser's curves are the run of ``expected``; rows shown before acting did not change."""
    for name in PLOTTED:
        values = np.array(column(page, name))
        scale = max(1.0, float(np.max(np.abs(expected[name]))))
        assert len(values) == len(expected)
        np.testing.assert_allclose(values, expected[name], rtol=0, atol=1e-5 * scale)
        np.testing.assert_array_equal(values[: len(shown_before[name])], shown_before[name])


def test_playing_sends_the_server_nothing(page, server):
    page.add_init_script(COUNT_SENT)
    page.goto(server)
    wait_for_data(page)
    page.get_by_role("button", name="Play", exact=True).click()
    page.wait_for_function(f"() => {LIVE}.data.time_s.length > 30")
    sent, rows = page.evaluate("() => window.__sent.length"), live_rows(page)
    page.wait_for_function(f"() => {LIVE}.data.time_s.length > {rows + 150}")
    assert page.evaluate("() => window.__sent.length") == sent, page.evaluate("() => window.__sent")


def test_a_bench_button_mid_run_acts_exactly_at_its_time(dashboard):
    dashboard.get_by_label("Mode").select_option("Run-up")
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    # At twice real time the click may come 3.8 s late and the turbine still be seen to stop before the end.
    dashboard.get_by_label("Playback speed [× real time]").fill("2")
    dashboard.get_by_label("Playback speed [× real time]").press("Enter")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 200")
    watch_what_is_shown(dashboard)
    dashboard.get_by_role("button", name="Brake lock").click()
    play_to_the_end(dashboard, 1001)
    shown = dashboard.evaluate("() => window.__shown")
    acted = event_time(dashboard, "event.brake_lock")
    assert shown["time_s"][-1] <= acted + 1e-9 and acted > 2.0, "nothing was shown past the action"
    assert_shown_equals(dashboard, simulate(with_events("runup", Event(acted, "brake_lock"))), shown)
    # The locked brake stops the turbine within 0.29 s of the lock.
    times, turbine = np.array(column(dashboard, "time_s")), np.array(column(dashboard, "turbine_speed_rpm"))
    assert times[-1] >= acted + 0.3, "the click came too late to see the turbine stop"
    assert np.all(np.diff(turbine[times >= acted]) <= 0.0) and np.all(turbine[times >= acted + 0.3] == 0.0)


@pytest.mark.smoke
def test_a_live_change_mid_run_acts_exactly_at_the_browsers_time(dashboard):
    dashboard.get_by_label("Mode").select_option("Run-up")
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    dashboard.get_by_label("Playback speed [× real time]").fill("3")
    dashboard.get_by_label("Playback speed [× real time]").press("Enter")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 300")
    brake = dashboard.get_by_label("Brake torque [N·m]", exact=True)
    watch_what_is_shown(dashboard)
    brake.fill("15")
    brake.press("Enter")
    play_to_the_end(dashboard, 1001)
    shown = dashboard.evaluate("() => window.__shown")
    acted = event_time(dashboard, "event.set", "brake_torque = 15")
    assert shown["time_s"][-1] <= acted + 1e-9, "nothing was shown past the change"
    expected = simulate(with_events("runup", Event(acted, "set", {"brake_torque": 15.0})))
    assert_shown_equals(dashboard, expected, shown)
    assert abs(column(dashboard, "turbine_torque_Nm")[-1] - 15.0) < 0.05


def test_pause_holds_and_play_resumes(dashboard):
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 50")
    dashboard.get_by_role("button", name="Pause", exact=True).click()
    dashboard.get_by_text("Paused", exact=True).wait_for()
    paused = live_rows(dashboard)
    dashboard.wait_for_timeout(300)  # a window in which nothing may grow
    assert live_rows(dashboard) == paused
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > {paused + 20}")
    dashboard.get_by_role("button", name="Reset", exact=True).click()
    dashboard.get_by_text("Ready", exact=True).wait_for()
    assert live_rows(dashboard) == 1


def test_the_manual_bench_is_computed_ahead_as_it_plays(dashboard):
    dashboard.get_by_label("Mode").select_option("Manual bench")
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length === 1")
    dashboard.get_by_label("Playback speed [× real time]").fill("10")
    dashboard.get_by_label("Playback speed [× real time]").press("Enter")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.get_by_role("button", name="Motor on").click()
    dashboard.get_by_role("button", name="Clutch engage").click()
    # Past the first 60-s horizon: the server computed the next stretch before the browser got there.
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.at(-1) > 75", timeout=30_000)
    speeds = column(dashboard, "pump_speed_rpm")
    assert speeds[-1] > 1400.0
    times = np.array(column(dashboard, "time_s"))
    assert np.all(np.diff(times) > 0) and np.allclose(np.diff(times), 0.05)
