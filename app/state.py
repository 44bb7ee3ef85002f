"""The dashboard's state and logic, with no Panel import: tests drive it directly.

``BenchSession`` holds what a user has chosen (mode, parameters, playback
speed, units), the run on show and the previous one (the ghost), and the
messages.  It owns a ``model.Simulator`` and moves it on in scaled real time
when ``tick`` is called; bench actions act on it at the present simulated
time.  Every parameter a user types is checked by the model first: a bad one
gets a message and is put back, and the last good run stays.
"""

import dataclasses
import functools
import io
import time

import param

from model import ModelInputError, Simulator, make_parameters
from model.parameters import describe, is_live
from model.scenario import Event, InitialState, Scenario, load_scenario
from model.steady import characteristic

MANUAL = "manual"
MODES = {"Mode 1": "mode1", "Mode 2": "mode2", "Mode 3": "mode3", "Mode 4": "mode4", "Braking": "braking",
         "Run-up": "runup", "Manual bench": MANUAL}
MANUAL_DURATION = 600.0
"""Longest manual session [s]."""
SAMPLE_INTERVAL = {"scripted": 0.01, MANUAL: 0.05}
PLAYBACK_RANGE = (0.1, 10.0)
BENCH_ACTIONS = ("motor_on", "motor_off", "clutch_engage", "clutch_release", "brake_lock", "brake_release")
MAX_TICK = 0.5
"""Longest wall-clock gap [s] one tick catches up; a stalled browser does not trigger a burst."""

FIELDS = {
    "fill_percent": ("fill", 100.0, "Oil fill", "%"),
    "J1": ("J1", 1.0, "J1", "kg m^2"),
    "J2": ("J2", 1.0, "J2", "kg m^2"),
    "L": ("L", 1.0, "Loss coefficient L", ""),
    "Phi": ("Phi", 1.0, "Inertance length Phi", "m"),
    "motor_model": ("motor_model", None, "Motor", ""),
    "motor_torque": ("motor_torque", 1.0, "Motor torque", "N m"),
    "brake_torque": ("brake_torque", 1.0, "Brake torque", "N m"),
}
"""Input -> (model parameter, input units per model unit, label, input unit)."""


def manual_scenario():
    """The bench at rest, motor off, clutch open, brake released, with no script."""
    return Scenario(MANUAL, MANUAL_DURATION, InitialState(), title="Manual bench",
                    description="Everything at rest; run the bench with its buttons.")


@functools.cache
def scenario_for(mode):
    """The scenario behind a mode label of ``MODES`` (scenarios are immutable, so one serves every session)."""
    name = MODES[mode]
    return manual_scenario() if name == MANUAL else load_scenario(name)


def _default(field):
    name, scale, _, _ = FIELDS[field]
    value = describe(name)["value"]
    return value if scale is None else value * scale


def _check_input(field, value):
    """A message if ``value`` is not a number inside the input's range, else None."""
    name, scale, label, unit = FIELDS[field]
    if scale is None:
        return None
    info = describe(name)
    low, high = info["min"] * scale, info["max"] * scale
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
        return f"{label} = {value!r} is outside its valid range [{low:g}, {high:g}] {unit}".rstrip()
    return None


class BenchSession(param.Parameterized):
    """One user's bench: choices, the run on show, the ghost, the messages."""

    mode = param.Selector(default="Braking", objects=list(MODES), doc="Operating mode of the paper, or Manual.")
    # Inputs are unbounded on purpose: the model checks them and answers with a message.
    fill_percent = param.Number(default=_default("fill_percent"), doc="Oil fill [%] of the working space.")
    J1 = param.Number(default=_default("J1"), doc="Pump-side inertia [kg m^2].")
    J2 = param.Number(default=_default("J2"), doc="Turbine-side inertia with flywheel [kg m^2].")
    L = param.Number(default=_default("L"), doc="Loss coefficient of the circulation, Eq. (9) [-].")
    Phi = param.Number(default=_default("Phi"), doc="Inertance length of the stream, Eq. (11) [m].")
    motor_model = param.Selector(default="induction", objects=["induction", "constant"], doc="Motor torque model.")
    motor_torque = param.Number(default=_default("motor_torque"), doc="Constant motor torque [N m].")
    brake_torque = param.Number(default=_default("brake_torque"), doc="Brake friction torque [N m].")
    playback = param.Number(default=1.0, doc="Playback speed [x real time], 0.1 to 10.")
    torque_unit = param.Selector(default="N m", objects=["N m", "daN m"], doc="Torque unit of the plots.")
    speed_unit = param.Selector(default="rpm", objects=["rpm", "rad/s"], doc="Speed unit of the plots.")

    status = param.Selector(default="ready", objects=["ready", "playing", "paused", "finished"], constant=True)
    error = param.String(default="", doc="The last rejected input, as a message.")
    warnings = param.List(default=[], doc="Warnings of the run on show.")
    revision = param.Integer(default=0, doc="Increments whenever the run on show is replaced.")
    bench = param.Dict(default={}, doc="Motor, clutch, brake and plug state now.")

    def __init__(self, clock=time.monotonic, **params):
        super().__init__(**params)
        self._clock = clock
        self._last_tick = None
        self._good = {field: getattr(self, field) for field in (*FIELDS, "playback")}
        self._user_events = []
        self.ghost = None
        self.simulator = None
        self._recompute(keep_ghost=False, keep_time=False)

    # --- what is shown --------------------------------------------------

    @property
    def scenario(self):
        return scenario_for(self.mode)

    @property
    def is_manual(self):
        return MODES[self.mode] == MANUAL

    @property
    def run(self):
        """The run on show so far, a model Result."""
        return self.simulator.result()

    @property
    def time(self):
        return self.simulator.time

    @property
    def end_time(self):
        return self.scenario.duration

    def model_parameters(self):
        """The chosen values as model parameters (fill as a fraction)."""
        values = {}
        for field, (name, scale, _, _) in FIELDS.items():
            value = getattr(self, field)
            values[name] = value if scale is None else value / scale
        return values

    def csv(self):
        """The run on show as CSV text in the model's schema."""
        buffer = io.StringIO()
        self.run.to_csv(buffer)
        return buffer.getvalue()

    def csv_filename(self):
        return f"{MODES[self.mode]}-run.csv"

    def characteristic(self, slips=None):
        """Torque against slip at the present fill and pump speed, and the operating point now."""
        state = self.simulator.state
        pump_rpm = state["pump_speed_rpm"]
        curve = characteristic(self.simulator.params, pump_speed_rpm=pump_rpm, fill=state["fill"], slips=slips)
        slip = state["slip"]
        point = {"slip": slip if slip == slip else 1.0, "torque_Nm": state["fluid_torque_Nm"]}
        return curve, point, pump_rpm

    # --- runs -------------------------------------------------------------

    def scenario_with_actions(self):
        """The mode's scenario with this session's bench actions replayed at their times."""
        base = self.scenario
        events = sorted((*base.events, *self._user_events), key=lambda event: event.time)
        return dataclasses.replace(base, events=tuple(events))

    def _new_simulator(self):
        interval = SAMPLE_INTERVAL[MANUAL] if self.is_manual else SAMPLE_INTERVAL["scripted"]
        return Simulator(self.scenario_with_actions(), sample_interval=interval, **self.model_parameters())

    def _show(self, simulator, status, keep_ghost=True):
        if keep_ghost and self.simulator is not None and len(self.simulator.result()) > 1:
            self.ghost = self.simulator.result()
        self.simulator = simulator
        self.param.update(warnings=list(simulator.warnings), bench=simulator.modes, revision=self.revision + 1)
        self._set_status(status)

    def _recompute(self, keep_ghost=True, keep_time=True):
        """Run the whole scenario at once; a manual run goes up to its present time (or stays at 0)."""
        until = self.end_time
        if self.is_manual:
            until = self.time if keep_time and self.simulator is not None else 0.0
        simulator = self._new_simulator()
        simulator.advance(until)
        self._show(simulator, "paused" if self.is_manual else "finished", keep_ghost)

    def _set_status(self, status):
        with param.edit_constant(self):
            self.status = status

    # --- playback -------------------------------------------------------

    def play(self):
        """Stream the run in scaled real time; from the start if it had finished."""
        if self.status == "playing":
            return
        if self.status == "finished":
            self._user_events = []
            self._show(self._new_simulator(), "ready", keep_ghost=False)
        self._last_tick = self._clock()
        self._set_status("playing")

    def pause(self):
        if self.status == "playing":
            self._set_status("paused")

    def reset(self):
        """Back to t = 0 with the present parameters, forgetting the bench actions."""
        self._user_events = []
        self._show(self._new_simulator(), "ready", keep_ghost=False)

    def tick(self):
        """Advance by the wall time since the last tick times the playback speed; returns the new rows."""
        if self.status != "playing":
            return None
        now = self._clock()
        elapsed = min(now - self._last_tick, MAX_TICK)
        self._last_tick = now
        target = min(self.time + elapsed * self.playback, self.end_time)
        try:
            chunk = self.simulator.advance(target)
        except ModelInputError as error:
            self.error = str(error)
            self._set_status("paused")
            return None
        if self.simulator.modes != self.bench:
            self.bench = self.simulator.modes
        if self.simulator.warnings != self.warnings:
            self.warnings = list(self.simulator.warnings)
        if self.time >= self.end_time:
            self._set_status("finished")
        return chunk

    def act(self, action):
        """A bench action (motor, clutch, brake) at the present simulated time."""
        if action not in BENCH_ACTIONS:
            self.error = f"unknown bench action {action!r}"
            return
        if self.status == "finished":
            self.error = "the run has finished: press Play to run it again, or Reset"
            return
        self.simulator.apply(action)
        self._user_events.append(Event(self.time, action))
        self.bench = self.simulator.modes
        self.error = ""

    # --- parameter changes ------------------------------------------------

    @param.depends(*FIELDS, watch=True)
    def _on_parameter(self):
        changed = {field: getattr(self, field) for field in FIELDS if getattr(self, field) != self._good[field]}
        if not changed:
            return
        problems = [message for field, value in changed.items() if (message := _check_input(field, value))]
        if not problems:
            try:
                make_parameters(**self.model_parameters())
            except ModelInputError as error:
                problems = [str(error)]
        if problems:
            self.error = "; ".join(problems)
            self.param.update(**{field: self._good[field] for field in changed})
            return
        self._good.update(changed)
        self.error = ""
        names = {FIELDS[field][0]: field for field in changed}
        if self.status == "playing" and all(is_live(name) for name in names):
            values = {name: self.model_parameters()[name] for name in names}
            self.simulator.apply("set", **values)
            self._user_events.append(Event(self.time, "set", values))
            self.warnings = list(self.simulator.warnings)
        else:
            self._recompute()

    @param.depends("playback", watch=True)
    def _on_playback(self):
        low, high = PLAYBACK_RANGE
        if isinstance(self.playback, (int, float)) and low <= self.playback <= high:
            self._good["playback"] = self.playback
            return
        self.error = f"Playback speed = {self.playback!r} is outside its valid range [{low:g}, {high:g}] x"
        self.playback = self._good["playback"]

    @param.depends("mode", watch=True)
    def _on_mode(self):
        self._user_events = []
        self.error = ""
        self._recompute(keep_time=False)

    def reject_url(self, values):
        """Called with URL values that could not be applied."""
        self.error = "The link holds values that could not be used: " + ", ".join(
            f"{name} = {value!r}" for name, value in values.items())
