"""The dashboard's state and logic, with no Panel import: tests drive it directly.

The server computes, the browser plays.  ``BenchSession`` holds what a user
has chosen (mode, parameters, playback speed, units), computes the whole run
(a manual bench a horizon ahead), and keeps the messages.  When a run replaces
another, the browser keeps what it showed of the previous one as its ghost
(``ghost``): it has those rows already.  The browser reveals the run at the playback speed and reports
to the session what it does (``play``, ``pause``, ``finish``, ``reset``) with
its playback time; an action (``act``) comes with the time it was taken at.

A bench action or a live change acts at the browser's present playback time:
the session resumes from a checkpoint of the run, acts, computes on, and
publishes the continuation (``keep_until`` is the time up to which the
browser keeps what it has).  For a live change it first asks the browser for
that time (``hold``; the browser stops revealing and answers ``held``).
Every parameter a user types is checked by the model first: a bad one gets a
message and is put back, and the last good run stays.  So is a mode or a
parameter the model refuses with the other choices (a rigid shaft under a mode
that starts in steady running).  Choosing a mode first sets the inputs its
scenario sets (``setups.mode_inputs``: the vibration's ripple), since the
inputs override a scenario's parameters.
"""

import bisect
import dataclasses
import io
import math

import param

from model import ModelInputError, Simulator, relay
from model.characteristic import CHOICES as CHARACTERISTICS
from model.characteristic import PAPER
from model.messages import joined
from model.parameters import check_parameters, is_live, make_parameters
from model.scenario import Event
from model.steady import characteristic

from ..i18n import message
from ..inputs import BY_KEY, PARAMETER_INPUTS, is_number
from ..modes import MANUAL, MODES
from .protocol import BENCH_ACTIONS, STATUSES
from .setups import (
    Inputs,
    check_input,
    mode_inputs,
    model_values,
    refusal,
    sample_interval,
    scenario_for,
    setup_inputs,
)

MANUAL_HORIZON = 60.0
"""How far [s] a manual run is computed ahead of the playback time."""
CHECKPOINT_INTERVAL = 10.0
"""Simulated time [s] between the checkpoints of a manual run, so that acting costs at most this much."""
CHARACTERISTIC_SPEED_RPM = 1000.0
"""Pump speed of the published characteristic; the steady torque scales with the pump speed squared."""


class BenchSession(Inputs):
    """One user's bench: choices, the computed run, the browser's playback, the messages."""

    status = param.Selector(
        default="ready", objects=list(STATUSES), constant=True, doc="The browser's playback, as it last reported it."
    )
    error = param.String(default="", doc="The last rejected input or request, as a Message; '' for none.")
    warnings = param.List(default=[], doc="Warnings of the run on show, as Messages.")
    revision = param.Integer(default=0, doc="Increments whenever the run is published anew.")
    hold = param.Integer(default=0, doc="Increments to ask the browser to hold and report its playback time.")
    cue = param.Dict(default={"seq": 0}, doc="Asks the browser to play until a time: {seq, until, restart}.")

    def __init__(self, **params):
        # The mode's own inputs where not given: a link to the vibration mode gives its ripple.
        mode = params.get("mode", BY_KEY["mode"].initial)
        super().__init__(**{**(mode_inputs(mode) if mode in MODES else {}), **params})
        self._setting_up = False
        self._good = {field: getattr(self, field) for field in (*PARAMETER_INPUTS, "playback", "mode")}
        self._user_events = []
        self._pending = set()
        self._result = (None, None)
        self.time = 0.0
        self.ghost = False
        self.keep_until = None
        self._recompute(keep_ghost=False, status="finished", time=None)

    # --- what is shown --------------------------------------------------

    @property
    def scenario(self):
        return scenario_for(self.mode)

    @property
    def is_manual(self):
        return self.mode == MANUAL

    @property
    def run(self):
        """The computed run, a model Result: to the end, or a manual bench to its horizon."""
        # Built once per published run: the run changes only with a new revision.
        if self._result[0] != self.revision:
            self._result = (self.revision, self._simulator.result())
        return self._result[1]

    @property
    def computed_until(self):
        return self._simulator.time

    @property
    def end_time(self):
        return self.scenario.duration

    @property
    def user_actions(self):
        """How many bench actions and live changes of this session the run holds."""
        return len(self._user_events)

    @property
    def plug_temperature(self):
        return self._simulator.params.plug_temperature

    @property
    def has_current(self):
        """Whether the motor has a stator current: the constant-torque motor has no circuit (``motor_current_A``
        is NaN while it runs)."""
        return self._simulator.params.motor_model != "constant"

    @property
    def trip_current(self):
        """The least steady motor current [A] that trips the overload relay; None while the relay watches none
        (off, or no current to watch)."""
        params = self._simulator.params
        if params.relay_class == "off" or not self.has_current:
            return None
        return relay.trip_current(params.relay_current)

    def model_parameters(self, inputs=None):
        """The chosen values, ``inputs`` (``{input: value}``) in the place of theirs, as model parameters (fill as
        a fraction)."""
        return model_values({**{field: getattr(self, field) for field in PARAMETER_INPUTS}, **(inputs or {})})

    def shown_run(self):
        """The run as far as the browser has played it: all of it once finished."""
        run = self.run
        if self.status == "finished" and not self.is_manual:
            return run
        return run.until(self.time)

    def csv(self):
        """The run as far as it has been played, as CSV text in the model's schema."""
        buffer = io.StringIO()
        self.shown_run().to_csv(buffer)
        return buffer.getvalue()

    def csv_filename(self):
        return f"{self.mode}-run.csv"

    def steady_curves(self, slips=None):
        """Torque against slip at the present fill and ``CHARACTERISTIC_SPEED_RPM`` pump speed, with the chosen
        characteristic (``torque_Nm``) and, to compare, the other (``compared_torque_Nm``: the first table
        beside the paper's loop, the paper's beside a table); ``names`` are the two characteristics'."""
        params = self._simulator.params
        other = CHARACTERISTICS[1] if params.characteristic == PAPER else PAPER
        curve = characteristic(params, pump_speed_rpm=CHARACTERISTIC_SPEED_RPM, fill=params.fill, slips=slips)
        compared = characteristic(
            make_parameters(params, characteristic=other),
            pump_speed_rpm=CHARACTERISTIC_SPEED_RPM,
            fill=params.fill,
            slips=slips,
        )
        return {**curve, "compared_torque_Nm": compared["torque_Nm"], "names": (params.characteristic, other)}

    # --- runs -------------------------------------------------------------

    def scenario_with_actions(self):
        """The mode's scenario with this session's bench actions replayed at their times."""
        base = self.scenario
        events = sorted((*base.events, *self._user_events), key=lambda event: event.time)
        return dataclasses.replace(base, events=tuple(events))

    def _horizon(self, time):
        return min(time + MANUAL_HORIZON, self.end_time) if self.is_manual else self.end_time

    def _compute_to(self, until):
        """Advance the run to ``until``, with a checkpoint at every scenario event and manual grid point."""
        simulator = self._simulator
        grid = CHECKPOINT_INTERVAL if self.is_manual else math.inf
        while not simulator.reached(until):
            stop = min(until, (math.floor(simulator.time / grid + 1e-9) + 1) * grid)
            upcoming = [event.time for event in simulator.pending_events if not simulator.reached(event.time)]
            stop = min(stop, *upcoming) if upcoming else stop
            simulator.advance(stop)
            self._checkpoints.append(simulator.checkpoint())

    def _new_simulator(self, inputs=None):
        """The mode's scenario, with this session's actions, at the chosen parameters (``inputs`` in the place of
        theirs), not yet run; a ModelInputError says why the model refuses them."""
        scenario, parameters = self.scenario_with_actions(), self.model_parameters(inputs)
        return Simulator(scenario, sample_interval=sample_interval(scenario, parameters), **parameters)

    def _sampled_as_chosen(self):
        """Whether the run is sampled as the present inputs would sample it: a ripple made faster wants finer."""
        return self._simulator.sample_interval == sample_interval(self.scenario, self.model_parameters())

    def _recompute(self, keep_ghost=True, status=None, time=None, simulator=None):
        """Run the scenario, with this session's actions, anew (on ``simulator``, a ``_new_simulator`` made
        already); publish it whole.

        ``status`` and ``time`` are where the browser is to show it: a scripted
        run finished (time None), a manual one paused at its present time.
        """
        simulator = simulator or self._new_simulator()
        self.ghost = keep_ghost and (self.status == "finished" or self.time > 0.0)
        self._simulator = simulator
        self.initial_bench = simulator.modes
        self._checkpoints = [simulator.checkpoint()]
        if self.is_manual and status == "finished":
            status, time = "paused", self.time if keep_ghost else 0.0
        self._compute_to(self._horizon(time or 0.0))
        self.time = self.end_time if time is None else time
        self._set_status(status)
        self._publish(keep_until=None)

    def _publish(self, keep_until):
        self._pending = set()
        self.keep_until = keep_until
        self.param.update(warnings=list(self._simulator.warnings), revision=self.revision + 1)

    def _continue_from(self, time, action, values=None):
        """Act at ``time`` on the run as computed, and compute on from there.

        A rejected action (a fill set once the plug has melted) leaves the run as it was, with a message.
        """
        values = values or {}
        until = max(self._horizon(time), self.computed_until)
        index = bisect.bisect_right([checkpoint.time for checkpoint in self._checkpoints], time) - 1
        self._simulator.restore(self._checkpoints[index])
        del self._checkpoints[index + 1 :]
        self._simulator.advance(time)
        try:
            self._simulator.apply(action, **values)
        except ModelInputError as error:
            self.error = error.message
        else:
            self._user_events.append(Event(time, action, dict(values)))
            self.error = ""
        self._checkpoints.append(self._simulator.checkpoint())
        self._compute_to(until)
        self.time = time
        self._publish(keep_until=time)

    def _set_status(self, status):
        with param.edit_constant(self):
            self.status = status

    def _playback_time(self, time):
        """A reported playback time, checked: a number inside the run computed so far."""
        if not is_number(time) or not 0.0 <= time <= self.computed_until + 1e-9:
            raise ModelInputError(message("bench.playback_time_outside", time=time, computed_s=self.computed_until))
        return float(time)

    # --- what the browser reports -----------------------------------------

    def play(self, time):
        """The browser plays from ``time``; from the start, without the actions taken, if it had finished."""
        time = self._playback_time(time)
        restart = self.status == "finished"
        if restart and self._user_events:
            self._user_events = []
            self._recompute(keep_ghost=False, status="playing", time=0.0)
            return
        self.time = 0.0 if restart else time
        self._set_status("playing")

    def set_up(self, mode, **settings):
        """``mode`` with every model parameter at the mode's value (``setups.setup_inputs``) but ``settings`` (how
        a lesson starts)."""
        self._setting_up = True
        try:
            self.param.update(mode=mode, **setup_inputs(mode, settings))
        finally:
            self._setting_up = False

    def play_until(self, until, restart=False):
        """Ask the browser to play (from the start if ``restart``) and pause at ``until`` [s] (None: the end)."""
        self.cue = {"seq": self.cue["seq"] + 1, "until": until, "restart": restart}

    def pause(self, time):
        self.time = self._playback_time(time)
        self._set_status("paused")

    def finish(self):
        """The browser played to the end of the run."""
        self.time = self.computed_until
        self._set_status("finished")

    def reset(self):
        """Back to t = 0 with the present parameters, forgetting the bench actions."""
        self.time = 0.0
        if self._user_events:
            self._user_events = []
            self._recompute(keep_ghost=False, status="ready", time=0.0)
        else:
            self._set_status("ready")

    def show_from_start(self):
        """The run not played yet: the page shows the bench at t = 0 (a lesson's intro)."""
        self._user_events = []
        self.time = 0.0
        self._recompute(keep_ghost=False, status="ready", time=0.0)

    def act(self, action, time):
        """A bench action (motor, clutch, brake) at playback time ``time``."""
        if action not in BENCH_ACTIONS:
            self.error = message("bench.unknown_action", action=action)
            return
        if self.status == "finished":
            self.error = message("bench.run_finished")
            return
        try:
            time = self._playback_time(time)
        except ModelInputError as error:
            self.error = error.message
            return
        self._continue_from(time, action)

    def extend(self, time):
        """The browser nears the end of a manual run's horizon: compute on."""
        time = self._playback_time(time)
        if not self.is_manual or self.computed_until >= self.end_time:
            return
        start = self.computed_until
        self._compute_to(self._horizon(time))
        self._publish(keep_until=start)

    def held(self, status, time):
        """The browser stopped revealing at ``time`` (asked to by ``hold``): apply the changes that wait."""
        if status not in STATUSES:
            self.error = message("bench.unknown_status", status=status)
            return
        time = self._playback_time(time)
        names, self._pending = self._pending, set()
        self.time = time
        self._set_status(status)
        if not names:
            self._publish(keep_until=time)
        elif status == "playing" and all(is_live(name) for name in names) and self._sampled_as_chosen():
            parameters = self.model_parameters()
            self._continue_from(time, "set", {name: parameters[name] for name in names})
        else:
            self._recompute(status="finished", time=None)

    # --- parameter changes ------------------------------------------------

    @param.depends(*PARAMETER_INPUTS, watch=True)
    def _on_parameter(self):
        changed = {
            field: getattr(self, field) for field in PARAMETER_INPUTS if getattr(self, field) != self._good[field]
        }
        if not changed:
            return
        problems = [message for field, value in changed.items() if (message := check_input(field, value))]
        simulator = None
        if not problems:
            try:
                if self.status == "playing" and all(is_live(BY_KEY[field].parameter) for field in changed):
                    # Only the coupling, set once, makes a set-up refusable: a live change needs no Simulator.
                    check_parameters(**self.model_parameters())
                else:
                    simulator = self._new_simulator()
            except ModelInputError as error:
                problems = [refusal(error, self.mode)]
        if problems:
            self.error = joined(problems)
            self.param.update(**{field: self._good[field] for field in changed})
            return
        self._good.update(changed)
        self.error = ""
        if self.status == "playing":
            # The browser plays on while this is computed: ask it where it is, act there (``held``).
            self._pending.update(BY_KEY[field].parameter for field in changed)
            self.hold += 1
        else:
            self._recompute(status="finished", time=None, simulator=simulator)

    @param.depends("playback", watch=True)
    def _on_playback(self):
        message = check_input("playback", self.playback)
        if message is None:
            self._good["playback"] = self.playback
            return
        self.error = message
        self.playback = self._good["playback"]

    @param.depends("mode", watch=True)
    def _on_mode(self):
        if self.mode == self._good["mode"]:
            return  # put back, below
        # The mode's own inputs first, as the inputs override its scenario's parameters; set_up gives them.
        inputs = {} if self._setting_up else mode_inputs(self.mode)
        kept, self._user_events = self._user_events, []
        try:
            simulator = self._new_simulator(inputs)
        except ModelInputError as error:
            self._user_events = kept
            self.error = refusal(error, self.mode)
            self.mode = self._good["mode"]
            return
        # Checked with the mode: the inputs that change with it (these, or set_up's) need no run of their own.
        self._good.update({field: getattr(self, field) for field in PARAMETER_INPUTS}, mode=self.mode, **inputs)
        self.param.update(**inputs)
        self.error = ""
        self.time = 0.0
        self._recompute(status="finished", time=None, simulator=simulator)

    @classmethod
    def from_link(cls, texts, names=None):
        """A session set up from a link's values ``{field: text}``, each checked as its input would be.

        The good values are used; the others keep their defaults and are told in one message, each named
        as in the link (``names`` maps a field to its key there).
        """
        names = names or {}
        values, problems = {}, []
        for field, text in texts.items():
            try:
                values[field] = BY_KEY[field].from_link(text, name=names.get(field, field))
            except ModelInputError as error:
                problems.append(error.message)
        mode = values.get("mode", BY_KEY["mode"].initial)
        inputs = setup_inputs(mode, {field: value for field, value in values.items() if field in PARAMETER_INPUTS})
        try:
            Simulator(scenario_for(mode), **model_values(inputs))
        except ModelInputError as error:
            problems.append(refusal(error, mode))
            values = {field: value for field, value in values.items() if field not in PARAMETER_INPUTS}
        session = cls(**values)
        if problems:
            session.error = message("link.unusable", problems=problems)
        return session
