"""The linearised transmissibility against long runs with a ripple, and a rigid line's closed form (issue 21 §2)."""

import numpy as np
import pytest

from model import ModelInputError, frequency_response, make_parameters, simulate
from model.bench import S
from model.cli import main
from model.response import steady_state

AMPLITUDE = 0.02
"""The ripple's share of its torque: small, so that the run stays in the linear range."""
PERIODS = 8
SETTLE_S = 6.0
"""Long enough for the slowest mode (about 0.3 s) to forget the ripple's onset."""


def _ripple_in_a_run(scenario, frequency, output, ripple, **parameters):
    """The amplitude [output unit] and phase [deg] of ``output``'s ripple at ``frequency`` [Hz] in a long run,
    by least squares on its last periods (a sine, a cosine, a level and a drift)."""
    duration = SETTLE_S + PERIODS / frequency
    settings = {**parameters, ripple: AMPLITUDE, f"{ripple}_frequency": frequency}
    run = simulate(scenario, duration=duration, sample_interval=min(0.01, 0.025 / frequency), **settings)
    t = run["time_s"]
    last = t >= duration - PERIODS / frequency
    omega_t = 2.0 * np.pi * frequency * t[last]
    basis = np.column_stack([np.sin(omega_t), np.cos(omega_t), np.ones(last.sum()), t[last] - t[last].mean()])
    (sine, cosine, *_), *_ = np.linalg.lstsq(basis, run[output][last], rcond=None)
    return np.hypot(sine, cosine), np.degrees(np.arctan2(cosine, sine))


def _phase_difference(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


@pytest.mark.parametrize("output", ["turbine_speed_rpm", "turbine_torque_Nm", "pump_torque_Nm"])
@pytest.mark.parametrize(("ripple", "load"), [("motor_ripple", "motor"), ("load_ripple", "load")])
def test_the_linearised_response_is_the_steady_ripple_of_a_long_run(output, ripple, load):
    steady = simulate("vibration", duration=0.01, motor_ripple=0.0)
    torque = steady["motor_torque_Nm"][0] if load == "motor" else make_parameters().brake_torque
    curve = frequency_response(
        "vibration", input=f"{load}_torque", output=output, frequencies=[0.3, 2.0, 10.0], motor_ripple=0.0
    )
    for frequency, gain, phase in curve.itertuples(index=False):
        amplitude, run_phase = _ripple_in_a_run("vibration", frequency, output, ripple, motor_ripple=0.0)
        assert amplitude / (AMPLITUDE * torque) == pytest.approx(gain, rel=0.03), frequency
        assert _phase_difference(run_phase, phase) < 5.0, frequency


def test_a_rigid_line_passes_the_flywheels_share_of_a_fast_ripple_and_its_run_agrees():
    p = make_parameters()
    fast = frequency_response(output="turbine_torque_Nm", frequencies=[1000.0], coupling="rigid")
    # A rigid line accelerates as one body; meter 7 carries what the flywheel beyond it needs.
    assert fast.gain[0] == pytest.approx(p.J_flywheel / (p.J_motor + p.J1 + p.J2), rel=1e-3)
    y, _ = steady_state(make_parameters(coupling="rigid"))
    speed_rpm = y[S.motor_speed] * 30.0 / np.pi
    line = {
        "duration": 10.0,
        "initial": {
            "motor": "on",
            "clutch": "engaged",
            "brake": "released",
            "motor_speed_rpm": speed_rpm,
            "pump_speed_rpm": speed_rpm,
            "turbine_speed_rpm": speed_rpm,
        },
    }
    drive = simulate(line, duration=0.01, coupling="rigid")["motor_torque_Nm"][0]
    curve = frequency_response(line, output="turbine_speed_rpm", frequencies=[2.0], coupling="rigid")
    amplitude, phase = _ripple_in_a_run(line, 2.0, "turbine_speed_rpm", "motor_ripple", coupling="rigid")
    assert amplitude / (AMPLITUDE * drive) == pytest.approx(curve.gain[0], rel=0.03)
    assert _phase_difference(phase, curve.phase_deg[0]) < 5.0


def test_the_coupling_damps_what_a_rigid_shaft_passes_on():
    frequencies = [5.0, 20.0, 80.0]
    fluid = frequency_response(output="turbine_torque_Nm", frequencies=frequencies)
    rigid = frequency_response(output="turbine_torque_Nm", frequencies=frequencies, coupling="rigid")
    ratio = fluid.gain / rigid.gain
    assert list(ratio) == sorted(ratio, reverse=True) and ratio[0] < 0.5 and ratio[2] < 0.02
    default = frequency_response()
    assert len(default) == 200 and list(default.columns) == ["frequency_Hz", "gain", "phase_deg"]


@pytest.mark.parametrize(
    ("arguments", "named"),
    [
        ({"input": "clutch"}, "input must be one of motor_torque, load_torque, not 'clutch'"),
        ({"output": "slip"}, "output must be one of motor_speed_rpm"),
        ({"frequencies": [1.0, -2.0]}, "frequencies must be a list of positive, finite numbers of hertz"),
        ({"brake_torque": 200.0}, "the brake holds the turbine at brake_torque = 200 N m"),
        ({"input": "load_torque", "brake_torque": 0.0}, "the load_torque ripple is a share of a torque that is 0"),
    ],
)
def test_a_response_that_cannot_be_computed_says_why(arguments, named):
    with pytest.raises(ModelInputError, match=named):
        frequency_response(**arguments)


def test_the_command_line_writes_a_response(tmp_path, capsys):
    out = tmp_path / "r.csv"
    argv = ["response", "--mode", "vibration", "--input", "motor_torque", "--output", "turbine_torque_Nm"]
    assert main([*argv, "--set", "coupling=rigid", "--out", str(out)]) == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "frequency_Hz,gain,phase_deg" and len(lines) == 201
    assert "200 frequencies" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="2"):
        main([*argv[:-1], "slip", "--out", str(out)])
    assert "invalid choice: 'slip'" in capsys.readouterr().err
