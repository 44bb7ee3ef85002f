"""The bench's response to a small torque ripple, by linearisation: its transmissibility.

A coupling is "often installed as a vibration damping element" ([1], section
1).  About a steady operating point (the motor on, the clutch stuck, the
turbine turning against the slipping brake) the bench's equations, Eq. (16)
of [1] for the fluid with the shafts' Eqs. (14)-(15) and the motor curve, are
linearised as

    dx/dt = A x + B u,   y = C x + D u,

with ``x`` the fluid velocity and the shaft speeds (``stability.DYNAMIC``),
``u`` an added torque on the motor's rotor or on the brake [N m] and ``y`` a
speed or a meter's torque.  ``A``, ``B``, ``C`` and ``D`` are central finite
differences of the compiled right-hand side itself (``bench.evaluate``), with
relative steps of ``NUDGE``: the response follows every term of the model
without a second copy of its equations.  The gain and phase at ``f`` are those
of ``C (j 2 pi f I - A)^-1 B + D``: the steady amplitude and phase of the
output's ripple per newton-metre of the input's.

With ``coupling="rigid"`` a rigid shaft takes the coupling's place: what the
coupling damps is the difference between the two curves.  With
``shafts="compliant"`` the state also holds the armature's and the flywheel's
speeds and the shafts' twists, and the curves show the shafts' torsional
modes: on the default bench a rigid line rings at 72 Hz, 13.7 N m at meter 7
per N m of motor ripple, where the coupling passes at most 0.34.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import numpy as np

from . import bench
from .bench import OBS, M, P, S
from .errors import ModelInputError
from .messages import message
from .parameters import make_parameters
from .scenario import load_scenario
from .schema import RPM
from .simulator import pack
from .simulator import steady_state as steady_state_of
from .stability import DYNAMIC
from .steady import line_point, operating_point

INPUTS = ("motor_torque", "load_torque")
"""Where the ripple enters: the motor's air-gap torque, or the slipping brake's torque."""
OUTPUTS = {
    "motor_speed_rpm": ("state", S.motor_speed),
    "pump_speed_rpm": ("state", S.pump_speed),
    "turbine_speed_rpm": ("state", S.turbine_speed),
    "flywheel_speed_rpm": ("state", S.flywheel_speed),
    "pump_torque_Nm": ("observed", OBS.pump_torque),
    "turbine_torque_Nm": ("observed", OBS.turbine_torque),
    "fluid_torque_Nm": ("observed", OBS.fluid_torque),
}
"""The outputs a response can be of: schema columns, as the state or an observed torque."""
NUDGE = 1e-6
"""Relative step of the finite differences [-]."""
_RIPPLE = {
    "motor_torque": (P.motor_ripple, P.motor_ripple_frequency),
    "load_torque": (P.load_ripple, P.load_ripple_frequency),
}
"""Each input's packed ripple amplitude and frequency."""


def frequency_response(
    scenario="runup", *, input="motor_torque", output="turbine_speed_rpm", frequencies=None, **parameters
):
    """Gain and phase from a torque ripple to an output about the steady operating point (module docstring).

    Parameters
    ----------
    scenario : str, pathlib.Path, dict or Scenario, default "runup"
        The scenario whose parameters set the bench (its events are not run).
    input : {"motor_torque", "load_torque"}, default "motor_torque"
        Where the ripple torque enters (``INPUTS``).
    output : str, default "turbine_speed_rpm"
        A column of ``OUTPUTS``.
    frequencies : array_like, optional
        Frequencies [Hz], positive; by default 200 from 0.01 to 100 Hz, evenly spaced on a log scale.
    **parameters
        Bench parameters overriding the scenario's, such as ``coupling="rigid"`` or ``fill=0.6`` [-].

    Returns
    -------
    pandas.DataFrame
        ``frequency_Hz`` [Hz], ``gain`` [the output's unit per N m] and ``phase_deg`` [deg], the output's
        lead over the input's ripple, unwrapped from the lowest frequency.

    Raises
    ------
    ModelInputError
        For an unknown input or output, a frequency that is not positive, or bad parameters.
    """
    import pandas as pd

    if input not in INPUTS:
        raise ModelInputError(message("api.unknown_response_input", input=input, inputs=", ".join(INPUTS)))
    if output not in OUTPUTS:
        raise ModelInputError(message("api.unknown_response_output", output=output, outputs=", ".join(OUTPUTS)))
    frequencies = np.logspace(-2, 2, 200) if frequencies is None else np.asarray(frequencies, dtype=float)
    if frequencies.ndim != 1 or not np.all(frequencies > 0.0) or not np.all(np.isfinite(frequencies)):
        raise ModelInputError(message("api.response_frequencies"))
    params = make_parameters(load_scenario(scenario).parameters, **parameters)
    a, b, c, d = linearised(params, input, output)
    s = 2j * np.pi * frequencies[:, None, None]
    transfer = c @ np.linalg.solve(s * np.eye(len(DYNAMIC)) - a, np.broadcast_to(b, (len(frequencies), *b.shape)))
    transfer = transfer[:, 0, 0] + d
    return pd.DataFrame(
        {
            "frequency_Hz": frequencies,
            "gain": np.abs(transfer),
            "phase_deg": np.degrees(np.unwrap(np.angle(transfer))),
        }
    )


def steady_state(params):
    """The steady state and modes about which the bench is linearised.

    Parameters
    ----------
    params : BenchParameters
        The bench; with ``coupling="rigid"`` the line turns as one where the motor curve meets the brake.

    Returns
    -------
    y : numpy.ndarray
        The state (``bench.STATE``), the clock at 0.
    m : numpy.ndarray
        The modes: the motor on, the clutch engaged and stuck, the brake slipping forward.

    Raises
    ------
    ModelInputError
        When the brake holds the turbine there (a held brake's reaction passes no ripple on), or the
        motor cannot carry the load.
    """
    m = np.zeros(len(bench.MODES), dtype=np.int64)
    m[M.motor_on] = m[M.clutch_engaged] = m[M.brake_slip] = 1
    if params.coupling == "rigid":
        point = line_point(params, params.brake_torque)
        if point is None:
            raise ModelInputError(message("api.response_no_steady_point", load_Nm=params.brake_torque))
        return steady_state_of(params, point), m
    point = operating_point(params, "released")
    if point["turbine_speed"] <= 0.0:
        raise ModelInputError(message("api.response_turbine_held", load_Nm=params.brake_torque))
    return steady_state_of(params, point), m


def rippling_torque(params, input):
    """The steady torque [N m] whose share ``input``'s ripple is: the motor's air-gap torque at the steady point,
    which carries the load and every bearing, or the slipping brake's.

    Raises
    ------
    ModelInputError
        When that torque is not positive, so that no ripple of it can be linearised.
    """
    if input == "motor_torque":
        y, m = steady_state(params)
        torque = bench.motor_drive(y[S.motor_speed], pack(params), m)[0]
    else:
        torque = params.brake_torque
    if not torque > 0.0:
        raise ModelInputError(message("api.response_no_torque", input=input))
    return torque


def linearised(params, input, output):
    """``A``, ``B``, ``C`` and ``D`` of the bench about ``steady_state`` (module docstring).

    Parameters
    ----------
    params : BenchParameters
        The bench.
    input : str
        One of ``INPUTS``.
    output : str
        One of ``OUTPUTS``.

    Returns
    -------
    tuple of numpy.ndarray
        ``A`` [1/s] over ``stability.DYNAMIC``, ``B`` [state unit/s per N m] as a column, ``C`` [output
        unit per state unit] as a row, and ``D`` [output unit per N m], a float.
    """
    p = pack(params)
    y, m = steady_state(params)
    kind, index = OUTPUTS[output]
    dynamic = list(DYNAMIC)

    def rates_and_observed(state, packed):
        rates, observed = np.empty(bench.N_STATE), np.empty(bench.N_OBS)
        bench.evaluate(state, packed, m, rates, observed)
        return rates[dynamic], observed[index] if kind == "observed" else state[index] * RPM

    a = np.empty((len(dynamic), len(dynamic)))
    c = np.empty((1, len(dynamic)))
    for column, state_index in enumerate(dynamic):
        step = NUDGE * max(1.0, abs(y[state_index]))
        up, down = y.copy(), y.copy()
        up[state_index] += step
        down[state_index] -= step
        (rates_up, out_up), (rates_down, out_down) = rates_and_observed(up, p), rates_and_observed(down, p)
        a[:, column] = (rates_up - rates_down) / (2.0 * step)
        c[0, column] = (out_up - out_down) / (2.0 * step)
    # The ripple is a share of its torque: a share of NUDGE / torque at the crest of sin (1 Hz, t = 1/4 s)
    # adds NUDGE newton-metres.
    amplitude, frequency = _RIPPLE[input]
    torque = rippling_torque(params, input)
    crest = y.copy()
    crest[S.clock] = 0.25
    sides = []
    for sign in (1.0, -1.0):
        nudged = p.copy()
        nudged[frequency] = 1.0
        nudged[amplitude] = sign * NUDGE / torque
        sides.append(rates_and_observed(crest, nudged))
    b = ((sides[0][0] - sides[1][0]) / (2.0 * NUDGE)).reshape(-1, 1)
    d = (sides[0][1] - sides[1][1]) / (2.0 * NUDGE)
    return a, b, c, float(d)
