"""The engaged clutch against its capacity, checked by hand with a constant-torque motor.

With the turbine held and the motor giving a constant M, a stuck clutch must carry
``(J1 M + J_motor M_fluid) / (J_motor + J1)`` (motor and pump accelerate as one body), and a slipping
one exactly its capacity C, so that the motor alone accelerates at ``(M - C) / J_motor``.  Each run ends
before the motor nears its synchronous speed, where the constant motor's torque falls off.
"""

import numpy as np
import pytest

from model import simulate
from model.parameters import FRICTIONLESS
from model.schema import RPM

MOTOR_TORQUE = 30.0
SAMPLE = 1e-3


def held_turbine_start(duration, clutch_capacity, events=()):
    """The bench from rest, clutch engaged, turbine held, the constant motor on from t = 0."""
    scenario = {
        "duration": duration,
        "parameters": {
            "motor_model": "constant",
            "motor_torque": MOTOR_TORQUE,
            "clutch_capacity": clutch_capacity,
            **FRICTIONLESS,
        },
        "initial": {"motor": "on", "clutch": "engaged", "brake": "locked"},
        "events": list(events),
    }
    return simulate(scenario, sample_interval=SAMPLE)


def rad_s(rpm):
    return np.asarray(rpm) / RPM


def stuck_torque(p, fluid_torque):
    """The torque a stuck clutch carries: the motor's, less what the motor's rotor takes to accelerate with the
    pump, ``M - J_motor (M - M_fluid) / (J_motor + J1)``."""
    return (p["J1"] * MOTOR_TORQUE + p["J_motor"] * fluid_torque) / (p["J_motor"] + p["J1"])


def assert_slips_at_capacity(result, since, until):
    """From ``since`` to ``until`` the clutch slips, carrying its capacity, and the motor accelerates alone."""
    p, t = result.parameters, result["time_s"]
    window = (t >= since) & (t <= until)
    assert window.sum() > 10
    np.testing.assert_allclose(result["pump_torque_Nm"][window], p["clutch_capacity"], rtol=1e-12)
    assert np.all(result["motor_speed_rpm"][window][1:] > result["pump_speed_rpm"][window][1:])
    acceleration = np.diff(rad_s(result["motor_speed_rpm"][window])) / np.diff(t[window])
    np.testing.assert_allclose(acceleration, (MOTOR_TORQUE - p["clutch_capacity"]) / p["J_motor"], rtol=1e-6)


def test_a_stuck_clutch_breaks_away_when_it_must_carry_more_than_its_capacity():
    capacity = 27.0  # the stuck clutch carries 24.6 N m at rest and 30 N m once the fluid takes it all
    result = held_turbine_start(0.4, capacity)
    p, t = result.parameters, result["time_s"]
    assert p["J1"] * MOTOR_TORQUE / (p["J_motor"] + p["J1"]) < capacity < MOTOR_TORQUE
    assert np.all(np.abs(result["pump_torque_Nm"]) <= capacity * (1 + 1e-12)), "no clutch carries more"
    slips = [e["time_s"] for e in result.events if e["label"] == "clutch slipping"]
    assert len(slips) == 1, result.events
    breakaway = slips[0]
    # The hand computation: the fluid torque at which the stuck clutch's load reaches its capacity.
    fluid_at_breakaway = ((p["J_motor"] + p["J1"]) * capacity - p["J1"] * MOTOR_TORQUE) / p["J_motor"]
    assert np.interp(breakaway, t, result["fluid_torque_Nm"]) == pytest.approx(fluid_at_breakaway, abs=0.05)
    stuck = t < breakaway
    np.testing.assert_allclose(
        result["pump_torque_Nm"][stuck], stuck_torque(p, result["fluid_torque_Nm"][stuck]), rtol=1e-9
    )
    np.testing.assert_array_equal(result["motor_speed_rpm"][stuck], result["pump_speed_rpm"][stuck])
    assert_slips_at_capacity(result, breakaway + SAMPLE, 0.4)


@pytest.mark.parametrize("acted", [None, 0.1], ids=["at-the-start", "at-a-live-change"])
def test_a_clutch_that_cannot_carry_what_sticking_needs_slips_from_that_moment(acted):
    """Settling at zero relative speed: 10 N m cannot hold the motor to the pump, so the clutch slips at once."""
    capacity = 10.0
    if acted is None:
        result = held_turbine_start(0.08, capacity)
    else:
        result = held_turbine_start(0.17, 120.0, [{"time": acted, "action": "set", "clutch_capacity": capacity}])
        before = result.until(acted - SAMPLE)
        np.testing.assert_array_equal(before["motor_speed_rpm"], before["pump_speed_rpm"])
    start = acted or 0.0
    p = result.parameters
    assert stuck_torque(p, result.until(start)["fluid_torque_Nm"][-1]) > capacity
    if acted is not None:
        assert [(e["time_s"], e["modes"]["clutch_slip"]) for e in result.events] == [(acted, 1)], result.events
    # The motor alone, from its speed at the start of the slip: w = w0 + (M - C) (t - t0) / J_motor.
    after = result["time_s"] >= start
    w0 = rad_s(result.until(start)["motor_speed_rpm"][-1])
    expected = w0 + (MOTOR_TORQUE - capacity) / p["J_motor"] * (result["time_s"][after] - start)
    np.testing.assert_allclose(rad_s(result["motor_speed_rpm"][after]), expected, rtol=1e-6)
    assert_slips_at_capacity(result, start + SAMPLE, result["time_s"][-1])
