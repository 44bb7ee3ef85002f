"""The bench's parameters: names, units, valid ranges and defaults.

Names follow the paper [1] where it has one (``rho, r1, r2, A2, Phi, L, J1,
J2``).  The paper gives no geometry, so the defaults are chosen to represent
its coupling (Tables 1 and 2): a 4 kW, 1436 rpm drive, oil of 800 kg/m^3, a
2.3 dm^3 working space filled to 1.84 dm^3 (80 %).  With them the steady slip
at the rated 26.6 N m is 3.5 %, inside the 2-5 % that constant-fill coupling
catalogues give, and with the turbine locked the motor settles at about
1090 rpm, above its 960 rpm breakdown speed: it does not stall.

``live`` parameters may be changed during a run by a ``set`` event; the
others (geometry, density, inertias) fix stored energy and are set once.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import functools
import math

import param

from .characteristic import CHOICES as CHARACTERISTICS
from .drivetrain import torsion_stiffness
from .errors import ParameterError
from .messages import message
from .relay import TRIP_CLASSES

SERVICE_FILL = 1.84 / 2.3
"""Service fill of Table 2 in [1]: 1.84 of 2.3 dm^3."""

MAX_RECOMMENDED_FILL = 0.8
"""Above this fill, thermal expansion of the oil can overpressure the casing."""

MOTOR_MODELS = ("induction", "constant")
COUPLINGS = ("fluid", "rigid")
SHAFTS = ("rigid", "compliant")
SELECTORS = ("motor_model", "coupling", "shafts", "relay_class", "characteristic")
"""Parameters that take one of a few names."""
WHOLE_NUMBERS = ("motor_pole_pairs",)
FRICTION_PARAMETERS = (
    "motor_friction",
    "motor_viscous",
    "pump_friction",
    "pump_viscous",
    "turbine_friction",
    "turbine_viscous",
)
FRICTIONLESS = dict.fromkeys(FRICTION_PARAMETERS, 0.0)
"""The paper's frictionless bearings [1]: the parameters that take every shaft's friction away."""
MIN_SHAFT_INERTIA = 1e-4
"""Least flywheel inertia [kg m^2] a compliant driven shaft can spin: with none the spring would turn nothing."""
"""Parameters that count something."""


class Quantity(param.Number):
    """A number with a unit, and whether a run may change it (``live``)."""

    __slots__ = ["unit", "live"]
    _slot_defaults = dict(param.Number._slot_defaults, unit="-", live=False)

    def __init__(self, default=0.0, *, unit="-", live=False, **params):
        super().__init__(default=default, **params)
        self.unit = unit
        self.live = live


class BenchParameters(param.Parameterized):
    """Every parameter of the simulated bench (Fig. 4 of [1])."""

    rho = Quantity(800.0, bounds=(500.0, 1500.0), unit="kg/m^3", doc="Oil density; 800 kg/m^3 from Table 1.")
    r1 = Quantity(
        0.060, bounds=(0.005, 1.0), unit="m", doc="Inner radius of the mean streamline (pump inlet, turbine outlet)."
    )
    r2 = Quantity(
        0.135,
        bounds=(0.01, 1.5),
        unit="m",
        doc="Outer radius of the mean streamline; 2 r2 = 270 mm suits 4 kW at 1500 rpm.",
    )
    A2 = Quantity(
        7.7e-3,
        bounds=(1e-5, 1.0),
        unit="m^2",
        doc="Meridian flow section at the turbine inlet, set for 3.5 % rated slip.",
    )
    Phi = Quantity(
        0.30,
        bounds=(0.01, 10.0),
        unit="m",
        doc="Inertance length, integral of A2/A along the stream; about 2.3 dm^3 / A2.",
    )
    L = Quantity(2.0, bounds=(0.01, 100.0), unit="-", doc="Total friction coefficient of one full circulation (Eq. 9).")
    characteristic = param.Selector(
        default="paper",
        objects=list(CHARACTERISTICS),
        doc="Steady torque-slip curve: the 'paper' loop with L, or a capacity-factor "
        "table (model/characteristics), with Phi's lag kept.",
    )
    J1 = Quantity(
        0.06,
        bounds=(1e-4, 100.0),
        unit="kg m^2",
        doc="Pump side with oil, without the motor rotor: wheel, shaft, clutch armature.",
    )
    J2 = Quantity(
        0.35,
        bounds=(1e-4, 100.0),
        unit="kg m^2",
        doc="Turbine side with oil, flywheel included: wheel, casing, flywheel.",
    )
    J_flywheel = Quantity(
        0.25, bounds=(0.0, 100.0), unit="kg m^2", doc="Share of J2 beyond torque meter 7: flywheel and brake disc."
    )
    J_armature = Quantity(
        0.006,
        bounds=(1e-5, 100.0),
        unit="kg m^2",
        doc="Share of J1 at the clutch's end of a compliant drive shaft: the clutch armature and hub.",
    )
    J_motor = Quantity(0.0131, bounds=(1e-4, 100.0), unit="kg m^2", doc="Motor rotor inertia of the 4 kW data set.")
    fill = Quantity(
        SERVICE_FILL,
        bounds=(0.0, 1.0),
        unit="-",
        live=True,
        doc="Oil fill as a fraction of the 2.3 dm^3 working space; service 0.8.",
    )
    motor_model = param.Selector(
        default="induction",
        objects=list(MOTOR_MODELS),
        doc="Motor torque: 'induction' curve or 'constant' motor_torque.",
    )
    motor_torque = Quantity(
        26.6,
        bounds=(-1000.0, 1000.0),
        unit="N m",
        live=True,
        doc="Motor torque when motor_model is 'constant' (the paper's M_p).",
    )
    motor_voltage = Quantity(
        400.0, bounds=(0.0, 1000.0), unit="V", live=True, doc="Line-to-line supply voltage of the induction motor."
    )
    motor_frequency = Quantity(
        50.0, bounds=(1.0, 400.0), unit="Hz", live=True, doc="Supply frequency of the induction motor."
    )
    motor_pole_pairs = Quantity(
        2.0, bounds=(1.0, 12.0), unit="-", doc="Pole pairs of the induction motor (2 for 4 poles); a whole number."
    )
    Rs = Quantity(1.405, bounds=(1e-3, 100.0), unit="Ohm", doc="Stator resistance per phase.")
    Rr = Quantity(1.395, bounds=(1e-3, 100.0), unit="Ohm", doc="Rotor resistance per phase, referred to the stator.")
    Ls = Quantity(0.178039, bounds=(1e-4, 10.0), unit="H", doc="Stator self-inductance per phase.")
    Lr = Quantity(0.178039, bounds=(1e-4, 10.0), unit="H", doc="Rotor self-inductance per phase.")
    Lm = Quantity(0.1722, bounds=(1e-4, 10.0), unit="H", doc="Magnetising inductance per phase.")
    coupling = param.Selector(
        default="fluid",
        objects=list(COUPLINGS),
        doc="Between pump and turbine: the 'fluid' coupling, or a 'rigid' shaft for comparison.",
    )
    relay_class = param.Selector(
        default="10",
        objects=list(TRIP_CLASSES),
        doc="Trip class of the motor's overload relay (IEC 60947-4-1), or 'off'.",
    )
    relay_current = Quantity(
        7.8,
        bounds=(0.1, 1000.0),
        unit="A",
        live=True,
        doc="Setting current of the overload relay; the motor's rated 7.8 A.",
    )
    clutch_capacity = Quantity(
        120.0,
        bounds=(0.0, 10000.0),
        unit="N m",
        live=True,
        doc="Friction torque of the engaged clutch, above the motor's 92 N m peak.",
    )
    brake_torque = Quantity(
        26.6,
        bounds=(0.0, 10000.0),
        unit="N m",
        live=True,
        doc="Friction torque of the released brake: the load, rated 26.6 N m.",
    )
    brake_lock_torque = Quantity(
        250.0,
        bounds=(0.0, 100000.0),
        unit="N m",
        live=True,
        doc="Holding torque of the locked brake, above any stall torque.",
    )
    motor_ripple = Quantity(
        0.0,
        bounds=(0.0, 0.5),
        unit="-",
        live=True,
        doc="Motor torque ripple, a share of the torque: a reciprocating engine's pulsation (0: none).",
    )
    motor_ripple_frequency = Quantity(
        25.0,
        bounds=(0.01, 500.0),
        unit="Hz",
        live=True,
        doc="Frequency of the motor torque ripple; a 4-stroke engine fires cylinders/2 times a turn.",
    )
    load_ripple = Quantity(
        0.0,
        bounds=(0.0, 0.5),
        unit="-",
        live=True,
        doc="Ripple of the slipping brake's torque, a share of it: a reciprocating compressor's (0: none).",
    )
    load_ripple_frequency = Quantity(
        25.0,
        bounds=(0.01, 500.0),
        unit="Hz",
        live=True,
        doc="Frequency of the load torque ripple.",
    )
    shafts = param.Selector(
        default="rigid",
        objects=list(SHAFTS),
        doc="The shafts either side of the coupling: 'rigid' as in the paper, or 'compliant' springs with "
        "dampers, torque meters 4 and 7 reading their twist (model.drivetrain).",
    )
    drive_stiffness = Quantity(
        round(torsion_stiffness(0.03, 0.3), -2),
        bounds=(100.0, 1e8),
        unit="N m/rad",
        doc="Torsional stiffness from the clutch armature through meter 4 to the pump: 30 mm steel, 0.3 m.",
    )
    drive_damping = Quantity(
        0.5,
        bounds=(0.0, 1e4),
        unit="N m s/rad",
        doc="Torsional damping of the drive shaft; 1.5 % of critical, the clutch stuck.",
    )
    driven_stiffness = Quantity(
        round(torsion_stiffness(0.03, 0.3), -2),
        bounds=(100.0, 1e8),
        unit="N m/rad",
        doc="Torsional stiffness from the turbine wheel through meter 7 to the flywheel: 30 mm steel, 0.3 m.",
    )
    driven_damping = Quantity(
        0.5,
        bounds=(0.0, 1e4),
        unit="N m s/rad",
        doc="Torsional damping of the driven shaft; 0.7 % of critical between turbine wheel and flywheel.",
    )
    motor_friction = Quantity(
        0.05,
        bounds=(0.0, 100.0),
        unit="N m",
        doc="Coulomb friction of the motor's two sealed ball bearings (SKF: mu = 0.0015).",
    )
    motor_viscous = Quantity(
        9e-4,
        bounds=(0.0, 10.0),
        unit="N m s/rad",
        doc="Viscous friction of the motor's cooling fan: about 20 W, 0.5 % of 4 kW, at rated speed.",
    )
    pump_friction = Quantity(
        0.1,
        bounds=(0.0, 100.0),
        unit="N m",
        doc="Coulomb friction of the pump shaft's bearings and the casing's lip seal.",
    )
    pump_viscous = Quantity(
        2e-4,
        bounds=(0.0, 10.0),
        unit="N m s/rad",
        doc="Viscous friction of the pump side: the spinning casing's windage.",
    )
    turbine_friction = Quantity(
        0.05,
        bounds=(0.0, 100.0),
        unit="N m",
        doc="Coulomb friction of the turbine shaft's two ball bearings: what keeps an unloaded coupling slipping.",
    )
    turbine_viscous = Quantity(
        2e-4,
        bounds=(0.0, 10.0),
        unit="N m s/rad",
        doc="Viscous friction of the turbine side: the flywheel's windage.",
    )
    heat_capacity = Quantity(
        11000.0, bounds=(10.0, 1e7), unit="J/K", doc="Oil (1.5 kg) plus casing (9 kg) heat capacity."
    )
    cooling_conductance = Quantity(
        3.5, bounds=(0.0, 1e5), unit="W/K", live=True, doc="Casing-to-air heat transfer; 40 K rise at rated slip."
    )
    ambient_temperature = Quantity(25.0, bounds=(-50.0, 100.0), unit="degC", live=True, doc="Ambient air temperature.")
    plug_temperature = Quantity(
        140.0,
        bounds=(50.0, 300.0),
        unit="degC",
        live=True,
        doc="Melting point of the fusible plug; 140 degC is the catalogue value.",
    )
    drain_time = Quantity(
        2.0, bounds=(0.01, 1000.0), unit="s", live=True, doc="Time constant of the oil draining through a melted plug."
    )

    def as_dict(self):
        """The values as ``{name: value}``, in declaration order."""
        return {name: getattr(self, name) for name in parameter_names()}


def parameter_names():
    """Names of every bench parameter.

    Returns
    -------
    list of str
        The names, in declaration order.
    """
    return [name for name in BenchParameters.param if name != "name"]


def describe(name):
    """What ``python -m model params`` tells of one parameter.

    Parameters
    ----------
    name : str
        A parameter name (``parameter_names``).

    Returns
    -------
    dict
        ``value`` (the default, in ``unit``), ``unit``, ``min`` and ``max`` (None
        for a choice), ``description``, and for a choice ``choices``.
    """
    spec = BenchParameters.param[name]
    if isinstance(spec, param.Selector):
        return {
            "value": spec.default,
            "unit": "-",
            "min": None,
            "max": None,
            "choices": list(spec.objects),
            "description": spec.doc,
        }
    low, high = spec.bounds
    return {"value": spec.default, "unit": spec.unit, "min": low, "max": high, "description": spec.doc}


def is_live(name):
    """Whether a ``set`` event may change a parameter during a run.

    Parameters
    ----------
    name : str
        A parameter name.

    Returns
    -------
    bool
        True for the live parameters (fill, torques, motor supply, thermal, motor model, relay class); geometry,
        density, inertias, the characteristic and the coupling are not.
    """
    # Of the choices, only a Quantity carries ``live``: the characteristic and the coupling are set once.
    spec = BenchParameters.param[name]
    return name in ("motor_model", "relay_class") or isinstance(spec, Quantity) and spec.live


def valid_range(name):
    """A number parameter's valid range, as the messages write it.

    Parameters
    ----------
    name : str
        A number parameter's name.

    Returns
    -------
    str
        Such as ``"[0, 1]"`` or ``"[0, 10000] N m"``.
    """
    info = describe(name)
    unit = "" if info["unit"] == "-" else f" {info['unit']}"
    return f"[{info['min']:g}, {info['max']:g}]{unit}"


def _not_a_number(name, value):
    return ParameterError(message("parameter.not_a_number", name=name, range=valid_range(name), value=value))


def coerce(name, value):
    """A value as the type a parameter takes, checked against its valid range.

    Parameters
    ----------
    name : str
        A parameter name.
    value : float or str
        A number (or its text) in the parameter's unit, or one of a choice's names.

    Returns
    -------
    float or str
        The number as a float, or the choice's name.

    Raises
    ------
    ParameterError
        For an unknown name, a non-number or a value outside the range, naming the parameter and its range.
    """
    if name not in parameter_names():
        raise ParameterError(message("parameter.unknown", name=name, known=", ".join(parameter_names())))
    spec = BenchParameters.param[name]
    if isinstance(spec, param.Selector):
        text = str(value).strip()
        if text not in spec.objects:
            choices = ", ".join(repr(choice) for choice in spec.objects)
            raise ParameterError(message("parameter.not_a_choice", name=name, value=value, choices=choices))
        return text
    if isinstance(value, bool):
        raise _not_a_number(name, value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise _not_a_number(name, value) from None
    low, high = spec.bounds
    if not math.isfinite(number) or not low <= number <= high:
        raise ParameterError(message("parameter.out_of_range", name=name, value=value, range=valid_range(name)))
    if name in WHOLE_NUMBERS and number != round(number):
        raise ParameterError(message("parameter.not_whole", name=name, value=value, range=valid_range(name)))
    return number


@functools.cache
def _defaults():
    return BenchParameters().as_dict()


def check_parameters(base=None, **overrides):
    """The values of ``base`` with ``overrides``, each checked.

    Parameters
    ----------
    base : BenchParameters or dict, optional
        Values to start from, each in its parameter's unit.
    **overrides
        Parameters and values replacing those of ``base``.

    Returns
    -------
    dict
        ``{name: value}`` of the values given, checked (``coerce``).

    Raises
    ------
    ParameterError
        For an unknown name, a non-numeric value, a value outside its range,
        ``r1 >= r2``, ``J_flywheel >= J2``, compliant shafts without a flywheel or with ``J_armature >= J1``,
        or ``Lm`` not below ``Ls`` and ``Lr``.
    """
    values = dict(base.as_dict() if isinstance(base, BenchParameters) else base or {})
    values.update(overrides)
    checked = {name: coerce(name, value) for name, value in values.items()}
    merged = {**_defaults(), **checked}
    if merged["r1"] >= merged["r2"]:
        raise ParameterError(message("parameter.r1_not_below_r2", r1=merged["r1"], r2=merged["r2"]))
    if merged["J_flywheel"] >= merged["J2"]:
        raise ParameterError(
            message("parameter.flywheel_not_below_J2", J_flywheel=merged["J_flywheel"], J2=merged["J2"])
        )
    if merged["shafts"] == "compliant" and merged["J_flywheel"] < MIN_SHAFT_INERTIA:
        raise ParameterError(message("parameter.compliant_without_flywheel", J_flywheel=merged["J_flywheel"]))
    if merged["shafts"] == "compliant" and merged["J_armature"] >= merged["J1"]:
        raise ParameterError(
            message("parameter.armature_not_below_J1", J_armature=merged["J_armature"], J1=merged["J1"])
        )
    if merged["Lm"] >= min(merged["Ls"], merged["Lr"]):
        raise ParameterError(message("parameter.Lm_not_below_Ls_Lr", Lm=merged["Lm"]))
    return checked


def make_parameters(base=None, **overrides):
    """Validated bench parameters: the defaults, then ``base``, then ``overrides``.

    Parameters
    ----------
    base : BenchParameters or dict, optional
        Values to start from, each in its parameter's unit.
    **overrides
        Parameters and values replacing those of ``base``, such as ``fill=0.7`` [-].

    Returns
    -------
    BenchParameters
        Every parameter, checked as by ``check_parameters``.

    Raises
    ------
    ParameterError
        Naming the parameter and its valid range.

    Examples
    --------
    >>> make_parameters(fill=0.7, J2=0.5).fill
    0.7
    """
    return BenchParameters(**check_parameters(base, **overrides))


def fill_warning(fill):
    """The over-fill warning, above the recommended maximum fill of 80 %.

    Parameters
    ----------
    fill : float
        Oil fill [-].

    Returns
    -------
    str or None
        The warning, or None at or below ``MAX_RECOMMENDED_FILL``.
    """
    if fill > MAX_RECOMMENDED_FILL + 1e-9:
        return message("parameter.over_fill", fill_percent=100 * fill, limit_percent=100 * MAX_RECOMMENDED_FILL)
    return None
