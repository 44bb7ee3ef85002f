"""Errors raised for bad input; each message names the field and its valid range."""


class ModelInputError(ValueError):
    """Bad input from a user: a parameter, a scenario or a file."""


class ParameterError(ModelInputError):
    """A parameter is unknown, not a number, out of range or inconsistent."""


class ScenarioError(ModelInputError):
    """A scenario file or object is malformed."""
