"""Measured against simulated: alignment, metrics, and torques computed from measured speeds."""

import math

import numpy as np

from . import coupling, dimensionless

COMPARED = ("motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm", "fluid_velocity_m_s", "motor_torque_Nm",
            "pump_torque_Nm", "turbine_torque_Nm", "brake_torque_Nm", "oil_temperature_C")
"""Channels that metrics and fits consider, when both runs have them."""
RPM = 30.0 / math.pi


def _simulated_at(recording, result, channel, offset):
    """Simulated ``channel`` at the measured times shifted by ``offset`` [s], NaN outside the run."""
    return np.interp(recording["time_s"] + offset, result["time_s"], result[channel], left=np.nan, right=np.nan)


def metrics(recording, result, offset=0.0, channels=None):
    """RMSE, maximum error and R^2 per channel over the common time span.

    ``offset`` [s] is added to the measured time.  Returns ``{channel:
    {"rmse", "max_error", "r2", "samples"}}`` for each channel present in both.
    """
    channels = [c for c in (channels or COMPARED) if c in recording.columns]
    table = {}
    for channel in channels:
        simulated = _simulated_at(recording, result, channel, offset)
        measured = recording[channel]
        keep = np.isfinite(simulated) & np.isfinite(measured)
        if keep.sum() < 2:
            continue
        error = simulated[keep] - measured[keep]
        spread = np.sum((measured[keep] - measured[keep].mean()) ** 2)
        table[channel] = {"rmse": float(np.sqrt(np.mean(error ** 2))), "max_error": float(np.max(np.abs(error))),
                          "r2": float(1.0 - np.sum(error ** 2) / spread) if spread > 0 else float("nan"),
                          "samples": int(keep.sum())}
    return table


def align(recording, result, channel="turbine_speed_rpm", max_shift=None):
    """The offset [s] to add to the measured time that best lines ``channel`` up with the run.

    Every shift on the run's time grid within ``max_shift`` [s] (default half
    the run) is tried, and the one with the least mean squared difference over
    the overlap wins, so the event onsets (a clutch, a brake) coincide.  A
    shift must keep at least half of the recording inside the run.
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
        simulated = _simulated_at(recording, result, channel, shift)
        keep = np.isfinite(simulated) & np.isfinite(measured)
        if keep.sum() < 0.5 * measured.size:
            continue
        error = float(np.mean((simulated[keep] - measured[keep]) ** 2))
        if error < best_error:
            best, best_error = round(float(shift), 9), error
    return best


def torques_from_speeds(time_s, pump_speed_rpm, turbine_speed_rpm, params, fluid_velocity_m_s=None):
    """Fluid velocity and the torques at meters 4 and 7 from measured speeds, by Eq. (18).

    Eq. (18) read backwards: ``c2`` is integrated from the speeds by its
    first line, then ``M_P = J1 dw1/dt + M`` and ``M_T = M - (J2 - J_flywheel)
    dw2/dt``.  ``fluid_velocity_m_s`` [m/s] starts ``c2``; by default the
    steady value at the first sample.  Returns ``{"fluid_velocity_m_s",
    "pump_torque_Nm", "turbine_torque_Nm"}`` arrays [m/s, N m].
    """
    w1 = np.asarray(pump_speed_rpm, dtype=float) / RPM
    w2 = np.asarray(turbine_speed_rpm, dtype=float) / RPM
    w0 = max(float(np.max(np.abs(w1))), 1.0)
    g = dimensionless.groups(params, w0, turbine_inertia=params.J2 - params.J_flywheel)
    if fluid_velocity_m_s is None:
        r1e_sq = coupling.inner_radius_sq(params.r1, params.r2, params.fill)
        fluid_velocity_m_s = coupling.steady_fluid_velocity(w1[0], w2[0], r1e_sq, params.r2, params.L)
    x, t1, t2 = dimensionless.torques_from_speeds(w0 * np.asarray(time_s, dtype=float), w1 / w0, w2 / w0, g,
                                                  x0=fluid_velocity_m_s / g.velocity_scale)
    return {"fluid_velocity_m_s": x * g.velocity_scale, "pump_torque_Nm": t1 * g.torque_scale,
            "turbine_torque_Nm": t2 * g.torque_scale}
