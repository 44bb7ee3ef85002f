"""Lessons: a run played in steps, each asking the student to predict a phase before it is shown.

A lesson is a TOML file in ``assets/lessons/`` (adding a lesson is adding a file)::

    mode = "braking"                        # the mode it plays (app.modes.MODES)
    order = 7                               # its place in the picker
    expects_warning = "run.plug_melted"     # optional: the warning its run is about (a model.messages id)
    title = {en = "...", fr = "..."}        # English, and any other language (see below)
    intro = {en = "... {service_speed} rpm ...", fr = "... {service_speed} tr/min ..."}
                                            # Markdown; a $$...$$ block is rendered as LaTeX
    [settings]                              # optional: inputs set when the lesson starts
    fill_percent = 50.0
    [runs.service]                          # optional: another setup its texts quote or ask the student to try:
    fill_percent = 80.0                     #   inputs over [settings], and optionally expects_warning
    [figures]                               # every {name} its texts quote, each a quantity of a run
    service_speed = {run = "service", column = "turbine_speed_rpm", at = 0.9}
    half_slip = {column = "slip", mean = [0.5, 1.0], scale = 100.0, round = 1}
    [[steps]]                               # in time order
    phase = {en = "Linear increase", fr = "..."}
    start = 1.0                             # [s] the playback pauses here and asks
    end = 1.2                               # [s] the phase ends: it pauses, explains, and marks [start, end]
    question = {en = "...", fr = "..."}
    choices = [{en = "...", fr = "..."}, ...]
    answer = 0                              # the index of the right choice
    text = {en = "...", fr = "..."}         # the explanation, shown at ``end``
    [steps.check]                           # what the run shows over [start, end]
    column = "turbine_torque_Nm"            # a column of model.schema
    trend = "rises"                         # rises | falls | holds | peaks
    below = 80.0                            # optional: the phase's mean is below (or ``above``) this

``check`` is what makes the right answer right: the test suite runs each lesson's scenario and
asserts that its run shows every step's check (``shows``).  ``LessonSession`` plays a lesson on a
``BenchSession``; it has no Panel import.

A number its intro, questions, choices and explanations quote from a run is not typed in: the prose (not
its math, whose braces are LaTeX's) writes ``{name}``, and ``[figures]`` defines it as a quantity of the
lesson's run, or of one of ``[runs]`` (``run = NAME``): a column's value ``at = t`` [s]; its ``mean``, ``max``
or ``min`` over ``[start, end]``; its ``drop`` from start to end, a share of its value at start; a
``summary = KEY`` of ``model.summary``; or a model ``parameter = NAME``.  It is multiplied by ``scale`` (100
for a share in per cent) and shown rounded to ``round`` decimals (0 by default, -2 to the hundred) in the
language's decimal mark (catalogue ``format.decimal_mark``).  ``filled`` computes a lesson's figures once,
from the runs the bench would show.  A ``{name}`` no figure defines, a figure no text quotes, or a
translation that quotes other figures than its English is refused.

Every setup of a lesson, its own and each of ``[runs]``, is one a student meets: the tests check that its
inputs are inside their ranges and that its run warns of nothing but its ``expects_warning``.  So a setting
a text asks the student to try is one of its ``[runs]``.

A lesson is content, not the dashboard's words: its texts stay in its file, not in the catalogues.  Each
text needs its English and takes any other language the file gives; in a language it lacks, it is shown in
English (``Texts``), so that a new language's catalogue does not wait for every lesson to be translated.
"""

import dataclasses
import functools
import html
import math
import re
import secrets
import tomllib

import numpy as np
import param
from markdown_it import MarkdownIt

from model.messages import TEMPLATES
from model.parameters import parameter_names
from model.schema import COLUMN_NAMES
from model.summary import BY_SUMMARY

from .. import assets
from ..i18n import ENGLISH, LANGUAGES, Word, word
from ..modes import MODES

TRENDS = ("rises", "falls", "holds", "peaks")
CHANGE = 0.10
"""A rise, fall or peak moves the column by at least this share of its range over the whole run; a rise
ends, and a fall ends, within it of the phase's top or bottom."""
STEADY = 0.02
"""A column holds while it stays within this share of its range over the whole run."""
NO_LESSON = "none"
STAGES = ("off", "intro", "playing", "question", "answered", "explained", "done")
ARRIVED = 1e-6
"""How close [s] to a stop a reported pause counts as there."""
STATISTICS = ("at", "mean", "max", "min", "drop", "summary", "parameter")
"""What a figure can be (module docstring); each its own key of the figure's table."""
FIGURE_OPTIONS = ("run", "column", "scale", "round")
WINDOWS = ("mean", "max", "min", "drop")
"""The statistics over two times, ``[start, end]``."""
_QUOTE = re.compile(r"\{(\w+)\}")
_MATH = re.compile(r"(\$\$.+?\$\$|\$[^$\n]+?\$)", re.S)


class LessonError(ValueError):
    """A lesson file that cannot be used; the message names the file and what is wrong."""


class Texts(dict):
    """A lesson's text by language, ``texts[language]``: its English where it has none in that language."""

    def __missing__(self, language):
        return self[ENGLISH]


@dataclasses.dataclass(frozen=True)
class Setup:
    """A setup of a lesson's mode: its inputs (``{input: value}``, the lesson's settings among them) and the
    id of the warning its run is about (None: it shows none)."""

    settings: dict
    expects_warning: str | None


@dataclasses.dataclass(frozen=True)
class Figure:
    """A quantity of a lesson's run that its texts quote (module docstring): ``statistic`` of ``column`` at
    or over ``argument`` (a time or a window [s], a summary's key or a parameter's name), of its setup
    ``run`` (None: the lesson's own), times ``scale``, shown with ``digits`` decimals."""

    statistic: str
    argument: object
    column: str | None
    run: str | None
    scale: float
    digits: int


@dataclasses.dataclass(frozen=True)
class Step:
    phase: dict
    start: float
    end: float
    question: dict
    choices: tuple
    answer: int
    text: dict
    check: dict


@dataclasses.dataclass(frozen=True)
class Lesson:
    name: str
    mode: str
    order: int
    title: dict
    intro: dict
    settings: dict
    steps: tuple
    expects_warning: str | None
    runs: dict
    figures: dict

    @property
    def setups(self):
        """``{name: Setup}`` of every run it plays or quotes: its own (None) and its ``[runs]``."""
        return {None: Setup(self.settings, self.expects_warning), **self.runs}


def quotes(text):
    """The names of the figures ``text`` quotes: its ``{name}`` fields outside its math."""
    return set(_QUOTE.findall(_MATH.sub(" ", text)))


def _texts(table, key, where, figures=None):
    """The Texts of ``table[key]``; with ``figures`` (a text that may quote them), each language's quoting
    those the English quotes, each one of ``figures``."""
    texts = table.get(key)
    if not isinstance(texts, dict) or not isinstance(texts.get(ENGLISH), str):
        raise LessonError(f"{where}: {key} needs a table of texts by language, English ({ENGLISH}) among them")
    wrong = [language for language, text in texts.items() if not isinstance(text, str)]
    if wrong:
        raise LessonError(f"{where}: {key} in {', '.join(wrong)} must be text")
    if figures is not None:
        english = quotes(texts[ENGLISH])
        for language, text in texts.items():
            quoted = quotes(text)
            unknown = sorted(quoted - figures.keys())
            if unknown:
                names = ", ".join(f"{{{name}}}" for name in unknown)
                raise LessonError(f"{where}: {key} in {language} quotes {names}, which [figures] does not define")
            if quoted != english:
                names = ", ".join(f"{{{name}}}" for name in sorted(quoted ^ english))
                raise LessonError(f"{where}: {key} in {language} and in English quote other figures ({names})")
    return Texts(texts)


def _setup(table, where):
    settings = dict(table)
    expected = settings.pop("expects_warning", None)
    if expected is not None and expected not in TEMPLATES:
        raise LessonError(f"{where}: expects_warning {expected!r} is not the id of a model message (run.plug_melted)")
    return Setup(settings, expected)


def _time(value, where):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise LessonError(f"{where}: {value!r} is not a time [s]") from None


def _figure(name, table, runs, where):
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
    if statistic not in ("summary", "parameter"):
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


def _step(table, index, where, figures):
    where = f"{where}, step {index + 1}"
    try:
        start, end = float(table["start"]), float(table["end"])
        choices = tuple(table["choices"])
        answer, check = table["answer"], dict(table["check"])
    except (KeyError, TypeError, ValueError) as error:
        raise LessonError(f"{where}: needs numbers start and end, choices, answer and check ({error})") from None
    if not start < end:
        raise LessonError(f"{where}: start {start:g} s is not before end {end:g} s")
    if len(choices) < 2 or not isinstance(answer, int) or not 0 <= answer < len(choices):
        raise LessonError(f"{where}: answer must index one of two or more choices")
    choices = tuple(
        _texts({"choice": choice}, "choice", f"{where}, choice {number + 1}", figures)
        for number, choice in enumerate(choices)
    )
    if check.get("column") not in COLUMN_NAMES or check.get("trend") not in TRENDS:
        raise LessonError(f"{where}: check needs a schema column and a trend, one of {', '.join(TRENDS)}")
    return Step(
        _texts(table, "phase", where),
        start,
        end,
        _texts(table, "question", where, figures),
        choices,
        answer,
        _texts(table, "text", where, figures),
        check,
    )


def parse_lesson(name, data):
    """A Lesson from the table of file ``name``; a LessonError names what is wrong."""
    where = f"lesson {name}"
    if data.get("mode") not in MODES:
        raise LessonError(f"{where}: mode must be one of {', '.join(MODES)}")
    settings, runs, figures = (data.get(key, {}) for key in ("settings", "runs", "figures"))
    if not isinstance(settings, dict):
        raise LessonError(f"{where}: settings must be a table of inputs")
    if not isinstance(runs, dict) or not all(isinstance(run, dict) for run in runs.values()):
        raise LessonError(f"{where}: runs must be a table of runs, each a table of inputs")
    if not isinstance(figures, dict):
        raise LessonError(f"{where}: figures must be a table of figures")
    own = _setup({"expects_warning": data.get("expects_warning"), **settings}, where)
    runs = {run: _setup({**settings, **table}, f"{where}, run {run}") for run, table in runs.items()}
    figures = {figure: _figure(figure, table, runs, where) for figure, table in figures.items()}
    steps = tuple(_step(table, index, where, figures) for index, table in enumerate(data.get("steps", [])))
    if not steps:
        raise LessonError(f"{where}: has no steps")
    for before, after in zip(steps, steps[1:], strict=False):
        if after.start < before.end:
            raise LessonError(f"{where}: a step starts at {after.start:g} s, before the previous ends")
    lesson = Lesson(
        name,
        data["mode"],
        int(data.get("order", 99)),
        _texts(data, "title", where),
        _texts(data, "intro", where, figures),
        own.settings,
        steps,
        own.expects_warning,
        runs,
        figures,
    )
    quoted = set().union(*(quotes(texts[ENGLISH]) for texts in _quoting_texts(lesson)))
    unquoted = sorted(figures.keys() - quoted)
    if unquoted:
        raise LessonError(f"{where}: no text quotes figure {', '.join(unquoted)} of [figures]")
    return lesson


def _quoting_texts(lesson):
    """Each text of ``lesson`` that may quote a figure: its intro, questions, choices and explanations."""
    yield lesson.intro
    for step in lesson.steps:
        yield from (step.question, *step.choices, step.text)


def _quoting(lesson, change):
    """``lesson`` with each of its ``_quoting_texts`` ``change(texts)``."""
    steps = tuple(
        dataclasses.replace(
            step,
            question=change(step.question),
            choices=tuple(change(choice) for choice in step.choices),
            text=change(step.text),
        )
        for step in lesson.steps
    )
    return dataclasses.replace(lesson, intro=change(lesson.intro), steps=steps)


def check_settings(inputs):
    """Refuse a lesson whose settings, or a run's, are not number inputs of ``inputs`` (``{key: Input}``)
    inside their range."""
    for lesson in lessons():
        for run, setup in lesson.setups.items():
            for key, value in setup.settings.items():
                if key not in inputs or inputs[key].is_choice or not inputs[key].accepts(value):
                    where = f"lesson {lesson.name}" + ("" if run is None else f", run {run}")
                    raise LessonError(f"{where}: setting {key} = {value!r} is not a number input inside its range")


def read_lesson(path):
    name = path.stem
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as error:
        raise LessonError(f"lesson {name} ({path}): {error}") from None
    return parse_lesson(name, data)


@functools.cache
def lessons():
    """Every lesson, in the picker's order."""
    return tuple(
        sorted(
            (read_lesson(path) for path in assets("lessons", "*.toml")), key=lambda lesson: (lesson.order, lesson.name)
        )
    )


def lesson_choices():
    """``{identifier: its label in every language}`` for the picker, "no lesson" first."""
    return {
        NO_LESSON: Word(f"inputs.lesson.choices.{NO_LESSON}"),
        **{lesson.name: lesson.title for lesson in lessons()},
    }


def by_name(name):
    """Lesson ``name`` as its file has it, its figures as ``{name}`` fields (``filled`` writes them in)."""
    return next(lesson for lesson in lessons() if lesson.name == name)


def figure_text(value, digits, mark="."):
    """``value`` rounded to ``digits`` decimals (-1 to the ten, ...) and written with decimal ``mark``."""
    return f"{round(value, digits) + 0.0:.{max(digits, 0)}f}".replace(".", mark)


def _inside(times, start, end):
    """Which of ``times`` are inside ``[start, end]`` [s], either end included."""
    return (times >= start - 1e-9) & (times <= end + 1e-9)


def _value(figure, run, where):
    """The value of ``figure`` in ``run`` (a model Result), scaled."""
    statistic, argument = figure.statistic, figure.argument
    if statistic == "parameter":
        value = run.parameters[argument]
    elif statistic == "summary":
        value = BY_SUMMARY[argument].function(run, run.events)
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
            value = {"mean": np.mean, "max": np.max, "min": np.min}[statistic](values[_inside(times, *argument)])
    if not isinstance(value, (int, float, np.floating)) or not math.isfinite(value):
        raise LessonError(f"{where}: its run gives {value!r}, not a number")
    return figure.scale * float(value)


def figure_values(lesson):
    """``{name: value}`` of every figure of ``lesson``, unrounded, from the runs the bench would show."""
    # Imported here: the bench's inputs list the lessons, so this module is read before the bench's.
    from ..bench.state import lesson_run

    quoted_runs = {figure.run for figure in lesson.figures.values()}
    runs = {run: lesson_run(lesson.mode, lesson.setups[run].settings) for run in quoted_runs}
    return {
        name: _value(figure, runs[figure.run], f"lesson {lesson.name}, figure {name}")
        for name, figure in lesson.figures.items()
    }


@functools.cache
def filled(name):
    """Lesson ``name`` with the figures its texts quote written in, in each language's decimal mark
    (module docstring); a lesson's figures are the same for every session, so computed once."""
    lesson = by_name(name)
    values = figure_values(lesson)

    def fill(text, language):
        # A language no catalogue has is never shown: its mark does not matter.
        mark = word("format.decimal_mark", language if language in LANGUAGES else ENGLISH)
        figures = {figure: figure_text(values[figure], lesson.figures[figure].digits, mark) for figure in values}
        pieces = _MATH.split(text)  # prose, math, prose...: the math as it is
        pieces[::2] = [_QUOTE.sub(lambda match: figures[match.group(1)], prose) for prose in pieces[::2]]
        return "".join(pieces)

    return _quoting(lesson, lambda texts: Texts({language: fill(text, language) for language, text in texts.items()}))


def shows(columns, start, end, check):
    """Whether ``columns`` (a run's) show ``check`` over ``[start, end]`` [s] (module docstring)."""
    times, values = np.asarray(columns["time_s"]), np.asarray(columns[check["column"]], dtype=float)
    span = float(np.nanmax(values) - np.nanmin(values)) or 1.0
    inside = values[_inside(times, start, end)]
    if inside.size < 2:
        return False
    first, last, mean = inside[0], inside[-1], float(np.mean(inside))
    change = CHANGE * span
    # Exclusive: a rise ends near its top and a fall near its bottom; what passes a higher top in between peaks.
    peak = np.max(inside) - max(first, last) >= change
    shown = {
        "rises": last - first >= change and not peak,
        "falls": first - last >= change and last - np.min(inside) < change,
        "holds": np.ptp(inside) <= STEADY * span,
        "peaks": peak,
    }[check["trend"]]
    return bool(shown and mean < check.get("below", np.inf) and mean > check.get("above", -np.inf))


class LessonSession(param.Parameterized):
    """A lesson played on one bench: intro, then for each step a question at its start and its explanation
    at its end, then the run to its end.  The bench's ``lesson`` input chooses it."""

    stage = param.Selector(default="off", objects=list(STAGES))
    step = param.Integer(default=0, doc="The step on show.")
    choice = param.Integer(default=None, allow_None=True, doc="The student's prediction for the step on show.")
    right = param.Integer(default=0, doc="How many predictions were right so far.")
    skipped = param.Integer(default=0, doc="How many questions were skipped so far.")
    passed = param.Boolean(default=False, doc="The question on show was skipped, not answered.")
    focus = param.String(default="", doc="The column the step on show asks about, which the plots bring forward.")
    limit = param.Number(
        default=None,
        allow_None=True,
        doc="How far [s] the page may reveal the run now: not past the question open or next (None: to the end).",
    )
    phases = param.List(default=[], doc="The phases explained so far: {start_s, end_s, label: {language: text}}.")

    seed = param.Integer(
        default=None, allow_None=True, doc="Shuffles each step's choices (None: an order of its own per session)."
    )

    def __init__(self, bench, **params):
        super().__init__(**params)
        if self.seed is None:
            self.seed = secrets.randbits(32)
        self.bench = bench
        self._target = None
        bench.param.watch(self._on_lesson, "lesson")
        bench.param.watch(self._on_mode, "mode")
        bench.param.watch(self._on_status, "status")
        self.param.watch(self._set_view, ["stage", "step"])
        self._on_lesson()

    @property
    def lesson(self):
        """The lesson chosen, its figures filled in (``filled``); None for none."""
        return None if self.bench.lesson == NO_LESSON else filled(self.bench.lesson)

    @property
    def current(self):
        return self.lesson.steps[self.step]

    def _on_lesson(self, *_):
        lesson = self.lesson
        self._target = None
        self.param.update(
            stage="off" if lesson is None else "intro", step=0, choice=None, right=0, skipped=0, passed=False, phases=[]
        )
        if lesson is None:
            return
        self.bench.set_up(lesson.mode, **lesson.settings)
        # The intro shows the bench at t = 0, not the finished run: that would answer the questions.
        self.bench.show_from_start()

    def _set_view(self, *_):
        stage = self.stage
        if stage in ("off", "done"):
            limit = None
        elif stage == "intro":
            limit = 0.0
        elif stage in ("question", "answered"):
            limit = self.current.start
        elif stage == "explained":
            limit = self.current.end
        else:
            limit = self._target
        self.param.update(limit=limit, focus="" if stage in ("off", "intro", "done") else self.current.check["column"])

    def _on_mode(self, *_):
        # Choosing another mode leaves the lesson.
        if self.lesson is not None and self.bench.mode != self.lesson.mode:
            self.bench.lesson = NO_LESSON

    def _play_to(self, time, from_start=False):
        self._target = time
        self.stage = "playing"
        self.bench.play_until(time, restart=from_start)

    def begin(self):
        if self.stage == "intro":
            self._play_to(self.current.start, from_start=True)

    def choice_order(self, step=None):
        """The order the choices of ``step`` (the one on show) are offered in: indices into its ``choices``,
        shuffled by ``seed``, the same in every language."""
        step = self.step if step is None else step
        count = len(self.lesson.steps[step].choices)
        return [int(index) for index in np.random.default_rng([self.seed, step]).permutation(count)]

    def skip(self):
        """Go on without a prediction: counted as skipped, the phase then shown as if answered."""
        if self.stage == "question":
            self.param.update(stage="answered", choice=None, passed=True, skipped=self.skipped + 1)

    def answer(self, index):
        if self.stage != "question" or not 0 <= index < len(self.current.choices):
            return
        self.param.update(stage="answered", choice=index, right=self.right + (index == self.current.answer))

    def go_on(self):
        """Continue: show the answer (play the phase), or go to the next step's question, or to the end."""
        if self.stage == "answered":
            self._play_to(self.current.end)
        elif self.stage == "explained":
            if self.step + 1 == len(self.lesson.steps):
                self._play_to(None)
                return
            start = self.lesson.steps[self.step + 1].start
            there = self.bench.time >= start - ARRIVED
            # One update, so that no view sees the next step with the last one's stage.
            self._target = None if there else start
            self.param.update(step=self.step + 1, choice=None, passed=False, stage="question" if there else "playing")
            if not there:
                self.bench.play_until(start)

    def _on_status(self, *_):
        bench = self.bench
        if self.stage != "playing":
            return
        if bench.status == "finished" and self._target is None:
            self.stage = "done"
        elif (
            bench.status in ("paused", "finished") and self._target is not None and bench.time >= self._target - ARRIVED
        ):
            self._arrived()

    def _arrived(self):
        step = self.current
        if self._target == step.start and self.choice is None:
            self.stage = "question"
            return
        self.phases = [*self.phases, {"start_s": step.start, "end_s": step.end, "label": step.phase}]
        self.stage = "explained"


def to_html(text):
    """A lesson's Markdown as HTML, its ``$...$`` and ``$$...$$`` math left whole for KaTeX to render
    (Markdown would take the backslashes of the LaTeX as escapes)."""
    held = []

    def hold(match):
        held.append(html.escape(match.group(0), quote=False))
        return f"MATH{len(held) - 1}HELD"

    body = MarkdownIt("commonmark").render(_MATH.sub(hold, text))
    return re.sub(r"MATH(\d+)HELD", lambda match: held[int(match.group(1))], body)
