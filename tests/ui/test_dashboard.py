"""The dashboard in headless Chromium against a real server."""

import json
import math

import numpy as np
import pandas as pd
import pytest
from playwright.sync_api import expect

from model import frequency_response, relay, simulate
from model.parameters import describe
from model.schema import REQUIRED_COLUMNS
from tests.ui.conftest import ALL_MODELS, LIVE, column, ghost_column, live, named, wait_for_data

TORQUES = live("turbine_torque_Nm")


def rows(page):
    return page.evaluate(f"() => {LIVE}.data.time_s.length")


@pytest.mark.smoke
def test_page_loads_on_a_ready_default(dashboard):
    expect(dashboard.get_by_label("Mode")).to_have_value("Braking")
    options = dashboard.get_by_label("Mode").locator("option").all_inner_texts()
    assert options == [
        "Mode 1",
        "Mode 2",
        "Mode 3",
        "Mode 4",
        "Braking",
        "Run-up",
        "Locked start",
        "Vibration",
        "Backwards",
        "Manual bench",
    ]
    for label in (
        "Oil fill [%]",
        "J1, pump side [kg·m²]",
        "J2, turbine side with flywheel [kg·m²]",
        "Motor",
        "Motor torque, constant [N·m]",
        "Brake torque [N·m]",
        "Playback speed [× real time]",
    ):
        expect(dashboard.get_by_label(label, exact=True)).to_be_visible()
    for name in ("Play", "Pause", "Reset"):
        expect(dashboard.get_by_role("button", name=name, exact=True)).to_be_visible()
    assert rows(dashboard) == 601
    assert column(dashboard, "turbine_speed_rpm")[-1] == 0.0
    expect(dashboard.get_by_text("Motor on · clutch engaged · brake locked · plug intact")).to_be_visible()


@pytest.mark.smoke
def test_braking_play_streams_until_the_turbine_is_locked(dashboard):
    dashboard.get_by_label("Mode").select_option("Braking")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 20 && {LIVE}.data.time_s.length < 300")
    first = rows(dashboard)
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > {first + 20}")  # the data grow while playing
    dashboard.wait_for_function(
        f"() => {{ const s = {LIVE}.data.turbine_speed_rpm; return s.length > 150 && s[s.length - 1] === 0; }}",
        timeout=15_000,
    )
    speeds = column(dashboard, "turbine_speed_rpm")
    assert speeds[0] > 1300.0 and speeds[-1] == 0.0
    expect(dashboard.get_by_text("Playing", exact=False).first).to_be_visible()


@pytest.mark.smoke
def test_changing_the_fill_recomputes_the_curves(dashboard):
    before = column(dashboard, "turbine_torque_Nm")
    fill = dashboard.get_by_label("Oil fill [%]", exact=True)
    fill.fill("60")
    fill.press("Enter")
    dashboard.wait_for_function(
        f"() => {TORQUES}.data.turbine_torque_Nm[{TORQUES}.data.turbine_torque_Nm.length - 1] !== {before[-1]}"
    )
    after = column(dashboard, "turbine_torque_Nm")
    expected = simulate("braking", fill=0.6)["turbine_torque_Nm"]
    assert len(after) == len(expected) and abs(after[-1] - expected[-1]) < 1e-6
    assert after[-1] < before[-1], "less oil, less stall torque"
    assert ghost_column(dashboard, "turbine_torque_Nm")[-1] == before[-1], "the previous run stays as a ghost"


@pytest.mark.smoke
def test_bench_buttons_act_mid_run(dashboard):
    dashboard.get_by_label("Mode").select_option("Run-up")
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 150 && {LIVE}.data.time_s.length < 400")
    dashboard.get_by_role("button", name="Brake lock").click()
    dashboard.wait_for_function(
        f"() => {{ const s = {LIVE}.data.turbine_speed_rpm; return s.length > 200 && s[s.length - 1] === 0; }}"
    )
    speeds = column(dashboard, "turbine_speed_rpm")
    assert max(speeds) > 500.0, "the turbine ran before the brake locked it"
    labels = dashboard.evaluate(f"() => Array.from({named('events')}.data.label)")
    assert "brake lock" in labels and "turbine held" in labels
    expect(dashboard.get_by_text("brake locked", exact=False).first).to_be_visible()


def test_csv_download_holds_the_schema(dashboard, tmp_path):
    with dashboard.expect_download() as download:
        dashboard.get_by_role("button", name="Download run (CSV)").click()
    path = tmp_path / "run.csv"
    download.value.save_as(path)
    frame = pd.read_csv(path)
    assert tuple(frame.columns[: len(REQUIRED_COLUMNS)]) == REQUIRED_COLUMNS
    assert len(frame) == 601 and download.value.suggested_filename == "braking-run.csv"


def test_url_with_parameters_opens_that_setup(page, server):
    """An old link, with the mode's display label, opens the setup and is rewritten with stable identifiers."""
    page.goto(server + "?mode=Run-up&fill=60.0&brake_torque=20.0")
    wait_for_data(page)
    expect(page.get_by_label("Mode")).to_have_value("Run-up")
    page.wait_for_function("() => new URLSearchParams(window.location.search).get('mode') === 'runup'")
    expect(page.get_by_label("Oil fill [%]", exact=True)).to_have_value("60")
    expect(page.get_by_label("Brake torque [N·m]", exact=True)).to_have_value("20")
    page.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    assert abs(column(page, "turbine_torque_Nm")[-1] - 20.0) < 0.05


def test_changing_a_control_updates_the_url(dashboard):
    dashboard.get_by_label("Mode").select_option("Mode 2")
    dashboard.wait_for_function("() => new URLSearchParams(window.location.search).get('mode') === 'mode2'")


def test_invalid_value_shows_a_message(dashboard):
    fill = dashboard.get_by_label("Oil fill [%]", exact=True)
    fill.fill("150")
    fill.press("Enter")
    expect(dashboard.get_by_text("Oil fill = 150")).to_be_visible()
    expect(dashboard.get_by_text("is outside its valid range [0, 100] %")).to_be_visible()
    expect(fill).to_have_value("80")
    assert rows(dashboard) == 601, "the last good run stays"


def test_bad_url_value_shows_a_message(page, server):
    page.goto(server + "?fill=abc")
    wait_for_data(page)
    expect(page.get_by_text("could not be used", exact=False)).to_be_visible()


DRAWN = f"""() => {ALL_MODELS}.filter((m) => m.type === 'GlyphRenderer' && m.tags.length > 0
    && m.data_source.data[m.glyph.y.field].length > 0).map((renderer) => {{
  const figure = {ALL_MODELS}.find((m) => m.type === 'Figure' && m.renderers.includes(renderer));
  return {{kind: renderer.tags[0], field: renderer.glyph.y.field, data: Array.from(renderer.data_source.data[
             renderer.glyph.y.field]), drawn: Array.from(window.Bokeh.index.find_one(renderer).glyph.y),
           range: [figure.y_range.start, figure.y_range.end], figure: figure.name}}; }})"""
"""Every unit-scaled line that has data: its column, the values its glyph draws, and its plot's y range."""


def test_unit_toggles_scale_the_drawn_lines_and_axes_not_the_data(dashboard):
    torques = column(dashboard, "turbine_torque_Nm")
    dashboard.get_by_role("button", name="daN·m").click()
    dashboard.get_by_role("button", name="rad/s").click()
    labels = f"() => {ALL_MODELS}.filter((m) => m.type === 'LinearAxis').map((m) => m.axis_label)"
    dashboard.wait_for_function(f"() => ({labels})().includes('torque [daN·m]')")
    dashboard.wait_for_function(f"() => ({labels})().includes('speed [rad/s]')")
    factors = {"torque": 0.1, "speed": math.pi / 30.0}  # 1 daN m = 10 N m; 1 rpm = 2 pi / 60 rad/s
    scaled = f"""() => ({DRAWN})().every((line) => line.drawn.every((y, i) =>
      Math.abs(y - line.data[i] * {json.dumps(factors)}[line.kind]) <= 1e-9 * Math.max(1, Math.abs(y))))"""
    dashboard.wait_for_function(scaled)
    lines = dashboard.evaluate(DRAWN)
    assert {line["field"] for line in lines} >= {
        "turbine_torque_Nm",
        "pump_torque_Nm",
        "motor_speed_rpm",
        "turbine_speed_rpm",
        "torque_Nm",
        "compared_torque_Nm",
    }, "the live lines and the characteristics"
    plots = {}
    for line in lines:
        drawn = np.array(line["drawn"])
        np.testing.assert_allclose(drawn, np.array(line["data"]) * factors[line["kind"]], rtol=1e-12)
        if line["figure"] != "characteristic":  # it keeps the range it was given
            plots.setdefault(tuple(line["range"]), []).append(drawn)
    for (start, end), drawn in plots.items():  # each run plot's y range fits what it draws, in the new unit
        low, high = min(d.min() for d in drawn), max(d.max() for d in drawn)
        assert start <= low and high <= end and end - start < 1.5 * (high - low), (start, end, low, high)
    assert column(dashboard, "turbine_torque_Nm") == torques, "the data stay in the schema's N m"


RECORD_PATCHES = """
window.__patches = [];
const NativeWebSocket = window.WebSocket;
window.WebSocket = class extends NativeWebSocket {
  constructor(...args) {
    super(...args);
    this.addEventListener("message", (event) => {
      if (typeof event.data === "string" && event.data.startsWith('{"events"')) window.__patches.push(event.data);
    });
  }
};
"""


@pytest.mark.smoke
def test_a_change_reaches_the_browser_as_one_message(page, server):
    # One message, one repaint: a message per model may cost a repaint of every plot each.
    page.add_init_script(RECORD_PATCHES)
    page.goto(server)
    wait_for_data(page)
    before = column(page, "turbine_torque_Nm")[-1]
    page.evaluate("() => { window.__patches.length = 0; }")
    fill = page.get_by_label("Oil fill [%]", exact=True)
    fill.fill("60")
    fill.press("Enter")
    page.wait_for_function(f"() => {TORQUES}.data.turbine_torque_Nm.at(-1) !== {before}")
    # A barrier: the server handles a page's messages in order, so its answer to a later change (the playback
    # speed, which sends no data) comes after everything the fill change sent.
    speed = page.get_by_label("Playback speed [× real time]")
    speed.fill("2")
    speed.press("Enter")
    page.wait_for_function("""() => window.__patches.some((patch) => patch.includes('"attr":"speed"'))""")
    patches = page.evaluate("() => window.__patches")
    with_data = [patch for patch in patches if "ColumnDataChanged" in patch]
    assert len(with_data) == 1, patches
    run = page.evaluate(f"() => {named('run_rows')}.id")
    assert f'"id":"{run}"' in with_data[0]
    assert '"directive"' in with_data[0], "how to show the run comes with its data"
    expect(page.get_by_text("fill 60 %")).to_be_visible()


def test_c2_and_slip_each_scale_their_own_axis(dashboard):
    ranges = dashboard.evaluate("""() => {
      const plot = window.Bokeh.documents.flatMap((d) => [...d.all_models])
        .find((m) => m.title?.text?.startsWith('Fluid velocity'));
      return [plot.y_range.start, plot.y_range.end, plot.extra_y_ranges.right.start, plot.extra_y_ranges.right.end];
    }""")
    c2, slip = column(dashboard, "fluid_velocity_m_s"), column(dashboard, "slip")
    for (start, end), values in ((ranges[:2], c2), (ranges[2:], slip)):
        span = max(values) - min(values)
        assert start <= min(values) and end >= max(values), (ranges, min(values), max(values))
        assert end - start < 1.5 * span, "the axis follows its own line only"


def test_the_relay_trips_the_motor_on_the_plots_and_the_schematic(page, server):
    page.goto(server + "?mode=locked_start&speed=10")
    wait_for_data(page)
    page.get_by_role("button", name="Play", exact=True).click()
    expect(page.get_by_text("Motor off, relay tripped", exact=False)).to_be_visible(timeout=20_000)
    logged = page.evaluate(f"() => Array.from({named('run_events')}.data.word)")
    assert "event.relay_tripped" in logged
    assert page.locator("#motor-label").text_content() == "tripped"
    expect(page.get_by_text("overload relay (class 10, set at 7.8 A) tripped", exact=False)).to_be_visible()


@pytest.mark.smoke
def test_dragging_a_slider_redraws_while_it_moves(dashboard):
    """The fill slider, held down and moved in steps: each step is redrawn before the mouse is released,
    the run at the end is the model's at the fill the box shows, and the drag is one entry of the history."""
    dashboard.wait_for_function("() => new URLSearchParams(location.search).has('fill')")
    history = dashboard.evaluate("() => history.length")
    handle = dashboard.locator(".noUi-handle").first
    box = handle.bounding_box()
    y = box["y"] + box["height"] / 2
    x = box["x"] + box["width"] / 2
    dashboard.mouse.move(x, y)
    dashboard.mouse.down()
    drawn = [column(dashboard, "turbine_torque_Nm")[-1]]
    for step in range(1, 5):
        dashboard.mouse.move(x - 12 * step, y)
        dashboard.wait_for_function(f"() => {TORQUES}.data.turbine_torque_Nm.at(-1) !== {drawn[-1]}")
        drawn.append(column(dashboard, "turbine_torque_Nm")[-1])
    dashboard.mouse.up()
    assert len(set(drawn)) == 5, "every step of the drag was redrawn while the mouse was down"
    fill = float(dashboard.get_by_label("Oil fill [%]", exact=True).input_value())
    assert fill < 80.0
    dashboard.wait_for_function(
        f"() => Math.abs({TORQUES}.data.turbine_torque_Nm.at(-1) - "
        f"{simulate('braking', fill=fill / 100)['turbine_torque_Nm'][-1]}) < 1e-9"
    )
    dashboard.wait_for_function(f"() => Number(new URLSearchParams(location.search).get('fill')) === {fill}")
    dashboard.wait_for_timeout(1000)
    assert dashboard.evaluate("() => history.length") == history + 1, "the link is written once the drag stops"


def test_a_legend_button_hides_and_shows_its_line(dashboard):
    """The legends are HTML buttons above each plot, each naming a line; a click hides it, another shows it."""
    button = dashboard.get_by_role("button", name="turbine", exact=True)
    expect(button).to_have_attribute("aria-pressed", "true")
    expect(dashboard.get_by_role("button", name="M_T (meter 7)", exact=True)).to_be_visible()
    expect(dashboard.get_by_role("button", name="measured", exact=True)).to_have_count(0)  # no recording yet
    visible = f"() => {named('turbine_speed_rpm')}.visible"
    button.click()
    expect(button).to_have_attribute("aria-pressed", "false")
    assert dashboard.evaluate(visible) is False
    button.click()
    expect(button).to_have_attribute("aria-pressed", "true")
    assert dashboard.evaluate(visible) is True


def test_the_rigid_shaft_chosen_in_the_sidebar_turns_pump_and_turbine_as_one(page, server):
    page.goto(server + "?mode=runup")
    wait_for_data(page)
    page.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    before = column(page, "turbine_speed_rpm")
    slip = np.array(column(page, "pump_speed_rpm")) - np.array(before)
    assert slip.max() > 100.0, "on the fluid coupling the turbine lags the pump"
    page.get_by_label("Between pump and turbine", exact=True).select_option("Rigid shaft")
    page.wait_for_function(f"() => {LIVE}.data.turbine_speed_rpm[500] !== {before[500]}")
    expected = simulate("runup", coupling="rigid")
    turbine, pump = column(page, "turbine_speed_rpm"), column(page, "pump_speed_rpm")
    np.testing.assert_allclose(turbine, expected["turbine_speed_rpm"], rtol=1e-12)
    np.testing.assert_allclose(pump, turbine, rtol=0, atol=1e-6)
    page.wait_for_function("() => new URLSearchParams(window.location.search).get('coupling') === 'rigid'")


TRIP = named("trip_level")


def test_the_current_plot_draws_the_relays_trip_level_and_says_when_there_is_no_current(page, server):
    page.goto(server + "?mode=locked_start")
    wait_for_data(page)
    page.wait_for_function(f"() => {live('motor_current_A')}.data.time_s.length === 4001")
    current = np.array(column(page, "motor_current_A"))
    np.testing.assert_allclose(current, simulate("locked_start")["motor_current_A"], rtol=1e-12)
    level = relay.trip_current(describe("relay_current")["value"])
    drawn = page.evaluate(f"() => Array.from({TRIP}.data.motor_current_A)")
    assert drawn == [pytest.approx(level, rel=1e-12)] * 2
    plot = page.evaluate(f"""() => {{ const renderer = {ALL_MODELS}.find((m) => m.type === 'GlyphRenderer' &&
      m.data_source === {TRIP}); const figure = {ALL_MODELS}.find((m) => m.type === 'Figure' &&
      m.renderers.includes(renderer)); return [figure.name, figure.y_range.start, figure.y_range.end]; }}""")
    assert plot[0] == "current" and plot[1] < level < plot[2]
    expect(page.get_by_role("button", name="relay trip level", exact=True)).to_be_visible()
    note = f"{named('current_note')}.visible"
    assert page.evaluate(f"() => {note}") is False
    page.get_by_label("Overload relay trip class", exact=True).select_option("Off (no relay)")
    page.wait_for_function(f"() => {TRIP}.data.motor_current_A.length === 0")
    expect(page.get_by_role("button", name="relay trip level", exact=True)).to_have_count(0)
    page.get_by_label("Motor", exact=True).select_option("Constant torque")
    page.wait_for_function(f"() => {note}")
    assert page.evaluate(f"() => {named('current_note')}.text").startswith("The constant-torque motor has no")
    expect(page.get_by_label("Overload relay trip class", exact=True)).to_be_disabled()


CURVES, MARKER = named("transmissibility_curves"), named("transmissibility_marker")


def test_the_vibration_mode_draws_its_transmissibility_and_ripples_the_turbine_on_the_time_plot(dashboard):
    dashboard.get_by_label("Mode").select_option("Vibration")
    expect(dashboard.get_by_label("Motor torque ripple [%]", exact=True)).to_have_value("20")
    expect(dashboard.get_by_label("Motor ripple frequency [Hz]", exact=True)).to_have_value("4")
    dashboard.wait_for_function(
        f"() => {CURVES}?.data.frequency_Hz.length === 200 && "
        f"window.Bokeh.index.find_one({named('transmissibility')})?.has_finished() === true"
    )
    drawn = dashboard.evaluate(
        f"""() => ['frequency_Hz', 'fluid_gain', 'rigid_gain'].map((c) => Array.from({CURVES}.data[c]))"""
    )
    lines = dashboard.evaluate(
        f"() => [{named('transmissibility_fluid')}, {named('transmissibility_rigid')}]"
        f".map((line) => line.visible && line.data_source === {CURVES} ? line.glyph.y.field : null)"
    )
    assert lines == ["fluid_gain", "rigid_gain"], "two curves: the coupling and the rigid shaft"
    for gains, coupling in zip(drawn[1:], ("fluid", "rigid"), strict=True):
        expected = frequency_response("vibration", frequencies=drawn[0], coupling=coupling)["gain"]
        np.testing.assert_allclose(gains, expected, rtol=1e-9)
    assert dashboard.evaluate(f"() => Array.from({MARKER}.data.frequency_Hz)") == [4.0, 4.0]
    assert dashboard.evaluate(f"() => {named('ripple_span')}.location") == 4.0
    # Played, the turbine's speed grows into the plot and swings at the ripple's 4 Hz.
    dashboard.get_by_label("Playback speed [× real time]", exact=True).fill("2")
    dashboard.get_by_label("Playback speed [× real time]", exact=True).press("Enter")
    dashboard.get_by_role("button", name="Play", exact=True).click()
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > 120 && {LIVE}.data.time_s.length < 300")
    first = rows(dashboard)
    dashboard.wait_for_function(f"() => {LIVE}.data.time_s.length > {first + 100}")
    time, speed = np.array(
        dashboard.evaluate(f"() => [Array.from({LIVE}.data.time_s), Array.from({LIVE}.data.turbine_speed_rpm)]")
    )
    late = speed[time > 1.0] - np.mean(speed[time > 1.0])
    crossings = np.count_nonzero(np.diff(np.sign(late)))
    periods = (time[-1] - 1.0) * 4.0
    assert abs(crossings - 2 * periods) <= 2, (crossings, periods)
    assert np.ptp(late) > 4.0, "±2.3 rpm at the flywheel"
