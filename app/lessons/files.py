"""Lessons as files: a run played in steps, each asking the student to predict a phase before it is shown.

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
    trend = "rises"                         # rises | falls | holds | peaks | ripples
    below = 80.0                            # optional: the phase's mean is below (or ``above``) this

``check`` is what makes the right answer right: the test suite runs each lesson's scenario and
asserts that its run shows every step's check (``figures.shows``).  ``state.LessonSession`` plays a lesson
on a ``BenchSession``; no module of a lesson imports Panel.

A number its intro, questions, choices and explanations quote from a run is not typed in: the prose (not
its math, whose braces are LaTeX's) writes ``{name}``, and ``[figures]`` defines it as a quantity of the
lesson's run, or of one of ``[runs]`` (``run = NAME``): a column's value ``at = t`` [s]; its ``mean``, ``max``
or ``min`` over ``[start, end]``; its ``drop`` from start to end, a share of its value at start; its
``ripple`` over ``[start, end]``, half its swing from lowest to highest; a ``summary = KEY`` of
``model.summary``; a model ``parameter = NAME``; or the ``response = COUPLING`` of a speed column, the
amplitude the setup's torque ripple gives it by the linearised response (``model.response``) with that
coupling, ``"rigid"`` for a shaft that no run of a steady start can have.  It is multiplied by ``scale`` (100
for a share in per cent) and shown rounded to ``round`` decimals (0 by default, -2 to the hundred) in the
language's decimal mark (catalogue ``format.decimal_mark``).  ``state.filled`` computes a lesson's figures once,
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
import tomllib

from model.messages import TEMPLATES
from model.schema import COLUMN_NAMES

from .. import assets
from ..i18n import ENGLISH, Word
from ..modes import MODES
from .figures import TRENDS, LessonError, parse_figure, quotes

NO_LESSON = "none"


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
    figures = {figure: parse_figure(figure, table, runs, where) for figure, table in figures.items()}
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


def quoting(lesson, change):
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
