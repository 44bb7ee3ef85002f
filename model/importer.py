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

``import_csv`` runs five stages, each taking what the one before returns:
``read_lines`` (bytes to the file's lines), ``find_table`` (the header, a units
row and the data rows, as the recorder's ``recorders.Dialect`` writes them),
``map_columns`` (headers to channels), ``convert`` (cells to numbers in the
schema's units) and ``check`` (time increases).  Every problem raises
RecordingError with the row, as an editor numbers the file's lines, and the
column where it has them; skipped rows (blank, or with a different number of
cells) are counted and reported, and empty cells are read as missing values.
"""

import codecs
import dataclasses
import functools
import re
import typing

import numpy as np
import pint

from . import recorders
from .errors import ModelInputError
from .messages import message
from .schema import COLUMN_NAMES, CSV_FLOAT_FORMAT, UNITS

MAX_BYTES = 20 * 1024 * 1024
"""Largest file accepted [bytes]."""

KIND_NAMES = {
    "time": "recording.kind_time",
    "speed": "recording.kind_speed",
    "torque": "recording.kind_torque",
    "temperature": "recording.kind_temperature",
    "velocity": "recording.kind_velocity",
    "energy": "recording.kind_energy",
    "power": "recording.kind_power",
    "ratio": "recording.kind_ratio",
    "current": "recording.kind_current",
}
"""A kind of quantity -> the id of its name."""
KINDS = {
    "s": "time",
    "rpm": "speed",
    "N m": "torque",
    "degC": "temperature",
    "m/s": "velocity",
    "J": "energy",
    "W": "power",
    "-": "ratio",
    "A": "current",
}
TARGET = {
    "time": "second",
    "speed": "revolution/minute",
    "torque": "newton*meter",
    "temperature": "degC",
    "velocity": "meter/second",
    "energy": "joule",
    "power": "watt",
    "ratio": "dimensionless",
    "current": "ampere",
}
_SPELLINGS = {
    "speed": {
        "rpm": "revolution/minute",
        "1/min": "revolution/minute",
        "min-1": "revolution/minute",
        "min^-1": "revolution/minute",
        "u/min": "revolution/minute",
        "rev/min": "revolution/minute",
        "r/min": "revolution/minute",
        "rad/s": "radian/second",
        "rad/sec": "radian/second",
        "hz": "revolution/second",
        "rps": "revolution/second",
        "1/s": "revolution/second",
    },
    "torque": {
        "nm": "newton*meter",
        "n.m": "newton*meter",
        "n*m": "newton*meter",
        "n·m": "newton*meter",
        "n m": "newton*meter",
        "n-m": "newton*meter",
        "danm": "decanewton*meter",
        "dan.m": "decanewton*meter",
        "dan*m": "decanewton*meter",
        "dan·m": "decanewton*meter",
        "dan m": "decanewton*meter",
        "knm": "kilonewton*meter",
        "kn.m": "kilonewton*meter",
        "kn*m": "kilonewton*meter",
        "kn·m": "kilonewton*meter",
        "kgfm": "kilogram_force*meter",
        "kgf.m": "kilogram_force*meter",
        "kgf*m": "kilogram_force*meter",
        "kgf·m": "kilogram_force*meter",
        "kgf m": "kilogram_force*meter",
        "kpm": "kilogram_force*meter",
    },
    "time": {"s": "second", "sec": "second", "ms": "millisecond", "min": "minute", "h": "hour"},
    "temperature": {"°c": "degC", "degc": "degC", "c": "degC", "deg c": "degC", "k": "kelvin"},
    "velocity": {"m/s": "meter/second"},
    "energy": {"j": "joule", "kj": "kilojoule"},
    "power": {"w": "watt", "kw": "kilowatt"},
    "current": {"a": "ampere", "ma": "milliampere"},
    "ratio": {"-": "dimensionless", "": "dimensionless", "%": "percent", "1": "dimensionless"},
}
MAX_HEADER_CELL = 200
"""Most characters a header cell may have: a recorder names a channel in a few dozen."""
MAX_COLUMNS = 1000
"""Most columns a table may have: recorders log tens of channels."""
IGNORED_SHOWN = 5
"""Ignored columns named in a recording's summary; the others are counted."""
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f]")
_SNIFF_LINES = 2000
"""Lines read to find the table; a file whose first data row lies further down is read whole for it."""
_UNITS = pint.UnitRegistry()


def _as_argument(source, channel):
    return message("api.map_argument", source=source, channel=channel)


class RecordingError(ModelInputError):
    """A recording that cannot be read.

    ``problem`` (a Message) says what is wrong; ``row`` (the file's line, from 1), ``column``
    (its header) and ``value`` (the offending text or number) say where, when
    known.  Where mapping a column would help, ``remedy`` is the id of a message that says so with ``{map}``
    for the mapping ``suggested``, ``(source, channel)``: ``worded`` phrases it
    in the caller's terms, ``str`` as ``import_csv``'s ``mapping`` argument.
    """

    def __init__(self, problem, row=None, column=None, value=None, remedy=None, suggested=None):
        self.problem, self.row, self.column, self.value = problem, row, column, value
        self.remedy, self.suggested = remedy, suggested
        super().__init__(self.worded(_as_argument))

    def worded(self, how_to_map):
        """The message, with the remedy worded for where it is shown.

        Parameters
        ----------
        how_to_map : callable
            ``how_to_map(source, channel)``: a Message telling how to map the suggested column there,
            such as ``"add --map 'SOURCE=channel'"`` on the command line.

        Returns
        -------
        Message
            ``row R, column 'C': problem; remedy``, each part where known.
        """
        if self.row is not None and self.column is not None:
            text = message("recording.at_row_column", row=self.row, column=self.column, problem=self.problem)
        elif self.row is not None:
            text = message("recording.at_row", row=self.row, problem=self.problem)
        elif self.column is not None:
            text = message("recording.at_column", column=self.column, problem=self.problem)
        else:
            text = self.problem
        if self.remedy is None:
            return text
        return message(
            "recording.with_remedy", problem=text, remedy=message(self.remedy, map=how_to_map(*self.suggested))
        )


@dataclasses.dataclass
class Recording:
    """A measured run in the schema: ``columns`` maps ``time_s`` and channels to arrays.

    ``origin``, when set, says the run was not measured (``sensors.record``); ``to_csv`` writes it first.
    """

    columns: dict
    source_columns: dict
    conversions: list
    skipped_rows: int = 0
    ignored_columns: list = dataclasses.field(default_factory=list)
    name: str = ""
    origin: str = ""

    def __getitem__(self, channel):
        return self.columns[channel]

    @property
    def channels(self):
        """The channels present, in schema order, without ``time_s``."""
        return [name for name in self.columns if name != "time_s"]

    def to_frame(self):
        """The recording as a table.

        Returns
        -------
        pandas.DataFrame
            ``time_s`` and the channels present, in schema order and units.
        """
        import pandas as pd

        return pd.DataFrame(self.columns)

    def to_csv(self, path_or_buffer):
        """Write the recording as CSV in the project's schema, which ``import_csv`` reads back unchanged.

        An ``origin`` is the file's first line, a preamble that ``import_csv`` passes over.

        Parameters
        ----------
        path_or_buffer : str, pathlib.Path or file
            Where to write, as for ``pandas.DataFrame.to_csv``.
        """
        table = self.to_frame().to_csv(index=False, float_format=CSV_FLOAT_FORMAT)
        text = f"# {self.origin}\n{table}" if self.origin else table
        if hasattr(path_or_buffer, "write"):
            path_or_buffer.write(text)
        else:
            with open(path_or_buffer, "w", encoding="utf-8", newline="") as file:
                file.write(text)

    def report(self):
        """Lines (Messages) telling what was mapped, converted, ignored and skipped."""
        lines = [
            message("recording.mapped", source=source, channel=channel)
            for channel, source in self.source_columns.items()
        ]
        lines += self.conversions
        if self.ignored_columns:
            shown = self.ignored_columns[:IGNORED_SHOWN]
            columns = ", ".join(repr(column) for column in shown)
            more = len(self.ignored_columns) - len(shown)
            if more:
                lines.append(message("recording.ignored_many", count=len(self.ignored_columns), columns=columns))
            else:
                lines.append(message("recording.ignored_columns", columns=columns))
        lines.append(message("recording.rows", rows=len(self.columns["time_s"]), skipped=self.skipped_rows))
        return lines


def _normalise(text):
    return " ".join(re.sub(r"[^0-9a-z]+", " ", text.lower()).split())


def decode(data):
    """Text from the bytes of a recorder file: a BOM's encoding, else UTF-8, else Latin-1.

    Parameters
    ----------
    data : bytes
        The file's contents.

    Returns
    -------
    str
        The file's text.

    Raises
    ------
    RecordingError
        For an empty file, or binary data (NUL bytes, many control characters).
    """
    if not data:
        raise RecordingError(message("recording.empty"))
    for bom, encoding in (
        (codecs.BOM_UTF8, "utf-8-sig"),
        (codecs.BOM_UTF16_LE, "utf-16"),
        (codecs.BOM_UTF16_BE, "utf-16"),
    ):
        if data.startswith(bom):
            try:
                text = data.decode(encoding)
            except UnicodeDecodeError as error:
                raise RecordingError(message("recording.undecodable", encoding=encoding, reason=error.reason)) from None
            break
    else:
        if b"\x00" in data:
            raise RecordingError(message("recording.nul_bytes"))
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            text = data.decode("latin-1")
    controls = len(_CONTROL.findall(text))
    if controls > max(2, len(text) // 100):
        raise RecordingError(message("recording.control_characters"))
    return text


def _lines(text):
    """The lines of ``text``, split at LF, CRLF and CR only, as an editor numbers them.

    ``str.splitlines`` splits at form feeds and NEL too, and NEL is byte 0x85
    of a Latin-1 file (an ellipsis in Windows-1252): every row below one would
    be misnumbered.
    """
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    return lines[:-1] if lines[-1] == "" else lines


def read_lines(data, max_bytes=MAX_BYTES):
    """The lines of a recorder file, numbered as an editor numbers them.

    Parameters
    ----------
    data : bytes or str
        The file's contents.
    max_bytes : int, default MAX_BYTES
        Largest file accepted [bytes], 20 MiB by default.

    Returns
    -------
    list of str
        The lines, split at LF, CRLF and CR.

    Raises
    ------
    RecordingError
        For a file that is too large, binary or empty.
    """
    if isinstance(data, str):
        data = data.encode("utf-8")
    if len(data) > max_bytes:
        raise RecordingError(message("recording.too_large", size_MiB=len(data) / 2**20, limit_MiB=max_bytes / 2**20))
    lines = _lines(decode(data))
    if not any(line.strip() for line in lines):
        raise RecordingError(message("recording.empty"))
    return lines


class _Syntax(typing.NamedTuple):
    """A table's separator, the patterns of a cell's number and of a column's, and its decimal marks."""

    separator: str
    number: re.Pattern
    column: re.Pattern
    marks: str


@functools.cache
def _syntax(separator, decimals):
    marks = "".join(mark for mark in decimals if mark != separator)
    mark = f"[{re.escape(marks)}]" if marks else "(?!)"
    number = rf"[+-]?(\d+({mark}\d*)?|{mark}\d+)([eE][+-]?\d+)?"
    # A column is its cells joined by newlines, each a number or empty: checked in one pass.
    return _Syntax(separator, re.compile(number), re.compile(rf"(?>{number})?(?:\n(?>{number})?)*+"), marks)


def unit_in_header(cell):
    """A header cell's name and its unit in brackets at its end, ``"M_T [N m]"`` -> ``("M_T", "N m")``.

    The unit is what follows the first ``[`` or ``(`` after the last closing bracket before the final one,
    so it holds no closing bracket; the name is what precedes it, stripped.  One pass over the cell:
    a backtracking pattern took seconds over a long cell of brackets.

    Parameters
    ----------
    cell : str
        A header cell.

    Returns
    -------
    tuple of str or None
        ``(name, unit)``, or None for a cell that ends in no bracketed unit.
    """
    body = cell.rstrip()
    if not body or body[-1] not in "])":
        return None
    inside = body[:-1]
    after = max(inside.rfind("]"), inside.rfind(")")) + 1
    openers = [index for index in (inside.find("[", after), inside.find("(", after)) if index >= 0]
    if not openers:
        return None
    opener = min(openers)
    return inside[:opener].rstrip(), inside[opener + 1 :]


def _split(line, separator):
    cells = line.split(separator)
    if '"' in line:
        return [cell.strip().strip('"').strip() for cell in cells]
    return [cell.strip() for cell in cells]


def _is_number(cell, syntax):
    return bool(syntax.number.fullmatch(cell))


def _is_data(cells, syntax):
    """A row is data when at least half of its filled cells are numbers (a timestamp is not)."""
    filled = [cell for cell in cells if cell]
    return bool(filled) and 2 * sum(_is_number(cell, syntax) for cell in filled) >= len(filled)


@dataclasses.dataclass
class Table:
    """A file's table, found past any preamble.

    ``header`` and ``units`` are cells (``units`` None without a units row);
    ``cells`` are the data rows' cells and ``rows`` their numbers in the file,
    from 1; ``skipped`` rows were blank or of another width.
    """

    syntax: _Syntax
    header: list
    units: list | None
    rows: list
    cells: list
    skipped: int


def find_table(lines, dialect=recorders.GENERIC):
    """The table in a file's lines, past any preamble.

    Parameters
    ----------
    lines : list of str
        The file's lines (``read_lines``).
    dialect : recorders.Dialect, default recorders.GENERIC
        The recorder's separators, decimal marks and units row.

    Returns
    -------
    Table
        Header, units row (or None), data cells and their rows' numbers in the file.

    Raises
    ------
    RecordingError
        When no table is found, or a header with no data rows.
    """
    syntax, start = _locate(lines, dialect)
    header = _split(lines[start], syntax.separator)
    trailing = len(header) > 1 and header[-1] == ""
    if trailing:  # many recorders end every line with a separator
        header = header[:-1]
    if len(header) > MAX_COLUMNS:
        raise RecordingError(message("recording.too_many_columns", count=len(header), limit=MAX_COLUMNS), start + 1)
    for cell in header:
        if len(cell) > MAX_HEADER_CELL:
            raise RecordingError(
                message("recording.header_cell_too_long", length=len(cell), limit=MAX_HEADER_CELL),
                start + 1,
                value=f"{cell[:40]}...",
            )
    first, units = start + 1, None
    if dialect.units_row and first < len(lines):
        candidate = _split(lines[first], syntax.separator)[: len(header)]
        if len(candidate) == len(header) and not any(_is_number(cell, syntax) for cell in candidate if cell):
            first, units = first + 1, candidate
    rows, cells = [], []
    for number, line in enumerate(lines[first:], start=first + 1):  # as an editor numbers the lines
        row = _split(line, syntax.separator)
        if trailing and row and row[-1] == "":
            row = row[:-1]
        if line.strip() and len(row) == len(header):
            rows.append(number)
            cells.append(row)
    if not cells:
        raise RecordingError(message("recording.no_data_rows"))
    return Table(syntax, header, units, rows, cells, len(lines) - first - len(rows))


def _locate(lines, dialect):
    """The syntax and header line index of the table, looked for in the file's head first."""
    try:
        return _locate_in(lines[:_SNIFF_LINES], dialect)
    except RecordingError:
        if len(lines) <= _SNIFF_LINES:
            raise
    return _locate_in(lines, dialect)


def _locate_in(lines, dialect):
    """The syntax and header line index of the table with the most numeric cells.

    The table's width is the commonest field count; its header is the row of
    that width just above the first data row (or the one above that, when the
    dialect lets a units row sit between them).
    """
    best, header_only = None, False
    for separator in dialect.separators:
        syntax = _syntax(separator, dialect.decimals)
        split = [_split(line, separator) if line.strip() else [] for line in lines]
        widths = [len(cells) for cells in split if len(cells) >= 2]
        if not widths:
            continue
        header_only = header_only or not any(_is_data(cells, syntax) for cells in split)
        width = max(sorted(set(widths)), key=widths.count)
        data = [i for i, cells in enumerate(split) if len(cells) == width and _is_data(cells, syntax)]
        above = [i for i in range(data[0]) if len(split[i]) == width] if data else []
        if not above:
            continue
        header = above[-1]
        if dialect.units_row and len(above) > 1 and above[-2] == header - 1:
            header = above[-2]  # the row just above the data is a units row
        numeric = sum(_is_number(cell, syntax) for i in data if i > header for cell in split[i])
        if best is None or numeric > best[0]:
            best = (numeric, syntax, header)
    if best is None and header_only:
        raise RecordingError(message("recording.no_data_rows"))
    if best is None:
        separators = ", ".join("tab" if separator == "\t" else repr(separator) for separator in dialect.separators)
        raise RecordingError(message("recording.no_table", separators=separators))
    return best[1], best[2]


class Column(typing.NamedTuple):
    """A column of the table: its index, header, the channel it is read as (None: ignored) and its unit."""

    index: int
    source: str
    channel: str | None
    unit: str | None


def map_columns(table, mapping=None, dialect=recorders.GENERIC):
    """The table's columns, each read as a channel or ignored.

    ``mapping`` comes first, then a header that is a schema name, then one that
    is an alias of ``dialect``'s.

    Parameters
    ----------
    table : Table
        From ``find_table``.
    mapping : dict, optional
        ``{source header: schema channel}``, the header exactly as in the file.
    dialect : recorders.Dialect, default recorders.GENERIC
        Its aliases extend the recognised channel names.

    Returns
    -------
    list of Column
        Each column's index, header, channel (None: ignored) and unit (from the
        header or the units row; None when neither gives one).

    Raises
    ------
    RecordingError
        For a mapping to no channel or of no column, a channel read twice, or a file without a time column.
    """
    mapping = dict(mapping or {})
    for source, channel in mapping.items():
        if channel not in COLUMN_NAMES:
            raise RecordingError(
                message(
                    "recording.mapped_to_no_channel", source=source, channel=channel, channels=", ".join(COLUMN_NAMES)
                ),
                value=channel,
            )
        if source not in table.header:
            columns = ", ".join(repr(cell) for cell in table.header)
            raise RecordingError(
                message("recording.mapped_column_missing", source=source, columns=columns), value=source
            )
    known = {
        _normalise(alias): channel
        for aliases in (recorders.CHANNELS, dialect.aliases)
        for channel, names in aliases.items()
        for alias in names
    }
    known.update({_normalise(name): name for name in COLUMN_NAMES})
    columns = []
    for index, cell in enumerate(table.header):
        label, unit = unit_in_header(cell) or (cell, None)
        if unit is None and table.units is not None and table.units[index]:
            unit = table.units[index]
        channel = mapping.get(cell) or (cell if cell in COLUMN_NAMES else known.get(_normalise(label)))
        columns.append(Column(index, cell, channel, unit))
    used = {}
    for column in columns:
        if column.channel in used:
            raise RecordingError(
                message(
                    "recording.duplicated_channel",
                    first=used[column.channel],
                    second=column.source,
                    channel=column.channel,
                ),
                remedy="recording.remedy_other_channel",
                suggested=(column.source, message("recording.any_channel")),
            )
        if column.channel is not None:
            used[column.channel] = column.source
    if "time_s" not in used:
        raise RecordingError(
            message("recording.no_time_column", columns=", ".join(repr(cell) for cell in table.header)),
            remedy="recording.remedy_time",
            suggested=(message("recording.any_column"), "time_s"),
        )
    return columns


def _parse_unit(kind, text, column):
    unit = _SPELLINGS[kind].get(text.strip().lower())
    if unit is None:
        known = ", ".join(sorted(key for key in _SPELLINGS[kind] if key))
        raise RecordingError(
            message("recording.unknown_unit", unit=text, kind=message(KIND_NAMES[kind]), known=known),
            column=column,
            value=text,
        )
    return unit


def _convert(values, kind, unit, channel):
    target = TARGET[kind]
    if unit == target:
        return values, None
    if kind == "temperature":
        converted = _UNITS.Quantity(values, unit).to(target).magnitude
    else:
        factor = _UNITS.Quantity(1.0, unit).to(target).magnitude
        with np.errstate(over="ignore"):  # an overflow is refused by its row and column after (_check_finite)
            converted = values * factor
        if channel == "time_s":
            return converted, message("recording.time_scaled", unit=unit, factor=factor)
        return converted, message("recording.scaled", channel=channel, unit=unit, target=UNITS[channel], factor=factor)
    return converted, message("recording.converted", channel=channel, unit=unit, target=UNITS[channel])


def _timestamps(cells, rows, column):
    import pandas as pd

    try:
        stamps = pd.to_datetime(pd.Series(cells), errors="raise")
    except (ValueError, TypeError):
        for cell, row in zip(cells, rows, strict=True):
            try:
                pd.to_datetime(cell)
            except (ValueError, TypeError):
                raise RecordingError(
                    message("recording.neither_number_nor_timestamp", cell=cell), row, column, cell
                ) from None
        raise RecordingError(message("recording.timestamps_unreadable"), column=column) from None
    return (stamps - stamps.iloc[0]).dt.total_seconds().to_numpy()


def _are_numbers(cells, syntax):
    return "" not in cells and bool(syntax.column.fullmatch("\n".join(cells)))


def _numbers(cells, rows, column, syntax, allow_empty):
    """The cells of a column as floats (NaN for empty ones where allowed), and how many were empty."""
    joined = "\n".join(cells)
    empty = cells.count("")
    if not (syntax.column.fullmatch(joined) and (allow_empty or not empty)):
        for cell, row in zip(cells, rows, strict=True):  # the slow way, to name the cell at fault
            if (cell or not allow_empty) and not _is_number(cell, syntax):
                raise RecordingError(message("recording.not_a_number", cell=cell), row, column, cell)
    for mark in syntax.marks.replace(".", ""):
        joined = joined.replace(mark, ".")
    texts = joined.split("\n")
    numbers = np.array([text or "nan" for text in texts] if empty else texts, dtype=float)
    _check_finite(numbers, cells, rows, column)
    return numbers, empty


def _check_finite(numbers, cells, rows, column):
    """Refuse a number that overflows to infinity (``1e999``), naming its row and column; NaN is an empty cell."""
    infinite = np.isinf(numbers)
    if infinite.any():
        at = int(np.argmax(infinite))
        raise RecordingError(message("recording.not_finite", cell=cells[at]), rows[at], column, cells[at])


def convert(table, columns):
    """The mapped columns of a table as numbers in the schema's units.

    Parameters
    ----------
    table : Table
        From ``find_table``.
    columns : list of Column
        From ``map_columns``.

    Returns
    -------
    Recording
        Each channel converted (rpm, N m, s, degC ...), with notes of the conversions.

    Raises
    ------
    RecordingError
        For a cell that is not a number or an unknown unit, naming its row and column.
    """
    values, sources, conversions, missing = {}, {}, [], 0
    for column in columns:
        if column.channel is None:
            continue
        cells = [row[column.index] for row in table.cells]
        if column.channel == "time_s" and not _are_numbers(cells, table.syntax):
            values[column.channel] = _timestamps(cells, table.rows, column.source)
            conversions.append(message("recording.timestamps", first=cells[0]))
        else:
            numbers, empty = _numbers(
                cells, table.rows, column.source, table.syntax, allow_empty=column.channel != "time_s"
            )
            missing += empty
            kind = KINDS[UNITS[column.channel]]
            unit = _parse_unit(kind, column.unit if column.unit is not None else UNITS[column.channel], column.source)
            values[column.channel], note = _convert(numbers, kind, unit, column.channel)
            _check_finite(values[column.channel], cells, table.rows, column.source)
            if note:
                conversions.append(note)
        sources[column.channel] = column.source
    if missing:
        conversions.append(message("recording.empty_cells", count=missing))
    ordered = [name for name in COLUMN_NAMES if name in values]
    ignored = [column.source for column in columns if column.channel is None]
    return Recording(
        {name: values[name] for name in ordered},
        {name: sources[name] for name in ordered},
        conversions,
        table.skipped,
        ignored,
    )


def check(recording, rows):
    """A recording, once its time is seen to increase and be finite.

    Parameters
    ----------
    recording : Recording
        From ``convert``.
    rows : list of int
        Its rows' numbers in the file, from 1.

    Returns
    -------
    Recording
        ``recording`` itself.

    Raises
    ------
    RecordingError
        For a time that does not increase (naming the row) or is not finite.
    """
    time, column = recording["time_s"], recording.source_columns["time_s"]
    steps = np.diff(time)
    if np.any(steps <= 0):
        bad = int(np.argmax(steps <= 0)) + 1
        raise RecordingError(
            message("recording.time_not_increasing", time_s=time[bad], previous_s=time[bad - 1]),
            rows[bad],
            column,
            time[bad],
        )
    if not np.all(np.isfinite(time)):
        raise RecordingError(message("recording.time_not_finite"), column=column)
    return recording


def import_csv(data, mapping=None, max_bytes=MAX_BYTES, name="", dialect=None):
    """Read a recorder's CSV into a Recording in the schema.

    Five stages: ``read_lines``, ``find_table``, ``map_columns``, ``convert``
    and ``check``.

    Parameters
    ----------
    data : bytes or str
        The file's contents: comma, semicolon or tab separated, decimal points
        or commas, UTF-8, UTF-16 with BOM or Latin-1, a preamble allowed.
    mapping : dict, optional
        ``{source header: schema channel}``, the header exactly as the file has
        it, such as ``{"Drehzahl T [U/min]": "turbine_speed_rpm"}``; other
        columns are recognised by name or ignored.
    max_bytes : int, default MAX_BYTES
        Largest file accepted [bytes], 20 MiB by default.
    name : str, default ""
        The recording's name, such as its file name.
    dialect : recorders.Dialect, optional
        The recorder's; by default the first of ``recorders.DIALECTS`` that
        recognises the file.

    Returns
    -------
    Recording
        ``time_s`` [s] and each channel found, in the schema's units.

    Raises
    ------
    RecordingError
        For every unreadable file, naming the problem and, where it has them,
        the row (the line an editor shows) and the column.
    """
    lines = read_lines(data, max_bytes)
    dialect = dialect or recorders.recognise(lines)
    table = find_table(lines, dialect)
    recording = convert(table, map_columns(table, mapping, dialect))
    recording.name = name
    return check(recording, table.rows)


def read_recording(path, mapping=None, max_bytes=MAX_BYTES):
    """``import_csv`` of a file.

    Parameters
    ----------
    path : str or pathlib.Path
        The recorder's CSV file.
    mapping : dict, optional
        As for ``import_csv``.
    max_bytes : int, default MAX_BYTES
        Largest file accepted [bytes].

    Returns
    -------
    Recording
        As for ``import_csv``, named after ``path``.

    Raises
    ------
    RecordingError
        When the file cannot be read, or as for ``import_csv``.
    """
    try:
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as error:
        raise RecordingError(
            message("api.cannot_read_recording", path=str(path), reason=str(error.strerror or error))
        ) from None
    return import_csv(data, mapping, max_bytes, name=str(path))
