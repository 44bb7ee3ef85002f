"""Metrics, alignment, torques from speeds, and the fit's recovery of known parameters."""

import math
import re
import subprocess
import sys

import numpy as np
import pytest

from model import ModelInputError, dimensionless, make_parameters, simulate
from model.cli import main
from model.compare import align, metrics, torques_from_speeds
from model.fit import FitCancelledError, fit, round_to_uncertainty
from model.importer import Recording, read_recording
from model.parameters import FRICTIONLESS
from tests.test_importer import ROOT

TRUTH = {"L": 2.4, "Phi": 0.26, "J2": 0.42}
NOISE = {"pump_speed_rpm": 3.0, "turbine_speed_rpm": 3.0, "pump_torque_Nm": 0.5, "turbine_torque_Nm": 0.5}


def synthetic(scenario="runup", shift=0.0, seed=7, **parameters):
    """A noisy recording of ``scenario`` made with ``parameters``, its clock started ``shift`` s late."""
    result = simulate(scenario, sample_interval=0.01, **parameters)
    rng = np.random.default_rng(seed)
    keep = result["time_s"] >= shift
    columns = {"time_s": result["time_s"][keep] - shift}
    for channel, sigma in NOISE.items():
        columns[channel] = result[channel][keep] + rng.normal(0.0, sigma, keep.sum())
    return Recording(columns, {c: c for c in columns}, [])


def test_metrics_match_a_hand_computation():
    result = simulate("mode2")
    measured = {
        "time_s": np.array([1.5, 2.0, 2.5, 3.0]),
        "turbine_speed_rpm": np.array([900.0, 1200.0, 1300.0, 1390.0]),
    }
    table = metrics(Recording(measured, {}, []), result)["turbine_speed_rpm"]
    simulated = np.interp(measured["time_s"], result["time_s"], result["turbine_speed_rpm"])
    error = simulated - measured["turbine_speed_rpm"]
    assert table["rmse"] == pytest.approx(np.sqrt(np.mean(error**2)))
    assert table["max_error"] == pytest.approx(np.max(np.abs(error)))
    spread = np.sum((measured["turbine_speed_rpm"] - measured["turbine_speed_rpm"].mean()) ** 2)
    assert table["r2"] == pytest.approx(1 - np.sum(error**2) / spread)
    assert table["samples"] == 4


def test_metrics_use_only_the_common_span():
    recording = Recording({"time_s": np.array([-1.0, 0.0, 5.0, 99.0]), "turbine_speed_rpm": np.zeros(4)}, {}, [])
    assert metrics(recording, simulate("mode2"))["turbine_speed_rpm"]["samples"] == 2


def test_a_perfect_recording_scores_perfectly():
    result = simulate("mode2")
    recording = Recording({name: result[name] for name in ("time_s", "turbine_speed_rpm")}, {}, [])
    row = metrics(recording, result)["turbine_speed_rpm"]
    assert row["rmse"] == 0.0 and row["r2"] == 1.0


@pytest.mark.parametrize("shift", [0.0, 0.37, 0.8])
def test_alignment_finds_the_event_onset(shift):
    recording = synthetic("mode2", shift=shift)
    assert align(recording, simulate("mode2")) == pytest.approx(shift, abs=0.011)


@pytest.mark.parametrize("characteristic", ["paper", "example"])
def test_torques_from_speeds_follow_the_model(characteristic):
    """Eq. (18) backwards on simulated speeds gives back the simulated meter torques, with either
    characteristic, on the frictionless bench Eq. (18) describes (meter 4 also carries the pump's bearings,
    0.13 N m, which the speeds cannot tell from the fluid's torque)."""
    result = simulate("mode2", sample_interval=0.002, characteristic=characteristic, **FRICTIONLESS)
    torques = torques_from_speeds(
        result["time_s"],
        result["pump_speed_rpm"],
        result["turbine_speed_rpm"],
        make_parameters(characteristic=characteristic),
    )
    late = result["time_s"] > 1.3
    for channel in ("pump_torque_Nm", "turbine_torque_Nm"):
        assert np.max(np.abs(torques[channel][late] - result[channel][late])) < 0.05
    assert np.max(np.abs(torques["fluid_velocity_m_s"][late] - result["fluid_velocity_m_s"][late])) < 0.01


def test_torques_from_speeds_stay_stable_at_any_sample_interval():
    """The explicit Eq. (18) diverged above 0.034 s intervals; the implicit fluid step does not."""
    result = simulate("mode2", sample_interval=0.1)
    torques = torques_from_speeds(
        result["time_s"], result["pump_speed_rpm"], result["turbine_speed_rpm"], make_parameters()
    )
    late = result["time_s"] > 1.5
    assert all(np.isfinite(torques[c]).all() for c in ("fluid_velocity_m_s", "turbine_torque_Nm"))
    assert np.max(np.abs(torques["turbine_torque_Nm"][late] - result["turbine_torque_Nm"][late])) < 2.5
    assert np.max(np.abs(torques["fluid_velocity_m_s"][late] - result["fluid_velocity_m_s"][late])) < 0.3


def test_noisy_speeds_give_torques_within_half_a_newton_metre():
    """2 rpm of noise at 5 ms: the smoothing derivative keeps M_T within 0.5 N m RMS of the truth, where
    differencing the speeds (the paper's Eq. 18) gives several N m."""
    result = simulate("mode2", sample_interval=0.005)
    rng = np.random.default_rng(7)
    noisy = [result[c] + rng.normal(0.0, 2.0, len(result)) for c in ("pump_speed_rpm", "turbine_speed_rpm")]
    params = make_parameters()
    torques = torques_from_speeds(result["time_s"], *noisy, params)
    late = result["time_s"] > 1.3
    error = torques["turbine_torque_Nm"][late] - result["turbine_torque_Nm"][late]
    assert np.sqrt(np.mean(error**2)) < 0.5 and torques["window"] > 5, "a window chosen from the noise"
    w0 = float(np.max(np.abs(noisy[0]))) * np.pi / 30
    groups = dimensionless.groups(params, w0, turbine_inertia=params.J2 - params.J_flywheel)
    x0 = result["fluid_velocity_m_s"][0] / groups.velocity_scale
    _, _, t2 = dimensionless.torques_from_speeds(
        w0 * result["time_s"], *(n * np.pi / 30 / w0 for n in noisy), groups, x0=x0
    )
    differenced = t2[late] * groups.torque_scale - result["turbine_torque_Nm"][late]
    assert np.sqrt(np.mean(differenced**2)) > 3.0


def test_a_given_smoothing_window_is_used():
    result = simulate("mode2", sample_interval=0.005)
    torques = torques_from_speeds(
        result["time_s"], result["pump_speed_rpm"], result["turbine_speed_rpm"], make_parameters(), window=21
    )
    assert torques["window"] == 21


def test_fit_recovers_known_parameters_from_a_noisy_recording():
    recording = synthetic(**TRUTH)
    result = fit(recording, "runup", ["L", "Phi", "J2"])
    for name, value in TRUTH.items():
        assert result.values[name] == pytest.approx(value, rel=0.05), name
        assert 0 < result.stderr[name] < 0.05 * value
    for channel, sigma in NOISE.items():
        assert result.after[channel]["rmse"] < 1.3 * sigma < result.before[channel]["rmse"]
    assert result.lines()[0].startswith("L = 2.")


def test_fit_with_an_offset_and_the_paper_samples():
    recording = read_recording(ROOT / "assets" / "synthetic-mode2-ms.csv")
    result = fit(recording, "mode2", ["L", "Phi", "J2", "fill"])
    hidden = {"L": 2.3, "Phi": 0.28, "J2": 0.38, "fill": 0.78}
    for name, value in hidden.items():
        assert result.values[name] == pytest.approx(value, rel=0.05), name


def test_fit_can_be_cancelled_and_reports_progress():
    seen = []
    with pytest.raises(FitCancelledError, match="cancelled after 3 simulations"):
        fit(
            synthetic(**TRUTH),
            "runup",
            ["L"],
            progress=lambda n, cost: seen.append(n),
            cancelled=lambda: len(seen) >= 3,
        )
    assert seen == [1, 2, 3]


@pytest.mark.parametrize(
    "names, message",
    [([], "name at least one parameter"), (["motor_model"], "cannot be fitted"), (["L", "L"], "fitted once")],
)
def test_fit_rejects_bad_names(names, message):
    with pytest.raises(ValueError, match=message):
        fit(synthetic(), "runup", names)


def test_excluded_samples_leave_the_fit_on_the_recordings_own_clock():
    """The recorder started 0.3 s into the run: the first half second of its own clock holds 51 samples,
    where the run's clock would hold 21."""
    recording = synthetic("mode2", shift=0.3)
    everywhere = [(-math.inf, math.inf)]
    result = fit(
        recording, "mode2", ["L"], offset=0.3, exclude={"turbine_torque_Nm": [(0.0, 0.5)], "pump_speed_rpm": everywhere}
    )
    assert result.after["turbine_speed_rpm"]["samples"] - result.after["turbine_torque_Nm"]["samples"] == 51
    assert "pump_speed_rpm" not in result.after and "pump_speed_rpm" not in result.before


@pytest.mark.parametrize(
    "exclude, words",
    [
        ([(1.0, 1.1)], "exclude must map channels to lists of (start, end) in seconds"),
        ({"turbine_torque_Nm": (1.0, 1.1)}, "exclude['turbine_torque_Nm'] must be a list of (start, end) pairs"),
        ({"turbine_torque_Nm": [(1.0, math.nan)]}, "must be a list of (start, end) pairs of seconds"),
        ({"turbine_torque_Nm": [("1.0", "1.1")]}, "must be a list of (start, end) pairs of seconds"),
        ({"turbine_torque_Nm": [(1.1, 1.0)]}, "turbine_torque_Nm's interval 1.1 to 1 s must start before it ends"),
        ({"M_T": [(1.0, 1.1)]}, "exclude names 'M_T', which the fit does not compare; it compares pump_speed_rpm,"),
        (dict.fromkeys(NOISE, [(0.0, math.inf)]), "exclude leaves no sample to fit"),
    ],
)
def test_a_bad_exclusion_is_refused_in_one_line_naming_the_option(exclude, words):
    with pytest.raises(ModelInputError) as refusal:
        fit(synthetic(), "runup", ["L"], exclude=exclude)
    assert words in str(refusal.value) and "\n" not in str(refusal.value)


@pytest.mark.parametrize(
    "option, words",
    [
        ("turbine_torque_Nm=1.2:0.9", "--exclude expects CHANNEL[,CHANNEL...]=START:END in seconds"),
        ("turbine_torque_Nm=1.2", "not 'turbine_torque_Nm=1.2'"),
        ("0.9:1.2", "such as --exclude pump_torque_Nm,turbine_torque_Nm=1.0:1.1"),
        ("M_T=0.9:1.2", "exclude names 'M_T', which the fit does not compare"),
    ],
)
def test_a_bad_exclude_option_is_one_line_with_status_2(capsys, option, words):
    sample = str(ROOT / "assets" / "synthetic-braking.csv")
    assert main(["fit", sample, "--mode", "braking", "--fit", "L", "--exclude", option]) == 2
    said = capsys.readouterr().err
    assert said.count("\n") == 1 and words in said, said


def cli(*args):
    return subprocess.run([sys.executable, "-m", "model", *args], capture_output=True, text=True, timeout=120)


def test_cli_import_compare_fit(tmp_path):
    sample = str(ROOT / "assets" / "synthetic-braking.csv")
    done = cli("import-csv", sample, "--out", str(tmp_path / "b.csv"))
    assert done.returncode == 0, done.stderr
    assert "'M_T' -> turbine_torque_Nm" in done.stdout and "decanewton*meter -> N m (x 10)" in done.stdout
    done = cli("compare", sample, "--mode", "braking", "--align")
    assert done.returncode == 0 and "turbine_torque_Nm" in done.stdout
    assert re.search(r"measured time \+ 0\.(49|5)", done.stdout), "the recorder started 0.5 s into the run"
    done = cli("compare", str(ROOT / "assets" / "synthetic-mode2-ms.csv"), "--mode", "mode2")
    assert done.returncode == 0 and "torques computed from the measured speeds by Eq. (18)" in done.stdout
    done = cli("fit", str(ROOT / "assets" / "synthetic-mode2-ms.csv"), "--mode", "mode2", "--fit", "L,J2,fill")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("L = 2.") and " ± " in lines[0]
    assert lines[1].startswith("J2 = 0.3") and lines[1].endswith("kg m^2")
    assert "before:" in done.stdout and "after:" in done.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["import-csv", "absent.csv", "--out", "x.csv"], "cannot read 'absent.csv'"),
        (["compare", "ASSET", "--mode", "braking", "--map", "nothing"], "--map expects NAME=VALUE"),
        (["fit", "ASSET", "--mode", "braking", "--fit", "colour"], "'colour' cannot be fitted"),
    ],
)
def test_cli_errors_are_one_line(tmp_path, args, message):
    args = [str(ROOT / "assets" / "synthetic-braking.csv") if a == "ASSET" else a for a in args]
    done = cli(*args)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and message in done.stderr, done.stderr


def test_a_fit_reports_correlations_and_can_fit_the_recorders_offset():
    recording = read_recording(ROOT / "assets" / "synthetic-braking.csv")
    result = fit(recording, "braking", ["L", "J2"], fit_offset=True)
    assert result.offset == pytest.approx(0.5, abs=0.01), "the sample's recorder started 0.5 s into the run"
    assert result.values["J2"] == pytest.approx(0.38, rel=0.02)
    for a in result.values:
        assert result.correlation[a, a] == pytest.approx(1.0)
        for b in result.values:
            assert result.correlation[a, b] == pytest.approx(result.correlation[b, a])
            assert -1.0 - 1e-9 <= result.correlation[a, b] <= 1.0 + 1e-9
    assert result.correlation_lines()[0].split() == ["L", "J2"]


def test_a_parameter_pushed_to_its_bound_is_flagged():
    """A recording made with a full coupling: the fitted fill ends on its upper bound, 1."""
    recording = simulate("mode2", fill=1.0, sample_interval=0.005)
    result = fit(recording, "mode2", ["fill", "L"], channels=["turbine_speed_rpm"])
    assert result.values["fill"] == pytest.approx(1.0)
    assert result.at_bound == {"fill": "upper"}
    assert "at its upper bound" in result.lines()[0] and "bound" not in result.lines()[1]


@pytest.mark.parametrize(
    ("value", "stderr", "rounded"),
    [
        (0.3718603961547954, 0.0123, 0.372),
        (1234.4, 56.0, 1234.0),
        (1234.4, 560.0, 1230.0),
        (72.345678, 0.98, 72.35),
        (2.0, 0.0, 2.0),
        (2.123456, float("inf"), 2.123456),
        (2.123456, float("nan"), 2.123456),
    ],
)
def test_a_fitted_value_keeps_the_digits_its_standard_error_allows(value, stderr, rounded):
    assert round_to_uncertainty(value, stderr) == rounded


def test_a_fit_the_recording_cannot_determine_is_refused_naming_the_unknown():
    """Locked throughout, the turbine's speed is 0 whatever J2: its uncertainty would be infinite (issue 22, F6),
    and the fit says so instead of printing ``J2 = 0.35 ± inf``."""
    run = simulate("locked_start", duration=2.0, sample_interval=0.01)
    held = Recording({"time_s": run["time_s"], "turbine_speed_rpm": run["turbine_speed_rpm"]}, {}, [])
    with pytest.raises(ModelInputError, match="cannot tell J2: the uncertainty would be infinite"):
        fit(held, "locked_start", ["J2"])


def test_a_recording_with_an_infinite_value_is_refused_before_fitting():
    recording = synthetic()
    recording.columns["turbine_speed_rpm"][5] = np.inf
    with pytest.raises(ModelInputError, match="turbine_speed_rpm holds an infinite value"):
        fit(recording, "runup", ["L"])
