"""The page at a laptop's 1366 x 768 and a tablet's 768 x 1024: nothing scrolls sideways, and the inputs fold away."""

import pytest

from tests.ui.conftest import wait_for_data

WIDTH = "() => [document.documentElement.scrollWidth, window.innerWidth]"
SPEEDS_WIDTH = (
    "() => window.Bokeh.documents.flatMap((d) => [...d.all_models])"
    ".find((m) => m.type === 'Figure' && m.name === 'speeds')?.inner_width"
)


@pytest.mark.parametrize("size", [(1366, 768), (768, 1024)], ids=["laptop", "tablet"])
def test_the_page_fits_the_screen_and_the_inputs_fold_away(browser, server, size):
    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    page.set_default_timeout(20_000)
    page.goto(server)
    wait_for_data(page)
    scroll, inner = page.evaluate(WIDTH)
    assert scroll <= inner, "nothing scrolls sideways"
    play = page.get_by_role("button", name="Play", exact=True).bounding_box()
    assert play["y"] + play["height"] <= size[1], "the bench's controls are on the first screen"
    before = page.evaluate(SPEEDS_WIDTH)
    page.get_by_role("button", name="☰ Inputs").click()
    page.get_by_label("Oil fill [%]", exact=True).wait_for(state="hidden")
    page.wait_for_function(f"() => ({SPEEDS_WIDTH})() > {before} + 200")
    assert page.evaluate(WIDTH)[0] <= inner
    page.close()
