"""Calibrate bench parameters to a measured recording by bounded least squares."""

import dataclasses
import math
from collections.abc import Iterable, Mapping
from numbers import Real

import numpy as np
from scipy.optimize import least_squares

from . import sensors
from .compare import COMPARED, metrics, simulated_at
from .errors import ModelInputError
from .messages import message
from .parameters import describe, make_parameters
from .scenario import load_scenario
from .simulator import simulate

FITTABLE = (
    "L",
    "Phi",
    "A2",
    "J1",
    "J2",
    "J_flywheel",
    "J_motor",
    "fill",
    "rho",
    "r1",
    "r2",
    "brake_torque",
    "brake_lock_torque",
    "clutch_capacity",
    "motor_torque",
)
AT_BOUND = {"lower": "fit.at_lower_bound", "upper": "fit.at_upper_bound"}
"""A bound a fitted value ended on -> the id of the line that says so."""
SAMPLE_INTERVAL = 0.005
"""Row spacing of the simulations a fit compares [s]."""


class FitCancelledError(ModelInputError):
    """The fit was cancelled before it converged."""


@dataclasses.dataclass
class FitResult:
    """Fitted values with standard errors, and the metrics before and after.

    Attributes
    ----------
    values : dict of float
        ``{name: fitted value}``, each in its parameter's unit.
    stderr : dict of float
        ``{name: standard error}`` from the Jacobian, in the parameter's unit.
    initial : dict of float
        ``{name: starting value}``.
    before, after : dict
        ``compare.metrics`` of the run at the starting and at the fitted values.
    evaluations : int
        Simulations run.
    message : str
        ``scipy.optimize.least_squares``'s reason for stopping.
    """

    values: dict
    stderr: dict
    initial: dict
    before: dict
    after: dict
    evaluations: int
    message: str
    correlation: dict = dataclasses.field(default_factory=dict)
    """``{(a, b): r}``: the correlation of the fitted values of ``a`` and ``b``, from the covariance."""
    at_bound: dict = dataclasses.field(default_factory=dict)
    """``{name: "lower" | "upper"}`` for each parameter that ended on a bound of its valid range."""
    offset: float | None = None
    """The recorder's time offset [s], when it was fitted with the parameters."""

    def lines(self):
        """The fitted values as text.

        Returns
        -------
        list of Message
            ``NAME = VALUE ± STDERR UNIT``, one per fitted parameter, a bound it stuck at named.
        """
        lines = []
        for name, value in self.values.items():
            unit = describe(name)["unit"]
            line = (
                message("fit.value", name=name, value=value, stderr=self.stderr[name])
                if unit == "-"
                else message("fit.value_unit", name=name, value=value, stderr=self.stderr[name], unit=unit)
            )
            if name in self.at_bound:
                line = message(AT_BOUND[self.at_bound[name]], line=line)
            lines.append(line)
        return lines

    def correlation_lines(self):
        """The correlation matrix as text.

        Returns
        -------
        list of str
            A header of the names, then one row per parameter.
        """
        names = list(self.values)
        width = max(len(name) for name in names)
        rows = [" " * width + "".join(f"{name:>9}" for name in names)]
        rows += [f"{a:<{width}}" + "".join(f"{self.correlation[a, b]:9.3f}" for b in names) for a in names]
        return rows


def round_to_uncertainty(value, stderr, digits=2):
    """``value`` rounded where its standard error's ``digits``-th significant digit falls.

    A fitted value's digits below its uncertainty say nothing: 0.3718603961547954 ± 0.0123 is 0.372.

    Parameters
    ----------
    value : float
        The fitted value [its parameter's unit].
    stderr : float
        Its standard error [the same unit]; where it is zero or not finite, ``value`` is returned as it is.
    digits : int, default 2
        The significant digits of ``stderr`` kept.

    Returns
    -------
    float
        The rounded value [the same unit].
    """
    if not np.isfinite(stderr) or stderr <= 0.0 or not np.isfinite(value):
        return float(value)
    decimals = digits - 1 - int(np.floor(np.log10(stderr)))
    return float(round(value, decimals))


def _check_names(names):
    if not names:
        raise ModelInputError(message("fit.no_names", fittable=", ".join(FITTABLE)))
    for name in names:
        if name not in FITTABLE:
            raise ModelInputError(message("fit.not_fittable", name=name, fittable=", ".join(FITTABLE)))
    if len(set(names)) != len(names):
        raise ModelInputError(message("fit.twice"))


def _excluding(recording, channels, exclude):
    """``recording`` with the samples that ``exclude`` names (``fit``) set to NaN, which residuals and
    metrics skip; ModelInputError for an ``exclude`` not of that form."""
    if not isinstance(exclude, Mapping):
        raise ModelInputError(message("api.exclude_not_mapping", value=repr(exclude)))
    time_s = np.asarray(recording["time_s"], dtype=float)
    columns = dict(recording.columns)
    for channel, intervals in exclude.items():
        if channel not in channels:
            raise ModelInputError(message("api.exclude_channel", channel=channel, channels=", ".join(channels)))
        left_out = np.zeros(time_s.size, dtype=bool)
        for start, end in _intervals(channel, intervals):
            left_out |= (time_s >= start) & (time_s <= end)
        columns[channel] = np.where(left_out, np.nan, np.asarray(recording[channel], dtype=float))
    return dataclasses.replace(recording, columns=columns)


def _intervals(channel, value):
    """``value``, a list of ``(start, end)`` [s] with ``start < end`` (either end may be infinite), as pairs
    of floats; ModelInputError naming ``channel`` for anything else."""
    wrong = ModelInputError(message("api.exclude_not_intervals", channel=channel, value=repr(value)))
    if isinstance(value, str) or not isinstance(value, Iterable):
        raise wrong
    pairs = []
    for interval in value:
        try:
            start, end = interval
        except (TypeError, ValueError):
            raise wrong from None
        if not all(isinstance(b, Real) and not isinstance(b, bool) and not math.isnan(b) for b in (start, end)):
            raise wrong
        if not start < end:
            raise ModelInputError(message("api.exclude_reversed", channel=channel, start=start, end=end))
        pairs.append((float(start), float(end)))
    return pairs


def fit(
    recording,
    scenario,
    names,
    *,
    offset=0.0,
    fit_offset=False,
    channels=None,
    exclude=None,
    progress=None,
    cancelled=None,
    max_evaluations=200,
    recorder=None,
    **fixed,
):
    """Fit parameters so that a scenario reproduces a recording, by bounded least squares.

    Residuals are simulated minus measured, each channel divided by its
    measured spread, over the common time span.  Bounds are the parameters'
    valid ranges.  Standard errors and correlations come from the Jacobian at
    the solution; a parameter that ends on a bound is named in ``at_bound``.
    Where a trial cannot be simulated, the residuals are the last simulated
    ones, grown with the distance from that trial, so that the cost rises
    smoothly into it.

    Parameters
    ----------
    recording : importer.Recording
        The measured run.
    scenario : str, pathlib.Path, dict or Scenario
        The scenario that the recording followed (``load_scenario``).
    names : sequence of str
        Parameters to fit, each of ``FITTABLE`` once, such as ``("L", "Phi", "J2")``.
    offset : float, default 0.0
        Seconds added to the measured time [s].
    fit_offset : bool, default False
        Fit the offset too, within a quarter of the recording's span of ``offset``.
    channels : list of str, optional
        Channels compared; by default those of ``compare.COMPARED`` the recording has.
    exclude : dict, optional
        ``{channel: [(start, end), ...]}``: the samples of a compared channel whose recorded time lies in
        ``[start, end]`` [s] (the recording's own clock, before ``offset``; an end may be infinite) are left
        out of the residuals and of the metrics before and after, as missing values are; a channel left
        with none leaves the fit.  For a torque meter's reading as a clutch or brake locks: it jumps at a
        time that moves with the parameters, which the Jacobian's linear model misses, and the standard
        errors come out optimistic (docs/measured.md).
    progress : callable, optional
        ``progress(evaluations, cost)``, called after every simulation.
    cancelled : callable, optional
        ``cancelled()`` returning true stops the fit with FitCancelledError.
    max_evaluations : int, default 200
        Most simulations before the fit stops.
    recorder : str or sensors.Recorder, optional
        The recorder that made the recording: each trial is then set against what its sensors read
        without their noise (``sensors.expected``), so that their lags do not bias the fit.
    **fixed
        Parameters held at given values, each in its own unit.

    Returns
    -------
    FitResult
        The fitted values with standard errors and correlations, and the metrics before and after.

    Raises
    ------
    ModelInputError
        For a parameter that cannot be fitted, a recording with no channel to
        compare, an ``exclude`` that is not as above or leaves no sample, or no overlap with the run.
    FitCancelledError
        When ``cancelled()`` turned true.
    """
    names = list(names)
    _check_names(names)
    scenario = load_scenario(scenario)
    base = make_parameters(scenario.parameters, **fixed).as_dict()
    if "L" in names and base["characteristic"] != "paper":
        raise ModelInputError(message("fit.L_with_table", table=base["characteristic"]))
    channels = [c for c in (channels or COMPARED) if c in recording.columns]
    if not channels:
        raise ModelInputError(message("fit.no_channel"))
    for channel in channels:
        if np.isinf(recording[channel]).any():
            raise ModelInputError(message("fit.not_finite", channel=channel))
    if exclude is not None:
        recording = _excluding(recording, channels, exclude)
        # A channel excluded throughout has no spread to weigh it by: it leaves the fit.
        channels = [c for c in channels if np.isfinite(recording[c]).any()]
        if not channels:
            raise ModelInputError(message("api.exclude_everything"))
    spans = {c: float(np.nanstd(recording[c])) or 1.0 for c in channels}
    duration = min(scenario.duration, float(recording["time_s"][-1] + offset))
    if duration <= 0:
        raise ModelInputError(message("fit.no_overlap", offset_s=offset))
    start = np.array([base[name] for name in names], dtype=float)
    scale = np.where(start != 0.0, np.abs(start), 1.0)
    low = np.array([describe(name)["min"] for name in names]) / scale
    high = np.array([describe(name)["max"] for name in names]) / scale
    reach = 0.25 * float(recording["time_s"][-1] - recording["time_s"][0])
    if fit_offset:
        # The offset is the last unknown, in seconds about the given offset.
        duration = scenario.duration
        scale, low, high = np.append(scale, 1.0), np.append(low, -reach), np.append(high, reach)
    evaluations = 0
    last_good = {}
    interval = SAMPLE_INTERVAL
    if recorder is not None:
        recorder = sensors.as_recorder(recorder)
        interval = min(interval, recorder.sample_interval / sensors.OVERSAMPLING)

    def unpack(x):
        values = dict(
            base, **{name: float(v) for name, v in zip(names, x[: len(names)] * scale[: len(names)], strict=True)}
        )
        return values, offset + (float(x[-1]) if fit_offset else 0.0)

    def run(x):
        result = simulate(scenario, duration=duration, sample_interval=interval, **unpack(x)[0])
        return result if recorder is None else sensors.expected(result, recorder)

    def residuals(x):
        nonlocal evaluations
        if cancelled is not None and cancelled():
            raise FitCancelledError(message("fit.cancelled", evaluations=evaluations))
        evaluations += 1
        try:
            result = run(x)
        except ModelInputError:
            if not last_good:
                raise
            return last_good["vector"] * (1.0 + 10.0 * float(np.linalg.norm(x - last_good["x"])))
        shift = unpack(x)[1]
        parts = []
        for channel in channels:
            error = (simulated_at(recording, result, channel, shift) - recording[channel]) / spans[channel]
            parts.append(np.nan_to_num(error, nan=0.0))
        vector = np.concatenate(parts)
        last_good.update(x=np.array(x, dtype=float), vector=vector)
        if progress is not None:
            progress(evaluations, float(0.5 * vector @ vector))
        return vector

    first = np.append(np.ones(len(names)), 0.0) if fit_offset else np.ones(len(names))
    before = metrics(recording, run(first), offset, channels)
    solution = least_squares(
        residuals, first, bounds=(low, high), x_scale="jac", diff_step=1e-4, max_nfev=max_evaluations
    )
    values, fitted_offset = unpack(solution.x)
    values = {name: values[name] for name in names}
    dof = max(1, solution.fun.size - solution.x.size)
    jacobian = solution.jac
    try:
        covariance = np.linalg.inv(jacobian.T @ jacobian) * (2.0 * solution.cost / dof)
        sigma = np.sqrt(np.clip(np.diag(covariance), 0.0, None))
        correlation = covariance / np.outer(sigma, sigma)
    except np.linalg.LinAlgError:
        sigma = np.full(solution.x.size, np.inf)
        correlation = np.full((solution.x.size, solution.x.size), np.nan)
    errors = sigma * scale
    unknowns = [*names, "offset"] if fit_offset else names
    undetermined = [name for name, error in zip(unknowns, errors, strict=True) if not math.isfinite(error)]
    if undetermined:
        raise ModelInputError(message("fit.undetermined", names=", ".join(undetermined)))
    near = 1e-4 * (high - low)
    at_bound = {}
    for index, name in enumerate(names):
        if solution.active_mask[index] < 0 or solution.x[index] - low[index] <= near[index]:
            at_bound[name] = "lower"
        elif solution.active_mask[index] > 0 or high[index] - solution.x[index] <= near[index]:
            at_bound[name] = "upper"
    after = metrics(recording, run(solution.x), fitted_offset, channels)
    return FitResult(
        values,
        {name: float(e) for name, e in zip(names, errors, strict=False)},
        {name: base[name] for name in names},
        before,
        after,
        evaluations,
        solution.message,
        correlation={(a, b): float(correlation[i, j]) for i, a in enumerate(names) for j, b in enumerate(names)},
        at_bound=at_bound,
        offset=fitted_offset if fit_offset else None,
    )
