"""Figures that sum up a run, for comparing the runs of a family (a sweep, pinned runs).

Each figure is a function ``f(columns, events=())`` of a run's schema columns
(a ``Result`` or a dict of NumPy arrays keyed as ``schema.COLUMNS``) and its
logged events (``Result.events``; only the time to stop reads them).
``SUMMARIES`` lists them with their labels and units; ``summarize`` computes
them all for a Result.
"""

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .messages import Message, message

STEADY_SHARE = 0.1
"""The share of a run, at its end, over which the steady slip is averaged."""
STOPPED_RPM = 1.0
"""The turbine counts as stopped below this speed [rpm]."""


def peak_turbine_torque(columns, events=()):
    """The turbine torque M_T of largest magnitude, with its sign.

    Parameters
    ----------
    columns : Result or dict of array_like
        The run's schema columns (``turbine_torque_Nm``).
    events : sequence of dict, default ()
        The run's events (``Result.events``); unused, for the common signature of ``SUMMARIES``.

    Returns
    -------
    float
        The signed M_T at the largest ``|M_T|`` [N m].
    """
    torque = np.asarray(columns["turbine_torque_Nm"], dtype=float)
    return float(torque[np.nanargmax(np.abs(torque))])


def steady_slip(columns, events=()):
    """The slip in steady running [-]: its time-weighted mean over the last ``STEADY_SHARE`` of the run.

    A mean, not the last sample: a run may end while the speeds still swing (the oil's inertance, a motor
    settling after a step), and one sample would catch the swing at whatever phase the run stopped; over a
    run that has settled the mean is the end value.  Samples where the slip is undefined (the pump at rest,
    NaN) are left out.

    Parameters
    ----------
    columns : Result or dict of array_like
        The run's schema columns (``time_s``, ``slip``).
    events : sequence of dict, default ()
        The run's events (``Result.events``); unused, for the common signature of ``SUMMARIES``.

    Returns
    -------
    float
        The mean slip [-]; NaN if no sample of the window has a slip.
    """
    time = np.asarray(columns["time_s"], dtype=float)
    slip = np.asarray(columns["slip"], dtype=float)
    start = time[-1] - STEADY_SHARE * (time[-1] - time[0])
    keep = (time >= start - 1e-9) & np.isfinite(slip)
    time, slip = time[keep], slip[keep]
    if len(slip) == 0:
        return float("nan")
    if time[-1] <= time[0]:
        return float(slip[-1])
    return float(np.trapezoid(slip, time) / (time[-1] - time[0]))


def braking_time(events):
    """When the brake first locks in the run (a scenario's or a user's ``brake_lock``).

    Parameters
    ----------
    events : sequence of dict
        The run's events (``Result.events``).

    Returns
    -------
    float or None
        The time of the first ``brake_lock`` [s], None if the brake never locks.
    """
    return next((event["time_s"] for event in events if event["action"] == "brake_lock"), None)


def time_to_stop(columns, events=()):
    """Time from the brake's locking to the turbine's stop.

    The stop is the first time after the lock at which |turbine speed| falls below ``STOPPED_RPM``, found by
    linear interpolation between the samples either side, so that it does not step with the sample interval.

    Parameters
    ----------
    columns : Result or dict of array_like
        The run's schema columns (``time_s``, ``turbine_speed_rpm``).
    events : sequence of dict, default ()
        The run's events (``Result.events``).

    Returns
    -------
    float
        Time from the lock to the stop [s]; NaN if the brake never locks or the turbine never stops.
    """
    lock = braking_time(events)
    if lock is None:
        return float("nan")
    time = np.asarray(columns["time_s"], dtype=float)
    speed = np.abs(np.asarray(columns["turbine_speed_rpm"], dtype=float))
    after = np.flatnonzero((time >= lock - 1e-9) & (speed < STOPPED_RPM))
    if len(after) == 0:
        return float("nan")
    index = after[0]
    if index == 0 or time[index - 1] < lock - 1e-9:
        return float(time[index] - lock)
    fraction = (speed[index - 1] - STOPPED_RPM) / (speed[index - 1] - speed[index])
    return float(time[index - 1] + fraction * (time[index] - time[index - 1]) - lock)


def peak_oil_temperature(columns, events=()):
    """The highest oil temperature of the run.

    Parameters
    ----------
    columns : Result or dict of array_like
        The run's schema columns (``oil_temperature_C``).
    events : sequence of dict, default ()
        The run's events (``Result.events``); unused, for the common signature of ``SUMMARIES``.

    Returns
    -------
    float
        The peak oil temperature [degC].
    """
    return float(np.nanmax(np.asarray(columns["oil_temperature_C"], dtype=float)))


class Summary(NamedTuple):
    """One figure of a run: its key, its label (a Message, ``summary.KEY``), its unit and its function."""

    key: str
    label: Message
    unit: str
    function: Callable


SUMMARIES = (
    Summary("peak_turbine_torque", message("summary.peak_turbine_torque"), "N·m", peak_turbine_torque),
    Summary("steady_slip", message("summary.steady_slip"), "-", steady_slip),
    Summary("time_to_stop", message("summary.time_to_stop"), "s", time_to_stop),
    Summary("peak_oil_temperature", message("summary.peak_oil_temperature"), "°C", peak_oil_temperature),
)
BY_SUMMARY = {summary.key: summary for summary in SUMMARIES}


def summarize(result):
    """Every figure of ``SUMMARIES`` for a run.

    Parameters
    ----------
    result : Result
        The run.

    Returns
    -------
    dict of float
        ``{key: value}``, each in its summary's unit.
    """
    return {summary.key: summary.function(result, result.events) for summary in SUMMARIES}
