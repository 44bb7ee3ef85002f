"""The bench on the page: playback, schematic and figures, drawn and played by the browser.

``BenchCanvas`` is the wire: a Panel ``JSComponent`` whose parameters are
what the server and the browser (``bench_view.js``) tell each other.
``BenchView`` connects it to a ``BenchSession``: it publishes each run once
(the rows after ``keep``, the events, the characteristic) and
hands the browser's requests to the session.
"""

from pathlib import Path

import numpy as np
import panel as pn
import param
from bokeh.models import ColumnDataSource
from panel.custom import JSComponent

from model import ModelInputError

from .. import asset
from ..i18n import message
from ..inputs import BY_KEY
from ..texts import BROWSER_WORDS
from .plots import BENCH_STATE, PLOTTED, PRESENTED, PRESENTED_ELSE, SENT, event_data, figures_spec, run_data
from .state import CHARACTERISTIC_SPEED_RPM, BenchSession


class BenchCanvas(JSComponent):
    """What the server and the browser say to each other about the bench on this page."""

    spec = param.String(doc="The figures as Bokeh JSON (app/bench/plots.py), the same for every page.")
    schematic = param.String(doc="The bench of Fig. 4 as SVG text.")
    run = param.ClassSelector(class_=ColumnDataSource, doc="The run's rows after directive['keep'], packed.")
    columns = param.List(default=list(SENT), doc="The columns ``run`` packs, in its order.")
    run_events = param.ClassSelector(class_=ColumnDataSource, doc="The run's bench events, the bench after each.")
    measured = param.ClassSelector(class_=ColumnDataSource, doc="A measured recording, aligned.")
    characteristic = param.ClassSelector(class_=ColumnDataSource, doc="Steady torque against slip.")
    directive = param.Dict(default={}, doc="How to show the run now published (revision, keep, status, ...).")
    hold = param.Integer(default=0, doc="Increments to ask the browser to hold and report its time.")
    ack = param.Integer(default=0, doc="The last request handled.")
    request = param.Dict(default={}, doc="The browser's request: kind, seq, time, ...")
    speed = param.Number(default=1.0, doc="Playback speed [x real time].")
    units = param.Dict(default={"speed": "rpm", "torque": "N m"})
    present = param.List(default=[], doc="The plots a projector shows: large fonts, thick lines; empty: off.")
    cue = param.Dict(default={"seq": 0}, doc="Play until a time: {seq, until, restart} (BenchSession.cue).")
    phases = param.Dict(default={"start_s": [], "end_s": [], "label": []}, doc="A lesson's phases, shaded.")
    words = param.Dict(default={}, doc="The page's words in its language, keyed by their English (texts.py).")

    _esm = Path(__file__).with_name("bench_view.js")
    # Plain JavaScript, so its own bundle: the page imports it by URL (and caches it) instead of compiling it
    # with Sucrase on every load.
    _bundle = _esm
    # Panel holds a browser's change back 50 ms by default to merge bursts; a request waits for its answer anyway.
    _debounce = 0

    def sources(self):
        return (self.run, self.run_events, self.measured, self.characteristic)

    def _get_model(self, doc, root=None, parent=None, comm=None):
        # The sources travel inside parameters, which Bokeh does not follow: the model's tags refer to them, so
        # that they join the document with it.
        model = super()._get_model(doc, root, parent, comm)
        model.tags = list(self.sources())
        return model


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
        self._characteristic_key = None
        self._characteristic_names = ()
        self.canvas.param.watch(self._on_request, "request")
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
        # One buffer, not one per column: each buffer is a websocket frame of its own, and each frame costs the
        # server a write and the page a message to decode.
        columns = run_data(run)
        canvas.run.data = {
            "packed": np.concatenate([np.asarray(columns[name][first:], dtype=float) for name in canvas.columns])
        }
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
        canvas.directive = {
            "revision": s.revision,
            "keep": keep,
            "status": s.status,
            "time": s.time,
            "ghost": s.ghost,
            "end": s.end_time,
            "manual": s.is_manual,
            "title": s.scenario.title,
            "user_actions": s.user_actions,
            "plug_temperature": s.plug_temperature,
            "brake_setting": params["brake_torque"],
            "characteristic_speed": CHARACTERISTIC_SPEED_RPM,
            "characteristic_names": self._named_characteristics(),
            "initial": {name: s.initial_bench[name] for name in BENCH_STATE},
        }

    def ask_hold(self):
        self.canvas.hold = self.state.hold

    def set_cue(self):
        self.canvas.cue = self.state.cue

    def _named_characteristics(self):
        return [BY_KEY["characteristic"].choices[name][self.state.language] for name in self._characteristic_names]

    def set_language(self):
        # The names first: the page redraws the characteristic's title when its words change.
        self.canvas.directive = {**self.canvas.directive, "characteristic_names": self._named_characteristics()}
        self.canvas.words = BROWSER_WORDS.get(self.state.language, {})

    def show_phases(self, phases):
        """Shade a lesson's ``phases`` ({start_s, end_s, label: {language: text}}) on the run's plots."""
        language = self.state.language
        self.canvas.phases = {
            "start_s": [phase["start_s"] for phase in phases],
            "end_s": [phase["end_s"] for phase in phases],
            "label": [phase["label"][language] for phase in phases],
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

    def _on_request(self, event):
        request = event.new or {}
        with pn.io.unlocked():
            try:
                self._dispatch(request)
            except ModelInputError as error:
                self.state.error = str(error)
            seq = request.get("seq")
            if isinstance(seq, int) and not isinstance(seq, bool):
                self.canvas.ack = seq

    def _dispatch(self, request):
        s = self.state
        kind, time = request.get("kind"), request.get("time")
        if kind == "play":
            s.play(time)
        elif kind == "pause":
            s.pause(time)
        elif kind == "reset":
            s.reset()
        elif kind == "finished":
            s.finish()
        elif kind == "act":
            s.act(request.get("action"), time)
        elif kind == "extend":
            s.extend(time)
        elif kind == "held":
            s.held(request.get("status"), time)
        else:
            raise ModelInputError(message("bench.unknown_request", kind=kind))

    def __panel__(self):
        return self.canvas
