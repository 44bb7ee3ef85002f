"""What the page spares Bokeh (app/bench/js/), checked against Bokeh's own painting and styles."""

import numpy as np
import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

from model import simulate
from tests.ui.conftest import column, live, named, wait_for_data

VIEW = """(name) => window.Bokeh.index.find_one(
    window.Bokeh.documents.map((d) => d.get_model_by_name(name)).find((m) => m))"""
PAUSED = f"(name) => ({VIEW})(name)?.is_paused === true"
BUILT = f"(name) => ({VIEW})(name) != null"
SCROLL_HEIGHT = "() => document.documentElement.scrollHeight"
FIGURES = "window.Bokeh.documents.flatMap((d) => [...d.all_models]).filter((m) => m.type === 'Figure')"
BOX = "(el) => { const box = el.getBoundingClientRect(); return [box.width, box.height]; }"


def _frames(page, count=3):
    page.evaluate(
        "(count) => new Promise((done) => { let n = count; "
        "const next = () => --n ? requestAnimationFrame(next) : done(); requestAnimationFrame(next); })",
        count,
    )


def _settled(page, element):
    """The element's picture once two in a row are the same (the page may still be laying itself out)."""
    _frames(page)
    previous = element.screenshot()
    for _ in range(20):
        page.wait_for_timeout(100)
        picture = element.screenshot()
        if picture == previous:
            return picture
        previous = picture
    pytest.fail("the plot's picture never settled")


@pytest.mark.smoke
def test_a_plot_below_the_view_is_built_once_scrolled_near_and_holds_its_place_till_then(browser, server):
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    page.set_default_timeout(20_000)
    page.goto(server)
    wait_for_data(page)
    page.wait_for_function(f"() => ({BUILT})('torques')")  # near the view: built after the first paint
    _frames(page)
    assert not page.evaluate(BUILT, "characteristic"), "the last plot, far below the view, is not built yet"
    height = page.evaluate(SCROLL_HEIGHT)
    page.evaluate("() => window.scrollTo(0, document.documentElement.scrollHeight)")
    page.wait_for_function(f"() => ({VIEW})('characteristic')?.has_finished() === true")
    curve = page.evaluate(f"() => Array.from({named('characteristic_curve')}.data.torque_Nm)")
    assert len(curve) == 101 and max(curve) > 0, "built, it draws the run's characteristic"
    assert abs(page.evaluate(SCROLL_HEIGHT) - height) < 40, "its place was held: the page did not grow"
    assert not page.evaluate(BUILT, "energy"), "a hidden plot is built once shown"
    page.get_by_role("button", name="Energy plot", exact=True).click()
    page.evaluate("() => window.scrollTo(0, document.documentElement.scrollHeight)")
    page.wait_for_function(f"() => ({VIEW})('energy')?.has_finished() === true")
    page.close()


def test_a_plot_out_of_view_waits_and_paints_the_present_run_once_scrolled_in(browser, server):
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    page.set_default_timeout(20_000)
    page.goto(server)
    wait_for_data(page)
    names = ["speeds", "torques"]
    where = (
        f"(names) => names.map((name) => [name, ({VIEW})(name)?.el.getBoundingClientRect().top, "
        f"({PAUSED})(name), window.Bokeh.documents.length])"
    )
    try:
        page.wait_for_function(f"() => ({PAUSED})('torques')")  # the viewport's first report
    except PlaywrightTimeoutError:
        pytest.fail(f"the torques plot, out of view, was never paused: {page.evaluate(where, names)}")
    paused = {name: page.evaluate(PAUSED, name) for name in names}
    assert paused == {"speeds": False, "torques": True}

    before = column(page, "turbine_torque_Nm")
    expected = simulate("braking", fill=0.55)
    fill = page.get_by_label("Oil fill [%]", exact=True)
    fill.fill("55")
    fill.press("Enter")
    page.wait_for_function(
        f"() => Math.abs({live('pump_speed_rpm')}.data.pump_speed_rpm.at(-1) - "
        f"{float(expected['pump_speed_rpm'][-1])!r}) < 1e-9"
    )
    assert page.evaluate(PAUSED, "torques"), "the torques plot, out of view, is not painted"
    assert column(page, "turbine_torque_Nm") == before, "nor filled"
    torques = page.evaluate_handle(f"() => ({VIEW})('torques').el")
    box = torques.evaluate(BOX)
    torques.scroll_into_view_if_needed()
    page.wait_for_function(f"() => !({PAUSED})('torques')")
    assert torques.evaluate(BOX) == box, "the plot kept its size while the browser did not render it"
    np.testing.assert_allclose(
        column(page, "turbine_torque_Nm"),
        expected["turbine_torque_Nm"],
        rtol=1e-12,
        err_msg="in view, the plot holds the present run",
    )
    shown = _settled(page, torques)
    # Bokeh paints the plot afresh from what its sources hold now: the same picture, if the plot
    # painted the present run when it came into view.
    page.evaluate(f"() => ({VIEW})('torques').request_paint()")
    _frames(page)
    assert torques.screenshot() == shown
    page.evaluate(f"() => ({VIEW})('temperature').el.scrollIntoView({{block: 'start'}})")
    page.wait_for_function(f"() => ({PAUSED})('speeds')")
    page.close()
