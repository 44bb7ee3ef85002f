"""Tests for gaps that surviving mutants of tests/mutation/run.sh showed, each against an independent truth."""

import math

import numpy as np
import pytest

from model import ModelInputError, Simulator, bench, coupling, make_parameters, motor, relay, simulate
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
        expected = (
            np.interp(slip, table.slip, table.capacity_factor)
            * (params.fill / table.service_fill) ** table.fill_exponent
        )
        assert capacity_factor(torque, params.rho, w1, 2.0 * params.r2) == pytest.approx(expected, rel=1e-12)


def test_an_empty_coupling_with_a_fill_blind_table_transmits_nothing():
    """A table with ``fill_exponent = 0`` keeps its capacity at fill 0, where the oil ring has no section: the
    compiled coefficient (where a division by that zero section raises) must still be a finite one and the
    steady torque zero, as with no oil at all."""
    params, table = make_parameters(), TABLES["example"]
    w1, w2 = 150.0, 100.0
    r1e_sq, area = coupling.inner_radius_sq(params.r1, params.r2, 0.0), coupling.circulating_area(params.A2, 0.0)
    loss = bench._table_loss_coefficient(
        w1, w2, r1e_sq, params.r2, area, 0.0, table.slip, table.capacity_factor, table.service_fill, 0.0, params.L
    )
    assert math.isfinite(loss) and loss > 0.0
    c2 = coupling.steady_fluid_velocity(w1, w2, r1e_sq, params.r2, loss)
    assert coupling.fluid_torque(c2, w1, w2, params.rho, area, r1e_sq, params.r2) == 0.0


# --- model/relay.py and model/motor.py (survivors of a run over both modules) ---------------------------------


@pytest.mark.parametrize("trip_class, hot_trip", [(10, 77.32), (20, 154.64), (30, 231.96)])
def test_the_relay_trips_at_1_125_times_its_setting_and_hot_at_1_5_in_the_documented_times(trip_class, hot_trip):
    """TRIP_LEVEL is 1.125^2: below 1.125 times the setting the state never reaches it, just above it does.  From
    hot (theta = 1) at 1.5 times, by hand: tau = 0.8 c / ln(7.2^2 / (7.2^2 - 1.125^2)), t = tau ln(1.25 / (2.25 -
    1.125^2)), the module's 77, 155 and 232 s, inside Table 3's 2, 4 and 8 min."""
    assert relay.trip_time(1.124, trip_class) == math.inf
    assert math.isfinite(relay.trip_time(1.126, trip_class))
    assert relay.trip_time(1.5, trip_class, theta=1.0) == pytest.approx(hot_trip, abs=0.01)


def test_the_relay_trip_time_at_its_edges():
    """Exactly at the trip level's multiple the first-order state only tends to it (never trips); a relay already
    at or past its trip level trips at once, whatever the current."""
    assert relay.trip_time(1.125, 10) == math.inf
    assert relay.trip_time(1.0, 10, theta=1.125**2) == 0.0
    assert relay.trip_time(1.5, 10, theta=2.0) == 0.0


def test_the_relay_heats_with_the_square_of_the_current_over_its_setting():
    """tau dtheta/dt = (I / I_set)^2 - theta: at twice the setting from theta 0.5, (4 - 0.5) / tau."""
    assert relay.heating_rate(0.5, 15.6, 7.8, 100.0) == pytest.approx(3.5 / 100.0, rel=1e-15)


def test_a_tripped_relay_can_be_reset_once_cooled_to_80_percent_of_its_trip_level():
    """A stalled motor on a rigid shaft trips a class-10 relay at its closed-form time t_trip; with no current
    the state then decays as exp(-t / tau), so at 12 s the reset (at 0.8 of the trip level) is
    tau ln(1 / 0.8) - (12 - t_trip) away."""
    params = make_parameters()
    w_e = 2.0 * math.pi * params.motor_frequency
    rotor, magnetising = complex(params.Rr, w_e * (params.Lr - params.Lm)), complex(0.0, w_e * params.Lm)
    stator = complex(params.Rs, w_e * (params.Ls - params.Lm))
    locked = abs(params.motor_voltage / math.sqrt(3.0) / (stator + 1.0 / (1.0 / magnetising + 1.0 / rotor)))
    t_trip = relay.trip_time(locked / params.relay_current, 10)
    tau = 0.8 * 10.0 / math.log(7.2**2 / (7.2**2 - 1.125**2))
    simulator = Simulator("locked_start", coupling="rigid")
    simulator.advance(12.0)
    with pytest.raises(ModelInputError, match=r"in about (\d+) s") as refused:
        simulator.apply("motor_on")
    wait = float(str(refused.value).split("about ")[1].split()[0])
    assert wait == pytest.approx(tau * math.log(1.0 / 0.8) - (12.0 - t_trip), abs=1.0)


@pytest.mark.parametrize("torque", [10.0, 0.5, -10.0, -0.5])
def test_the_constant_torque_drive_fades_linearly_over_its_band_in_either_direction(torque):
    """Within 2 % of the synchronous speed 2 pi 50 / 2 = 157.08 rad/s (in the torque's direction) the torque
    falls linearly to zero: full at 98 %, half at 99 %, none at 100 % and beyond, for a small torque too."""
    w_sync = 2.0 * math.pi * 50.0 / 2.0
    sign = 1.0 if torque > 0.0 else -1.0
    for share, expected in (
        (0.5, torque),
        (0.97, torque),
        (0.99, 0.5 * torque),
        (0.995, 0.25 * torque),
        (1.0, 0.0),
        (1.1, 0.0),
    ):
        value = motor.constant_torque(sign * share * w_sync, torque, 50.0, 2.0)
        assert value == pytest.approx(expected, rel=1e-9, abs=1e-12), (share, value)
    assert motor.constant_torque(-sign * 1.1 * w_sync, torque, 50.0, 2.0) == torque, "driving against the motion"


@pytest.mark.parametrize("trip_class", ["20", "30"])
def test_every_trip_class_can_be_chosen_and_trips_a_stall_at_its_closed_form_time(trip_class):
    """relay_class '20' and '30' are choices of the model (not only class 10, the default): a motor stalled on a
    rigid shaft draws its locked-rotor current I (equivalent circuit at slip 1) and, from cold, trips at
    tau ln(m^2 / (m^2 - 1.125^2)) with m = I / I_set and tau = 0.8 c / ln(7.2^2 / (7.2^2 - 1.125^2))."""
    params = make_parameters()
    w_e = 2.0 * math.pi * params.motor_frequency
    rotor, magnetising = complex(params.Rr, w_e * (params.Lr - params.Lm)), complex(0.0, w_e * params.Lm)
    stator = complex(params.Rs, w_e * (params.Ls - params.Lm))
    locked = abs(params.motor_voltage / math.sqrt(3.0) / (stator + 1.0 / (1.0 / magnetising + 1.0 / rotor)))
    m_sq, level, c = (locked / params.relay_current) ** 2, 1.125**2, float(trip_class)
    expected = 0.8 * c / math.log(7.2**2 / (7.2**2 - level)) * math.log(m_sq / (m_sq - level))
    result = simulate("locked_start", coupling="rigid", relay_class=trip_class, duration=1.2 * c)
    trip = next(e["time_s"] for e in result.events if e["label"] == "relay tripped")
    assert trip == pytest.approx(expected, rel=1e-3)


# --- model/thermal.py --------------------------------------------------------------------------------------------


def test_a_melted_plug_drains_the_oil_exponentially_with_its_drain_time():
    """Once the plug melts the fill decays as fill0 exp(-(t - t_melt) / drain_time) (d fill/dt = -fill /
    drain_time), so the coupling is taken as drained drain_time ln(fill0 / EMPTY_FILL) after the melt."""
    result = simulate("braking", duration=240.0, sample_interval=0.5, relay_class="off")
    fill0, drain_time = result.parameters["fill"], result.parameters["drain_time"]
    melted = next(e["time_s"] for e in result.events if e["label"] == "fusible plug melted")
    drained = next(e["time_s"] for e in result.events if e["label"] == "coupling drained")
    assert drained - melted == pytest.approx(drain_time * math.log(fill0 / bench.EMPTY_FILL), rel=1e-3)
    t = result["time_s"]
    draining = (t > melted) & (t < drained)
    assert draining.sum() >= 5
    np.testing.assert_allclose(
        result["fill"][draining], fill0 * np.exp(-(t[draining] - melted) / drain_time), rtol=1e-3
    )
