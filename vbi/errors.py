"""The one exception a user sees: bad input, reported in one line."""


class InputError(ValueError):
    """Bad input: the message names the field, the value and what is allowed."""


class SimulationError(RuntimeError):
    """A run that could not finish (e.g. its state became non-finite)."""
