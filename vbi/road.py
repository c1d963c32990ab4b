"""Road roughness per ISO 8608, by the paper's algorithm (eq. 12, Table 2).

    G_d(n) = G_d(n0) (n / n0)^-w,   n0 = 0.1 cycles/m, w = 2
    r(x)   = sum_i A_i cos(2 pi n_i x + phase_i),   n_i = n_min + (i - 1) dn,
    dn = (n_max - n_min) / N,  phases uniform in [0, 2 pi) from a seeded generator.

Amplitude conventions:
- "paper":    A_i = sqrt(4 G_d(n_i) dn), eq. (12); equal to ISO 8608 Annex's
  sqrt(dn) 2^k 1e-3 n0/n_i at the class's geometric mean; the profile's variance is
  twice the integral of the one-sided PSD.
- "variance": A_i = sqrt(2 G_d(n_i) dn); the variance equals that integral.

The kernels read the road from a table on a uniform grid (`road_table`), which for
evenly spaced harmonics is computed exactly by one inverse FFT per quantity.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

N0 = 0.1  # reference spatial frequency, cycles/m

#: ISO 8608 geometric-mean G_d(n0) of each class, m^3
CLASS_GD = {c: 16e-6 * 4**k for k, c in enumerate("ABCDEFGH")}

#: table points per shortest wavelength: cubic Hermite error ~ (2 pi / 64)^4 / 384 = 2e-7
POINTS_PER_WAVELENGTH = 64


@dataclass(frozen=True)
class Harmonics:
    """r(x) = sum amplitude_i cos(2 pi n_i x + phase_i); n in cycles/m, amplitude in m."""

    n: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    def __len__(self) -> int:
        return len(self.n)

    def profile(self, x) -> np.ndarray:
        """r(x), m, by the direct sum of cosines."""
        return self._sum(np.asarray(x, float), derivative=False)

    def slope(self, x) -> np.ndarray:
        """r'(x), m/m, by the direct sum."""
        return self._sum(np.asarray(x, float), derivative=True)

    def _sum(self, x, derivative, chunk=4096):
        flat, out = x.ravel(), np.zeros(x.size)
        k = 2 * np.pi * self.n
        for start in range(0, flat.size, chunk):
            arg = np.outer(flat[start:start + chunk], k) + self.phase
            if derivative:
                out[start:start + chunk] = -(np.sin(arg) @ (self.amplitude * k))
            else:
                out[start:start + chunk] = np.cos(arg) @ self.amplitude
        return out.reshape(x.shape)

    @property
    def shortest_wavelength(self) -> float:
        """1 / max n, m (inf for an empty road)."""
        return 1.0 / self.n.max() if len(self) else np.inf

    def evenly_spaced(self) -> bool:
        if len(self) < 2:
            return False
        step = np.diff(self.n)
        return bool(np.allclose(step, step[0], rtol=1e-9, atol=0) and step[0] > 0)


def iso8608(G_d0: float, n_min=0.011, n_max=2.83, N=1000, waviness=2.0, seed=1,
            amplitude="paper", n0=N0) -> Harmonics:
    """Harmonics of eq. (12) for G_d(n0) in m^3 (Table 2 of the paper)."""
    if not 0 < n_min < n_max:
        raise InputError(f"road.n_min, road.n_max: [{n_min}, {n_max}] cycles/m is not "
                         "allowed; need 0 < n_min < n_max")
    factor = {"paper": 4.0, "variance": 2.0}[amplitude]
    dn = (n_max - n_min) / N
    n = n_min + dn * np.arange(N)
    G_d = G_d0 * (n / n0) ** (-waviness)
    phase = np.random.default_rng(seed).uniform(0.0, 2 * np.pi, N)
    return Harmonics(n, np.sqrt(factor * G_d * dn), phase)


def smooth() -> Harmonics:
    empty = np.zeros(0)
    return Harmonics(empty, empty, empty)


def from_config(road) -> Harmonics:
    """The road of a `params.Road` section."""
    if road.harmonics_csv:
        return read_harmonics(road.harmonics_csv)
    if road.G_d > 0:
        G_d0 = road.G_d * 1e-6
    elif road.class_ == "smooth":
        return smooth()
    else:
        G_d0 = CLASS_GD[road.class_]
    return iso8608(G_d0, road.n_min, road.n_max, road.N, road.waviness, road.seed,
                   road.amplitude)


HARMONICS_COLUMNS = ("n", "amplitude", "phase")


def read_harmonics(path) -> Harmonics:
    """Harmonics from a CSV with columns n (cycles/m), amplitude (m), phase (rad)."""
    path = Path(path)
    try:
        with path.open(newline="") as fh:
            rows = list(csv.DictReader(fh))
            header = rows[0].keys() if rows else []
    except FileNotFoundError:
        raise InputError(f"road.harmonics_csv: {path} does not exist") from None
    missing = [c for c in HARMONICS_COLUMNS if c not in header]
    if missing:
        raise InputError(f"road.harmonics_csv: {path} lacks column(s) {', '.join(missing)}; "
                         f"needs {', '.join(HARMONICS_COLUMNS)}")
    try:
        data = {c: np.array([float(r[c]) for r in rows]) for c in HARMONICS_COLUMNS}
    except (TypeError, ValueError):
        raise InputError(f"road.harmonics_csv: {path} has a value that is not a number"
                         ) from None
    for c, values in data.items():
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise InputError(f"road.harmonics_csv: {c} on row {bad[0] + 1} is {values[bad[0]]}; "
                             "all values must be finite")
    if (data["n"] < 0).any():
        row = np.flatnonzero(data["n"] < 0)[0]
        raise InputError(f"road.harmonics_csv: n on row {row + 1} is {data['n'][row]} "
                         "cycles/m; frequencies must be >= 0")
    return Harmonics(data["n"], data["amplitude"], data["phase"])


def write_harmonics(harmonics: Harmonics, path) -> None:
    """CSV with columns n (cycles/m), amplitude (m), phase (rad), full precision."""
    with Path(path).open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(HARMONICS_COLUMNS)
        for row in zip(harmonics.n, harmonics.amplitude, harmonics.phase, strict=True):
            w.writerow([repr(float(v)) for v in row])


def road_table(harmonics: Harmonics, x_start: float, x_end: float) -> np.ndarray:
    """Flat table [x0, h, r(x0), r'(x0), r(x0 + h), r'(x0 + h), ...] covering [x_start, x_end].

    Spacing h <= shortest wavelength / POINTS_PER_WAVELENGTH. Evenly spaced harmonics
    are summed exactly on the grid by an inverse FFT (h = 1 / (P dn), P a power of 2);
    others by the direct sum.
    """
    if len(harmonics) == 0 or not np.any(harmonics.amplitude):
        return np.array([x_start, max(x_end - x_start, 1.0), 0.0, 0.0, 0.0, 0.0])
    n, amplitude, phase = harmonics.n, harmonics.amplitude, harmonics.phase
    h_max = harmonics.shortest_wavelength / POINTS_PER_WAVELENGTH
    if harmonics.evenly_spaced():
        dn = n[1] - n[0]
        size = 1 << int(np.ceil(np.log2(max(len(n), 1.0 / (dn * h_max)))))
        h = 1.0 / (size * dn)
        points = int(np.ceil((x_end - x_start) / h)) + 1
        x = x_start + h * np.arange(points)
        # r(x0 + m h) = Re[exp(2 pi j n_1 x) sum_i C_i exp(2 pi j i m / P)]
        C = amplitude * np.exp(1j * (phase + 2 * np.pi * (n - n[0]) * x_start))
        carrier = np.exp(2j * np.pi * n[0] * x)
        index = np.arange(points) % size
        height = (carrier * (size * np.fft.ifft(C, size))[index]).real
        slope = (carrier * (size * np.fft.ifft(2j * np.pi * n * C, size))[index]).real
    else:
        points = int(np.ceil((x_end - x_start) / h_max)) + 1
        h = (x_end - x_start) / max(points - 1, 1)
        x = x_start + h * np.arange(points)
        height, slope = harmonics.profile(x), harmonics.slope(x)
    table = np.empty(2 + 2 * points)
    table[0], table[1] = x_start, h
    table[2::2], table[3::2] = height, slope
    return table
