"""The generated kernels (vbi.generated.*): discovered, loaded, and fed parameter arrays.

The runtime keeps no list of models: a model is any module of `vbi.generated` that
defines MODEL (its `<name>_partial` twin, where there is one, reads the tyre's surface
velocity as App. A.5 does). Everything the runtime needs about a model (its DOFs,
parameters with defaults and units, contacts, contact forces, comfort points) is a
constant of its generated module.
"""

from __future__ import annotations

import functools
import importlib
import logging
import pkgutil
import time
from types import ModuleType

import numpy as np

from .params import DEFAULT_MODEL

log = logging.getLogger("vbi")

PARTIAL = "_partial"


@functools.cache
def available_models() -> tuple[str, ...]:
    """Names of the generated models, sorted (without their `_partial` twins)."""
    from . import generated

    names = [m.name for m in pkgutil.iter_modules(generated.__path__)
             if not m.name.startswith("_") and not m.name.endswith(PARTIAL)]
    return tuple(sorted(n for n in names if _is_model(n)))


@functools.cache
def model_module(model: str) -> ModuleType:
    """The generated module of a model (total surface velocity)."""
    return importlib.import_module(f"vbi.generated.{model}")


def _is_model(name) -> bool:
    """Whether `name` is one of available_models()."""
    if not (isinstance(name, str) and name.isidentifier() and not name.startswith("_")
            and not name.endswith(PARTIAL)):
        return False
    try:
        return hasattr(model_module(name), "MODEL")
    except ModuleNotFoundError as e:
        if e.name != f"vbi.generated.{name}":  # the module exists and lacks an import
            raise
        return False


def load(model: str = DEFAULT_MODEL, surface_velocity: str = "total") -> ModuleType:
    """The generated module of a model; `partial` selects the App. A.5 reading (the same
    module when the reading does not change the model's equations)."""
    if not _is_model(model):  # without importing every other model (a sweep's workers)
        raise ValueError(f"model: {model!r} is not one of {', '.join(available_models())}")
    if surface_velocity == "partial":
        try:
            return importlib.import_module(f"vbi.generated.{model}{PARTIAL}")
        except ModuleNotFoundError:
            pass
    return model_module(model)


def call_logged(kernel: ModuleType, name: str, *args):
    """kernel.name(*args); the first call of each kernel function in a process is logged
    with its time and whether Numba compiled it or loaded it from its cache."""
    function = getattr(kernel, name)
    if function in _CALLED:
        return function(*args)
    if function.signatures:
        _CALLED.add(function)
        return function(*args)
    start = time.perf_counter()
    value = function(*args)
    how = "compiled" if function.stats.cache_misses else "loaded from numba's cache"
    log.info("%s.%s %s in %.2f s", kernel.__name__.rsplit(".", 1)[-1], name, how,
             time.perf_counter() - start)
    _CALLED.add(function)
    return value


#: kernel functions already called in this process (`call_logged` logs the first call)
_CALLED: set = set()


def rk4(kernel: ModuleType, time, state0, params, bridge, road, limits, unilateral,
        contact, events, states, accelerations, outputs) -> int:
    """kernel.rk4(...) (logged as call_logged does). Bonded tyres (not unilateral, every
    gamma_k = 1) go straight to kernel.rk4_bonded, the loop rk4 itself runs then, where
    the model has one: the same numbers, and only that loop is compiled (rk4 compiles its
    general loop for flying tyres as well, the larger half of a cold start)."""
    if bonded(kernel, unilateral, contact):
        return call_logged(kernel, "rk4_bonded", time, state0, params, bridge, road, limits,
                           states, accelerations, outputs)
    return call_logged(kernel, "rk4", time, state0, params, bridge, road, limits, unilateral,
                       contact, events, states, accelerations, outputs)


def bonded(kernel: ModuleType, unilateral, contact=None) -> bool:
    """True where the generated rk4 runs its fused loop: tyres that cannot fly (not
    unilateral), every gamma_k = 1 (contact; a run's contacts start so), and a model that
    has the loop (rk4_bonded, and crossing_metrics_bonded with it)."""
    return (not unilateral and (contact is None or contact.min() == 1.0)
            and hasattr(kernel, "rk4_bonded"))


def parameter_array(kernel: ModuleType, values: dict) -> np.ndarray:
    """The kernel's params array from {name: value}, in PARAMETER_NAMES order."""
    missing = [p for p in kernel.PARAMETER_NAMES if p not in values]
    if missing:
        raise ValueError(f"parameters missing for {kernel.MODEL}: {', '.join(missing)}")
    return np.array([float(values[p]) for p in kernel.PARAMETER_NAMES])


def scenario_values(scenario, u0: float) -> dict:
    """Parameter values of a scenario by kernel name (bridge, motion, vehicle model)."""
    b, v = scenario.bridge, scenario.vehicle
    values = {"L": b.L, "EI": b.EI, "rho": b.rho, "c": b.c,
              "u0": u0, "v": v.speed_kmh / 3.6, "a": v.acceleration}
    kernel = model_module(scenario.model)
    values.update({name: getattr(v, name) for name, *_ in kernel.MODEL_PARAMETERS})
    return values
