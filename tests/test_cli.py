"""The command line, run as a user would."""

import json
import subprocess
import sys

import pandas as pd
import pytest

from model.parameters import parameter_names
from model.schema import REQUIRED_COLUMNS


def cli(*args):
    return subprocess.run([sys.executable, "-m", "model", *args], capture_output=True, text=True, timeout=120)


def test_params_json_lists_every_parameter():
    done = cli("params", "--json")
    assert done.returncode == 0
    table = json.loads(done.stdout)
    assert list(table) == parameter_names()
    for name in (
        "rho",
        "r1",
        "r2",
        "A2",
        "Phi",
        "L",
        "J1",
        "J2",
        "J_motor",
        "fill",
        "motor_model",
        "motor_torque",
        "brake_torque",
    ):
        assert {"value", "unit", "min", "max", "description"} <= set(table[name])
    assert table["fill"]["min"] == 0.0 and table["fill"]["max"] == 1.0


def test_modes_lists_the_builtins():
    done = cli("modes")
    names = [line.split()[0] for line in done.stdout.splitlines()]
    assert names == ["mode1", "mode2", "mode3", "mode4", "braking", "runup", "locked_start", "vibration", "backwards"]


def test_run_writes_the_schema(tmp_path):
    out = tmp_path / "braking.csv"
    done = cli(
        "run",
        "--mode",
        "braking",
        "--set",
        "fill=0.7",
        "--duration",
        "3",
        "--sample-interval",
        "0.05",
        "--out",
        str(out),
    )
    assert done.returncode == 0, done.stderr
    frame = pd.read_csv(out)
    assert tuple(frame.columns[: len(REQUIRED_COLUMNS)]) == REQUIRED_COLUMNS
    assert len(frame) == 61 and frame["time_s"].iloc[-1] == pytest.approx(3.0)
    assert frame["fill"].iloc[0] == pytest.approx(0.7)
    assert "turbine held" in done.stdout


def test_run_a_scenario_file(tmp_path):
    scenario = tmp_path / "mine.toml"
    scenario.write_text('duration = 1.0\n[initial]\nmotor = "on"\nclutch = "engaged"\n')
    done = cli("run", "--scenario", str(scenario), "--out", str(tmp_path / "mine.csv"))
    assert done.returncode == 0, done.stderr
    assert len(pd.read_csv(tmp_path / "mine.csv")) == 101


@pytest.mark.parametrize(
    "args, message",
    [
        (["run", "--mode", "runup", "--set", "fill=1.5"], "fill = '1.5' is outside its valid range [0, 1]"),
        (["run", "--mode", "runup", "--set", "J2=-3"], "J2 = '-3' is outside its valid range"),
        (["run", "--mode", "runup", "--set", "r1=0.5"], "r1 = 0.5 m must be smaller than r2"),
        (["run", "--mode", "runup", "--set", "fil=0.5"], "unknown parameter 'fil'"),
        (["run", "--mode", "runup", "--set", "fill=abc"], "fill must be a number in [0, 1], not 'abc'"),
        (["run", "--mode", "runup", "--set", "fill"], "--set expects NAME=VALUE"),
        (["run", "--mode", "runup", "--duration", "x"], "--duration must be a number of seconds"),
        (["run", "--mode", "runup", "--duration", "-2"], "--duration must be in (0, 100000] s"),
        (["run", "--mode", "nope"], "invalid choice: 'nope'"),
        (["run", "--scenario", "missing.toml"], "cannot read scenario file"),
        (["run"], "the following arguments are required"),
        (["fly"], "invalid choice: 'fly'"),
    ],
)
def test_errors_are_one_line_with_status_2(tmp_path, args, message):
    if args[0] == "run" and len(args) > 1:
        args = [*args, "--out", str(tmp_path / "out.csv")]
    done = cli(*args)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], done.stderr


def test_unwritable_output_is_an_error(tmp_path):
    done = cli("run", "--mode", "runup", "--duration", "0.1", "--out", str(tmp_path / "no" / "dir.csv"))
    assert done.returncode == 2 and "cannot write" in done.stderr and "Traceback" not in done.stderr


def test_over_fill_warning_reaches_stderr(tmp_path):
    done = cli("run", "--mode", "runup", "--duration", "0.1", "--set", "fill=0.95", "--out", str(tmp_path / "a.csv"))
    assert done.returncode == 0 and "warning: fill 95 % is above the 80 % maximum" in done.stderr
