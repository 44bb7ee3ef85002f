"""A lesson played on a bench: ``LessonSession`` pauses the run at each stop, asks, explains and counts; the
lesson's texts with their figures written in (``filled``), and as HTML (``to_html``).  No Panel import; a
lesson's file and format are ``files``', what it reads of its runs ``figures``'.
"""

import functools
import html
import re
import secrets

import numpy as np
import param
from markdown_it import MarkdownIt

from ..i18n import ENGLISH, LANGUAGES, word
from .figures import MATH, QUOTE, figure_text, figure_values
from .files import NO_LESSON, Texts, by_name, quoting

STAGES = ("off", "intro", "playing", "question", "answered", "explained", "done")
ARRIVED = 1e-6
"""How close [s] to a stop a reported pause counts as there."""


@functools.cache
def filled(name):
    """Lesson ``name`` with the figures its texts quote written in, in each language's decimal mark
    (``files``); a lesson's figures are the same for every session, so computed once."""
    lesson = by_name(name)
    values = figure_values(lesson)

    def fill(text, language):
        # A language no catalogue has is never shown: its mark does not matter.
        mark = word("format.decimal_mark", language if language in LANGUAGES else ENGLISH)
        figures = {figure: figure_text(values[figure], lesson.figures[figure].digits, mark) for figure in values}
        pieces = MATH.split(text)  # prose, math, prose...: the math as it is
        pieces[::2] = [QUOTE.sub(lambda match: figures[match.group(1)], prose) for prose in pieces[::2]]
        return "".join(pieces)

    return quoting(lesson, lambda texts: Texts({language: fill(text, language) for language, text in texts.items()}))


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

    body = MarkdownIt("commonmark").render(MATH.sub(hold, text))
    return re.sub(r"MATH(\d+)HELD", lambda match: held[int(match.group(1))], body)
