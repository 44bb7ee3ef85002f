"""Bokeh figures of a run and of a measured recording, in the model's column schema, with no Panel import.

Every data source carries the model's column names (``time_s``,
``turbine_speed_rpm``, ...) and values in the schema's units; the unit
toggles only change how glyphs and axes present them (a ``CustomJSTransform``
scaling the field), so the data stay what the CSV download holds.
"""

import math
from typing import NamedTuple

from bokeh.models import (
    ColumnDataSource,
    CustomJSTransform,
    DataRange1d,
    HoverTool,
    LabelSet,
    Legend,
    LegendItem,
    Line,
    LinearAxis,
    Range1d,
    Scatter,
    VSpan,
)
from bokeh.plotting import figure
from bokeh.transform import transform

PLOTTED = ("time_s", "motor_speed_rpm", "pump_speed_rpm", "turbine_speed_rpm", "fluid_velocity_m_s",
           "motor_torque_Nm", "pump_torque_Nm", "turbine_torque_Nm", "brake_torque_Nm", "oil_temperature_C",
           "slip")
SPEED_UNITS = {"rpm": 1.0, "rad/s": math.pi / 30.0}
TORQUE_UNITS = {"N m": 1.0, "daN m": 0.1}
UNIT_LABELS = {"rpm": "rpm", "rad/s": "rad/s", "N m": "N·m", "daN m": "daN·m"}


class RunPlot(NamedTuple):
    """One plot of a run: lines on its left axis and, if it has one, on a right axis."""

    key: str
    title: str
    y_label: str
    unit_kind: str | None
    """Which unit toggle scales the left axis: "speed", "torque" or None."""
    lines: tuple
    """(column, legend, colour) on the left axis."""
    right_label: str | None = None
    right_lines: tuple = ()

    @property
    def every_line(self):
        return (*self.lines, *self.right_lines)


# c2 and slip share a plot (on two axes): one canvas fewer to lay out and paint, and slip drives c2.
RUN_PLOTS = (
    RunPlot("speeds", "Speeds", "speed", "speed", (("motor_speed_rpm", "motor", "#1f77b4"),
                                                 ("pump_speed_rpm", "pump", "#ff7f0e"),
                                                 ("turbine_speed_rpm", "turbine", "#2ca02c"))),
    RunPlot("fluid", "Fluid velocity c2 and coupling slip", "c2 [m/s]", None,
          (("fluid_velocity_m_s", "c2 (left axis)", "#9467bd"),),
          "slip [-]", (("slip", "slip (right axis)", "#17becf"),)),
    RunPlot("torques", "Torques", "torque", "torque", (("pump_torque_Nm", "M_P (meter 4)", "#111111"),
                                                    ("turbine_torque_Nm", "M_T (meter 7)", "#d62728"),
                                                    ("motor_torque_Nm", "motor", "#1f77b4"),
                                                    ("brake_torque_Nm", "brake", "#8c564b"))),
    RunPlot("temperature", "Oil temperature", "temperature [°C]", None, (("oil_temperature_C", "oil", "#e377c2"),)),
)


def run_data(result=None):
    """The plotted columns of a model Result (empty without one)."""
    if result is None:
        return {column: [] for column in PLOTTED}
    return {column: result[column] for column in PLOTTED}


def scale_transform(factor):
    """A transform multiplying a field by ``factor`` in the browser."""
    return CustomJSTransform(args={"k": factor}, func="return x * k", v_func="return xs.map((x) => x * k)")


class RunFigures:
    """Linked figures of a run: live source, ghost of the previous run, measured dots, event markers."""

    def __init__(self, duration, plug_temperature, height=210):
        self.source = ColumnDataSource(run_data())
        self.ghost = ColumnDataSource(run_data(), name="ghost")
        self.measured = ColumnDataSource(run_data(), name="measured")
        self.events = ColumnDataSource({"time_s": [], "label": []})
        self.x_range = Range1d(0.0, duration)
        self.figures = {}
        self._renderers = []
        for plot in RUN_PLOTS:
            fig = figure(title=plot.title, height=height, sizing_mode="stretch_width", x_range=self.x_range,
                         tools="xpan,xwheel_zoom,reset", toolbar_location="right", x_axis_label="time [s]",
                         y_axis_label=plot.y_label)
            self.figures[plot.key] = fig
            if plot.right_lines:
                # Each axis's range follows only its own lines, ghost and measured ones included as they come.
                fig.y_range = DataRange1d(renderers=[])
                fig.extra_y_ranges = {"right": DataRange1d(renderers=[])}
                fig.add_layout(LinearAxis(y_range_name="right", axis_label=plot.right_label,
                                          axis_label_text_color=plot.right_lines[0][2]), "right")
                fig.yaxis[0].axis_label_text_color = plot.lines[0][2]
            fig.add_glyph(self.events, VSpan(x="time_s", line_color="#888888", line_dash="dotted"))
            # The ghost's lines are there from the start: adding renderers to a shown plot costs the browser
            # a new layout, about 0.8 s on the first change here.
            self._add_lines(plot, self.ghost, lambda column, colour: Line(
                x="time_s", y=column, line_color=colour, line_alpha=0.25, line_width=2, line_dash="dashed"))
            live = self._add_lines(plot, self.source, lambda column, colour: Line(
                x="time_s", y=column, line_color=colour, line_width=2))
            for renderer, (column, _, _) in zip(live, plot.every_line, strict=True):
                renderer.name = column
            fig.add_tools(HoverTool(renderers=live, mode="vline",
                                    tooltips=[("t", "@time_s{0.000} s"), ("value", "$y{0.000}")]))
            fig.add_layout(Legend(items=[LegendItem(label=legend, renderers=[renderer])
                                         for renderer, (_, legend, _) in zip(live, plot.every_line, strict=True)],
                                  location="top_left", click_policy="hide", label_text_font_size="9pt"))
        self.figures["speeds"].add_layout(LabelSet(x="time_s", y=4, y_units="screen", text="label",
                                                   source=self.events, angle=math.pi / 2, text_font_size="8pt",
                                                   x_offset=-3, text_color="#555555"))
        # A glyph rather than a Span, so that the y range always reaches the limit.
        self.plug_limit = ColumnDataSource(self._plug_data(plug_temperature))
        plug = self.figures["temperature"].add_glyph(
            self.plug_limit, Line(x="time_s", y="oil_temperature_C", line_color="#d62728", line_dash="dashed",
                                  line_width=2))
        self.figures["temperature"].legend.items.append(LegendItem(label="fusible plug", renderers=[plug]))
        self._units = ("rpm", "N m")
        self.set_units(*self._units)

    def _add_lines(self, plot, source, glyph):
        """A renderer of ``glyph(column, colour)`` from ``source`` for every line of ``plot``."""
        fig = self.figures[plot.key]
        renderers = []
        for lines, range_name, kind in ((plot.lines, "default", plot.unit_kind), (plot.right_lines, "right", None)):
            for column, _, colour in lines:
                renderer = fig.add_glyph(source, glyph(column, colour), y_range_name=range_name)
                if plot.right_lines:
                    y_range = fig.y_range if range_name == "default" else fig.extra_y_ranges[range_name]
                    y_range.renderers = [*y_range.renderers, renderer]
                self._renderers.append((renderer, column, kind))
                renderers.append(renderer)
        return renderers

    def _add_measured_renderers(self):
        """Dots for a recording on every plot, added with the first upload (most sessions never upload)."""
        for plot in RUN_PLOTS:
            dots = self._add_lines(plot, self.measured, lambda column, colour: Scatter(
                x="time_s", y=column, size=3, fill_color=colour, line_color="#000000", line_alpha=0.4,
                fill_alpha=0.5))
            self.figures[plot.key].legend.items.append(LegendItem(label="measured", renderers=dots))
        self.set_units(*self._units)

    @staticmethod
    def _plug_data(plug_temperature):
        return {"time_s": [0.0, 1e6], "oil_temperature_C": [plug_temperature, plug_temperature]}

    def show_plug_temperature(self, plug_temperature):
        if self.plug_limit.data["oil_temperature_C"][0] != plug_temperature:
            self.plug_limit.data = self._plug_data(plug_temperature)

    def set_units(self, speed_unit, torque_unit):
        """Show speeds in ``rpm`` or ``rad/s`` and torques in ``N m`` or ``daN m``."""
        self._units = (speed_unit, torque_unit)
        factors = {"speed": SPEED_UNITS[speed_unit], "torque": TORQUE_UNITS[torque_unit]}
        transforms = {kind: scale_transform(factor) for kind, factor in factors.items()}
        for renderer, column, kind in self._renderers:
            if kind is not None:
                renderer.glyph.y = transform(column, transforms[kind])
        self.figures["speeds"].yaxis.axis_label = f"speed [{UNIT_LABELS[speed_unit]}]"
        self.figures["torques"].yaxis.axis_label = f"torque [{UNIT_LABELS[torque_unit]}]"

    def show_run(self, result, duration):
        """Replace the live data by ``result`` (a whole run, or a run's first row)."""
        self.source.data = run_data(result)
        if self.x_range.end != duration:
            self.x_range.end = duration

    def show_ghost(self, result):
        self.ghost.data = run_data(result)

    def show_measured(self, columns):
        """Overlay a measured recording (schema columns, already aligned), or clear it with None."""
        if columns is not None and not any(r.data_source is self.measured for r, _, _ in self._renderers):
            self._add_measured_renderers()
        self.measured.data = run_data() if columns is None else {name: columns[name] for name in PLOTTED}

    def stream(self, chunk):
        """Append the rows of ``chunk``, a model Result."""
        if len(chunk):
            self.source.stream(run_data(chunk))

    def show_events(self, events):
        """Mark the bench events (scenario, user and bench switches) on every plot."""
        data = {"time_s": [event["time_s"] for event in events], "label": [event["label"] for event in events]}
        if data != dict(self.events.data):
            self.events.data = data


class CharacteristicFigure:
    """The steady torque-slip curve at the present fill and pump speed, with the operating point."""

    def __init__(self, height=260):
        self.curve = ColumnDataSource({"slip": [], "torque_Nm": []})
        self.point = ColumnDataSource({"slip": [], "torque_Nm": []})
        self.figure = figure(title="Steady characteristic", height=height, sizing_mode="stretch_width",
                             x_axis_label="slip [-]", y_axis_label="torque [N·m]", x_range=(0, 1),
                             tools="pan,wheel_zoom,reset")
        self.curve_renderer = self.figure.line("slip", "torque_Nm", source=self.curve, line_width=2,
                                               color="#333333", legend_label="steady torque")
        self.point_renderer = self.figure.scatter("slip", "torque_Nm", source=self.point, size=11,
                                                  color="#d62728", legend_label="operating point now")
        self.figure.legend.location = "top_left"
        self.set_unit("N m")

    def set_unit(self, torque_unit):
        scale = scale_transform(TORQUE_UNITS[torque_unit])
        self.curve_renderer.glyph.y = transform("torque_Nm", scale)
        self.point_renderer.glyph.y = transform("torque_Nm", scale)
        self.figure.yaxis.axis_label = f"torque [{UNIT_LABELS[torque_unit]}]"

    def show(self, curve, point, pump_speed_rpm):
        self.curve.data = {"slip": curve["slip"], "torque_Nm": curve["torque_Nm"]}
        self.point.data = {"slip": [point["slip"]], "torque_Nm": [point["torque_Nm"]]}
        self.figure.title.text = f"Steady characteristic at {pump_speed_rpm:.0f} rpm pump speed"
