"""Steady operation against the closed form of Eq. (16) with dc2/dt = 0: the paper's frictionless bench
(``FRICTIONLESS``), then with the bearings' friction."""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from model import capacity_factor, characteristic, make_parameters, operating_point, simulate
from model.parameters import FRICTIONLESS
from model.steady import steady_torque
from tests.test_motor import phasor_torque

P = make_parameters(**FRICTIONLESS)
R1E_SQ = P.r2**2 - P.fill * (P.r2**2 - P.r1**2)


def closed_form(w1, w2, fill=P.fill):
    """Steady c2 and torque of the partially filled coupling, written out from Eq. (16)."""
    r1e_sq = P.r2**2 - fill * (P.r2**2 - P.r1**2)
    c2 = np.sqrt((P.r2**2 - r1e_sq) * (w1**2 - w2**2) / P.L)
    return c2, P.rho * fill * P.A2 * c2 * (P.r2**2 * w1 - r1e_sq * w2)


@pytest.fixture(scope="module")
def settled_runup():
    return simulate("runup", duration=12.0, **FRICTIONLESS).row(-1)


def test_runup_settles_on_the_closed_form(settled_runup):
    end = settled_runup
    w1, w2 = end["pump_speed_rpm"] * np.pi / 30, end["turbine_speed_rpm"] * np.pi / 30
    c2, torque = closed_form(w1, w2)
    assert end["fluid_velocity_m_s"] == pytest.approx(c2, rel=1e-6)
    assert torque == pytest.approx(P.brake_torque, rel=1e-6)
    assert end["turbine_torque_Nm"] == pytest.approx(P.brake_torque, rel=1e-6)
    assert phasor_torque(w1) == pytest.approx(P.brake_torque, rel=1e-6)


def test_rated_slip_is_in_the_catalogue_range(settled_runup):
    assert P.brake_torque == 26.6 and P.fill == pytest.approx(0.8)
    assert 0.02 <= settled_runup["slip"] <= 0.05
    assert settled_runup["pump_speed_rpm"] == pytest.approx(1436.0, abs=0.5)


def test_locked_turbine_does_not_stall_the_motor():
    """Locked at service fill, the motor settles on the stable side of its breakdown torque."""
    end = simulate("braking", duration=8.0, relay_class="off", **FRICTIONLESS).row(-1)
    breakdown = minimize_scalar(lambda w: -phasor_torque(w), bounds=(1.0, 156.0), method="bounded").x
    w1 = end["motor_speed_rpm"] * np.pi / 30
    assert end["turbine_speed_rpm"] == 0.0
    assert w1 > breakdown * 1.05
    _, stall = closed_form(w1, 0.0)
    assert end["turbine_torque_Nm"] == pytest.approx(stall, rel=1e-6)
    assert phasor_torque(w1) == pytest.approx(stall, rel=1e-6)


def test_operating_point_solves_the_closed_form():
    point = operating_point(P, "released")
    c2, torque = closed_form(point["motor_speed"], point["turbine_speed"])
    assert torque == pytest.approx(P.brake_torque, rel=1e-9)
    assert point["fluid_velocity"] == pytest.approx(c2, rel=1e-9)
    assert phasor_torque(point["motor_speed"]) == pytest.approx(P.brake_torque, rel=1e-9)


def test_the_operating_point_turns_the_bearings_too():
    """With the default bearings the coupling carries the load and the turbine's friction, and the motor that
    and the pump's and its own, each ``b w + M_c tanh(w / 0.1)`` written out here."""
    params = make_parameters()
    point = operating_point(params, "released")
    w1, w2 = point["motor_speed"], point["turbine_speed"]

    def bearings(body, w):
        return getattr(params, f"{body}_viscous") * w + getattr(params, f"{body}_friction") * np.tanh(w / 0.1)

    _, torque = closed_form(w1, w2)
    assert torque == pytest.approx(params.brake_torque + bearings("turbine", w2), rel=1e-9)
    assert phasor_torque(w1) == pytest.approx(torque + bearings("pump", w1) + bearings("motor", w1), rel=1e-9)
    assert point["turbine_torque"] == params.brake_torque


def test_characteristic_is_the_catalogue_curve():
    curve = characteristic(P, pump_speed_rpm=1436.0)
    w1 = 1436.0 * np.pi / 30
    _, expected = closed_form(w1, w1 * (1 - curve["slip"]))
    np.testing.assert_allclose(curve["torque_Nm"], expected, rtol=1e-12, atol=1e-12)
    assert curve["torque_Nm"][0] == 0.0
    assert np.all(np.diff(curve["torque_Nm"]) > 0)
    np.testing.assert_allclose(curve["capacity_factor"], expected / (P.rho * w1**2 * (2 * P.r2) ** 5))
    assert capacity_factor(26.6, 800.0, 150.0, 0.27) == pytest.approx(26.6 / (800 * 150**2 * 0.27**5))


def test_torque_capacity_falls_with_fill():
    fills = np.linspace(0.0, 1.0, 11)
    stall = [characteristic(P, 1436.0, fill=f, slips=[1.0])["torque_Nm"][0] for f in fills]
    rated = [characteristic(P, 1436.0, fill=f, slips=[0.035])["torque_Nm"][0] for f in fills]
    assert stall[0] == 0.0 and rated[0] == 0.0
    assert np.all(np.diff(stall) > 0) and np.all(np.diff(rated) > 0)
    w1 = 1436.0 * np.pi / 30
    assert stall[-1] == pytest.approx(closed_form(w1, 0.0, fill=1.0)[1])


def test_empty_coupling_transmits_nothing():
    end = simulate("braking", duration=3.0, fill=0.0, **FRICTIONLESS).row(-1)
    assert end["turbine_torque_Nm"] == 0.0
    assert end["motor_speed_rpm"] == pytest.approx(1500.0, abs=1e-6)


@pytest.mark.parametrize("slip", [1.0, 1.2, 1.5, 1.9, 2.0, 2.5])
def test_a_turbine_turning_backwards_carries_eq_16s_steady_torque_by_hand(slip):
    # Eq. (16) with dc2/dt = 0: c2 = sqrt(k (w1^2 - w2^2) / L), k = r2^2 - r1^2 at full fill, and Eq. (14)'s
    # torque rho A2 c2 (r2^2 w1 - r1^2 w2); past slip 2 the flow reverses and the radii swap.  At slip 2
    # (w2 = -w1) both wheels' centrifugal heads are equal and opposite: no circulation, no torque.
    p = make_parameters(fill=1.0)
    w1 = 150.0
    w2 = w1 * (1.0 - slip)
    head = (p.r2**2 - p.r1**2) * (w1**2 - w2**2)
    c2 = np.sign(head) * np.sqrt(abs(head) / p.L)
    swirl = p.r2**2 * w1 - p.r1**2 * w2 if c2 >= 0.0 else p.r2**2 * w2 - p.r1**2 * w1
    assert steady_torque(w1, w2, p) == pytest.approx(p.rho * p.A2 * c2 * swirl, rel=1e-12, abs=1e-9)
    assert (steady_torque(w1, w2, p) == 0.0) == (slip == 2.0)
