"""The bench on the page: playback, schematic and figures, drawn and played by the browser.

``BenchCanvas`` is the wire: a Panel ``JSComponent`` whose parameters are what the page shows, and whose
messages are what the server and the browser code (``js/``, bundled in ``dist/bench.js``) tell each other
(``protocol``).  ``BenchView`` connects it to a ``BenchSession``: it publishes each run once (the rows after
``keep``, the events, the characteristic) and hands the page's requests to the session.
"""

from pathlib import Path

import numpy as np
import panel as pn
import param
from bokeh.models import ColumnDataSource
from panel.custom import JSComponent

from model import ModelInputError

from .. import asset
from ..compat import send_to_page, sent_together
from ..i18n import catalogue, template
from ..inputs import BY_KEY
from ..on_demand import OnDemand
from . import protocol
from .columns import BENCH_STATE, PLOTTED, PRESENTED, PRESENTED_ELSE, SENT, event_data, run_data
from .plots import figures_spec
from .state import CHARACTERISTIC_SPEED_RPM, BenchSession

HERE = Path(__file__).parent
TABLES = protocol.Tables(actions=list(protocol.BENCH_ACTIONS), columns=list(SENT))
PHASE_SHADES = ("#ffd54f", "#80cbc4", "#ef9a9a", "#b39ddb", "#a5d6a7")
"""The shades of a lesson's phases, in turn (amber, teal, red, violet, green: told apart also in grey)."""
PHASE_LABEL_Y_PX = (4, 20, 36)
"""Where a phase's label stands [px above the torques plot's bottom], in turn."""
PAGE_SECTIONS = ("page", "figures", "schematic", "event", "scenario_titles")
"""The catalogue's sections the page's script says by key (``BenchCanvas.words``)."""
PAGE_KEYS = ("dashboard.title", "format.decimal_mark")
"""And the keys of other sections it says: the browser tab's title, which pn.serve sets once, in English, and the
decimal mark of the numbers it writes."""


def page_words(language):
    """``{key: template}`` of what the page's script says, in ``language``; it fills the fields itself."""
    return {
        key: template(key, language)
        for key in catalogue(language)
        if key.split(".", 1)[0] in PAGE_SECTIONS or key in PAGE_KEYS
    }


class BenchCanvas(JSComponent):
    """What the page shows of the bench, and the messages about it (``protocol``)."""

    spec = param.String(doc="The figures as Bokeh JSON (app/bench/plots.py), the same for every page.")
    schematic = param.String(doc="The bench of Fig. 4 as SVG text.")
    tables = param.Dict(default=protocol.as_message(TABLES), constant=True, doc="protocol.Tables.")
    run = param.ClassSelector(class_=ColumnDataSource, doc="The run's rows after directive['keep'], packed.")
    run_events = param.ClassSelector(class_=ColumnDataSource, doc="The run's bench events, the bench after each.")
    measured = param.ClassSelector(class_=ColumnDataSource, doc="A measured recording, aligned.")
    characteristic = param.ClassSelector(class_=ColumnDataSource, doc="Steady torque against slip.")
    directive = param.Dict(default={}, doc="How to show the run now published (protocol.RunDirective).")
    speed = param.Number(default=1.0, doc="Playback speed [x real time].")
    units = param.Dict(default={"speed": "rpm", "torque": "N m"})
    present = param.List(default=[], doc="The plots a projector shows: large fonts, thick lines; empty: off.")
    phases = param.Dict(
        default={"start_s": [], "end_s": [], "label": [], "color": [], "label_y": []}, doc="A lesson's phases, shaded."
    )
    language = param.String(default="en", doc="The page's language, its catalogue's name: the page's lang.")
    words = param.Dict(default={}, doc="The page's words in its language, by catalogue key (page_words).")
    limit = param.Number(default=None, allow_None=True, doc="A lesson's: the run is not revealed past it [s].")
    focus = param.String(default="", doc="The column a lesson asks about: its line drawn on top, thicker.")
    extensions = param.Dict(default={}, doc="What the page is to load, by extension (protocol.ExtensionFiles).")

    # The sources (js/), bundled by esbuild into one module that the page imports by URL (and caches) instead
    # of compiling it on every load; `npm run build` writes it, and a test keeps it equal to its sources.
    _esm = HERE / "js" / "index.js"
    _bundle = HERE / "dist" / "bench.js"

    def send(self, command):
        """Send a ``protocol`` command (``Hold``, ``Cue``, ``Answered``) to the page."""
        send_to_page(self, protocol.as_message(command))

    def __init__(self, **params):
        super().__init__(**params)
        # Bokeh does not follow models inside a JSComponent's parameters, but it follows its model's tags: so
        # the sources join the document with it.
        self.tags = [self.run, self.run_events, self.measured, self.characteristic]


class BenchView(pn.viewable.Viewer):
    """The bench of one session on its page."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        self.canvas = BenchCanvas(
            spec=figures_spec(),
            schematic=asset("bench.svg").read_text(encoding="utf-8"),
            run=ColumnDataSource({"packed": []}, name="run_rows"),
            run_events=ColumnDataSource(event_data([]), name="run_events"),
            measured=ColumnDataSource(run_data(columns=PLOTTED), name="measured_rows"),
            characteristic=ColumnDataSource(
                {"slip": [], "torque_Nm": [], "compared_torque_Nm": []}, name="characteristic_rows"
            ),
            sizing_mode="stretch_width",
        )
        self.on_demand = OnDemand(publish=self._publish_extensions, fail=self._fail)
        self._characteristic_key = None
        self._characteristic_names = ()
        self.canvas.on_msg(self._on_request)
        self.publish()
        self.set_speed()
        self.set_units()
        self.set_presentation()
        self.set_language()

    def publish(self):
        """Send the run the session has just published."""
        s, canvas = self.state, self.canvas
        run = s.run
        keep = s.keep_until
        first = 0 if keep is None else int(np.searchsorted(run["time_s"], keep + 1e-9, side="right"))
        canvas.run.data = {"packed": protocol.pack_run(run_data(run), TABLES.columns, first)}
        canvas.run_events.data = event_data(run.events)
        params = run.parameters
        key = (params["fill"], params["L"], params["characteristic"])
        if key != self._characteristic_key:
            self._characteristic_key = key
            curves = s.steady_curves(slips=np.linspace(0.0, 1.0, 101))
            self._characteristic_names = curves["names"]
            # As lists, inside the JSON message: three buffers would be six more websocket frames.
            canvas.characteristic.data = {
                name: curves[name].tolist() for name in ("slip", "torque_Nm", "compared_torque_Nm")
            }
        directive = protocol.RunDirective(
            revision=s.revision,
            keep=keep,
            status=s.status,
            time=s.time,
            ghost=s.ghost,
            end=s.end_time,
            manual=s.is_manual,
            title=f"scenario_titles.{s.mode}",
            user_actions=s.user_actions,
            plug_temperature=s.plug_temperature,
            trip_current=s.trip_current,
            current_defined=s.has_current,
            brake_setting=params["brake_torque"],
            characteristic_speed=CHARACTERISTIC_SPEED_RPM,
            characteristic_names=self._named_characteristics(),
            initial={name: s.initial_bench[name] for name in BENCH_STATE},
        )
        canvas.directive = protocol.as_message(directive)

    def ask_hold(self):
        self.canvas.send(protocol.Hold())

    def set_cue(self):
        cue = self.state.cue
        self.canvas.send(protocol.Cue(until=cue["until"], restart=cue["restart"]))

    def _named_characteristics(self):
        return [BY_KEY["characteristic"].choices[name][self.state.language] for name in self._characteristic_names]

    def set_language(self):
        # The names first: the page redraws the characteristic's title when its words change.
        self.canvas.directive = {**self.canvas.directive, "characteristic_names": self._named_characteristics()}
        # The language before its words: the page sets its lang as it says them.
        self.canvas.language = self.state.language
        self.canvas.words = page_words(self.state.language)

    def set_lesson(self, limit, focus):
        """Reveal the run no further than ``limit`` [s] (a lesson's open question; None: to the end), and draw
        the line of column ``focus`` ("": none) above the others."""
        self.canvas.param.update(limit=limit, focus=focus)

    def show_focus(self):
        """Bring the plot of the line in focus into view, below the lesson's panel that asks about it."""
        self.canvas.send(protocol.ShowFocus())

    def show_phases(self, phases):
        """Shade a lesson's ``phases`` ({start_s, end_s, label: {language: text}}) on the run's plots."""
        language = self.state.language
        self.canvas.phases = {
            "start_s": [phase["start_s"] for phase in phases],
            "end_s": [phase["end_s"] for phase in phases],
            "label": [phase["label"][language] for phase in phases],
            # Each phase a shade of its own, and its label on the next of three lines: a short phase's label
            # would otherwise run into the next ones'.
            "color": [PHASE_SHADES[index % len(PHASE_SHADES)] for index in range(len(phases))],
            "label_y": [PHASE_LABEL_Y_PX[index % len(PHASE_LABEL_Y_PX)] for index in range(len(phases))],
        }

    def set_speed(self):
        self.canvas.speed = self.state.playback

    def set_units(self):
        self.canvas.units = {"speed": self.state.speed_unit, "torque": self.state.torque_unit}

    def set_presentation(self):
        s = self.state
        self.canvas.present = list(PRESENTED.get(s.mode, PRESENTED_ELSE)) if s.present == "1" else []

    def show_measured(self, columns):
        """Overlay a measured recording (schema columns, aligned), or clear it with None."""
        self.canvas.measured.data = run_data(columns, columns=PLOTTED)

    def need(self, extension, then):
        """Run ``then()`` once the page has loaded ``extension`` (``protocol.Extension``), now if it has."""
        self.on_demand.need(extension, then)

    def _publish_extensions(self, extensions):
        self.canvas.extensions = extensions

    def _fail(self, error):
        self.state.error = error

    def _on_request(self, event):
        data = event.data
        with sent_together():
            try:
                self._dispatch(protocol.parse_request(data))
            except ModelInputError as error:
                self.state.error = str(error)
            # After whatever run it made: the page lets a reveal it held for this request go on.
            request_id = data.get("id") if isinstance(data, dict) else None
            if isinstance(request_id, int) and not isinstance(request_id, bool):
                self.canvas.send(protocol.Answered(request_id))

    def _dispatch(self, request):
        s = self.state
        match request:
            case protocol.Play(time=time):
                s.play(time)
            case protocol.Pause(time=time):
                s.pause(time)
            case protocol.Reset():
                s.reset()
            case protocol.Finished():
                s.finish()
            case protocol.Act(action=action, time=time):
                s.act(action, time)
            case protocol.Extend(time=time):
                s.extend(time)
            case protocol.Held(status=status, time=time):
                s.held(status, time)
            case protocol.Loaded(name=name, failed=failed):
                self.on_demand.loaded(name, failed)

    def __panel__(self):
        return self.canvas
