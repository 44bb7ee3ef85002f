"""Calibrate bench parameters to a measured recording by bounded least squares."""

import dataclasses

import numpy as np
from scipy.optimize import least_squares

from .compare import COMPARED, _simulated_at, metrics
from .errors import ModelInputError
from .parameters import describe, make_parameters
from .scenario import load_scenario
from .simulator import simulate

FITTABLE = ("L", "Phi", "A2", "J1", "J2", "J_flywheel", "J_motor", "fill", "rho", "r1", "r2", "brake_torque",
            "brake_lock_torque", "clutch_capacity", "motor_torque")
SAMPLE_INTERVAL = 0.005
"""Row spacing of the simulations a fit compares [s]."""


class FitCancelledError(ModelInputError):
    """The fit was cancelled before it converged."""


@dataclasses.dataclass
class FitResult:
    """Fitted values with standard errors, and the metrics before and after."""

    values: dict
    stderr: dict
    initial: dict
    before: dict
    after: dict
    evaluations: int
    message: str

    def lines(self):
        """``NAME = VALUE ± STDERR UNIT``, one per fitted parameter."""
        return [f"{name} = {value:.6g} ± {self.stderr[name]:.2g} {describe(name)['unit']}".rstrip(" -")
                for name, value in self.values.items()]


def _check_names(names):
    if not names:
        raise ModelInputError(f"name at least one parameter to fit; fittable: {', '.join(FITTABLE)}")
    for name in names:
        if name not in FITTABLE:
            raise ModelInputError(f"{name!r} cannot be fitted; fittable: {', '.join(FITTABLE)}")
    if len(set(names)) != len(names):
        raise ModelInputError("each parameter may be fitted once")


def fit(recording, scenario, names, *, offset=0.0, channels=None, progress=None, cancelled=None,
        max_evaluations=200, **fixed):
    """Fit parameters ``names`` so that ``scenario`` reproduces ``recording``.

    Residuals are simulated minus measured, each channel divided by its
    measured spread, over the common time span (measured time + ``offset``
    [s]).  Bounds are the parameters' valid ranges.  ``progress(evaluations,
    cost)`` is called after every simulation; ``cancelled()`` returning true
    stops the fit with FitCancelledError.  ``fixed`` are parameters held at given
    values.  Standard errors come from the Jacobian at the solution.
    """
    names = list(names)
    _check_names(names)
    scenario = load_scenario(scenario)
    base = make_parameters(scenario.parameters, **fixed).as_dict()
    channels = [c for c in (channels or COMPARED) if c in recording.columns]
    if not channels:
        raise ModelInputError("the recording has no channel to fit: it needs a speed, torque or temperature")
    spans = {c: float(np.nanstd(recording[c])) or 1.0 for c in channels}
    duration = min(scenario.duration, float(recording["time_s"][-1] + offset))
    if duration <= 0:
        raise ModelInputError(f"the recording and the run do not overlap with offset {offset:g} s")
    start = np.array([base[name] for name in names], dtype=float)
    scale = np.where(start != 0.0, np.abs(start), 1.0)
    low = np.array([describe(name)["min"] for name in names]) / scale
    high = np.array([describe(name)["max"] for name in names]) / scale
    evaluations = 0
    cost_of_failure = 1e3

    def run(x):
        values = dict(base, **{name: float(v) for name, v in zip(names, x * scale, strict=True)})
        return simulate(scenario, duration=duration, sample_interval=SAMPLE_INTERVAL, **values)

    def residuals(x):
        nonlocal evaluations
        if cancelled is not None and cancelled():
            raise FitCancelledError(f"fit cancelled after {evaluations} simulations")
        evaluations += 1
        try:
            result = run(x)
        except ModelInputError:
            return np.full(len(recording["time_s"]) * len(channels), cost_of_failure)
        parts = []
        for channel in channels:
            error = (_simulated_at(recording, result, channel, offset) - recording[channel]) / spans[channel]
            parts.append(np.nan_to_num(error, nan=0.0))
        vector = np.concatenate(parts)
        if progress is not None:
            progress(evaluations, float(0.5 * vector @ vector))
        return vector

    before = metrics(recording, run(np.ones(len(names))), offset, channels)
    solution = least_squares(residuals, np.ones(len(names)), bounds=(low, high), x_scale="jac", diff_step=1e-4,
                             max_nfev=max_evaluations)
    values = {name: float(v) for name, v in zip(names, solution.x * scale, strict=True)}
    dof = max(1, solution.fun.size - len(names))
    jacobian = solution.jac
    try:
        covariance = np.linalg.inv(jacobian.T @ jacobian) * (2.0 * solution.cost / dof)
        errors = np.sqrt(np.clip(np.diag(covariance), 0.0, None)) * scale
    except np.linalg.LinAlgError:
        errors = np.full(len(names), np.inf)
    after = metrics(recording, run(solution.x), offset, channels)
    return FitResult(values, {name: float(e) for name, e in zip(names, errors, strict=True)},
                     {name: base[name] for name in names}, before, after, evaluations, solution.message)
