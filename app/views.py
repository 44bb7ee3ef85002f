"""Thin Panel views over ``BenchSession``: controls, the bench, messages, measured data."""

import html
import io
import logging
import time
import weakref

import panel as pn
import param
from panel.io import unlocked

from model.importer import MAX_BYTES

from .bench_view import BenchView
from .collector import COLLECTOR
from .families import Families
from .family_view import FamilyPanel
from .inputs import INPUTS
from .lesson_view import LessonPanel
from .lessons import LessonSession
from .measured import MeasuredSession
from .state import BenchSession
from .texts import LANGUAGES, translate_message, word

# The upload widget is built only when a user opens the measured-data card, so its script must be on every page.
pn.extension("filedropper")
POLL_MS = 150
"""How often the workers of an upload, a fit or a sweep are asked how they do [ms]."""
LINK_SETTLE_S = 0.4
"""How long the inputs hold still before the page's URL is rewritten [s]."""
LOG = logging.getLogger("app")
_DASHBOARDS = weakref.WeakKeyDictionary()
"""Document -> its Dashboard, so that a failure can be told to the session it happened in."""
ALIVE = weakref.WeakSet()
"""Every Dashboard not yet freed, closed or not: /status counts them, so that a leak shows."""
URL_FIELDS = {spec.key: spec.link_key for spec in INPUTS}
LABELS = {language: {spec.label["en"]: spec.label[language] for spec in INPUTS} for language in LANGUAGES}
"""An input's English label -> its label in each language, for the messages that name it."""
VISUALLY_HIDDEN = (
    ":host .bk-slider-title {position: absolute; width: 1px; height: 1px; overflow: hidden; "
    "clip-path: inset(50%); white-space: nowrap;}"
)
"""A slider's title is its box's label again: kept for screen readers (bench_view.js names the handle by it),
not shown."""


ANSWER_AFTER_ACK_MS = 3
"""How long the server waits before handling a typed change [ms] (Panel's default: 50 ms, to merge bursts).

Not 0: Bokeh acknowledges each change the page sends, and with no wait Panel handles the change between the
frames of that acknowledgement, which holds the websocket's write lock; the answer then finds the lock taken
and Panel sends it 10 ms later.  The acknowledgement was written 0.3-2.5 ms after the change arrived
(timestamped on this machine)."""


class NumberInput(pn.widgets.FloatInput):
    """A typed number, sent (nearly) at once: see ANSWER_AFTER_ACK_MS."""

    _debounce = ANSWER_AFTER_ACK_MS


class Choice(pn.widgets.Select):
    """A select whose choice is sent (nearly) at once: see ANSWER_AFTER_ACK_MS."""

    _debounce = ANSWER_AFTER_ACK_MS


class Slider(pn.widgets.FloatSlider):
    """A slider whose value is sent as it is dragged, not only on release.

    Panel merges the changes that reach the server within ``_debounce`` ms into the latest, so values
    that queued while a run was being computed cost one run.
    """

    _debounce = 10


def number_input(parameter, label, step, **options):
    """A number box for ``parameter``. Its label says what it is: the param's doc as a hover tooltip would
    add two models to every page."""
    return NumberInput.from_param(parameter, name=label, step=step, description=None, **options)


def input_widgets(state, spec, language="en"):
    """The widgets of input ``spec`` (``inputs.INPUTS``) on ``state``: a choice, or a number box with its
    slider, if it has one."""
    parameter = state.param[spec.key]
    label = spec.text(language)
    if spec.buttons:
        return [pn.widgets.RadioButtonGroup.from_param(parameter, name=label, options=spec.options(language))]
    if spec.is_choice:
        return [Choice.from_param(parameter, name=label, options=spec.options(language), description=None)]
    box = number_input(parameter, label, spec.step)
    if spec.slider is None:
        return [box]
    low, high = spec.slider
    return [
        box,
        Slider.from_param(
            parameter,
            name=label,
            start=low,
            end=high,
            step=(high - low) / 200,
            show_value=False,
            margin=(0, 10, 8, 10),
            stylesheets=[VISUALLY_HIDDEN],
        ),
    ]


class Controls(pn.viewable.Viewer):
    """The sidebar: every input of ``inputs.INPUTS`` (mode, parameters, playback, units, presentation), download."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        s = self.state
        self.widgets = {spec.key: input_widgets(s, spec, s.language) for spec in INPUTS}
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(s.csv()),
            filename=s.csv_filename(),
            label=word("download_run", s.language),
            button_type="light",
        )
        self.heading = pn.pane.Markdown(f"**{word('units_and_view', s.language)}**", margin=(10, 5, 0, 5))
        s.param.watch(lambda _: setattr(self.download, "filename", s.csv_filename()), "mode")

    def relabel(self, language):
        """Every label in ``language``; the values, identifiers, stay."""
        for spec in INPUTS:
            for widget in self.widgets[spec.key]:
                widget.name = spec.text(language)
                if spec.is_choice:
                    widget.options = spec.options(language)
        self.download.label = word("download_run", language)
        self.heading.object = f"**{word('units_and_view', language)}**"

    def __panel__(self):
        inputs = [widget for spec in INPUTS if not spec.buttons for widget in self.widgets[spec.key]]
        buttons = [widget for spec in INPUTS if spec.buttons for widget in self.widgets[spec.key]]
        return pn.Column(*inputs, self.heading, *buttons, self.download, width=310)


class MeasuredPanel(pn.viewable.Viewer):
    """Upload a recording, map its columns, align it, read the metrics, fit the model to it."""

    measured = param.ClassSelector(class_=MeasuredSession)
    language = param.String(default="en")

    def __init__(self, **params):
        super().__init__(**params)
        m = self.measured
        self.dropper = pn.widgets.FileDropper(
            accepted_filetypes=[".csv", ".txt"],
            max_file_size=f"{MAX_BYTES // 2**20}MB",
            multiple=False,
            sizing_mode="stretch_width",
        )
        self.dropper.param.watch(self._on_upload, "value")
        self.file = pn.pane.Str("", sizing_mode="stretch_width")
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.mapping = pn.widgets.TextAreaInput.from_param(
            m.param.mapping, height=70, description="Drehzahl T [U/min]=turbine_speed_rpm", sizing_mode="stretch_width"
        )
        self.remap = pn.widgets.Button(button_type="default")
        self.remap.on_click(lambda _: m.remap())
        self.offset = number_input(m.param.offset, "", 0.05, width=150)
        self.align = pn.widgets.Button(button_type="default")
        self.align.on_click(lambda _: m.auto_align())
        self.table = pn.pane.DataFrame(None, sizing_mode="stretch_width", index=True)
        self.fit_names = pn.widgets.MultiChoice.from_param(m.param.fit_names)
        self.fit = pn.widgets.Button(button_type="primary")
        self.fit.on_click(lambda _: m.start_fit())
        self.cancel = pn.widgets.Button(button_type="warning")
        self.cancel.on_click(lambda _: m.cancel_fit())
        self.apply = pn.widgets.Button(button_type="success", disabled=True)
        self.apply.on_click(lambda _: m.apply_fit())
        self.progress = pn.indicators.Progress(active=False, value=-1, width=200, visible=False)
        self.fit_text = pn.pane.Str("", sizing_mode="stretch_width")
        self.card = pn.Card(
            self.dropper,
            self.file,
            self.error,
            pn.Row(self.mapping, self.remap),
            pn.Row(self.offset, self.align),
            self.table,
            pn.Row(self.fit_names, self.fit, self.cancel, self.apply),
            self.progress,
            self.fit_text,
            collapsed=False,
            sizing_mode="stretch_width",
        )
        m.param.watch(self._on_recording, ["report", "filename", "reading"])
        m.param.watch(self._on_error, "error")
        m.param.watch(self._on_table, "table")
        m.param.watch(self._on_fit, ["fit_status", "fit_evaluations", "fit_message"])
        self.relabel()

    @param.depends("language", watch=True)
    def relabel(self):
        say = lambda key, **values: word(key, self.language, **values)  # noqa: E731
        self.card.title = say("measured_title")
        self.dropper.name = say("measured_recording")
        self.mapping.name = say("measured_mapping")
        self.remap.name = say("measured_apply_mapping")
        self.offset.name = say("measured_offset")
        self.align.name = say("measured_align")
        self.fit_names.name = say("measured_fit_names")
        self.fit.name = say("measured_fit")
        self.cancel.name = say("measured_cancel")
        self.apply.name = say("measured_apply")
        self._on_recording()
        self._on_error()
        self._on_fit()

    def _on_upload(self, event):
        for filename, data in (event.new or {}).items():
            self.measured.load(filename, data if isinstance(data, bytes) else str(data).encode("utf-8"))

    def _on_recording(self, *_):
        m = self.measured
        if m.reading:
            text = word("measured_reading", self.language, name=m.reading)
        elif m.filename:
            text = f"{m.filename}\n" + "\n".join(m.report)
        else:
            text = word("measured_none", self.language, megabytes=MAX_BYTES // 2**20)
        # Panel's Str pane (1.9.6 and later) escapes its text: names from the upload are shown as typed.
        self.file.object = text

    def _on_error(self, *_):
        self.error.object = html.escape(translate_message(self.measured.error, self.language, LABELS[self.language]))
        self.error.visible = bool(self.measured.error)

    def _on_table(self, *_):
        import pandas as pd

        rows = {
            channel: {"RMSE": row["rmse"], "max error": row["max_error"], "R²": row["r2"], "samples": row["samples"]}
            for channel, row in self.measured.table.items()
        }
        self.table.object = pd.DataFrame.from_dict(rows, orient="index") if rows else None

    def _on_fit(self, *_):
        m = self.measured
        running = m.fit_status == "running"
        self.progress.visible = self.progress.active = running
        self.apply.disabled = m.fit_status != "done"
        if running:
            self.fit_text.object = word("measured_fitting", self.language, count=m.fit_evaluations)
        elif m.fit_status == "done":
            result = m.fit_result
            was = word("measured_was", self.language)
            lines = [
                f"{line}   ({was} {result.initial[name]:.6g})"
                for name, line in zip(result.values, result.lines(), strict=True)
            ]
            lines += [word("measured_rmse", self.language)]
            lines += [f"  {c}: {result.before[c]['rmse']:.4g} -> {row['rmse']:.4g}" for c, row in result.after.items()]
            self.fit_text.object = "\n".join(lines)
        else:
            self.fit_text.object = m.fit_message

    def __panel__(self):
        return self.card


class Dashboard(pn.viewable.Viewer):
    """The whole page: the server computes each run once, the browser plays it."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        params.setdefault("state", BenchSession())
        super().__init__(**params)
        s = self.state
        # Before the bench's view: a lesson in the link sets its mode, and the view then publishes one run.
        self.lesson = LessonSession(s)
        self.controls = Controls(state=s)
        self.bench = BenchView(state=s)
        self.lesson_panel = LessonPanel(lesson=self.lesson, language=s.language)
        self.lesson.param.watch(self._on_phases, "phases")
        self.measured = MeasuredSession(bench=s)
        # Built on demand: most sessions never upload, and the card's widgets cost page time and memory.
        self.open_measured = pn.widgets.Button(name=word("open_measured", s.language), button_type="light")
        self.open_measured.on_click(self._show_measured_panel)
        self.measured_slot = pn.Column(self.open_measured, sizing_mode="stretch_width")
        self.measured.param.watch(self._on_measured, "revision")
        self.measured.param.watch(self._on_busy, "busy")
        self.families = Families(bench=s)
        # Built on demand too, and for the same reason.
        self.open_families = pn.widgets.Button(name=word("open_families", s.language), button_type="light")
        self.open_families.on_click(self._show_family_panel)
        self.family_slot = pn.Column(self.open_families, sizing_mode="stretch_width")
        self.families.param.watch(self._on_busy, "busy")
        self._poll_callback = None
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.warning = pn.pane.Alert("", alert_type="warning", visible=False, sizing_mode="stretch_width")
        self.header = pn.pane.Markdown(f"## {word('title', s.language)}", margin=(0, 10), styles={"color": "white"})
        # Folds the inputs away, in the browser alone: on a tablet the plots take the width.
        self.sidebar = pn.Column(self.controls, margin=(0, 0, 0, 5))
        self.fold = pn.widgets.Toggle(
            name=word("inputs", s.language), value=True, width=110, margin=(8, 10), button_type="light"
        )
        self.fold.jslink(self.sidebar, value="visible")
        s.param.watch(
            self._on_state,
            [
                "revision",
                "hold",
                "cue",
                "playback",
                "error",
                "warnings",
                "torque_unit",
                "speed_unit",
                "present",
                "mode",
                "language",
            ],
        )
        self._on_messages()

    def _on_state(self, *events):
        # One watcher and one unlocked block, so that a change reaches the browser as one message.
        changed = {event.name for event in events}
        with unlocked():
            if "revision" in changed:
                self.bench.publish()
            if "hold" in changed:
                self.bench.ask_hold()
            if "cue" in changed:
                self.bench.set_cue()
            if "playback" in changed:
                self.bench.set_speed()
            if changed & {"torque_unit", "speed_unit"}:
                self.bench.set_units()
            if changed & {"present", "mode"}:
                self.bench.set_presentation()
            if "language" in changed:
                self._set_language()
            if changed & {"error", "warnings", "language"}:
                self._on_messages()

    def _set_language(self):
        language = self.state.language
        self.controls.relabel(language)
        self.bench.set_language()
        self.bench.show_phases(self.lesson.phases)
        self.lesson_panel.language = language
        self.header.object = f"## {word('title', language)}"
        self.open_measured.name = word("open_measured", language)
        self.open_families.name = word("open_families", language)
        self.fold.name = word("inputs", language)
        for panel in (*self.measured_slot.objects, *self.family_slot.objects):
            if hasattr(panel, "language"):
                panel.language = language

    def _on_phases(self, *_):
        with unlocked():
            self.bench.show_phases(self.lesson.phases)

    def _show_measured_panel(self, *_):
        self.measured_slot.objects = [MeasuredPanel(measured=self.measured, language=self.state.language)]

    def _show_family_panel(self, *_):
        self.family_slot.objects = [FamilyPanel(families=self.families, language=self.state.language)]

    def _on_measured(self, *_):
        with unlocked():
            self.bench.show_measured(self.measured.overlay())

    def _on_busy(self, *_):
        busy = self.measured.busy or self.families.busy
        if busy and self._poll_callback is None:
            self._poll_callback = pn.state.add_periodic_callback(self._poll_workers, period=POLL_MS)
        elif not busy:
            self._stop_polling()

    def _poll_workers(self):
        with unlocked():
            for session in (self.measured, self.families):
                if session.busy:
                    session.poll()

    def _stop_polling(self):
        if self._poll_callback is not None:
            self._poll_callback.stop()
            self._poll_callback = None

    def _on_messages(self):
        s = self.state
        say = lambda text: html.escape(translate_message(text, s.language, LABELS[s.language]))  # noqa: E731
        self.error.object = say(s.error)
        self.error.visible = bool(s.error)
        self.warning.object = "<br>".join(say(w) for w in s.warnings)
        self.warning.visible = bool(s.warnings)

    def close(self):
        """The session is closing: stop its workers and stop following them."""
        self.measured.stop()
        self.families.stop()
        self._stop_polling()

    def link_to(self, location):
        """Keep the page's URL the link to this setup: every input's present value in its query.

        The query is written once the inputs have held still for ``LINK_SETTLE_S``: a slider's drag then adds one
        entry to the browser's history, not one per step, and its steps cost no round trip for the link.
        """
        document = pn.state.curdoc
        pending = {}
        last_change = 0.0

        def write():
            quiet = time.monotonic() - last_change
            if quiet < LINK_SETTLE_S:
                document.add_timeout_callback(write, 1000 * (LINK_SETTLE_S - quiet))
                return
            location.update_query(**pending)
            pending.clear()

        def update(*events):
            nonlocal last_change
            if not pending:
                document.add_timeout_callback(write, 1000 * LINK_SETTLE_S)
            pending.update({URL_FIELDS[event.name]: event.new for event in events})
            last_change = time.monotonic()

        self.state.param.watch(update, list(URL_FIELDS))
        # Once loaded, or the page's own query (an old link's labels, say) would overwrite it.
        pn.state.onload(
            lambda: location.update_query(**{key: getattr(self.state, field) for field, key in URL_FIELDS.items()})
        )

    def __panel__(self):
        bar = pn.Row(
            self.fold,
            self.header,
            sizing_mode="stretch_width",
            margin=0,
            styles={"background": "#2f4f6f", "color": "white", "align-items": "center"},
        )
        main = pn.Column(
            self.error,
            self.warning,
            self.lesson_panel,
            self.bench,
            self.measured_slot,
            self.family_slot,
            sizing_mode="stretch_width",
        )
        return pn.Column(
            bar, pn.Row(self.sidebar, main, sizing_mode="stretch_width"), sizing_mode="stretch_width", margin=0
        )


def report_failure(exception):
    """Panel's exception handler: log the traceback, tell the session's user, let every session go on."""
    LOG.error("a callback of a session failed", exc_info=exception)
    dashboard = _DASHBOARDS.get(pn.state.curdoc)
    if dashboard is not None:
        dashboard.state.error = (
            f"Something went wrong on the server ({type(exception).__name__}); it has been "
            "logged. The last good run stays: change a control or reload the page."
        )


def create_app(max_sessions):
    """A new dashboard for one browser session, synced to its URL and cleaned up on close.

    Past ``max_sessions`` open sessions a page is told that the bench is full.
    """
    pn.config.exception_handler = report_failure
    if len(_DASHBOARDS) >= max_sessions:
        language = (pn.state.session_args or {}).get("lang", [b"en"])[-1].decode("utf-8", "replace")
        return pn.pane.Markdown(word("bench_full", language if language in LANGUAGES else "en", sessions=max_sessions))
    # The link's values are checked like the inputs' before the first run, so that a link costs one run.
    fields = {key: field for field, key in URL_FIELDS.items()}
    link = {
        fields[key]: values[-1].decode("utf-8", "replace")
        for key, values in (pn.state.session_args or {}).items()
        if key in fields and values
    }
    dashboard = Dashboard(state=BenchSession.from_link(link, names=URL_FIELDS))
    document = pn.state.curdoc
    _DASHBOARDS[document] = dashboard
    ALIVE.add(dashboard)
    if pn.state.location is not None:
        dashboard.link_to(pn.state.location)
    COLLECTOR.session_opened()
    pn.state.onload(COLLECTOR.session_ready)
    pn.state.on_session_destroyed(
        lambda _context: (dashboard.close(), _DASHBOARDS.pop(document, None), COLLECTOR.session_closed())
    )
    return dashboard
