"""The one exception a user sees: bad input, reported in one line."""

from __future__ import annotations

import importlib.util


class InputError(ValueError):
    """Bad input: the message names the field, the value and what is allowed."""


class SimulationError(RuntimeError):
    """A run that could not finish (e.g. its state became non-finite)."""


def require(what: str, extra: str, *modules: str) -> None:
    """A one-line InputError, before any work, when one of the optional `modules` of the
    package's `extra` (pyproject.toml: io, study) is not installed; `what` is the command,
    option or method that needs them. Found without importing them."""
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    if missing:
        one = len(missing) == 1
        names = missing[0] if one else f"{', '.join(missing[:-1])} and {missing[-1]}"
        raise InputError(f"{what} needs {names}, which {'is' if one else 'are'} "
                         f"not installed; install {'it' if one else 'them'} with "
                         f"pip install 'vbi[{extra}]'")
