"""What a lesson reads of its runs: the figures its texts quote (``[figures]``) and the checks of its steps
(``shows``), the format of both in ``files``.  No Panel import.
"""

import dataclasses
import math
import re

import numpy as np

from model import ModelInputError
from model.parameters import COUPLINGS, parameter_names
from model.response import OUTPUTS as RESPONSES
from model.schema import COLUMN_NAMES
from model.summary import BY_SUMMARY

TRENDS = ("rises", "falls", "holds", "peaks", "ripples")
CHANGE = 0.10
"""A rise, fall or peak moves the column by at least this share of its range over the whole run; a rise
ends, and a fall ends, within it of the phase's top or bottom."""
STEADY = 0.02
"""A column holds while it stays within this share of its range over the whole run."""
RIPPLE_CROSSINGS = 4
"""A column ripples while it crosses its phase's mean at least this often, swinging by ``CHANGE`` of its range."""

STATISTICS = ("at", "mean", "max", "min", "drop", "ripple", "summary", "parameter", "response")
"""What a figure can be (``files``); each its own key of the figure's table."""
FIGURE_OPTIONS = ("run", "column", "scale", "round")
WINDOWS = ("mean", "max", "min", "drop", "ripple")
"""The statistics over two times, ``[start, end]``."""
QUOTE = re.compile(r"\{(\w+)\}")
MATH = re.compile(r"(\$\$.+?\$\$|\$[^$\n]+?\$)", re.S)


class LessonError(ValueError):
    """A lesson file that cannot be used; the message names the file and what is wrong."""


@dataclasses.dataclass(frozen=True)
class Figure:
    """A quantity of a lesson's run that its texts quote (``files``): ``statistic`` of ``column`` at
    or over ``argument`` (a time or a window [s], a summary's key or a parameter's name), of its setup
    ``run`` (None: the lesson's own), times ``scale``, shown with ``digits`` decimals."""

    statistic: str
    argument: object
    column: str | None
    run: str | None
    scale: float
    digits: int


def quotes(text):
    """The names of the figures ``text`` quotes: its ``{name}`` fields outside its math."""
    return set(QUOTE.findall(MATH.sub(" ", text)))


def _time(value, where):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise LessonError(f"{where}: {value!r} is not a time [s]") from None


def parse_figure(name, table, runs, where):
    """The Figure of table ``name`` of ``[figures]``, of the lesson's run or of one of ``runs``."""
    where = f"{where}, figure {name}"
    if not isinstance(table, dict):
        raise LessonError(f'{where}: needs a table such as {{column = "slip", at = 0.9}}')
    statistics = [key for key in STATISTICS if key in table]
    unknown = sorted(table.keys() - {*STATISTICS, *FIGURE_OPTIONS})
    if len(statistics) != 1 or unknown:
        raise LessonError(
            f"{where}: needs one of {', '.join(STATISTICS)}, with any of {', '.join(FIGURE_OPTIONS)} and no other key"
            + (f" ({', '.join(unknown)})" if unknown else "")
        )
    statistic, argument, column = statistics[0], table[statistics[0]], table.get("column")
    if table.get("run") is not None and table["run"] not in runs:
        raise LessonError(f"{where}: run {table['run']!r} is none of [runs]")
    if statistic == "summary" and (not isinstance(argument, str) or argument not in BY_SUMMARY):
        raise LessonError(f"{where}: summary must be one of {', '.join(BY_SUMMARY)}")
    if statistic == "parameter" and (not isinstance(argument, str) or argument not in parameter_names()):
        raise LessonError(f"{where}: parameter {argument!r} is no model parameter")
    if statistic == "response" and (argument not in COUPLINGS or column not in RESPONSES):
        raise LessonError(
            f"{where}: response must be one of {', '.join(COUPLINGS)}, of a column of {', '.join(RESPONSES)}"
        )
    if statistic not in ("summary", "parameter", "response"):
        if column not in COLUMN_NAMES:
            raise LessonError(f"{where}: {statistic} needs a schema column")
        if statistic == "at":
            argument = _time(argument, where)
        elif not isinstance(argument, list) or len(argument) != 2:
            raise LessonError(f"{where}: {statistic} needs two times [start, end] [s]")
        else:
            argument = tuple(_time(time, where) for time in argument)
            if not argument[0] < argument[1]:
                raise LessonError(f"{where}: {statistic} starts at {argument[0]:g} s, not before its end")
    digits = table.get("round", 0)
    if not isinstance(digits, int) or isinstance(digits, bool):
        raise LessonError(f"{where}: round must be a whole number of decimals")
    try:
        scale = float(table.get("scale", 1.0))
    except (TypeError, ValueError):
        raise LessonError(f"{where}: scale must be a number") from None
    return Figure(statistic, argument, column, table.get("run"), scale, digits)


def figure_text(value, digits, mark="."):
    """``value`` rounded to ``digits`` decimals (-1 to the ten, ...) and written with decimal ``mark``."""
    return f"{round(value, digits) + 0.0:.{max(digits, 0)}f}".replace(".", mark)


def _inside(times, start, end):
    """Which of ``times`` are inside ``[start, end]`` [s], either end included."""
    return (times >= start - 1e-9) & (times <= end + 1e-9)


STATISTIC = {"mean": np.mean, "max": np.max, "min": np.min, "ripple": lambda values: np.ptp(values) / 2.0}
"""The statistics of a column over a window but its drop."""


def _value(figure, run, where):
    """The value of ``figure`` in ``run`` (a model Result), scaled."""
    statistic, argument = figure.statistic, figure.argument
    if statistic == "parameter":
        value = run.parameters[argument]
    elif statistic == "summary":
        value = BY_SUMMARY[argument].function(run, run.events)
    elif statistic == "response":
        # Imported here: the bench's inputs list the lessons, so this module is read before the bench's.
        from ..bench.transmissibility import ripple_amplitude

        try:
            value = ripple_amplitude(run.parameters, figure.column, argument)
        except ModelInputError as error:
            raise LessonError(f"{where}: {error}") from None
    else:
        times, values = np.asarray(run["time_s"]), np.asarray(run[figure.column], dtype=float)
        span = argument if statistic in WINDOWS else (argument,)
        if not (times[0] - 1e-9 <= span[0] and span[-1] <= times[-1] + 1e-9):
            when = ", ".join(f"{time:g}" for time in span)
            raise LessonError(f"{where}: {statistic} {when} s is outside its run, {times[0]:g} to {times[-1]:g} s")
        if statistic == "at":
            value = np.interp(argument, times, values)
        elif statistic == "drop":
            before, after = np.interp(argument, times, values)
            value = 1.0 - after / before
        else:
            value = STATISTIC[statistic](values[_inside(times, *argument)])
    if not isinstance(value, (int, float, np.floating)) or not math.isfinite(value):
        raise LessonError(f"{where}: its run gives {value!r}, not a number")
    return figure.scale * float(value)


def figure_values(lesson):
    """``{name: value}`` of every figure of ``lesson``, unrounded, from the runs the bench would show."""
    # Imported here: the bench's inputs list the lessons, so this module is read before the bench's.
    from ..bench.setups import lesson_run

    quoted_runs = {figure.run for figure in lesson.figures.values()}
    runs = {run: lesson_run(lesson.mode, lesson.setups[run].settings) for run in quoted_runs}
    return {
        name: _value(figure, runs[figure.run], f"lesson {lesson.name}, figure {name}")
        for name, figure in lesson.figures.items()
    }


def shows(columns, start, end, check):
    """Whether ``columns`` (a run's) show ``check`` over ``[start, end]`` [s] (module docstring)."""
    times, values = np.asarray(columns["time_s"]), np.asarray(columns[check["column"]], dtype=float)
    span = float(np.nanmax(values) - np.nanmin(values)) or 1.0
    inside = values[_inside(times, start, end)]
    if inside.size < 2:
        return False
    first, last, mean = inside[0], inside[-1], float(np.mean(inside))
    change = CHANGE * span
    # Exclusive: a rise ends near its top and a fall near its bottom; what passes a higher top in between peaks;
    # what swings to and fro about its mean ripples, whatever tops it passes.
    deviation = np.sign(inside - mean)
    crossings = np.count_nonzero(np.diff(deviation[deviation != 0]))
    ripples = crossings >= RIPPLE_CROSSINGS and np.ptp(inside) >= change
    peak = np.max(inside) - max(first, last) >= change and not ripples
    shown = {
        "rises": last - first >= change and not peak and not ripples,
        "falls": first - last >= change and last - np.min(inside) < change and not ripples,
        "holds": np.ptp(inside) <= STEADY * span,
        "peaks": peak,
        "ripples": ripples,
    }[check["trend"]]
    return bool(shown and mean < check.get("below", np.inf) and mean > check.get("above", -np.inf))
