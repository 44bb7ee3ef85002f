"""Recorder dialects: how each kind of bench recorder writes its CSV export.

``model.importer`` reads every file with the first dialect of ``DIALECTS``
whose ``signature`` its first lines hold; the generic dialect, last, takes
every file.  A new recorder is one more ``Dialect`` in that table.
"""

import dataclasses
import re

CHANNELS = {
    "time_s": ("time", "t", "timestamp", "time stamp", "elapsed time"),
    "motor_speed_rpm": ("motor speed", "motor rpm", "n motor", "speed motor", "tachometer a", "tacho a", "motor"),
    "pump_speed_rpm": ("pump speed", "n pump", "np", "n p", "n1", "input speed", "primary speed", "speed pump"),
    "turbine_speed_rpm": (
        "turbine speed",
        "n turbine",
        "nt",
        "n t",
        "n2",
        "output speed",
        "secondary speed",
        "speed turbine",
    ),
    "fluid_velocity_m_s": ("fluid velocity", "c2", "meridian velocity"),
    "motor_torque_Nm": ("motor torque", "torque motor", "m motor"),
    "pump_torque_Nm": ("pump torque", "mp", "m p", "m1", "input torque", "torque pump", "torque meter 4"),
    "turbine_torque_Nm": ("turbine torque", "mt", "m t", "m2", "output torque", "torque turbine", "torque meter 7"),
    "brake_torque_Nm": ("brake torque", "torque brake", "m brake"),
    "oil_temperature_C": ("oil temperature", "oil temp", "temperature", "temp"),
}
"""Channel -> header names every dialect recognises, compared without units, case or punctuation."""

SIGNATURE_LINES = 20
"""Lines at the head of a file searched for a dialect's signature."""


@dataclasses.dataclass(frozen=True)
class Dialect:
    """One recorder's way of writing CSV.

    ``signature`` is a regular expression searched in the file's first
    ``SIGNATURE_LINES`` lines (the empty one matches every file).  The table's
    ``separators`` are tried and the one giving the most numbers kept;
    ``decimals`` are the decimal marks read, less the separator.  With
    ``units_row`` a row of units may follow the header.  ``aliases`` maps a
    channel to the header names this recorder gives it, besides ``CHANNELS``.
    """

    name: str
    signature: str = ""
    separators: tuple = (";", "\t", ",")
    decimals: str = ".,"
    units_row: bool = True
    aliases: dict = dataclasses.field(default_factory=dict)


GENERIC = Dialect("generic CSV")

DIALECTS = (GENERIC,)
"""Dialects in the order they are tried; the generic one last."""


def recognise(lines, dialects=None):
    """The recorder that wrote a file, from its first lines.

    Parameters
    ----------
    lines : list of str
        The file's lines.
    dialects : sequence of Dialect, optional
        Dialects to try, in order; by default ``DIALECTS``, the generic one last.

    Returns
    -------
    Dialect
        The first whose signature the file's first ``SIGNATURE_LINES`` lines hold.
    """
    head = "\n".join(lines[:SIGNATURE_LINES])
    return next(dialect for dialect in dialects or DIALECTS if re.search(dialect.signature, head, re.MULTILINE))
