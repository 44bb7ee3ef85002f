"""Numbers that Bokeh writes on the page, in a language's decimal mark (catalogue ``format.decimal_mark``).

Bokeh's own formatters write a point: ``BasicTickFormatter`` has no option for the mark, and the
``language`` of ``NumeralTickFormatter`` (and of a slider's or a tooltip's numbro format) finds no culture
but en-US in the numbro that BokehJS 3.9 bundles, so "fr" falls back to the point.  These formatters write
the same digits with the mark given: a ``CustomJSTickFormatter`` for an axis's ticks, a ``CustomJSHover``
for a tooltip's number.  Two of Bokeh's numbers keep the point (docs/dashboard.md, "Languages"): a number
box's (``NumericInput``), whose ``format`` could show a comma that the box would then refuse as it is typed
(it lets through only a point) and could not read (``Number("0,5")`` is NaN); and what a slider's handle
tells a screen reader (``aria-valuetext``), which noUiSlider writes with its own default, two decimals and a
point, since Bokeh passes it no format for it.

No Panel import: the page's own figures (``bench.plots``) and the families' use them.
"""

from bokeh.models import BasicTickFormatter, CustomJSHover, CustomJSTickFormatter

POINT = "."

TICKS_CODE = """
// Once for all the ticks of a drawing (Bokeh binds this to one object per formatting).
if (this.labels === undefined) this.labels = basic.doFormat(ticks, {loc: 0}).map((label) => label.replace(".", mark));
return this.labels[index];
"""

HOVER_CODE = """
// format: the digits after the mark, "3", or the least and the most of them, "0-4" (trailing zeros dropped).
const [least, most] = format.includes("-") ? format.split("-").map(Number) : [Number(format), Number(format)];
let text = Number(value).toFixed(most);
for (let dropped = 0; dropped < most - least && text.endsWith("0"); dropped++) text = text.slice(0, -1);
return text.replace(/\\.$/, "").replace(".", mark);
"""


def ticks(mark, **options):
    """An axis's tick labels as a ``BasicTickFormatter`` writes them, with ``mark`` for the point."""
    return CustomJSTickFormatter(args={"basic": BasicTickFormatter(), "mark": mark}, code=TICKS_CODE, **options)


def hover(mark, **options):
    """A tooltip's number in ``mark``: the field's format is its digits, ``@time_s{3}``, ``@value{0-4}``."""
    return CustomJSHover(args={"mark": mark}, code=HOVER_CODE, **options)


def mark_plots(plots, mark):
    """Write the tick labels and the tooltips' numbers (``hover``'s) of ``plots`` in ``mark``: an axis gets
    ``ticks`` for a mark other than the point, and Bokeh's own formatter back for the point."""
    shared = ticks(mark)
    for plot in plots:
        for axis in plot.axis:
            if mark != POINT:
                axis.formatter = shared
            elif isinstance(axis.formatter, CustomJSTickFormatter):
                axis.formatter = BasicTickFormatter()
        for formatter in plot.select(type=CustomJSHover):
            formatter.args = {**formatter.args, "mark": mark}
