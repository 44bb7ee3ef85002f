"""Families of runs in the browser: pins and their labels, a sweep drawn on both plots, a cancelled sweep, the CSV."""

import re

import pandas as pd
from playwright.sync_api import expect

from tests.ui.conftest import SLOW_WORKERS, named, wait_for_data

PINS = "pre"
"""Where the card writes the pins' labels (the legend repeats them)."""
RUNS = f"() => Array.from({named('family_runs')}.data.label)"
SUMMARY_POINTS = f"() => {named('family_summary')}.data.value.length"


def sweep(page, steps):
    page.get_by_label("Steps").fill(str(steps))
    page.get_by_label("Steps").press("Enter")
    page.get_by_role("button", name="Sweep", exact=True).click()


def test_pin_sweep_cancel_and_download(page, own_server, tmp_path):
    # Its own server, whose sweep runs wait 0.5 s each: a sweep must still be running when Cancel is clicked.
    server = own_server(SLOW_WORKERS)
    page.set_default_timeout(20_000)
    page.goto(server.url)
    wait_for_data(page)
    page.get_by_role("button", name="Families of runs: pin, sweep").click()
    page.get_by_role("button", name="Pin this run").click()
    expect(page.locator(PINS).get_by_text("as default", exact=True)).to_be_visible()
    fill = page.get_by_label("Oil fill [%]", exact=True)
    fill.fill("60")
    fill.press("Enter")
    page.get_by_role("button", name="Pin this run").click()
    expect(page.locator(PINS).get_by_text("fill 60 %", exact=True)).to_be_visible()
    expect(page.locator(PINS).get_by_text("fill 80 %", exact=True)).to_be_visible()
    page.wait_for_function(f"() => ({RUNS})().length === 2")

    # From 40 to 80 % in 3 steps: the range the card offers for the fill, up to the recommended most.
    sweep(page, 3)
    expect(page.get_by_text("3 of 3 runs")).to_be_visible()
    page.wait_for_function(f"() => ({RUNS})().length === 5 && ({SUMMARY_POINTS})() === 3")
    assert page.evaluate(RUNS) == ["fill 80 %", "fill 60 %", "sweep: fill 40 %", "sweep: fill 60 %", "sweep: fill 80 %"]
    assert page.evaluate(f"() => Array.from({named('family_summary')}.data.value)") == [40, 60, 80]

    sweep(page, 8)
    page.get_by_role("button", name="Cancel sweep").click()
    message = page.get_by_text(re.compile(r"sweep cancelled: \d of 8 runs kept"))
    expect(message).to_be_visible()
    kept = int(re.search(r"cancelled: (\d) of 8", message.inner_text()).group(1))
    assert kept < 8 and len(page.evaluate(RUNS)) == 2 + kept, "the pins and the runs done before the cancel"

    with page.expect_download() as download:
        page.get_by_role("button", name="Download runs (CSV)").click()
    path = tmp_path / "runs.csv"
    download.value.save_as(path)
    frame = pd.read_csv(path)
    assert download.value.suggested_filename == "family-of-runs.csv"
    assert frame.columns[0] == "run" and list(frame["run"].unique()) == page.evaluate(RUNS)
    assert len(frame) == 601 * (2 + kept)
