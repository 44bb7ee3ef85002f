"""Every dashboard input, declared once: its identifier, unit, step, range, slider, link key, and whether the
fit offers it; its label and its choices' labels are the catalogue's (``inputs.KEY.label``,
``inputs.KEY.choices.CHOICE``, ``app.i18n``).  No Panel import: the session and the views read it.

An input's identifier is the ``BenchSession`` parameter and the stable name in links, CSV files and
code, whatever the language shown (``?mode=braking``); only its labels are translated.  A model
parameter's range comes from ``model.parameters``, scaled into the input's unit.
"""

import dataclasses
import math
from collections.abc import Mapping

from model import ModelInputError
from model.characteristic import CHOICES as CHARACTERISTICS
from model.characteristic import PAPER
from model.parameters import COUPLINGS, SHAFTS, describe
from model.relay import TRIP_CLASSES

from .i18n import ENGLISH, LANGUAGE_NAMES, Word, catalogue, message
from .lessons.files import NO_LESSON, check_settings, lesson_choices
from .modes import MODES


@dataclasses.dataclass(frozen=True)
class Input:
    """One input of the dashboard (module docstring).

    ``parameter`` is the model parameter it sets (None for a setting of the session), ``scale`` the
    input's units per model unit, ``unit`` the same in every language or a ``Word``, ``choices``
    ``{identifier: its label in every language}`` for a choice, ``slider`` the range of a slider beside the
    number box (None: no slider), ``bounds`` and ``default`` a setting's own (a parameter's come from the
    model), ``buttons`` whether a choice shows as a row of buttons rather than a list, ``active_when``
    ``(input, value)``: the input does anything only while that other input has that value (else its widgets
    are disabled, saying why: ``inputs.KEY.inactive``).  A link may give a choice by its identifier or, as
    older links did, by a label.
    """

    key: str
    unit: str | Word = ""
    parameter: str | None = None
    scale: float = 1.0
    step: float | None = None
    slider: tuple | None = None
    fit: bool = False
    url: str | None = None
    choices: Mapping | None = None
    bounds: tuple | None = None
    default: object = None
    buttons: bool = False
    active_when: tuple | None = None

    @property
    def label(self):
        return Word(f"inputs.{self.key}.label")

    @property
    def short(self):
        """A model parameter's short name, as a run's label and the fit's results name it (in English its link key)."""
        return Word(f"inputs.{self.key}.short")

    @property
    def inactive_reason(self):
        """Why the input does nothing while ``active_when`` does not hold, in every language (None: always acts)."""
        return None if self.active_when is None else Word(f"inputs.{self.key}.inactive")

    @property
    def link_key(self):
        return self.url or self.key

    @property
    def is_choice(self):
        return self.choices is not None

    @property
    def initial(self):
        """The default value, in the input's unit."""
        if self.parameter is None:
            return self.default
        value = describe(self.parameter)["value"]
        return value if self.is_choice else value * self.scale

    @property
    def range(self):
        """``(low, high)`` a number accepts, in the input's unit."""
        if self.bounds is not None:
            return self.bounds
        info = describe(self.parameter)
        return info["min"] * self.scale, info["max"] * self.scale

    def text(self, language="en"):
        """The label, with the unit in brackets where it has one."""
        unit = translated(self.unit, language)
        return f"{self.label[language]} [{unit}]" if unit else self.label[language]

    def accepts(self, value):
        """Whether ``value`` is a number inside the range (a choice is checked by param)."""
        low, high = self.range
        return is_number(value) and low <= value <= high

    def range_message(self):
        """The range as a Message: ``[0, 100] %``."""
        low, high = self.range
        unit = self.unit.message() if isinstance(self.unit, Word) else self.unit
        return message("input.range", low=low, high=high, unit=unit)

    def options(self, language="en"):
        """``{label: identifier}`` of a choice, as a select shows it."""
        return {labels[language]: key for key, labels in self.choices.items()}

    def from_link(self, text, name=None):
        """The value a link's ``text`` stands for; a ModelInputError says why it stands for none, naming the
        value ``name`` (by default its link key)."""
        name = name or self.link_key
        if self.is_choice:
            if text in self.choices:
                return text
            labels = {label: key for key, labels in self.choices.items() for label in labels.values()}
            if text in labels:
                return labels[text]
            raise ModelInputError(message("link.not_a_choice", key=name, text=text, choices=", ".join(self.choices)))
        try:
            value = float(text)
        except ValueError:
            raise ModelInputError(message("link.not_a_number", key=name, text=text)) from None
        if not self.accepts(value):
            raise ModelInputError(message("link.out_of_range", key=name, text=text, range=self.range_message()))
        return value


def is_number(value):
    """Whether ``value`` is a finite int or float (not a bool)."""
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


def translated(text, language):
    """``text`` in ``language``: a Word's, or the same in every language."""
    return text[language] if isinstance(text, Mapping) else text


def characteristic_label(name):
    """The paper's loop or a table, by its own words where the catalogue has them (a shipped table's), else
    as ``Table: NAME``."""
    key = f"inputs.characteristic.choices.{name}"
    return Word(key) if name == PAPER or key in catalogue(ENGLISH) else Word("inputs.characteristic.table", name=name)


def catalogued(key, identifiers):
    """The choices ``identifiers`` of input ``key``, each labelled by the catalogue's ``inputs.KEY.choices.ID``."""
    return {identifier: Word(f"inputs.{key}.choices.{identifier}") for identifier in identifiers}


def ripple_inputs(where):
    """The two inputs of the torque ripple of ``where`` ("motor" or "load"): its share [%] and its frequency."""
    return (
        Input(
            f"{where}_ripple_percent",
            "%",
            parameter=f"{where}_ripple",
            scale=100.0,
            step=1.0,
            slider=(0.0, 50.0),
            url=f"{where}_ripple",
        ),
        Input(f"{where}_ripple_frequency", "Hz", parameter=f"{where}_ripple_frequency", step=0.5, slider=(0.5, 50.0)),
    )


INPUTS = (
    Input("mode", choices=catalogued("mode", MODES), default="braking"),
    Input("lesson", choices=lesson_choices(), default=NO_LESSON),
    Input(
        "fill_percent",
        "%",
        parameter="fill",
        scale=100.0,
        step=5.0,
        slider=(0.0, 100.0),
        fit=True,
        url="fill",
    ),
    Input(
        "J1",
        "kg·m²",
        parameter="J1",
        step=0.01,
        slider=(0.01, 0.5),
        fit=True,
    ),
    Input(
        "J2",
        "kg·m²",
        parameter="J2",
        step=0.05,
        slider=(0.3, 2.0),
        fit=True,
    ),
    Input(
        "L",
        "-",
        parameter="L",
        step=0.1,
        slider=(0.5, 10.0),
        fit=True,
        # A table sets the loss coefficient from its curve (model/characteristic.py): L is the paper's loop's.
        active_when=("characteristic", PAPER),
    ),
    Input(
        "Phi",
        "m",
        parameter="Phi",
        step=0.01,
        slider=(0.05, 1.5),
        fit=True,
    ),
    Input(
        "characteristic",
        parameter="characteristic",
        choices={name: characteristic_label(name) for name in CHARACTERISTICS},
    ),
    Input("coupling", parameter="coupling", choices=catalogued("coupling", COUPLINGS)),
    Input("shafts", parameter="shafts", choices=catalogued("shafts", SHAFTS)),
    *(
        Input(
            f"{side}_stiffness",
            "kN·m/rad",
            parameter=f"{side}_stiffness",
            scale=1e-3,
            step=1.0,
            active_when=("shafts", "compliant"),
        )
        for side in ("drive", "driven")
    ),
    Input(
        "motor_model",
        parameter="motor_model",
        url="motor",
        choices=catalogued("motor_model", ("induction", "constant")),
    ),
    Input(
        "motor_torque",
        "N·m",
        parameter="motor_torque",
        step=1.0,
        slider=(0.0, 100.0),
        active_when=("motor_model", "constant"),
    ),
    Input(
        "relay_class",
        parameter="relay_class",
        url="relay",
        choices=catalogued("relay_class", TRIP_CLASSES),
        # The relay heats with the stator current, which the constant-torque motor has none of (model/bench.py).
        active_when=("motor_model", "induction"),
    ),
    Input(
        "brake_torque",
        "N·m",
        parameter="brake_torque",
        step=1.0,
        slider=(0.0, 100.0),
    ),
    # A torque ripple: an engine's pulsation at the motor, a compressor's at the brake (a mode may set it).
    *ripple_inputs("motor"),
    *ripple_inputs("load"),
    Input(
        "playback",
        Word("inputs.playback.unit"),
        step=0.5,
        bounds=(0.1, 10.0),
        default=1.0,
        url="speed",
    ),
    Input(
        "language",
        choices=LANGUAGE_NAMES,
        default="en",
        buttons=True,
        url="lang",
    ),
    Input(
        "torque_unit",
        choices=catalogued("torque_unit", ("N m", "daN m")),
        default="N m",
        buttons=True,
    ),
    Input(
        "speed_unit",
        choices=catalogued("speed_unit", ("rpm", "rad/s")),
        default="rpm",
        buttons=True,
    ),
    Input(
        "present",
        choices=catalogued("present", ("0", "1")),
        default="0",
        buttons=True,
    ),
)
BY_KEY = {spec.key: spec for spec in INPUTS}
check_settings(BY_KEY)
PARAMETER_INPUTS = tuple(spec.key for spec in INPUTS if spec.parameter is not None)
"""The inputs that set a model parameter; a change recomputes the run."""
FIT_CHOICES = tuple(spec.parameter for spec in INPUTS if spec.fit)
"""Model parameters the dashboard's fit offers."""
BY_PARAMETER = {spec.parameter: spec for spec in INPUTS if spec.parameter is not None}
