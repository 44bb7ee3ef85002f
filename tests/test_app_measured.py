"""Measured data in the dashboard's state: upload, mapping, alignment, metrics, fit, isolation."""

import time

import numpy as np
import pytest

from app.bench.state import BenchSession
from app.measured.state import MeasuredSession, parse_mapping
from model.compare import metrics
from model.fit import round_to_uncertainty
from model.importer import MAX_BYTES, read_recording
from tests.test_importer import ROOT

SAMPLE = ROOT / "assets" / "synthetic-braking.csv"


@pytest.fixture
def measured():
    return MeasuredSession(bench=BenchSession())


def finish(measured, timeout=30.0):
    """Poll the session's workers until they are done, as the dashboard's callback does."""
    deadline = time.monotonic() + timeout
    while measured.poll():
        assert time.monotonic() < deadline, "the worker did not finish"
        time.sleep(0.02)


def load(measured, name, data):
    measured.load(name, data)
    finish(measured)


def upload(measured, path=SAMPLE):
    load(measured, path.name, path.read_bytes())


def test_upload_gives_overlay_and_metrics(measured):
    upload(measured)
    assert measured.error == "" and measured.filename == "synthetic-braking.csv"
    expected = metrics(read_recording(SAMPLE), measured.bench.run)
    assert measured.table.keys() == expected.keys()
    assert measured.table["turbine_speed_rpm"]["rmse"] == pytest.approx(expected["turbine_speed_rpm"]["rmse"])
    overlay = measured.overlay()
    assert np.all(np.isnan(overlay["oil_temperature_C"])) and overlay["turbine_torque_Nm"][0] > 20.0


def test_bad_upload_keeps_the_previous_overlay(measured):
    upload(measured)
    revision, table = measured.revision, dict(measured.table)
    load(measured, "photo.png", b"\x89PNG\r\n\x1a\n\x00\x00")
    assert measured.error.startswith("photo.png: the file is binary or undecodable")
    assert measured.filename == "synthetic-braking.csv" and measured.table == table
    assert measured.revision == revision
    load(measured, "big.csv", b"x" * (MAX_BYTES + 1))
    assert "over the CSV up to 20 MiB limit" in measured.error


def test_mapping_reads_other_columns(measured):
    load(measured, "de.csv", b"Zeit [s];Drehzahl T [U/min]\n0;1386\n1;1386\n2;0\n")
    assert "no time column" in measured.error
    measured.mapping = "Zeit [s]=time_s\nDrehzahl T [U/min]=turbine_speed_rpm"
    measured.remap()
    finish(measured)
    assert measured.error == "" and "turbine_speed_rpm" in measured.table


def test_bad_mapping_line():
    with pytest.raises(ValueError, match="mapping line 2: write SOURCE_COLUMN=channel"):
        parse_mapping("a=time_s\nnonsense")


def test_alignment_and_offset_rescore(measured):
    upload(measured)
    before = measured.table["turbine_speed_rpm"]["rmse"]
    measured.auto_align()
    assert measured.offset == pytest.approx(0.5, abs=0.011)
    assert measured.table["turbine_speed_rpm"]["rmse"] < 0.2 * before


def test_fit_in_the_background_and_apply(measured):
    measured.bench.mode = "mode2"
    upload(measured, ROOT / "assets" / "synthetic-mode2-ms.csv")
    measured.fit_names = ["L", "J2", "fill"]
    measured.start_fit()
    assert measured.fit_status == "running"
    finish(measured)
    assert measured.fit_status == "done" and measured.fit_evaluations > 3
    values = measured.fit_result.values
    assert values["J2"] == pytest.approx(0.38, rel=0.05) and values["fill"] == pytest.approx(0.78, rel=0.05)
    stderr = measured.fit_result.stderr
    measured.apply_fit()
    bench = measured.bench
    # Each box shows the fitted value to the digits its standard error allows: within a tenth of it.
    for key, name, scale in (("J2", "J2", 1.0), ("fill_percent", "fill", 100.0), ("L", "L", 1.0)):
        shown = getattr(bench, key)
        assert shown == round_to_uncertainty(scale * values[name], scale * stderr[name])
        assert abs(shown - scale * values[name]) <= 0.1 * scale * stderr[name] and len(repr(shown)) < 10
    assert bench.error == ""
    assert measured.table["turbine_speed_rpm"]["rmse"] < 5.0, "the recomputed run fits the recording"


CANCEL_BOUND_S = 1.0
"""Cancelling kills the worker at once; the fit below takes about 3 s on its own here."""


def test_fit_can_be_cancelled(measured):
    upload(measured)
    measured.fit_names = ["L", "Phi", "J2", "fill"]
    measured.start_fit()
    worker = measured._fitter
    assert worker.state == "running" and worker._process.is_alive()
    start = time.monotonic()
    measured.cancel_fit()
    assert time.monotonic() - start < CANCEL_BOUND_S, "the cancel waited for the fit"
    assert measured.fit_status == "cancelled" and "cancelled after" in measured.fit_message
    assert measured.fit_result is None and not measured.busy and not measured.poll()
    assert not worker._process.is_alive() and worker._process.exitcode < 0, "the worker was killed, not finished"


def test_sessions_do_not_share_uploads():
    first, second = MeasuredSession(bench=BenchSession()), MeasuredSession(bench=BenchSession())
    upload(first)
    assert second.recording is None and second.table == {} and second.filename == ""
