"""Thin Panel views over ``BenchSession``: controls, the bench, messages, measured data."""

import html
import io
import logging
import weakref

import panel as pn
import param
from panel.io import unlocked

from model.importer import MAX_BYTES

from .bench_view import BenchView
from .collector import COLLECTOR
from .inputs import INPUTS
from .measured import MeasuredSession
from .state import BenchSession

# The upload widget is built only when a user opens the measured-data card, so its script must be on every page.
pn.extension("filedropper")
POLL_MS = 150
"""How often the workers of an upload or a fit are asked how they do [ms]."""
LOG = logging.getLogger("app")
_DASHBOARDS = weakref.WeakKeyDictionary()
"""Document -> its Dashboard, so that a failure can be told to the session it happened in."""
ALIVE = weakref.WeakSet()
"""Every Dashboard not yet freed, closed or not: /status counts them, so that a leak shows."""
URL_FIELDS = {spec.key: spec.link_key for spec in INPUTS}


class NumberInput(pn.widgets.FloatInput):
    """A typed number, sent at once: Panel otherwise holds every change back 50 ms to merge bursts."""

    _debounce = 0


class Choice(pn.widgets.Select):
    """A select whose choice is sent at once (see NumberInput)."""

    _debounce = 0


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
    return [box, Slider.from_param(parameter, name="", start=low, end=high, step=(high - low) / 200,
                                   show_value=False, margin=(0, 10, 8, 10))]


class Controls(pn.viewable.Viewer):
    """The sidebar: every input of ``inputs.INPUTS`` (mode, parameters, playback, units, presentation), download."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        s = self.state
        self.widgets = {spec.key: input_widgets(s, spec) for spec in INPUTS}
        self.download = pn.widgets.FileDownload(callback=lambda: io.StringIO(s.csv()), filename=s.csv_filename(),
                                                label="Download run (CSV)", button_type="light")
        s.param.watch(lambda _: setattr(self.download, "filename", s.csv_filename()), "mode")

    def __panel__(self):
        inputs = [widget for spec in INPUTS if not spec.buttons for widget in self.widgets[spec.key]]
        buttons = [widget for spec in INPUTS if spec.buttons for widget in self.widgets[spec.key]]
        return pn.Column(*inputs, pn.pane.Markdown("**Units and view**", margin=(10, 5, 0, 5)), *buttons,
                         self.download, width=310)


class MeasuredPanel(pn.viewable.Viewer):
    """Upload a recording, map its columns, align it, read the metrics, fit the model to it."""

    measured = param.ClassSelector(class_=MeasuredSession)

    def __init__(self, **params):
        super().__init__(**params)
        m = self.measured
        self.dropper = pn.widgets.FileDropper(name="Measured recording", accepted_filetypes=[".csv", ".txt"],
                                              max_file_size=f"{MAX_BYTES // 2**20}MB", multiple=False,
                                              sizing_mode="stretch_width")
        self.dropper.param.watch(self._on_upload, "value")
        self.file = pn.pane.Str(f"No recording yet ({m.limit_text}; nothing is stored on the server).",
                                sizing_mode="stretch_width")
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.mapping = pn.widgets.TextAreaInput.from_param(
            m.param.mapping, name="Column mapping, one SOURCE_COLUMN=channel per line", height=70,
            description="For example: Drehzahl T [U/min]=turbine_speed_rpm", sizing_mode="stretch_width")
        self.remap = pn.widgets.Button(name="Apply mapping", button_type="default")
        self.remap.on_click(lambda _: m.remap())
        self.offset = number_input(m.param.offset, "Time offset [s]", 0.05, width=150)
        self.align = pn.widgets.Button(name="Align automatically", button_type="default")
        self.align.on_click(lambda _: m.auto_align())
        self.table = pn.pane.DataFrame(None, sizing_mode="stretch_width", index=True)
        self.fit_names = pn.widgets.MultiChoice.from_param(m.param.fit_names, name="Parameters to fit")
        self.fit = pn.widgets.Button(name="Fit", button_type="primary")
        self.fit.on_click(lambda _: m.start_fit())
        self.cancel = pn.widgets.Button(name="Cancel fit", button_type="warning")
        self.cancel.on_click(lambda _: m.cancel_fit())
        self.apply = pn.widgets.Button(name="Apply fitted values", button_type="success", disabled=True)
        self.apply.on_click(lambda _: m.apply_fit())
        self.progress = pn.indicators.Progress(active=False, value=-1, width=200, visible=False)
        self.fit_text = pn.pane.Str("", sizing_mode="stretch_width")
        m.param.watch(self._on_recording, ["report", "filename", "reading"])
        m.param.watch(self._on_error, "error")
        m.param.watch(self._on_table, "table")
        m.param.watch(self._on_fit, ["fit_status", "fit_evaluations", "fit_message"])

    def _on_upload(self, event):
        for filename, data in (event.new or {}).items():
            self.measured.load(filename, data if isinstance(data, bytes) else str(data).encode("utf-8"))

    def _on_recording(self, *_):
        m = self.measured
        text = f"Reading {m.reading} ..." if m.reading else f"{m.filename}\n" + "\n".join(m.report)
        # Panel's Str pane renders its text as HTML, so names from the upload are escaped here.
        self.file.object = html.escape(text)

    def _on_error(self, *_):
        self.error.object = html.escape(self.measured.error)
        self.error.visible = bool(self.measured.error)

    def _on_table(self, *_):
        import pandas as pd

        rows = {channel: {"RMSE": row["rmse"], "max error": row["max_error"], "R²": row["r2"],
                          "samples": row["samples"]} for channel, row in self.measured.table.items()}
        self.table.object = pd.DataFrame.from_dict(rows, orient="index") if rows else None

    def _on_fit(self, *_):
        m = self.measured
        running = m.fit_status == "running"
        self.progress.visible = self.progress.active = running
        self.apply.disabled = m.fit_status != "done"
        if running:
            self.fit_text.object = f"fitting: {m.fit_evaluations} simulations"
        elif m.fit_status == "done":
            result = m.fit_result
            lines = [f"{line}   (was {result.initial[name]:.6g})" for name, line in zip(result.values, result.lines(),
                                                                                       strict=True)]
            lines += ["RMSE before -> after:"]
            lines += [f"  {c}: {result.before[c]['rmse']:.4g} -> {row['rmse']:.4g}" for c, row in result.after.items()]
            self.fit_text.object = html.escape("\n".join(lines))
        else:
            self.fit_text.object = html.escape(m.fit_message)

    def __panel__(self):
        return pn.Card(
            self.dropper, self.file, self.error, pn.Row(self.mapping, self.remap),
            pn.Row(self.offset, self.align), self.table,
            pn.Row(self.fit_names, self.fit, self.cancel, self.apply), self.progress, self.fit_text,
            title="Measured data", collapsed=False, sizing_mode="stretch_width")


class Dashboard(pn.viewable.Viewer):
    """The whole page: the server computes each run once, the browser plays it."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        params.setdefault("state", BenchSession())
        super().__init__(**params)
        s = self.state
        self.controls = Controls(state=s)
        self.bench = BenchView(state=s)
        self.measured = MeasuredSession(bench=s)
        # Built on demand: most sessions never upload, and the card's widgets cost page time and memory.
        self.open_measured = pn.widgets.Button(name="Measured data: upload, compare, fit", button_type="light")
        self.open_measured.on_click(self._show_measured_panel)
        self.measured_slot = pn.Column(self.open_measured, sizing_mode="stretch_width")
        self.measured.param.watch(self._on_measured, "revision")
        self.measured.param.watch(self._on_busy, "busy")
        self._poll_callback = None
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.warning = pn.pane.Alert("", alert_type="warning", visible=False, sizing_mode="stretch_width")
        s.param.watch(self._on_state, ["revision", "hold", "playback", "error", "warnings", "torque_unit",
                                       "speed_unit", "present", "mode"])
        self._on_messages()

    def _on_state(self, *events):
        # One watcher and one unlocked block, so that a change reaches the browser as one message.
        changed = {event.name for event in events}
        with unlocked():
            if "revision" in changed:
                self.bench.publish()
            if "hold" in changed:
                self.bench.ask_hold()
            if "playback" in changed:
                self.bench.set_speed()
            if changed & {"torque_unit", "speed_unit"}:
                self.bench.set_units()
            if changed & {"present", "mode"}:
                self.bench.set_presentation()
            if changed & {"error", "warnings"}:
                self._on_messages()

    def _show_measured_panel(self, *_):
        self.measured_slot.objects = [MeasuredPanel(measured=self.measured)]

    def _on_measured(self, *_):
        with unlocked():
            self.bench.show_measured(self.measured.overlay())

    def _on_busy(self, *_):
        if self.measured.busy and self._poll_callback is None:
            self._poll_callback = pn.state.add_periodic_callback(self._poll_workers, period=POLL_MS)
        elif not self.measured.busy:
            self._stop_polling()

    def _poll_workers(self):
        with unlocked():
            self.measured.poll()

    def _stop_polling(self):
        if self._poll_callback is not None:
            self._poll_callback.stop()
            self._poll_callback = None

    def _on_messages(self):
        s = self.state
        self.error.object = html.escape(s.error)
        self.error.visible = bool(s.error)
        self.warning.object = "<br>".join(html.escape(w) for w in s.warnings)
        self.warning.visible = bool(s.warnings)

    def close(self):
        """The session is closing: stop its workers and stop following them."""
        self.measured.stop()
        self._stop_polling()

    def link_to(self, location):
        """Keep the page's URL the link to this setup: every input's present value in its query."""
        def update(*events):
            location.update_query(**{URL_FIELDS[event.name]: event.new for event in events})

        self.state.param.watch(update, list(URL_FIELDS))
        # Once loaded, or the page's own query (an old link's labels, say) would overwrite it.
        pn.state.onload(lambda: location.update_query(**{key: getattr(self.state, field)
                                                          for field, key in URL_FIELDS.items()}))

    def __panel__(self):
        main = pn.Column(self.error, self.warning, self.bench, self.measured_slot, sizing_mode="stretch_width")
        header = pn.pane.Markdown("## Fluid-coupling test bench", margin=(0, 10))
        return pn.Column(header, pn.Row(self.controls, main, sizing_mode="stretch_width"),
                         sizing_mode="stretch_width")


def report_failure(exception):
    """Panel's exception handler: log the traceback, tell the session's user, let every session go on."""
    LOG.error("a callback of a session failed", exc_info=exception)
    dashboard = _DASHBOARDS.get(pn.state.curdoc)
    if dashboard is not None:
        dashboard.state.error = (f"Something went wrong on the server ({type(exception).__name__}); it has been "
                                 "logged. The last good run stays: change a control or reload the page.")


def create_app(max_sessions):
    """A new dashboard for one browser session, synced to its URL and cleaned up on close.

    Past ``max_sessions`` open sessions a page is told that the bench is full.
    """
    pn.config.exception_handler = report_failure
    if len(_DASHBOARDS) >= max_sessions:
        return pn.pane.Markdown(f"## The bench is full\n\nIts {max_sessions} sessions are all in use. "
                                "Please try again in a minute.")
    # The link's values are checked like the inputs' before the first run, so that a link costs one run.
    fields = {key: field for field, key in URL_FIELDS.items()}
    link = {fields[key]: values[-1].decode("utf-8", "replace")
            for key, values in (pn.state.session_args or {}).items() if key in fields and values}
    dashboard = Dashboard(state=BenchSession.from_link(link, names=URL_FIELDS))
    document = pn.state.curdoc
    _DASHBOARDS[document] = dashboard
    ALIVE.add(dashboard)
    if pn.state.location is not None:
        dashboard.link_to(pn.state.location)
    COLLECTOR.session_opened()
    pn.state.onload(COLLECTOR.session_ready)
    pn.state.on_session_destroyed(lambda _context: (dashboard.close(), _DASHBOARDS.pop(document, None),
                                                    COLLECTOR.session_closed()))
    return dashboard
