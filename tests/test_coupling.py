"""Fluid-loop identities of Eqs. (9), (11) and (16), forward and reverse."""

import numpy as np
import pytest

from model import coupling
from model.parameters import make_parameters

RNG = np.random.default_rng(20141218)
DEFAULTS = make_parameters()


def random_states(count=2000):
    c2 = RNG.uniform(-15.0, 15.0, count)
    w1 = RNG.uniform(-200.0, 200.0, count)
    w2 = RNG.uniform(-200.0, 200.0, count)
    fill = RNG.uniform(0.0, 1.0, count)
    return c2, w1, w2, fill


def test_losses_are_never_negative():
    p = DEFAULTS
    for c2, w1, w2, fill in zip(*random_states(), strict=True):
        r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, fill)
        area = coupling.circulating_area(p.A2, fill)
        assert coupling.loss_power(c2, w1, w2, p.rho, area, r1e_sq, p.r2, p.L) >= 0.0


def test_fluid_power_balance_holds_in_both_directions():
    """M (w1 - w2) = dE_f/dt + losses: the loop creates no energy, forward or reversed."""
    p = DEFAULTS
    c2s, w1s, w2s, fills = random_states()
    assert (c2s < 0).any() and (c2s > 0).any()
    for c2, w1, w2, fill in zip(c2s, w1s, w2s, fills, strict=True):
        r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, fill)
        area = coupling.circulating_area(p.A2, fill)
        torque = coupling.fluid_torque(c2, w1, w2, p.rho, area, r1e_sq, p.r2)
        dc2 = coupling.fluid_acceleration(c2, w1, w2, r1e_sq, p.r2, p.Phi, p.L)
        stored = p.rho * area * p.Phi * c2 * dc2
        loss = coupling.loss_power(c2, w1, w2, p.rho, area, r1e_sq, p.r2, p.L)
        assert torque * (w1 - w2) == pytest.approx(stored + loss, rel=1e-9, abs=1e-9)


def test_reverse_torque_is_the_swapped_momentum_balance():
    """With c2 < 0 the fluid enters the pump at r2 with the turbine's swirl and leaves at r1."""
    p = DEFAULTS
    c2, w1, w2 = -2.0, 50.0, 140.0
    expected = p.rho * p.A2 * abs(c2) * (p.r1**2 * w1 - p.r2**2 * w2)
    assert coupling.fluid_torque(c2, w1, w2, p.rho, p.A2, p.r1**2, p.r2) == pytest.approx(expected)
    assert expected < 0.0


def test_torque_is_continuous_through_zero_flow():
    p = DEFAULTS
    for c2 in (-1e-12, 0.0, 1e-12):
        assert abs(coupling.fluid_torque(c2, 150.0, 30.0, p.rho, p.A2, p.r1**2, p.r2)) < 1e-10


def test_full_fill_is_exactly_eq16():
    p = DEFAULTS
    assert coupling.inner_radius_sq(p.r1, p.r2, 1.0) == pytest.approx(p.r1**2, rel=1e-15)
    assert coupling.circulating_area(p.A2, 1.0) == p.A2
    c2, w1, w2 = 3.0, 150.0, 140.0
    eq16_fluid = 0.5 * ((p.r2**2 - p.r1**2) * (w1**2 - w2**2) - p.L * c2**2) / p.Phi
    eq16_torque = p.rho * p.A2 * c2 * (p.r2**2 * w1 - p.r1**2 * w2)
    r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, 1.0)
    assert coupling.fluid_acceleration(c2, w1, w2, r1e_sq, p.r2, p.Phi, p.L) == pytest.approx(eq16_fluid)
    assert coupling.fluid_torque(c2, w1, w2, p.rho, p.A2, r1e_sq, p.r2) == pytest.approx(eq16_torque)


def test_empty_coupling_transmits_nothing():
    p = DEFAULTS
    r1e_sq = coupling.inner_radius_sq(p.r1, p.r2, 0.0)
    area = coupling.circulating_area(p.A2, 0.0)
    assert coupling.fluid_torque(5.0, 150.0, 0.0, p.rho, area, r1e_sq, p.r2) == 0.0
    assert coupling.steady_fluid_velocity(150.0, 0.0, r1e_sq, p.r2, p.L) == 0.0
