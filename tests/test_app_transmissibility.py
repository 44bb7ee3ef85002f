"""The coupling as a vibration damper on the dashboard (issue 21 §2), without a browser: the ripple inputs, the
vibration mode that sets them, the sampling that keeps a ripple on the time plots, and the transmissibility plot,
each against the model run or linearised directly."""

import numpy as np
import pytest

from app.bench.columns import run_data
from app.bench.state import BenchSession
from app.bench.transmissibility import FREQUENCIES, Transmissibility, TransmissibilityFigure
from app.dashboard import Dashboard
from app.inputs import BY_KEY, PARAMETER_INPUTS
from model import ModelInputError, frequency_response, simulate
from model.parameters import describe
from tests.test_app_views import issues_of

RIPPLE_INPUTS = ("motor_ripple_percent", "motor_ripple_frequency", "load_ripple_percent", "load_ripple_frequency")


def _ripples(bench):
    return tuple(getattr(bench, field) for field in RIPPLE_INPUTS)


def _dominant_frequency(run, column, start=1.0):
    """The frequency [Hz] of the largest peak of ``column``'s spectrum after ``start`` [s] of ``run``."""
    time, values = np.asarray(run["time_s"]), np.asarray(run[column])
    values = values[time >= start] - np.mean(values[time >= start])
    step = time[1] - time[0]
    spectrum = np.abs(np.fft.rfft(values * np.hanning(len(values))))
    return np.fft.rfftfreq(len(values), step)[np.argmax(spectrum)]


def test_the_ripples_are_parameter_inputs_in_the_models_units_and_ranges():
    assert set(RIPPLE_INPUTS) <= set(PARAMETER_INPUTS)
    share, frequency = BY_KEY["motor_ripple_percent"], BY_KEY["motor_ripple_frequency"]
    assert share.range == (0.0, 100.0 * describe("motor_ripple")["max"]) == (0.0, 50.0)
    assert frequency.range == (describe("motor_ripple_frequency")["min"], describe("motor_ripple_frequency")["max"])
    assert _ripples(BenchSession()) == (0.0, 25.0, 0.0, 25.0)
    assert BY_KEY["motor_ripple_percent"].from_link("20") == 20.0


def test_choosing_the_vibration_mode_sets_its_ripple_and_another_mode_none():
    bench = BenchSession()
    bench.mode = "vibration"
    assert _ripples(bench) == (20.0, 4.0, 0.0, 25.0) and bench.error == ""
    expected = simulate("vibration", sample_interval=0.01)
    np.testing.assert_allclose(bench.run["turbine_speed_rpm"], expected["turbine_speed_rpm"], rtol=1e-12)
    assert bench.run.parameters["motor_ripple"] == 0.2
    bench.motor_ripple_percent = 10.0
    assert bench.run.parameters["motor_ripple"] == pytest.approx(0.1)
    bench.mode = "mode2"
    assert _ripples(bench) == (0.0, 25.0, 0.0, 25.0)
    np.testing.assert_allclose(bench.run["turbine_speed_rpm"], simulate("mode2")["turbine_speed_rpm"], rtol=1e-12)
    bench.mode = "vibration"
    assert _ripples(bench) == (20.0, 4.0, 0.0, 25.0), "the mode's own, not what was typed under it before"


def test_a_link_to_the_vibration_mode_gives_its_ripple_unless_the_link_gives_another():
    assert _ripples(BenchSession.from_link({"mode": "vibration"}))[:2] == (20.0, 4.0)
    bench = BenchSession.from_link({"mode": "vibration", "motor_ripple_percent": "5", "fill_percent": "70"})
    assert (bench.motor_ripple_percent, bench.motor_ripple_frequency, bench.fill_percent) == (5.0, 4.0, 70.0)
    assert bench.run.parameters["motor_ripple"] == pytest.approx(0.05) and bench.error == ""


def test_a_lessons_set_up_keeps_its_settings_over_the_modes_and_computes_once():
    bench = BenchSession()
    revision = bench.revision
    bench.set_up("vibration", motor_ripple_frequency=0.5)
    assert _ripples(bench)[:2] == (20.0, 0.5) and bench.revision == revision + 1
    assert bench.run.parameters["motor_ripple_frequency"] == 0.5


def test_a_rigid_shaft_under_the_vibrations_steady_start_is_refused_and_the_mode_put_back():
    bench = BenchSession(mode="runup", coupling="rigid")
    bench.mode = "vibration"
    assert bench.mode == "runup" and "Vibration" in bench.error and _ripples(bench)[0] == 0.0


def test_the_time_plots_receive_the_ripple_at_its_frequency():
    """Sampled finely enough for the ripple (8 samples a period at least where it can be): the page's turbine
    and motor speeds oscillate at the ripple's frequency, not at an alias of it."""
    bench = BenchSession(mode="vibration")
    sent = run_data(bench.run)
    assert np.diff(sent["time_s"][:2])[0] == pytest.approx(0.01)
    for column in ("turbine_speed_rpm", "motor_speed_rpm"):
        assert _dominant_frequency(sent, column) == pytest.approx(4.0, abs=0.34)
    assert np.ptp(sent["turbine_speed_rpm"][sent["time_s"] > 2.0]) > 4.0, "±2.3 rpm at the flywheel"
    bench.motor_ripple_frequency = 25.0
    sent = run_data(bench.run)
    assert np.diff(sent["time_s"][:2])[0] == pytest.approx(0.005)
    assert _dominant_frequency(sent, "motor_speed_rpm") == pytest.approx(25.0, abs=0.34)
    manual = BenchSession(mode="manual", motor_ripple_percent=10.0)
    assert manual._simulator.sample_interval == pytest.approx(0.01), "a manual run's rows last a session"


def test_a_live_ripple_change_that_wants_finer_samples_recomputes_the_run_else_it_acts_live():
    bench = BenchSession(mode="vibration")
    bench.play(0.0)
    bench.motor_ripple_frequency = 6.0
    bench.held("playing", 1.0)
    assert bench.status == "playing" and bench.keep_until == 1.0, "still 10 ms: acted at the playback time"
    bench.motor_ripple_frequency = 30.0
    bench.held("playing", 2.0)
    assert bench.status == "finished" and bench.keep_until is None
    assert np.diff(bench.run["time_s"][:2])[0] == pytest.approx(0.002)


def _expected(bench, coupling, **changes):
    """The gain the model gives for ``bench``'s mode with ``changes`` (model parameters) and ``coupling``."""
    return frequency_response(
        bench.mode, frequencies=FREQUENCIES, **{**changes, "coupling": coupling, "motor_ripple_frequency": 4.0}
    )["gain"].to_numpy()


def test_the_plot_shows_the_models_response_for_the_present_inputs_with_the_ripple_set_marked():
    bench = BenchSession(mode="vibration")
    plot = Transmissibility(bench=bench)
    assert plot.shown and (plot.source, plot.output) == ("motor_torque", "turbine_speed_rpm")
    np.testing.assert_allclose(plot.data["fluid_gain"], _expected(bench, "fluid"), rtol=1e-12)
    np.testing.assert_allclose(plot.data["rigid_gain"], _expected(bench, "rigid"), rtol=1e-12)
    # The coupling damps what is fast, a fifth of the rigid shaft's at 10 Hz, but not what is slow.
    fast, slow = np.searchsorted(FREQUENCIES, 10.0), np.searchsorted(FREQUENCIES, 0.1)
    assert plot.data["fluid_gain"][fast] < 0.3 * plot.data["rigid_gain"][fast]
    assert plot.data["fluid_gain"][slow] > 0.9 * plot.data["rigid_gain"][slow]
    bench.param.update(fill_percent=60.0, J2=0.5)
    np.testing.assert_allclose(plot.data["fluid_gain"], _expected(bench, "fluid", fill=0.6, J2=0.5), rtol=1e-12)
    np.testing.assert_allclose(plot.data["rigid_gain"], _expected(bench, "rigid", fill=0.6, J2=0.5), rtol=1e-12)
    for frequency in (4.0, 0.7, 33.0):
        bench.motor_ripple_frequency = frequency
        at = {
            coupling: frequency_response("vibration", frequencies=[frequency], fill=0.6, J2=0.5, coupling=coupling)[
                "gain"
            ][0]
            for coupling in ("fluid", "rigid")
        }
        assert plot.marker["frequency_Hz"] == [frequency, frequency]
        assert plot.marker["gain"] == pytest.approx([at["fluid"], at["rigid"]], rel=1e-3)


def test_the_plot_is_shown_while_a_ripple_is_set_and_shows_the_brakes_at_the_motor_when_only_it_is_set():
    bench = BenchSession()
    plot = Transmissibility(bench=bench)
    assert not plot.shown
    bench.param.update(load_ripple_percent=10.0, load_ripple_frequency=8.0)
    assert plot.shown and (plot.source, plot.output) == ("load_torque", "motor_speed_rpm")
    expected = frequency_response("braking", input="load_torque", output="motor_speed_rpm", frequencies=FREQUENCIES)
    np.testing.assert_allclose(plot.data["fluid_gain"], expected["gain"], rtol=1e-12)
    assert plot.marker["frequency_Hz"] == [8.0, 8.0]
    bench.motor_ripple_percent = 5.0
    assert (plot.source, plot.output) == ("motor_torque", "turbine_speed_rpm"), "the engine's, when both are set"
    bench.param.update(motor_ripple_percent=0.0, load_ripple_percent=0.0)
    assert not plot.shown
    bench.mode = "vibration"
    assert plot.shown and plot.marker["frequency_Hz"] == [4.0, 4.0]


def test_a_coupling_with_no_steady_running_point_has_no_curve_and_the_plot_says_why():
    bench = BenchSession(mode="vibration")
    plot = Transmissibility(bench=bench)
    bench.brake_torque = 90.0  # above the coupling's stall torque: the brake holds the turbine
    assert plot.missing == ("fluid",) and np.all(np.isnan(plot.data["fluid_gain"]))
    assert np.all(np.isfinite(plot.data["rigid_gain"])) and plot.marker["coupling"] == ["rigid"]
    with pytest.raises(ModelInputError, match="holds the turbine"):
        frequency_response("vibration", brake_torque=90.0)
    drawn = TransmissibilityFigure()
    drawn.draw(plot, "en", "rpm", "N m")
    assert drawn.note.visible and drawn.note.text.startswith("Fluid coupling: no steady running against the brake")
    bench.brake_torque = 26.6
    drawn.draw(plot, "en", "rpm", "N m")
    assert not drawn.note.visible and plot.missing == ()


def test_the_dashboard_draws_it_when_shown_in_the_units_and_language_chosen():
    dashboard = Dashboard(state=BenchSession())
    assert dashboard.transmissibility_plot is None and not dashboard.transmissibility_slot.visible
    bench = dashboard.state
    bench.mode = "vibration"
    drawn = dashboard.transmissibility_plot
    assert dashboard.transmissibility_slot.visible
    curves, marker = drawn.curves.data, drawn.marker.data
    np.testing.assert_allclose(curves["fluid_gain"], _expected(bench, "fluid"), rtol=1e-12)
    assert list(marker["frequency_Hz"]) == [4.0, 4.0] and drawn.span.location == 4.0
    assert drawn.figure.yaxis.axis_label == "gain [rpm per N·m]"
    bench.param.update(speed_unit="rad/s", torque_unit="daN m", language="fr")
    # rad/s per daN·m: the rpm's 2π/60, over the newton-metre's tenth.
    np.testing.assert_allclose(drawn.curves.data["fluid_gain"], _expected(bench, "fluid") * np.pi / 30.0 * 10.0)
    assert drawn.figure.yaxis.axis_label == "gain [rad/s par daN·m]" and drawn.frequency_ticks.args == {"mark": ","}
    assert [item.label.value for item in drawn.figure.legend.items] == [
        "Coupleur hydrodynamique",
        "Arbre rigide",
        "l'ondulation réglée, 4 Hz",
    ]
    bench.mode = "braking"
    assert not dashboard.transmissibility_slot.visible
    assert issues_of(Dashboard(state=BenchSession(mode="vibration"))) == []
