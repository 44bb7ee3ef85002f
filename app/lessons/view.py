"""The lesson on the page: its text, the question at each stop, the explanation, over ``LessonSession``."""

import re
from pathlib import Path

import panel as pn
import param
from panel.custom import JSComponent

from ..i18n import word
from .files import NO_LESSON
from .state import LessonSession, to_html

_MATH_MARKS = re.compile(r"[$\\]")
"""What a question's LaTeX adds that a screen reader should not spell out."""


def rich_text(text):
    """A lesson's Markdown with its LaTeX, rendered by KaTeX in the browser."""
    return pn.pane.LaTeX(to_html(text), renderer="katex", sizing_mode="stretch_width", margin=(0, 10))


class ChoiceButtons(JSComponent):
    """A lesson's choices, a button each, the chosen one pressed (``aria-pressed``): Bokeh's button groups say
    nothing of which is chosen to a screen reader."""

    options = param.List(default=[], doc="The choices' texts, in the order offered.")
    value = param.Integer(default=None, allow_None=True, doc="The index in ``options`` of the one chosen.")
    disabled = param.Boolean(default=False)
    label = param.String(default="", doc="The group's accessible name: the question.")

    _esm = Path(__file__).parents[1] / "bench" / "js" / "choices.js"


class LessonPanel(pn.viewable.Viewer):
    """What the lesson says and asks now; hidden while no lesson is chosen.

    Its parts are built once and updated: replacing widgets that were just clicked makes Bokeh warn."""

    lesson = param.ClassSelector(class_=LessonSession)
    language = param.String(default="en")
    shown = param.Callable(
        default=lambda: None, doc="shown(): a question or an explanation is on show (BenchView.show_focus)."
    )
    need = param.Callable(
        default=lambda extension, then: then(),
        doc="need(extension, then): then() once the page has loaded the extension (BenchView.need).",
    )

    def __init__(self, **params):
        super().__init__(**params)
        # Its parts are built when a first lesson starts: most pages never open one.  Till then it holds a
        # spacer, as Bokeh warns of an empty layout.
        self.body = pn.Column(
            pn.Spacer(height=0, margin=0),
            sizing_mode="stretch_width",
            visible=False,
            css_classes=["bench-lesson"],
            # Docked at the top of the view, so that the question stays beside the plot it asks about, which the
            # page brings up under it (app/bench/js/page.js showFocus); it scrolls within itself past half the view.
            styles={
                "border": "2px solid #f0c040",
                "border-radius": "6px",
                "background": "#fffbea",
                "padding": "4px",
                "position": "sticky",
                "top": "0",
                "z-index": "10",
                "max-height": "50vh",
                "overflow-y": "auto",
            },
        )
        self.action = None
        self.lesson.param.watch(self.render, ["stage", "step", "choice"])
        self.param.watch(self.render, "language")
        self.render()

    def _build_then_render(self):
        if self.action is None:  # a change of the lesson while the page loaded KaTeX asked again
            self._build()
        self.render()

    def _build(self):
        margin = (0, 10)
        self.title = pn.pane.Markdown("", margin=margin, styles={"font-weight": "bold", "font-size": "1.15em"})
        self.header = pn.pane.Markdown("", margin=margin)
        self.text = rich_text("")
        self.choices = ChoiceButtons(margin=margin, sizing_mode="stretch_width")
        self.choices.param.watch(self._on_choice, "value")
        self.skip = pn.widgets.Button(label="", color="light", margin=margin)
        self.skip.on_click(lambda _: self.lesson.skip())
        self.note = pn.pane.Markdown("", margin=margin)
        self.verdict = pn.pane.Alert("", margin=margin)
        self.explanation = rich_text("")
        self.action = pn.widgets.Button(label="", color="primary", margin=margin)
        self.action.on_click(self._on_action)
        self.body.objects = [
            pn.Row(self.title, self.header),
            self.text,
            self.choices,
            self.skip,
            self.note,
            self.verdict,
            self.explanation,
            self.action,
        ]

    def _on_choice(self, event):
        session = self.lesson
        if session.stage == "question" and event.new is not None:
            session.answer(session.choice_order()[event.new])

    def _on_action(self, _):
        session = self.lesson
        if session.stage == "intro":
            session.begin()
        elif session.stage == "done":
            session.bench.lesson = NO_LESSON
        else:
            session.go_on()

    def render(self, *_):
        session, language = self.lesson, self.language
        lesson, stage = session.lesson, session.stage
        self.body.visible = lesson is not None and stage != "off"
        if not self.body.visible:
            return
        if self.action is None:
            # KaTeX's script is loaded on a page when its first lesson starts (app/on_demand.py).
            self.need("katex", self._build_then_render)
            return
        say = lambda key, **values: word(key, language, **values)  # noqa: E731
        steps = len(lesson.steps)
        shown = {"header", "text", "action"}
        self.title.object = lesson.title[language]
        if stage == "intro":
            self.text.object = to_html(lesson.intro[language])
            self.action.label = say("lesson.begin")
            shown -= {"header"}
        elif stage == "done":
            done = "lesson.done_skipped" if session.skipped else "lesson.done"
            self.header.object = say(done, right=session.right, steps=steps, skipped=session.skipped)
            self.action.label = say("lesson.close")
            shown -= {"text"}
        else:
            step = session.current
            header = say("lesson.step", step=session.step + 1, steps=steps)
            if session.choice is not None:
                header += " · " + say("lesson.phase", phase=step.phase[language])
            self.header.object = f"**{header}**"
            self.text.object = to_html(step.question[language])
            self.action.label = say("lesson.continue")
            shown = {"header", "action"} | self._step(session, step, stage, say)
        self.skip.label = say("lesson.skip")
        for name in ("header", "text", "choices", "skip", "note", "verdict", "explanation", "action"):
            getattr(self, name).visible = name in shown
        self.action.disabled = stage in ("playing", "question")
        if stage in ("question", "explained"):
            self.shown()

    def _step(self, session, step, stage, say):
        """Fill the step's parts for ``stage``; the names of those to show."""
        language = self.language
        labels = [choice[language] for choice in step.choices]
        order = session.choice_order()
        chosen = None if session.choice is None else labels[session.choice]
        self.choices.param.update(
            options=[labels[index] for index in order],
            value=None if session.choice is None else order.index(session.choice),
            disabled=stage != "question",
            label=_MATH_MARKS.sub("", step.question[language]),
        )
        if stage == "question":
            self.note.object = say("lesson.predict")
            return {"text", "choices", "skip", "note"}
        if stage in ("answered", "playing"):
            if session.passed:
                self.note.object = say("lesson.skipped_note") + (
                    "  \n" + say("lesson.playing") if stage == "playing" else ""
                )
                return {"text", "choices", "note"}
            if chosen is None:  # on the way to the question, which it does not tell yet
                self.note.object = say("lesson.playing")
                return {"note"}
            self.note.object = say("lesson.your_choice", choice=chosen) + (
                "  \n" + say("lesson.playing") if stage == "playing" else ""
            )
            return {"text", "choices", "note"}
        right = session.choice == step.answer
        verdict = "lesson.skipped" if session.passed else "lesson.right" if right else "lesson.wrong"
        self.verdict.param.update(
            object=say(verdict, answer=labels[step.answer]),
            alert_type="info" if session.passed else "success" if right else "warning",
        )
        self.explanation.object = to_html(step.text[language])
        return {"text", "choices", "verdict", "explanation"}

    def __panel__(self):
        return self.body
