"""The fluid loop of the coupling: Eqs. (9), (11) and (16) of [1].

The meridian stream leaves the pump at the outer radius ``r2`` and returns
from the turbine at the inner radius ``r1`` (forward flow, ``c2 > 0``).

Reverse flow
------------
When the turbine overruns the pump (``w2 > w1``) the head of Eq. (11) is
negative and the circulation reverses.  The loss term is written
``L c2 |c2|`` so that friction always opposes the flow.  With ``c2 < 0`` the
fluid crosses the pump inwards, entering at ``r2`` with the turbine's swirl
``r2 w2`` and leaving at ``r1`` with ``r1 w1``; the angular-momentum balance
of Eq. (5) with inlet and outlet radii swapped gives the torque on the pump

    M = rho |Q| (r1^2 w1 - r2^2 w2) = rho A2 c2 (r2^2 w2 - r1^2 w1),

and the same torque drives the turbine.  Both branches meet at ``c2 = 0``.
The losses are Eq. (9) with ``|Q|``, never negative.

Energy
------
With ``E_f = rho A2 Phi c2^2 / 2`` (Eq. 1 with ``Q = A c`` constant along the
stream) both branches satisfy exactly

    M (w1 - w2) = dE_f/dt + loss_power,

so the fluid loop neither creates nor destroys energy; the bench energy
balance rests on this identity.

Partial fill
------------
Eq. (16) describes a full torus.  With a fill fraction ``f`` of the working
space, the rotating oil is flung outwards and forms a ring against the outer
wall; the stream then circulates only through that ring.  Two effects follow,
both exact at ``f = 1`` and vanishing at ``f = 0``:

* the circulating section scales with the oil volume, ``A = f A2``
  (the path length is fixed, so volume = section x length);
* the inner turning radius moves out until the annulus between it and ``r2``
  holds the oil, ``r1e^2 = r2^2 - f (r2^2 - r1^2)`` (annulus volume is
  proportional to ``r2^2 - r^2``).

Torque at a given slip then falls like ``f^1.5`` near stall and ``f^2.5``
near synchronism: the steep fall of torque capacity with fill that
constant-fill coupling catalogues show.

References
----------
[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import math


def circulating_area(A2, fill):
    """Meridian section of the circulating oil ring at a partial fill.

    Parameters
    ----------
    A2 : float
        Meridian flow section of the full torus at the turbine inlet [m^2].
    fill : float
        Oil fill as a fraction of the working space [-].

    Returns
    -------
    float
        Section of the circulating ring [m^2], ``fill A2``.
    """
    return A2 * fill


def inner_radius_sq(r1, r2, fill):
    """Squared inner turning radius of the oil ring at a partial fill.

    The oil is flung outwards into a ring against the outer wall; its inner
    radius moves out until the annulus holds the oil.

    Parameters
    ----------
    r1 : float
        Inner radius of the full torus's mean streamline [m].
    r2 : float
        Outer radius of the mean streamline [m].
    fill : float
        Oil fill as a fraction of the working space [-].

    Returns
    -------
    float
        ``r1e^2 = r2^2 - fill (r2^2 - r1^2)`` [m^2]; ``r1^2`` at ``fill = 1``.
    """
    return r2 * r2 - fill * (r2 * r2 - r1 * r1)


def fluid_acceleration(c2, w1, w2, r1e_sq, r2, Phi, L):
    """Rate of change of the meridian velocity, Eq. (11)/(16), with the loss written ``L c2 |c2|``.

    Parameters
    ----------
    c2 : float
        Meridian fluid velocity at the turbine inlet [m/s].
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    r1e_sq : float
        Squared inner turning radius [m^2] (``inner_radius_sq``).
    r2 : float
        Outer radius of the mean streamline [m].
    Phi : float
        Inertance length [m].
    L : float
        Loss coefficient of one full circulation [-].

    Returns
    -------
    float
        ``dc2/dt`` [m/s^2].
    """
    head = (r2 * r2 - r1e_sq) * (w1 * w1 - w2 * w2)
    return 0.5 * (head - L * c2 * abs(c2)) / Phi


def fluid_torque(c2, w1, w2, rho, area, r1e_sq, r2):
    """Torque the stream takes from the pump and gives to the turbine.

    Forward flow is the last term of Eq. (14)/(15), ``rho A2 c2 (r2^2 w1 -
    r1^2 w2)``; reverse flow swaps the radii (module docstring).

    Parameters
    ----------
    c2 : float
        Meridian fluid velocity [m/s]; negative in reverse flow.
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    rho : float
        Oil density [kg/m^3].
    area : float
        Circulating section [m^2] (``circulating_area``).
    r1e_sq : float
        Squared inner turning radius [m^2] (``inner_radius_sq``).
    r2 : float
        Outer radius of the mean streamline [m].

    Returns
    -------
    float
        Fluid torque [N m].
    """
    r2_sq = r2 * r2
    if c2 >= 0.0:
        return rho * area * c2 * (r2_sq * w1 - r1e_sq * w2)
    return rho * area * c2 * (r2_sq * w2 - r1e_sq * w1)


def loss_power(c2, w1, w2, rho, area, r1e_sq, r2, L):
    """Hydraulic loss power, Eq. (9) with ``|Q|``: shock at the wheel inlets plus friction round the loop.

    Parameters
    ----------
    c2, w1, w2, rho, area, r1e_sq, r2 : float
        As for ``fluid_torque`` [m/s, rad/s, rad/s, kg/m^3, m^2, m^2, m].
    L : float
        Loss coefficient of one full circulation [-].

    Returns
    -------
    float
        Loss power [W], never negative.
    """
    dw = w1 - w2
    return 0.5 * rho * area * abs(c2) * ((r1e_sq + r2 * r2) * dw * dw + L * c2 * c2)


def fluid_kinetic_energy(c2, rho, area, Phi):
    """Kinetic energy of the meridian circulation, Eq. (1): ``rho area Phi c2^2 / 2``.

    Parameters
    ----------
    c2 : float or numpy.ndarray
        Meridian fluid velocity [m/s].
    rho : float
        Oil density [kg/m^3].
    area : float or numpy.ndarray
        Circulating section [m^2].
    Phi : float
        Inertance length [m].

    Returns
    -------
    float or numpy.ndarray
        Kinetic energy [J].
    """
    return 0.5 * rho * area * Phi * c2 * c2


def steady_fluid_velocity(w1, w2, r1e_sq, r2, L):
    """Steady meridian velocity: Eq. (11) with ``dc2/dt = 0``.

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    r1e_sq : float
        Squared inner turning radius [m^2].
    r2 : float
        Outer radius of the mean streamline [m].
    L : float
        Loss coefficient [-], positive.

    Returns
    -------
    float
        ``c2 = sign(h) sqrt(|h| / L)`` [m/s], where ``h = (r2^2 - r1e^2)(w1^2 - w2^2)`` [m^2/s^2].
    """
    head = (r2 * r2 - r1e_sq) * (w1 * w1 - w2 * w2)
    return math.copysign(math.sqrt(abs(head) / L), head)
