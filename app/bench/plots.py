"""The Bokeh figures of a run, built once per process and drawn by the browser, with no Panel import.

The server never holds these figures.  ``figures_spec`` serialises them once,
as a Bokeh document whose roots are the page's rows in their order (each
figure under the Div of its legend); each page builds its own copy in the
browser (``js/figures.js``), fills it from the data the server sends, and
plays the run into it.  As separate roots, the rows in view are built and
painted first, and the others once they come near the view.  Every data
source carries the model's column names
(``time_s``, ``turbine_speed_rpm``, ...) and values in the schema's units;
the unit toggles only swap the transform that scales a glyph's field and
the axis labels, so the data stay what the CSV download holds.

Legends: drawn on a canvas, a legend is drawn again with every frame of the
playback, about a tenth of the frame's cost; and even hidden, Bokeh's legend
renders its items again whenever a renderer they name changes (5 ms of a
change of the run).  Each figure's legend is therefore kept off the figure,
in the tags of the Div above it, where the browser shows its items as HTML
buttons; a click hides or shows their lines.

Sources: each run plot has its own, ``live-<plot>`` and ``ghost-<plot>``, with
the time and its own columns.  Bokeh copies and indexes every column a source
holds for each renderer drawing from it whenever its data change, so the
browser fills a plot's sources only while the plot is in view
(``js/rows.js``): a change of the run costs the plots
on screen, not all of them.

Names are the browser's handles: sources ``live-<plot>``, ``ghost-<plot>``, ``energy_live``, ``measured``,
``events``, ``phases`` (a lesson's, shaded), ``plug_limit``, ``trip_level``, ``current_note``,
``characteristic_curve``, ``operating_point``;
the formatters of a decimal mark other than the point, ``decimal_ticks`` and ``hover_numbers``;
the live renderers carry their column's name; scaled renderers carry the
tag of their unit kind; transforms are named ``kind:unit``.
"""

import functools
import json
import math
from pathlib import Path
from typing import NamedTuple

from bokeh.core.properties import value
from bokeh.document import Document
from bokeh.models import (
    Axis,
    ColumnDataSource,
    CustomJSTransform,
    Div,
    GlyphRenderer,
    HoverTool,
    InlineStyleSheet,
    Label,
    LabelSet,
    Legend,
    LegendItem,
    Line,
    LinearAxis,
    Range1d,
    Scatter,
    Title,
    Tool,
    VSpan,
    VStrip,
)
from bokeh.plotting import figure
from bokeh.transform import transform

from .. import decimals
from ..i18n import word
from .columns import DEFAULT_UNITS, ENERGY_IN, ENERGY_SPLIT, PLOTTED, STACKED, UNITS


class RunPlot(NamedTuple):
    """One plot of a run: lines on its left axis and, if it has one, on a right axis."""

    key: str
    title: str
    y_label: str
    unit_kind: str | None
    """Which unit toggle scales the left axis: "speed", "torque" or None."""
    lines: tuple
    """(column, legend's catalogue key, colour) on the left axis."""
    right_label: str | None = None
    right_lines: tuple = ()

    @property
    def every_line(self):
        return (*self.lines, *self.right_lines)

    @property
    def columns(self):
        return ("time_s", *(column for column, _, _ in self.every_line))


FOCUS_CSS = Path(__file__).parents[1] / "focus.css"
"""The focus ring of every control of the page (app/design.py gives it to Panel's widgets): here to the figures'
canvases, toolbars and legends, each drawn in a shadow root of its own."""

# c2 and slip share a plot (on two axes): one canvas fewer to lay out and paint, and slip drives c2.
RUN_PLOTS = (
    RunPlot(
        "speeds",
        "figures.speeds",
        "page.speed",
        "speed",
        (
            ("motor_speed_rpm", "figures.motor", "#1f77b4"),
            ("pump_speed_rpm", "figures.pump", "#ff7f0e"),
            ("turbine_speed_rpm", "figures.turbine", "#2ca02c"),
        ),
    ),
    RunPlot(
        "fluid",
        "figures.fluid",
        "figures.c2_axis",
        None,
        (("fluid_velocity_m_s", "figures.c2_left", "#9467bd"),),
        "figures.slip_axis",
        (("slip", "figures.slip_right", "#17becf"),),
    ),
    RunPlot(
        "torques",
        "figures.torques",
        "page.torque",
        "torque",
        (
            ("pump_torque_Nm", "figures.pump_meter", "#111111"),
            ("turbine_torque_Nm", "figures.turbine_meter", "#d62728"),
            ("motor_torque_Nm", "figures.motor", "#1f77b4"),
            ("brake_torque_Nm", "figures.brake", "#8c564b"),
        ),
    ),
    RunPlot(
        "current",
        "figures.current",
        "figures.current_axis",
        None,
        (("motor_current_A", "figures.stator_current", "#1f77b4"),),
    ),
    RunPlot(
        "temperature",
        "figures.temperature",
        "figures.temperature_axis",
        None,
        (("oil_temperature_C", "figures.oil", "#e377c2"),),
    ),
)


def _scale(kind, unit):
    factor = UNITS[kind][unit]
    return CustomJSTransform(
        name=f"{kind}:{unit}", args={"k": factor}, func="return x * k", v_func="return xs.map((x) => x * k)"
    )


class _Builder:
    """Builds the figures once; ``transforms`` scale a field from its schema unit to the unit shown."""

    def __init__(self, height):
        self.height = height
        self.transforms = {kind: {unit: _scale(kind, unit) for unit in units} for kind, units in UNITS.items()}
        energy = ("time_s", *STACKED, ENERGY_IN)
        per_plot = [(f"{kind}-{plot.key}", plot.columns) for plot in RUN_PLOTS for kind in ("live", "ghost")]
        self.sources = {
            name: ColumnDataSource({column: [] for column in columns}, name=name)
            for name, columns in (*per_plot, ("measured", PLOTTED), ("energy_live", energy))
        }
        self.events = ColumnDataSource({"time_s": [], "label": [], "label_y": []}, name="events")
        self.phases = ColumnDataSource(
            {"start_s": [], "end_s": [], "label": [], "color": [], "label_y": []}, name="phases"
        )
        self.x_range = Range1d(0.0, 6.0, name="time_range")
        self.hover_numbers = decimals.hover(decimals.POINT, name="hover_numbers")

    def _glyph_y(self, column, kind):
        return column if kind is None else transform(column, self.transforms[kind][DEFAULT_UNITS[kind]])

    def _lines(self, fig, plot, source, glyph, on_figure=True):
        """A renderer of ``glyph(column, colour)`` from ``source`` for every line of ``plot``, on ``fig``
        unless not ``on_figure``."""
        renderers = []
        for lines, range_name, kind in ((plot.lines, "default", plot.unit_kind), (plot.right_lines, "right", None)):
            for column_name, _, colour in lines:
                renderer = GlyphRenderer(
                    data_source=source,
                    glyph=glyph(self._glyph_y(column_name, kind), colour),
                    y_range_name=range_name,
                    tags=[kind] if kind else [],
                )
                if on_figure:
                    fig.renderers.append(renderer)
                renderers.append(renderer)
        return renderers

    def run_figure(self, plot):
        # Fixed y ranges, which the browser sets from each whole run (js/figures.js, fitRanges): the curves grow
        # into a still frame, and no frame of the playback pays for auto-ranging and new tick labels.
        fig = figure(
            title=plot.title,
            height=self.height,
            sizing_mode="stretch_width",
            x_range=self.x_range,
            y_range=Range1d(0.0, 1.0),
            tools="xpan,xwheel_zoom,reset",
            toolbar_location="right",
            x_axis_label="figures.time_axis",
            y_axis_label=plot.y_label,
            name=plot.key,
        )
        fig.yaxis[0].name = f"{plot.key}-axis"
        if plot.right_lines:
            fig.extra_y_ranges = {"right": Range1d(0.0, 1.0)}
            fig.add_layout(
                LinearAxis(
                    y_range_name="right", axis_label=plot.right_label, axis_label_text_color=plot.right_lines[0][2]
                ),
                "right",
            )
            fig.yaxis[0].axis_label_text_color = plot.lines[0][2]
        fig.add_glyph(
            self.phases, VStrip(x0="start_s", x1="end_s", fill_color="color", fill_alpha=0.22, line_alpha=0.0)
        )
        fig.add_glyph(self.events, VSpan(x="time_s", line_color="#888888", line_dash="dotted"))
        self._lines(
            fig,
            plot,
            self.sources[f"ghost-{plot.key}"],
            lambda y, colour: Line(
                x="time_s", y=y, line_color=colour, line_alpha=0.25, line_width=2, line_dash="dashed"
            ),
        )
        # Off the figure, in the document by their legend item, till a recording comes: the page puts them on
        # it then (js/figures.js, showMeasured): ten renderers fewer to build with every page (about 30 ms).
        dots = self._lines(
            fig,
            plot,
            self.sources["measured"],
            lambda y, colour: Scatter(
                x="time_s", y=y, size=3, fill_color=colour, line_color="#000000", line_alpha=0.4, fill_alpha=0.5
            ),
            on_figure=False,
        )
        live = self._lines(
            fig,
            plot,
            self.sources[f"live-{plot.key}"],
            lambda y, colour: Line(x="time_s", y=y, line_color=colour, line_width=2),
        )
        for renderer, (column_name, _, _) in zip(live, plot.every_line, strict=True):
            renderer.name = column_name
        # Symbols, the same in every language, and numbers in the page's decimal mark (js/figures.js sets it).
        numbers = {"@time_s": self.hover_numbers, "$y": self.hover_numbers}
        fig.add_tools(
            HoverTool(
                renderers=live, mode="vline", tooltips=[("t", "@time_s{3} s"), ("y", "$y{3}")], formatters=numbers
            )
        )
        items = [
            LegendItem(label=legend, renderers=[renderer])
            for renderer, (_, legend, _) in zip(live, plot.every_line, strict=True)
        ]
        items.append(LegendItem(label="figures.measured", renderers=dots, visible=False, name=f"{plot.key}-measured"))
        # Shown as HTML above the plot (module docstring, "Legends").
        fig.add_layout(Legend(items=items, visible=False, name=f"{plot.key}-legend"))
        return fig

    def energy_figure(self):
        """The energy split of the run so far, stacked, under the motor work plus the kinetic energy at the
        start: the stack meets that line while the energy balance closes.  Hidden until the page's Energy plot
        button shows it."""
        # Its own time axis and no event marks: a hidden figure with an input that changes is redrawn too.
        fig = figure(
            title="figures.energy",
            height=self.height,
            sizing_mode="stretch_width",
            x_range=Range1d(0.0, 6.0, name="energy_time_range"),
            y_range=Range1d(0.0, 1.0),
            tools="xpan,xwheel_zoom,reset",
            x_axis_label="figures.time_axis",
            y_axis_label="figures.energy_axis",
            name="energy",
            tags=["from-zero"],
            visible=False,
        )
        fig.yaxis[0].name = "energy-axis"
        live = self.sources["energy_live"]
        areas = fig.varea_stack(
            stackers=list(STACKED),
            x="time_s",
            source=live,
            color=[colour for _, _, colour in ENERGY_SPLIT],
            fill_alpha=0.8,
        )
        supplied = fig.add_glyph(
            live, Line(x="time_s", y=ENERGY_IN, line_color="#111111", line_width=2, line_dash="dashed")
        )
        supplied.name = ENERGY_IN
        items = [
            LegendItem(label=legend, renderers=[area]) for area, (_, legend, _) in zip(areas, ENERGY_SPLIT, strict=True)
        ]
        items.append(LegendItem(label="figures.energy_in", renderers=[supplied]))
        fig.add_layout(Legend(items=items, visible=False, name="energy-legend"))
        return fig

    def characteristic_figure(self):
        fig = figure(
            title="figures.characteristic",
            height=260,
            sizing_mode="stretch_width",
            x_axis_label="figures.slip_axis",
            y_axis_label="figures.torque_axis",
            x_range=(0, 1),
            tools="pan,wheel_zoom,reset",
            name="characteristic",
        )
        fig.yaxis[0].name = "characteristic-axis"
        scale = self.transforms["torque"][DEFAULT_UNITS["torque"]]
        curve = ColumnDataSource({"slip": [], "torque_Nm": [], "compared_torque_Nm": []}, name="characteristic_curve")
        point = ColumnDataSource({"slip": [], "torque_Nm": []}, name="operating_point")
        for renderer in (
            fig.line(
                "slip",
                transform("torque_Nm", scale),
                source=curve,
                line_width=2,
                color="#333333",
                legend_label="figures.steady_torque",
            ),
            fig.line(
                "slip",
                transform("compared_torque_Nm", scale),
                source=curve,
                line_width=1.5,
                color="#1f77b4",
                line_dash="dashed",
                legend_label="figures.other_characteristic",
            ),
            fig.scatter(
                "slip",
                transform("torque_Nm", scale),
                source=point,
                size=11,
                color="#d62728",
                legend_label="figures.operating_point",
            ),
        ):
            renderer.tags = ["torque"]  # the unit toggle's mark; given to fig.line, tags would land on the glyph
        fig.legend.visible = False
        fig.legend.name = "characteristic-legend"
        return fig

    def rows(self):
        """The page's rows, top to bottom: each figure under the Div of its legend."""
        figures = {plot.key: self.run_figure(plot) for plot in RUN_PLOTS}
        figures["speeds"].add_layout(
            LabelSet(
                x="time_s",
                y="label_y",
                y_units="screen",
                text="label",
                source=self.events,
                angle=math.pi / 2,
                text_font_size="11px",
                name="event_labels",
                x_offset=-3,
                text_color="#555555",
            )
        )
        figures["torques"].add_layout(
            LabelSet(
                x="start_s",
                y="label_y",
                y_units="screen",
                text="label",
                source=self.phases,
                text_font_size="11px",
                name="phase_labels",
                x_offset=3,
                text_color="#7a5c00",
            )
        )
        # A glyph rather than a Span, so that the y range always reaches the limit.
        plug = ColumnDataSource({"time_s": [0.0, 1e6], "oil_temperature_C": [140.0, 140.0]}, name="plug_limit")
        temperature = figures["temperature"]
        limit = temperature.add_glyph(
            plug, Line(x="time_s", y="oil_temperature_C", line_color="#d62728", line_dash="dashed", line_width=2)
        )
        temperature.legend.items.insert(-1, LegendItem(label="figures.fusible_plug", renderers=[limit]))
        # The relay's trip level likewise, which the browser sets (js/figures.js, setTripLevel): none till then.
        trip = ColumnDataSource({"time_s": [], "motor_current_A": []}, name="trip_level")
        current = figures["current"]
        level = current.add_glyph(
            trip, Line(x="time_s", y="motor_current_A", line_color="#d62728", line_dash="dashed", line_width=2)
        )
        current.legend.items.insert(-1, LegendItem(label="figures.relay_trip", renderers=[level], visible=False))
        # What the plot says when it has no line to draw: the constant-torque motor has no current.
        current.add_layout(
            Label(
                x=10,
                y=10,
                x_units="screen",
                y_units="screen",
                text="figures.current_undefined",
                text_font_size="13px",
                text_color="#555555",
                visible=False,
                name="current_note",
            )
        )
        # Every transform is in the document, so that the browser can swap them, and the ticks of a language
        # whose decimal mark is not the point, which the browser gives every axis of such a page.
        figures["speeds"].tags = [
            *(transform for units in self.transforms.values() for transform in units.values()),
            decimals.ticks(decimals.POINT, name="decimal_ticks"),
        ]
        figures["energy"] = self.energy_figure()
        figures["characteristic"] = self.characteristic_figure()
        focus = InlineStyleSheet(css=FOCUS_CSS.read_text(encoding="utf-8"))
        rows = []
        for key, fig in figures.items():
            legends = [model for model in fig.center if isinstance(model, Legend)]
            fig.center = [model for model in fig.center if not isinstance(model, Legend)]
            fig.stylesheets = [focus]
            # Bokeh's logo, a link to its site in every toolbar, is a Tab stop the bench does not need; without
            # it a toolbar's tools fit, none behind its "⋯".
            fig.toolbar.update(logo=None, stylesheets=[focus])
            rows += [
                Div(
                    name=f"{key}-legend-html",
                    sizing_mode="stretch_width",
                    margin=(4, 5, 0, 50),
                    visible=fig.visible,
                    tags=legends,
                    stylesheets=[focus],
                ),
                fig,
            ]
        return rows


WORD_TAG = "word:"
"""The prefix of the tag that holds a figure model's catalogue key."""
WORDED = {Title: "text", Label: "text", Axis: "axis_label", LegendItem: "label"}
"""The models whose words the builder writes as catalogue keys, and the attribute that holds them."""


TOOL_WORDS = {
    ("PanTool", "width"): "figures.tool_pan_x",
    ("PanTool", "both"): "figures.tool_pan",
    ("WheelZoomTool", "width"): "figures.tool_zoom_x",
    ("WheelZoomTool", "both"): "figures.tool_zoom",
    ("ResetTool", None): "figures.tool_reset",
    ("BoxZoomTool", None): "figures.tool_box_zoom",
    ("SaveTool", None): "figures.tool_save",
    ("HoverTool", None): "figures.tool_hover",
}
"""The catalogue keys of the toolbar's tools, by kind and dimensions (None: any): Bokeh would name them in
English."""


def tool_word(tool):
    """The catalogue key of a toolbar tool's name (None: none the catalogue has): by its kind and dimensions,
    else by its kind alone."""
    kind = type(tool).__name__
    return TOOL_WORDS.get((kind, getattr(tool, "dimensions", None)), TOOL_WORDS.get((kind, None)))


def name_tools(figures, say):
    """Name the tools of ``figures``' toolbars ``say(key)`` (their tooltips), the catalogue's words."""
    for fig in figures:
        for tool in fig.toolbar.tools:
            key = tool_word(tool)
            if key:
                tool.description = say(key)


def _word_key(model):
    if isinstance(model, Tool):
        return "description", tool_word(model)
    attribute = next((name for kind, name in WORDED.items() if isinstance(model, kind)), None)
    key = getattr(model, attribute, None) if attribute else None
    return attribute, key.value if attribute == "label" and key is not None else key


def _in_english(document):
    """Each title, axis label and legend label, written as its catalogue key, and each tool, in English; the key
    goes in the model's tags (``"word:KEY"``), by which the page says it again in its language (js/words.js)."""
    for model in document.models:
        attribute, key = _word_key(model)
        if key:
            setattr(model, attribute, value(word(key)) if attribute == "label" else word(key))
            model.tags = [*model.tags, f"{WORD_TAG}{key}"]


@functools.cache
def figures_spec(height=210):
    """The figures as the JSON text of a Bokeh document, one root per row, for the browser to build."""
    document = Document()
    for row in _Builder(height).rows():
        document.add_root(row)
    _in_english(document)
    return json.dumps(document.to_json(deferred=False))
