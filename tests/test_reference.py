"""The simulator against independent high-accuracy reference runs (tests/reference/make_reference.py).

A column's error is its largest deviation from the reference, relative to the column's largest magnitude; the
oil temperature's is relative to its largest rise above the start, which is all a run changes of it.  Each
tolerance is ten times the largest error of the default adaptive method (rtol 1e-6) over the cases, rounded
up when they were set; the comments give the present error and its case (the clock state that the
torque ripples added in issue 21 moved the adaptive steps, and with them the errors, by up to 2.6 times), as
printed by

    python3 -c "from tests.test_reference import report; report()"
"""

import numpy as np
import pytest

from model import simulate
from tests.conftest import read_reference, reference_table
from tests.reference import make_reference

SCENARIOS = reference_table("scenarios")
SAMPLE = 0.05
TOLERANCES = {
    "motor_speed_rpm": 3e-5,  # 3.3e-6 reverse_flow
    "pump_speed_rpm": 2e-5,  # 3.3e-6 reverse_flow
    "turbine_speed_rpm": 4e-6,  # 6.3e-7 reverse_flow
    "fluid_velocity_m_s": 4e-5,  # 9.8e-6 reverse_flow
    "pump_torque_Nm": 8e-5,  # 7.2e-6 reverse_flow
    "turbine_torque_Nm": 4e-5,  # 7.2e-6 reverse_flow
    "oil_temperature_C": 2e-5,  # 1.7e-6 reverse_flow
    "fill": 5e-9,  # 4.7e-10 drain
    "energy_motor_J": 5e-7,  # 1.6e-7 backwards
    "energy_brake_J": 2e-7,  # 2.0e-8 clutch
    "energy_hydraulic_loss_J": 2e-5,  # 1.7e-6 reverse_flow
    "energy_clutch_loss_J": 4e-7,  # 2.0e-8 clutch
}
SWITCH_TOLERANCE = 5e-5
"""Largest difference [s] of a switch's time: ten times the 4.8e-6 s of a clutch locking (case clutch)."""
REPRODUCTION = 1e-10
"""Largest difference of a regenerated column, relative to its largest magnitude: 20 times the rounding to
the CSV's 12 digits, room for another platform's floating point."""


def simulated(name, parameters):
    return simulate(SCENARIOS[name], sample_interval=SAMPLE, **parameters)


def column_errors(result, reference):
    """Each column's error against ``reference`` (module docstring)."""
    errors = {}
    for column in reference.dtype.names[1:]:
        values = reference[column]
        if column == "oil_temperature_C":
            values = values - values[0]
        scale = np.max(np.abs(values)) or 1.0
        errors[column] = np.max(np.abs(result[column] - reference[column])) / scale
    return errors


def bench_switches(result):
    return [(event["time_s"], event["label"]) for event in result.events if event["source"] == "bench"]


def reference_switches(name):
    events = reference_table("events")[name]
    return [(event["time_s"], event["label"]) for event in events]


@pytest.mark.parametrize("name", SCENARIOS)
def test_default_method_matches_reference(name, reference_parameters):
    reference = read_reference(name)
    result = simulated(name, reference_parameters[name])
    assert np.allclose(result["time_s"], reference["time_s"], atol=1e-9)
    for column, error in column_errors(result, reference).items():
        assert error < TOLERANCES[column], f"{column}: relative error {error:.2e}"


@pytest.mark.parametrize("name", SCENARIOS)
def test_switches_match_reference(name, reference_parameters):
    """The bench sticks, slips, melts its plug and drains in the reference's order, at its times."""
    switches = bench_switches(simulated(name, reference_parameters[name]))
    expected = reference_switches(name)
    assert [label for _, label in switches] == [label for _, label in expected]
    for (time, label), (expected_time, _) in zip(switches, expected, strict=True):
        assert time == pytest.approx(expected_time, abs=SWITCH_TOLERANCE), label


@pytest.mark.parametrize(("parameter", "column"), [("L", "turbine_speed_rpm"), ("heat_capacity", "oil_temperature_C")])
def test_reference_is_sensitive_to_the_physics(parameter, column, reference_parameters):
    """A 1 % change of the loss coefficient or the heat capacity is far outside the tolerances above."""
    changed = dict(reference_parameters["runup"], **{parameter: reference_parameters["runup"][parameter] * 1.01})
    error = column_errors(simulated("runup", changed), read_reference("runup"))[column]
    assert error > 100 * TOLERANCES[column]


def test_stored_cases_are_the_generators(reference_parameters):
    assert SCENARIOS == make_reference.CASES
    assert reference_parameters == {
        name: {**make_reference.PARAMETERS, **case["parameters"]} for name, case in make_reference.CASES.items()
    }


@pytest.mark.parametrize("name", make_reference.CASES)
def test_generator_reproduces_the_data(name):
    """The generator, re-run (about 1 s for all cases), writes what tests/data holds."""
    rows, events = make_reference.run(make_reference.CASES[name])
    reference = read_reference(name)
    assert rows.shape == (reference.size, len(reference.dtype.names))
    for values, column in zip(rows.T, reference.dtype.names, strict=True):
        scale = np.max(np.abs(reference[column])) or 1.0
        assert np.max(np.abs(values - reference[column])) <= REPRODUCTION * scale, column
    expected = reference_switches(name)
    assert [event["label"] for event in events] == [label for _, label in expected]
    assert np.allclose([event["time_s"] for event in events], [time for time, _ in expected], rtol=0, atol=1e-12)


def report():
    """Print each column's largest error over the cases and its case, and each case's largest switch-time
    difference."""
    parameters = reference_table("parameters")
    worst = {}
    for name in SCENARIOS:
        result = simulated(name, parameters[name])
        for column, error in column_errors(result, read_reference(name)).items():
            worst[column] = max(worst.get(column, (0.0, "")), (error, name))
        offsets = [abs(a - b) for (a, _), (b, _) in zip(bench_switches(result), reference_switches(name), strict=True)]
        print(f"{name}: switch times within {max(offsets, default=0.0):.1e} s")
    for column, (error, name) in worst.items():
        print(f"{column}: {error:.1e} {name}")
