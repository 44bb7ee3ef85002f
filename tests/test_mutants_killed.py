"""Tests for gaps that surviving mutants of tests/mutation/run.sh showed, each against an independent truth."""

import math

import numpy as np
import pytest

from model import bench, coupling, make_parameters
from model.characteristic import TABLES
from model.steady import capacity_factor, steady_torque


def test_the_table_holds_at_a_crawl():
    """The table's loss coefficient does not depend on the speed, so at 0.3 rad/s the steady torque still has
    the file's capacity factor ``lambda = M / (rho w1^2 D^5)`` at the slip (a slip computed only above 1 rad/s
    would read the table at its floor)."""
    params = make_parameters(characteristic="example")
    table = TABLES["example"]
    w1 = 0.3
    for slip in (0.05, 0.5, 1.0):
        torque = steady_torque(w1, w1 * (1.0 - slip), params)
        expected = (np.interp(slip, table.slip, table.capacity_factor)
                    * (params.fill / table.service_fill) ** table.fill_exponent)
        assert capacity_factor(torque, params.rho, w1, 2.0 * params.r2) == pytest.approx(expected, rel=1e-12)


def test_an_empty_coupling_with_a_fill_blind_table_transmits_nothing():
    """A table with ``fill_exponent = 0`` keeps its capacity at fill 0, where the oil ring has no section: the
    compiled coefficient (where a division by that zero section raises) must still be a finite one and the
    steady torque zero, as with no oil at all."""
    params, table = make_parameters(), TABLES["example"]
    w1, w2 = 150.0, 100.0
    r1e_sq, area = coupling.inner_radius_sq(params.r1, params.r2, 0.0), coupling.circulating_area(params.A2, 0.0)
    loss = bench._table_loss_coefficient(w1, w2, r1e_sq, params.r2, area, 0.0, table.slip, table.capacity_factor,
                                         table.service_fill, 0.0, params.L)
    assert math.isfinite(loss) and loss > 0.0
    c2 = coupling.steady_fluid_velocity(w1, w2, r1e_sq, params.r2, loss)
    assert coupling.fluid_torque(c2, w1, w2, params.rho, area, r1e_sq, params.r2) == 0.0
