"""A recorder's sensors against closed forms, and the analysis of what they record (issue 21 §3 and D2)."""

import io
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ModelInputError, make_parameters, simulate
from model.cli import main
from model.compare import MAX_WINDOW_S, resolution, smoothing_window, speed_noise, torques_from_speeds
from model.fit import fit
from model.importer import import_csv
from model.sensors import PRESETS, TORQUES, Recorder, as_recorder, meter_torque, pulse_speeds

T = np.linspace(0.0, 2.0, 20001)


def test_a_pulse_tachometer_counts_every_pulse_of_the_angle_turned_in_steps_of_its_resolution():
    speed = 900.0 + 400.0 * np.sin(3.0 * T)  # [rpm]
    samples = np.arange(0.0, 2.0 + 1e-9, 0.005)
    counted = pulse_speeds(T, speed, samples, 1200, start_angle=0.37)
    step = 60.0 / (1200 * 0.005)
    assert step == as_recorder("bench").speed_resolution == 10.0
    np.testing.assert_allclose(counted[1:] / step, np.round(counted[1:] / step), atol=1e-9)
    turns = (900.0 * 2.0 + 400.0 / 3.0 * (1.0 - math.cos(6.0))) / 60.0  # the integral of the speed, by hand
    assert abs(np.sum(counted[1:]) * 0.005 / 60.0 - turns) <= 1.0 / 1200  # the counts telescope: one pulse at most


def test_a_torque_meter_is_a_first_order_low_pass_with_its_corner_at_its_bandwidth():
    ramp = meter_torque(T, 50.0 * T, bandwidth_Hz=20.0)
    rate = 2.0 * math.pi * 20.0
    np.testing.assert_allclose(ramp, 50.0 * T - 50.0 / rate * (1.0 - np.exp(-rate * T)), atol=1e-9)
    for frequency, gain in ((20.0, 1.0 / math.sqrt(2.0)), (60.0, 1.0 / math.sqrt(10.0))):
        reading = meter_torque(T, np.sin(2.0 * math.pi * frequency * T), bandwidth_Hz=20.0)
        assert np.max(np.abs(reading[T > 1.0])) == pytest.approx(gain, rel=2e-3)
    assert np.array_equal(meter_torque(T, 50.0 * T, math.inf), 50.0 * T)


def test_a_recorder_samples_only_what_a_bench_measures_with_its_noise_seeded():
    truth = simulate("braking", sample_interval=0.0005)
    recording = simulate("braking", recorder=as_recorder("bench", seed=4))
    assert recording.channels == [
        "motor_speed_rpm",
        "pump_speed_rpm",
        "turbine_speed_rpm",
        "pump_torque_Nm",
        "turbine_torque_Nm",
        "oil_temperature_C",
    ]
    assert np.allclose(np.diff(recording["time_s"]), 0.005)
    filtered = np.interp(
        recording["time_s"], truth["time_s"], meter_torque(truth["time_s"], truth["turbine_torque_Nm"], 200.0)
    )
    assert np.std(recording["turbine_torque_Nm"] - filtered) == pytest.approx(PRESETS["bench"].torque_noise, rel=0.08)
    again = simulate("braking", recorder=as_recorder("bench", seed=4))
    other = simulate("braking", recorder=as_recorder("bench", seed=5))
    assert np.array_equal(again["turbine_torque_Nm"], recording["turbine_torque_Nm"])
    assert not np.array_equal(other["turbine_torque_Nm"], recording["turbine_torque_Nm"])
    ideal = simulate("braking", recorder="ideal")
    assert np.allclose(
        ideal["turbine_speed_rpm"], np.interp(ideal["time_s"], truth["time_s"], truth["turbine_speed_rpm"])
    )


def test_a_recording_is_written_marked_as_simulated_and_reads_back_unchanged():
    recording = simulate("mode2", duration=2.0, recorder="logger")
    buffer = io.StringIO()
    recording.to_csv(buffer)
    first = buffer.getvalue().splitlines()[0]
    assert first == "# mode2 simulated with the recorder 'logger' (seed 0): not a measurement"
    back = import_csv(buffer.getvalue())
    assert back.channels == recording.channels
    for channel in recording.channels:
        np.testing.assert_allclose(back[channel], recording[channel], rtol=1e-8)


def test_an_unknown_recorder_is_refused_by_name():
    with pytest.raises(
        ModelInputError, match="recorder must be a Recorder or one of ideal, bench, logger, not 'bench2'"
    ):
        simulate("mode2", recorder="bench2")


def test_the_command_line_writes_a_recorders_csv_and_fits_through_its_lags(tmp_path, capsys):
    out = str(tmp_path / "r.csv")
    assert main(["run", "--mode", "mode2", "--duration", "3", "--recorder", "logger", "--seed", "2", "--out", out]) == 0
    assert "61 samples of the recorder 'logger' (seed 2)" in capsys.readouterr().out
    assert (tmp_path / "r.csv").read_text().startswith("# mode2 simulated with the recorder 'logger' (seed 2)")
    assert main(["fit", out, "--mode", "mode2", "--fit", "Phi", "--recorder", "logger", "--set", "Phi=0.36"]) == 0
    assert capsys.readouterr().out.startswith("Phi = 0.3")
    lock = ["--exclude", "pump_torque_Nm,turbine_torque_Nm=0.98:1.12", "--exclude", "oil_temperature_C=-inf:inf"]
    assert main(["fit", out, "--mode", "mode2", "--fit", "Phi", "--recorder", "logger", *lock]) == 0
    after = capsys.readouterr().out.split("after:")[1]
    samples = {line.split()[0]: int(line.split()[-1]) for line in after.strip().splitlines()[1:]}
    # The logger's samples at 1.0, 1.05 and 1.1 s are out of the torques; the temperature is out of the fit.
    speeds = {"motor_speed_rpm": 61, "pump_speed_rpm": 61, "turbine_speed_rpm": 61}
    assert samples == {**speeds, "pump_torque_Nm": 58, "turbine_torque_Nm": 58}
    assert main(["run", "--mode", "mode2", "--seed", "2", "--out", out]) == 2
    assert capsys.readouterr().err.endswith("--seed sets a recorder's noise; give --recorder too\n")


# --- D2: the analysis on quantized speeds ------------------------------------------------------------------


def test_a_quantized_speeds_noise_is_its_steps_uniform_error():
    ramp = np.linspace(0.0, 1000.0, 4001) + 0.123  # a ramp crosses every level evenly: a uniform error
    rounded = np.round(ramp / 10.0) * 10.0
    assert resolution(rounded) == pytest.approx(10.0)
    assert speed_noise(rounded) == pytest.approx(np.std(rounded - ramp), rel=0.05)
    assert speed_noise(rounded) == pytest.approx(10.0 / math.sqrt(12.0), rel=0.01)
    noisy = ramp + np.random.default_rng(1).normal(0.0, 2.0, ramp.size)
    assert resolution(noisy) == 0.0
    assert speed_noise(noisy) == pytest.approx(2.0, rel=0.1)


def test_torques_from_quantized_speeds_stay_within_half_a_newton_metre_away_from_events():
    """The issue's case: 10 rpm quantization at 5 ms gave a 5-sample window and 1.1 N m rms on M_T."""
    result = simulate("mode2", sample_interval=0.005)
    t = result["time_s"]
    rounded = [np.round(result[c] / 10.0) * 10.0 for c in ("pump_speed_rpm", "turbine_speed_rpm")]
    torques = torques_from_speeds(t, *rounded, make_parameters(result.parameters))
    away = t > 0.15
    for event in result.events:
        away &= np.abs(t - event["time_s"]) > 0.15
    error = torques["turbine_torque_Nm"][away] - result["turbine_torque_Nm"][away]
    assert np.sqrt(np.mean(error**2)) < 0.5
    assert torques["window"] > 5


@pytest.mark.parametrize("mode", ["mode1", "braking"])
def test_torques_from_a_bench_recorders_speeds_follow_the_simulators_own(mode):
    truth = simulate(mode, sample_interval=0.0005)
    recording = simulate(mode, recorder="bench")
    t = recording["time_s"]
    torques = torques_from_speeds(
        t, recording["pump_speed_rpm"], recording["turbine_speed_rpm"], make_parameters(truth.parameters)
    )
    away = t > 0.15
    for event in truth.events:
        away &= np.abs(t - event["time_s"]) > 0.15
    error = torques["turbine_torque_Nm"][away] - np.interp(t, truth["time_s"], truth["turbine_torque_Nm"])[away]
    assert np.sqrt(np.mean(error**2)) < 0.5


@settings(max_examples=60, deadline=None)
@given(dt=st.floats(0.0005, 0.2), noise=st.floats(0.0, 5.0), inertia=st.floats(0.01, 1.0))
def test_the_automatic_window_spans_at_most_a_tenth_of_a_second_or_three_samples(dt, noise, inertia):
    window = smoothing_window(noise, dt, inertia)
    assert window % 2 == 1 and window >= 3
    assert (window - 1) * dt <= MAX_WINDOW_S + 1e-9 or window == 3


def test_a_recorder_is_a_value_with_its_resolution():
    custom = Recorder(0.01, 60, 50.0, 0.1, 0.0, seed=3)
    assert custom.speed_resolution == pytest.approx(100.0)
    assert as_recorder(custom) is custom and as_recorder(custom, seed=4).seed == 4


SHAFT_SPEEDS = ("pump_speed_rpm", "turbine_speed_rpm")


def _fit_z(seed, recorder, channels=SHAFT_SPEEDS, exclude=None):
    """The fitted L and Phi's distances from their true values, in standard errors, on a logger's recording."""
    truth = make_parameters()
    recording = simulate("mode2", duration=3.0, recorder=as_recorder("logger", seed))
    fitted = fit(
        recording,
        "mode2",
        ["L", "Phi"],
        channels=list(channels),
        exclude=exclude,
        recorder=recorder,
        L=1.2 * truth.L,
        Phi=1.2 * truth.Phi,
    )
    return {name: (fitted.values[name] - getattr(truth, name)) / fitted.stderr[name] for name in ("L", "Phi")}


def test_the_fit_on_a_recorders_speeds_finds_the_truth_within_two_standard_errors_in_18_of_20_seeds():
    distances = [_fit_z(seed, "logger") for seed in range(20)]
    for name in ("L", "Phi"):
        assert sum(abs(z[name]) <= 2.0 for z in distances) >= 18, name
    # Fitted as if the speeds were instantaneous, the tachometers' 25 ms lag biases Phi far beyond its error.
    assert abs(_fit_z(0, None)["Phi"]) > 5.0


LOCK_S = (1.0, 1.1)
"""Mode 2's clutch engages at 1.0 s and locks at 1.03 s; the logger's meters (8 ms time constant) have
settled from the jumps by 1.1 s [s]."""


def test_with_the_meters_the_fits_errors_are_honest_once_the_clutchs_lock_is_left_out():
    """Honest errors put 95.4 % of the distances within 2, so 18 of 20 or more with probability 0.94, and
    their RMS within [0.69, 1.31] with probability 0.95 (chi-squared, 20 degrees of freedom); the seeds
    are fixed, so the outcome is too.  The RMS also catches errors too large, which the count cannot.
    With the meters' jumps in, Phi's errors are some 40 % optimistic and both fail."""
    exclude = {channel: [LOCK_S] for channel in TORQUES}
    left_out = [_fit_z(seed, "logger", SHAFT_SPEEDS + TORQUES, exclude) for seed in range(20)]
    for name in ("L", "Phi"):
        assert sum(abs(z[name]) <= 2.0 for z in left_out) >= 18, name
        assert 0.69 <= math.sqrt(np.mean([z[name] ** 2 for z in left_out])) <= 1.31, name
    kept = [_fit_z(seed, "logger", SHAFT_SPEEDS + TORQUES)["Phi"] for seed in range(20)]
    assert sum(abs(z) <= 2.0 for z in kept) < 18
    assert math.sqrt(np.mean(np.square(kept))) > 1.31
