"""The dashboard's widgets: number boxes, choices and sliders that answer at once, and the sidebar of inputs."""

import io

import panel as pn
import param

from .bench.state import BenchSession
from .compat import answer_after
from .i18n import word
from .inputs import INPUTS

VISUALLY_HIDDEN = (
    ":host .bk-slider-title {position: absolute; width: 1px; height: 1px; overflow: hidden; "
    "clip-path: inset(50%); white-space: nowrap;}"
)
"""A slider's title is its box's label again: kept for screen readers (js/controls.js names the handle by it),
not shown."""


ANSWER_AFTER_ACK_MS = 3
"""How long the server waits before handling a typed change [ms] (Panel's default, to merge bursts: 50 ms in
Panel 1.9, 20 ms in 1.11).

Not 0: Bokeh acknowledges each change the page sends, and with no wait Panel handles the change between the
frames of that acknowledgement, which holds the websocket's write lock; the answer then finds the lock taken
and Panel sends it 10 ms later.  The acknowledgement was written 0.3-2.5 ms after the change arrived
(timestamped on this machine)."""


@answer_after(ANSWER_AFTER_ACK_MS)
class NumberInput(pn.widgets.FloatInput):
    """A typed number, sent (nearly) at once: see ANSWER_AFTER_ACK_MS."""


@answer_after(ANSWER_AFTER_ACK_MS)
class Choice(pn.widgets.Select):
    """A select whose choice is sent (nearly) at once: see ANSWER_AFTER_ACK_MS."""


@answer_after(10)
class Slider(pn.widgets.FloatSlider):
    """A slider whose value is sent as it is dragged, not only on release.

    Panel merges the changes that reach the server within its wait (10 ms here) into the latest, so values
    that queued while a run was being computed cost one run.
    """


def number_input(parameter, label, step, **options):
    """A number box for ``parameter``. Its label says what it is: the param's doc as a hover tooltip would
    add two models to every page."""
    return NumberInput.from_param(parameter, label=label, step=step, description=None, **options)


def input_widgets(state, spec, language="en"):
    """The widgets of input ``spec`` (``inputs.INPUTS``) on ``state``: a choice, or a number box with its
    slider, if it has one."""
    parameter = state.param[spec.key]
    label = spec.text(language)
    if spec.buttons:
        return [
            pn.widgets.RadioButtonGroup.from_param(
                parameter, label=label, options=spec.options(language), description=None
            )
        ]
    if spec.is_choice:
        return [Choice.from_param(parameter, label=label, options=spec.options(language), description=None)]
    box = number_input(parameter, label, spec.step)
    if spec.slider is None:
        return [box]
    low, high = spec.slider
    return [
        box,
        Slider.from_param(
            parameter,
            label=label,
            start=low,
            end=high,
            step=(high - low) / 200,
            show_value=False,
            margin=(0, 10, 8, 10),
            stylesheets=[VISUALLY_HIDDEN],
        ),
    ]


class Controls(pn.viewable.Viewer):
    """The sidebar: every input of ``inputs.INPUTS`` (mode, parameters, playback, units, presentation), download."""

    state = param.ClassSelector(class_=BenchSession)

    def __init__(self, **params):
        super().__init__(**params)
        s = self.state
        self.widgets = {spec.key: input_widgets(s, spec, s.language) for spec in INPUTS}
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(s.csv()),
            filename=s.csv_filename(),
            label=word("dashboard.download_run", s.language),
            color="light",
        )
        self.heading = pn.pane.Markdown(f"**{word('dashboard.units_and_view', s.language)}**", margin=(10, 5, 0, 5))
        s.param.watch(lambda _: setattr(self.download, "filename", s.csv_filename()), "mode")
        self._language = s.language
        watched = sorted({spec.active_when[0] for spec in INPUTS if spec.active_when})
        if watched:
            s.param.watch(lambda _: self.show_active(), watched)
        self.show_active()

    def show_active(self):
        """Disable the inputs that do nothing in the set-up chosen, their number box saying why."""
        for spec in INPUTS:
            if spec.active_when is None:
                continue
            other, value = spec.active_when
            active = getattr(self.state, other) == value
            why = None if active else spec.inactive_reason[self._language]
            for widget in self.widgets[spec.key]:
                widget.disabled = not active
            self.widgets[spec.key][0].description = why

    def relabel(self, language):
        """Every label in ``language``; the values, identifiers, stay."""
        self._language = language
        self.show_active()
        for spec in INPUTS:
            for widget in self.widgets[spec.key]:
                widget.label = spec.text(language)
                if spec.is_choice:
                    widget.options = spec.options(language)
        self.download.label = word("dashboard.download_run", language)
        self.heading.object = f"**{word('dashboard.units_and_view', language)}**"

    def __panel__(self):
        inputs = [widget for spec in INPUTS if not spec.buttons for widget in self.widgets[spec.key]]
        buttons = [widget for spec in INPUTS if spec.buttons for widget in self.widgets[spec.key]]
        return pn.Column(*inputs, self.heading, *buttons, self.download, width=310)
