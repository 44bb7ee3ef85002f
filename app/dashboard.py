"""The whole page, one ``Dashboard`` per browser session: the sidebar, the bench, a lesson, measured data and
families of runs, the messages, and the link that mirrors the inputs."""

import html
import logging
import time
import weakref

import panel as pn
import param

from .bench.state import BenchSession
from .bench.transmissibility import Transmissibility, TransmissibilityFigure
from .bench.view import BenchView
from .compat import sent_together
from .design import SKIP_LINK_CSS, BenchDesign, LandmarkColumn, LandmarkRow, skip_link
from .families.state import Families
from .families.view import FamilyPanel
from .i18n import LANGUAGES, message, render, word
from .inputs import INPUTS
from .lessons.files import NO_LESSON, lessons
from .lessons.state import LessonSession
from .lessons.view import LessonPanel
from .measured.state import MeasuredSession
from .measured.view import MeasuredPanel
from .on_demand import session_extensions
from .serving.collector import COLLECTOR
from .widgets import Controls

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
PRESENTED_FONT = "24px"
"""The page's text and buttons on a projector, read from the back of a room (the bench's own: app/bench/js)."""
HEADING_CSS = "h1 { font-size: 1.5em; margin-block: 0.42em; }"
"""The page's title, its one level-1 heading, in the size of the level-2 heading it was (Panel's markdown.css)."""
DARK_TEXT_CSS = ":host .bk-btn { color: #000; }"
"""Black on Bootstrap's amber, 10:1, where its white was 2:1."""
SEED_KEY = "seed"
"""The link's key that fixes the order of the lessons' choices (a class shares one; a test fixes it)."""


def tool_toggle(label):
    """The button of a tool's card (measured data, families): pressed while its card is open."""
    return pn.widgets.Toggle(label=label, color="primary", variant="outline", margin=(4, 10))


def tool_slot():
    """Where a tool's card opens, built when first opened: most sessions never open one, and a card's widgets
    cost page time and memory.  Till then a spacer, as Bokeh warns of an empty layout."""
    return pn.Column(pn.Spacer(height=0, margin=0), sizing_mode="stretch_width", visible=False)


class Dashboard(pn.viewable.Viewer):
    """The whole page: the server computes each run once, the browser plays it."""

    state = param.ClassSelector(class_=BenchSession)
    lesson_seed = param.Integer(default=None, allow_None=True, doc="Shuffles the lessons' choices (None: at random).")

    def __init__(self, **params):
        params.setdefault("state", BenchSession())
        super().__init__(**params)
        s = self.state
        # Before the bench's view: a lesson in the link sets its mode, and the view then publishes one run.
        self.lesson = LessonSession(s, seed=self.lesson_seed)
        self.controls = Controls(state=s)
        self.bench = BenchView(state=s)
        self.lesson_panel = LessonPanel(
            lesson=self.lesson, language=s.language, need=self.bench.need, shown=self.bench.show_focus
        )
        self.lesson.param.watch(self._on_phases, "phases")
        self.lesson.param.watch(self._on_lesson_view, ["limit", "focus"])
        self.bench.set_lesson(self.lesson.limit, self.lesson.focus)
        self.measured = MeasuredSession(bench=s)
        self.open_measured = tool_toggle(word("dashboard.open_measured", s.language))
        self.open_measured.param.watch(self._show_measured_panel, "value")
        self.measured_slot = tool_slot()
        self.measured_panel = None
        self.measured.param.watch(self._on_measured, "revision")
        self.measured.param.watch(self._on_busy, "busy")
        self.families = Families(bench=s)
        self.open_families = tool_toggle(word("dashboard.open_families", s.language))
        self.open_families.param.watch(self._show_family_panel, "value")
        self.family_slot = tool_slot()
        self.family_panel = None
        self.families.param.watch(self._on_busy, "busy")
        self._poll_callback = None
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.warning = pn.pane.Alert("", alert_type="warning", visible=False, sizing_mode="stretch_width")
        # The page's first Tab stop, out of sight until then, and its one level-1 heading, sized as an h2 was.
        self.skip = pn.pane.HTML(
            skip_link(word("dashboard.skip_to_bench", s.language)), margin=0, stylesheets=[SKIP_LINK_CSS]
        )
        self.header = pn.pane.Markdown(
            f"# {word('dashboard.title', s.language)}",
            disable_anchors=True,
            margin=(0, 10),
            styles={"color": "white"},
            stylesheets=[HEADING_CSS],
        )
        # Folds the inputs away, in the browser alone: on a tablet or a projector the plots take the width.
        unfolded = s.present != "1"
        self.sidebar = LandmarkColumn(
            self.controls, margin=(0, 0, 0, 5), visible=unfolded, html_attributes=self._inputs_landmark(s.language)
        )
        self.fold = pn.widgets.Toggle(
            label=word("dashboard.inputs_toggle", s.language), value=unfolded, width=110, margin=(8, 10), color="light"
        )
        self.fold.jslink(self.sidebar, value="visible")
        # The landing page is the instrument; this points a newcomer at what it teaches.
        self.start_lesson = pn.widgets.Button(
            label=word("dashboard.start_lesson", s.language),
            color="warning",
            margin=(8, 10),
            visible=s.lesson == NO_LESSON,
            stylesheets=[DARK_TEXT_CSS],
        )
        self.start_lesson.on_click(lambda _: setattr(s, "lesson", lessons()[0].name))
        s.param.watch(lambda event: setattr(self.start_lesson, "visible", event.new == NO_LESSON), "lesson")
        # Before the page's own watcher, so that a run's new curves go to the browser with the run.
        self.transmissibility = Transmissibility(bench=s)
        self.transmissibility_slot = tool_slot()
        self.transmissibility_plot = None
        self._transmissibility_drawn = None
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
        self.bar = LandmarkRow(
            self.skip,
            self.fold,
            self.header,
            self.start_lesson,
            sizing_mode="stretch_width",
            margin=0,
            styles={"background": "#2f4f6f", "color": "white", "align-items": "center", "--bench-focus-color": "#fff"},
            html_attributes={"role": "banner"},
        )
        self.tools = pn.Row(self.open_measured, self.open_families, margin=0)
        self.main = LandmarkColumn(
            self.error,
            self.warning,
            self.lesson_panel,
            # The tools open their cards here, between their buttons and the bench.
            self.tools,
            self.measured_slot,
            self.family_slot,
            self.bench,
            self.transmissibility_slot,
            sizing_mode="stretch_width",
            html_attributes={"role": "main"},
        )
        self._set_presentation()
        self._on_messages()
        self._show_transmissibility()

    def _on_state(self, *events):
        # One watcher and one sent_together block, so that a change reaches the browser as one message.
        changed = {event.name for event in events}
        with sent_together():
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
            if "present" in changed:
                self.fold.value = self.state.present != "1"
                self._set_presentation()
            if "language" in changed:
                self._set_language()
            if changed & {"error", "warnings", "language"}:
                self._on_messages()
            if changed & {"revision", "language", "torque_unit", "speed_unit"}:
                self._show_transmissibility()

    def _show_transmissibility(self):
        """The transmissibility plot while its state shows it, built the first time: most sessions set no ripple."""
        t, s = self.transmissibility, self.state
        self.transmissibility_slot.visible = t.shown
        drawn = (t.revision, s.language, s.speed_unit, s.torque_unit)
        if not t.shown or drawn == self._transmissibility_drawn:
            return
        if self.transmissibility_plot is None:
            self.transmissibility_plot = TransmissibilityFigure()
            plot = pn.pane.Bokeh(self.transmissibility_plot.figure, sizing_mode="stretch_width")
            self.transmissibility_slot.objects = [plot]
        self.transmissibility_plot.draw(t, s.language, s.speed_unit, s.torque_unit)
        self._transmissibility_drawn = drawn

    def _set_language(self):
        language = self.state.language
        self.controls.relabel(language)
        self.bench.set_language()
        self.bench.show_phases(self.lesson.phases)
        self.lesson_panel.language = language
        self.header.object = f"# {word('dashboard.title', language)}"
        self.skip.object = skip_link(word("dashboard.skip_to_bench", language))
        self.sidebar.html_attributes = self._inputs_landmark(language)
        self.open_measured.label = word("dashboard.open_measured", language)
        self.open_families.label = word("dashboard.open_families", language)
        self.fold.label = word("dashboard.inputs_toggle", language)
        self.start_lesson.label = word("dashboard.start_lesson", language)
        for panel in (self.measured_panel, self.family_panel):
            if panel is not None:
                panel.language = language

    @staticmethod
    def _inputs_landmark(language):
        return {"role": "form", "aria-label": word("dashboard.inputs_landmark", language)}

    def _on_lesson_view(self, *_):
        with sent_together():
            self.bench.set_lesson(self.lesson.limit, self.lesson.focus)

    def _on_phases(self, *_):
        with sent_together():
            self.bench.show_phases(self.lesson.phases)

    def _show_measured_panel(self, event):
        self.measured_slot.visible = event.new
        if event.new:
            self.bench.need("filedropper", self._build_measured_panel)

    def _build_measured_panel(self):
        if self.measured_panel is None:  # a second click while the page loaded the upload's scripts
            self.measured_panel = MeasuredPanel(measured=self.measured, language=self.state.language)
            self.measured_slot.objects = [self.measured_panel]

    def _show_family_panel(self, event):
        self.family_slot.visible = event.new
        if event.new and self.family_panel is None:
            self.family_panel = FamilyPanel(families=self.families, language=self.state.language)
            self.family_slot.objects = [self.family_panel]

    def _on_measured(self, *_):
        with sent_together():
            self.bench.show_measured(self.measured.overlay())

    def _on_busy(self, *_):
        busy = self.measured.busy or self.families.busy
        if busy and self._poll_callback is None:
            self._poll_callback = pn.state.add_periodic_callback(self._poll_workers, period=POLL_MS)
        elif not busy:
            self._stop_polling()

    def _poll_workers(self):
        with sent_together():
            for session in (self.measured, self.families):
                if session.busy:
                    session.poll()

    def _stop_polling(self):
        if self._poll_callback is not None:
            self._poll_callback.stop()
            self._poll_callback = None

    def _on_messages(self):
        s = self.state
        say = lambda text: html.escape(render(text, s.language))  # noqa: E731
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

    def _set_presentation(self):
        presenting = self.state.present == "1"
        # The projector's room goes to the bench and its plots; an open card stays open.
        self.tools.visible = not presenting
        # Custom properties cross the parts' shadow roots, where Bokeh's widgets take their size from them.
        size = PRESENTED_FONT if presenting else "inherit"
        for part in (self.fold, self.start_lesson, self.main):
            part.styles = {**part.styles, "font-size": size, "--bokeh-font-size": size}

    def __panel__(self):
        return pn.Column(
            self.bar,
            pn.Row(self.sidebar, self.main, sizing_mode="stretch_width"),
            sizing_mode="stretch_width",
            margin=0,
        )


def report_failure(exception):
    """Panel's exception handler: log the traceback, tell the session's user, let every session go on."""
    LOG.error("a callback of a session failed", exc_info=exception)
    dashboard = _DASHBOARDS.get(pn.state.curdoc)
    if dashboard is not None:
        dashboard.state.error = message("server.error", kind=type(exception).__name__)


def create_app(max_sessions):
    """A new dashboard for one browser session, synced to its URL and cleaned up on close.

    Past ``max_sessions`` open sessions a page is told that the bench is full.
    """
    pn.config.exception_handler = report_failure
    pn.config.design = BenchDesign
    session_extensions()
    if len(_DASHBOARDS) >= max_sessions:
        language = (pn.state.session_args or {}).get("lang", [b"en"])[-1].decode("utf-8", "replace")
        return pn.pane.Markdown(
            word("dashboard.bench_full", language if language in LANGUAGES else "en", sessions=max_sessions)
        )
    # The link's values are checked like the inputs' before the first run, so that a link costs one run.
    fields = {key: field for field, key in URL_FIELDS.items()}
    link = {
        fields[key]: values[-1].decode("utf-8", "replace")
        for key, values in (pn.state.session_args or {}).items()
        if key in fields and values
    }
    seed = (pn.state.session_args or {}).get(SEED_KEY, [b""])[-1].decode("utf-8", "replace")
    dashboard = Dashboard(
        state=BenchSession.from_link(link, names=URL_FIELDS),
        lesson_seed=int(seed) if seed.isdigit() and len(seed) <= 9 else None,
    )
    if seed and dashboard.lesson_seed is None:
        dashboard.state.error = message("dashboard.bad_seed", value=seed)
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
