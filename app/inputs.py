"""Every dashboard input, declared once: its identifier, labels in each language, unit, step, range,
slider, link key, and whether the fit offers it.  No Panel import: the session and the views read it.

An input's identifier is the ``BenchSession`` parameter and the stable name in links, CSV files and
code, whatever the language shown (``?mode=braking``); only its labels are translated.  A model
parameter's range comes from ``model.parameters``, scaled into the input's unit.
"""

import dataclasses
import math

from model.characteristic import CHOICES as CHARACTERISTICS
from model.characteristic import PAPER
from model.parameters import describe

from .lessons.state import NO_LESSON, check_settings, lesson_choices
from .texts import LANGUAGES, MODE_LABELS, same


@dataclasses.dataclass(frozen=True)
class Input:
    """One input of the dashboard (module docstring).

    ``parameter`` is the model parameter it sets (None for a setting of the session), ``scale`` the
    input's units per model unit, ``choices`` ``{identifier: {language: label}}`` for a choice,
    ``slider`` the range of a slider beside the number box (None: no slider), ``bounds`` and
    ``default`` a setting's own (a parameter's come from the model), ``buttons`` whether a choice shows
    as a row of buttons rather than a list.  A link may give a choice by its
    identifier or, as older links did, by a label.
    """

    key: str
    label: dict
    unit: str | dict = ""
    parameter: str | None = None
    scale: float = 1.0
    step: float | None = None
    slider: tuple | None = None
    fit: bool = False
    url: str | None = None
    choices: dict | None = None
    bounds: tuple | None = None
    default: object = None
    buttons: bool = False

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

    def range_text(self, language="en"):
        low, high = self.range
        return f"[{low:g}, {high:g}] {translated(self.unit, language)}".rstrip()

    def options(self, language="en"):
        """``{label: identifier}`` of a choice, as a select shows it."""
        return {labels[language]: key for key, labels in self.choices.items()}

    def from_link(self, text):
        """The value a link's ``text`` stands for; a ValueError says why it stands for none."""
        if self.is_choice:
            if text in self.choices:
                return text
            labels = {label: key for key, labels in self.choices.items() for label in labels.values()}
            if text in labels:
                return labels[text]
            raise ValueError("not one of " + ", ".join(self.choices))
        try:
            value = float(text)
        except ValueError:
            raise ValueError("not a number") from None
        if not self.accepts(value):
            raise ValueError(f"outside its valid range {self.range_text()}")
        return value


def is_number(value):
    """Whether ``value`` is a finite int or float (not a bool)."""
    return not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)


def translated(text, language):
    return text[language] if isinstance(text, dict) else text


INPUTS = (
    Input("mode", {"en": "Mode", "fr": "Mode"}, choices=MODE_LABELS, default="braking"),
    Input("lesson", {"en": "Lesson", "fr": "Leçon"}, choices=lesson_choices(), default=NO_LESSON),
    Input(
        "fill_percent",
        {"en": "Oil fill", "fr": "Remplissage d'huile"},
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
        {"en": "J1, pump side", "fr": "J1, côté pompe"},
        "kg·m²",
        parameter="J1",
        step=0.01,
        slider=(0.01, 0.5),
        fit=True,
    ),
    Input(
        "J2",
        {"en": "J2, turbine side with flywheel", "fr": "J2, côté turbine avec volant"},
        "kg·m²",
        parameter="J2",
        step=0.05,
        slider=(0.3, 2.0),
        fit=True,
    ),
    Input(
        "L",
        {"en": "Loss coefficient L", "fr": "Coefficient de pertes L"},
        "-",
        parameter="L",
        step=0.1,
        slider=(0.5, 10.0),
        fit=True,
    ),
    Input(
        "Phi",
        {"en": "Inertance length Φ", "fr": "Longueur d'inertance Φ"},
        "m",
        parameter="Phi",
        step=0.01,
        slider=(0.05, 1.5),
        fit=True,
    ),
    Input(
        "characteristic",
        {"en": "Characteristic", "fr": "Caractéristique"},
        parameter="characteristic",
        choices={
            name: (
                {"en": "Paper's loop (L)", "fr": "Boucle de l'article (L)"}
                if name == PAPER
                else {"en": f"Table: {name}", "fr": f"Table : {name}"}
            )
            for name in CHARACTERISTICS
        },
    ),
    Input(
        "motor_model",
        {"en": "Motor", "fr": "Moteur"},
        parameter="motor_model",
        url="motor",
        choices={
            "induction": {"en": "Induction curve", "fr": "Courbe asynchrone"},
            "constant": {"en": "Constant torque", "fr": "Couple constant"},
        },
    ),
    Input(
        "motor_torque",
        {"en": "Motor torque, constant", "fr": "Couple moteur, constant"},
        "N·m",
        parameter="motor_torque",
        step=1.0,
        slider=(0.0, 100.0),
    ),
    Input(
        "brake_torque",
        {"en": "Brake torque", "fr": "Couple de frein"},
        "N·m",
        parameter="brake_torque",
        step=1.0,
        slider=(0.0, 100.0),
    ),
    Input(
        "playback",
        {"en": "Playback speed", "fr": "Vitesse de lecture"},
        {"en": "× real time", "fr": "× temps réel"},
        step=0.5,
        bounds=(0.1, 10.0),
        default=1.0,
        url="speed",
    ),
    Input(
        "language",
        {"en": "Language", "fr": "Langue"},
        choices={"en": same("English"), "fr": same("Français")},
        default="en",
        buttons=True,
        url="lang",
    ),
    Input(
        "torque_unit",
        {"en": "Torque unit", "fr": "Unité de couple"},
        choices={"N m": same("N·m"), "daN m": same("daN·m")},
        default="N m",
        buttons=True,
    ),
    Input(
        "speed_unit",
        {"en": "Speed unit", "fr": "Unité de vitesse"},
        choices={"rpm": {"en": "rpm", "fr": "tr/min"}, "rad/s": same("rad/s")},
        default="rpm",
        buttons=True,
    ),
    Input(
        "present",
        {"en": "Presentation", "fr": "Présentation"},
        choices={"0": {"en": "Off", "fr": "Non"}, "1": {"en": "Projector", "fr": "Projecteur"}},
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
LABELS = {language: {spec.label["en"]: spec.label[language] for spec in INPUTS} for language in LANGUAGES}
"""An input's English label -> its label in each language, for the messages that name it."""
