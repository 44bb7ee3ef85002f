"""The shafts around the coupling: bearing friction and torsional compliance.

The paper's bench [1] is rigid and frictionless.  Here each shaft may be a torsion spring with a damper in
parallel, and each body loses torque to its bearings, seals and windage.

Friction
--------
A Coulomb term (bearings and seals) and a viscous one (windage, churning),

    M_f = b w + M_c tanh(w / w_c),

where ``w_c`` (``CREEP_SPEED``) rounds the Coulomb step off at rest: a body under a torque below ``M_c``
creeps at a few thousandths of ``w_c`` rather than sticking.  The rounding keeps the bearings out of the
stick-slip switching the clutch and the brake need, at a cost below 0.1 % of the friction torque away
from a crawl.  The defaults (``model.parameters``) are the order of magnitude of the catalogues: SKF's
rolling bearings catalogue gives ``M = 0.5 mu P d`` with ``mu = 0.0015`` for a deep-groove ball bearing,
0.01 to 0.03 N m for a shaft of 30 to 40 mm under 0.5 to 1 kN; a lip seal adds several times that.

Compliance
----------
A shaft of stiffness ``k`` and damping ``c`` carries ``M = k theta + c (w_a - w_b)``, its twist ``theta``
[rad] being the integral of the speed difference across it.  A strain-gauge torque meter is such a shaft
and reads the twist alone, ``k theta``.  A solid steel shaft of diameter ``d`` and length ``l`` has
``k = G pi d^4 / (32 l)`` with ``G = 79 GPa``: 2.1e4 N m/rad for 30 mm over 0.3 m.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import math

CREEP_SPEED = 0.1
"""Speed [rad/s] (about 1 rpm) over which the Coulomb friction rounds off through zero."""


def friction_torque(speed, coulomb, viscous):
    """Bearing and windage friction torque on a body, opposing its rotation (module docstring).

    Parameters
    ----------
    speed : float
        The body's speed [rad/s].
    coulomb : float
        Coulomb friction torque of its bearings and seals [N m].
    viscous : float
        Viscous friction coefficient of its windage [N m s/rad].

    Returns
    -------
    float
        Friction torque [N m], of the sign of ``speed``.
    """
    return viscous * speed + coulomb * math.tanh(speed / CREEP_SPEED)


def shaft_torque(twist, relative_speed, stiffness, damping):
    """Torque carried by a compliant shaft: spring and damper in parallel.

    Parameters
    ----------
    twist : float
        Twist of the shaft, input side ahead of output side [rad].
    relative_speed : float
        Input speed less output speed [rad/s].
    stiffness : float
        Torsional stiffness [N m/rad].
    damping : float
        Torsional damping [N m s/rad].

    Returns
    -------
    float
        Torque from the input side to the output side [N m].
    """
    return stiffness * twist + damping * relative_speed


def torsion_stiffness(diameter, length, shear_modulus=79e9):
    """Torsional stiffness of a solid round shaft, ``G pi d^4 / (32 l)``.

    Parameters
    ----------
    diameter : float
        Shaft diameter [m].
    length : float
        Shaft length [m].
    shear_modulus : float, default 79e9
        Shear modulus [Pa]; 79 GPa for steel.

    Returns
    -------
    float
        Stiffness [N m/rad].
    """
    return shear_modulus * math.pi * diameter**4 / (32.0 * length)
