"""Steady operation: the closed-form fluid state, the operating point, the catalogue curve.

With ``dc2/dt = 0`` Eq. (16) of [1] gives ``c2`` in closed form, and the
coupling torque follows from Eq. (14).  The operating point of the bench
matches that torque to the motor curve and to the brake.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import functools
from types import SimpleNamespace

import numpy as np
from scipy.optimize import brentq

from . import coupling, motor
from .characteristic import loss_coefficient
from .drivetrain import friction_torque
from .errors import ScenarioError
from .messages import message
from .parameters import make_parameters
from .schema import RPM


def _plain(params):
    """The parameter values as plain attributes: param's descriptors are slow in tight loops."""
    return SimpleNamespace(**params.as_dict()) if hasattr(params, "as_dict") else params


def steady_velocity(w1, w2, params, fill=None):
    """Steady meridian velocity, with the loss coefficient of ``params.characteristic``.

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (or their plain values).
    fill : float, optional
        Oil fill [-]; by default ``params.fill``.

    Returns
    -------
    float
        Steady ``c2`` [m/s].
    """
    fill = params.fill if fill is None else fill
    r1e_sq = coupling.inner_radius_sq(params.r1, params.r2, fill)
    return coupling.steady_fluid_velocity(w1, w2, r1e_sq, params.r2, loss_coefficient(w1, w2, fill, params))


def steady_torque(w1, w2, params, fill=None):
    """Steady coupling torque: Eq. (14) at the steady ``c2`` of Eq. (16).

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (or their plain values).
    fill : float, optional
        Oil fill [-]; by default ``params.fill``.

    Returns
    -------
    float
        Torque carried from pump to turbine [N m].
    """
    fill = params.fill if fill is None else fill
    r1e_sq = coupling.inner_radius_sq(params.r1, params.r2, fill)
    area = coupling.circulating_area(params.A2, fill)
    return coupling.fluid_torque(steady_velocity(w1, w2, params, fill), w1, w2, params.rho, area, r1e_sq, params.r2)


def capacity_factor(torque, rho, speed, diameter):
    """Capacity factor of a coupling, ``lambda = M / (rho w^2 D^5)``.

    Parameters
    ----------
    torque : float or numpy.ndarray
        Torque carried [N m].
    rho : float
        Oil density [kg/m^3].
    speed : float
        Pump speed [rad/s], not zero.
    diameter : float
        Profile diameter ``D`` [m], ``2 r2`` for this bench.

    Returns
    -------
    float or numpy.ndarray
        Capacity factor [-].
    """
    return torque / (rho * speed * speed * diameter**5)


def characteristic(params=None, pump_speed_rpm=1436.0, fill=None, slips=None):
    """The catalogue curve: steady torque against slip at a fixed pump speed.

    Parameters
    ----------
    params : BenchParameters, optional
        The bench parameters; by default the defaults (``make_parameters()``).
    pump_speed_rpm : float, default 1436.0
        Pump speed [rpm]; the rated speed by default.
    fill : float, optional
        Oil fill [-]; by default ``params.fill``.
    slips : array_like, optional
        Slips ``1 - w2/w1`` [-] to evaluate; by default 0 to 1 in 201 points.

    Returns
    -------
    dict of numpy.ndarray
        ``slip`` [-], ``turbine_speed_rpm`` [rpm], ``torque_Nm`` [N m] and
        ``capacity_factor`` [-] (``capacity_factor`` with ``D = 2 r2``; NaN at a
        pump at rest).

    Examples
    --------
    >>> curve = characteristic(pump_speed_rpm=1436, fill=0.8)
    >>> stall_torque = curve["torque_Nm"][-1]
    """
    params = _plain(make_parameters() if params is None else params)
    slips = np.linspace(0.0, 1.0, 201) if slips is None else np.asarray(slips, dtype=float)
    w1 = pump_speed_rpm / RPM
    torque = np.array([steady_torque(w1, w1 * (1.0 - s), params, fill) for s in slips])
    return {
        "slip": slips,
        "turbine_speed_rpm": pump_speed_rpm * (1.0 - slips),
        "torque_Nm": torque,
        "capacity_factor": capacity_factor(torque, params.rho, w1, 2.0 * params.r2)
        if w1
        else np.full_like(torque, np.nan),
    }


def _motor_curve(params):
    if params.motor_model == "constant":
        return lambda speed: motor.constant_torque(
            speed, params.motor_torque, params.motor_frequency, params.motor_pole_pairs
        )
    return lambda speed: motor.induction_torque(
        speed,
        params.motor_voltage,
        params.motor_frequency,
        params.motor_pole_pairs,
        params.Rs,
        params.Rr,
        params.Ls,
        params.Lr,
        params.Lm,
    )


def _highest_root(function, high, points):
    """The highest root of ``function`` in (0, high], scanning down from ``high``."""
    grid = np.linspace(high, 0.0, points)
    values = [function(w) for w in grid]
    for upper, lower, f_upper, f_lower in zip(grid, grid[1:], values, values[1:], strict=False):
        if f_upper == 0.0:
            return upper
        if f_upper * f_lower < 0.0:
            return brentq(function, lower, upper, xtol=1e-13, rtol=1e-14)
    return None


ROOT_POINTS = 400
"""Points of the scan down from synchronism for the motor curve's highest crossing of a load."""


def motor_speed_at(params, torque, near=None):
    """The highest speed below synchronism at which the motor gives ``torque`` and turns its own bearings.

    Parameters
    ----------
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (the motor's).
    torque : float or callable
        The torque [N m] on the motor's shaft, or a function of the speed [rad/s] giving it.
    near : float, optional
        A speed [rad/s] the root is known to lie within one scan step of (the last round's, when only the
        bearings' small torque has changed): searched there first, instead of scanning.

    Returns
    -------
    float or None
        The speed [rad/s]; None where the motor never gives ``torque`` below synchronism.
    """
    w_top = motor.synchronous_speed(params.motor_frequency, params.motor_pole_pairs)
    load = torque if callable(torque) else (lambda w: torque)
    drive = _motor_curve(params)

    def surplus(w):
        return drive(w) - _motor_friction(params, w) - load(w)

    if near is not None:
        spacing = w_top / (ROOT_POINTS - 1)
        low, high = max(0.0, near - spacing), min(w_top, near + spacing)
        if surplus(low) * surplus(high) < 0.0:
            return brentq(surplus, low, high, xtol=1e-13, rtol=1e-14)
    return _highest_root(surplus, w_top, ROOT_POINTS)


def _motor_friction(params, w):
    return friction_torque(w, params.motor_friction, params.motor_viscous)


def _pump_friction(params, w):
    return friction_torque(w, params.pump_friction, params.pump_viscous)


def _turbine_friction(params, w):
    return friction_torque(w, params.turbine_friction, params.turbine_viscous)


def line_point(params, load):
    """The steady point of a rigid line (``coupling="rigid"``): the motor turns pump and turbine as one against
    ``load`` [N m] and every body's bearings.

    Returns
    -------
    dict of float or None
        As ``operating_point`` gives, the fluid at rest; None where the motor cannot carry the load.
    """
    w = motor_speed_at(params, lambda w: load + _pump_friction(params, w) + _turbine_friction(params, w))
    if w is None:
        return None
    return {
        "motor_speed": w,
        "turbine_speed": w,
        "torque": load + _turbine_friction(params, w),
        "fluid_velocity": 0.0,
        "pump_torque": load + _pump_friction(params, w) + _turbine_friction(params, w),
        "turbine_torque": load,
    }


def operating_point(params, brake="released"):
    """The steady operating point with the motor on and the clutch engaged.

    The motor curve meets the coupling's steady torque and the bearings' friction.  Where the brake can
    hold the coupling's stall torque the turbine stays at rest; otherwise it turns, and the coupling carries
    the brake's torque and the turbine's friction.

    Parameters
    ----------
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (or their plain values).
    brake : {"released", "locked"}, default "released"
        The brake's state: released, it is the friction load ``brake_torque``
        [N m]; locked, it holds up to ``brake_lock_torque`` [N m].

    Returns
    -------
    dict of float
        ``motor_speed`` [rad/s] (the pump turns with it), ``turbine_speed`` [rad/s], ``fluid_velocity``
        [m/s], ``torque`` [N m] (the coupling's), and the torques that meters 4 and 7 read, ``pump_torque``
        and ``turbine_torque`` [N m].

    Raises
    ------
    ScenarioError
        When the motor cannot carry the load below its synchronous speed.
    """
    values = params.as_dict() if hasattr(params, "as_dict") else vars(params)
    # The search costs milliseconds and a class starts the same scenarios again and again.
    return dict(_operating_point(tuple(values.items()), brake))


FRICTION_ITERATIONS = 50
"""Most rounds of the turbine's friction about the running point; it converges in a few, its torque being a
few thousandths of the coupling's."""


@functools.lru_cache(maxsize=1024)
def _operating_point(items, brake):
    params = SimpleNamespace(**dict(items))
    capacity = params.brake_lock_torque if brake == "locked" else params.brake_torque
    w_stall = motor_speed_at(params, lambda w: steady_torque(w, 0.0, params) + _pump_friction(params, w))
    if w_stall is not None and steady_torque(w_stall, 0.0, params) <= capacity:
        torque = steady_torque(w_stall, 0.0, params)
        return {
            "motor_speed": w_stall,
            "turbine_speed": 0.0,
            "torque": torque,
            "fluid_velocity": steady_velocity(w_stall, 0.0, params),
            "pump_torque": torque + _pump_friction(params, w_stall),
            "turbine_torque": torque,
        }
    w1 = w2 = None
    for _ in range(FRICTION_ITERATIONS):
        load = capacity + (0.0 if w2 is None else _turbine_friction(params, w2))
        w1 = motor_speed_at(params, lambda w, load=load: load + _pump_friction(params, w), near=w1)
        if w1 is None:
            name = "brake_lock_torque" if brake == "locked" else "brake_torque"
            drive = _motor_curve(params)
            w_top = motor.synchronous_speed(params.motor_frequency, params.motor_pole_pairs)
            most = max(drive(w) for w in np.linspace(0.0, w_top, 100))
            raise ScenarioError(message("run.no_steady_point", most_Nm=most, name=name, load_Nm=capacity))
        previous = w2
        w2 = brentq(
            lambda w, w1=w1: steady_torque(w1, w, params) - capacity - _turbine_friction(params, w),
            0.0,
            w1,
            xtol=1e-13,
            rtol=1e-14,
        )
        if previous is not None and abs(w2 - previous) <= 1e-12 * max(1.0, w2):
            break
    torque = capacity + _turbine_friction(params, w2)
    return {
        "motor_speed": w1,
        "turbine_speed": w2,
        "torque": torque,
        "fluid_velocity": steady_velocity(w1, w2, params),
        "pump_torque": torque + _pump_friction(params, w1),
        "turbine_torque": capacity,
    }
