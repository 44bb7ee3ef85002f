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


PLOT_LEFT = """() => window.Bokeh.index.find_one(
    window.Bokeh.documents.map((d) => d.get_model_by_name('speeds')).find((m) => m)).el.getBoundingClientRect().left"""


@pytest.mark.parametrize("language", ["en", "fr"])
def test_no_input_label_runs_out_of_the_sidebar_over_the_plots(browser, server, language):
    """A label longer than the sidebar's 310 px spills over the plots beside it (the shafts' stiffnesses did, in
    issue 21); French words are the longer."""
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    page.set_default_timeout(20_000)
    page.goto(f"{server}?lang={language}")
    wait_for_data(page)
    plots_start = page.evaluate(PLOT_LEFT)
    labels = page.locator("label")
    spilled = []
    for index in range(labels.count()):
        label = labels.nth(index)
        box = label.bounding_box()
        if box is not None and box["x"] < plots_start and box["x"] + box["width"] > plots_start:
            spilled.append((label.inner_text(), round(box["x"] + box["width"]), round(plots_start)))
    assert labels.count() > 20
    assert spilled == []
    page.close()
