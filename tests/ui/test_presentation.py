"""Presentation mode for a projector, from its toggle and from ``?present=1``: what it shows, and that it reads
from the back of a room at 1366×768 and 1920×1080."""

import numpy as np
import pytest
from playwright.sync_api import expect

from model import simulate
from tests.ui.conftest import ALL_MODELS, column, live, named, wait_for_data

VIEW = f"""() => ({{
  visible: Object.fromEntries(['speeds', 'fluid', 'torques', 'temperature', 'characteristic']
    .map((name) => [name, {named("speeds")}.document.get_model_by_name(name).visible])),
  widths: {ALL_MODELS}.filter((m) => m.type === 'GlyphRenderer' && m.glyph.type === 'Line'
    && m.data_source.name?.startsWith('live-') && m.visible).map((m) => m.glyph.line_width.value ?? m.glyph.line_width),
  title: {named("speeds")}.title.text_font_size,
}})"""

DEEP = """(root, selector) => {
  const found = [];
  const walk = (node) => {
    for (const element of node.querySelectorAll('*')) {
      if (element.matches(selector)) found.push(element);
      if (element.shadowRoot) walk(element.shadowRoot);
    }
  };
  walk(root);
  return found;
}"""
"""JavaScript: every element matching a selector, inside the shadow roots Panel renders into."""

SIZES = f"""() => {{
  const deep = {DEEP};
  const px = (element) => parseFloat(getComputedStyle(element).fontSize);
  const shown = (element) => element.getClientRects().length > 0;
  const sized = (elements) => elements.filter(shown).map((e) => [e.textContent.trim(), px(e)]);
  const lesson = deep(document, '.bench-lesson')[0];
  const svg = deep(document, '.bench-schematic svg')[0];
  const scale = svg.getScreenCTM().a;
  const doc = {named("speeds")}.document;
  const figures = [...doc.all_models].filter((m) => m.type === 'Figure' && m.visible);
  const size = (value) => parseFloat(value);
  return {{
    page: sized(deep(document, '.bench-status, .bench-clock, .bench-bar button')),
    lesson: lesson ? sized(deep(lesson.shadowRoot, 'button, p')) : [],
    schematic: [...svg.querySelectorAll('text')].filter((t) => t.getBBox().width > 0)
      .map((t) => [t.textContent.trim(), parseFloat(getComputedStyle(t).fontSize) * scale]),
    ticks: figures.flatMap((f) => [...f.left, ...f.below, ...f.right]
      .map((axis) => [f.name, size(axis.major_label_text_font_size)])),
    titles: figures.flatMap((f) => [...f.left, ...f.below, ...f.right]
      .map((axis) => [f.name, size(axis.axis_label_text_font_size)])),
    marks: ['event_labels', 'phase_labels'].map((name) => [name, size(doc.get_model_by_name(name).text_font_size)]),
    lines: figures.flatMap((f) => f.renderers.filter((r) => r.glyph.type === 'Line' && r.visible
      && r.data_source.name?.startsWith('live-')).map((r) => [r.name, r.glyph.line_width.value ?? r.glyph.line_width])),
    sidebar: deep(document, 'select').filter(shown).length,
  }};
}}"""
"""JavaScript: the computed sizes [px] of what a projector shows, the figures' canvas text from the properties
Bokeh draws it with, and the schematic's text as drawn (its font size times the drawing's scale)."""

IN_VIEW = f"""() => {{
  const doc = {named("speeds")}.document;
  const bottom = ({DEEP})(document, '.bench-power')[0].getBoundingClientRect().bottom;
  return [...doc.all_models].filter((m) => m.type === 'Figure' && m.visible).filter((figure) => {{
    const box = window.Bokeh.index.find_one(figure)?.el.getBoundingClientRect();
    return box !== undefined && box.top >= bottom - 1 && box.bottom <= innerHeight + 1;
  }}).map((figure) => figure.name);
}}"""
"""JavaScript: the plots wholly in view below the bench (its schematic, status and power lines)."""


def at_least(pairs, floor):
    """The (what, size) pairs below ``floor``."""
    return [(what, size) for what, size in pairs if size < floor - 0.01]


def test_a_link_opens_the_projector_view_and_the_toggle_leaves_it(page, server):
    page.goto(server + "?present=1&mode=braking")
    wait_for_data(page)
    page.wait_for_function(f"() => {named('fluid')}.visible === false")
    view = page.evaluate(VIEW)
    assert view["visible"] == {
        "speeds": True,
        "fluid": False,
        "torques": True,
        "temperature": True,
        "characteristic": False,
    }, "braking shows speeds, torques and the oil's heating"
    assert set(view["widths"]) == {4} and view["title"] == "26px"
    assert page.locator(".bench-status").first.evaluate("(node) => getComputedStyle(node).fontSize") == "24px"
    mode = page.get_by_label("Mode")
    expect(mode).to_be_hidden()  # the inputs fold away, and unfold with their toggle
    page.get_by_role("button", name="Inputs").click()
    mode.select_option("Run-up")
    page.wait_for_function(f"() => {named('temperature')}.visible === false")

    page.get_by_role("button", name="Off", exact=True).click()
    page.wait_for_function(f"() => {named('fluid')}.visible && {named('characteristic')}.visible")
    view = page.evaluate(VIEW)
    assert all(view["visible"].values()) and set(view["widths"]) == {2} and view["title"] == "13px"
    # Hidden while the run changed, the fluid plot shows the present run again.
    expected = simulate("runup")["fluid_velocity_m_s"]
    page.wait_for_function(f"() => {live('fluid_velocity_m_s')}.data.fluid_velocity_m_s.length === {len(expected)}")
    np.testing.assert_allclose(column(page, "fluid_velocity_m_s"), expected, rtol=1e-12)
    page.wait_for_function("() => new URLSearchParams(window.location.search).get('present') === '0'")
    expect(page.get_by_role("button", name="Projector", exact=True)).to_be_visible()
    status = page.locator(".bench-status").first.evaluate("(node) => parseFloat(getComputedStyle(node).fontSize)")
    assert status < 24, "the desk's size again"


@pytest.mark.parametrize(("width", "height", "plots"), [(1366, 768, 1), (1920, 1080, 2)])
def test_the_projector_view_reads_from_the_back_of_a_room(browser, server, width, height, plots):
    page = browser.new_page(viewport={"width": width, "height": height})
    page.set_default_timeout(20_000)
    page.goto(server + "?present=1&mode=braking")
    wait_for_data(page)
    page.wait_for_function(f"() => {named('fluid')}.visible === false")
    page.wait_for_timeout(300)  # the schematic's text is sized once it is laid out
    sizes = page.evaluate(SIZES)
    assert len(sizes["page"]) >= 12 and at_least(sizes["page"], 24) == [], "status, clock and buttons: 24 px"
    assert len(sizes["schematic"]) >= 20 and at_least(sizes["schematic"], 20) == []
    assert sizes["ticks"] and at_least(sizes["ticks"], 20) == []
    assert sizes["titles"] and at_least(sizes["titles"], 22) == []
    assert at_least(sizes["marks"], 20) == []
    assert sizes["lines"] and at_least(sizes["lines"], 4) == []
    assert sizes["sidebar"] == 0, "the inputs fold away"
    assert len(page.evaluate(IN_VIEW)) >= plots, f"{plots} plot(s) wholly in view below the bench"
    assert page.evaluate("() => document.documentElement.scrollWidth") <= width, "nothing runs off to the side"

    # A lesson's text and buttons too.
    page.goto(server + "?present=1&lesson=braking&speed=4")
    panel = page.locator(".bench-lesson")
    panel.get_by_role("button", name="Begin").click()
    panel.get_by_text("Predict, then press Continue").wait_for()
    lesson = page.evaluate(SIZES)["lesson"]
    assert len([what for what, _ in lesson if what]) >= 6 and at_least(lesson, 24) == [], lesson
    page.close()


def test_the_braking_demo_flows_without_a_scroll_on_a_projector(browser, server):
    page = browser.new_page(viewport={"width": 1920, "height": 1080})
    page.set_default_timeout(20_000)
    page.goto(server + "?present=1&mode=braking")
    wait_for_data(page)
    page.get_by_role("button", name="Reset", exact=True).click()
    page.get_by_role("button", name="Play", exact=True).click()
    expect(page.locator(".bench-clock")).to_contain_text("Playing")
    page.wait_for_function(f"() => {live('turbine_speed_rpm')}.data.time_s.at(-1) >= 2.0")
    page.get_by_role("button", name="Pause", exact=True).click()
    expect(page.locator(".bench-clock")).to_contain_text("Paused")
    speeds, torques = (np.array(column(page, name)) for name in ("turbine_speed_rpm", "turbine_torque_Nm"))
    times = np.array(column(page, "time_s"))
    assert speeds[times < 0.9].min() > 1000 and speeds[-1] < 1.0, "the turbine stops, on screen"
    assert torques[times > 1.0].max() > 3 * torques[times < 0.9].mean(), "M_T rises, on screen"
    assert {"speeds", "torques"} <= set(page.evaluate(IN_VIEW))
    assert page.evaluate("() => window.scrollY") == 0
    page.close()
