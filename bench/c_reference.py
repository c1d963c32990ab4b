"""The hand-written C references of the library's kernels (bench/c/<model>_rk4.c), via ctypes.

    lib = build("quarter_car")          # None when the system has no C compiler
    run = c_inputs(crossing)            # the one adapter: a vbi Crossing -> the C's inputs
    failed = rk4(lib, run, states, accelerations, outputs)

Each model file writes its vehicle's equations by hand and includes the shared RK4 of the
bridge and the road, c/rk4_core.h (its comment says what the C integrates and how it is
made fast). Built at bench time with the system's C compiler (`$CC`, else `cc`) and CFLAGS
into a temporary folder. Their results agree with `vbi.generated.<model>.rk4` to
round-off (tests: tests/test_c_reference.py).
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "c"
#: the library models with a hand-written C reference (a file c/<model>_rk4.c each)
MODELS = tuple(sorted(p.name.removesuffix("_rk4.c") for p in FOLDER.glob("*_rk4.c")))
#: library models without one, and why
WITHOUT_C = {
    "moving_mass": "its inertia couples to the modes, a mass matrix that changes with the "
                   "contact's position; rk4_core.h integrates contact forces given by the "
                   "state",
}
#: no contraction: gcc fuses multiply-adds by default (-ffp-contract=fast), which the kernels
#: do not (FASTMATH in the generated modules: fused results would depend on the compile
#: context); the reference does the same IEEE operations, so the two agree to round-off
CFLAGS = ("-O3", "-march=native", "-ffp-contract=off", "-shared", "-fPIC")


def compiler() -> str | None:
    """Path of the system's C compiler ($CC or cc), None if there is none."""
    return shutil.which(os.environ.get("CC", "cc"))


def compiler_version() -> str:
    cc = compiler()
    if cc is None:
        return "none"
    done = subprocess.run([cc, "--version"], capture_output=True, text=True)
    return done.stdout.splitlines()[0] if done.returncode == 0 and done.stdout else cc


def build(model="half_car", defines=(), folder=None) -> ctypes.CDLL | None:
    """Compile a model's reference (`cc CFLAGS -D... -o .so <model>_rk4.c -lm`); None
    without a compiler. `defines` are extra -D switches of the core (variants for
    profiling)."""
    cc = compiler()
    if cc is None:
        return None
    if model not in MODELS:
        raise ValueError(f"no hand-written C reference for {model!r}; there is one for "
                         f"{', '.join(MODELS)}")
    folder = Path(folder or tempfile.mkdtemp(prefix="vbi-bench-c-"))
    suffix = "".join(f"-{d.lower()}" for d in defines)
    library = folder / f"{model}_rk4{suffix}.so"
    command = [cc, *CFLAGS, *(f"-D{d}" for d in defines), "-o", str(library),
               str(FOLDER / f"{model}_rk4.c"), "-lm"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode:
        raise RuntimeError(f"{' '.join(command)} failed:\n{done.stderr}")
    lib = ctypes.CDLL(str(library))
    double_p = ctypes.POINTER(ctypes.c_double)
    lib.vbi_rk4.restype = ctypes.c_long
    lib.vbi_rk4.argtypes = [ctypes.POINTER(parameter_struct(lib)), ctypes.c_int, double_p,
                            double_p, double_p, ctypes.c_long, double_p, ctypes.c_long,
                            double_p, double_p, double_p, double_p]
    return lib


def fields(lib: ctypes.CDLL) -> tuple[str, ...]:
    """The C's parameter struct, field by field (its exported string `vbi_fields`)."""
    text = ctypes.string_at(ctypes.addressof(ctypes.c_char.in_dll(lib, "vbi_fields")))
    return tuple(text.decode().split())


@cache
def _struct(names: tuple[str, ...]):
    return type("Params", (ctypes.Structure,),
                {"_fields_": [(name, ctypes.c_double) for name in names]})


def parameter_struct(lib: ctypes.CDLL):
    """The ctypes Structure of the C's parameters (doubles, SI units, named as the kernel's)."""
    return _struct(fields(lib))


@dataclass
class Inputs:
    """What the C integrates: its parameter struct, per-mode constants, road, grid, X(0)."""

    params: ctypes.Structure
    n_modes: int
    n_contacts: int
    omega2: np.ndarray  # (1/s)^2 per mode
    damping: np.ndarray  # 1/s per mode
    road: np.ndarray  # vbi's road table
    time: np.ndarray  # s, the step grid
    state0: np.ndarray


def c_inputs(lib: ctypes.CDLL, crossing, state0=None) -> Inputs:
    """The C's inputs for a vbi Crossing on the analytic span: the vehicle's and the motion's
    parameters by name, and the bridge's modal data (mass-normalised shapes
    amplitude sin(j pi x / L) with amplitude = sqrt(2 / (rho L)), modal mass 1, omega_j^2
    and c_j from crossing.bridge). The only place that knows the kernel's inputs."""
    if crossing.bridge.kind != "sine":
        raise ValueError("the C reference integrates the analytic simply supported span")
    values = dict(zip(crossing.kernel.PARAMETER_NAMES, crossing.params, strict=True))
    bridge = crossing.bridge
    values.update(L=bridge.length, amplitude=bridge.amplitude, modal_mass=1.0)
    names = fields(lib)
    if set(names) != set(values):
        raise ValueError(f"the C's parameters {sorted(names)} are not the kernel's "
                         f"{sorted(values)}: a C reference of another model?")
    return Inputs(
        params=parameter_struct(lib)(**{name: float(values[name]) for name in names}),
        n_modes=bridge.n_modes,
        n_contacts=crossing.kernel.N_CONTACTS,
        omega2=np.ascontiguousarray(bridge.omega**2, dtype=float),
        damping=np.ascontiguousarray(bridge.damping, dtype=float),
        road=np.ascontiguousarray(crossing.road, dtype=float),
        time=np.ascontiguousarray(crossing.time, dtype=float),
        state0=np.ascontiguousarray(crossing.initial_state() if state0 is None else state0,
                                    dtype=float))


def _pointer(array: np.ndarray):
    if array.dtype != np.float64 or not array.flags.c_contiguous:
        raise ValueError("the C reference takes C-contiguous float64 arrays")
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def histories(inputs: Inputs):
    """Empty (states, accelerations, outputs) for a run: the states and accelerations shaped
    as kernel.rk4's, the outputs the K contact forces and then y(L/2)."""
    steps, n = inputs.time.size, inputs.state0.size
    return (np.zeros((steps, n)), np.zeros((steps, n // 2)),
            np.zeros((steps, inputs.n_contacts + 1)))


def rk4(lib: ctypes.CDLL, inputs: Inputs, states, accelerations, outputs) -> int:
    """One run of the C's RK4 into the histories; -1 or the first non-finite step."""
    steps, n = inputs.time.size, inputs.state0.size
    if states.shape != (steps, n) or accelerations.shape != (steps, n // 2) \
            or outputs.shape != (steps, inputs.n_contacts + 1):
        raise ValueError("histories of the wrong shape for this run")
    return lib.vbi_rk4(*_arguments(inputs, states, accelerations, outputs))


def rk4_call(lib: ctypes.CDLL, inputs: Inputs):
    """A no-argument call of the C's RK4, histories allocated beforehand (for timing)."""
    args = _arguments(inputs, *histories(inputs))
    function = lib.vbi_rk4
    return lambda: function(*args)


def _arguments(inputs: Inputs, states, accelerations, outputs):
    return (ctypes.byref(inputs.params), inputs.n_modes, _pointer(inputs.omega2),
            _pointer(inputs.damping), _pointer(inputs.road), inputs.road.size,
            _pointer(inputs.time), inputs.time.size, _pointer(inputs.state0),
            _pointer(states), _pointer(accelerations), _pointer(outputs))


def kernel_histories(crossing, inputs: Inputs):
    """The generated kernel's run of the same inputs, as the C's histories (states,
    accelerations, outputs: the contact forces, then y(L/2) from the modal states), and
    its return code."""
    states, accelerations, outputs = histories(inputs)
    kernel = crossing.kernel
    forces = np.zeros((inputs.time.size, len(kernel.OUTPUT_NAMES)))
    failed = kernel.rk4(inputs.time, inputs.state0, crossing.params, crossing.bridge_array,
                        crossing.road, crossing.state_limits(), False,
                        np.ones(kernel.N_CONTACTS), np.full((1, 4), np.nan), states,
                        accelerations, forces)
    outputs[:, :-1] = forces
    modes = slice(kernel.N_VEHICLE, states.shape[1] // 2)
    outputs[:, -1] = crossing.bridge.deflection([crossing.bridge.length / 2],
                                                states[:, modes])[:, 0]
    return (states, accelerations, outputs), failed
