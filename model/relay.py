"""The motor's thermal overload relay: an I^2 t thermal memory with the trip classes of IEC 60947-4-1.

A bimetal (or electronic) overload relay heats with the square of the motor
current and cools when it falls.  Its thermal state ``theta`` [-] follows

    tau dtheta/dt = (I / I_set)^2 - theta,

so that it settles at ``(I / I_set)^2``: 1 at the setting current.  The relay
trips when ``theta`` reaches ``TRIP_LEVEL = 1.125^2``, between the 1.05 and 1.2
multiples of the setting at which the standard's Table 3 [1] asks it not to
trip and to trip.  From cold, at a multiple ``m`` of the setting, the trip time
is ``tau ln(m^2 / (m^2 - TRIP_LEVEL))`` (``trip_time``); a steady current above
``sqrt(TRIP_LEVEL)`` times the setting trips it in the end (``trip_current``).

The time constant of each trip class places the cold trip at 7.2 times the
setting at 80 % of the class's limit (Table 2 of [1]: class 10 trips within
4-10 s, class 20 within 6-20 s, class 30 within 9-30 s); from the hot state it
then trips at 1.5 times the setting within the standard's 2, 4 and 8 minutes
(77, 155 and 232 s).  After a trip it can be reset once it has cooled to
``RESET_LEVEL``.

[1] IEC 60947-4-1:2018, Low-voltage switchgear and controlgear - Part 4-1:
    Contactors and motor-starters, section 8.2.1.5.1 (Tables 2 and 3).
"""

import math

TRIP_CLASSES = ("off", "10", "20", "30")
TRIP_LEVEL = 1.125**2
"""Thermal state [-] at which the relay trips."""
RESET_LEVEL = 0.8 * TRIP_LEVEL
"""Thermal state [-] below which a tripped relay can be reset."""
LOCKED_ROTOR_MULTIPLE = 7.2
"""Multiple of the setting current at which the standard states each class's trip time (Table 2 of [1])."""
CLASS_SHARE = 0.8
"""Share of the class's trip-time limit at which this relay trips from cold at 7.2 times its setting."""


def time_constant(trip_class):
    """Thermal time constant of a relay of a trip class.

    Parameters
    ----------
    trip_class : float
        Trip class [s]: 10, 20 or 30, the class's cold trip-time limit at 7.2 times the setting.

    Returns
    -------
    float
        Time constant ``tau`` [s] that trips from cold at 7.2 times the setting in 80 % of the class's limit.
    """
    m_sq = LOCKED_ROTOR_MULTIPLE**2
    return CLASS_SHARE * trip_class / math.log(m_sq / (m_sq - TRIP_LEVEL))


def heating_rate(theta, current, setting, tau):
    """Rate of change of the relay's thermal state, ``tau dtheta/dt = (I / I_set)^2 - theta``.

    Parameters
    ----------
    theta : float
        Thermal state [-]: 0 cold, 1 settled at the setting current.
    current : float
        RMS motor line current [A].
    setting : float
        Setting current of the relay [A].
    tau : float
        Thermal time constant [s] (``time_constant``).

    Returns
    -------
    float
        ``dtheta/dt`` [1/s].
    """
    ratio = current / setting
    return (ratio * ratio - theta) / tau


def trip_current(setting):
    """The least steady current that trips the relay in the end, however long it takes.

    Parameters
    ----------
    setting : float
        Setting current of the relay [A].

    Returns
    -------
    float
        ``sqrt(TRIP_LEVEL)`` times the setting [A]: the current at which the thermal state settles at the trip level.
    """
    return math.sqrt(TRIP_LEVEL) * setting


def trip_time(multiple, trip_class, theta=0.0):
    """Time to trip at a steady current, in closed form.

    Parameters
    ----------
    multiple : float
        Steady current as a multiple of the setting current [-].
    trip_class : float
        Trip class [s]: 10, 20 or 30.
    theta : float, default 0.0
        Thermal state at the start [-]: 0 cold, 1 hot at the setting current.

    Returns
    -------
    float
        Time to trip [s]; 0 if already at the trip level, ``math.inf`` if it never trips.
    """
    m_sq = multiple * multiple
    if theta >= TRIP_LEVEL:
        return 0.0
    if m_sq <= TRIP_LEVEL:
        return math.inf
    return time_constant(trip_class) * math.log((m_sq - theta) / (m_sq - TRIP_LEVEL))
