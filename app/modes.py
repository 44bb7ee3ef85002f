"""The dashboard's modes: the model's built-in scenarios, and the manual bench with no script."""

from model.scenario import BUILTIN_NAMES

MANUAL = "manual"
MODES = (*BUILTIN_NAMES, MANUAL)
"""Every mode's identifier, in the picker's order."""
