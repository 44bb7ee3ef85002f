"""The transmissibility plot: a torque ripple's gain to a speed against its frequency, log-log, with the fluid
coupling and with a rigid shaft in its place, and the ripple set marked.  No Panel import.

The curves are ``model.frequency_response`` about the bench's steady running against the slipping brake (motor
on, clutch engaged) at the present inputs, whatever the mode's events do; what the coupling damps is the gap
between them.  Of the ripples, the motor's is shown, at the turbine and flywheel (the coupling as an engine's
vibration damper), unless only the brake's is set, at the motor.  The plot is on the page while a ripple is
set or the mode's scenario has one (``Transmissibility.shown``).

A curve does not depend on the ripple's share or frequency, which only move the marker (read off the curves),
so dragging the frequency costs no response; a new bench costs one, about 20 ms (the rigid shaft's steady
point most of it), once per process (``curves`` is cached: every session that opens the vibration mode as it
comes shares one).
"""

import functools

import numpy as np
import param
from bokeh.core.properties import value
from bokeh.models import ColumnDataSource, CustomJSTickFormatter, InlineStyleSheet, Label, Span
from bokeh.plotting import figure

from model import ModelInputError, frequency_response
from model.parameters import COUPLINGS, describe, make_parameters
from model.response import rippling_torque

from ..i18n import word
from .columns import UNITS
from .plots import FOCUS_CSS, name_tools
from .setups import RIPPLES
from .state import BenchSession

LOWEST_HZ, HIGHEST_HZ = describe("motor_ripple_frequency")["min"], describe("motor_ripple_frequency")["max"]
FREQUENCIES = np.logspace(np.log10(LOWEST_HZ), np.log10(HIGHEST_HZ), 200)
"""The curves' frequencies [Hz]: every frequency a ripple can be set to, evenly spaced on the log scale."""
OUTPUTS = {"motor_torque": "turbine_speed_rpm", "load_torque": "motor_speed_rpm"}
"""The speed each ripple is shown at: the motor's at the flywheel, the brake's at the motor."""
RIPPLE_PARAMETERS = {name for ripple in RIPPLES.values() for name in ripple}
TITLES = {"motor_torque": "transmissibility.title_motor_torque", "load_torque": "transmissibility.title_load_torque"}


def ripple_path(values):
    """``(input, output)`` of the ripple shown with model parameters ``values`` (module docstring)."""
    (motor_share, _), (load_share, _) = RIPPLES["motor_torque"], RIPPLES["load_torque"]
    only_load = values[load_share] > 0.0 and not values[motor_share] > 0.0
    source = "load_torque" if only_load else "motor_torque"
    return source, OUTPUTS[source]


@functools.lru_cache(maxsize=64)
def curves(bench_values, source, output):
    """``{coupling: gain over FREQUENCIES}`` [output's unit per N m] from ``source`` to ``output`` for the bench
    of ``bench_values`` (sorted ``(name, value)`` pairs, the ripples' left out), with each coupling of
    ``COUPLINGS``; a coupling with no steady running point to linearise about gets None."""
    gains = {}
    for coupling in COUPLINGS:
        values = {**dict(bench_values), "coupling": coupling}
        try:
            response = frequency_response(input=source, output=output, frequencies=FREQUENCIES, **values)
        except ModelInputError:
            gains[coupling] = None
        else:
            gains[coupling] = response["gain"].to_numpy()
    return gains


def bench_key(values):
    """The pairs of ``values`` a curve depends on: all but the ripples' and the coupling, sorted."""
    return tuple(
        sorted((name, value) for name, value in values.items() if name not in {*RIPPLE_PARAMETERS, "coupling"})
    )


def gain_at(frequency, gains):
    """``gains`` over ``FREQUENCIES`` read at ``frequency`` [Hz], straight between the points on the log-log plot."""
    return float(np.exp(np.interp(np.log(frequency), np.log(FREQUENCIES), np.log(gains))))


def ripple_amplitude(values, output, coupling):
    """The amplitude [``output``'s unit] of the ripple that the one of model parameters ``values`` (``ripple_path``)
    makes in ``output`` at its own frequency, by the linearised response with ``coupling``: the gain times the
    ripple's torque, its share of the torque that ripples in steady running (``response.rippling_torque``)."""
    source, _ = ripple_path(values)
    share, frequency = (values[name] for name in RIPPLES[source])
    bench = {**values, "coupling": coupling}
    response = frequency_response(input=source, output=output, frequencies=[frequency], **bench)
    return float(response["gain"].iloc[0]) * share * rippling_torque(make_parameters(**bench), source)


class Transmissibility(param.Parameterized):
    """What the transmissibility plot of one bench shows, kept up to date with each run the bench publishes.

    ``data`` holds ``frequency_Hz`` and each coupling's ``{coupling}_gain`` (NaN where it has none), ``frequency``
    the ripple's [Hz], ``marker`` its points on the curves drawn (``frequency_Hz``, ``gain``, ``coupling``),
    ``source`` and ``output`` which ripple at which speed, ``missing`` the couplings with no steady running point.
    """

    bench = param.ClassSelector(class_=BenchSession)
    shown = param.Boolean(
        default=False, doc="A ripple is set, or the mode's scenario has one: the plot is on the page."
    )
    revision = param.Integer(default=0, doc="Increments when what the plot shows changes.")

    def __init__(self, **params):
        super().__init__(**params)
        self.data = {"frequency_Hz": [], **{f"{coupling}_gain": [] for coupling in COUPLINGS}}
        self.marker = {"frequency_Hz": [], "gain": [], "coupling": []}
        self.frequency = None
        self.source, self.output = ripple_path({name: 0.0 for name in RIPPLE_PARAMETERS})
        self.missing = ()
        self._key = None
        self.bench.param.watch(self._update, "revision")
        self._update()

    def _update(self, *_):
        bench = self.bench
        values = {**bench.scenario.parameters, **bench.model_parameters()}
        ripples = {**{name: describe(name)["value"] for name in RIPPLE_PARAMETERS}, **values}
        shown = any(ripples[share] > 0.0 for share, _ in RIPPLES.values()) or any(
            bench.scenario.parameters.get(share, 0.0) > 0.0 for share, _ in RIPPLES.values()
        )
        source, output = ripple_path(ripples)
        frequency = ripples[RIPPLES[source][1]]
        key = (shown, source, output, frequency, bench_key(values) if shown else None)
        if key == self._key:
            return
        self._key = key
        if shown:
            gains = curves(key[-1], source, output)
            self.data = {
                "frequency_Hz": FREQUENCIES,
                **{f"{c}_gain": np.full(len(FREQUENCIES), np.nan) if g is None else g for c, g in gains.items()},
            }
            drawn = [coupling for coupling in COUPLINGS if gains[coupling] is not None]
            self.marker = {
                "frequency_Hz": [frequency] * len(drawn),
                "gain": [gain_at(frequency, gains[coupling]) for coupling in drawn],
                "coupling": drawn,
            }
            self.missing = tuple(coupling for coupling in COUPLINGS if gains[coupling] is None)
        self.source, self.output, self.frequency = source, output, frequency
        self.param.update(shown=shown, revision=self.revision + 1)


COLOURS = {"fluid": "#1f77b4", "rigid": "#d62728"}
DASHES = {"fluid": "solid", "rigid": "dashed"}
FREQUENCY_TICKS = "return String(Number(tick.toPrecision(3))).replace('.', mark);"


class TransmissibilityFigure:
    """The plot itself, a Bokeh figure built once a page shows it (``draw`` fills it in a language and units)."""

    def __init__(self):
        self.curves = ColumnDataSource(
            {"frequency_Hz": [], **{f"{coupling}_gain": [] for coupling in COUPLINGS}}, name="transmissibility_curves"
        )
        self.marker = ColumnDataSource({"frequency_Hz": [], "gain": [], "colour": []}, name="transmissibility_marker")
        self.figure = fig = figure(
            height=300,
            sizing_mode="stretch_width",
            x_axis_type="log",
            y_axis_type="log",
            x_range=(LOWEST_HZ, HIGHEST_HZ),
            tools="pan,wheel_zoom,reset",
            name="transmissibility",
        )
        self.lines = {
            coupling: fig.line(
                "frequency_Hz",
                f"{coupling}_gain",
                source=self.curves,
                line_width=2,
                color=COLOURS[coupling],
                line_dash=DASHES[coupling],
                legend_label=coupling,
                name=f"transmissibility_{coupling}",
            )
            for coupling in COUPLINGS
        }
        self.dots = fig.scatter(
            "frequency_Hz", "gain", source=self.marker, size=10, color="colour", legend_label="ripple"
        )
        self.span = Span(location=1.0, dimension="height", line_color="#555555", line_dash="dotted", name="ripple_span")
        fig.add_layout(self.span)
        self.note = Label(
            x=10,
            y=10,
            x_units="screen",
            y_units="screen",
            text="",
            visible=False,
            text_font_size="13px",
            text_color="#555555",
            name="transmissibility_note",
        )
        fig.add_layout(self.note)
        # The frequencies as numbers in the page's decimal mark (0,01 Hz), the gains as powers of ten.
        self.frequency_ticks = CustomJSTickFormatter(args={"mark": "."}, code=FREQUENCY_TICKS)
        fig.xaxis.formatter = self.frequency_ticks
        fig.legend.location = "bottom_left"
        # The focus ring of the page's other figures (plots.py), and no Bokeh logo for a Tab stop.
        focus = InlineStyleSheet(css=FOCUS_CSS.read_text(encoding="utf-8"))
        fig.stylesheets = [focus]
        fig.toolbar.update(logo=None, stylesheets=[focus])
        self._language = None

    def draw(self, state, language, speed_unit, torque_unit):
        """Show ``state`` (a ``Transmissibility``) in ``language``, its gains in ``speed_unit`` per ``torque_unit``."""
        factor = UNITS["speed"][speed_unit] / UNITS["torque"][torque_unit]
        self.curves.data = {
            name: column if name == "frequency_Hz" else np.asarray(column) * factor
            for name, column in state.data.items()
        }
        marker = state.marker
        self.marker.data = {
            "frequency_Hz": marker["frequency_Hz"],
            "gain": [gain * factor for gain in marker["gain"]],
            "colour": [COLOURS[coupling] for coupling in marker["coupling"]],
        }
        self.span.location = state.frequency
        fig = self.figure
        fig.title.text = word(TITLES[state.source], language)
        fig.xaxis.axis_label = word("transmissibility.frequency_axis", language)
        units = {
            name: word(f"page.units.{unit}", language)
            for name, unit in (("speed", speed_unit), ("torque", torque_unit))
        }
        fig.yaxis.axis_label = word("transmissibility.gain_axis", language, **units)
        named = {coupling: word(f"inputs.coupling.choices.{coupling}", language) for coupling in COUPLINGS}
        *lines, ripple = fig.legend.items
        for item, coupling in zip(lines, COUPLINGS, strict=True):
            item.label = value(named[coupling])
        ripple.label = value(word("transmissibility.ripple_now", language, frequency=state.frequency))
        problems = [word("transmissibility.no_point", language, coupling=named[coupling]) for coupling in state.missing]
        self.note.update(text="\n".join(problems), visible=bool(problems))
        if language != self._language:
            self._language = language
            name_tools([fig], lambda key: word(key, language))
            self.frequency_ticks.args = {"mark": word("format.decimal_mark", language)}
