"""Mode shapes from a file (exported from OpenSees, SAP2000, ANSYS, ...): tidy CSV.

One row per mode and point, a header line, lines starting with # ignored:

    mode,frequency [Hz],x [m],phi [1/sqrt(kg)]
    1,0.9466,0.0,0.0
    1,0.9466,2.5,0.000551
    ...

- mode: 1, 2, ..., N; frequency: the undamped natural frequency f_j (Hz, omega = 2 pi f),
  the same on every row of a mode, ascending with the mode number;
- x: positions along the bridge (m), the same for every mode, strictly increasing, from
  0 to the bridge's length L;
- phi: the mode shape, MASS-NORMALISED in SI units: int_0^L mu(x) phi^2 dx = 1 with mu
  (kg/m) from the [bridge] section (rho and sections). A shape whose integral differs
  from 1 by more than 1e-3 is refused (export with mass normalisation, in kg and m);
- optional `slope [1/(m sqrt(kg))]`: phi'. Without it (a file usually gives no slopes)
  the slopes are those of the not-a-knot cubic spline through each shape's samples, so
  the shape between samples is that spline.

Units in brackets may be omitted; if given they must be the ones above.
The damping comes from the [bridge] section (c, zeta or alpha/beta), not from the file.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..files import atomic_write, read_text
from .modal import ModalBridge, Sections, _frozen

COLUMNS = {"mode": "", "frequency": "Hz", "x": "m", "phi": "1/sqrt(kg)"}
SLOPE = ("slope", "1/(m sqrt(kg))")
#: largest |int mu phi^2 dx - 1| accepted
NORMALISATION_TOLERANCE = 1e-3

_FIELD = "bridge.modes_file"


def read_modes(path, sections: Sections, supports=(), n: int | None = None) -> ModalBridge:
    """The first n modes (all if None) of a modes file as a table ModalBridge on
    0 <= x <= sections.edges[-1]; InputError naming what is wrong."""
    path = Path(path)
    length = float(sections.edges[-1])
    header, rows = _read(path)
    columns = _columns(path, header)
    data = {}
    for name, index in columns.items():
        values = np.empty(len(rows))
        for r, (line, row) in enumerate(rows):
            text = row[index].strip() if index < len(row) else ""
            try:
                values[r] = float(text)
            except ValueError:
                raise InputError(f"{_FIELD}: {path} line {line}: {name} = {text!r} is not a "
                                 "number") from None
            if not np.isfinite(values[r]):
                raise InputError(f"{_FIELD}: {path} line {line}: {name} = {text} is not "
                                 "finite")
        data[name] = values
    lines = np.array([line for line, _ in rows])
    mode = data["mode"]
    numbers = np.unique(mode)
    if not np.array_equal(numbers, np.arange(1, numbers.size + 1)):
        raise InputError(f"{_FIELD}: {path}: modes must be numbered 1, 2, ..., N; found "
                         f"{', '.join(f'{m:g}' for m in numbers[:6])}")
    if n is not None and numbers.size < n:
        raise InputError(f"bridge.modes: {n} modes asked for but {path} has {numbers.size}")
    n = numbers.size if n is None else n
    x = None
    frequency, shapes, slopes = np.empty(n), [], []
    for j in range(1, n + 1):
        rows_j = mode == j
        xj, line_j = data["x"][rows_j], lines[rows_j]
        bad = np.flatnonzero(np.diff(xj) <= 0)
        if bad.size:
            i = bad[0] + 1
            what = "repeats" if xj[i] == xj[i - 1] else "is below the previous"
            raise InputError(f"{_FIELD}: {path} line {line_j[i]}: x = {xj[i]:g} m {what} "
                             f"x of mode {j}; x must be strictly increasing")
        if x is None:
            if xj.size < 4:
                raise InputError(f"{_FIELD}: {path}: {xj.size} points per mode; at least 4 "
                                 "are needed")
            tol = 1e-6 * length
            if abs(xj[0]) > tol or abs(xj[-1] - length) > tol:
                raise InputError(f"{_FIELD}: {path}: x runs from {xj[0]:g} to {xj[-1]:g} m; "
                                 f"it must cover the bridge, 0 to L = {length:g} m")
            x = xj
        elif not np.array_equal(xj, x):
            raise InputError(f"{_FIELD}: {path}: mode {j} is sampled at other x than mode 1; "
                             "all modes must share one list of x")
        f = data["frequency"][rows_j]
        if not np.all(f == f[0]) or not f[0] > 0:
            raise InputError(f"{_FIELD}: {path} line {line_j[0]}: mode {j}'s frequency must "
                             "be one value > 0 on all its rows")
        frequency[j - 1] = f[0]
        shapes.append(data["phi"][rows_j])
        if "slope" in data:
            slopes.append(data["slope"][rows_j])
        else:
            from scipy.interpolate import CubicSpline  # only when a file lacks slopes

            slopes.append(CubicSpline(x, shapes[-1])(x, 1))
    if np.any(np.diff(frequency) < 0):
        j = int(np.flatnonzero(np.diff(frequency) < 0)[0]) + 2
        raise InputError(f"{_FIELD}: {path}: mode {j}'s frequency {frequency[j - 1]:g} Hz is "
                         f"below mode {j - 1}'s ({frequency[j - 2]:g} Hz); number the modes "
                         "by ascending frequency")
    nodes = x.copy()
    nodes[0], nodes[-1] = 0.0, length
    bridge = ModalBridge(
        length=length, omega=_frozen(2 * np.pi * frequency), damping=_frozen(np.zeros(n)),
        nodes=_frozen(nodes), shapes=_frozen(np.column_stack(shapes)),
        slopes=_frozen(np.column_stack(slopes)), sections=sections, kind="table",
        description=f"{n} modes from {path.name}, {nodes.size} points", supports=tuple(supports))
    _check_normalisation(bridge, path)
    return bridge


def write_modes(bridge: ModalBridge, path, slopes: bool = False) -> Path:
    """Write the bridge's modes at its nodes in the format above (full precision,
    atomically); with slopes=True also the slope column."""
    header = [f"{name} [{unit}]" if unit else name for name, unit in COLUMNS.items()]
    if slopes:
        header.append(f"{SLOPE[0]} [{SLOPE[1]}]")

    def write(fh):
        w = csv.writer(fh)
        w.writerow(header)
        for j in range(bridge.n_modes):
            f = repr(float(bridge.frequencies_hz[j]))
            for i, x in enumerate(bridge.nodes):
                row = [j + 1, f, repr(float(x)), repr(float(bridge.shapes[i, j]))]
                if slopes:
                    row.append(repr(float(bridge.slopes[i, j])))
                w.writerow(row)
    return atomic_write(path, write, _FIELD, text=True)


def _read(path: Path):
    text = read_text(path, _FIELD)
    try:
        lines = [(k + 1, row) for k, row in enumerate(csv.reader(text.splitlines()))
                 if row and not row[0].lstrip().startswith("#")]
    except csv.Error:
        raise InputError(f"{_FIELD}: {path} is not a CSV text file") from None
    if len(lines) < 2:
        raise InputError(f"{_FIELD}: {path} has no data rows")
    return lines[0][1], lines[1:]


def _columns(path, header) -> dict[str, int]:
    """Column index of each quantity, from headers `name` or `name [unit]`."""
    expected = dict(COLUMNS, **{SLOPE[0]: SLOPE[1]})
    found = {}
    for index, text in enumerate(header):
        name, _, unit = text.strip().partition("[")
        name, unit = name.strip().lower(), unit.rstrip("] ").strip()
        if name not in expected:
            continue
        if unit and unit.replace(" ", "") != expected[name].replace(" ", ""):
            raise InputError(f"{_FIELD}: {path}: column {text.strip()!r} must be in "
                             f"[{expected[name]}]")
        found[name] = index
    missing = [name for name in COLUMNS if name not in found]
    if missing:
        need = ", ".join(f"{k} [{u}]" if u else k for k, u in COLUMNS.items())
        raise InputError(f"{_FIELD}: {path} has no column {', '.join(missing)}; it needs "
                         f"{need} (and optionally {SLOPE[0]} [{SLOPE[1]}])")
    return found


def _check_normalisation(bridge: ModalBridge, path) -> None:
    """int mu phi_j^2 dx = 1 to NORMALISATION_TOLERANCE (mu from the [bridge] section)."""
    norm = bridge.square_integrals()
    error = np.abs(norm - 1)
    if error.max() > NORMALISATION_TOLERANCE:
        j = int(np.argmax(error))
        raise InputError(
            f"{_FIELD}: {path}: mode {j + 1} is not mass-normalised: int mu phi^2 dx = "
            f"{norm[j]:.6g}, off by {norm[j] - 1:+.3g} (at most {NORMALISATION_TOLERANCE:g}; "
            "mu from bridge.rho and bridge.sections, shapes in 1/sqrt(kg))")
