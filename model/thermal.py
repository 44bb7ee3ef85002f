"""Lumped thermal model of the coupling and its fusible plug.

The oil and the casing share one temperature, heated by the hydraulic loss
power of Eq. (9) in [1] and cooled to the ambient air by a constant
conductance.  A fusible plug melts at its rated temperature and lets the oil
escape through its bore, modelled as an exponential drain.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""


def oil_temperature_rate(temperature, loss_power, heat_capacity, cooling_conductance, ambient_temperature):
    """Rate of change of the lumped oil and casing temperature.

    Parameters
    ----------
    temperature : float
        Oil and casing temperature [degC].
    loss_power : float
        Hydraulic loss power heating the oil, Eq. (9) [W].
    heat_capacity : float
        Heat capacity of oil and casing [J/K].
    cooling_conductance : float
        Casing-to-air heat transfer [W/K].
    ambient_temperature : float
        Ambient air temperature [degC].

    Returns
    -------
    float
        ``dT/dt`` [K/s].
    """
    return (loss_power - cooling_conductance * (temperature - ambient_temperature)) / heat_capacity


def drain_rate(fill, drain_time):
    """Rate of change of the fill while oil leaves through a melted plug: ``-fill / drain_time``.

    Parameters
    ----------
    fill : float
        Oil fill as a fraction of the working space [-].
    drain_time : float
        Time constant of the drain [s].

    Returns
    -------
    float
        ``d(fill)/dt`` [1/s].
    """
    return -fill / drain_time
