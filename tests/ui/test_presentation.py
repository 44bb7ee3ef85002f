"""Presentation mode for a projector, from its toggle and from ``?present=1``."""

import numpy as np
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
    assert set(view["widths"]) == {4} and view["title"] == "20px"
    assert page.locator(".bench-status").first.evaluate("(node) => getComputedStyle(node).fontSize") == "20px"

    page.get_by_label("Mode").select_option("Run-up")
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
