"""Errors raised for bad input; each carries a ``messages.Message`` that names the field and its valid range."""

from .messages import Message


class ModelInputError(ValueError):
    """Bad input from a user: a parameter, a scenario or a file.  ``message`` is a ``messages.Message``, and
    ``str`` of the error is that message (its id and values kept)."""

    def __init__(self, message):
        if not isinstance(message, Message):
            raise TypeError(f"{type(self).__name__} takes a model.messages.Message, not {message!r}")
        super().__init__(message)
        self.message = message

    def __str__(self):
        return self.message


class ParameterError(ModelInputError):
    """A parameter is unknown, not a number, out of range or inconsistent."""


class ScenarioError(ModelInputError):
    """A scenario file or object is malformed."""


class StepError(ModelInputError):
    """The fixed step of the paper's scheme is above its stability limit on the bench (``stability``)."""
