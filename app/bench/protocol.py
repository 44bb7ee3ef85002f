"""What the bench's server side (``view.py``) and its browser code (``js/``) say to each other, defined once.

What the page shows is state, in ``BenchCanvas``'s parameters: the run (its rows packed by ``pack_run``), its
``RunDirective``, the units, the words.  What happens is a message: the page's requests
(``model.send_msg`` in the browser, ``parse_request`` here) and the server's commands (``Hold``, ``Cue``,
``Answered``, sent with ``compat.send_to_page``).  ``typescript()`` writes these definitions as the
TypeScript declarations that type-check the browser code (``js/messages.d.ts``, kept equal by a test), so
that the two sides cannot drift apart.

A request that holds the page's reveal (an action or a change while playing) carries an ``id``; the server
answers it with ``Answered(id)`` after publishing whatever run it made, so that the page lets the reveal go on
even when the request was refused and no new run came.
"""

import dataclasses
import functools
import types
import typing
from typing import Literal

import numpy as np

from model import ModelInputError

from ..i18n import message

Status = Literal["ready", "playing", "paused", "finished"]
Action = Literal["motor_on", "motor_off", "clutch_engage", "clutch_release", "brake_lock", "brake_release"]
Extension = Literal["katex", "filedropper"]
"""The Panel extensions a page loads only once a part of it needs them (``app/on_demand.py``)."""
STATUSES = typing.get_args(Status)
BENCH_ACTIONS = typing.get_args(Action)


# --- the page's requests -------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Play:
    """The page plays from ``time`` [s]."""

    kind: Literal["play"]
    time: float
    id: int | None = None


@dataclasses.dataclass(frozen=True)
class Pause:
    """The page paused at ``time`` [s]."""

    kind: Literal["pause"]
    time: float


@dataclasses.dataclass(frozen=True)
class Reset:
    """The page went back to t = 0."""

    kind: Literal["reset"]


@dataclasses.dataclass(frozen=True)
class Finished:
    """The page played the run to its end, ``time`` [s]."""

    kind: Literal["finished"]
    time: float


@dataclasses.dataclass(frozen=True)
class Act:
    """A bench button pressed at playback time ``time`` [s]."""

    kind: Literal["act"]
    action: Action
    time: float
    id: int | None = None


@dataclasses.dataclass(frozen=True)
class Extend:
    """A manual run's playback at ``time`` [s] nears the end of what was computed."""

    kind: Literal["extend"]
    time: float


@dataclasses.dataclass(frozen=True)
class Held:
    """The page holds its reveal at ``time`` [s], as ``Hold`` asked, in playback ``status``."""

    kind: Literal["held"]
    status: Status
    time: float
    id: int | None = None


@dataclasses.dataclass(frozen=True)
class Loaded:
    """The page loaded extension ``name``'s files, or ``failed`` at that URL (``BenchCanvas.extensions``)."""

    kind: Literal["loaded"]
    name: Extension
    failed: str | None = None


Request = Play | Pause | Reset | Finished | Act | Extend | Held | Loaded
REQUESTS = {typing.get_args(cls.__annotations__["kind"])[0]: cls for cls in typing.get_args(Request)}


# --- the server's commands -----------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Hold:
    """Hold the reveal where it is and tell the time (``Held``): changes wait to act there."""

    kind: Literal["hold"] = "hold"


@dataclasses.dataclass(frozen=True)
class Cue:
    """Play, from the start if ``restart``, and pause at ``until`` [s] (None: the end)."""

    until: float | None
    restart: bool
    kind: Literal["cue"] = "cue"


@dataclasses.dataclass(frozen=True)
class Answered:
    """The request ``id`` has been handled, and any run it made published."""

    id: int
    kind: Literal["answered"] = "answered"


@dataclasses.dataclass(frozen=True)
class ShowFocus:
    """A lesson's question or explanation is on show: bring the plot of the line in focus into view below it."""

    kind: Literal["show_focus"] = "show_focus"


Command = Hold | Cue | Answered | ShowFocus


# --- state ---------------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class RunDirective:
    """How to show the run now published (``BenchCanvas.directive``)."""

    revision: int
    keep: float | None
    """The page keeps its rows up to this time [s] and appends the run's after it; None: the run is whole."""
    status: Status
    time: float
    """Where the page is to show the run [s] (a whole run only)."""
    ghost: bool
    """Whether the run replaced on the page stays as a ghost."""
    end: float
    manual: bool
    title: str
    """The catalogue key of the run's title (``scenario_titles.MODE``), which the page says in its language."""
    user_actions: int
    plug_temperature: float
    trip_current: float | None
    """The least steady motor current [A] that trips the overload relay; None: the relay watches none."""
    current_defined: bool
    """Whether the run has a motor current (the constant-torque motor has none)."""
    brake_setting: float
    characteristic_speed: float
    """The pump speed of the characteristic's curve [rpm], which the page scales to the pump's speed now."""
    characteristic_names: list[str]
    initial: dict[str, float]
    """The bench's discrete state at t = 0 (``columns.BENCH_STATE``: 1 on, 0 off)."""


@dataclasses.dataclass(frozen=True)
class ExtensionFiles:
    """What the page loads for an extension (``BenchCanvas.extensions``), in order: URLs as Panel writes them."""

    scripts: list[str]
    styles: list[str]


@dataclasses.dataclass(frozen=True)
class Tables:
    """The page's fixed tables (``BenchCanvas.tables``); their words the page says by key (``words``)."""

    actions: list[Action]
    """The bench buttons, in their order (``page.actions.ACTION``)."""
    columns: list[str]
    """The columns ``pack_run`` packs, in its order."""


def as_message(message):
    """A command or a state as the plain dict the page receives."""
    return dataclasses.asdict(message)


def pack_run(columns, names, first=0):
    """The run's ``columns`` ``names`` from row ``first`` on, one column after another, as one float array.

    One buffer, not one per column: each buffer is a websocket frame of its own, and each frame costs the
    server a write and the page a message to decode (``js/buffers.js`` unpacks it).
    """
    return np.concatenate([np.asarray(columns[name][first:], dtype=float) for name in names])


def _checked(field, value):
    hint = field.type
    allowed = typing.get_args(hint) if isinstance(hint, types.UnionType) else (hint,)
    for kind in allowed:
        if typing.get_origin(kind) is Literal:
            if value in typing.get_args(kind):
                return value
        elif kind is type(None):
            if value is None:
                return value
        elif kind is float:
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                return float(value)
        elif kind is int:
            if isinstance(value, int) and not isinstance(value, bool):
                return value
        elif kind is str:
            if isinstance(value, str):
                return value
    raise ModelInputError(message("bench.request_bad_value", field=field.name, value=value, expected=_expected(hint)))


def _expected(hint):
    """What a field of type ``hint`` takes, as a Message."""
    words = {
        float: "bench.expected_number",
        int: "bench.expected_integer",
        str: "bench.expected_text",
        type(None): "bench.expected_null",
    }
    allowed = typing.get_args(hint) if isinstance(hint, types.UnionType) else (hint,)
    each = [
        message("bench.expected_choice", choices=", ".join(typing.get_args(kind)))
        if typing.get_origin(kind) is Literal
        else message(words[kind])
        for kind in allowed
    ]
    return functools.reduce(lambda first, second: message("bench.expected_either", first=first, second=second), each)


def parse_request(data):
    """The page's request ``data`` (a dict) as a Request; a ModelInputError names what is wrong with it."""
    if not isinstance(data, dict) or data.get("kind") not in REQUESTS:
        kind = data.get("kind") if isinstance(data, dict) else data
        raise ModelInputError(message("bench.unknown_request", kind=kind))
    cls = REQUESTS[data["kind"]]
    fields = {field.name: field for field in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ModelInputError(message("bench.request_unknown_fields", kind=data["kind"], fields=", ".join(unknown)))
    missing = [name for name, field in fields.items() if name not in data and field.default is dataclasses.MISSING]
    if missing:
        raise ModelInputError(message("bench.request_missing_fields", kind=data["kind"], fields=", ".join(missing)))
    return cls(**{name: _checked(fields[name], value) for name, value in data.items()})


# --- the same, for TypeScript --------------------------------------------------------------------------

_ALIASES = {Status: "Status", Action: "Action", Extension: "Extension"}


def _typescript(hint):
    if hint in _ALIASES:
        return _ALIASES[hint]
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if isinstance(hint, types.UnionType) or origin is typing.Union:
        return " | ".join(_typescript(arg) for arg in args)
    if origin is Literal:
        return " | ".join(f'"{arg}"' for arg in args)
    if origin is list:
        return f"{_typescript(args[0])}[]"
    if origin is dict:
        return f"Record<{_typescript(args[0])}, {_typescript(args[1])}>"
    names = {float: "number", int: "number", bool: "boolean", str: "string", type(None): "null"}
    return names[hint]


def _interface(cls):
    lines = [f"/** {cls.__doc__.strip().splitlines()[0]} */", f"export interface {cls.__name__} {{"]
    for field in dataclasses.fields(cls):
        optional = "?" if field.default is not dataclasses.MISSING and field.name != "kind" else ""
        lines.append(f"  {field.name}{optional}: {_typescript(field.type)};")
    return [*lines, "}"]


def typescript():
    """The TypeScript declarations of every message and state above (``js/messages.d.ts``)."""
    lines = ["// Written by app/bench/protocol.py (typescript()); a test keeps it equal. Do not edit.", ""]
    for hint, name in _ALIASES.items():
        lines.append(f"export type {name} = " + " | ".join(f'"{arg}"' for arg in typing.get_args(hint)) + ";")
    lines.append("")
    for cls in (*typing.get_args(Request), *typing.get_args(Command), RunDirective, ExtensionFiles, Tables):
        lines += [*_interface(cls), ""]
    lines.append("export type Request = " + " | ".join(cls.__name__ for cls in typing.get_args(Request)) + ";")
    lines.append("export type Command = " + " | ".join(cls.__name__ for cls in typing.get_args(Command)) + ";")
    return "\n".join(lines) + "\n"
