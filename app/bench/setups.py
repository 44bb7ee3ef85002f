"""What a mode and the inputs give the model, with no Panel import: the mode's scenario and the inputs it sets,
the model parameters, how finely its run is sampled, the run a lesson's setup gives, and the inputs as a
session's parameters (``Inputs``).

The inputs override a scenario's parameters, and a mode's scenario may set parameters that are inputs too
(the vibration's motor ripple): so choosing a mode sets those inputs from its scenario first (``mode_inputs``),
and puts back at their defaults those another mode's scenario sets.  The vibration mode gives its 20 % at
4 Hz, every other mode no ripple.
"""

import functools
import math

import param

from model import simulate
from model.parameters import describe
from model.scenario import InitialState, Scenario, load_scenario

from ..i18n import LanguageSelector, message
from ..inputs import BY_KEY, INPUTS, PARAMETER_INPUTS
from ..modes import MANUAL, MODES

MANUAL_DURATION = 600.0
"""Longest manual session [s]."""
SAMPLE_INTERVAL = {"scripted": 0.01, MANUAL: 0.05}
"""A run's sample interval [s] when no ripple wants a finer one (``sample_interval``)."""
FINER = {"scripted": (0.005, 0.002, 0.001), MANUAL: (0.02, 0.01)}
"""The finer intervals [s] a ripple may take a run to, the finest last: a manual run's rows last a session."""
RIPPLE_SAMPLES = 8
"""The samples a period of a torque ripple gets on the time plots, as far as ``FINER`` goes."""
RIPPLES = {
    "motor_torque": ("motor_ripple", "motor_ripple_frequency"),
    "load_torque": ("load_ripple", "load_ripple_frequency"),
}
"""Each ripple's model parameters, its share and its frequency, by where it enters (``model.response.INPUTS``)."""


def manual_scenario():
    """The bench at rest, motor off, clutch open, brake released, with no script."""
    return Scenario(
        MANUAL,
        MANUAL_DURATION,
        InitialState(),
        title="Manual bench",
        description="Everything at rest; run the bench with its buttons.",
    )


@functools.cache
def scenario_for(mode):
    """The scenario of a mode (scenarios are immutable, so one serves every session)."""
    return manual_scenario() if mode == MANUAL else load_scenario(mode)


def check_input(field, value):
    """A Message if ``value`` is not a number inside the input's range, else None (a choice is checked by param)."""
    spec = BY_KEY[field]
    if spec.is_choice or spec.accepts(value):
        return None
    return message("input.out_of_range", input=spec.label.message(), value=value, range=spec.range_message())


def refusal(error, mode):
    """What the model's refusal ``error`` of a set-up on ``mode`` tells a dashboard user: its message, but the
    refusal of a rigid shaft under a steady start in the dashboard's words, which the model's (English-only, to
    a scenario file's author) are not."""
    if error.message.id == "scenario.rigid_start":
        return message("input.rigid_steady_start", mode=BY_KEY["mode"].choices[mode].message())
    return error.message


def model_values(fields):
    """Model parameters (fill as a fraction) from input values ``{field: value}``."""
    return {
        BY_KEY[field].parameter: value if BY_KEY[field].is_choice else value / BY_KEY[field].scale
        for field, value in fields.items()
    }


_SET_BY_MODES = {name for mode in MODES for name in scenario_for(mode).parameters}
MODE_INPUTS = tuple(field for field in PARAMETER_INPUTS if BY_KEY[field].parameter in _SET_BY_MODES)
"""The inputs some mode's scenario sets (the ripple's): a mode gives each its scenario's value or the default."""


def mode_inputs(mode):
    """``{input: value}`` of ``MODE_INPUTS`` as ``mode`` gives them: its scenario's parameter, else the default."""
    given = scenario_for(mode).parameters
    values = {}
    for field in MODE_INPUTS:
        spec = BY_KEY[field]
        value = given.get(spec.parameter)
        values[field] = spec.initial if value is None else value if spec.is_choice else value * spec.scale
    return values


def setup_inputs(mode, settings):
    """Every parameter input at ``mode``'s value (``mode_inputs``, else its default) but ``settings``
    (``{input: value}``): the bench a lesson or a link sets up."""
    return {**{field: BY_KEY[field].initial for field in PARAMETER_INPUTS}, **mode_inputs(mode), **settings}


def sample_interval(scenario, parameters):
    """The sample interval [s] of a run of ``scenario`` with model ``parameters`` (over its own): that of
    ``SAMPLE_INTERVAL``, or one of ``FINER`` that gives the fastest ripple ``RIPPLE_SAMPLES`` samples a period,
    else the finest (a 4 Hz ripple keeps 10 ms, a 25 Hz one takes 5 ms)."""
    kind = MANUAL if scenario.name == MANUAL else "scripted"
    values = {**scenario.parameters, **parameters}
    rippling = [
        values.get(frequency, describe(frequency)["value"])
        for share, frequency in RIPPLES.values()
        if values.get(share)
    ]
    fastest = max(rippling, default=0.0)
    wanted = 1.0 / (RIPPLE_SAMPLES * fastest) if fastest > 0.0 else math.inf
    intervals = (SAMPLE_INTERVAL[kind], *FINER[kind])
    return next((interval for interval in intervals if interval <= wanted * (1.0 + 1e-9)), intervals[-1])


def _declaration(spec):
    # Numbers are unbounded on purpose: the model checks them and answers with a message.
    if spec.key == "language":
        # Checked against the catalogues as they are when it is set: a language can be added while serving.
        return LanguageSelector(default=spec.initial, objects=list(spec.choices), doc=spec.label["en"])
    if spec.is_choice:
        return param.Selector(default=spec.initial, objects=list(spec.choices), doc=spec.label["en"])
    return param.Number(default=spec.initial, doc=spec.text())


Inputs = type("Inputs", (param.Parameterized,), {spec.key: _declaration(spec) for spec in INPUTS})
"""One parameter per input of ``inputs.INPUTS``."""


def lesson_run(mode, settings):
    """The run a bench shows once ``set_up(mode, **settings)``, computed as the session computes it."""
    scenario = scenario_for(mode)
    parameters = model_values(setup_inputs(mode, settings))
    return simulate(scenario, sample_interval=sample_interval(scenario, parameters), **parameters)
