"""The integrators of the bench's hybrid system (``bench.evaluate``), compiled.

DOPRI5 with dense output, error control, a step budget and event location
(``integrate_adaptive``), and the explicit scheme of Eq. (18) in [1]
(``integrate_paper``).  Both stop at the first armed event so that the
simulator can switch a mode and resume.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import math

import numpy as np

from .bench import N_EVENTS, N_OBS, S, evaluate, event_values, record
from .compiled import jit

STATUS_DONE, STATUS_EVENT, STATUS_STEP_UNDERFLOW, STATUS_STEP_BUDGET = 0, 1, 2, 3


@jit
def _arm(g, armed):
    for k in range(N_EVENTS):
        if g[k] > 0.0:
            armed[k] = True


# Dormand-Prince 5(4) coefficients [2] and Hairer's 4th-order dense output [3].
# [2] J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6 (1980) 19-26.
# [3] E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary Differential
#     Equations I, 2nd ed., Springer 1993, section II.6 (code DOPRI5).
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
E1, E3, E4, E5, E6, E7 = 71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40
D1, D3, D4, D5, D6, D7 = (
    -12715105075 / 11282082432,
    87487479700 / 32700410799,
    -10690763975 / 1880347072,
    701980252875 / 199316789632,
    -1453857185 / 822651844,
    69997945 / 29380423,
)


@jit
def _dense(r, theta, out):
    """Hairer's continuous extension of DOPRI5 at ``theta`` in [0, 1] of the step."""
    s = 1.0 - theta
    out[:] = r[0] + theta * (r[1] + s * (r[2] + theta * (r[3] + s * r[4])))


@jit
def _first_root(r, h, t_new, p, m, armed, g_end, theta_end, y_mid, g_mid):
    """The first armed event whose switching function is negative at ``theta_end`` of the step, and the
    fraction of the step just past its root (bisection on the dense output ``r``); ``(-1, theta_end)``
    if none is."""
    event = -1
    first = theta_end
    for k in range(N_EVENTS):
        if not (armed[k] and g_end[k] < 0.0):
            continue
        lo, hi = 0.0, theta_end
        for _ in range(200):
            if (hi - lo) * h <= 1e-13 * max(1.0, abs(t_new)):
                break
            mid = 0.5 * (lo + hi)
            _dense(r, mid, y_mid)
            event_values(y_mid, p, m, g_mid)
            if g_mid[k] < 0.0:
                hi = mid
            else:
                lo = mid
        if event < 0 or hi < first:
            first = hi
            event = k
    return event, first


GRAZING = 0.25
"""A parabola's minimum below this share of its three values' spread is looked for on the dense output."""


@jit
def _dip(g_start, g_mid, g_end):
    """Where a parabola through a switching function's values at the start, middle and end of a step has
    its minimum, if that lies inside the step and near or below zero; else -1."""
    curvature = 2.0 * (g_start - 2.0 * g_mid + g_end)
    if curvature <= 0.0:
        return -1.0
    theta = 0.5 * (3.0 * g_start - 4.0 * g_mid + g_end) / curvature
    if not 0.0 < theta < 1.0:
        return -1.0
    lowest = g_start + theta * (4.0 * g_mid - 3.0 * g_start - g_end) + theta * theta * curvature
    spread = max(g_start, g_mid, g_end) - min(g_start, g_mid, g_end)
    return theta if lowest < GRAZING * spread else -1.0


@jit
def _lowest(r, k, theta, p, m, y_mid, g_mid):
    """The fraction of the step where switching function ``k`` is lowest near ``theta`` (golden-section
    search of the dense output ``r`` over the half step around it); leaves its values in ``g_mid``."""
    lo, hi = max(0.0, theta - 0.25), min(1.0, theta + 0.25)
    ratio = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(40):
        a = hi - ratio * (hi - lo)
        b = lo + ratio * (hi - lo)
        _dense(r, a, y_mid)
        event_values(y_mid, p, m, g_mid)
        g_a = g_mid[k]
        _dense(r, b, y_mid)
        event_values(y_mid, p, m, g_mid)
        if g_a < g_mid[k]:
            hi = b
        else:
            lo = a
    best = 0.5 * (lo + hi)
    _dense(r, best, y_mid)
    event_values(y_mid, p, m, g_mid)
    return best


@jit
def integrate_adaptive(t, y, t_end, h, rtol, atol, h_max, p, m, armed, sample_times, samples, max_steps):
    """Advance ``y`` in place from ``t`` towards ``t_end`` with error-controlled DOPRI5.

    Rows of ``samples`` receive the state and torques at ``sample_times``
    (which lie in ``(t, t_end]``) by dense output.  Integration stops early at
    the first armed event, located by bisection on the dense output and
    reported just past its root.  A switching function is also looked at in
    the middle of each step, and where a parabola through its three values
    dips below zero, so that a breakaway and re-stick inside one step is not
    missed.  A step with a non-finite value is rejected; after ``max_steps``
    attempts the run stops with ``STATUS_STEP_BUDGET``.

    Parameters
    ----------
    t : float
        Start time [s].
    y : numpy.ndarray
        The bench's state (``bench.STATE``), advanced in place.
    t_end : float
        Time to reach [s].
    h : float
        First step size to try [s].
    rtol, atol : float
        Relative and absolute error tolerances [-].
    h_max : float
        Largest step [s].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``bench.MODES``).
    armed : numpy.ndarray
        Which events may fire (bool per ``bench.EVENTS``); an event is armed once its value is positive.
    sample_times : numpy.ndarray
        Times of the output rows [s], in ``(t, t_end]``.
    samples : numpy.ndarray
        Receives one row ``[state..., observed...]`` per sample time.
    max_steps : int
        Step attempts allowed.

    Returns
    -------
    status : int
        ``STATUS_DONE``, ``STATUS_EVENT``, ``STATUS_STEP_UNDERFLOW`` or ``STATUS_STEP_BUDGET``.
    t : float
        The time reached [s].
    h : float
        The step size to go on with [s].
    n_samples : int
        Rows of ``samples`` filled.
    event : int
        The event that fired (an index of ``bench.EVENTS``), -1 for none.
    n_steps : int
        Steps taken.
    """
    n = y.size
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    k5 = np.empty(n)
    k6 = np.empty(n)
    k7 = np.empty(n)
    obs = np.empty(N_OBS)
    y_new = np.empty(n)
    tmp = np.empty(n)
    r = np.empty((5, n))
    g_new = np.empty(N_EVENTS)
    g_mid = np.empty(N_EVENTS)
    g_old = np.empty(N_EVENTS)
    g_half = np.empty(N_EVENTS)
    g_dip = np.empty(N_EVENTS)
    y_mid = np.empty(n)
    n_samples = 0
    n_steps = 0
    attempts = 0
    evaluate(y, p, m, k1, obs)
    event_values(y, p, m, g_old)
    while t_end - t > 1e-12 * max(1.0, abs(t_end)):
        h = min(h, h_max, t_end - t)
        if h <= 1e-13 * max(1.0, abs(t)):
            return STATUS_STEP_UNDERFLOW, t, h, n_samples, -1, n_steps
        attempts += 1
        if attempts > max_steps:
            return STATUS_STEP_BUDGET, t, h, n_samples, -1, n_steps
        tmp[:] = y + h * A21 * k1
        evaluate(tmp, p, m, k2, obs)
        tmp[:] = y + h * (A31 * k1 + A32 * k2)
        evaluate(tmp, p, m, k3, obs)
        tmp[:] = y + h * (A41 * k1 + A42 * k2 + A43 * k3)
        evaluate(tmp, p, m, k4, obs)
        tmp[:] = y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4)
        evaluate(tmp, p, m, k5, obs)
        tmp[:] = y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5)
        evaluate(tmp, p, m, k6, obs)
        y_new[:] = y + h * (B1 * k1 + B3 * k3 + B4 * k4 + B5 * k5 + B6 * k6)
        evaluate(y_new, p, m, k7, obs)
        err_sq = 0.0
        for i in range(n):
            e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
            scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
            err_sq += (e / scale) ** 2
        err = np.sqrt(err_sq / n)
        if not np.isfinite(err):
            h *= 0.2
            continue
        if err > 1.0:
            h *= max(0.2, 0.9 * err**-0.2)
            continue
        n_steps += 1
        r[0] = y
        r[1] = y_new - y
        r[2] = h * k1 - r[1]
        r[3] = r[1] - h * k7 - r[2]
        r[4] = h * (D1 * k1 + D3 * k3 + D4 * k4 + D5 * k5 + D6 * k6 + D7 * k7)
        t_new = t + h
        event_values(y_new, p, m, g_new)
        event, theta_end = _first_root(r, h, t_new, p, m, armed, g_new, 1.0, y_mid, g_mid)
        if np.any(armed):
            _dense(r, 0.5, y_mid)
            event_values(y_mid, p, m, g_half)
            early, theta = _first_root(r, h, t_new, p, m, armed, g_half, 0.5, y_mid, g_mid)
            if early >= 0 and theta < theta_end:
                event, theta_end = early, theta
            for k in range(N_EVENTS):
                if not (armed[k] and g_half[k] >= 0.0 and g_new[k] >= 0.0):
                    continue
                theta = _dip(g_old[k], g_half[k], g_new[k])
                if 0.0 < theta < theta_end:
                    theta = _lowest(r, k, theta, p, m, y_mid, g_dip)
                    early, theta = _first_root(r, h, t_new, p, m, armed, g_dip, theta, y_mid, g_mid)
                    if early >= 0 and theta < theta_end:
                        event, theta_end = early, theta
        if event >= 0:
            t_new = t + theta_end * h
            _dense(r, theta_end, y_new)
        while n_samples < sample_times.size and sample_times[n_samples] <= t_new:
            _dense(r, (sample_times[n_samples] - t) / h, y_mid)
            record(y_mid, p, m, samples[n_samples])
            n_samples += 1
        t = t_new
        y[:] = y_new
        if event >= 0:
            return STATUS_EVENT, t, h, n_samples, event, n_steps
        _arm(g_new, armed)
        g_old[:] = g_new
        k1[:] = k7
        h *= min(5.0, max(0.2, 0.9 * err**-0.2)) if err > 0.0 else 5.0
    while n_samples < sample_times.size and sample_times[n_samples] <= t_end:
        record(y, p, m, samples[n_samples])
        n_samples += 1
    return STATUS_DONE, t, h, n_samples, -1, n_steps


@jit
def paper_step(y, h, p, m, y_new):
    """One step of the explicit scheme of Eq. (18) in [1] applied to the bench.

    The fluid velocity is advanced first from the old state; the speeds,
    temperature, fill and energies are then advanced with the new fluid
    velocity, as Eq. (18) evaluates ``F_{i+1} = x_{i+1} (y - a^2 z)``.  Each
    update is explicit, so the scheme is first order.  (The x-line of Eq. (18)
    as printed lacks the ``x_i +`` of its forward difference; see
    ``dimensionless.paper_scheme``.)

    Parameters
    ----------
    y : numpy.ndarray
        The bench's state (``bench.STATE``).
    h : float
        Step [s].
    p : numpy.ndarray
        The packed parameters.
    m : numpy.ndarray
        The discrete modes.
    y_new : numpy.ndarray
        Receives the state after the step.
    """
    n = y.size
    dydt = np.empty(n)
    obs = np.empty(N_OBS)
    evaluate(y, p, m, dydt, obs)
    y_new[:] = y
    y_new[S.fluid_velocity] = y[S.fluid_velocity] + h * dydt[S.fluid_velocity]
    evaluate(y_new, p, m, dydt, obs)
    for i in range(n):
        if i != S.fluid_velocity:
            y_new[i] = y[i] + h * dydt[i]


@jit
def integrate_paper(t, y, t_end, dt, p, m, armed, sample_times, samples):
    """Advance ``y`` in place with fixed steps ``dt`` of ``paper_step``.

    Samples are interpolated linearly, and an armed event stops the run at
    the end of the step where it fired (first order, like the scheme).

    Parameters
    ----------
    t : float
        Start time [s].
    y : numpy.ndarray
        The bench's state, advanced in place.
    t_end : float
        Time to reach [s].
    dt : float
        Fixed step [s].
    p : numpy.ndarray
        The packed parameters (``simulator.pack``).
    m : numpy.ndarray
        The discrete modes (``bench.MODES``).
    armed : numpy.ndarray
        Which events may fire (bool per ``bench.EVENTS``); an event is armed once its value is positive.
    sample_times : numpy.ndarray
        Times of the output rows [s], in ``(t, t_end]``.
    samples : numpy.ndarray
        Receives one row ``[state..., observed...]`` per sample time.

    Returns
    -------
    status : int
        ``STATUS_DONE``, ``STATUS_EVENT``, ``STATUS_STEP_UNDERFLOW`` or ``STATUS_STEP_BUDGET``.
    t : float
        The time reached [s].
    h : float
        The step size to go on with [s].
    n_samples : int
        Rows of ``samples`` filled.
    event : int
        The event that fired (an index of ``bench.EVENTS``), -1 for none.
    n_steps : int
        Steps taken.
    """
    n = y.size
    y_new = np.empty(n)
    y_mid = np.empty(n)
    g_new = np.empty(N_EVENTS)
    n_samples = 0
    n_steps = 0
    while t < t_end:
        h = min(dt, t_end - t)
        if t_end - t - h < 1e-9 * dt:
            h = t_end - t
        paper_step(y, h, p, m, y_new)
        n_steps += 1
        t_new = t_end if h == t_end - t else t + h
        while n_samples < sample_times.size and sample_times[n_samples] <= t_new:
            theta = (sample_times[n_samples] - t) / h
            y_mid[:] = y + theta * (y_new - y)
            record(y_mid, p, m, samples[n_samples])
            n_samples += 1
        t = t_new
        y[:] = y_new
        event_values(y, p, m, g_new)
        for k in range(N_EVENTS):
            if armed[k] and g_new[k] < 0.0:
                return STATUS_EVENT, t, dt, n_samples, k, n_steps
        _arm(g_new, armed)
    return STATUS_DONE, t, dt, n_samples, -1, n_steps
