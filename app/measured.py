"""Measured bench data in the dashboard: upload, mapping, alignment, metrics and the fit.

``MeasuredSession`` has no Panel import.  An upload is read from memory by
``model.importer`` and never written to disk; it belongs to one session.  The
fit runs in a worker thread; the thread only writes plain attributes and
``poll`` copies them into parameters on the session's own thread.
"""

import threading

import numpy as np
import param

from model import ModelInputError
from model.compare import align, metrics
from model.fit import FitCancelledError, fit
from model.importer import MAX_BYTES, import_csv
from model.schema import COLUMN_NAMES

from .state import FIELDS, BenchSession

FIT_CHOICES = ("L", "Phi", "J1", "J2", "fill")
"""Parameters a user may fit, each with a control to take the fitted value."""


def parse_mapping(text):
    """``{"source header": "channel"}`` from lines ``SOURCE=channel`` (the last ``=`` splits)."""
    mapping = {}
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        source, sep, channel = line.rpartition("=")
        if not sep or not source.strip():
            raise ModelInputError(f"mapping line {number}: write SOURCE_COLUMN=channel, not {line.strip()!r}")
        mapping[source.strip()] = channel.strip()
    return mapping


class MeasuredSession(param.Parameterized):
    """One session's uploaded recording, its comparison with the run, and the fit."""

    bench = param.ClassSelector(class_=BenchSession)
    filename = param.String(default="")
    mapping = param.String(default="", doc="Column mapping, one SOURCE_COLUMN=channel per line.")
    offset = param.Number(default=0.0, doc="Seconds added to the measured time.")
    error = param.String(default="")
    report = param.List(default=[])
    table = param.Dict(default={}, doc="Metrics per channel against the run on show.")
    revision = param.Integer(default=0, doc="Increments when the overlay changes (recording or offset).")
    fit_names = param.ListSelector(default=["L", "Phi", "J2"], objects=list(FIT_CHOICES))
    fit_status = param.Selector(default="idle", objects=["idle", "running", "done", "cancelled", "failed"])
    fit_evaluations = param.Integer(default=0)
    fit_message = param.String(default="")

    def __init__(self, **params):
        super().__init__(**params)
        self.recording = None
        self.fit_result = None
        self._upload = None
        self._worker = None
        self._cancel = threading.Event()
        self._shared = {}
        self.bench.param.watch(self._rescore, "revision")

    @property
    def limit_text(self):
        return f"CSV up to {MAX_BYTES // 2**20} MiB"

    def load(self, filename, data):
        """Import an uploaded file; a bad one gets a message and the previous overlay stays."""
        if len(data) > MAX_BYTES:
            self.error = f"{filename}: the file is {len(data) / 2**20:.1f} MiB, over the {self.limit_text} limit"
            return
        self._upload = (filename, data)
        self._import(filename, data)

    def remap(self):
        """Read the last upload again (even one that failed) with the present mapping."""
        if self._upload is None:
            self.error = "upload a recording first"
            return
        self._import(*self._upload)

    def _import(self, filename, data):
        try:
            recording = import_csv(data, parse_mapping(self.mapping), name=filename)
        except ModelInputError as error:
            self.error = f"{filename}: {error}"
            return
        self.recording = recording
        self.param.update(filename=filename, report=recording.report(), error="")
        if self.offset != 0.0:
            self.offset = 0.0  # a new recording starts unaligned; _on_offset redraws it
        else:
            self._on_offset()

    def auto_align(self):
        if self.recording is None:
            self.error = "upload a recording first"
            return
        self.offset = align(self.recording, self.bench.run)

    @param.depends("offset", watch=True)
    def _on_offset(self):
        """The overlay moved (a new recording or offset): score it and redraw it."""
        self._rescore()
        self.revision += 1

    def _rescore(self, *_):
        """Metrics against the run on show; the overlay itself is unchanged."""
        if self.recording is not None:
            self.table = metrics(self.recording, self.bench.run, self.offset)

    def overlay(self):
        """The recording aligned to the run, in the schema's columns (NaN where a channel is missing)."""
        if self.recording is None:
            return None
        size = len(self.recording["time_s"])
        columns = {name: self.recording.columns.get(name, np.full(size, np.nan)) for name in COLUMN_NAMES}
        columns["time_s"] = self.recording["time_s"] + self.offset
        return columns

    # --- fit --------------------------------------------------------------

    def start_fit(self):
        """Fit the chosen parameters in a worker thread; ``poll`` follows it."""
        if self.recording is None:
            self.error = "upload a recording first"
            return
        if self.fit_status == "running":
            return
        if not self.fit_names:
            self.error = "choose at least one parameter to fit"
            return
        bench = self.bench
        fixed = bench.model_parameters()
        scenario = bench.scenario_with_actions()
        names = list(self.fit_names)
        recording, offset = self.recording, self.offset
        self._cancel.clear()
        self._shared = {"evaluations": 0}
        self.fit_result = None
        self.param.update(fit_status="running", fit_evaluations=0, fit_message="", error="")

        def progress(evaluations, cost):
            self._shared["evaluations"] = evaluations

        def work():
            try:
                self._shared["result"] = fit(recording, scenario, names, offset=offset, progress=progress,
                                             cancelled=self._cancel.is_set,
                                             **{k: v for k, v in fixed.items() if k not in names})
            except FitCancelledError as error:
                self._shared["cancelled"] = str(error)
            except ModelInputError as error:
                self._shared["failed"] = str(error)

        self._worker = threading.Thread(target=work, daemon=True, name="bench-fit")
        self._worker.start()

    def cancel_fit(self):
        self._cancel.set()

    def poll(self):
        """Copy the worker's progress into the parameters; returns True while it runs."""
        if self.fit_status != "running":
            return False
        self.fit_evaluations = self._shared.get("evaluations", 0)
        if self._worker.is_alive():
            return True
        if "result" in self._shared:
            self.fit_result = self._shared["result"]
            self.param.update(fit_status="done", fit_message="; ".join(self.fit_result.lines()))
        elif "cancelled" in self._shared:
            self.param.update(fit_status="cancelled", fit_message=self._shared["cancelled"])
        else:
            self.param.update(fit_status="failed", fit_message=self._shared.get("failed", "the fit failed"))
        return False

    def apply_fit(self):
        """Put the fitted values into the bench's controls (which recomputes the run)."""
        if self.fit_result is None:
            self.error = "run a fit first"
            return
        fields = {name: field for field, (name, *_) in FIELDS.items()}
        self.bench.param.update(**{fields[name]: value * FIELDS[fields[name]][1]
                                   for name, value in self.fit_result.values.items()})

    def stop(self):
        """Cancel a running fit (the session is closing)."""
        self._cancel.set()
