"""Families of runs: pinned runs and parameter sweeps, compared on one plot.  No Panel import.

``Families`` keeps up to ``MAX_PINS`` runs a user pinned, each labelled with
what sets it apart, and the runs of one sweep: the session's scenario run
again with one parameter stepped over a range.  A sweep's runs are
independent, so each is a ``workers.Job`` (``sweep_run``), ``workers.MAX_RUNNING``
at a time on the server's cores; ``poll``, called on the session's own thread
while ``busy``, takes each in as it finishes.

A run's label is a Message: what sets the run apart, in English the links' identifiers (``fill 60 %``,
``J2 0.8 kg·m²``), where shown in another language the inputs' short names and its decimal mark
(``remplissage 60 %``, ``J2 0,8 kg·m²``), the few words around them (``as default``, ``sweep:``)
translated too; the CSV names the runs by their English.
"""

import collections
import dataclasses
import functools
import math

import numpy as np
import param

from model import ModelInputError, simulate
from model.messages import joined
from model.parameters import check_parameters, fill_warning
from model.schema import COLUMN_NAMES, CSV_FLOAT_FORMAT
from model.summary import summarize

from ..bench.setups import check_input, model_values, sample_interval
from ..bench.state import BenchSession
from ..i18n import message
from ..inputs import BY_KEY, PARAMETER_INPUTS, is_number
from ..serving import workers

PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
"""The pinned runs' colours, one each."""
MAX_PINS = len(PALETTE)
SWEEP_RANGES = {
    "fill_percent": (40.0, 80.0),
    "J1": (0.03, 0.12),
    "J2": (0.3, 1.0),
    "L": (1.0, 4.0),
    "Phi": (0.1, 0.6),
    "motor_torque": (10.0, 40.0),
    "brake_torque": (10.0, 40.0),
}
"""The parameters a sweep can vary, each with a range to offer first [the input's unit], around its default."""
STEPS = (2, 10)
"""The fewest and the most runs of a sweep."""
SWEEP_RAMP = ("#440154", "#472d7b", "#3b528b", "#2c728e", "#21918c", "#28ae80", "#5ec962", "#addc30")
"""Viridis without its last, pale yellows: a sweep's runs coloured in the order of their values."""
SWEEP_STATUSES = ("idle", "running", "done", "cancelled")
ALARMS = ("relay_tripped", "plug_melted")
"""The bench events a family's plots mark on their runs' lines, as the run plots mark them."""


@dataclasses.dataclass
class Run:
    """One run of a family: ``label`` a Message, ``columns`` in the schema, ``value`` the swept value (None for
    a pin), ``summary`` the figures of ``model.summary`` (a sweep's runs only), ``inputs`` ``{field: value}``
    (a pin's only), ``alarms`` its relay trips and plug melts ``[(time [s], label Message)]``, ``over_filled``
    whether it ran above the recommended fill."""

    label: str
    colour: str
    columns: dict
    value: float | None = None
    summary: dict | None = None
    inputs: dict | None = None
    visible: bool = True
    alarms: tuple = ()
    over_filled: bool = False


def run_alarms(result):
    """What a family marks on a run (a model Result): ``{"alarms": its ALARMS events as (time [s], label),
    "over_filled": whether its fill is above the recommended maximum}``."""
    return {
        "alarms": tuple((event["time_s"], event["label"]) for event in result.events if event["action"] in ALARMS),
        "over_filled": fill_warning(result.parameters["fill"]) is not None,
    }


def sweep_run(scenario, parameters):
    """One run of a sweep, in a worker: ``{"columns": schema columns, "summary": model.summary figures}`` and
    its ``run_alarms``."""
    result = simulate(scenario, sample_interval=sample_interval(scenario, parameters), **parameters)
    return {
        "columns": {name: result[name] for name in COLUMN_NAMES},
        "summary": summarize(result),
        **run_alarms(result),
    }


def describe(field, value):
    """``field`` at ``value`` as a run's label names it, a Message: ``fill 60 %``, ``J2 0.8 kg·m²``, ``motor
    constant`` (a choice by its identifier)."""
    spec = BY_KEY[field]
    if spec.is_choice:
        return message("families.choice", name=spec.short.message(), value=value)
    unit = "" if spec.unit == "-" else f" {spec.unit}"
    return message("families.setting", name=spec.short.message(), value=value, unit=unit)


def _listed(parts):
    """The parts of a label as one Message: ``mode2, fill 60 %, J2 0.8 kg·m²``."""
    return functools.reduce(lambda first, then: message("families.also", first=first, then=then), parts)


def _same(a, b):
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def pin_labels(pins):
    """Labels (Messages) for pins of inputs ``[{"mode": ..., field: value}]``: what differs from the defaults
    or among them.

    The mode is named where the pins' modes differ; a pin that differs in nothing is "as default", or its mode
    if that is not the default one.  A label that repeats another gets a number.
    """
    fields = ("mode", *PARAMETER_INPUTS)
    defaults = {field: BY_KEY[field].initial for field in fields}
    varying = {field for field in fields if any(not _same(pin[field], pins[0][field]) for pin in pins)}
    labels = []
    for pin in pins:
        parts = [pin["mode"]] if "mode" in varying else []
        parts += [
            describe(field, pin[field])
            for field in PARAMETER_INPUTS
            if field in varying or not _same(pin[field], defaults[field])
        ]
        if parts or pin["mode"] != defaults["mode"]:
            label = message("families.settings", settings=_listed(parts) if parts else pin["mode"])
        else:
            label = message("families.as_default")
        repeats = labels.count(label) + sum(other.startswith(label + " (") for other in labels)
        labels.append(message("families.numbered", label=label, number=repeats + 1) if repeats else label)
    return labels


def _ramp(count):
    """``count`` colours spread over ``SWEEP_RAMP``."""
    return [SWEEP_RAMP[round(index * (len(SWEEP_RAMP) - 1) / (count - 1))] for index in range(count)]


class Families(param.Parameterized):
    """One session's pinned runs and its latest sweep."""

    bench = param.ClassSelector(class_=BenchSession)
    error = param.String(default="", doc="The last refused request, as a Message; '' for none.")
    busy = param.Boolean(default=False, doc="A sweep's runs are being computed: poll() until it is False.")
    progress = param.Tuple(default=(0, 0), length=2, doc="(runs finished, runs in the sweep).")
    sweep_status = param.Selector(default="idle", objects=list(SWEEP_STATUSES))
    sweep_field = param.String(default="", doc="The input the sweep varies (inputs.INPUTS key).")
    revision = param.Integer(default=0, doc="Increments when what is drawn changes.")

    def __init__(self, **params):
        super().__init__(**params)
        self.pins = []
        self.sweep = []
        """The sweep's runs in the order they finished."""
        self._queue = collections.deque()
        self._jobs = []
        self._scenario = None

    @property
    def swept(self):
        """The sweep's runs in the order of their values."""
        return sorted(self.sweep, key=lambda run: run.value)

    @property
    def runs(self):
        """Every pinned run, then the sweep's in the order of their values."""
        return [*self.pins, *self.swept]

    # --- pins -------------------------------------------------------------

    def pin(self):
        """Keep the run on show, as far as it has been played, beside the others."""
        bench = self.bench
        if len(self.pins) >= MAX_PINS:
            self.error = message("families.too_many_pins", most=MAX_PINS)
            return
        if bench.status == "playing":
            # The page reports its playback time only when it stops or acts, so the server's is out of date.
            self.error = message("families.pin_while_playing")
            return
        run = bench.shown_run()
        if len(run) < 2:
            self.error = message("families.nothing_played")
            return
        used = {pin.colour for pin in self.pins}
        colour = next(colour for colour in PALETTE if colour not in used)
        inputs = {"mode": bench.mode, **{field: getattr(bench, field) for field in PARAMETER_INPUTS}}
        self.pins.append(Run("", colour, dict(run.columns), inputs=inputs, **run_alarms(run)))
        self._relabel()

    def remove(self, index):
        """Forget pin ``index``."""
        if self._pin_index(index):
            del self.pins[index]
            self._relabel()

    def set_visible(self, index, visible):
        """Show or hide pin ``index`` on the plot (it stays in the CSV)."""
        if self._pin_index(index):
            self.pins[index].visible = bool(visible)
            self.error = ""
            self.revision += 1

    def _pin_index(self, index):
        if isinstance(index, int) and not isinstance(index, bool) and 0 <= index < len(self.pins):
            return True
        self.error = message("families.no_such_pin", index=index, last=len(self.pins) - 1)
        return False

    def _relabel(self):
        """Name each pin anew: what sets a pin apart depends on the others."""
        for pin, label in zip(self.pins, pin_labels([pin.inputs for pin in self.pins]), strict=True):
            pin.label = label
        self.error = ""
        self.revision += 1

    # --- sweeps -----------------------------------------------------------

    def start_sweep(self, field, low, high, steps):
        """Run the scenario on show with ``field`` at ``steps`` values from ``low`` to ``high`` (the input's unit).

        The runs replace the previous sweep's (a sweep still running is cancelled); the pins stay.
        """
        values = self._sweep_values(field, low, high, steps)
        if values is None:
            return
        self._drop_jobs()
        base = self.bench.model_parameters()
        self._scenario = self.bench.scenario_with_actions()
        self._queue = collections.deque(
            (value, colour, {**base, **model_values({field: value})})
            for value, colour in zip(values, _ramp(len(values)), strict=True)
        )
        self.sweep = []
        self.sweep_field = field
        try:
            self._submit()
        except workers.BusyError as error:
            self._queue.clear()
            self.param.update(
                error=error.message, sweep_status="idle", progress=(0, 0), busy=False, revision=self.revision + 1
            )
            return
        self.param.update(
            error="", sweep_status="running", progress=(0, len(values)), busy=True, revision=self.revision + 1
        )

    def _sweep_values(self, field, low, high, steps):
        """The values of a sweep [the input's unit], or None with ``error`` saying why there are none."""
        if self.bench.is_manual:
            self.error = message("families.manual_sweep", fewest=STEPS[0], most=STEPS[1])
            return None
        if field not in SWEEP_RANGES:
            self.error = message("families.not_sweepable", field=field, fields=", ".join(SWEEP_RANGES))
            return None
        if isinstance(steps, bool) or not isinstance(steps, int) or not STEPS[0] <= steps <= STEPS[1]:
            self.error = message("families.sweep_steps", fewest=STEPS[0], most=STEPS[1], steps=steps)
            return None
        spec = BY_KEY[field]
        if not (is_number(low) and is_number(high)):
            self.error = message("families.sweep_not_numbers", range=spec.range_message(), low=low, high=high)
            return None
        if _same(low, high):
            self.error = message("families.sweep_same_ends", value=describe(field, low))
            return None
        values = [float(value) for value in np.linspace(low, high, steps)]
        base = self.bench.model_parameters()
        # The ends first, so that a value out of range is named as typed.
        for value in sorted(values, key=lambda value: value not in (values[0], values[-1])):
            problem = check_input(field, value)
            if problem is None:
                try:
                    check_parameters(**{**base, **model_values({field: value})})
                except ModelInputError as error:
                    problem = message("families.at_run", run=describe(field, value), problem=error.message)
            if problem is not None:
                self.error = message("families.sweep_refused", problem=problem)
                return None
        return values

    def _submit(self):
        """Hand the next runs to the workers.

        At most ``workers.MAX_RUNNING`` of a sweep's runs wait or run at a time, so that one sweep does not fill
        the server's queue (``workers.MAX_WAITING``) for the other sessions.  A BusyError is raised only when
        none of the sweep's runs is on its way; otherwise the rest wait here for a later poll.
        """
        while self._queue and len(self._jobs) < workers.MAX_RUNNING:
            value, colour, parameters = self._queue[0]
            try:
                job = workers.Job(sweep_run, self._scenario, parameters)
            except workers.BusyError:
                if self._jobs:
                    return
                raise
            self._queue.popleft()
            self._jobs.append((value, colour, job))

    def poll(self):
        """Take in the runs that have finished, in the order they finished; True while runs remain.

        A worker that crashed (a bug, not a refused value) is raised here, after the session has been told, so
        that the server logs its traceback.
        """
        crashes, problems, taken = [], [], False
        for entry in list(self._jobs):
            value, colour, job = entry
            if job.poll():
                continue
            self._jobs.remove(entry)
            label = message("families.swept_run", settings=describe(self.sweep_field, value))
            if job.state == "done":
                result = job.result
                self.sweep.append(
                    Run(
                        label,
                        colour,
                        result["columns"],
                        value=value,
                        summary=result["summary"],
                        alarms=result["alarms"],
                        over_filled=result["over_filled"],
                    )
                )
                taken = True
            elif job.state == "refused":
                problems.append(message("families.at_run", run=label, problem=job.message))
            else:
                problems.append(message("families.run_failed", run=label))
                crashes.append(job.message)
        try:
            self._submit()
        except workers.BusyError:
            pass  # the server is busy with other sessions' jobs: the sweep's next runs wait for a later poll
        busy = bool(self._jobs or self._queue)
        done = self.progress[1] - len(self._jobs) - len(self._queue)
        updates = {"busy": busy, "progress": (done, self.progress[1])}
        if not busy and self.sweep_status == "running":
            updates["sweep_status"] = "done"
        if problems:
            updates["error"] = joined(problems)
        if taken:
            updates["revision"] = self.revision + 1
        self.param.update(**updates)
        if crashes:
            raise RuntimeError("a run of a sweep failed in its worker:\n" + "\n".join(crashes))
        return busy

    def cancel_sweep(self):
        """Stop the sweep's runs that wait or run; those already done stay."""
        if not self.busy:
            return
        try:
            self.poll()
        finally:
            if self.busy:
                self._drop_jobs()
                self.param.update(busy=False, sweep_status="cancelled")

    def _drop_jobs(self):
        for _, _, job in self._jobs:
            job.cancel()
        self._jobs = []
        self._queue.clear()

    def stop(self):
        """The session is closing: stop the sweep's workers."""
        self._drop_jobs()
        self.busy = False

    # --- what is drawn and downloaded -----------------------------------------

    def summary_points(self, key):
        """The sweep's figure ``key`` (``model.summary.SUMMARIES``) against the swept value, in order of value:
        ``{"value": [...], "figure": [...], "label": [...], "colour": [...]}``."""
        runs = self.swept
        return {
            "value": [run.value for run in runs],
            "figure": [run.summary[key] for run in runs],
            "label": [run.label for run in runs],
            "colour": [run.colour for run in runs],
            "warned": [bool(run.alarms) or run.over_filled for run in runs],
        }

    def alarm_points(self):
        """Where each shown run's alarms fall on its lines: ``{"time_s", "turbine_speed_rpm",
        "turbine_torque_Nm", "label" (Messages), "colour"}``, one entry an alarm."""
        points = {"time_s": [], "turbine_speed_rpm": [], "turbine_torque_Nm": [], "label": [], "colour": []}
        for run in self.runs:
            if not run.visible:
                continue
            for time, label in run.alarms:
                points["time_s"].append(time)
                for name in ("turbine_speed_rpm", "turbine_torque_Nm"):
                    points[name].append(float(np.interp(time, run.columns["time_s"], run.columns[name])))
                points["label"].append(label)
                points["colour"].append(run.colour)
        return points

    def csv(self):
        """Every pinned and swept run as CSV text: a ``run`` column (its label), then the model's schema."""
        import pandas as pd

        frames = [
            pd.DataFrame({"run": str(run.label), **{name: run.columns[name] for name in COLUMN_NAMES}})
            for run in self.runs
        ]
        frame = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["run", *COLUMN_NAMES])
        return frame.to_csv(index=False, float_format=CSV_FLOAT_FORMAT)

    def csv_filename(self):
        return "family-of-runs.csv"
