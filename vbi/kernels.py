"""Access to the generated kernels (vbi.generated.*) and their parameter arrays."""

from __future__ import annotations

import importlib
import logging
import time
from types import ModuleType

import numpy as np

from .params import Scenario

MODELS = ("half_car", "moving_force")

log = logging.getLogger("vbi")


def call_logged(kernel: ModuleType, name: str, *args):
    """kernel.name(*args); the first call of each kernel function in a process is logged
    with its time and whether Numba compiled it or loaded it from its cache."""
    function = getattr(kernel, name)
    if function.signatures:
        return function(*args)
    start = time.perf_counter()
    value = function(*args)
    how = "compiled" if function.stats.cache_misses else "loaded from numba's cache"
    log.info("%s.%s %s in %.2f s", kernel.MODEL, name, how, time.perf_counter() - start)
    return value


def load(model: str = "half_car", surface_velocity: str = "total") -> ModuleType:
    """The generated module of a model; `partial` selects the App. A.5 reading."""
    if model not in MODELS:
        raise ValueError(f"model: {model!r} is not one of {', '.join(MODELS)}")
    suffix = "_partial" if surface_velocity == "partial" and model == "half_car" else ""
    return importlib.import_module(f"vbi.generated.{model}{suffix}")


def parameter_array(kernel: ModuleType, values: dict) -> np.ndarray:
    """The kernel's params array from {name: value}, in PARAMETER_NAMES order."""
    missing = [p for p in kernel.PARAMETER_NAMES if p not in values]
    if missing:
        raise ValueError(f"parameters missing for {kernel.MODEL}: {', '.join(missing)}")
    return np.array([float(values[p]) for p in kernel.PARAMETER_NAMES])


def scenario_values(scenario: Scenario, u0: float) -> dict:
    """Parameter values of a scenario by kernel name (bridge, motion, vehicle)."""
    b, v = scenario.bridge, scenario.vehicle
    values = {"L": b.L, "EI": b.EI, "rho": b.rho, "c": b.c,
              "u0": u0, "v": v.speed_kmh / 3.6, "a": v.acceleration}
    values.update({k: getattr(v, k) for k in
                   ("m_a J m_s1 m_s2 m_t1 m_t2 b1 b2 d1 d2 k1 k2 k_t1 k_t2 k_s1 k_s2 "
                    "c1 c2 c_t1 c_t2 c_s1 c_s2 g").split()})
    return values


def system_matrix(kernel: ModuleType, t: float, params, road, n_modes: int,
                  columns: int | None = None):
    """(A, f) of dX/dt = A(t) X + f(t) at time t, Lambda_k from the contacts' positions at
    t; only the first `columns` of A if given.

    Column by column (exact: the right-hand side is affine in the state), each read off a
    zero-length step of the kernel's own rk4 (its first stage is dX/dt at (t, X)), so no
    other kernel function has to be compiled for it.
    """
    nq = kernel.N_VEHICLE + n_modes
    size = 2 * nq
    time = np.array([t, t])
    states, accelerations = np.empty((2, size)), np.empty((2, nq))
    outputs = np.empty((2, len(kernel.OUTPUT_NAMES)))

    def derivative(state):
        call_logged(kernel, "rk4", time, state, params, road, states, accelerations, outputs)
        return np.concatenate([state[nq:], accelerations[0]])

    unit = np.zeros(size)
    f = derivative(unit)
    A = np.zeros((size, size))
    for j in range(size if columns is None else columns):
        unit[j] = 1.0
        with np.errstate(invalid="ignore"):  # a non-finite road is reported by the run
            A[:, j] = derivative(unit) - f
        unit[j] = 0.0
    return A, f
