"""Where the energy goes, and the power now, in a real browser."""

import re

import numpy as np
import pytest
from playwright.sync_api import expect

from app.bench.columns import STACKED
from model import simulate
from tests.ui.conftest import LIVE, column, named, wait_for_data


def test_the_energy_stack_closes_with_the_motors_work(dashboard):
    """The top of the drawn stack is the sum of the split, which meets the motor work plus the kinetic energy
    at the start: the energy balance, 3e-7 of the energy turned over as the model's tests require."""
    assert not dashboard.evaluate(f"() => {named('energy')}.visible"), "hidden until asked for"
    dashboard.get_by_role("button", name="Energy plot").click()
    dashboard.wait_for_function(f"() => {named('energy')}.visible")
    expect(dashboard.get_by_role("button", name="motor work + kinetic energy at the start")).to_be_visible()
    fields = dashboard.evaluate(f"""() => {{
        const figure = {named("energy")};
        return figure.renderers.filter((r) => r.glyph.type === 'VArea')
          .map((r) => (r.glyph.y2.expr ?? r.glyph.y2).fields);
    }}""")
    assert fields[-1] == list(STACKED), "the top area stacks the whole split"
    energy = named("energy_live")
    top = sum(np.asarray(column(dashboard, name, source=energy)) for name in STACKED)
    supplied = np.asarray(column(dashboard, "energy_in_J", source=energy))
    assert len(supplied) == 601
    expected = simulate("braking")
    np.testing.assert_allclose(supplied, expected["energy_motor_J"] + expected["energy_kinetic_J"][0], rtol=1e-12)
    assert np.max(np.abs(top - supplied)) < 3e-7 * np.max(supplied)


def test_the_energy_plot_opens_where_the_eye_is_on_a_laptops_screen(browser, server):
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    page.set_default_timeout(20_000)
    page.goto(server)
    wait_for_data(page)
    page.get_by_role("button", name="Energy plot").click()
    view = f"window.Bokeh.index.find_one({named('energy')})"
    page.wait_for_function(f"() => {view}?.has_finished() === true")
    top, bottom = page.evaluate(
        f"() => {{ const box = {view}.el.getBoundingClientRect(); return [box.top, box.bottom]; }}"
    )
    assert 0 <= top and bottom <= 768, "the plot the button opened is in view, whole, with no scroll of the user's"
    expect(page.get_by_role("button", name="motor work + kinetic energy at the start")).to_be_in_viewport()
    page.close()


def test_the_power_flow_and_the_efficiency_follow_the_run(page, server):
    page.goto(server + "?mode=runup")
    wait_for_data(page)
    page.wait_for_function(f"() => {LIVE}.data.time_s.length === 1001")
    text = page.locator(".bench-power").text_content()
    end = simulate("runup").row(-1)
    match = re.search(r"coupling efficiency ([\d.]+) %", text)
    assert match and float(match.group(1)) == pytest.approx(100 * (1 - end["slip"]), abs=0.05)
    brake = end["brake_torque_Nm"] * end["turbine_speed_rpm"] * np.pi / 30
    assert f"brake {brake / 1000:.2f} kW" in text
    assert text.startswith("Power now: motor ") and "clutch loss 0 W" in text
