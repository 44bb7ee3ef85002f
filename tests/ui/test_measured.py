"""Measured data in the browser: upload and overlay, a bad file, a fit that sets the controls, a recording of
the run by a simulated recorder."""

import re

import numpy as np
import pytest
from playwright.sync_api import expect

from app.bench.state import BenchSession
from model import simulate
from model.sensors import as_recorder
from tests.test_importer import ROOT
from tests.ui.conftest import ALL_MODELS, named

OVERLAY_ROWS = f"() => {{ const source = {named('measured')}; return source ? source.data.time_s.length : 0; }}"
DOTS_DRAWN = f"""() => {ALL_MODELS}.filter((m) => m.type === 'Figure' && !['energy', 'characteristic'].includes(m.name))
  .every((figure) => {{
    const dots = figure.renderers.filter((r) => r.data_source === {named("measured")});
    const lines = figure.renderers.filter((r) => r.data_source.name === `live-${{figure.name}}`);
    return dots.length === lines.length && dots.every((r) => r.visible &&
      window.Bokeh.index.find_one(r)?.has_finished() === true); }})"""
"""Every run plot draws the recording's dots, one renderer per line, shown and painted."""


def open_card(page):
    page.get_by_role("button", name="Measured data: upload, compare, fit").click()
    expect(page.locator("input[type=file]")).to_have_count(1)


def upload(page, name):
    if page.locator("input[type=file]").count() == 0:
        open_card(page)
    page.locator("input[type=file]").first.set_input_files(str(ROOT / "assets" / name))


@pytest.mark.smoke
def test_upload_shows_overlay_and_metrics(dashboard):
    upload(dashboard, "synthetic-braking.csv")
    dashboard.wait_for_function(f"() => ({OVERLAY_ROWS})() === 551")
    dashboard.wait_for_function(DOTS_DRAWN)
    expect(dashboard.get_by_text("'M_T' -> turbine_torque_Nm")).to_be_visible()
    expect(dashboard.locator("table").get_by_text("Turbine torque M_T [N·m]", exact=True)).to_be_visible()
    dashboard.get_by_role("button", name="Align automatically").click()
    expect(dashboard.get_by_label("Time offset [s]")).to_have_value("0.49")


def test_bad_file_shows_a_message_and_keeps_the_overlay(dashboard, tmp_path):
    upload(dashboard, "synthetic-braking.csv")
    dashboard.wait_for_function(f"() => ({OVERLAY_ROWS})() === 551")
    bad = tmp_path / "broken.csv"
    bad.write_text("Time [s];Turbine speed [rpm]\n0;1\n1;fast\n", encoding="utf-8")
    dashboard.locator("input[type=file]").first.set_input_files(str(bad))
    expect(
        dashboard.get_by_text("broken.csv: row 3, column 'Turbine speed [rpm]': 'fast' is not a number")
    ).to_be_visible()
    assert dashboard.evaluate(OVERLAY_ROWS) == 551, "the previous overlay stays"


def test_fit_sets_the_controls(dashboard):
    dashboard.get_by_label("Mode").select_option("Mode 2")
    upload(dashboard, "synthetic-mode2-ms.csv")
    dashboard.wait_for_function(f"() => ({OVERLAY_ROWS})() === 1201")
    dashboard.get_by_role("button", name="Fit", exact=True).click()
    expect(dashboard.get_by_text("RMSE before -> after:")).to_be_visible(timeout=30_000)
    dashboard.get_by_role("button", name="Apply fitted values").click()
    j2 = dashboard.get_by_label("J2, turbine side with flywheel [kg·m²]", exact=True)
    expect(j2).not_to_have_value("0.35")
    text = dashboard.get_by_text("RMSE before -> after:").inner_text()
    fitted = {
        name: (float(value), float(stderr))
        for name, value, stderr in re.findall(r"^(L|Phi|J2) = ([0-9.e+-]+) ± ([0-9.e+-]+)", text, flags=re.MULTILINE)
    }
    assert set(fitted) == {"L", "Phi", "J2"}
    # Each box shows the fitted value to the digits its standard error allows, not all sixteen.
    for name, box in (("J2", j2), ("L", dashboard.get_by_label("Loss coefficient L [-]", exact=True))):
        value, stderr = fitted[name]
        shown = box.input_value()
        assert abs(float(shown) - value) <= 0.1 * stderr + 1e-4 * abs(value) and len(shown) < 10, (name, shown)
    assert fitted["J2"][0] == pytest.approx(0.38, rel=0.05), "the hidden inertia of the sample"


def test_names_are_shown_as_text_not_html(dashboard, tmp_path):
    hostile = tmp_path / "<img src=x onerror=alert(1)>.csv"
    hostile.write_text("Time [s],<b>bold</b>,Turbine speed [rpm]\n0,1,1386\n1,2,1386\n", encoding="utf-8")
    open_card(dashboard)
    dashboard.locator("input[type=file]").first.set_input_files(str(hostile))
    expect(dashboard.get_by_text("ignored columns: '<b>bold</b>'")).to_be_visible()
    expect(dashboard.get_by_text("<img src=x onerror=alert(1)>.csv").first).to_be_visible()
    assert dashboard.locator("b", has_text="bold").count() == 0
    assert dashboard.locator("img[src=x]").count() == 0


def test_a_recording_of_the_run_is_the_measurement_named_by_its_recorder(dashboard, tmp_path):
    open_card(dashboard)
    dashboard.get_by_label("Simulated recorder").select_option("bench: 5 ms, 1200-line encoders, 200 Hz torque meters")
    dashboard.get_by_label("Seed of its noise").fill("7")
    dashboard.get_by_label("Seed of its noise").press("Enter")
    dashboard.get_by_role("button", name="Record the present run").click()
    origin = "braking simulated with the recorder 'bench' (seed 7): not a measurement"
    expect(dashboard.get_by_text(origin)).to_be_visible()
    expect(dashboard.get_by_text("Measured data: simulated with the recorder 'bench', seed 7")).to_be_visible()
    dashboard.wait_for_function(f"() => ({OVERLAY_ROWS})() === 1201")
    dashboard.wait_for_function(DOTS_DRAWN)
    # The dots are what the model's bench recorder writes of the page's run (the default braking bench).
    expected = simulate("braking", recorder=as_recorder("bench", seed=7), **BenchSession().model_parameters())
    for channel in ("turbine_speed_rpm", "turbine_torque_Nm"):
        shown = dashboard.evaluate(f"() => Array.from({named('measured')}.data['{channel}'])")
        np.testing.assert_array_equal(shown, expected[channel], err_msg=channel)
    expect(dashboard.locator("table").get_by_text("Turbine torque M_T [N·m]", exact=True)).to_be_visible()
    with dashboard.expect_download() as download:
        dashboard.get_by_role("button", name="Download the recording (CSV)").click()
    path = tmp_path / "recording.csv"
    download.value.save_as(path)
    assert download.value.suggested_filename == "braking-bench-seed7.csv"
    assert path.read_text(encoding="utf-8").splitlines()[0] == f"# {origin}"
