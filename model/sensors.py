"""A bench recorder's sensors applied to a simulated run: pulse tachometers, torque meters, a thermometer.

A simulated run is noise-free, unquantized and of infinite bandwidth; a bench
recording is none of these.  ``record`` samples a run as a recorder with
``Recorder`` sensors would, and returns an ``importer.Recording`` in the
project's schema, the type an uploaded measurement has, so that ``compare``
and ``fit`` meet the data they meet on a bench.

Tachometer
    An incremental encoder of ``pulses_per_revolution`` counted over each
    sample interval ``T``: the speed written at ``t_k`` is the pulses counted
    in ``(t_{k-1}, t_k]`` times ``2 pi / (N T)``.  It is the mean speed over
    the interval (a lag of ``T / 2``) and moves in steps of ``60 / (N T)``
    rpm, the resolution.  The encoder's angle at ``t = 0`` is random (seeded).
Torque meter
    A first-order low-pass of ``torque_bandwidth`` [Hz] (its -3 dB corner),
    integrated exactly for a piecewise-linear input, plus white Gaussian noise
    of ``torque_noise`` [N m] rms on each sample.
Thermometer
    The oil temperature rounded to ``temperature_resolution`` [degC].

Only what a bench measures is recorded: the three speeds, the torques at
meters 4 and 7 and the oil temperature.  The fluid velocity, the motor and
brake torques and the energies have no sensor.
"""

import dataclasses
import math

import numpy as np

from .errors import ModelInputError
from .importer import Recording
from .messages import message

SPEEDS = ("motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm")
TORQUES = ("pump_torque_Nm", "turbine_torque_Nm")
OVERSAMPLING = 10
"""Rows of the simulated run per recorder sample, so that the angle and the meters' filters are resolved."""


@dataclasses.dataclass(frozen=True)
class Recorder:
    """A recorder's sample rate and sensors (module docstring).

    Attributes
    ----------
    sample_interval : float
        Time between samples [s].
    pulses_per_revolution : int
        Tachometer pulses per revolution [-]; 0 for an ideal tachometer that writes the speed itself.
    torque_bandwidth : float
        Torque meters' -3 dB corner [Hz]; ``math.inf`` for none.
    torque_noise : float
        Torque meters' white noise [N m], rms.
    temperature_resolution : float
        Thermometer's step [degC]; 0 for none.
    seed : int
        Seed of the noise and of the encoders' starting angles.
    """

    sample_interval: float
    pulses_per_revolution: int
    torque_bandwidth: float
    torque_noise: float
    temperature_resolution: float
    seed: int = 0

    @property
    def speed_resolution(self):
        """The tachometers' step [rpm], ``60 / (N T)``; 0 for an ideal tachometer."""
        if self.pulses_per_revolution == 0:
            return 0.0
        return 60.0 / (self.pulses_per_revolution * self.sample_interval)


PRESETS = {
    "ideal": Recorder(0.005, 0, math.inf, 0.0, 0.0),
    "bench": Recorder(0.005, 1200, 200.0, 0.3, 0.1),
    "logger": Recorder(0.05, 60, 20.0, 0.5, 0.5),
}
"""Named recorders.  ``bench``: a 1200-line encoder at 5 ms (10 rpm steps) and
200 Hz torque flanges, as on a laboratory bench; ``logger``: a 60-tooth gear
sensor at 50 ms (20 rpm) and 20 Hz meters, as on a plant data logger;
``ideal``: the run itself, sampled at 5 ms."""


def as_recorder(recorder, seed=None):
    """A recorder given by its preset name or itself, with ``seed`` if given.

    Parameters
    ----------
    recorder : str or Recorder
        One of ``PRESETS`` or a Recorder.
    seed : int, optional
        Seed of the noise and the encoders' starting angles; by default the recorder's.

    Returns
    -------
    Recorder

    Raises
    ------
    ModelInputError
        For a name that is not a preset, naming the presets.
    """
    if not isinstance(recorder, Recorder):
        if recorder not in PRESETS:
            raise ModelInputError(message("api.unknown_recorder", name=recorder, choices=", ".join(PRESETS)))
        recorder = PRESETS[recorder]
    return recorder if seed is None else dataclasses.replace(recorder, seed=int(seed))


def pulse_speeds(time_s, speed_rpm, sample_times, pulses, start_angle=None):
    """Speeds a pulse-counting tachometer writes (module docstring).

    Parameters
    ----------
    time_s, speed_rpm : numpy.ndarray
        The run's times [s] and speeds [rpm], finely sampled.
    sample_times : numpy.ndarray
        The recorder's sample times [s], evenly spaced.
    pulses : int
        Pulses per revolution [-].
    start_angle : float, optional
        The encoder's angle at the run's start, in pulses [-], in [0, 1); without it, the
        speeds are the interval means that the counts step about.

    Returns
    -------
    numpy.ndarray
        Speeds [rpm], in steps of ``60 / (pulses T)`` with a ``start_angle``; the first sample is the
        run's own speed.
    """
    turns = np.concatenate(([0.0], np.cumsum(0.5 * (speed_rpm[1:] + speed_rpm[:-1]) * np.diff(time_s)))) / 60.0
    counts = np.interp(sample_times, time_s, turns) * pulses
    step = 60.0 / (pulses * (sample_times[1] - sample_times[0]))
    speeds = np.empty_like(sample_times)
    speeds[0] = speed_rpm[0]
    if start_angle is None:
        speeds[1:] = np.diff(counts) * step
        return speeds
    speeds[1:] = np.diff(np.floor(counts + start_angle)) * step
    speeds[0] = np.round(speeds[0] / step) * step
    return speeds


def meter_torque(time_s, torque_Nm, bandwidth_Hz):
    """A first-order torque meter's reading of a piecewise-linear torque, exactly.

    Parameters
    ----------
    time_s, torque_Nm : numpy.ndarray
        The run's times [s] and the shaft's torque [N m]; the meter starts settled.
    bandwidth_Hz : float
        The -3 dB corner [Hz]; ``math.inf`` passes the torque through.

    Returns
    -------
    numpy.ndarray
        The meter's reading [N m] at ``time_s``.
    """
    if math.isinf(bandwidth_Hz):
        return np.array(torque_Nm, dtype=float)
    rate = 2.0 * math.pi * bandwidth_Hz
    reading = np.empty_like(torque_Nm, dtype=float)
    reading[0] = torque_Nm[0]
    for i in range(len(time_s) - 1):
        h = time_s[i + 1] - time_s[i]
        decay = math.exp(-rate * h)
        slope = (torque_Nm[i + 1] - torque_Nm[i]) / h
        # y' = rate (u - y) with u linear over the step, solved in closed form.
        reading[i + 1] = torque_Nm[i + 1] - slope / rate + (reading[i] - torque_Nm[i] + slope / rate) * decay
    return reading


def record(result, sensors, name=""):
    """What a recorder with ``sensors`` writes of a simulated run.

    Parameters
    ----------
    result : Result
        The run, with rows at most ``sensors.sample_interval / OVERSAMPLING`` apart for an exact angle.
    sensors : Recorder
        The recorder.
    name : str, default ""
        The recording's name; by default its ``origin``, which says it was simulated.

    Returns
    -------
    importer.Recording
        ``time_s`` [s], the speeds [rpm], the torques at meters 4 and 7 [N m]
        and the oil temperature [degC] at the recorder's samples.
    """
    columns = _readings(result, sensors, np.random.default_rng(sensors.seed))
    origin = message("recording.simulated", scenario=result.scenario, recorder=_preset_name(sensors), seed=sensors.seed)
    return Recording(columns, {channel: channel for channel in columns}, [], name=name or str(origin), origin=origin)


def expected(result, sensors):
    """The readings of ``record`` without their noise and steps: what a fit sets a recording against.

    The tachometers give the mean speed over each sample interval, the meters
    their lagging reading, so that a fit is not biased by the recorder's lags.

    Parameters
    ----------
    result : Result
        The run, as for ``record``.
    sensors : Recorder
        The recorder.

    Returns
    -------
    importer.Recording
        The channels of ``record``.
    """
    columns = _readings(result, sensors, None)
    return Recording(columns, {channel: channel for channel in columns}, [], name=result.scenario)


def _readings(result, sensors, rng):
    """The recorder's channels of ``result``, with noise and steps drawn from ``rng`` (None: without)."""
    time_s = result["time_s"]
    samples = np.arange(0.0, time_s[-1] + 1e-9, sensors.sample_interval)
    columns = {"time_s": samples}
    for channel in SPEEDS:
        start = None if rng is None else rng.random()
        if sensors.pulses_per_revolution:
            columns[channel] = pulse_speeds(time_s, result[channel], samples, sensors.pulses_per_revolution, start)
        else:
            columns[channel] = np.interp(samples, time_s, result[channel])
    for channel in TORQUES:
        reading = np.interp(samples, time_s, meter_torque(time_s, result[channel], sensors.torque_bandwidth))
        noise = 0.0 if rng is None else rng.normal(0.0, sensors.torque_noise, samples.size)
        columns[channel] = reading + noise
    temperature = np.interp(samples, time_s, result["oil_temperature_C"])
    if sensors.temperature_resolution and rng is not None:
        temperature = np.round(temperature / sensors.temperature_resolution) * sensors.temperature_resolution
    columns["oil_temperature_C"] = temperature
    return columns


def _preset_name(sensors):
    """The preset ``sensors`` are, with their seed aside, or a description of them."""
    unseeded = dataclasses.replace(sensors, seed=0)
    return next((name for name, preset in PRESETS.items() if preset == unseeded), "custom")
