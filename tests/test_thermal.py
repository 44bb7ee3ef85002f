"""The oil's heat balance, ``C dT/dt = P_loss - G (T - T_ambient)``, against its closed forms."""

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from model import simulate

AMBIENT = 25.0


def test_hot_oil_with_no_loss_cools_exponentially():
    """At rest nothing is lost: T - T_ambient decays as exp(-t G / C)."""
    heat_capacity, conductance, hot = 1000.0, 10.0, 80.0
    scenario = {
        "duration": 300.0,
        "initial": {"oil_temperature_C": hot},
        "parameters": {
            "heat_capacity": heat_capacity,
            "cooling_conductance": conductance,
            "ambient_temperature": AMBIENT,
        },
    }
    result = simulate(scenario, sample_interval=1.0)
    assert np.all(result["hydraulic_loss_W"] == 0.0)
    expected = AMBIENT + (hot - AMBIENT) * np.exp(-result["time_s"] * conductance / heat_capacity)
    np.testing.assert_allclose(result["oil_temperature_C"], expected, rtol=1e-6)


def test_heat_stored_is_the_loss_less_what_the_air_takes():
    """A held turbine heats the oil: C (T - T0) = E_loss - G integral (T - T_ambient) dt, and the oil settles
    where the air takes the whole loss, T = T_ambient + P / G."""
    heat_capacity, conductance = 2000.0, 200.0  # a 10-s time constant, so that the oil settles within the run
    result = simulate(
        "braking",
        duration=80.0,
        heat_capacity=heat_capacity,
        cooling_conductance=conductance,
        ambient_temperature=AMBIENT,
        relay_class="off",
    )
    t, temperature = result["time_s"], result["oil_temperature_C"]
    excess = temperature - AMBIENT
    cooled = conductance * cumulative_trapezoid(excess, t, initial=0.0)
    stored = heat_capacity * (temperature - temperature[0])
    balance = result["energy_hydraulic_loss_J"] - cooled
    assert cooled[-1] > stored[-1], "the air took more than the oil kept: the cooling term counts"
    np.testing.assert_allclose(stored, balance, rtol=0, atol=1e-5 * stored[-1])
    assert temperature[-1] == pytest.approx(AMBIENT + result["hydraulic_loss_W"][-1] / conductance, rel=1e-3)
