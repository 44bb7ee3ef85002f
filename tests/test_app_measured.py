"""Measured data in the dashboard's state: upload or a recording of the run, mapping, alignment, metrics, fit,
isolation."""

import time

import numpy as np
import pytest

from app.bench.state import BenchSession
from app.measured import state
from app.measured.state import MeasuredSession, parse_mapping
from model import simulate
from model.compare import metrics
from model.fit import round_to_uncertainty
from model.importer import MAX_BYTES, import_csv, read_recording
from model.sensors import PRESETS, as_recorder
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


# --- a simulated recording of the present run ----------------------------------------------------------


def record(measured, recorder="bench", seed=3):
    measured.record(recorder, seed)
    finish(measured)
    assert measured.error == ""


def test_a_recording_of_the_run_is_what_the_model_records_of_the_mode_at_the_inputs(measured):
    bench = measured.bench
    bench.param.update(mode="mode2", fill_percent=70.0, J2=0.5)
    record(measured, "logger", 5)
    expected = simulate("mode2", recorder=as_recorder("logger", seed=5), fill=0.7, **_but_fill(bench))
    recording = measured.recording
    assert recording.columns.keys() == expected.columns.keys()
    for channel, values in expected.columns.items():
        np.testing.assert_array_equal(recording[channel], values, err_msg=channel)
    # It is the run on show: an ideal recorder's turbine speed is the bench's own, not the defaults' run.
    record(measured, "ideal", 0)
    run, ideal = bench.run, measured.recording
    shown = np.interp(ideal["time_s"], run["time_s"], run["turbine_speed_rpm"])
    assert np.abs(ideal["turbine_speed_rpm"] - shown).max() < 1.0
    default = simulate("mode2", recorder="ideal")
    assert np.abs(default["turbine_speed_rpm"] - shown).max() > 50.0
    assert measured.table["turbine_speed_rpm"]["rmse"] < 0.5 and measured.revision > 0


def _but_fill(bench):
    return {name: value for name, value in bench.model_parameters().items() if name != "fill"}


def test_a_recording_says_it_is_simulated_with_its_recorder_and_its_download_too(measured):
    record(measured, "bench", 3)
    origin = measured.recording.origin
    assert (origin.id, origin.values["recorder"], origin.values["seed"]) == ("recording.simulated", "bench", 3)
    assert measured.simulated and measured.filename == "braking-bench-seed3.csv"
    assert [str(line) for line in measured.report] == ["1201 samples, one every 5 ms, from 0 to 6 s"]
    text = measured.csv()
    assert text.startswith("# braking simulated with the recorder 'bench' (seed 3): not a measurement\n")
    assert measured.csv_filename() == "braking-bench-seed3.csv"
    again = import_csv(text.encode("utf-8"))
    for channel, values in measured.recording.columns.items():
        np.testing.assert_allclose(again[channel], values, rtol=1e-8, atol=1e-9, err_msg=channel)
    upload(measured)
    assert not measured.simulated and measured.csv_filename() == "synthetic-braking-imported.csv"
    assert not measured.csv().startswith("#")


def test_another_seed_draws_other_noise_the_same_seed_the_same(measured):
    record(measured, "bench", 3)
    first = measured.recording
    record(measured, "bench", 3)
    np.testing.assert_array_equal(measured.recording["turbine_torque_Nm"], first["turbine_torque_Nm"])
    record(measured, "bench", 4)
    other = measured.recording
    np.testing.assert_array_equal(other["time_s"], first["time_s"])
    difference = other["turbine_torque_Nm"] - first["turbine_torque_Nm"]
    # Two draws of the bench preset's 0.3 N·m white noise differ by 0.3·√2 rms.
    assert 0.3 < np.std(difference) < 0.55
    assert not np.array_equal(other["turbine_speed_rpm"], first["turbine_speed_rpm"]), "the encoders' angles"


def test_the_fit_on_a_recording_finds_the_input_it_was_recorded_at(measured):
    record(measured, "bench", 1)
    measured.bench.L = 2.6  # the run on show moves away; the recording stays, made at L = 2.0
    before = measured.table["turbine_speed_rpm"]["rmse"]
    assert before > 8.0
    measured.fit_names = ["L"]
    measured.start_fit()
    finish(measured)
    assert measured.fit_status == "done"
    assert measured.fit_result.values["L"] == pytest.approx(2.0, rel=0.01)
    measured.apply_fit()
    # Down to about the tachometers' 10 rpm steps, 2.9 rpm rms, and their 2.5 ms lag.
    assert measured.table["turbine_speed_rpm"]["rmse"] < 0.4 * before


def test_the_card_offers_every_preset_of_the_model():
    assert state.RECORDERS.keys() == PRESETS.keys()


@pytest.mark.parametrize("seed", [-1, 2**32, 1.5, None, "3", True])
def test_a_bad_seed_is_told_and_nothing_is_recorded(measured, seed):
    record(measured, "bench", 3)
    revision = measured.revision
    measured.record("bench", seed)
    assert str(measured.error) == f"the seed must be a whole number from 0 to 4294967295, not {seed!r}"
    assert not measured.busy and measured.revision == revision and measured.recording.origin.values["seed"] == 3


def test_an_unknown_recorder_is_told(measured):
    measured.record("oscilloscope", 0)
    assert "not 'oscilloscope'" in measured.error and not measured.busy and measured.recording is None


def test_a_manual_bench_is_recorded_over_its_first_minute_at_most(measured, monkeypatch):
    monkeypatch.setattr(state, "MAX_RECORDED_S", 10.0)
    measured.bench.mode = "manual"
    assert measured.bench.computed_until > 10.0
    record(measured, "logger", 0)
    assert measured.recording["time_s"][-1] == pytest.approx(10.0)
