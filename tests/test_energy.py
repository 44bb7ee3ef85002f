"""Energy closes in every mode: motor = brake + hydraulic + clutch losses + kinetic gained."""

import numpy as np
import pytest

from model import BUILTIN_NAMES, Simulator, simulate
from tests.conftest import DATA


def relative_residual(result):
    scale = max(np.max(np.abs(result["energy_motor_J"])), np.max(result["energy_kinetic_J"]))
    return np.max(np.abs(result.energy_residual())) / scale


@pytest.mark.parametrize("mode", BUILTIN_NAMES)
def test_energy_closes_in_every_mode(mode):
    result = simulate(mode)
    assert relative_residual(result) < 5e-4
    for column in ("energy_brake_J", "energy_hydraulic_loss_J", "energy_clutch_loss_J"):
        assert np.all(np.diff(result[column]) >= -1e-9), f"{column} must never decrease"


def test_energy_closes_in_reverse_flow():
    result = simulate(str(DATA / "reverse_flow.toml"))
    assert result["fluid_velocity_m_s"].min() < 0.0
    assert relative_residual(result) < 5e-4


def test_angular_momentum_is_conserved_without_drive_or_load():
    """Motor off and brake free: the fluid only moves momentum between pump and turbine."""
    result = simulate(str(DATA / "reverse_flow.toml"))
    p = result.parameters
    momentum = ((p["J_motor"] + p["J1"]) * result["pump_speed_rpm"] + p["J2"] * result["turbine_speed_rpm"])
    assert np.ptp(momentum) < 1e-6 * momentum[0]


def test_fill_changes_during_a_run_keep_energy_closed():
    simulator = Simulator("runup")
    simulator.advance(4.0)
    simulator.apply("set", fill=0.6)
    simulator.advance(6.0)
    simulator.apply("set", fill=0.75)
    simulator.advance(9.0)
    result = simulator.result()
    assert relative_residual(result) < 5e-4


def test_long_stall_melts_the_plug_and_saves_the_motor():
    """Held turbine with the motor's relay off: the oil heats to the plug, drains, and the motor runs free."""
    result = simulate("braking", duration=240.0, sample_interval=0.5, relay_class="off")
    labels = [event["label"] for event in result.events]
    assert "fusible plug melted" in labels and "coupling drained" in labels
    melted = next(e["time_s"] for e in result.events if e["label"] == "fusible plug melted")
    at_melt = np.searchsorted(result["time_s"], melted)
    assert result["oil_temperature_C"][at_melt] == pytest.approx(result.parameters["plug_temperature"], abs=0.5)
    end = result.row(-1)
    assert end["fill"] == 0.0 and end["turbine_torque_Nm"] == 0.0
    assert end["motor_speed_rpm"] == pytest.approx(1500.0, abs=0.01)
    assert any("plug melted" in warning for warning in result.warnings)
    assert relative_residual(result) < 5e-4
