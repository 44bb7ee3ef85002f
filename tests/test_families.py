"""Families of runs without a browser: the summary figures against closed forms, pins and their labels,
sweeps against direct runs of the model, cancelling, the CSV, refusals, and the card's document."""

import io
import math
import time

import numpy as np
import pandas as pd
import panel as pn
import pytest
from bokeh.core.validation import check_integrity
from bokeh.document import Document

from app.bench.setups import SAMPLE_INTERVAL
from app.bench.state import BenchSession
from app.dashboard import Dashboard
from app.families.state import MAX_PINS, PALETTE, SWEEP_RANGES, Families, pin_labels
from app.families.view import FamilyPanel
from app.serving import workers
from model import simulate
from model.parameters import MAX_RECOMMENDED_FILL
from model.schema import COLUMN_NAMES
from model.summary import (
    SUMMARIES,
    peak_oil_temperature,
    peak_turbine_torque,
    steady_slip,
    summarize,
    time_to_stop,
)

LOCK = [{"time_s": 1.0, "action": "brake_lock"}]


@pytest.fixture
def families():
    family = Families(bench=BenchSession())
    yield family
    family.stop()


def finish(families, timeout=30.0):
    """Poll the sweep until it is done, as the dashboard's callback does; the run counts seen while it ran."""
    deadline, seen = time.monotonic() + timeout, []
    while families.poll():
        seen.append(len(families.sweep))
        assert time.monotonic() < deadline, "the sweep did not finish"
        time.sleep(0.01)
    return seen


def direct(bench, **parameters):
    """The run ``model.simulate`` gives for the session's setup with ``parameters`` changed."""
    return simulate(
        "braking", sample_interval=SAMPLE_INTERVAL["scripted"], **{**bench.model_parameters(), **parameters}
    )


# --- summary figures ----------------------------------------------------------


def test_peak_torque_keeps_the_sign_of_the_largest_magnitude():
    assert peak_turbine_torque({"turbine_torque_Nm": np.array([-5.0, 3.0, -9.0, 8.0])}) == -9.0
    assert peak_turbine_torque({"turbine_torque_Nm": np.array([1.0, 7.5, -2.0])}) == 7.5


def test_steady_slip_is_the_mean_of_the_last_tenth():
    time_s = np.linspace(0.0, 10.0, 1001)
    ramp = 0.02 + 0.003 * time_s
    # The mean of a line over [9, 10] s is its value at 9.5 s.
    assert steady_slip({"time_s": time_s, "slip": ramp}) == pytest.approx(0.02 + 0.003 * 9.5, rel=1e-12)
    undefined = ramp.copy()
    undefined[950:960] = np.nan
    assert steady_slip({"time_s": time_s, "slip": undefined}) == pytest.approx(0.02 + 0.003 * 9.5, rel=1e-3)
    assert math.isnan(steady_slip({"time_s": time_s, "slip": np.full_like(time_s, np.nan)}))


def test_time_to_stop_is_the_interpolated_crossing_of_1_rpm_after_the_lock():
    time_s = np.linspace(0.0, 3.0, 301)
    speed = np.clip(1000.0 - 2000.0 * (time_s - 1.0), 0.0, 1000.0)
    columns = {"time_s": time_s, "turbine_speed_rpm": speed}
    # 1000 rpm falling at 2000 rpm/s from the lock at 1 s reaches 1 rpm 999/2000 s later, between two samples.
    assert time_to_stop(columns, LOCK) == pytest.approx(999.0 / 2000.0, rel=1e-12)
    assert math.isnan(time_to_stop(columns, [])), "no brake lock, no time to stop"
    assert math.isnan(time_to_stop({"time_s": time_s, "turbine_speed_rpm": np.full_like(time_s, 500.0)}, LOCK))
    assert time_to_stop({"time_s": time_s, "turbine_speed_rpm": np.zeros_like(time_s)}, LOCK) == 0.0


def test_peak_oil_temperature_is_the_maximum():
    time_s = np.linspace(0.0, 10.0, 1001)
    assert peak_oil_temperature({"oil_temperature_C": 25.0 + 10.0 * np.sin(np.pi * time_s / 10.0)}) == pytest.approx(
        35.0, rel=1e-12
    )


def test_a_braking_runs_figures():
    run = simulate("braking")
    figures = summarize(run)
    assert list(figures) == [summary.key for summary in SUMMARIES]
    held = next(event["time_s"] for event in run.events if event["label"] == "turbine held")
    assert figures["time_to_stop"] == pytest.approx(held - 1.0, abs=0.01), "the bench's own event locates the stop"
    assert figures["steady_slip"] == pytest.approx(1.0), "held, the turbine stands while the pump turns"
    assert figures["peak_turbine_torque"] == pytest.approx(np.max(run["turbine_torque_Nm"]))
    assert math.isnan(summarize(simulate("runup"))["time_to_stop"]), "a run-up never locks the brake"


# --- pins -----------------------------------------------------------------------


def test_pins_are_named_by_what_differs(families):
    bench = families.bench
    families.pin()
    assert [pin.label for pin in families.pins] == ["as default"]
    bench.fill_percent = 60.0
    families.pin()
    assert [pin.label for pin in families.pins] == ["fill 80 %", "fill 60 %"]
    bench.J2 = 0.8
    families.pin()
    assert families.pins[2].label == "fill 60 %, J2 0.8 kg·m²"
    assert len({pin.colour for pin in families.pins}) == 3 and families.revision > 0
    assert families.pins[1].columns["time_s"][-1] == pytest.approx(6.0), "the whole run, finished"


def test_pin_labels_name_the_mode_where_modes_differ():
    defaults = {
        "mode": "braking",
        "fill_percent": 80.0,
        "J1": 0.06,
        "J2": 0.35,
        "L": 2.0,
        "Phi": 0.3,
        "characteristic": "paper",
        "coupling": "fluid",
        "shafts": "rigid",
        "drive_stiffness": 20.9,
        "driven_stiffness": 20.9,
        "motor_model": "induction",
        "motor_torque": 26.6,
        "relay_class": "10",
        "brake_torque": 26.6,
        "motor_ripple_percent": 0.0,
        "motor_ripple_frequency": 25.0,
        "load_ripple_percent": 0.0,
        "load_ripple_frequency": 25.0,
    }
    assert pin_labels([{**defaults, "mode": "mode2"}]) == ["mode2"]
    assert pin_labels([defaults, {**defaults, "mode": "runup"}]) == ["braking", "runup"]
    assert pin_labels([defaults, defaults]) == ["as default", "as default (2)"]
    assert pin_labels([{**defaults, "motor_model": "constant"}]) == ["motor constant"]


def test_a_seventh_pin_is_refused(families):
    for fill in range(40, 40 + 5 * MAX_PINS, 5):
        families.bench.fill_percent = float(fill)
        families.pin()
    assert len(families.pins) == MAX_PINS and families.error == ""
    families.pin()
    assert len(families.pins) == MAX_PINS and families.error == "at most 6 runs can be pinned: remove one first"
    families.remove(2)
    families.pin()
    assert families.error == "" and sorted(pin.colour for pin in families.pins) == sorted(PALETTE)


def test_pins_hide_and_go(families):
    families.pin()
    families.bench.fill_percent = 60.0
    families.pin()
    families.set_visible(0, False)
    assert [pin.visible for pin in families.pins] == [False, True]
    families.remove(0)
    assert [pin.label for pin in families.pins] == ["fill 60 %"]
    families.remove(5)
    assert families.error == "there is no pinned run 5; pins are numbered from 0 to 0"


def test_a_playing_or_unplayed_run_is_not_pinned(families):
    bench = families.bench
    bench.play(0.0)
    families.pin()
    assert families.pins == [] and families.error == "pause the run, or let it finish, before pinning it"
    bench.reset()
    families.pin()
    assert families.pins == [] and families.error == "nothing has been played yet: press Play, then Pin"
    bench.play(0.0)
    bench.pause(2.5)
    families.pin()
    assert families.error == "" and families.pins[0].columns["time_s"][-1] == pytest.approx(2.5)


# --- sweeps -----------------------------------------------------------------------


def test_sweep_runs_equal_direct_runs_and_come_in_as_they_finish(families):
    families.pin()
    families.start_sweep("fill_percent", 50.0, 90.0, 5)
    assert families.busy and families.progress == (0, 5) and families.sweep_status == "running"
    seen = finish(families)
    assert any(0 < count < 5 for count in seen), "the first runs are in before the last are done"
    assert families.progress == (5, 5) and families.sweep_status == "done" and not families.busy
    assert [run.value for run in families.runs[1:]] == [50.0, 60.0, 70.0, 80.0, 90.0]
    for run in families.sweep:
        expected = direct(families.bench, fill=run.value / 100.0)
        np.testing.assert_allclose(run.columns["turbine_speed_rpm"], expected["turbine_speed_rpm"], rtol=1e-12)
        assert run.summary == pytest.approx(summarize(expected), nan_ok=True)
    points = families.summary_points("peak_turbine_torque")
    assert points["value"] == [50.0, 60.0, 70.0, 80.0, 90.0] and np.all(np.diff(points["figure"]) > 0), (
        "more oil, more torque"
    )
    families.start_sweep("J2", 0.3, 0.9, 2)
    assert families.sweep == [] and len(families.pins) == 1, "a new sweep replaces the last one's runs, not the pins"
    finish(families)
    assert [run.label for run in families.runs] == ["as default", "sweep: J2 0.3 kg·m²", "sweep: J2 0.9 kg·m²"]


def test_a_relay_trip_and_an_over_fill_are_marked_on_the_family_as_on_the_run(families):
    families.start_sweep("fill_percent", 70.0, 90.0, 3)
    finish(families)
    over = direct(families.bench, fill=0.9)
    trips = [event["time_s"] for event in over.events if event["action"] == "relay_tripped"]
    assert len(trips) == 1 and 5 < trips[0] < 6, "the 90 % braking run trips the motor's relay"
    assert [run.over_filled for run in families.swept] == [False, False, True]
    assert [len(run.alarms) for run in families.swept] == [0, 0, 1]
    points = families.alarm_points()
    assert points["time_s"] == pytest.approx(trips, abs=1e-12)
    # On the run's line: between its samples either side of the trip.
    after = int(np.searchsorted(over["time_s"], trips[0]))
    for name in ("turbine_speed_rpm", "turbine_torque_Nm"):
        around = over[name][after - 1 : after + 1]
        assert min(around) - 1e-9 <= points[name][0] <= max(around) + 1e-9
    assert [str(label) for label in points["label"]] == ["relay tripped"]
    assert families.summary_points("peak_turbine_torque")["warned"] == [False, False, True]
    # As the card draws them: the cross and its name on both plots, the run's label saying it was over-filled.
    panel = FamilyPanel(families=families)
    assert panel.alarms_source.data["time_s"] == points["time_s"]
    assert panel.runs_source.data["label"][-1] == "sweep: fill 90 % · over-filled"
    families.bench.fill_percent = 90.0
    families.bench.finish()
    families.pin()
    assert families.pins[0].over_filled and [label.id for _, label in families.pins[0].alarms] == [
        "event.relay_tripped"
    ]


def test_cancel_keeps_the_runs_done_and_stops_the_rest(families):
    families.start_sweep("brake_torque", 10.0, 45.0, 8)
    deadline = time.monotonic() + 30
    while families.poll() and not families.sweep:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    families.cancel_sweep()
    kept = len(families.sweep)
    assert 1 <= kept < 8 and families.sweep_status == "cancelled" and not families.busy
    assert not any(job._process.is_alive() for job in workers._running), "no worker of the sweep runs on"
    time.sleep(0.3)
    assert not families.poll() and len(families.sweep) == kept
    for run in families.sweep:
        expected = direct(families.bench, brake_torque=run.value)
        np.testing.assert_allclose(run.columns["turbine_torque_Nm"], expected["turbine_torque_Nm"], rtol=1e-12)


def test_the_csv_holds_every_run_under_its_label(families):
    families.pin()
    families.bench.fill_percent = 60.0
    families.pin()
    families.start_sweep("L", 1.0, 4.0, 2)
    finish(families)
    frame = pd.read_csv(io.StringIO(families.csv()))
    assert list(frame.columns) == ["run", *COLUMN_NAMES]
    assert list(frame["run"].unique()) == ["fill 80 %", "fill 60 %", "sweep: L 1", "sweep: L 4"]
    for run in families.runs:
        rows = frame[frame["run"] == run.label]
        for name in ("time_s", "turbine_speed_rpm", "oil_temperature_C"):
            np.testing.assert_allclose(rows[name], run.columns[name], rtol=1e-8)
    assert families.csv_filename() == "family-of-runs.csv"


def test_a_manual_bench_is_not_swept(families):
    families.bench.mode = "manual"
    families.start_sweep("fill_percent", 50.0, 90.0, 3)
    assert families.error.startswith("the manual bench has no script to run again") and not families.busy


@pytest.mark.parametrize(
    ("field", "low", "high", "steps", "message"),
    [
        ("fill_percent", 50.0, 90.0, 1, "a sweep takes from 2 to 10 steps, not 1"),
        ("fill_percent", 50.0, 90.0, 11, "a sweep takes from 2 to 10 steps, not 11"),
        ("fill_percent", 50.0, 90.0, 2.5, "a sweep takes from 2 to 10 steps, not 2.5"),
        ("fill_percent", 50.0, 120.0, 3, "sweep: Oil fill = 120.0 is outside its valid range [0, 100] %"),
        ("fill_percent", None, 90.0, 3, "sweep: give From and To as numbers in [0, 100] %, not None and 90.0"),
        ("fill_percent", 60.0, 60.0, 3, "sweep: From and To are both fill 60 %: give two different values"),
        ("J2", 0.1, 0.9, 3, "sweep: J2 0.1 kg·m²: J_flywheel = 0.25 kg m^2 must be smaller than J2 = 0.1 kg m^2"),
        (
            "mode",
            1.0,
            2.0,
            3,
            "'mode' cannot be swept; choose one of fill_percent, J1, J2, L, Phi, motor_torque, brake_torque",
        ),
    ],
)
def test_a_bad_sweep_is_refused_with_a_message(families, field, low, high, steps, message):
    families.start_sweep(field, low, high, steps)
    assert families.error.startswith(message) and not families.busy and families.sweep_status == "idle"


# --- the card -------------------------------------------------------------------


def test_the_card_draws_the_family_and_passes_bokehs_checks(families):
    panel = FamilyPanel(families=families, language="fr")
    doc = Document()
    pn.panel(panel).server_doc(doc)
    families.pin()
    families.start_sweep("fill_percent", 50.0, 90.0, 3)
    finish(families)
    issues = check_integrity(list(doc.models))
    assert [issue.code for issue in issues.error + issues.warning] == []
    # In the panel's language: the words around the settings, the settings' short names and decimal mark.
    assert panel.runs_source.data["label"] == [
        "par défaut",
        "balayage : remplissage 50 %",
        "balayage : remplissage 70 %",
        "balayage : remplissage 90 % · trop rempli",
    ]
    assert [str(run.label) for run in families.swept] == ["sweep: fill 50 %", "sweep: fill 70 %", "sweep: fill 90 %"]
    assert panel.summary_source.data["value"] == [50.0, 70.0, 90.0]
    assert panel.progress.object == "3 essais sur 3"
    assert panel.summary_plot.xaxis[0].axis_label == "Remplissage d'huile [%]"
    families.set_visible(0, False)
    assert panel.runs_source.data["label"][0] == "balayage : remplissage 50 %", "a hidden pin leaves the plot"


def test_the_dashboard_builds_the_card_on_demand_and_stops_the_sweep_on_close():
    dashboard = Dashboard()
    assert dashboard.family_panel is None and not dashboard.family_slot.visible
    dashboard.open_families.value = True
    assert dashboard.family_slot.visible and dashboard.family_slot.objects[0].title == "Families of runs"
    dashboard.open_families.value = False
    assert not dashboard.family_slot.visible, "the button closes the card it opened"
    dashboard.open_families.value = True
    doc = Document()
    pn.panel(dashboard).server_doc(doc)
    assert check_integrity(list(doc.models)).error == []
    dashboard.families.start_sweep("fill_percent", 50.0, 90.0, 10)
    assert dashboard.families.busy and dashboard._poll_callback is not None, "the dashboard polls the sweep"
    dashboard.close()
    assert not dashboard.families.busy and dashboard._poll_callback is None
    assert not any(job._process.is_alive() for job in workers._running)


def test_the_default_fill_sweep_stays_within_the_recommended_fill():
    low, high = SWEEP_RANGES["fill_percent"]
    assert high <= 100 * MAX_RECOMMENDED_FILL
    for fill in (low, high):
        assert BenchSession(fill_percent=fill).run.warnings == [], fill
