"""Lessons: a run played in steps, each asking the student to predict a phase before it is shown.

A lesson is a TOML file in ``assets/lessons/`` (adding a lesson is adding a file)::

    mode = "mode1"                          # the mode it plays (app.modes.MODES)
    order = 1                               # its place in the picker
    title = {en = "...", fr = "..."}        # English, and any other language (see below)
    intro = {en = "...", fr = "..."}        # Markdown; a $$...$$ block is rendered as LaTeX
    [settings]                              # optional: inputs set when the lesson starts
    fill_percent = 50.0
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

A lesson is content, not the dashboard's words: its texts stay in its file, not in the catalogues.  Each
text needs its English and takes any other language the file gives; in a language it lacks, it is shown in
English (``Texts``), so that a new language's catalogue does not wait for every lesson to be translated.
"""

import dataclasses
import functools
import html
import re
import secrets
import tomllib

import numpy as np
import param
from markdown_it import MarkdownIt

from model.schema import COLUMN_NAMES

from .. import assets
from ..i18n import ENGLISH, Word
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


class LessonError(ValueError):
    """A lesson file that cannot be used; the message names the file and what is wrong."""


class Texts(dict):
    """A lesson's text by language, ``texts[language]``: its English where it has none in that language."""

    def __missing__(self, language):
        return self[ENGLISH]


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


def _texts(table, key, where):
    texts = table.get(key)
    if not isinstance(texts, dict) or not isinstance(texts.get(ENGLISH), str):
        raise LessonError(f"{where}: {key} needs a table of texts by language, English ({ENGLISH}) among them")
    wrong = [language for language, text in texts.items() if not isinstance(text, str)]
    if wrong:
        raise LessonError(f"{where}: {key} in {', '.join(wrong)} must be text")
    return Texts(texts)


def _step(table, index, where):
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
        _texts({"choice": choice}, "choice", f"{where}, choice {number + 1}") for number, choice in enumerate(choices)
    )
    if check.get("column") not in COLUMN_NAMES or check.get("trend") not in TRENDS:
        raise LessonError(f"{where}: check needs a schema column and a trend, one of {', '.join(TRENDS)}")
    return Step(
        _texts(table, "phase", where),
        start,
        end,
        _texts(table, "question", where),
        choices,
        answer,
        _texts(table, "text", where),
        check,
    )


def parse_lesson(name, data):
    """A Lesson from the table of file ``name``; a LessonError names what is wrong."""
    where = f"lesson {name}"
    if data.get("mode") not in MODES:
        raise LessonError(f"{where}: mode must be one of {', '.join(MODES)}")
    settings = data.get("settings", {})
    if not isinstance(settings, dict):
        raise LessonError(f"{where}: settings must be a table of inputs")
    steps = tuple(_step(table, index, where) for index, table in enumerate(data.get("steps", [])))
    if not steps:
        raise LessonError(f"{where}: has no steps")
    for before, after in zip(steps, steps[1:], strict=False):
        if after.start < before.end:
            raise LessonError(f"{where}: a step starts at {after.start:g} s, before the previous ends")
    return Lesson(
        name,
        data["mode"],
        int(data.get("order", 99)),
        _texts(data, "title", where),
        _texts(data, "intro", where),
        dict(settings),
        steps,
    )


def check_settings(inputs):
    """Refuse a lesson whose settings are not number inputs of ``inputs`` (``{key: Input}``) inside their range."""
    for lesson in lessons():
        for key, value in lesson.settings.items():
            if key not in inputs or inputs[key].is_choice or not inputs[key].accepts(value):
                raise LessonError(
                    f"lesson {lesson.name}: setting {key} = {value!r} is not a number input inside its range"
                )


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
    return next(lesson for lesson in lessons() if lesson.name == name)


def shows(columns, start, end, check):
    """Whether ``columns`` (a run's) show ``check`` over ``[start, end]`` [s] (module docstring)."""
    times, values = np.asarray(columns["time_s"]), np.asarray(columns[check["column"]], dtype=float)
    span = float(np.nanmax(values) - np.nanmin(values)) or 1.0
    inside = values[(times >= start - 1e-9) & (times <= end + 1e-9)]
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
        return None if self.bench.lesson == NO_LESSON else by_name(self.bench.lesson)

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


_MATH = re.compile(r"\$\$.+?\$\$|\$[^$\n]+?\$", re.S)


def to_html(text):
    """A lesson's Markdown as HTML, its ``$...$`` and ``$$...$$`` math left whole for KaTeX to render
    (Markdown would take the backslashes of the LaTeX as escapes)."""
    held = []

    def hold(match):
        held.append(html.escape(match.group(0), quote=False))
        return f"MATH{len(held) - 1}HELD"

    body = MarkdownIt("commonmark").render(_MATH.sub(hold, text))
    return re.sub(r"MATH(\d+)HELD", lambda match: held[int(match.group(1))], body)
