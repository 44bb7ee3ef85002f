"""Measured bench data in the dashboard: upload or record, mapping, alignment, metrics and the fit.

``MeasuredSession`` has no Panel import.  An upload is read from memory by
``model.importer`` and never written to disk; it belongs to one session.  A
class without a bench records the present run instead with a simulated
recorder (``model.sensors``): that recording is the measurement as an upload
would be, its ``origin`` saying it is simulated.  The parse of an upload, a
recording and the fit each run in a worker process (``workers.Job``), so that a
20 MiB file or a long fit never stalls the other sessions; ``poll``, called on
the session's own thread while ``busy``, takes in what they send.
"""

import io
from pathlib import Path

import numpy as np
import param

from model import ModelInputError, simulate
from model.compare import align, metrics
from model.fit import fit, round_to_uncertainty
from model.importer import MAX_BYTES, RecordingError, import_csv
from model.messages import joined
from model.schema import COLUMN_NAMES
from model.sensors import as_recorder

from ..bench.state import BenchSession
from ..i18n import message
from ..inputs import BY_PARAMETER, FIT_CHOICES
from ..serving.workers import Job

RECORDERS = {
    "bench": "measured.recorder_bench",
    "logger": "measured.recorder_logger",
    "ideal": "measured.recorder_ideal",
}
"""The recorder presets (``model.sensors.PRESETS``) the card offers, each by the catalogue key of its label."""
MAX_SEED = 2**32 - 1
"""The largest seed of a recorder's noise the card takes."""
MAX_RECORDED_S = 60.0
"""A manual bench is recorded over its first minute at most: ten minutes at a tenth of the bench recorder's
5 ms would hold a worker for 8 s and 670 MB."""


def parse_mapping(text):
    """``{"source header": "channel"}`` from lines ``SOURCE=channel`` (the last ``=`` splits)."""
    mapping = {}
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        source, sep, channel = line.rpartition("=")
        if not sep or not source.strip():
            raise ModelInputError(message("measured.mapping_line", number=number, line=line.strip()))
        mapping[source.strip()] = channel.strip()
    return mapping


def _as_mapping_line(source, channel):
    return message("measured.map_line", source=source, channel=channel)


def read_upload(data, mapping, name):
    """``import_csv`` of an upload, a mapping it suggests worded for this card's Column mapping (in a worker)."""
    try:
        return import_csv(data, mapping, name=name)
    except RecordingError as error:
        raise ModelInputError(error.worded(_as_mapping_line)) from None


class MeasuredSession(param.Parameterized):
    """One session's uploaded recording, its comparison with the run, and the fit."""

    bench = param.ClassSelector(class_=BenchSession)
    filename = param.String(default="")
    mapping = param.String(default="", doc="Column mapping, one SOURCE_COLUMN=channel per line.")
    offset = param.Number(default=0.0, doc="Seconds added to the measured time.")
    error = param.String(default="", doc="The last refused upload or request, as a Message; '' for none.")
    report = param.List(default=[], doc="What the recording's import did, as Messages.")
    table = param.Dict(default={}, doc="Metrics per channel against the run on show.")
    revision = param.Integer(default=0, doc="Increments when the overlay changes (recording or offset).")
    reading = param.String(default="", doc="What a worker reads or records, as the Message the card shows.")
    fit_names = param.ListSelector(default=["L", "Phi", "J2"], objects=list(FIT_CHOICES))
    fit_status = param.Selector(default="idle", objects=["idle", "running", "done", "cancelled", "failed"])
    fit_evaluations = param.Integer(default=0)
    fit_message = param.String(default="", doc="How the fit ended, as a Message.")
    busy = param.Boolean(default=False, doc="A worker reads an upload or fits: poll() until it is False.")

    def __init__(self, **params):
        super().__init__(**params)
        self.recording = None
        self.fit_result = None
        self._upload = None
        self._reader = None
        self._pending = None
        self._fitter = None
        self.bench.param.watch(self._rescore, "revision")

    def load(self, filename, data):
        """Read an uploaded file in a worker; a bad one gets a message and the previous overlay stays."""
        if len(data) > MAX_BYTES:
            self.error = message(
                "measured.in_file",
                file=filename,
                problem=message("measured.too_large", size_MiB=len(data) / 2**20, limit_MiB=MAX_BYTES // 2**20),
            )
            return
        self._upload = (filename, data)
        self._import(filename, data)

    def remap(self):
        """Read the last upload again (even one that failed) with the present mapping."""
        if self._upload is None:
            self.error = message("measured.upload_first")
            return
        self._import(*self._upload)

    def _import(self, filename, data):
        try:
            mapping = parse_mapping(self.mapping)
        except ModelInputError as error:
            self.error = message("measured.in_file", file=filename, problem=error.message)
            return
        reading = message("measured.reading", name=filename)
        self._work(filename, reading, "measured.unreadable", read_upload, data, mapping, name=filename)

    def record(self, recorder, seed):
        """Record the present run (the mode, its bench actions, the inputs) in a worker, as the ``recorder``
        preset's sensors would with noise of ``seed``; the recording then is the measurement."""
        if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed <= MAX_SEED:
            self.error = message("measured.bad_seed", largest=MAX_SEED, value=seed)
            return
        try:
            sensors = as_recorder(recorder, seed=seed)
        except ModelInputError as error:
            self.error = error.message
            return
        bench = self.bench
        duration = min(bench.computed_until, MAX_RECORDED_S) if bench.is_manual else None
        self._work(
            f"{bench.mode}-{recorder}-seed{seed}.csv",
            message("measured.recording_run", recorder=recorder, seed=seed),
            "measured.record_failed",
            simulate,
            bench.scenario_with_actions(),
            duration=duration,
            recorder=sensors,
            **bench.model_parameters(),
        )

    def _work(self, name, reading, failure, function, /, *args, **kwargs):
        """``function`` makes the recording ``name`` in a worker, in place of one being made; the card says
        ``reading`` meanwhile, and the message ``failure`` if the worker crashes."""
        if self._reader is not None:
            self._reader.cancel()
            self._reader = None
        try:
            self._reader = Job(function, *args, **kwargs)
        except ModelInputError as error:
            self.param.update(reading="", error=message("measured.in_file", file=name, problem=error.message))
            return
        self._pending = (name, failure)
        self.param.update(reading=reading, error="", busy=True)

    def _take_recording(self):
        job, (name, failure) = self._reader, self._pending
        self._reader = None
        self.reading = ""
        if job.state != "done":
            problem = job.message if job.state == "refused" else message(failure)
            self.error = message("measured.in_file", file=name, problem=problem)
            return job.message if job.state == "failed" else None
        self.recording = job.result
        self.param.update(filename=name, report=self._report(), error="")
        if self.offset != 0.0:
            self.offset = 0.0  # a new recording starts unaligned; _on_offset redraws it
        else:
            self._on_offset()
        return None

    def _report(self):
        """What the card tells of the recording: an upload's import, a simulated recording's samples."""
        recording = self.recording
        if not recording.origin:
            return recording.report()
        time_s = recording["time_s"]
        return [
            message(
                "measured.recorded",
                samples=len(time_s),
                interval_ms=1000.0 * (time_s[1] - time_s[0]),
                end_s=time_s[-1],
            )
        ]

    @property
    def simulated(self):
        """Whether the measurement is a simulated recording (``model.sensors``), not a bench's."""
        return self.recording is not None and bool(self.recording.origin)

    def csv(self):
        """The recording as CSV in the model's schema, a simulated one's origin its first line."""
        buffer = io.StringIO()
        if self.recording is not None:
            self.recording.to_csv(buffer)
        return buffer.getvalue()

    def csv_filename(self):
        """A simulated recording's own name; an upload's, said to be read into the schema."""
        if self.simulated or not self.filename:
            return self.filename
        return f"{Path(self.filename).stem}-imported.csv"

    def auto_align(self):
        if self.recording is None:
            self.error = message("measured.upload_first")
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
        """Fit the chosen parameters in a worker; ``poll`` follows it."""
        if self.recording is None:
            self.error = message("measured.upload_first")
            return
        if self.fit_status == "running":
            return
        if not self.fit_names:
            self.error = message("measured.choose_parameter")
            return
        names = list(self.fit_names)
        fixed = {k: v for k, v in self.bench.model_parameters().items() if k not in names}
        try:
            self._fitter = Job(
                fit,
                self.recording,
                self.bench.scenario_with_actions(),
                names,
                offset=self.offset,
                reports_progress=True,
                **fixed,
            )
        except ModelInputError as error:
            self.error = error.message
            return
        self.fit_result = None
        self.param.update(fit_status="running", fit_evaluations=0, fit_message="", error="", busy=True)

    def cancel_fit(self):
        if self._fitter is not None:
            self._fitter.cancel()
            self.poll()

    def poll(self):
        """Take in what the workers have sent; returns True while one still works.

        A worker that crashed (not a refused file or fit: a bug) is raised here, after the session has
        been told, so that the server logs its traceback.
        """
        crashes = []
        if self._reader is not None and not self._reader.poll():
            crashes.append(self._take_recording())
        if self._fitter is not None:
            running = self._fitter.poll()
            if self._fitter.progress is not None:
                self.fit_evaluations = self._fitter.progress[0]
            if not running:
                crashes.append(self._take_fit())
        self.busy = self._reader is not None or self._fitter is not None
        crashes = [crash for crash in crashes if crash]
        if crashes:
            raise RuntimeError("a worker of the measured-data card failed:\n" + "\n".join(crashes))
        return self.busy

    def _take_fit(self):
        job, self._fitter = self._fitter, None
        if job.state == "done":
            self.fit_result = job.result
            self.param.update(fit_status="done", fit_message=joined(self.fit_result.lines()))
        elif job.state == "cancelled":
            self.param.update(
                fit_status="cancelled", fit_message=message("fit.cancelled", evaluations=self.fit_evaluations)
            )
        else:
            ending = job.message if job.state == "refused" else message("measured.fit_failed")
            self.param.update(fit_status="failed", fit_message=ending)
            return job.message if job.state == "failed" else None
        return None

    def apply_fit(self):
        """Put the fitted values into the bench's controls (which recomputes the run)."""
        if self.fit_result is None:
            self.error = message("measured.fit_first")
            return
        result = self.fit_result
        # In the input's unit, then rounded: a box shows what the fit knows, not 0.3718603961547954.
        self.bench.param.update(
            **{
                BY_PARAMETER[name].key: round_to_uncertainty(
                    value * BY_PARAMETER[name].scale, result.stderr[name] * BY_PARAMETER[name].scale
                )
                for name, value in result.values.items()
            }
        )

    def stop(self):
        """The session is closing: stop its workers."""
        for job in (self._reader, self._fitter):
            if job is not None:
                job.cancel()
        self._reader = self._fitter = None
        self.busy = False
