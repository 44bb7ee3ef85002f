"""The stepping simulator: advance in pieces, act at the present time."""

import numpy as np
import pytest

from model import Simulator, simulate


def test_advancing_in_pieces_matches_the_batch_run():
    batch = simulate("mode1")
    simulator = Simulator("mode1")
    chunks = [simulator.advance(until) for until in np.arange(0.1, 8.0001, 0.1)]
    assert sum(len(chunk) for chunk in chunks) + 1 == len(batch)
    stepped = simulator.result()
    np.testing.assert_allclose(stepped["time_s"], batch["time_s"], atol=1e-12)
    for column in ("pump_speed_rpm", "turbine_speed_rpm", "turbine_torque_Nm", "energy_motor_J"):
        scale = np.max(np.abs(batch[column]))
        assert np.max(np.abs(stepped[column] - batch[column])) < 1e-5 * scale, column
    assert [e["label"] for e in stepped.events] == [e["label"] for e in batch.events]


def test_actions_take_effect_at_the_present_time():
    simulator = Simulator("runup")
    simulator.advance(3.0)
    assert simulator.state["turbine_speed_rpm"] > 1300.0
    simulator.apply("brake_lock")
    simulator.advance(4.5)
    assert simulator.state["turbine_speed_rpm"] == 0.0
    held = [e for e in simulator.events if e["label"] == "turbine held"]
    assert held and 3.0 < held[0]["time_s"] < 4.5
    simulator.apply("brake_release")
    simulator.apply("set", brake_torque=10.0)
    simulator.advance(9.0)
    assert simulator.state["turbine_torque_Nm"] == pytest.approx(10.0, rel=1e-3)
    simulator.apply("motor_off")
    simulator.apply("clutch_release")
    simulator.advance(10.0)
    assert simulator.state["motor_torque_Nm"] == 0.0 and simulator.state["pump_torque_Nm"] == 0.0
    user = [e["action"] for e in simulator.events if e["source"] == "user"]
    assert user == ["brake_lock", "brake_release", "set", "motor_off", "clutch_release"]


def test_clutch_slips_then_locks_when_engaged_at_speed():
    result = simulate("mode2")
    slip = result["motor_speed_rpm"] - result["pump_speed_rpm"]
    engaged = next(e["time_s"] for e in result.events if e["action"] == "clutch_engage")
    locked = next(e["time_s"] for e in result.events if e["label"] == "clutch locked")
    during = (result["time_s"] > engaged) & (result["time_s"] < locked)
    assert during.any() and np.all(slip[during] > 0.0)
    assert np.all(result["pump_torque_Nm"][during] == pytest.approx(result.parameters["clutch_capacity"]))
    assert np.all(slip[result["time_s"] > locked] == 0.0)
    assert result["energy_clutch_loss_J"][-1] > 0.0


def test_brake_holds_while_the_fluid_torque_is_smaller():
    """A released brake at 80 N m holds the turbine until the coupling carries more."""
    result = simulate("runup", duration=4.0, brake_torque=80.0)
    fluid = result["fluid_torque_Nm"]
    still = result["turbine_speed_rpm"] == 0.0
    assert still.any() and np.all(fluid[still] <= 80.0 + 1e-6)
    assert np.all(result["brake_torque_Nm"][still] == pytest.approx(fluid[still]))


def test_paper_method_runs_every_builtin():
    for mode in ("mode1", "mode4", "braking"):
        accurate = simulate(mode)
        paper = simulate(mode, method="paper", step=1e-4)
        assert np.max(np.abs(paper["turbine_speed_rpm"] - accurate["turbine_speed_rpm"])) < 5.0
