"""The baseline of the dashboard's budgets: a one-figure Panel app, served by ``pn.serve``.

    python benchmarks/baseline_app.py PORT

One ``FloatInput`` (sent at once, as the dashboard's inputs are), one Bokeh line of
601 points, and a watcher that replaces the line's data when the input changes.
The figure's source is named ``line`` and the input is titled ``a``.
"""

import sys

import numpy as np
import panel as pn
from bokeh.models import ColumnDataSource
from bokeh.plotting import figure

from app.compat import answer_after

TIMES = np.linspace(0.0, 6.0, 601)


@answer_after(0)
class NumberInput(pn.widgets.FloatInput):
    """Sent at once, as the dashboard's inputs are."""


def create_app():
    source = ColumnDataSource({"x": TIMES, "y": np.sin(TIMES)}, name="line")
    plot = figure(height=300, sizing_mode="stretch_width")
    plot.line("x", "y", source=source)
    number = NumberInput(name="a", value=1.0)
    number.param.watch(lambda event: setattr(source, "data", {"x": TIMES, "y": np.sin(event.new * TIMES)}), "value")
    return pn.Column(number, pn.pane.Bokeh(plot))


if __name__ == "__main__":
    pn.serve({"/": create_app}, port=int(sys.argv[1]), show=False, liveness=True)
