"""Drive motor of the bench (item 2 of Fig. 4 in [1]).

The induction motor is its steady-state per-phase equivalent circuit [2]:
stator resistance and leakage, magnetising branch, rotor leakage and
``Rr / s``.  Electrical transients are far faster than the mechanical ones
studied in [1], so the torque follows the slip instantly.

The default data set is the public 4 kW, 4-pole, 400 V, 50 Hz machine
(Rs = 1.405 Ohm, Rr = 1.395 Ohm, Ls = Lr = 0.178039 H, Lm = 0.1722 H); it
gives 26.6 N m at 1436 rpm, the motor of Table 1 in [1].

References
----------
[1] T. Khatir, M. Bouchetara, D. Boutchicha, "Dynamics study of the
    operating behavior of hydrodynamic coupling by experimental and
    numerical simulation", Mechanika 20(4), 2014.
[2] A. E. Fitzgerald, C. Kingsley, S. D. Umans, "Electric Machinery",
    6th ed., McGraw-Hill, 2003, section 6.5 (equivalent circuit, Eq. 6.33).
"""

import math

OVERSPEED_BAND = 0.02
"""Share of the synchronous speed over which a constant-torque drive's torque falls to zero at it [-]."""


def synchronous_speed(frequency, pole_pairs):
    """Synchronous mechanical speed of an induction motor.

    Parameters
    ----------
    frequency : float
        Supply frequency [Hz].
    pole_pairs : float
        Number of pole pairs [-].

    Returns
    -------
    float
        Synchronous speed [rad/s]: 157.08 rad/s (1500 rpm) for 2 pole pairs at 50 Hz.
    """
    return 2.0 * math.pi * frequency / pole_pairs


def induction_circuit(speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm):
    """Air-gap torque and RMS stator line current of a star-connected induction motor, from its
    per-phase steady-state equivalent circuit.

    Parameters
    ----------
    speed : float
        Rotor speed [rad/s]; above synchronous speed the torque is negative (generating).
    voltage : float
        Line-to-line RMS supply voltage [V].
    frequency : float
        Supply frequency [Hz].
    pole_pairs : float
        Number of pole pairs [-].
    Rs, Rr : float
        Stator and rotor (referred to the stator) resistances per phase [Ohm].
    Ls, Lr, Lm : float
        Stator and rotor self-inductances and magnetising inductance per phase [H].

    Returns
    -------
    torque : float
        Air-gap torque [N m].
    current : float
        RMS stator line current [A].

    Notes
    -----
    ``T = 3 |I_r|^2 (Rr / s) / w_sync`` (Eq. 6.33 in [2]).  Multiplying the
    rotor branch by the slip ``s`` gives the closed forms

        T = 3 V^2 Xm^2 s Rr / (|D|^2 w_sync),     |I| = V |Rr + j s (Xm + Xlr)| / |D|,
        D = Zs (s Zm + Rr + j s Xlr) + Zm (Rr + j s Xlr),

    with ``Zs = Rs + j Xls``, ``Zm = j Xm`` and ``V`` the phase voltage: the
    current is the phase voltage over ``Zs + Zm || (Rr / s + j Xlr)``.  Both
    stay finite at s = 0, where the current is the magnetising current.
    """
    w_e = 2.0 * math.pi * frequency
    w_sync = w_e / pole_pairs
    s = (w_sync - speed) / w_sync
    x_m = w_e * Lm
    x_ls = w_e * (Ls - Lm)
    x_lr = w_e * (Lr - Lm)
    phase_voltage_sq = voltage * voltage / 3.0
    c = Rr
    d = s * (x_m + x_lr)
    d_re = Rs * c - x_ls * d - x_m * s * x_lr
    d_im = Rs * d + x_ls * c + x_m * Rr
    d_sq = d_re * d_re + d_im * d_im
    torque = 3.0 * phase_voltage_sq * x_m * x_m * s * Rr / (d_sq * w_sync)
    return torque, math.sqrt(phase_voltage_sq * (c * c + d * d) / d_sq)


def induction_torque(speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm):
    """Air-gap torque of the induction motor.

    Parameters
    ----------
    speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm : float
        As for ``induction_circuit`` [rad/s, V, Hz, -, Ohm, Ohm, H, H, H].

    Returns
    -------
    float
        Air-gap torque [N m].
    """
    return induction_circuit(speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm)[0]


def stator_current(speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm):
    """RMS stator line current of the induction motor.

    Parameters
    ----------
    speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm : float
        As for ``induction_circuit`` [rad/s, V, Hz, -, Ohm, Ohm, H, H, H].

    Returns
    -------
    float
        Stator line current [A].
    """
    return induction_circuit(speed, voltage, frequency, pole_pairs, Rs, Rr, Ls, Lr, Lm)[1]


def constant_torque(speed, torque, frequency, pole_pairs):
    """Torque of the ``constant`` motor model, the paper's ``M_p = torque``.

    Like a torque-controlled drive it does not run away when it has nothing to
    drive: within ``OVERSPEED_BAND`` of the synchronous speed the torque falls
    linearly to zero, and beyond it the drive gives none (in either direction
    of rotation).

    Parameters
    ----------
    speed : float
        Motor speed [rad/s].
    torque : float
        The set motor torque ``motor_torque`` [N m]; its sign is the drive's direction.
    frequency : float
        Supply frequency that sets the synchronous speed [Hz].
    pole_pairs : float
        Number of pole pairs [-].

    Returns
    -------
    float
        Motor torque [N m].
    """
    limit = 2.0 * math.pi * frequency / pole_pairs  # synchronous_speed, inline: numba compiles this alone
    ahead = speed if torque >= 0.0 else -speed
    edge = (1.0 - OVERSPEED_BAND) * limit
    if ahead <= edge:
        return torque
    if ahead >= limit:
        return 0.0
    return torque * (limit - ahead) / (limit - edge)
