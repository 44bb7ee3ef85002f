"""The families card: pin runs, sweep a parameter, compare them on two plots, download them.

A thin view over ``families.Families``.  Its two Bokeh figures are built once
and held by the server; each change of the family replaces their data
sources' data, which Panel sends to the page.  Its words are the catalogue's ``families.*``.
"""

import html
import io

import panel as pn
import param
from bokeh.layouts import column
from bokeh.models import ColumnDataSource, HoverTool, LabelSet, Legend
from bokeh.plotting import figure

from model.summary import BY_SUMMARY, SUMMARIES

from .. import decimals
from ..bench.plots import name_tools
from ..compat import sent_together
from ..i18n import render, word
from ..inputs import BY_KEY
from .state import SWEEP_RANGES, Families

FRAME_WIDTH = 520
"""The family plots' frame width [px], the same for both so that their time axes line up."""
TOOLS = "pan,box_zoom,wheel_zoom,reset,save"
WARNED_RING = "#b00020"
"""The red of an alarm's name on the family plots, and of the ring round a warned run's figure."""
NO_RING = "rgba(0, 0, 0, 0)"
SWATCH = '<span style="display:inline-block;width:14px;height:14px;background:{colour}"></span>'


def _family_figures(source, alarms):
    """Turbine speed over turbine torque against time, one line per run of ``source``, each relay trip and plug
    melt of ``alarms`` a cross on its run's line, named; the legend on the first.  Their words are set by
    ``FamilyPanel.relabel``."""
    speed = figure(height=240, frame_width=FRAME_WIDTH, min_border_left=70, tools=TOOLS)
    torque = figure(height=220, frame_width=FRAME_WIDTH, min_border_left=70, x_range=speed.x_range, tools=TOOLS)
    # Outside the frame, so that it hides no curve; the second plot's frame is as wide, with no legend.
    # Twelve rows fit the plot's height: a full family (six pins, ten swept runs) takes two columns.
    speed.add_layout(
        Legend(label_text_font_size="9pt", label_height=14, glyph_height=14, spacing=0, padding=4, nrows=12), "right"
    )
    speed.multi_line(
        xs="time_s",
        ys="turbine_speed_rpm",
        line_color="colour",
        line_width=2,
        source=source,
        legend_field="label",
        name="family_speed",
    )
    torque.multi_line(
        xs="time_s", ys="turbine_torque_Nm", line_color="colour", line_width=2, source=source, name="family_torque"
    )
    for plot, y in ((speed, "turbine_speed_rpm"), (torque, "turbine_torque_Nm")):
        plot.scatter(
            x="time_s", y=y, source=alarms, marker="x", size=14, line_width=3, color="colour", name=f"alarms-{y}"
        )
        plot.add_layout(
            LabelSet(
                x="time_s",
                y=y,
                text="label",
                source=alarms,
                x_offset=-8,
                text_align="right",  # alarms come late in a run: their names stand left of them, inside the plot
                y_offset=4,
                text_font_size="9pt",
                text_color=WARNED_RING,
            )
        )
    return column(speed, torque)


def _summary_figure(source):
    plot = figure(height=300, width=460, tools=TOOLS)
    plot.line(x="value", y="figure", source=source, line_color="#777777")
    # A run that tripped the relay, melted the plug or was over-filled: ringed in red, as its figure comes from it.
    plot.scatter(x="value", y="figure", source=source, size=17, fill_alpha=0, line_color="ring", line_width=2)
    points = plot.scatter(x="value", y="figure", source=source, color="colour", size=9)
    plot.add_tools(
        HoverTool(
            renderers=[points],
            tooltips="@label: @figure{0-4} @warned",
            formatters={"@figure": decimals.hover(decimals.POINT)},
        )
    )
    return plot


class FamilyPanel(pn.viewable.Viewer):
    """Pin, sweep and compare runs (``Families``) on this page."""

    families = param.ClassSelector(class_=Families)
    language = param.String(default="en", doc="The language of the card's words.")

    def __init__(self, **params):
        super().__init__(**params)
        f = self.families
        self.pin = pn.widgets.Button(color="primary")
        self.pin.on_click(lambda _: f.pin())
        self.pin_rows = pn.Column(sizing_mode="stretch_width")
        self._pins_key = None
        self.field = pn.widgets.Select(value="fill_percent", options=list(SWEEP_RANGES))
        self.low = pn.widgets.FloatInput(width=110)
        self.high = pn.widgets.FloatInput(width=110)
        self.steps = pn.widgets.IntInput(value=5, width=80)
        self.field.param.watch(self._on_field, "value")
        self.sweep = pn.widgets.Button(color="primary")
        self.sweep.on_click(
            lambda _: f.start_sweep(self.field.value, self.low.value, self.high.value, self.steps.value)
        )
        self.cancel = pn.widgets.Button(color="warning", disabled=True)
        self.cancel.on_click(lambda _: f.cancel_sweep())
        self.progress = pn.pane.Str("", sizing_mode="stretch_width")
        self.error = pn.pane.Alert("", alert_type="danger", visible=False, sizing_mode="stretch_width")
        self.runs_source = ColumnDataSource(name="family_runs")
        self.alarms_source = ColumnDataSource(name="family_alarms")
        self.summary_source = ColumnDataSource(name="family_summary")
        self.figure_choice = pn.widgets.Select(options=[summary.key for summary in SUMMARIES], width=260)
        self.figure_choice.param.watch(self._draw_summary, "value")
        self.family_plot = _family_figures(self.runs_source, self.alarms_source)
        self.summary_plot = _summary_figure(self.summary_source)
        self.download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(f.csv()), filename=f.csv_filename(), color="light"
        )
        sweep = pn.Row(
            self.field, self.low, self.high, self.steps, self.sweep, self.cancel, sizing_mode="stretch_width"
        )
        # Side by side where the page is wide enough, else one under the other.
        plots = pn.FlexBox(
            pn.pane.Bokeh(self.family_plot), pn.Column(self.figure_choice, pn.pane.Bokeh(self.summary_plot))
        )
        self.card = pn.Card(
            self.error,
            self.pin,
            self.pin_rows,
            sweep,
            self.progress,
            plots,
            self.download,
            collapsed=False,
            sizing_mode="stretch_width",
        )
        f.param.watch(self._draw, "revision")
        f.param.watch(self._on_sweep, ["progress", "sweep_status", "busy"])
        f.param.watch(self._on_error, "error")
        self.relabel()
        self._on_field()

    def say(self, key, **values):
        return word(key, self.language, **values)

    @param.depends("language", watch=True)
    def relabel(self):
        """Every word of the card in ``language``; the values stay."""
        say = self.say
        self.card.title = say("families.title")
        self.pin.label = say("families.pin")
        self.field.param.update(
            label=say("families.parameter"),
            options={BY_KEY[field].text(self.language): field for field in SWEEP_RANGES},
        )
        self.steps.label = say("families.steps")
        self.sweep.label = say("families.sweep")
        self.cancel.label = say("families.cancel")
        self.figure_choice.param.update(
            label=say("families.figure"),
            options={render(summary.label, self.language): summary.key for summary in SUMMARIES},
        )
        self.download.label = say("families.download")
        speed, torque = self.family_plot.children
        # Panel hands a widget's event over without the document's lock, which a change of a Bokeh model needs.
        with sent_together():
            speed.title.text = say("families.family")
            speed.yaxis.axis_label = say("families.speed")
            torque.xaxis.axis_label = say("families.time")
            torque.yaxis.axis_label = say("families.torque")
            self.summary_plot.title.text = say("families.summary")
            plots = (speed, torque, self.summary_plot)
            name_tools(plots, say)
            decimals.mark_plots(plots, say("format.decimal_mark"))
        self._label_ends()
        self._pins_key = None
        self._draw()
        self._on_sweep()
        self._on_error()

    def _label_ends(self):
        unit = BY_KEY[self.field.value].unit
        self.low.label, self.high.label = (f"{self.say(end)} [{unit}]" for end in ("families.from", "families.to"))

    def _on_field(self, *_):
        """A new parameter to sweep: its unit in the From and To labels, its range to start from."""
        self._label_ends()
        self.low.value, self.high.value = SWEEP_RANGES[self.field.value]

    def _runs_data(self):
        runs = [run for run in self.families.runs if run.visible]
        data = {
            name: [run.columns[name] for run in runs] for name in ("time_s", "turbine_speed_rpm", "turbine_torque_Nm")
        }
        labels = [
            self.say("families.over_filled", label=render(run.label, self.language))
            if run.over_filled
            else render(run.label, self.language)
            for run in runs
        ]
        return {**data, "colour": [run.colour for run in runs], "label": labels}

    def _alarms_data(self):
        points = self.families.alarm_points()
        return {**points, "label": [render(label, self.language) for label in points["label"]]}

    def _draw(self, *_):
        # One block, so that the page gets the change as one message.
        with sent_together():
            self.runs_source.data = self._runs_data()
            self.alarms_source.data = self._alarms_data()
            self._draw_summary()
            self._draw_pins()
            self.download.disabled = not self.families.runs

    def _draw_summary(self, *_):
        f, summary = self.families, BY_SUMMARY[self.figure_choice.value]
        points = f.summary_points(summary.key)
        points["label"] = [render(label, self.language) for label in points["label"]]
        points["ring"] = [WARNED_RING if warned else NO_RING for warned in points["warned"]]
        points["warned"] = [f"({self.say('families.warned')})" if warned else "" for warned in points["warned"]]
        # Panel hands a widget's event over without the document's lock, which a change of a Bokeh model needs.
        with sent_together():
            self.summary_source.data = points
            self.summary_plot.yaxis.axis_label = f"{render(summary.label, self.language)} [{summary.unit}]"
            self.summary_plot.xaxis.axis_label = (
                BY_KEY[f.sweep_field].text(self.language) if f.sweep_field else self.say("families.swept")
            )

    def _draw_pins(self):
        """The pins' rows, built again only when a pin comes, goes, is renamed or is hidden."""
        pins = self.families.pins
        key = tuple((pin.label, pin.colour, pin.visible) for pin in pins)
        if key == self._pins_key:
            return
        self._pins_key = key
        self.pin_rows.objects = [self._pin_row(index, pin) for index, pin in enumerate(pins)] or [
            pn.pane.Str(self.say("families.no_pins"))
        ]

    def _pin_row(self, index, pin):
        f = self.families
        shown = pn.widgets.Checkbox(label=self.say("families.shown"), value=pin.visible, width=90, align="center")
        shown.param.watch(lambda event: f.set_visible(index, event.new), "value")
        remove = pn.widgets.Button(label=self.say("families.remove"), color="light", width=90, align="center")
        remove.on_click(lambda _: f.remove(index))
        return pn.Row(
            pn.pane.HTML(SWATCH.format(colour=pin.colour), width=24, align="center"),
            pn.pane.Str(render(pin.label, self.language), width=320, align="center"),
            shown,
            remove,
        )

    def _on_sweep(self, *_):
        f = self.families
        done, total = f.progress
        self.cancel.disabled = not f.busy
        if f.sweep_status == "cancelled":
            self.progress.object = self.say("families.cancelled", kept=len(f.sweep), total=total)
        elif f.sweep_status in ("running", "done"):
            self.progress.object = self.say("families.progress", done=done, total=total)
        else:
            self.progress.object = ""

    def _on_error(self, *_):
        self.error.object = html.escape(render(self.families.error, self.language))
        self.error.visible = bool(self.families.error)

    def __panel__(self):
        return self.card
