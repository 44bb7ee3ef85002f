"""The coupling in dimensionless form, Eq. (17) of [1], and the paper's scheme, Eq. (18).

With the reference speed ``w0`` (the motor's), Eq. (16) becomes Eq. (17) in

    x = c2 / (r2 w0),  y = w1 / w0,  z = w2 / w0,  t11 = w0 t,
    a = r1 / r2,  p = Phi / r2,  Q_i = J_i / (rho A2 r2^3),
    T_i = M_i / (rho A2 r2^3 w0^2),

    dx/dt11 = [(1 - a^2)(y^2 - z^2) - L x |x|] / (2 p)
    Q1 dy/dt11 = T1 - F,   Q2 dz/dt11 = F - T2,   F = x (y - a^2 z)  (x >= 0),

where ``F`` is the dimensionless fluid torque; for reverse flow (x < 0) it
is ``x (z - a^2 y)``, as in ``coupling.fluid_torque``.  A partial fill enters
through ``a^2 = r1e^2 / r2^2`` and the circulating section ``f A2``.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import dataclasses

import numpy as np

from .coupling import circulating_area, inner_radius_sq
from .errors import ModelInputError
from .messages import message


@dataclasses.dataclass(frozen=True)
class Groups:
    """The dimensionless groups of Eq. (17) and the scales that make them."""

    a_sq: float
    p: float
    L: float
    Q1: float
    Q2: float
    w0: float
    velocity_scale: float
    torque_scale: float


def groups(params, w0, *, pump_inertia=None, turbine_inertia=None, fill=None):
    """The dimensionless groups of Eq. (17) at a reference speed.

    Parameters
    ----------
    params : BenchParameters
        The bench parameters.
    w0 : float
        Reference speed [rad/s]; the dimensionless time is ``t11 = w0 t``.
    pump_inertia : float, optional
        Pump-side inertia [kg m^2]; by default ``J1``.  Pass ``J1 + J_motor``
        for a pump driven through a locked clutch.
    turbine_inertia : float, optional
        Turbine-side inertia [kg m^2]; by default ``J2``.  Pass ``J2 - J_flywheel``
        to read ``T2`` as torque meter 7.
    fill : float, optional
        Oil fill [-], above 0; by default ``params.fill`` (1 gives the paper's full torus).

    Returns
    -------
    Groups
        ``a^2, p, L, Q1, Q2`` [-] and the scales: ``w0`` [rad/s], the velocity
        scale ``r2 w0`` [m/s] and the torque scale ``rho A r2^3 w0^2`` [N m].

    Raises
    ------
    ModelInputError
        For a fill of 0 or less.
    """
    fill = params.fill if fill is None else fill
    if not fill > 0.0:
        raise ModelInputError(message("api.groups_need_fill", fill=fill))
    pump_inertia = params.J1 if pump_inertia is None else pump_inertia
    turbine_inertia = params.J2 if turbine_inertia is None else turbine_inertia
    inertia_scale = params.rho * circulating_area(params.A2, fill) * params.r2**3
    return Groups(
        a_sq=inner_radius_sq(params.r1, params.r2, fill) / params.r2**2,
        p=params.Phi / params.r2,
        L=params.L,
        Q1=pump_inertia / inertia_scale,
        Q2=turbine_inertia / inertia_scale,
        w0=w0,
        velocity_scale=params.r2 * w0,
        torque_scale=inertia_scale * w0 * w0,
    )


def fluid_torque(x, y, z, a_sq):
    """Dimensionless fluid torque ``F`` of Eq. (17), the radii swapped in reverse flow.

    Parameters
    ----------
    x : float or numpy.ndarray
        Dimensionless meridian velocity ``c2 / (r2 w0)`` [-].
    y, z : float or numpy.ndarray
        Dimensionless pump and turbine speeds ``w / w0`` [-].
    a_sq : float
        Squared radius ratio ``(r1e / r2)^2`` [-].

    Returns
    -------
    numpy.ndarray
        ``F`` [-], the torque over the torque scale.
    """
    return np.where(x >= 0.0, x * (y - a_sq * z), x * (z - a_sq * y))


def fluid_rate(x, y, z, g):
    """The first line of Eq. (17), with the loss written ``L x |x|``.

    Parameters
    ----------
    x, y, z : float or numpy.ndarray
        Dimensionless velocity and pump and turbine speeds [-].
    g : Groups
        The groups of Eq. (17) (``groups``).

    Returns
    -------
    float or numpy.ndarray
        ``dx/dt11`` [-].
    """
    return ((1.0 - g.a_sq) * (y * y - z * z) - g.L * x * np.abs(x)) / (2.0 * g.p)


def rhs(t11, state, g, T1, T2):
    """Right-hand side of Eq. (17) for constant torques.

    Parameters
    ----------
    t11 : float
        Dimensionless time ``w0 t`` [-] (unused: the system is autonomous; kept for ODE solvers).
    state : sequence of float
        ``(x, y, z)`` [-].
    g : Groups
        The groups of Eq. (17).
    T1, T2 : float
        Dimensionless pump and turbine torques [-].

    Returns
    -------
    numpy.ndarray
        ``d(x, y, z)/dt11`` [-].
    """
    x, y, z = state
    force = fluid_torque(x, y, z, g.a_sq)
    return np.array([fluid_rate(x, y, z, g), (T1 - force) / g.Q1, (force - T2) / g.Q2])


def paper_scheme(x0, y0, z0, t11_end, dt11, g, T1, T2):
    """Solve Eq. (17) forward with the explicit finite differences of Eq. (18).

    As printed, the x-update of Eq. (18) reads ``x_{i+1} = x_i dt11 [...] / 2p``;
    the ``x_i +`` of the forward difference on its left-hand side is missing and
    is restored here.  The fluid velocity is advanced first; the new ``x_{i+1}``
    then enters ``F_{i+1} = x_{i+1}(y_i - a^2 z_i)``, and the torque lines of
    Eq. (18), solved for the speeds, advance ``y`` and ``z``.  First order in ``dt11``.

    Parameters
    ----------
    x0, y0, z0 : float
        Dimensionless velocity and speeds at the start [-].
    t11_end : float
        Dimensionless end time [-].
    dt11 : float
        Dimensionless step [-].
    g : Groups
        The groups of Eq. (17).
    T1, T2 : float
        Dimensionless pump and turbine torques, held constant [-].

    Returns
    -------
    t11, x, y, z : numpy.ndarray
        Dimensionless times and the solution at them [-].
    """
    steps = int(np.ceil(t11_end / dt11 - 1e-9))
    t11 = np.minimum(np.arange(steps + 1) * dt11, t11_end)
    x, y, z = (np.empty(steps + 1) for _ in range(3))
    x[0], y[0], z[0] = x0, y0, z0
    for i in range(steps):
        h = t11[i + 1] - t11[i]
        x[i + 1] = x[i] + h * fluid_rate(x[i], y[i], z[i], g)
        force = fluid_torque(x[i + 1], y[i], z[i], g.a_sq)
        y[i + 1] = y[i] + h * (T1 - force) / g.Q1
        z[i + 1] = z[i] + h * (force - T2) / g.Q2
    return t11, x, y, z


def torques_from_speeds(t11, y, z, g, x0=0.0):
    """Eq. (18) as the paper uses it: the torques from measured speeds.

    ``x`` is integrated from ``x0`` by the x-line of Eq. (18), then
    ``T1 = Q1 dy/dt11 + F`` and ``T2 = -Q2 dz/dt11 + F`` on each interval.
    Explicit: it diverges for coarse samples (``compare.torques_from_speeds`` does not).

    Parameters
    ----------
    t11 : array_like
        Dimensionless sample times ``w0 t`` [-].
    y, z : array_like
        Dimensionless pump and turbine speeds at them [-].
    g : Groups
        The groups of Eq. (17).
    x0 : float, default 0.0
        Dimensionless velocity at the first sample [-].

    Returns
    -------
    x, T1, T2 : numpy.ndarray
        Dimensionless velocity and pump and turbine torques [-]; the torques hold
        for the interval ending at each sample (the first repeats the second).
    """
    t11, y, z = (np.asarray(v, dtype=float) for v in (t11, y, z))
    x = np.empty_like(y)
    x[0] = x0
    for i in range(len(y) - 1):
        h = t11[i + 1] - t11[i]
        x[i + 1] = x[i] + h * fluid_rate(x[i], y[i], z[i], g)
    force = fluid_torque(x, y, z, g.a_sq)
    dt = np.diff(t11)
    T1 = np.empty_like(y)
    T2 = np.empty_like(y)
    T1[1:] = g.Q1 * np.diff(y) / dt + force[1:]
    T2[1:] = -g.Q2 * np.diff(z) / dt + force[1:]
    T1[0], T2[0] = T1[1], T2[1]
    return x, T1, T2
