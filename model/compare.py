"""Measured against simulated: alignment, metrics, and torques computed from measured speeds."""

import math

import numpy as np

from . import coupling
from .characteristic import loss_coefficient
from .errors import ModelInputError
from .messages import message
from .schema import RPM
from .steady import steady_velocity

COMPARED = (
    "motor_speed_rpm",
    "pump_speed_rpm",
    "turbine_speed_rpm",
    "fluid_velocity_m_s",
    "motor_torque_Nm",
    "pump_torque_Nm",
    "turbine_torque_Nm",
    "brake_torque_Nm",
    "oil_temperature_C",
)
"""Channels that metrics and fits consider, when both runs have them."""


def simulated_at(recording, result, channel, offset):
    """A simulated channel at the measured times.

    Parameters
    ----------
    recording : importer.Recording
        The measured run.
    result : Result
        The simulated run.
    channel : str
        A schema column both have.
    offset : float
        Seconds added to the measured time [s].

    Returns
    -------
    numpy.ndarray
        The simulated values at ``recording["time_s"] + offset``, linearly
        interpolated, in the channel's unit; NaN outside the run.
    """
    return np.interp(recording["time_s"] + offset, result["time_s"], result[channel], left=np.nan, right=np.nan)


def metrics(recording, result, offset=0.0, channels=None):
    """RMSE, maximum error and R^2 per channel over the common time span.

    Parameters
    ----------
    recording : importer.Recording
        The measured run.
    result : Result
        The simulated run.
    offset : float, default 0.0
        Seconds added to the measured time [s].
    channels : list of str, optional
        Channels to compare; by default those of ``COMPARED`` the recording has.

    Returns
    -------
    dict
        ``{channel: {"rmse", "max_error", "r2", "samples"}}`` for each channel
        with at least two common samples: the errors in the channel's unit,
        ``r2`` [-] (NaN for a constant measurement) and the sample count.
    """
    channels = [c for c in (channels or COMPARED) if c in recording.columns]
    table = {}
    for channel in channels:
        simulated = simulated_at(recording, result, channel, offset)
        measured = recording[channel]
        keep = np.isfinite(simulated) & np.isfinite(measured)
        if keep.sum() < 2:
            continue
        error = simulated[keep] - measured[keep]
        spread = np.sum((measured[keep] - measured[keep].mean()) ** 2)
        table[channel] = {
            "rmse": float(np.sqrt(np.mean(error**2))),
            "max_error": float(np.max(np.abs(error))),
            "r2": float(1.0 - np.sum(error**2) / spread) if spread > 0 else float("nan"),
            "samples": int(keep.sum()),
        }
    return table


def align(recording, result, channel="turbine_speed_rpm", max_shift=None):
    """The offset to add to the measured time that best lines a channel up with the run.

    Every shift on the run's time grid within ``max_shift`` is tried, and the
    one with the least mean squared difference over the overlap wins, so the
    event onsets (a clutch, a brake) coincide.  A shift must keep at least
    half of the recording inside the run.

    Parameters
    ----------
    recording : importer.Recording
        The measured run.
    result : Result
        The simulated run.
    channel : str, default "turbine_speed_rpm"
        The channel to line up; if the recording lacks it, the first of ``COMPARED`` it has.
    max_shift : float, optional
        Largest shift tried either way [s]; by default half the run.

    Returns
    -------
    float
        The offset [s]; 0 when the recording has no channel to compare.
    """
    if channel not in recording.columns:
        channel = next((c for c in COMPARED if c in recording.columns), None)
        if channel is None:
            return 0.0
    t_sim = result["time_s"]
    dt = float(np.median(np.diff(t_sim)))
    limit = 0.5 * (t_sim[-1] - t_sim[0]) if max_shift is None else max_shift
    shifts = np.arange(-limit, limit + 0.5 * dt, dt)
    measured = recording[channel]
    best, best_error = 0.0, np.inf
    for shift in shifts:
        simulated = simulated_at(recording, result, channel, shift)
        keep = np.isfinite(simulated) & np.isfinite(measured)
        if keep.sum() < 0.5 * measured.size:
            continue
        error = float(np.mean((simulated[keep] - measured[keep]) ** 2))
        if error < best_error:
            best, best_error = round(float(shift), 9), error
    return best


TORQUE_NOISE_NM = 0.5
"""Noise [N m] that the automatic smoothing window lets through to a torque from a speed's derivative."""
MAX_WINDOW_S = 0.1
"""Longest span [s] of an automatic smoothing window: longer ones flatten the transients the bench is about."""
GRID_TOLERANCE = 1e-3
"""How far from a whole number of steps [steps] a quantized signal's changes may be (a CSV's rounding)."""


def resolution(values):
    """The step a quantized signal moves in, such as a pulse tachometer's.

    Parameters
    ----------
    values : array_like
        A sampled signal, in any unit.

    Returns
    -------
    float
        The smallest change between samples when every change is a whole multiple of it (to
        ``GRID_TOLERANCE`` of a step), in the unit of ``values``; 0 for a signal that is not
        quantized or never changes.
    """
    values = np.asarray(values, dtype=float)
    steps = np.abs(np.diff(values))
    steps = steps[steps > 1e-12 * max(1.0, float(np.max(np.abs(values), initial=0.0)))]
    if steps.size == 0:
        return 0.0
    smallest = float(steps.min())
    multiples = steps / smallest
    return smallest if np.all(np.abs(multiples - np.round(multiples)) < GRID_TOLERANCE) else 0.0


def speed_noise(speed):
    """The noise level of a sampled speed: white noise from its second differences, with its quantization.

    The white part is a median absolute deviation of the second differences,
    not a standard deviation, so that the signal's own curvature at its
    transients hardly counts.  A quantized speed (a pulse tachometer, a
    rounding recorder) is flat between steps, so that its second differences
    are mostly 0; its error, uniform within a step ``q``, has a standard
    deviation ``q / sqrt(12)`` (``resolution``).  The two add in quadrature.

    Parameters
    ----------
    speed : array_like
        Speeds sampled at a constant interval, in any unit.

    Returns
    -------
    float
        Standard deviation of the noise, in the unit of ``speed``; 0 for fewer than three samples.
    """
    speed = np.asarray(speed, dtype=float)
    second = np.diff(speed, 2)
    if second.size == 0:
        return 0.0
    white = 1.4826 * np.median(np.abs(second - np.median(second))) / math.sqrt(6.0)
    return float(math.hypot(white, resolution(speed) / math.sqrt(12.0)))


def smoothing_window(noise, dt, inertia, torque_noise=TORQUE_NOISE_NM):
    """The window of a quadratic Savitzky-Golay derivative that keeps an inertia's torque noise low.

    The slope of ``N`` points has a noise of ``noise sqrt(12 / N^3) / dt``; the
    window is the shortest whose noise times ``inertia`` stays under
    ``torque_noise``, spanning at most ``MAX_WINDOW_S``, ``(N - 1) dt``.  Where
    the sampling is coarser, it is the three samples of a central difference.

    Parameters
    ----------
    noise : float
        Noise of the speed [rad/s] (``speed_noise``).
    dt : float
        Sample interval [s].
    inertia : float
        The inertia multiplying the derivative [kg m^2].
    torque_noise : float, default TORQUE_NOISE_NM
        Torque noise allowed [N m].

    Returns
    -------
    int
        Window length [samples], odd and at least 3.
    """
    wanted = (12.0 * (noise * inertia / (dt * torque_noise)) ** 2) ** (1.0 / 3.0) if noise > 0.0 else 0.0
    longest = 1 + int(MAX_WINDOW_S / dt + 1e-9)
    longest = max(3, longest if longest % 2 else longest - 1)
    samples = min(max(3, math.ceil(wanted)), longest)
    return samples if samples % 2 else samples + 1


def _fluid_velocity(time_s, w1, w2, params, r1e_sq, c0):
    """``c2`` [m/s] from the fluid line of Eq. (16) with the measured speeds, by the implicit trapezoidal
    rule: each step solves ``c + k c|c| = rhs`` in closed form, stable for any sample interval.  The loss
    coefficient is ``params.characteristic``'s at each sample."""
    drive = 0.5 * (params.r2**2 - r1e_sq) * (w1 * w1 - w2 * w2) / params.Phi
    damping = np.array([loss_coefficient(a, b, params.fill, params) for a, b in zip(w1, w2, strict=True)])
    damping *= 0.5 / params.Phi
    c2 = np.empty_like(w1)
    c2[0] = c0
    for i in range(len(w1) - 1):
        h = time_s[i + 1] - time_s[i]
        c = c2[i]
        rhs = c + 0.5 * h * (drive[i] - damping[i] * c * abs(c) + drive[i + 1])
        k = 0.5 * h * damping[i + 1]
        c2[i + 1] = math.copysign((math.sqrt(1.0 + 4.0 * k * abs(rhs)) - 1.0) / (2.0 * k), rhs) if k > 0 else rhs
    return c2


def torques_from_speeds(time_s, pump_speed_rpm, turbine_speed_rpm, params, fluid_velocity_m_s=None, window=None):
    """Fluid velocity and the torques at meters 4 and 7 from measured speeds: Eq. (16) read backwards.

    ``c2`` is integrated from the speeds (``_fluid_velocity``, stable for any
    sample interval), the fluid torque follows from Eq. (14), and ``M_P = J1
    dw1/dt + M``, ``M_T = M - (J2 - J_flywheel) dw2/dt`` with the derivatives
    of a quadratic Savitzky-Golay filter, which also smooths the speeds.
    ``dimensionless.torques_from_speeds`` is the paper's own explicit Eq. (18).

    Parameters
    ----------
    time_s : array_like
        Sample times [s], at a constant interval.
    pump_speed_rpm, turbine_speed_rpm : array_like
        Measured pump and turbine speeds [rpm].
    params : BenchParameters
        The bench parameters (fill, geometry, inertias, characteristic).
    fluid_velocity_m_s : float, optional
        ``c2`` at the first sample [m/s]; by default the steady value there.
    window : int, optional
        Savitzky-Golay window [samples], odd; by default ``smoothing_window`` of
        the speeds' own noise.

    Returns
    -------
    dict
        ``fluid_velocity_m_s`` [m/s], ``pump_torque_Nm`` and ``turbine_torque_Nm``
        [N m] as arrays, and the ``window`` used [samples].

    Raises
    ------
    ModelInputError
        For fewer than three samples.
    """
    from scipy.signal import savgol_filter

    time_s = np.asarray(time_s, dtype=float)
    w1 = np.asarray(pump_speed_rpm, dtype=float) / RPM
    w2 = np.asarray(turbine_speed_rpm, dtype=float) / RPM
    dt = float(np.median(np.diff(time_s)))
    turbine_inertia = params.J2 - params.J_flywheel
    if window is None:
        window = max(
            smoothing_window(speed_noise(w1), dt, params.J1), smoothing_window(speed_noise(w2), dt, turbine_inertia)
        )
    window = min(window, len(time_s) - (1 - len(time_s) % 2))
    if window < 3:
        raise ModelInputError(message("api.torques_need_samples", samples=len(time_s)))
    order = min(2, window - 1)
    smooth = [savgol_filter(w, window, order) for w in (w1, w2)]
    rates = [savgol_filter(w, window, order, deriv=1, delta=dt) for w in (w1, w2)]
    r1e_sq = coupling.inner_radius_sq(params.r1, params.r2, params.fill)
    if fluid_velocity_m_s is None:
        fluid_velocity_m_s = steady_velocity(smooth[0][0], smooth[1][0], params)
    c2 = _fluid_velocity(time_s, *smooth, params, r1e_sq, fluid_velocity_m_s)
    area = coupling.circulating_area(params.A2, params.fill)
    fluid = np.array(
        [
            coupling.fluid_torque(c, a, b, params.rho, area, r1e_sq, params.r2)
            for c, a, b in zip(c2, *smooth, strict=True)
        ]
    )
    return {
        "fluid_velocity_m_s": c2,
        "pump_torque_Nm": params.J1 * rates[0] + fluid,
        "turbine_torque_Nm": fluid - turbine_inertia * rates[1],
        "window": window,
    }
