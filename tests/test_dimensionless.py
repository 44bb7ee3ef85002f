"""Eq. (17) against the dimensional bench, and the paper's scheme of Eq. (18)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from model import dimensionless, simulate
from model.parameters import FRICTIONLESS, make_parameters

W0 = 1436 * np.pi / 30
PUMP_TORQUE, LOAD = 30.0, 20.0
SETUP = {
    "duration": 2.0,
    "parameters": {
        "fill": 1.0,
        "motor_model": "constant",
        "motor_torque": PUMP_TORQUE,
        "brake_torque": LOAD,
        **FRICTIONLESS,  # Eq. (17) has none
    },
    "initial": {
        "motor": "on",
        "clutch": "engaged",
        "brake": "released",
        "motor_speed_rpm": 1000.0,
        "pump_speed_rpm": 1000.0,
        "turbine_speed_rpm": 500.0,
        "fluid_velocity_m_s": 1.0,
    },
}
PARAMS = make_parameters(**SETUP["parameters"])
GROUPS = dimensionless.groups(PARAMS, W0, pump_inertia=PARAMS.J1 + PARAMS.J_motor, fill=1.0)
START = np.array([1.0 / (PARAMS.r2 * W0), 1000 * np.pi / 30 / W0, 500 * np.pi / 30 / W0])
T1, T2 = PUMP_TORQUE / GROUPS.torque_scale, LOAD / GROUPS.torque_scale


def solve_eq17(t11):
    solution = solve_ivp(
        dimensionless.rhs,
        (0.0, t11[-1]),
        START,
        method="DOP853",
        rtol=1e-12,
        atol=1e-12,
        t_eval=t11,
        args=(GROUPS, T1, T2),
    )
    return solution.y


def test_groups_are_the_papers_definitions():
    p = PARAMS
    scale = p.rho * p.A2 * p.r2**3
    assert GROUPS.a_sq == pytest.approx((p.r1 / p.r2) ** 2, rel=1e-12)
    assert GROUPS.p == pytest.approx(p.Phi / p.r2)
    assert GROUPS.Q1 == pytest.approx((p.J1 + p.J_motor) / scale)
    assert GROUPS.Q2 == pytest.approx(p.J2 / scale)
    assert GROUPS.torque_scale == pytest.approx(scale * W0**2)


def test_eq17_agrees_with_the_dimensional_bench():
    result = simulate(SETUP, sample_interval=0.02, rtol=1e-10, atol=1e-12)
    x, y, z = solve_eq17(W0 * result["time_s"])
    assert result["turbine_speed_rpm"].min() > 0.0, "the brake must slip throughout for a constant T2"
    np.testing.assert_allclose(result["fluid_velocity_m_s"], x * GROUPS.velocity_scale, rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(result["pump_speed_rpm"], y * W0 * 30 / np.pi, rtol=1e-7)
    np.testing.assert_allclose(result["turbine_speed_rpm"], z * W0 * 30 / np.pi, rtol=1e-7)


def observed_order(errors):
    return np.log2(np.array(errors[:-1]) / np.array(errors[1:]))


def test_paper_scheme_converges_at_first_order():
    t11_end = W0 * 1.0
    exact = solve_eq17(np.array([0.0, t11_end]))[:, -1]
    errors = []
    for dt11 in (0.2, 0.1, 0.05, 0.025):
        _, x, y, z = dimensionless.paper_scheme(*START, t11_end, dt11, GROUPS, T1, T2)
        errors.append(np.max(np.abs(np.array([x[-1], y[-1], z[-1]]) - exact)))
    order = observed_order(errors)
    assert np.all(np.abs(order - 1.0) < 0.1), f"orders {order}"


def test_bench_paper_method_converges_at_first_order():
    """The paper's scheme on the whole bench, events included, converges to the accurate run."""
    accurate = simulate("runup", duration=2.0, sample_interval=0.1, rtol=1e-11, atol=1e-12)
    errors = []
    for step in (4e-4, 2e-4, 1e-4):
        coarse = simulate("runup", duration=2.0, sample_interval=0.1, method="paper", step=step)
        errors.append(np.max(np.abs(coarse["turbine_speed_rpm"] - accurate["turbine_speed_rpm"])))
    order = observed_order(errors)
    assert np.all(np.abs(order - 1.0) < 0.15), f"errors {errors}, orders {order}"


def test_torques_recovered_from_speeds():
    """Eq. (18) read backwards gives the applied torques from the speed records."""
    t11 = np.linspace(0.0, W0 * 1.0, 6001)
    x, y, z = solve_eq17(t11)
    x_recovered, t1, t2 = dimensionless.torques_from_speeds(t11, y, z, GROUPS, x0=START[0])
    assert np.max(np.abs(x_recovered - x)) < 2e-3 * np.max(np.abs(x))
    assert np.median(t1) == pytest.approx(T1, rel=2e-3)
    assert np.median(t2) == pytest.approx(T2, rel=2e-3)
