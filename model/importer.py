"""Import measured bench recordings (real recorder CSV exports) into the project's schema.

Recorders write CSV in many ways; this reads:

* separators ``,`` ``;`` and tab, detected; decimal commas;
* UTF-8, UTF-8 with BOM, UTF-16 with BOM and Latin-1;
* a metadata preamble before the header, skipped;
* units in brackets or parentheses in the header (``Turbine speed [rpm]``,
  ``M_T (daNm)``) or in a units row under it;
* time in s, ms or min, or as timestamps.

English channel names are recognised; any other column maps with
``mapping={"source header": "channel"}``.  Units are converted with pint.
Every problem raises RecordingError with the row and column where it has one;
skipped rows (blank, or with a different number of cells) are counted and
reported, and empty cells are read as missing values.
"""

import codecs
import dataclasses
import math
import re

import numpy as np
import pint

from .errors import ModelInputError
from .schema import COLUMN_NAMES, UNITS

MAX_BYTES = 20 * 1024 * 1024
"""Largest file accepted [bytes]."""

CHANNELS = {
    "time_s": ("time", "t", "timestamp", "time stamp", "elapsed time"),
    "motor_speed_rpm": ("motor speed", "motor rpm", "n motor", "speed motor", "tachometer a", "tacho a",
                        "motor"),
    "pump_speed_rpm": ("pump speed", "n pump", "np", "n p", "n1", "input speed", "primary speed", "speed pump"),
    "turbine_speed_rpm": ("turbine speed", "n turbine", "nt", "n t", "n2", "output speed", "secondary speed",
                          "speed turbine"),
    "fluid_velocity_m_s": ("fluid velocity", "c2", "meridian velocity"),
    "motor_torque_Nm": ("motor torque", "torque motor", "m motor"),
    "pump_torque_Nm": ("pump torque", "mp", "m p", "m1", "input torque", "torque pump", "torque meter 4"),
    "turbine_torque_Nm": ("turbine torque", "mt", "m t", "m2", "output torque", "torque turbine",
                          "torque meter 7"),
    "brake_torque_Nm": ("brake torque", "torque brake", "m brake"),
    "oil_temperature_C": ("oil temperature", "oil temp", "temperature", "temp"),
}
"""Channel -> recognised header names, compared without units, case or punctuation."""

KINDS = {"s": "time", "rpm": "speed", "N m": "torque", "degC": "temperature", "m/s": "velocity", "J": "energy",
         "W": "power", "-": "ratio", "A": "current"}
TARGET = {"time": "second", "speed": "revolution/minute", "torque": "newton*meter", "temperature": "degC",
          "velocity": "meter/second", "energy": "joule", "power": "watt", "ratio": "dimensionless",
          "current": "ampere"}
_SPELLINGS = {
    "speed": {"rpm": "revolution/minute", "1/min": "revolution/minute", "min-1": "revolution/minute",
              "min^-1": "revolution/minute", "u/min": "revolution/minute", "rev/min": "revolution/minute",
              "r/min": "revolution/minute", "rad/s": "radian/second", "rad/sec": "radian/second",
              "hz": "revolution/second", "rps": "revolution/second", "1/s": "revolution/second"},
    "torque": {"nm": "newton*meter", "n.m": "newton*meter", "n*m": "newton*meter", "n·m": "newton*meter",
               "n m": "newton*meter", "n-m": "newton*meter", "danm": "decanewton*meter",
               "dan.m": "decanewton*meter", "dan*m": "decanewton*meter", "dan·m": "decanewton*meter",
               "dan m": "decanewton*meter", "knm": "kilonewton*meter", "kn.m": "kilonewton*meter",
               "kn*m": "kilonewton*meter", "kn·m": "kilonewton*meter", "kgfm": "kilogram_force*meter",
               "kgf.m": "kilogram_force*meter", "kgf*m": "kilogram_force*meter", "kgf·m": "kilogram_force*meter",
               "kgf m": "kilogram_force*meter", "kpm": "kilogram_force*meter"},
    "time": {"s": "second", "sec": "second", "ms": "millisecond", "min": "minute", "h": "hour"},
    "temperature": {"°c": "degC", "degc": "degC", "c": "degC", "deg c": "degC", "k": "kelvin"},
    "velocity": {"m/s": "meter/second"},
    "energy": {"j": "joule", "kj": "kilojoule"},
    "power": {"w": "watt", "kw": "kilowatt"},
    "current": {"a": "ampere", "ma": "milliampere"},
    "ratio": {"-": "dimensionless", "": "dimensionless", "%": "percent", "1": "dimensionless"},
}
_UNIT_IN_HEADER = re.compile(r"^(?P<name>.*?)\s*[\[(](?P<unit>[^\])]*)[\])]\s*$")
_NUMBER_TEXT = r"[+-]?(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?"
_NUMBER = re.compile(rf"^{_NUMBER_TEXT}$")
_NUMBERS_OR_EMPTY = re.compile(rf"(?>{_NUMBER_TEXT})?(?:\n(?>{_NUMBER_TEXT})?)*+")
"""A column of cells joined by newlines, each a number or empty: checked in one pass."""
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f]")
_SNIFF_LINES = 2000
"""Lines read to find the table; a file whose first data row lies further down is read whole for it."""
_UNITS = pint.UnitRegistry()


class RecordingError(ModelInputError):
    """A recording that cannot be read; the message names the row and column where it can."""


@dataclasses.dataclass
class Recording:
    """A measured run in the schema: ``columns`` maps ``time_s`` and channels to arrays."""

    columns: dict
    source_columns: dict
    conversions: list
    skipped_rows: int = 0
    ignored_columns: list = dataclasses.field(default_factory=list)
    name: str = ""

    def __getitem__(self, channel):
        return self.columns[channel]

    @property
    def channels(self):
        """The channels present, in schema order, without ``time_s``."""
        return [name for name in self.columns if name != "time_s"]

    def to_frame(self):
        import pandas as pd

        return pd.DataFrame(self.columns)

    def to_csv(self, path_or_buffer):
        self.to_frame().to_csv(path_or_buffer, index=False, float_format="%.9g")

    def report(self):
        """Lines telling what was mapped, converted, ignored and skipped."""
        lines = [f"{source!r} -> {channel}" for channel, source in self.source_columns.items()]
        lines += self.conversions
        if self.ignored_columns:
            lines.append("ignored columns: " + ", ".join(repr(c) for c in self.ignored_columns))
        lines.append(f"{len(self.columns['time_s'])} rows read, {self.skipped_rows} skipped")
        return lines


def _normalise(text):
    return " ".join(re.sub(r"[^0-9a-z]+", " ", text.lower()).split())


_KNOWN = {_normalise(alias): channel for channel, aliases in CHANNELS.items() for alias in aliases}
_KNOWN.update({_normalise(name): name for name in COLUMN_NAMES})


def decode(data):
    """Text from the bytes of a recorder file: BOMs, UTF-8, else Latin-1; binary data is refused."""
    if not data:
        raise RecordingError("the file is empty")
    for bom, encoding in ((codecs.BOM_UTF8, "utf-8-sig"), (codecs.BOM_UTF16_LE, "utf-16"),
                          (codecs.BOM_UTF16_BE, "utf-16")):
        if data.startswith(bom):
            try:
                text = data.decode(encoding)
            except UnicodeDecodeError as error:
                raise RecordingError(f"the file starts as {encoding} but cannot be decoded: {error.reason}") from None
            break
    else:
        if b"\x00" in data:
            raise RecordingError("the file is binary or undecodable (it holds NUL bytes), not a CSV text")
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            text = data.decode("latin-1")
    controls = len(_CONTROL.findall(text))
    if controls > max(2, len(text) // 100):
        raise RecordingError("the file is binary or undecodable (it holds control characters), not a CSV text")
    return text


def _split(line, separator):
    return [cell.strip().strip('"').strip() for cell in line.split(separator)]


def _is_number(cell, separator):
    return bool(_NUMBER.match(cell)) and ("," not in cell or separator != ",")


def _is_data(cells, separator):
    """A row is data when at least half of its filled cells are numbers (a timestamp is not)."""
    filled = [cell for cell in cells if cell]
    return bool(filled) and 2 * sum(_is_number(cell, separator) for cell in filled) >= len(filled)


def _find_table(lines):
    """Separator and header line index of the table with the most numeric cells, from the file's head."""
    try:
        return _find_table_in(lines[:_SNIFF_LINES])
    except RecordingError:
        if len(lines) <= _SNIFF_LINES:
            raise
    return _find_table_in(lines)


def _find_table_in(lines):
    """Separator and header line index of the table with the most numeric cells.

    The table's width is the commonest field count; its header is the row of
    that width just above the first data row (or the one above that, when a
    units row sits between them).
    """
    best, header_only = None, False
    for separator in (";", "\t", ","):
        split = [_split(line, separator) if line.strip() else [] for line in lines]
        widths = [len(cells) for cells in split if len(cells) >= 2]
        if not widths:
            continue
        header_only = header_only or not any(_is_data(cells, separator) for cells in split)
        width = max(sorted(set(widths)), key=widths.count)
        data = [i for i, cells in enumerate(split) if len(cells) == width and _is_data(cells, separator)]
        above = [i for i in range(data[0]) if len(split[i]) == width] if data else []
        if not above:
            continue
        header = above[-1]
        if len(above) > 1 and above[-2] == header - 1:
            header = above[-2]  # the row just above the data is a units row
        numeric = sum(_is_number(cell, separator) for i in data if i > header for cell in split[i])
        if best is None or numeric > best[0]:
            best = (numeric, separator, header)
    if best is None and header_only:
        raise RecordingError("the file has a header but no data rows")
    if best is None:
        raise RecordingError("no table found: a CSV needs a header row naming its columns, and columns "
                             "separated by ',', ';' or tab")
    return best[1], best[2]


def _parse_unit(kind, text):
    unit = _SPELLINGS[kind].get(text.strip().lower())
    if unit is None:
        known = ", ".join(sorted(key for key in _SPELLINGS[kind] if key))
        raise RecordingError(f"unit {text!r} is not a {kind} unit this importer knows ({known})")
    return unit


def _convert(values, kind, unit, channel):
    target = TARGET[kind]
    if unit == target:
        return values, None
    if kind == "temperature":
        converted = _UNITS.Quantity(values, unit).to(target).magnitude
    else:
        factor = _UNITS.Quantity(1.0, unit).to(target).magnitude
        converted = values * factor
        if channel == "time_s":
            return converted, f"time: {unit} -> s (x {factor:g})"
        return converted, f"{channel}: {unit} -> {UNITS[channel]} (x {factor:g})"
    return converted, f"{channel}: {unit} -> {UNITS[channel]}"


def _timestamps(cells, rows, header):
    import pandas as pd

    try:
        stamps = pd.to_datetime(pd.Series(cells), errors="raise")
    except (ValueError, TypeError):
        for cell, row in zip(cells, rows, strict=True):
            try:
                pd.to_datetime(cell)
            except (ValueError, TypeError):
                raise RecordingError(f"row {row}, column {header!r}: {cell!r} is neither a number nor a "
                                   "timestamp") from None
        raise RecordingError(f"column {header!r}: the timestamps cannot be read") from None
    return (stamps - stamps.iloc[0]).dt.total_seconds().to_numpy()


def _numbers(cells, rows, header, separator, allow_empty):
    """The cells of a column as floats (NaN for empty ones where allowed), and how many were empty."""
    empty = sum(1 for text in cells if not text)
    if not (_NUMBERS_OR_EMPTY.fullmatch("\n".join(cells)) and (allow_empty or not empty)):
        for position, text in enumerate(cells):  # the slow way, to name the cell at fault
            if (text or not allow_empty) and not _is_number(text, separator):
                raise RecordingError(f"row {rows[position]}, column {header!r}: {text!r} is not a number")
    return np.array([text.replace(",", ".") if text else "nan" for text in cells], dtype=float), empty


def import_csv(data, mapping=None, max_bytes=MAX_BYTES, name=""):
    """Read recorder CSV ``data`` (bytes or text) into a Recording in the schema.

    ``mapping`` maps a source header, exactly as the file has it, to a schema
    channel; other columns are recognised by name or ignored.  Raises
    RecordingError for every unreadable file, naming the problem, the row and
    the column.
    """
    mapping = dict(mapping or {})
    if isinstance(data, str):
        data = data.encode("utf-8")
    if len(data) > max_bytes:
        raise RecordingError(f"the file is {len(data) / 2**20:.1f} MiB, over the {max_bytes / 2**20:.0f} MiB limit")
    for channel in mapping.values():
        if channel not in COLUMN_NAMES:
            raise RecordingError(f"--map target {channel!r} is not a channel; channels: {', '.join(COLUMN_NAMES)}")
    lines = decode(data).splitlines()
    if not any(line.strip() for line in lines):
        raise RecordingError("the file is empty")
    separator, start = _find_table(lines)
    header = _split(lines[start], separator)
    trailing = len(header) > 1 and header[-1] == ""
    if trailing:  # many recorders end every line with a separator
        header = header[:-1]
    first_data = start + 1
    units_row = None
    if first_data < len(lines):
        candidate = _split(lines[first_data], separator)[:len(header)]
        if len(candidate) == len(header) and not any(_is_number(c, separator) for c in candidate if c):
            units_row = candidate
            first_data += 1

    columns = {}
    for index, cell in enumerate(header):
        match = _UNIT_IN_HEADER.match(cell)
        label, unit = (match["name"], match["unit"]) if match else (cell, None)
        if units_row is not None and units_row[index]:
            unit = units_row[index] if unit is None else unit
        if cell in mapping:
            channel = mapping[cell]
        elif cell in COLUMN_NAMES:
            channel = cell
        else:
            channel = _KNOWN.get(_normalise(label))
        columns[index] = (cell, channel, unit)
    for source in mapping:
        if source not in header:
            raise RecordingError(f"--map source {source!r} is not a column of the file; columns: "
                               + ", ".join(repr(h) for h in header))
    used = {}
    for cell, channel, _ in columns.values():
        if channel is None:
            continue
        if channel in used:
            raise RecordingError(f"columns {used[channel]!r} and {cell!r} are both {channel}: duplicated channel; "
                               "map one of them elsewhere")
        used[channel] = cell
    if "time_s" not in used:
        raise RecordingError("no time column: none of " + ", ".join(repr(h) for h in header)
                           + " is recognised as time; name it 'Time [s]' or map it with --map COLUMN=time_s")

    rows, raw, skipped = [], [], 0
    for number, line in enumerate(lines[first_data:], start=first_data + 1):
        cells = _split(line, separator)
        if trailing and cells and cells[-1] == "":
            cells = cells[:-1]
        if not line.strip() or len(cells) != len(header):
            skipped += 1
            continue
        rows.append(number)
        raw.append(cells)
    if not raw:
        raise RecordingError("the file has a header but no data rows")

    result, sources, conversions, missing = {}, {}, [], 0
    for index, (cell, channel, unit) in columns.items():
        if channel is None:
            continue
        cells = [row[index] for row in raw]
        if channel == "time_s" and not all(_is_number(c, separator) for c in cells):
            values = _timestamps(cells, rows, cell)
            conversions.append(f"time: timestamps -> s from {cells[0]}")
        else:
            values, empty = _numbers(cells, rows, cell, separator, allow_empty=channel != "time_s")
            missing += empty
            kind = KINDS[UNITS[channel]]
            try:
                parsed = _parse_unit(kind, unit if unit is not None else UNITS[channel])
            except RecordingError as error:
                raise RecordingError(f"column {cell!r}: {error}") from None
            values, note = _convert(values, kind, parsed, channel)
            if note:
                conversions.append(note)
        result[channel] = values
        sources[channel] = cell
    time = result["time_s"]
    steps = np.diff(time)
    if np.any(steps <= 0):
        bad = int(np.argmax(steps <= 0)) + 1
        raise RecordingError(f"row {rows[bad]}, column {sources['time_s']!r}: time {time[bad]:g} s does not increase "
                           f"(previous {time[bad - 1]:g} s)")
    if not all(math.isfinite(v) for v in time):
        raise RecordingError(f"column {sources['time_s']!r}: time holds values that are not finite")
    ordered = {name: result[name] for name in COLUMN_NAMES if name in result}
    ignored = [cell for cell, channel, _ in columns.values() if channel is None]
    if missing:
        conversions.append(f"{missing} empty cells read as missing values")
    return Recording(ordered, {name: sources[name] for name in ordered}, conversions, skipped, ignored, name)


def read_recording(path, mapping=None, max_bytes=MAX_BYTES):
    """``import_csv`` of the file at ``path``."""
    try:
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as error:
        raise RecordingError(f"cannot read {str(path)!r}: {error.strerror or error}") from None
    return import_csv(data, mapping, max_bytes, name=str(path))
