"""Energy closes in every mode: motor = brake + hydraulic + clutch losses + kinetic gained.

The residual is taken relative to the larger of the motor's work and the bench's kinetic energy.  With the
default adaptive method it stays below 2.3e-8 in every run with the motor (mode4 the largest) and is 2.8e-7
in the motorless reverse-flow coast, most of it from the coast's violent first 0.2 s; each tolerance is about
ten times that.  A lost term of the bookkeeping, such as the kinetic energy carried out through the melted
plug or the mixing loss of a fill increase, leaves 1e-5 to 1e-4.
"""

import numpy as np
import pytest

from model import BUILTIN_NAMES, Simulator, simulate
from model.parameters import FRICTIONLESS
from tests.conftest import DATA, reference_table

TOLERANCE = 3e-7
COAST_TOLERANCE = 3e-6
"""For the reverse-flow coast, whose scale is only the flywheel's 3.8 kJ."""
SCENARIOS = reference_table("scenarios")


def relative_residual(result):
    scale = max(np.max(np.abs(result["energy_motor_J"])), np.max(result["energy_kinetic_J"]))
    return np.max(np.abs(result.energy_residual())) / scale


def assert_energy_closes(result, tolerance=TOLERANCE):
    residual = relative_residual(result)
    assert residual < tolerance, f"relative energy residual {residual:.2e}"
    for column in ("energy_brake_J", "energy_hydraulic_loss_J", "energy_clutch_loss_J"):
        assert np.all(np.diff(result[column]) >= -1e-9), f"{column} must never decrease"


@pytest.mark.parametrize("mode", BUILTIN_NAMES)
def test_energy_closes_in_every_mode(mode):
    assert_energy_closes(simulate(mode))


@pytest.mark.parametrize("name", [name for name in SCENARIOS if name != "reverse_flow"])
def test_energy_closes_in_the_reference_cases(name, reference_parameters):
    """Clutch slip and break-away, a brake lock, a fill lowered and raised mid-run, the plug melting and the oil
    draining (the reverse flow is the test below)."""
    assert_energy_closes(simulate(SCENARIOS[name], **reference_parameters[name]))


def test_energy_closes_in_reverse_flow():
    result = simulate(str(DATA / "reverse_flow.toml"))
    assert result["fluid_velocity_m_s"].min() < 0.0
    assert_energy_closes(result, COAST_TOLERANCE)


def test_angular_momentum_is_conserved_without_drive_or_load():
    """Motor off, brake free and frictionless bearings: the fluid only moves momentum between pump and turbine."""
    result = simulate(str(DATA / "reverse_flow.toml"), **FRICTIONLESS)
    p = result.parameters
    momentum = (p["J_motor"] + p["J1"]) * result["pump_speed_rpm"] + p["J2"] * result["turbine_speed_rpm"]
    assert np.ptp(momentum) < 1e-6 * momentum[0]


def test_fill_changes_during_a_run_keep_energy_closed():
    simulator = Simulator("runup")
    simulator.advance(4.0)
    simulator.apply("set", fill=0.6)
    simulator.advance(6.0)
    simulator.apply("set", fill=0.75)
    simulator.advance(9.0)
    assert_energy_closes(simulator.result())


def test_long_stall_melts_the_plug_and_saves_the_motor():
    """Held turbine with the motor's relay off: the oil heats to the plug, drains, and the motor runs free."""
    result = simulate("braking", duration=240.0, sample_interval=0.5, relay_class="off", **FRICTIONLESS)
    labels = [event["label"] for event in result.events]
    assert "fusible plug melted" in labels and "coupling drained" in labels
    melted = next(e["time_s"] for e in result.events if e["label"] == "fusible plug melted")
    at_melt = np.searchsorted(result["time_s"], melted)
    assert result["oil_temperature_C"][at_melt] == pytest.approx(result.parameters["plug_temperature"], abs=0.5)
    end = result.row(-1)
    assert end["fill"] == 0.0 and end["turbine_torque_Nm"] == 0.0
    assert end["motor_speed_rpm"] == pytest.approx(1500.0, abs=0.01)
    assert any("plug melted" in warning for warning in result.warnings)
    assert_energy_closes(result)
