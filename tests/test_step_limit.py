"""The paper's fixed step: refused above its stability limit on the bench, never a NaN below it."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import BUILTIN_NAMES, Simulator, StepError, simulate
from model.stability import euler_step_limit, scheme_step_limit

STATES = ["motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm", "fluid_velocity_m_s", "fluid_torque_Nm"]
DURATION = 3.0
"""Seconds of each run [s]: long enough for every scenario's events and for an unstable step to blow up."""


def _limit(name):
    """The limit [s] the refusal of the longest step names."""
    with pytest.raises(StepError) as refused:
        Simulator(name, method="paper", step=0.1)
    return refused.value.message.values["limit"]


def _finite(result):
    return bool(np.all(np.isfinite(result.to_frame()[STATES].to_numpy())))


@settings(max_examples=40, deadline=None)
@given(name=st.sampled_from(BUILTIN_NAMES), step=st.floats(min_value=1e-3, max_value=0.1))
def test_the_paper_scheme_runs_finite_or_refuses_a_step_above_its_computed_limit(name, step):
    try:
        result = simulate(name, duration=DURATION, method="paper", step=step)
    except StepError as error:
        assert error.message.id == "api.step_unstable"
        assert step > error.message.values["limit"]
        assert "step = " in str(error) and "\n" not in str(error)
        return
    assert step <= _limit(name)
    assert _finite(result)


@pytest.mark.parametrize("name", BUILTIN_NAMES)
def test_a_step_a_little_below_the_limit_runs_finite_and_one_above_is_refused(name):
    limit = _limit(name)
    assert 1e-3 < limit < 0.1
    assert _finite(simulate(name, duration=DURATION, method="paper", step=0.99 * limit))
    with pytest.raises(StepError, match=r"step = .* s is above .* s"):
        simulate(name, method="paper", step=1.01 * limit)


def test_the_limit_is_the_motors_own_mode_on_the_default_bench():
    # Clutch slipping at synchronous speed: the motor alone, lambda = motor slope / J_motor, h = 2/|lambda|.
    assert _limit("mode1") == pytest.approx(0.00603, rel=0.01)
    # A heavier motor moves slower: its limit rises, the bench's mode sets it.
    with pytest.raises(StepError) as refused:
        Simulator("mode1", method="paper", step=0.1, J_motor=0.05)
    assert refused.value.message.values["limit"] > 0.01


def test_a_fill_set_by_the_scenario_or_by_a_hand_is_checked_too():
    # With a heavy motor the fluid sets the limit, and more oil circulates faster: 0.0203 s at 80 %, 0.0174 at 100 %.
    heavy = {"J_motor": 0.05, "fill": 0.5}
    scripted = {
        "duration": 2.0,
        "initial": {"motor": "on", "clutch": "engaged", "brake": "released", "steady": True},
        "events": [{"time": 1.0, "action": "set", "fill": 1.0}],
    }
    assert _finite(simulate("runup", duration=2.0, method="paper", step=0.019, **heavy))
    with pytest.raises(StepError):
        Simulator(scripted, method="paper", step=0.019, **heavy)
    simulator = Simulator("runup", method="paper", step=0.019, **heavy)
    simulator.advance(0.5)
    with pytest.raises(StepError):
        simulator.apply("set", fill=1.0)
    assert simulator.params.fill == 0.5


def test_the_disc_is_two_over_lambda_for_a_real_eigenvalue_and_shorter_for_a_complex_one():
    assert euler_step_limit([-50.0, 0.0, 3.0]) == pytest.approx(0.04)
    assert euler_step_limit([-3.0 + 4.0j]) == pytest.approx(6.0 / 25.0)  # below 2 / |lambda| = 0.4
    assert euler_step_limit([1.0]) == np.inf


def test_the_fluid_first_scheme_keeps_an_undamped_exchange_stable_the_disc_would_refuse():
    # dc/dt = w, dw/dt = -omega^2 c: symplectic Euler, stable to h omega = 2; forward Euler to no step.
    omega = 40.0
    jacobian = np.zeros((1, 4, 4))
    jacobian[0, 0, 3], jacobian[0, 3, 0] = 1.0, -(omega**2)
    assert scheme_step_limit(jacobian) == pytest.approx(2.0 / omega, rel=1e-3)
    assert euler_step_limit(np.linalg.eigvals(jacobian[0])) == np.inf  # Re = 0: the disc holds no damped mode
    real = np.zeros((1, 4, 4))
    real[0, 1, 1] = -331.0
    assert scheme_step_limit(real) == pytest.approx(2.0 / 331.0, rel=1e-3)


def test_the_adaptive_method_is_unaffected():
    assert _finite(simulate("braking", step=0.1))
