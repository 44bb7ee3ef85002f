"""Scenarios: a bench set-up, its initial state and a timed list of actions.

A scenario is a TOML file::

    duration = 6.0                 # [s]
    [parameters]                   # optional overrides of the defaults
    brake_torque = 26.6
    [initial]
    motor = "on"                   # on | off
    clutch = "released"            # engaged | released
    brake = "locked"               # locked | released
    motor_speed_rpm = 1500.0       # speeds default to 0 (at rest); "no_load" is the
    #                              # motor's own speed with nothing to drive
    pump_speed_rpm = 0.0
    turbine_speed_rpm = 0.0
    fluid_velocity_m_s = 0.0       # optional
    oil_temperature_C = 25.0       # optional, default ambient_temperature
    # steady = true                # instead of speeds: start at the steady
    #                              # operating point (motor on, clutch engaged)
    [[events]]
    time = 1.0                     # [s], in time order
    action = "clutch_engage"
    [[events]]
    time = 3.0
    action = "set"                 # any other keys are live parameters
    brake_torque = 10.0

The built-in scenarios live beside this module in ``scenarios/``.
"""

import dataclasses
import math
import tomllib
from pathlib import Path

from .errors import ParameterError, ScenarioError
from .messages import message
from .parameters import coerce, is_live, make_parameters, parameter_names

ACTIONS = ("motor_on", "motor_off", "clutch_engage", "clutch_release", "brake_lock", "brake_release", "set")
BUILTIN_DIR = Path(__file__).with_name("scenarios")
BUILTIN_NAMES = ("mode1", "mode2", "mode3", "mode4", "braking", "runup", "locked_start", "vibration", "backwards")
MAX_DURATION = 3600.0
MAX_SPEED_RPM = 20000.0
NO_LOAD = "no_load"
"""``initial.motor_speed_rpm``: the speed the motor reaches with nothing to drive (its synchronous speed)."""

_INITIAL_SWITCHES = {"motor": ("on", "off"), "clutch": ("engaged", "released"), "brake": ("locked", "released")}
_INITIAL_NUMBERS = ("motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm", "fluid_velocity_m_s", "oil_temperature_C")
_TOP_LEVEL = ("name", "title", "description", "duration", "parameters", "initial", "events")


@dataclasses.dataclass(frozen=True)
class InitialState:
    """The bench at t = 0; speeds in rpm (``motor_speed_rpm`` may be ``NO_LOAD``), ``oil_temperature_C`` None
    for ambient."""

    motor: str = "off"
    clutch: str = "released"
    brake: str = "released"
    motor_speed_rpm: float | str = 0.0
    pump_speed_rpm: float = 0.0
    turbine_speed_rpm: float = 0.0
    fluid_velocity_m_s: float = 0.0
    oil_temperature_C: float | None = None
    steady: bool = False


@dataclasses.dataclass(frozen=True)
class Event:
    """An action at ``time`` [s]; ``values`` holds the parameters of a ``set``."""

    time: float
    action: str
    values: dict = dataclasses.field(default_factory=dict)

    @property
    def label(self):
        """The event as the logs and plots name it, a Message: ``"clutch engage"``, ``"set brake_torque = 10"``
        (the settings keep their identifiers in every language)."""
        if self.action == "set":
            changes = ", ".join(
                f"{name} = {value:g}" if isinstance(value, float) else f"{name} = {value}"
                for name, value in self.values.items()
            )
            return message("event.set", changes=changes)
        return message(f"event.{self.action}")


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A validated scenario; build one with ``parse_scenario`` or ``load_scenario``."""

    name: str
    duration: float
    initial: InitialState
    parameters: dict = dataclasses.field(default_factory=dict)
    events: tuple = ()
    title: str = ""
    description: str = ""


def _number(value, field, low, high, unit):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ScenarioError(message("scenario.not_a_number", field=field, low=low, high=high, unit=unit, value=value))
    if not low <= value <= high:
        raise ScenarioError(message("scenario.out_of_range", field=field, value=value, low=low, high=high, unit=unit))
    return float(value)


def _table(value, field):
    if not isinstance(value, dict):
        raise ScenarioError(message("scenario.not_a_table", field=field, value=value))
    return value


def _parse_initial(table):
    table = _table(table, "initial")
    known = (*_INITIAL_SWITCHES, *_INITIAL_NUMBERS, "steady")
    for key in table:
        if key not in known:
            raise ScenarioError(message("scenario.unknown_initial", key=key, known=", ".join(known)))
    values = {}
    for key, choices in _INITIAL_SWITCHES.items():
        value = table.get(key, InitialState.__dataclass_fields__[key].default)
        if value not in choices:
            choices = ", ".join(repr(choice) for choice in choices)
            raise ScenarioError(message("scenario.initial_choice", key=key, choices=choices, value=value))
        values[key] = value
    steady = table.get("steady", False)
    if not isinstance(steady, bool):
        raise ScenarioError(message("scenario.steady_not_boolean", value=steady))
    if steady:
        given = [key for key in _INITIAL_NUMBERS[:4] if key in table]
        if given:
            raise ScenarioError(message("scenario.steady_with_speed", key=given[0]))
        if values["motor"] != "on" or values["clutch"] != "engaged":
            raise ScenarioError(message("scenario.steady_needs_drive"))
    values["steady"] = steady
    for key in _INITIAL_NUMBERS[:3]:
        if key == "motor_speed_rpm" and table.get(key) == NO_LOAD:
            values[key] = NO_LOAD
        elif key in table:
            values[key] = _number(table[key], f"initial.{key}", -MAX_SPEED_RPM, MAX_SPEED_RPM, "rpm")
    if "fluid_velocity_m_s" in table:
        values["fluid_velocity_m_s"] = _number(
            table["fluid_velocity_m_s"], "initial.fluid_velocity_m_s", -100.0, 100.0, "m/s"
        )
    if "oil_temperature_C" in table:
        values["oil_temperature_C"] = _number(
            table["oil_temperature_C"], "initial.oil_temperature_C", -50.0, 300.0, "degC"
        )
    return InitialState(**values)


def _parse_parameters(table, field):
    values = {}
    for name, value in _table(table, field).items():
        try:
            values[name] = coerce(name, value)
        except ParameterError as error:
            raise ScenarioError(message("scenario.in_field", field=field, problem=error.message)) from None
    try:
        make_parameters(**values)
    except ParameterError as error:
        raise ScenarioError(message("scenario.in_field", field=field, problem=error.message)) from None
    return values


def _parse_event(table, index):
    field = f"events[{index}]"
    table = dict(_table(table, field))
    if "time" not in table:
        raise ScenarioError(message("scenario.time_missing", field=field))
    if "action" not in table:
        raise ScenarioError(message("scenario.action_missing", field=field, actions=", ".join(ACTIONS)))
    time = _number(table.pop("time"), f"{field}.time", 0.0, MAX_DURATION, "s")
    action = table.pop("action")
    if action not in ACTIONS:
        raise ScenarioError(message("scenario.unknown_action", field=field, action=action, actions=", ".join(ACTIONS)))
    if action != "set":
        if table:
            raise ScenarioError(
                message("scenario.action_takes_no_values", field=field, action=action, names=", ".join(table))
            )
        return Event(time, action)
    if not table:
        raise ScenarioError(message("scenario.set_needs_values", field=field))
    for name in table:
        if name in parameter_names() and not is_live(name):
            raise ScenarioError(message("scenario.not_live", field=field, name=name))
    return Event(time, action, _parse_parameters(table, field))


def parse_scenario(data, name="scenario"):
    """A Scenario from a table as read from TOML.

    Parameters
    ----------
    data : dict
        The scenario's fields: ``duration`` [s], ``[initial]``, optional
        ``[parameters]``, ``[[events]]`` (``time`` [s], ``action``), ``name``,
        ``title`` and ``description`` (module docstring).
    name : str, default "scenario"
        The name, unless ``data`` gives one.

    Returns
    -------
    Scenario
        The scenario, validated.

    Raises
    ------
    ScenarioError
        Naming the field and what is wrong, such as ``events[2].time``.
    """
    data = _table(data, "scenario")
    for key in data:
        if key not in _TOP_LEVEL:
            raise ScenarioError(message("scenario.unknown_field", key=key, known=", ".join(_TOP_LEVEL)))
    if "duration" not in data:
        raise ScenarioError(message("scenario.duration_missing"))
    duration = _number(data["duration"], "duration", 0.0, MAX_DURATION, "s")
    if duration <= 0.0:
        raise ScenarioError(message("scenario.duration_not_positive", most_s=MAX_DURATION))
    if "initial" not in data:
        raise ScenarioError(message("scenario.initial_missing"))
    initial = _parse_initial(data["initial"])
    parameters = _parse_parameters(data.get("parameters", {}), "parameters")
    raw_events = data.get("events", [])
    if not isinstance(raw_events, list):
        raise ScenarioError(message("scenario.events_not_a_list"))
    events = tuple(_parse_event(table, index) for index, table in enumerate(raw_events))
    for index in range(1, len(events)):
        if events[index].time < events[index - 1].time:
            raise ScenarioError(
                message(
                    "scenario.events_out_of_order",
                    index=index,
                    time_s=events[index].time,
                    previous=index - 1,
                    previous_s=events[index - 1].time,
                )
            )
    text = {key: data.get(key, "") for key in ("title", "description")}
    for key, value in text.items():
        if not isinstance(value, str):
            raise ScenarioError(message("scenario.not_text", key=key, value=value))
    scenario_name = data.get("name", name)
    if not isinstance(scenario_name, str):
        raise ScenarioError(message("scenario.not_text", key="name", value=scenario_name))
    return Scenario(scenario_name, duration, initial, parameters, events, **text)


def read_scenario_file(path):
    """The Scenario in a TOML file.

    Parameters
    ----------
    path : str or pathlib.Path
        A scenario file (module docstring); its stem names the scenario.

    Returns
    -------
    Scenario
        The scenario, validated.

    Raises
    ------
    ScenarioError
        When the file cannot be read, is not TOML or is not a valid scenario.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise ScenarioError(message("scenario.unreadable", path=str(path), reason=str(error))) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ScenarioError(message("scenario.not_toml", file=path.name, reason=str(error))) from None
    return parse_scenario(data, name=path.stem)


def load_scenario(source):
    """A Scenario from a built-in name, a TOML path, a table or a Scenario.

    Parameters
    ----------
    source : str, pathlib.Path, dict or Scenario
        A name of ``BUILTIN_NAMES``, a path ending in ``.toml``, a table as read
        from TOML, or a Scenario (returned as it is).

    Returns
    -------
    Scenario
        The scenario, validated.

    Raises
    ------
    ScenarioError
        For an unknown name or a bad file or table.

    Examples
    --------
    >>> load_scenario("mode2").title
    'Mode 2: clutch start with a free turbine'
    """
    if isinstance(source, Scenario):
        return source
    if isinstance(source, dict):
        return parse_scenario(source)
    if isinstance(source, str) and source in BUILTIN_NAMES:
        return read_scenario_file(BUILTIN_DIR / f"{source}.toml")
    if isinstance(source, (str, Path)) and Path(source).suffix == ".toml":
        return read_scenario_file(source)
    raise ScenarioError(message("scenario.unknown", source=source, builtins=", ".join(BUILTIN_NAMES)))
