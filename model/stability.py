"""The longest step the paper's explicit scheme, Eq. (18) of [1], takes on a bench without blowing up.

Eq. (18) advances every state by one step of its rate, as forward Euler does, but the fluid first and the
shafts then with its new velocity.  Linearised at an operating point, with ``J`` the Jacobian of the bench's
right-hand side, one step multiplies a small deviation by

    G(h) = (I + h R) (I + h C),

``C`` the fluid's row of ``J`` and ``R`` the other rows.  The step ``h`` is stable where the spectral radius
of ``G(h)`` is at most 1 (or at most the growth ``exp(h Re lambda)`` of a mode the bench itself amplifies,
such as the motor on the rising branch of its curve, ``GROWTH_ALLOWANCE``); the limit is the first ``h``
where it is not.

This criterion is implemented rather than forward Euler's disc ``|1 + h lambda| <= 1`` (``euler_step_limit``;
``h <= 2 / |lambda|`` for a real negative eigenvalue), because the fluid-first update is symplectic Euler for
the exchange of torque between the stream and the shafts: their lightly damped pair (eigenvalues near the
imaginary axis at low circulation, undamped at counter-rotation where ``c2 = 0``) stays bounded up to about
``h |lambda| = 2``, where the disc would pass almost no step (it refuses 0.01 s on the default bench, which
runs finite to 0.036 s).  For a state that moves alone, such as the motor while the clutch slips, the two
agree: ``G = 1 + h lambda``.

The limit holds over the operating points the run can meet: every pump speed from rest to the highest the
bench can reach (the motor's synchronous speed, or an initial speed beyond it), the turbine turning either
way up to that speed, the fluid at its steady velocity there, and the initial state itself; each with the
clutch stuck or slipping (the motor then alone) and the turbine turning or held, since a hand (``apply``)
can bring any of them.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import itertools

import numpy as np

from . import bench
from .bench import M, S
from .steady import steady_velocity

DYNAMIC = (
    S.fluid_velocity,
    S.motor_speed,
    S.armature_speed,
    S.pump_speed,
    S.turbine_speed,
    S.flywheel_speed,
    S.drive_twist,
    S.driven_twist,
)
"""The states whose modes bound the step, the fluid's first; the others (temperature, fill, energies, relay
heat) are far slower.  On rigid shafts the armature follows the pump, the flywheel the turbine, and the
twists stay at 0, adding modes at 0."""
PUMP_POINTS = 5
TURBINE_POINTS = 9
"""Pump speeds from rest to the highest, turbine speeds from its negative to it: the grid of operating points,
whose corners and axes hold the fastest modes (stall at top speed, counter-rotation, synchronism)."""
NUDGE = 1e-6
"""Relative change of a state for its column of the Jacobian (forward difference) [-]."""
TOLERANCE = 1e-6
"""Growth per step [-] taken as round-off of the Jacobian rather than instability."""
GROWTH_ALLOWANCE = 2.0
"""Where the bench itself amplifies a mode at the rate ``a``, the scheme may amplify at up to this times
``a``: its own error on a growing mode, of order ``h^2``, is not instability."""
SCAN = np.geomspace(1e-5, 0.1, 15)
"""Steps [s] scanned for the first unstable one before bisection; 0.1 s is the longest the scheme takes."""
BISECTIONS = 14


def euler_step_limit(eigenvalues):
    """Longest step [s] inside forward Euler's disc ``|1 + h lambda| <= 1`` for every damped eigenvalue.

    Parameters
    ----------
    eigenvalues : array_like of complex
        Eigenvalues of the Jacobian of the right-hand side [1/s].

    Returns
    -------
    float
        ``min(-2 Re(lambda) / |lambda|^2)`` over the eigenvalues with ``Re(lambda) < 0`` [s]; ``inf`` if none.
    """
    values = np.asarray(eigenvalues, dtype=complex).ravel()
    damped = values[values.real < 0.0]
    if damped.size == 0:
        return np.inf
    return float(np.min(-2.0 * damped.real / np.abs(damped) ** 2))


def step_amplification(jacobians, h):
    """The linearised step of Eq. (18) in [1], ``G(h) = (I + h R)(I + h C)`` (module docstring).

    Parameters
    ----------
    jacobians : numpy.ndarray
        Jacobians [1/s] of the rates of ``DYNAMIC`` (the fluid's first), shape ``(..., n, n)``.
    h : float
        Step [s].

    Returns
    -------
    numpy.ndarray
        ``G(h)`` [-], the shape of ``jacobians``.
    """
    identity = np.eye(jacobians.shape[-1])
    fluid_first = identity + h * np.where(np.arange(jacobians.shape[-1])[:, None] == 0, jacobians, 0.0)
    then_shafts = identity + h * np.where(np.arange(jacobians.shape[-1])[:, None] == 0, 0.0, jacobians)
    return then_shafts @ fluid_first


def _unstable(jacobians, growth, h):
    """Whether a step ``h`` [s] amplifies a deviation at any of ``jacobians`` beyond the bench's own growth."""
    radius = np.abs(np.linalg.eigvals(step_amplification(jacobians, h))).max(axis=-1)
    return bool(np.any(radius > np.exp(GROWTH_ALLOWANCE * h * growth) + TOLERANCE))


def scheme_step_limit(jacobians):
    """Longest step [s] at which Eq. (18) of [1] amplifies no deviation beyond the bench's own growth.

    Parameters
    ----------
    jacobians : numpy.ndarray
        Jacobians [1/s] of the rates of ``DYNAMIC`` (the fluid's first), shape ``(k, n, n)``.

    Returns
    -------
    float
        The first unstable step [s], to a relative ``2**-BISECTIONS`` of the scan's spacing; ``inf`` when
        every step up to ``SCAN[-1]`` is stable.
    """
    growth = np.maximum(np.linalg.eigvals(jacobians).real.max(axis=-1), 0.0)
    low = 0.0
    for high in SCAN:
        if _unstable(jacobians, growth, high):
            break
        low = high
    else:
        return np.inf
    for _ in range(BISECTIONS):
        middle = 0.5 * (low + high)
        low, high = (low, middle) if _unstable(jacobians, growth, middle) else (middle, high)
    return low


def _jacobian(y, p, m):
    """The Jacobian [1/s] of ``bench.evaluate``'s rates of ``DYNAMIC`` with respect to those states."""
    rows = list(DYNAMIC)
    rates = np.empty(bench.N_STATE)
    nudged_rates = np.empty(bench.N_STATE)
    obs = np.empty(bench.N_OBS)
    bench.evaluate(y, p, m, rates, obs)
    jacobian = np.empty((len(rows), len(rows)))
    for column, index in enumerate(rows):
        nudged = y.copy()
        delta = NUDGE * max(1.0, abs(y[index]))
        nudged[index] += delta
        bench.evaluate(nudged, p, m, nudged_rates, obs)
        jacobian[:, column] = (nudged_rates[rows] - rates[rows]) / delta
    return jacobian


def _modes():
    """Motor on; the clutch stuck or slipping; the turbine turning (the brake slipping) or held."""
    for clutch_slip, turning in itertools.product((0, 1), (True, False)):
        m = np.zeros(len(bench.MODES), dtype=np.int64)
        m[M.motor_on] = m[M.clutch_engaged] = 1
        m[M.clutch_slip] = clutch_slip
        m[M.brake_slip] = 1 if turning else 0
        m[M.brake_locked] = 0 if turning else 1
        yield m


def operating_points(y0, params, top_speed):
    """The states at which the run's modes are linearised (module docstring).

    Parameters
    ----------
    y0 : numpy.ndarray
        The initial state (``bench.STATE``), each in its unit; it is one of the points.
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (for the steady fluid velocity).
    top_speed : float
        Highest speed the run can reach [rad/s].

    Returns
    -------
    list of numpy.ndarray
        States, each in ``bench.STATE``'s units.
    """
    points = [y0]
    for w1, w2 in itertools.product(
        np.linspace(0.0, top_speed, PUMP_POINTS), np.linspace(-top_speed, top_speed, TURBINE_POINTS)
    ):
        y = y0.copy()
        y[S.motor_speed] = y[S.armature_speed] = y[S.pump_speed] = w1
        y[S.turbine_speed] = y[S.flywheel_speed] = w2
        y[S.fluid_velocity] = steady_velocity(w1, w2, params, y0[S.fill]) if y0[S.fill] > 0.0 else 0.0
        points.append(y)
    return points


def paper_step_limit(y0, params, p, top_speed):
    """Longest stable step [s] of Eq. (18) in [1] on the bench ``p`` from ``y0``: ``scheme_step_limit`` over
    the operating points and modes the run can meet.

    Parameters
    ----------
    y0 : numpy.ndarray
        The initial state (``bench.STATE``), each in its unit.
    params : BenchParameters
        The bench parameters ``p`` packs.
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    top_speed : float
        Highest speed the run can reach [rad/s].

    Returns
    -------
    float
        The step limit [s]; ``inf`` when every step the scheme takes is stable.
    """
    jacobians = [_jacobian(y, p, m) for y in operating_points(y0, params, top_speed) for m in _modes()]
    return scheme_step_limit(np.nan_to_num(np.array(jacobians)))
