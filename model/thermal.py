"""Lumped thermal model of the coupling and its fusible plug.

The oil and the casing share one temperature, heated by the hydraulic loss
power of Eq. (9) in [1] and cooled to the ambient air by a constant
conductance.  A fusible plug melts at its rated temperature and lets the oil
escape through its bore, modelled as an exponential drain.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""


def oil_temperature_rate(temperature, loss_power, heat_capacity, cooling_conductance, ambient_temperature):
    """dT/dt [K/s] of the oil at ``temperature`` [degC] receiving ``loss_power`` [W],
    with ``heat_capacity`` [J/K], ``cooling_conductance`` [W/K] and
    ``ambient_temperature`` [degC]."""
    return (loss_power - cooling_conductance * (temperature - ambient_temperature)) / heat_capacity


def drain_rate(fill, drain_time):
    """d(fill)/dt [1/s] of oil leaving through a melted plug: ``-fill / drain_time``,
    with ``fill`` [-] and ``drain_time`` [s]."""
    return -fill / drain_time
