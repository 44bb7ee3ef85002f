"""A steady characteristic given as a table, kept dynamic through Eq. (16) of [1].

The paper's loop fixes the shape of the torque-slip curve: with the default
geometry the stall torque is about 5.8 times the rated one whatever ``L`` is.
A powertrain engineer describes a coupling instead by its steady capacity
factor ``lambda(s) = M / (rho w1^2 D^5)`` against slip ``s``, with ``D = 2 r2``
(a catalogue curve; Simscape's couplings take the same table).

To keep the fluid's dynamics, the table does not replace the torque: it sets
the loss coefficient of Eq. (16).  With ``dc2/dt = 0``, Eq. (16) gives
``c2 = sqrt(h / L)`` and Eq. (14) the torque, so the steady torque equals the
table's when

    L(s) = h / c2^2,   c2 = lambda D^5 w1 / (A (r2^2 - r1e^2 (1 - s))),

which does not depend on the speed (``h`` is the head of Eq. 11).  The fluid
inertia ``Phi`` then lags the transmitted torque as in the paper's model, and
the energy identity of ``coupling`` holds for any ``L``, so the bench's
energy balance stays closed.  Reverse flow mirrors the table, the faster
shaft driving.  Below ``SLIP_FLOOR`` the coefficient is held at its value
there, so that it stays finite at synchronism.

Counter-rotation
----------------
The slip is the faster shaft's, ``s = 1 - w_slow / w_fast`` with the ratio's
sign: from 0 to 1 while both turn the same way, from 1 to 2 when the slower
turns backwards (a coupling driven backwards, the hydrodynamic brake), 2 at
``w2 = -w1``.  A table may give points up to slip 2; beyond its last point
it holds its last capacity factor, so a table that ends at stall brakes a
counter-rotating turbine with its stall torque.  Eq. (16)'s head,
``(r2^2 - r1e^2)(w1^2 - w2^2)``, vanishes at slip 2 whatever ``L`` is: the
coefficient is held at its value ``SLIP_FLOOR`` short of 2, and the torque
falls to 0 only within that last ``SLIP_FLOOR``.  The paper's own loop,
with its constant ``L``, rises 5 % above its stall torque near slip 1.2 and
then falls to 0 at slip 2 (58 % of stall at 1.9, 19 % at 1.99).

A table file (``characteristics/*.toml``) holds ``slip`` from 0 to at least
1 and at most 2, ``capacity_factor`` at ``service_fill`` (0 at no slip,
positive beyond), the ``fill_exponent`` of the fill scaling
``lambda (fill / service_fill)^n`` and its ``source``.

[1] T. Khatir, M. Bouchetara, D. Boutchicha, Mechanika 20(4), 2014.
"""

import math
import tomllib
from pathlib import Path
from typing import NamedTuple

import numpy as np

from . import coupling
from .errors import ModelInputError
from .messages import message

PAPER = "paper"
"""The characteristic of the paper's loop, Eq. (16) with the constant ``L``."""
SLIP_FLOOR = 0.002
MAX_POINTS = 32
TABLE_FOLDER = Path(__file__).with_name("characteristics")


class Table(NamedTuple):
    """A steady capacity-factor table (module docstring)."""

    source: str
    service_fill: float
    fill_exponent: float
    slip: np.ndarray
    capacity_factor: np.ndarray


def table_loss_coefficient(w1, w2, r1e_sq, r2, area, fill, slips, factors, service_fill, fill_exponent, empty):
    """Loss coefficient with which Eq. (16)'s steady torque is the table's (module docstring).

    The slip is the faster shaft's, signed (module docstring), within ``SLIP_FLOOR`` of 0 and of 2; the
    capacity factor is ``factors`` interpolated at it in ``slips``, held beyond their last, and scaled by
    ``(fill / service_fill) ** fill_exponent``.

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    r1e_sq : float
        Squared inner turning radius at ``fill`` [m^2].
    r2 : float
        Outer radius of the mean streamline [m].
    area : float
        Circulating section at ``fill`` [m^2].
    fill : float
        Oil fill [-].
    slips : numpy.ndarray
        The table's slips, rising from 0 to 1 or up to 2 [-].
    factors : numpy.ndarray
        The table's capacity factors at ``slips`` [-].
    service_fill : float
        Fill at which the table holds [-].
    fill_exponent : float
        Exponent ``n`` of the fill scaling [-].
    empty : float
        Coefficient [-] returned without oil, where no coefficient gives a torque.

    Returns
    -------
    float
        Loss coefficient ``L`` [-], positive and finite.
    """
    if abs(w1) >= abs(w2):
        ratio = w2 / w1 if w1 != 0.0 else 1.0
    else:
        ratio = w1 / w2
    slip = min(max(1.0 - ratio, SLIP_FLOOR), 2.0 - SLIP_FLOOR)
    capacity = np.interp(slip, slips, factors) * (fill / service_fill) ** fill_exponent
    if not capacity > 0.0 or not area > 0.0:
        return empty
    # Inline, not a helper: numba compiles this function alone.
    c2_per_speed = capacity * (2.0 * r2) ** 5 / (area * (r2 * r2 - r1e_sq * (1.0 - slip)))
    if not c2_per_speed * c2_per_speed > 0.0:
        return empty  # a trace of oil, whose squares underflow
    coefficient = (r2 * r2 - r1e_sq) * slip * (2.0 - slip) / (c2_per_speed * c2_per_speed)
    return coefficient if 0.0 < coefficient < math.inf else empty


def read_table(path):
    """The capacity-factor table in a TOML file.

    Parameters
    ----------
    path : str or pathlib.Path
        A file with ``source``, ``service_fill`` [-], ``fill_exponent`` [-],
        ``slip`` [-] (from 0, through 1, up to at most 2) and ``capacity_factor`` [-].

    Returns
    -------
    Table
        The table, checked.

    Raises
    ------
    ModelInputError
        Naming the file and what is wrong with it.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        slip = np.asarray(data["slip"], dtype=float)
        factors = np.asarray(data["capacity_factor"], dtype=float)
        table = Table(str(data["source"]), float(data["service_fill"]), float(data["fill_exponent"]), slip, factors)
    except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as error:
        raise ModelInputError(message("table.unreadable", file=path.name, reason=str(error))) from None
    problems = []
    if slip.ndim != 1 or slip.shape != factors.shape or not 3 <= slip.size <= MAX_POINTS:
        problems.append(message("table.lengths", most=MAX_POINTS))
    elif not (slip[0] == 0.0 and 1.0 <= slip[-1] <= 2.0 and 1.0 in slip and np.all(np.diff(slip) > 0.0)):
        problems.append(message("table.slip_not_rising"))
    elif not (factors[0] == 0.0 and np.all(factors[1:] > 0.0) and np.all(np.isfinite(factors))):
        problems.append(message("table.factor_sign"))
    if not 0.0 < table.service_fill <= 1.0:
        problems.append(message("table.service_fill"))
    if not 0.0 <= table.fill_exponent <= 5.0:
        problems.append(message("table.fill_exponent"))
    if problems:
        raise ModelInputError(message("table.problems", file=path.name, problems=problems))
    return table


TABLES = {path.stem: read_table(path) for path in sorted(TABLE_FOLDER.glob("*.toml"))}
"""The shipped tables by name."""
CHOICES = (PAPER, *TABLES)


def loss_coefficient(w1, w2, fill, params):
    """Loss coefficient of Eq. (16) with the characteristic ``params.characteristic``.

    Parameters
    ----------
    w1, w2 : float
        Pump and turbine speeds [rad/s].
    fill : float
        Oil fill [-].
    params : BenchParameters or types.SimpleNamespace
        The bench parameters (or their plain values).

    Returns
    -------
    float
        ``params.L`` [-] for the paper's loop, else the table's (``table_loss_coefficient``) [-].
    """
    if params.characteristic == PAPER:
        return params.L
    table = TABLES[params.characteristic]
    return table_loss_coefficient(
        w1,
        w2,
        coupling.inner_radius_sq(params.r1, params.r2, fill),
        params.r2,
        coupling.circulating_area(params.A2, fill),
        fill,
        table.slip,
        table.capacity_factor,
        table.service_fill,
        table.fill_exponent,
        params.L,
    )
