"""The stepping simulator of the bench, and ``simulate`` which runs it to the end.

``Simulator`` holds the hybrid state of the bench (Fig. 4 of [1]) and
advances it with the compiled integrators of ``integrators``.  Scenario events
fire at their times; ``apply`` acts at the present time, the way a hand on
the bench would.  Every switch of the friction elements (stick, slip), the
fusible plug and the drain is an event located by the integrator.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import dataclasses
import functools
import math

import numpy as np

from . import bench, characteristic, integrators, relay, sensors, stability
from .bench import EV, OBS, M, P, S
from .coupling import circulating_area, fluid_kinetic_energy
from .errors import ModelInputError, ParameterError, StepError
from .messages import message
from .motor import synchronous_speed
from .parameters import coerce, fill_warning, is_live, make_parameters
from .results import Result
from .scenario import ACTIONS, NO_LOAD, Event, load_scenario
from .schema import RPM
from .steady import operating_point

METHODS = ("adaptive", "paper")
MAX_SAMPLE_INTERVAL = 10.0
MAX_STEP = 0.05
"""Largest adaptive step [s]: short enough that no stick or slip phase hides inside one step."""
FIRST_STEP = 1e-4
"""Adaptive step [s] at the start and after every discrete event, which may make the bench far stiffer."""
BASE_STEPS = 20_000
STEPS_PER_SECOND = 5_000
"""Step budget of one ``advance``: BASE_STEPS + STEPS_PER_SECOND per simulated second, about 100 times what
the published modes take; a bench stiffer than that (a time constant below about 50 us) is refused within
about a second instead of running for minutes."""
MAX_EVENTS = 5_000
"""Discrete events in one run beyond which the bench is taken to chatter between stick and slip."""
_STIFFNESS = {
    S.motor_speed: ("run.part_motor", "J_motor, Rr, motor_pole_pairs, motor_frequency", "run.advice_motor"),
    S.fluid_velocity: ("run.part_fluid", "Phi, L, fill", "run.advice_fluid"),
    S.pump_speed: ("run.part_pump_shaft", "J1", "run.advice_pump_shaft"),
    S.turbine_speed: ("run.part_turbine_shaft", "J2", "run.advice_turbine_shaft"),
    S.armature_speed: ("run.part_drive_shaft", "drive_stiffness, drive_damping, J_armature", "run.advice_drive_shaft"),
    S.flywheel_speed: (
        "run.part_driven_shaft",
        "driven_stiffness, driven_damping, J_flywheel",
        "run.advice_driven_shaft",
    ),
}
"""The state a stiff mode moves most -> the id of the part's name, the parameters that set its time constant,
the id of what to change."""
_EVENT_LABELS = {
    "clutch": ("event.clutch_locked", "event.clutch_slipping"),
    "brake": ("event.turbine_held", "event.turbine_turning"),
}


@functools.lru_cache(maxsize=256)
def _cached_step_limit(state, values, top_speed):
    """``stability.paper_step_limit`` [s] from the state packed in ``state`` (bytes of ``bench.STATE``) with the
    parameters ``values`` (``BenchParameters.as_dict`` items): a class starts the same scenarios again and
    again."""
    params = make_parameters(**dict(values))
    return stability.paper_step_limit(np.frombuffer(state).copy(), params, pack(params), top_speed)


@dataclasses.dataclass(frozen=True)
class Checkpoint:
    """The whole state of a Simulator at one time, to resume from (``Simulator.restore``)."""

    time: float
    y: np.ndarray
    m: np.ndarray
    armed: np.ndarray
    h: float
    next_sample: int
    queue: tuple
    params: object
    warnings: tuple
    events: int
    chunks: int
    steps: int


def pack(params):
    """The parameters as the float array the compiled bench reads (``bench.PACKED_PARAMETERS``).

    Parameters
    ----------
    params : BenchParameters
        Validated bench parameters; the selectors (motor model, relay class,
        coupling, shafts, characteristic) are coded as numbers, a table's points appended.

    Returns
    -------
    numpy.ndarray
        ``bench.N_PACKED`` floats, each in the parameter's own unit.
    """
    values = params.as_dict()
    values["motor_model"] = bench.MOTOR_CONSTANT if values["motor_model"] == "constant" else 0.0
    trip_class = values["relay_class"]
    values["relay_time_constant"] = bench.RELAY_OFF if trip_class == "off" else relay.time_constant(float(trip_class))
    values["coupling"] = bench.COUPLING_RIGID if values["coupling"] == "rigid" else 0.0
    values["shafts"] = bench.SHAFTS_COMPLIANT if values["shafts"] == "compliant" else 0.0
    table = characteristic.TABLES.get(values["characteristic"])
    packed = np.zeros(bench.N_PACKED)
    if table is None:
        values.update(characteristic=0.0, table_service_fill=1.0, table_fill_exponent=0.0, table_points=0)
    else:
        n = table.slip.size
        values.update(
            characteristic=bench.CHARACTERISTIC_TABLE,
            table_service_fill=table.service_fill,
            table_fill_exponent=table.fill_exponent,
            table_points=n,
        )
        packed[bench.TABLE_SLIPS : bench.TABLE_SLIPS + n] = table.slip
        packed[bench.TABLE_FACTORS : bench.TABLE_FACTORS + n] = table.capacity_factor
    packed[: bench.TABLE_SLIPS] = [float(values[name]) for name in bench.PACKED_PARAMETERS]
    return packed


def steady_state(params, point):
    """The state (``bench.STATE``) of the bench at a steady operating ``point``, the clock at 0.

    Parameters
    ----------
    params : BenchParameters
        The bench parameters.
    point : dict
        As ``steady.operating_point`` gives: speeds [rad/s], ``fluid_velocity`` [m/s] and the meters'
        torques [N m], which set compliant shafts' twists.

    Returns
    -------
    numpy.ndarray
        The state, the oil at the ambient temperature, the clutch's and the brake's energies at 0.
    """
    y = np.zeros(bench.N_STATE)
    y[S.motor_speed] = y[S.armature_speed] = y[S.pump_speed] = point["motor_speed"]
    y[S.turbine_speed] = y[S.flywheel_speed] = point["turbine_speed"]
    y[S.fluid_velocity] = point["fluid_velocity"]
    y[S.fill] = 0.0 if params.coupling == "rigid" else params.fill
    y[S.oil_temperature] = params.ambient_temperature
    if params.shafts == "compliant":
        y[S.drive_twist] = point["pump_torque"] / params.drive_stiffness
        y[S.driven_twist] = point["turbine_torque"] / params.driven_stiffness
    return y


def _check_option(name, value, low, high):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low < value <= high:
        raise ModelInputError(message("api.option_out_of_range", name=name, low=low, high=high, value=value))
    return float(value)


class Simulator:
    """The bench, advanced step by step.

    The scenario's events fire at their times; ``apply`` acts at the present
    time, the way a hand on the bench would.

    Parameters
    ----------
    scenario : str, pathlib.Path, dict or Scenario
        A built-in name (``BUILTIN_NAMES``), a TOML path, a table as read from
        TOML, or a Scenario (``load_scenario``).
    method : {"adaptive", "paper"}, default "adaptive"
        ``"adaptive"``: error-controlled Dormand-Prince 5(4) with dense output;
        ``"paper"``: the explicit scheme of Eq. (18) of [1] with a fixed ``step``.
    sample_interval : float, default 0.01
        Spacing of the output rows [s], in (0, 10].
    rtol : float, default 1e-6
        Relative tolerance of the adaptive method [-], in (0, 0.1].
    atol : float, default 1e-8
        Absolute tolerance of the adaptive method [-], in (0, 1].
    step : float, default 1e-4
        Time step of the paper's scheme [s], in (0, 0.1] and at most its stability limit on the bench
        (``stability.paper_step_limit``).
    **parameters
        Bench parameters overriding the scenario's, each in its own unit
        (``python -m model params``).

    Raises
    ------
    ModelInputError
        For a bad scenario, option or parameter, naming it and its valid range; a ``StepError`` for a
        ``step`` above the paper's scheme's stability limit on the bench or on a parameter set its scenario
        gives.
    """

    def __init__(
        self, scenario, *, method="adaptive", sample_interval=0.01, rtol=1e-6, atol=1e-8, step=1e-4, **parameters
    ):
        self.scenario = load_scenario(scenario)
        if method not in METHODS:
            raise ModelInputError(message("api.unknown_method", methods=", ".join(METHODS), method=method))
        self.method = method
        self.sample_interval = _check_option("sample_interval", sample_interval, 0.0, MAX_SAMPLE_INTERVAL)
        self.rtol = _check_option("rtol", rtol, 0.0, 0.1)
        self.atol = _check_option("atol", atol, 0.0, 1.0)
        self.step = _check_option("step", step, 0.0, 0.1)
        self.params = make_parameters(self.scenario.parameters, **parameters)
        self._p = pack(self.params)
        self.warnings = []
        self.events = []
        self._rows = []
        self._next_sample = 1
        self._h = FIRST_STEP
        self._steps_left = BASE_STEPS
        self.steps = 0
        self.time = 0.0
        self._queue = list(self.scenario.events)
        self._y, self._m = self._initial_state()
        self._armed = np.zeros(bench.N_EVENTS, dtype=np.bool_)
        self._check_step(self.params)
        params = self.params
        for event in self._queue:
            if event.action == "set":
                params = make_parameters(params, **event.values)
                self._check_step(params)
        self._settle()
        self._warn_fill()
        self._rows.append(self._sample_now())

    def _step_limit(self, params):
        """The paper's scheme's stability limit [s] on the bench with ``params`` from the present state."""
        y = self._y.copy()
        if params.coupling != "rigid":
            y[S.fill] = params.fill  # the fill a ``set`` gives
        top_speed = max(
            synchronous_speed(params.motor_frequency, params.motor_pole_pairs),
            *np.abs(y[[S.motor_speed, S.pump_speed, S.turbine_speed]]),
        )
        return _cached_step_limit(y.tobytes(), tuple(params.as_dict().items()), top_speed)

    def _check_step(self, params):
        """Refuse the paper's ``step`` above its stability limit on the bench with ``params``."""
        if self.method != "paper":
            return
        limit = self._step_limit(params)
        if self.step > limit:
            raise StepError(message("api.step_unstable", step=self.step, limit=limit))

    def _initial_state(self):
        initial = self.scenario.initial
        m = np.zeros(len(bench.MODES), dtype=np.int64)
        m[M.motor_on] = initial.motor == "on"
        m[M.clutch_engaged] = initial.clutch == "engaged"
        m[M.brake_locked] = initial.brake == "locked"
        y = np.zeros(bench.N_STATE)
        if initial.steady:
            y = steady_state(self.params, operating_point(self.params, initial.brake))
        else:
            y[S.motor_speed] = (
                synchronous_speed(self.params.motor_frequency, self.params.motor_pole_pairs)
                if initial.motor_speed_rpm == NO_LOAD
                else initial.motor_speed_rpm / RPM
            )
            y[S.pump_speed] = y[S.armature_speed] = initial.pump_speed_rpm / RPM
            y[S.turbine_speed] = y[S.flywheel_speed] = initial.turbine_speed_rpm / RPM
            y[S.fluid_velocity] = initial.fluid_velocity_m_s
        temperature = initial.oil_temperature_C
        y[S.oil_temperature] = self.params.ambient_temperature if temperature is None else temperature
        y[S.fill] = self.params.fill
        if self.params.coupling == "rigid":
            if initial.steady or y[S.pump_speed] != y[S.turbine_speed] or y[S.fluid_velocity] != 0.0:
                raise ModelInputError(message("scenario.rigid_start"))
            y[S.fill] = 0.0  # a solid shaft holds no oil
        if initial.steady and bench.relay_on(self._p):
            # A bench in steady operation has run long enough for its relay to be warm.
            current = bench.motor_drive(y[S.motor_speed], self._p, m)[1]
            y[S.relay_heat] = (current / self.params.relay_current) ** 2
        return y, m

    # --- discrete logic -------------------------------------------------

    def _required_torques(self, clutch_slip=0, brake_slip=0):
        """Clutch and brake torques at the present state with the clutch and the brake stuck, or slipping as
        ``clutch_slip`` and ``brake_slip`` say."""
        m = self._m.copy()
        m[M.clutch_slip] = clutch_slip
        m[M.brake_slip] = brake_slip
        dydt = np.empty(bench.N_STATE)
        obs = np.empty(bench.N_OBS)
        bench.evaluate(self._y, self._p, m, dydt, obs)
        return obs[OBS.clutch_torque], obs[OBS.brake_torque]

    @property
    def _braked_speed(self):
        """The speed [rad/s] of the body the brake grips: the flywheel, which a rigid shaft joins to the turbine."""
        return self._y[S.flywheel_speed]

    def _settle(self):
        """Choose stick or slip for clutch and brake, and arm the events.

        An element slips in the direction of its relative speed; at zero
        relative speed it sticks if its capacity covers the torque that
        sticking requires, and otherwise slips in that torque's direction.
        """
        y, m = self._y, self._m
        # On a rigid shaft each element carries what the other passes: a turning brake sets the clutch's load.
        clutch_torque = self._required_torques(brake_slip=np.sign(self._braked_speed))[0]
        if m[M.clutch_engaged] == 0:
            m[M.clutch_slip] = 0
        elif y[S.motor_speed] != y[S.armature_speed]:
            m[M.clutch_slip] = np.sign(y[S.motor_speed] - y[S.armature_speed])
        else:
            m[M.clutch_slip] = 0 if abs(clutch_torque) <= self.params.clutch_capacity else np.sign(clutch_torque)
        if self._braked_speed != 0.0:
            m[M.brake_slip] = np.sign(self._braked_speed)
        else:
            brake_torque = self._required_torques(clutch_slip=m[M.clutch_slip])[1]
            capacity = bench.brake_capacity(self._p, m)
            m[M.brake_slip] = 0 if abs(brake_torque) <= capacity else np.sign(brake_torque)
        g = np.empty(bench.N_EVENTS)
        bench.event_values(y, self._p, m, g)
        slipping = {EV.clutch: m[M.clutch_engaged] == 1 and m[M.clutch_slip] != 0, EV.brake: m[M.brake_slip] != 0}
        for event in range(bench.N_EVENTS):
            # A slip that has just begun sits at zero relative speed; it may only end once it has grown.
            self._armed[event] = g[event] > 0.0 if slipping.get(event, False) else True

    def _log(self, action, label, source):
        self.events.append(
            {"time_s": self.time, "action": action, "label": label, "source": source, "modes": self.modes}
        )
        self._h = FIRST_STEP
        if len(self.events) > MAX_EVENTS:
            raise ModelInputError(message("run.chattering", events=MAX_EVENTS, time_s=self.time))

    def _snap_clutch(self):
        """Join the clutch's halves at its lock, sharing their momentum: the motor and the armature, with the
        pump where a rigid shaft joins it."""
        y, jm = self._y, self.params.J_motor
        joined = (S.armature_speed,) if self.params.shafts == "compliant" else (S.armature_speed, S.pump_speed)
        j1 = self.params.J_armature if self.params.shafts == "compliant" else self.params.J1
        w = (jm * y[S.motor_speed] + j1 * y[joined[0]]) / (jm + j1)
        y[S.energy_clutch_loss] += 0.5 * (jm * y[S.motor_speed] ** 2 + j1 * y[joined[0]] ** 2 - (jm + j1) * w * w)
        y[S.motor_speed] = w
        y[list(joined)] = w

    def _snap_turbine(self):
        """Stop the braked body at the brake's grip: the flywheel, with the turbine where a rigid shaft joins them."""
        y = self._y
        if self.params.shafts == "compliant":
            y[S.energy_brake] += 0.5 * self.params.J_flywheel * y[S.flywheel_speed] ** 2
            y[S.flywheel_speed] = 0.0
            return
        y[S.energy_brake] += 0.5 * self.params.J2 * y[S.turbine_speed] ** 2
        y[S.turbine_speed] = y[S.flywheel_speed] = 0.0

    def _fluid_energy(self, fill):
        return fluid_kinetic_energy(
            self._y[S.fluid_velocity], self.params.rho, circulating_area(self.params.A2, fill), self.params.Phi
        )

    def _on_bench_event(self, event):
        m = self._m
        name = bench.EVENTS[event]
        if event == EV.clutch:
            if m[M.clutch_slip] != 0:
                self._snap_clutch()
            self._settle()
            self._log(name, message(_EVENT_LABELS[name][int(m[M.clutch_slip] != 0)]), "bench")
        elif event == EV.brake:
            if m[M.brake_slip] != 0:
                self._snap_turbine()
            self._settle()
            self._log(name, message(_EVENT_LABELS[name][int(m[M.brake_slip] != 0)]), "bench")
        elif event == EV.plug:
            m[M.plug_melted] = 1
            self._settle()
            self._log("plug_melted", message("event.plug_melted"), "bench")
            self.warnings.append(message("run.plug_melted", time_s=self.time, oil_C=self._y[S.oil_temperature]))
        elif event == EV.drain:
            self._y[S.energy_hydraulic_loss] += self._fluid_energy(self._y[S.fill])
            self._y[S.fill] = 0.0
            m[M.drained] = 1
            self._settle()
            self._log("drained", message("event.drained"), "bench")
        else:
            current = bench.motor_drive(self._y[S.motor_speed], self._p, m)[1]
            m[M.motor_on] = 0
            m[M.relay_tripped] = 1
            self._settle()
            self._log("relay_tripped", message("event.relay_tripped"), "bench")
            self.warnings.append(
                message(
                    "run.relay_tripped",
                    relay_class=self.params.relay_class,
                    setting_A=self.params.relay_current,
                    time_s=self.time,
                    current_A=current,
                )
            )

    def _warn_fill(self):
        warning = fill_warning(self._y[S.fill])
        if warning and warning not in self.warnings:
            self.warnings.append(warning)

    def _set(self, values):
        checked = {}
        for name, value in values.items():
            checked[name] = coerce(name, value)
            if not is_live(name):
                raise ParameterError(message("api.not_live", name=name))
        params = make_parameters(self.params, **checked)
        self._check_step(params)
        if "fill" in checked:
            if self._m[M.plug_melted]:
                raise ParameterError(message("run.fill_after_melt"))
            y, old, new = self._y, self._y[S.fill], checked["fill"]
            if new > old:
                # Fresh oil joins at rest: the stream's momentum is shared, the rest is a mixing loss.
                before = self._fluid_energy(old)
                y[S.fluid_velocity] *= old / new
                y[S.energy_hydraulic_loss] += before - self._fluid_energy(new)
            else:
                y[S.energy_hydraulic_loss] += self._fluid_energy(old) - self._fluid_energy(new)
            y[S.fill] = new
        self.params = params
        self._p = pack(params)
        self._warn_fill()

    def apply(self, action, source="user", **values):
        """Carry out ``action`` at the present time.

        Parameters
        ----------
        action : str
            One of ``scenario.ACTIONS``: ``motor_on``, ``motor_off``,
            ``clutch_engage``, ``clutch_release``, ``brake_lock``,
            ``brake_release`` or ``set``.
        source : str, default "user"
            Who acted, recorded with the event (``"scenario"`` for a scenario's own).
        **values
            For ``set`` only: live parameters (``parameters.is_live``) and their
            new values, each in its own unit, such as ``brake_torque=10.0`` [N m].

        Raises
        ------
        ModelInputError
            For an unknown action, a bad value, or ``motor_on`` by a user while a
            tripped relay is still hot (the message says how long it needs), leaving
            the bench unchanged.
        """
        if action not in ACTIONS:
            raise ModelInputError(message("api.unknown_action", action=action, actions=", ".join(ACTIONS)))
        if action != "set" and values:
            raise ModelInputError(message("api.action_takes_no_values", action=action, names=", ".join(values)))
        if action == "set" and not values:
            raise ModelInputError(message("api.set_needs_values"))
        m = self._m
        if action == "set":
            self._set(values)
        elif action in ("motor_on", "motor_off"):
            hot = action == "motor_on" and m[M.relay_tripped] and self._relay_still_hot()
            if hot and source != "scenario":
                raise ModelInputError(hot)
            if hot:
                # The script presses "on" as a hand would; a tripped relay keeps the motor off.
                self.warnings.append(message("run.scripted_start_refused", time_s=self.time, reason=hot))
                self._log(action, message("event.motor_on_refused"), source)
                return
            if action == "motor_on":
                m[M.relay_tripped] = 0
            m[M.motor_on] = action == "motor_on"
        elif action in ("clutch_engage", "clutch_release"):
            m[M.clutch_engaged] = action == "clutch_engage"
        else:
            m[M.brake_locked] = action == "brake_lock"
        self._settle()
        self._log(action, Event(self.time, action, values).label, source)

    def _relay_still_hot(self):
        """Why a tripped relay cannot be reset yet, or None once it has cooled enough."""
        heat = self._y[S.relay_heat]
        if heat <= relay.RESET_LEVEL or not bench.relay_on(self._p):
            return None
        wait = self._p[P.relay_time_constant] * math.log(heat / relay.RESET_LEVEL)
        return message("run.relay_still_hot", wait_s=wait, relay_class=self.params.relay_class)

    # --- integration ----------------------------------------------------

    def _sample_now(self):
        row = np.empty(bench.N_STATE + bench.N_OBS)
        bench.record(self._y, self._p, self._m, row)
        return np.concatenate(([self.time], row))[None, :]

    def _integrate(self, t_end):
        """Integrate to ``t_end`` or to the first bench event; returns the event or -1."""
        first = self._next_sample
        last = math.floor(t_end / self.sample_interval + 1e-9)
        times = np.arange(first, last + 1) * self.sample_interval
        samples = np.empty((times.size, bench.N_STATE + bench.N_OBS))
        if self.method == "adaptive":
            status, t, h, n, event, steps = integrators.integrate_adaptive(
                self.time,
                self._y,
                t_end,
                self._h,
                self.rtol,
                self.atol,
                MAX_STEP,
                self._p,
                self._m,
                self._armed,
                times,
                samples,
                self._steps_left,
            )
            self._h = h
            self._steps_left -= steps
        else:
            status, t, h, n, event, steps = integrators.integrate_paper(
                self.time, self._y, t_end, self.step, self._p, self._m, self._armed, times, samples
            )
            if not np.all(np.isfinite(self._y)):
                # Beyond the operating points the limit covers: refuse the run rather than return NaN.
                raise StepError(message("api.step_unstable", step=self.step, limit=self._step_limit(self.params)))
        self.steps += steps
        if status == integrators.STATUS_DONE:
            t = t_end
        if n:
            self._rows.append(np.column_stack((times[:n], samples[:n])))
            self._next_sample = first + n
        self.time = t
        if status in (integrators.STATUS_STEP_UNDERFLOW, integrators.STATUS_STEP_BUDGET):
            raise ModelInputError(self._stiffness_message())
        return event

    def _stiffness_message(self):
        """Why the bench is too stiff to integrate now: its fastest mode (the Jacobian's largest eigenvalue),
        the part that mode moves most, its time constant and what to change."""
        parts = list(_STIFFNESS)
        obs = np.empty(bench.N_OBS)
        rates = np.empty(bench.N_STATE)
        bench.evaluate(self._y, self._p, self._m, rates, obs)
        jacobian = np.empty((len(parts), len(parts)))
        for column, index in enumerate(parts):
            nudged = self._y.copy()
            delta = 1e-6 * max(1.0, abs(nudged[index]))
            nudged[index] += delta
            nudged_rates = np.empty(bench.N_STATE)
            bench.evaluate(nudged, self._p, self._m, nudged_rates, obs)
            jacobian[:, column] = (nudged_rates[parts] - rates[parts]) / delta
        values, vectors = np.linalg.eig(np.nan_to_num(jacobian))
        fastest = int(np.argmax(np.abs(values)))
        moved = parts[int(np.argmax(np.abs(vectors[:, fastest])))]
        clutch_stuck = self._m[M.clutch_engaged] == 1 and self._m[M.clutch_slip] == 0
        if self.params.shafts == "compliant" and values[fastest].imag != 0.0:
            # A compliant shaft's mode swings the bodies either side of it: name the shaft, not a body.
            drive_side = (S.motor_speed, S.armature_speed, S.pump_speed)
            moved = S.armature_speed if moved in drive_side else S.flywheel_speed
        elif moved == S.pump_speed and clutch_stuck:
            moved = S.motor_speed  # a stuck clutch makes motor and pump one shaft, and the motor's slope its stiffness
        part, names, advice = _STIFFNESS[moved]
        if moved == S.motor_speed and self.params.motor_model == "constant":
            names, advice = "motor_torque, motor_frequency, motor_pole_pairs, J_motor", "run.advice_constant_motor"
        speed = abs(values[fastest])
        time_constant = (
            message("run.time_constant", seconds=1.0 / speed) if speed > 0.0 else message("run.no_time_constant")
        )
        return message(
            "run.too_stiff",
            time_s=self.time,
            part=message(part),
            time_constant=time_constant,
            names=names,
            advice=message(advice),
        )

    def _stop_time(self, until):
        """``until`` [s], or the sample it is within a clock's rounding of: that rounding must not drop the row
        it has reached."""
        nearest_sample = round(until / self.sample_interval) * self.sample_interval
        return nearest_sample if abs(until - nearest_sample) < 1e-9 * self.sample_interval else until

    def reached(self, time):
        """Whether the run has got to ``time``, as ``advance(time)`` takes it.

        Parameters
        ----------
        time : float
            Simulated time [s].

        Returns
        -------
        bool
            True once ``advance(time)`` would add no row.
        """
        return self.time >= self._stop_time(time)

    def advance(self, until):
        """Run to time ``until``, firing scenario events on the way.

        It stops at a sample ``until`` is within a clock's rounding of, so a caller's loop on the time must
        test ``reached``, not ``time < until``.

        Parameters
        ----------
        until : float
            Simulated time to stop at [s].

        Returns
        -------
        Result
            The rows added by this call, with every event and warning so far.

        Raises
        ------
        ModelInputError
            When the bench is too stiff to simulate or chatters, naming its fastest part and what to change.
        """
        until = self._stop_time(_check_option("until", until, -math.inf, math.inf))
        start = len(self._rows)
        self._steps_left = BASE_STEPS + int(STEPS_PER_SECOND * max(0.0, until - self.time))
        while True:
            while self._queue and self._queue[0].time <= self.time:
                event = self._queue.pop(0)
                self.apply(event.action, source="scenario", **event.values)
            if self.time >= until:
                break
            target = min(until, self._queue[0].time) if self._queue else until
            event = self._integrate(target)
            if event >= 0:
                self._on_bench_event(event)
        return self._result(start)

    def checkpoint(self):
        """The present state, from which ``restore`` resumes exactly as this run goes on.

        Returns
        -------
        Checkpoint
            The continuous and discrete state, the events still to come and the output so far.
        """
        return Checkpoint(
            self.time,
            self._y.copy(),
            self._m.copy(),
            self._armed.copy(),
            self._h,
            self._next_sample,
            tuple(self._queue),
            self.params,
            tuple(self.warnings),
            len(self.events),
            len(self._rows),
            self.steps,
        )

    def restore(self, checkpoint):
        """Go back to ``checkpoint``, taken earlier on this run; the rows, events and warnings after it go.

        Parameters
        ----------
        checkpoint : Checkpoint
            From ``checkpoint()`` on this simulator, at or before the present time.

        Raises
        ------
        ModelInputError
            When the checkpoint lies after the present time.
        """
        if checkpoint.time > self.time:
            raise ModelInputError(message("api.restore_later", checkpoint_s=checkpoint.time, time_s=self.time))
        self.time, self._h, self._next_sample, self.steps = (
            checkpoint.time,
            checkpoint.h,
            checkpoint.next_sample,
            checkpoint.steps,
        )
        self._y, self._m, self._armed = checkpoint.y.copy(), checkpoint.m.copy(), checkpoint.armed.copy()
        self._queue = list(checkpoint.queue)
        self.params = checkpoint.params
        self._p = pack(self.params)
        self.warnings = list(checkpoint.warnings)
        del self.events[checkpoint.events :]
        del self._rows[checkpoint.chunks :]

    def run(self, duration=None):
        """Run to the end of the scenario, or to ``duration``.

        Parameters
        ----------
        duration : float, optional
            Run length [s], in (0, 100000]; by default the scenario's.

        Returns
        -------
        Result
            Every row from t = 0, with the events and warnings.
        """
        duration = self.scenario.duration if duration is None else duration
        self.advance(_check_option("duration", duration, 0.0, 1e5))
        return self.result()

    def result(self):
        """Every row so far.

        Returns
        -------
        Result
            The rows from t = 0 to the present time, with the events and warnings.
        """
        return self._result(0)

    def _result(self, first_chunk, chunks=None):
        chunks = self._rows[first_chunk:] if chunks is None else chunks
        rows = np.concatenate(chunks) if chunks else np.empty((0, 1 + bench.N_STATE + bench.N_OBS))
        return Result(
            rows, self.params, scenario=self.scenario.name, events=list(self.events), warnings=list(self.warnings)
        )

    @property
    def pending_events(self):
        """The scenario's events still to come, in time order."""
        return tuple(self._queue)

    @property
    def state(self):
        """The present state as ``{column: value}`` in the schema's units."""
        return self._result(0, [self._sample_now()]).row(0)

    @property
    def modes(self):
        """The discrete state: ``{"motor_on", "clutch_engaged", "clutch_slip", ...}``."""
        return {name: int(value) for name, value in zip(bench.MODES, self._m, strict=True)}


def simulate(
    scenario,
    *,
    duration=None,
    method="adaptive",
    sample_interval=0.01,
    rtol=1e-6,
    atol=1e-8,
    step=1e-4,
    recorder=None,
    **parameters,
):
    """Run ``scenario`` to its end.

    Parameters
    ----------
    scenario : str, pathlib.Path, dict or Scenario
        A built-in name (``mode1`` ... ``mode4``, ``braking``, ``runup``,
        ``locked_start``), a TOML path, a table as read from TOML, or a Scenario.
    duration : float, optional
        Run length [s], in (0, 100000]; by default the scenario's.
    method : {"adaptive", "paper"}, default "adaptive"
        Integration method, as for ``Simulator``.
    sample_interval : float, default 0.01
        Spacing of the output rows [s].
    rtol : float, default 1e-6
        Relative tolerance of the adaptive method [-].
    atol : float, default 1e-8
        Absolute tolerance of the adaptive method [-].
    step : float, default 1e-4
        Time step of the paper's scheme [s].
    recorder : str or sensors.Recorder, optional
        Sample the run as this recorder's sensors would (``sensors.PRESETS``: ``"bench"``, ...);
        the run is then simulated at a tenth of its sample interval at most.
    **parameters
        Bench parameters overriding the scenario's, each in its own unit, such
        as ``fill=0.7`` [-] or ``brake_torque=20.0`` [N m]
        (``python -m model params`` lists them).

    Returns
    -------
    Result or importer.Recording
        The rows in the schema's columns, the events and the warnings; with a
        ``recorder``, what it records (``sensors.record``), as a measured run is.

    Raises
    ------
    ModelInputError
        For a bad scenario, option or parameter, naming it and its valid range.

    Examples
    --------
    >>> result = simulate("braking", fill=0.7)
    >>> frame = result.to_frame()  # a pandas DataFrame in schema order
    """
    if recorder is not None:
        recorder = sensors.as_recorder(recorder)
        sample_interval = min(sample_interval, recorder.sample_interval / sensors.OVERSAMPLING)
    simulator = Simulator(
        scenario, method=method, sample_interval=sample_interval, rtol=rtol, atol=atol, step=step, **parameters
    )
    result = simulator.run(duration)
    return result if recorder is None else sensors.record(result, recorder)
