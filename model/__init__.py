"""Virtual test bench of a hydrodynamic coupling (Khatir, Bouchetara, Boutchicha, Mechanika 2014).

``simulate(scenario, duration=None, **parameters)`` runs a built-in mode
(``mode1`` ... ``mode4``, ``braking``, ``runup``), a TOML file or a Scenario,
and returns a Result whose ``to_frame()`` follows ``schema.COLUMNS``.
"""

from .errors import ModelInputError, ParameterError, ScenarioError, StepError
from .parameters import BenchParameters, make_parameters
from .response import frequency_response
from .results import Result
from .scenario import BUILTIN_NAMES, Scenario, load_scenario
from .simulator import Simulator, simulate
from .steady import capacity_factor, characteristic, operating_point

__all__ = [
    "BUILTIN_NAMES",
    "BenchParameters",
    "ModelInputError",
    "ParameterError",
    "Result",
    "Scenario",
    "ScenarioError",
    "Simulator",
    "StepError",
    "capacity_factor",
    "characteristic",
    "frequency_response",
    "load_scenario",
    "make_parameters",
    "operating_point",
    "simulate",
]
