"""ISO 2631-1:1997 whole-body vibration evaluation of acceleration time histories.

Frequency weighting (Annex A), weighted r.m.s. a_w (eq 1), running r.m.s. and MTVV
(eq 2-3), fourth-power vibration dose value VDV (eq 5) and the Annex C comfort
reactions for public transport. Accelerations in m/s^2 (rad/s^2 for We), time in s,
frequency in Hz.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

__all__ = [
    "COMFORT_BANDS",
    "MIN_SAMPLING_RATE_HZ",
    "WEIGHTINGS",
    "ComfortMetrics",
    "Weighting",
    "comfort_label",
    "comfort_metrics",
    "digital_weighting",
    "running_rms",
    "weight",
    "weighted_metrics",
    "weighting_response",
]

# Lowest sampling rate for the time-domain filters: the band-limiting low pass sits at
# f2 = 100 Hz, so its prewarped bilinear design needs fs well above 2 f2.
MIN_SAMPLING_RATE_HZ = 250.0

# Q1 = Q2 = 1/sqrt(2): Butterworth band limiting (ISO 2631-1 A.2, eq A.1-A.2).
_Q_BAND = 1.0 / math.sqrt(2.0)


@dataclass(frozen=True)
class Weighting:
    """ISO 2631-1 Table A.2 filter parameters; frequencies in Hz, None where a stage is absent.

    f1, f2: band-limiting high-pass and low-pass corners; f3, f4, Q4: acceleration-velocity
    transition; f5, Q5, f6, Q6: upward step.
    """

    f1: float
    f2: float
    f3: float | None
    f4: float | None
    Q4: float | None
    f5: float | None = None
    Q5: float | None = None
    f6: float | None = None
    Q6: float | None = None


# ISO 2631-1:1997 Table A.2 (Wk and Wd as in /work/shared/notes/iso-notes.md; the notes and
# the standard agree). We is not in the notes: taken from Table A.2 (rotational, seated:
# pitch, roll, yaw); its input is angular acceleration in rad/s^2.
WEIGHTINGS: dict[str, Weighting] = {
    "Wk": Weighting(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91),  # vertical, seated
    "Wd": Weighting(0.4, 100.0, 2.0, 2.0, 0.63),  # horizontal (x, y), seated
    "We": Weighting(0.4, 100.0, 1.0, 1.0, 0.63),  # rotational, seated
}


def _weighting(name: str, field: str) -> Weighting:
    """The Table A.2 parameters of `name`, or ValueError naming the caller's field."""
    try:
        return WEIGHTINGS[name]
    except (KeyError, TypeError):
        allowed = ", ".join(WEIGHTINGS)
        raise ValueError(f"{field}: {name!r} is not one of {allowed}") from None


def _stages(w: Weighting, omega) -> list[tuple[list[float], list[float]]]:
    """Analog second-order stages (b, a) in s, highest power first, of W = H_h H_l H_t H_s.

    `omega(f)` maps a corner frequency in Hz to rad/s (2 pi f, or its prewarped value).
    H_h = s^2 / (s^2 + w1 s/Q1 + w1^2),  H_l = w2^2 / (s^2 + w2 s/Q2 + w2^2),
    H_t = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2),
    H_s = (s^2 + w5 s/Q5 + w5^2) / (s^2 + w6 s/Q6 + w6^2).
    """
    w1, w2 = omega(w.f1), omega(w.f2)
    stages = [
        ([1.0, 0.0, 0.0], [1.0, w1 / _Q_BAND, w1**2]),
        ([0.0, 0.0, w2**2], [1.0, w2 / _Q_BAND, w2**2]),
    ]
    if w.f4 is not None:
        w4 = omega(w.f4)
        slope = 0.0 if w.f3 is None else 1.0 / omega(w.f3)  # f3 = None: f3 -> infinity
        stages.append(([0.0, slope, 1.0], [1.0 / w4**2, 1.0 / (w.Q4 * w4), 1.0]))
    if w.f5 is not None:
        # Upward step: unit gain at high frequency, (f5/f6)^2 ~ 0.5 at 0 Hz (Wk). Not
        # rescaled by (w6/w5)^2: that doubles every weight (the notes' trap).
        w5, w6 = omega(w.f5), omega(w.f6)
        stages.append(([1.0, w5 / w.Q5, w5**2], [1.0, w6 / w.Q6, w6**2]))
    return stages


def weighting_response(name: str, f_hz) -> np.ndarray:
    """Complex analog weighting W(j 2 pi f) = H_h H_l H_t H_s (ISO 2631-1 A.2); |W| is the factor.

    f_hz: frequencies in Hz (scalar or array). Returns a complex array of f_hz's shape.
    """
    w = _weighting(name, "name")
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    response = np.ones_like(s)
    for b, a in _stages(w, lambda f: 2.0 * np.pi * f):
        response = response * np.polyval(b, s) / np.polyval(a, s)
    return response


def _positive(value, field: str, unit: str, minimum: float = 0.0) -> float:
    """float(value), or ValueError naming the field unless it is finite and > 0 (>= minimum)."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and number > 0.0 and number >= minimum):
        shown = repr(number) if math.isfinite(number) else repr(value)
        need = f">= {minimum:g} {unit}" if minimum > 0.0 else f"finite and > 0 {unit}"
        raise ValueError(f"{field}: {shown} {unit} is not allowed; expected {field} {need}")
    return number


def _check_sampling_rate(fs_hz: float) -> float:
    """fs_hz as float; the weighting filters need at least MIN_SAMPLING_RATE_HZ."""
    return _positive(fs_hz, "fs_hz", "Hz", MIN_SAMPLING_RATE_HZ)


def digital_weighting(name: str, fs_hz: float) -> np.ndarray:
    """Second-order sections (scipy.signal sos) of the digital weighting at fs_hz (Hz).

    Each analog stage is mapped by the bilinear transform s = 2 fs (z - 1)/(z + 1), its
    corner frequencies prewarped to 2 fs tan(pi f / fs) so they land where Table A.2 puts them.
    """
    w = _weighting(name, "name")
    fs = _check_sampling_rate(fs_hz)
    sections = []
    for b, a in _stages(w, lambda f: 2.0 * fs * math.tan(math.pi * f / fs)):
        bz, az = _bilinear_biquad(b, 2.0 * fs), _bilinear_biquad(a, 2.0 * fs)
        sections.append(np.concatenate([bz, az]) / az[0])
    return np.array(sections)


def _bilinear_biquad(poly, K: float) -> np.ndarray:
    """z-domain coefficients (of 1, z^-1, z^-2) of an analog polynomial of degree <= 2
    (highest power first) under s = K (z - 1)/(z + 1), multiplied through by (z + 1)^2."""
    p2, p1, p0 = np.pad(np.asarray(poly, float), (3 - len(poly), 0))
    return np.array([p2 * K * K + p1 * K + p0, 2.0 * (p0 - p2 * K * K),
                     p2 * K * K - p1 * K + p0])


@numba.njit(cache=True)
def _sosfilt(sos, x):
    """Cascade of second-order sections, transposed direct form II from rest
    (what scipy.signal.sosfilt computes; here to keep scipy.signal out of the runtime)."""
    y = x.copy()
    for k in range(sos.shape[0]):
        b0, b1, b2 = sos[k, 0], sos[k, 1], sos[k, 2]
        a1, a2 = sos[k, 4], sos[k, 5]
        z1 = 0.0
        z2 = 0.0
        for n in range(y.shape[0]):
            xn = y[n]
            yn = b0 * xn + z1
            z1 = b1 * xn - a1 * yn + z2
            z2 = b2 * xn - a2 * yn
            y[n] = yn
    return y


def _check_signal(acceleration, field: str = "acceleration") -> np.ndarray:
    x = np.asarray(acceleration, dtype=float)
    if x.ndim != 1:
        raise ValueError(f"{field}: expected a 1-D array, got shape {x.shape}")
    if x.size == 0:
        raise ValueError(f"{field}: the signal is empty; expected at least one sample")
    if not np.all(np.isfinite(x)):
        bad = int(np.flatnonzero(~np.isfinite(x))[0])
        raise ValueError(f"{field}: sample {bad} is {float(x[bad])!r}; all samples must be finite")
    return x


def weight(acceleration, fs_hz: float, name: str = "Wk") -> np.ndarray:
    """Frequency-weighted time history a_w(t) (m/s^2; rad/s^2 for We) of `acceleration`.

    Causal digital IIR filter started at rest, as a meter would (see digital_weighting).
    acceleration: 1-D samples in m/s^2 (rad/s^2 for We) at fs_hz >= 250 Hz.
    """
    sos = digital_weighting(name, fs_hz)
    return _sosfilt(sos, _check_signal(acceleration))


def running_rms(weighted, fs_hz: float, window_s: float = 1.0) -> np.ndarray:
    """Linear-integration running r.m.s., ISO 2631-1 eq (2), in the signal's unit.

    a_w(t0) = [ (1/tau) int_{t0 - tau}^{t0} a_w(t)^2 dt ]^(1/2), tau = window_s (s), rounded
    to N = round(tau fs) samples. One value per full window, at its last sample: length
    len(weighted) - N + 1. Cumulative sum of squares, O(n).
    """
    x = _check_signal(weighted, "weighted")
    fs = _positive(fs_hz, "fs_hz", "Hz")
    tau = _positive(window_s, "window_s", "s")
    n = round(tau * fs)
    if not 1 <= n <= x.size:
        raise ValueError(
            f"window_s: {tau!r} s spans {n} samples; expected 1 to {x.size} "
            f"(the signal lasts {x.size / fs:g} s)"
        )
    energy = np.concatenate([[0.0], np.cumsum(x * x)])
    mean_square = (energy[n:] - energy[:-n]) / n
    return np.sqrt(np.maximum(mean_square, 0.0))  # clip round-off below zero


@dataclass(frozen=True)
class ComfortMetrics:
    """ISO 2631-1 clause 6 evaluation of one weighted acceleration (m/s^2; rad/s^2 for We).

    a_w: weighted r.m.s. (eq 1); crest_factor: max |a_w(t)| / a_w; mtvv: max 1 s running
    r.m.s. (eq 3); vdv: (int a_w^4 dt)^(1/4) in m/s^1.75 (eq 5); mtvv_ratio: MTVV / a_w
    (> 1.5 flags the basic method, eq 4); vdv_ratio: VDV / (a_w T^(1/4)) (> 1.75, eq 6);
    label: Annex C comfort reaction; duration_s: T in s. Ratios are nan when a_w = 0.
    """

    a_w: float
    crest_factor: float
    mtvv: float
    vdv: float
    mtvv_ratio: float
    vdv_ratio: float
    label: str
    duration_s: float


def weighted_metrics(weighted, fs_hz: float) -> ComfortMetrics:
    """ComfortMetrics of an already weighted history a_w(t) sampled at fs_hz (Hz).

    a_w = sqrt(mean a_w(t)^2), VDV = (sum a_w^4 / fs)^(1/4), T = len / fs >= 1 s (MTVV window).
    """
    return _evaluate(_check_signal(weighted, "weighted"), fs_hz, "weighted")


def _evaluate(x: np.ndarray, fs_hz: float, field: str) -> ComfortMetrics:
    fs = _positive(fs_hz, "fs_hz", "Hz")
    duration = x.size / fs
    if x.size < round(fs):
        raise ValueError(f"{field}: {x.size} samples last {duration:g} s; MTVV needs at least 1 s")
    a_w = float(np.sqrt(np.mean(x * x)))
    mtvv = float(np.max(running_rms(x, fs, 1.0)))
    vdv = float(np.sum(x**4) / fs) ** 0.25
    if a_w > 0.0:
        crest = float(np.max(np.abs(x))) / a_w
        mtvv_ratio = mtvv / a_w
        vdv_ratio = vdv / (a_w * duration**0.25)
    else:
        crest = mtvv_ratio = vdv_ratio = math.nan
    return ComfortMetrics(
        a_w=a_w,
        crest_factor=crest,
        mtvv=mtvv,
        vdv=vdv,
        mtvv_ratio=mtvv_ratio,
        vdv_ratio=vdv_ratio,
        label=comfort_label(a_w),
        duration_s=duration,
    )


def comfort_metrics(acceleration, fs_hz: float, weighting: str = "Wk") -> ComfortMetrics:
    """ISO 2631-1 metrics of an unweighted acceleration (m/s^2) sampled at fs_hz (Hz).

    Weights it with `weighting` (weight(), filter started at rest, start transient
    included) and evaluates the whole record (weighted_metrics).
    """
    _weighting(weighting, "weighting")
    return _evaluate(weight(acceleration, fs_hz, weighting), fs_hz, "acceleration")


# ISO 2631-1 Annex C, comfort reactions in public transport: (lower, upper, label) in m/s^2.
# The standard's bands overlap; these are its bounds, for shading plots.
COMFORT_BANDS: tuple[tuple[float, float, str], ...] = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
)


def comfort_label(a_w: float) -> str:
    """Annex C comfort reaction for a weighted r.m.s. a_w (m/s^2).

    Overlap rule: the label of the band with the largest lower bound not above a_w, lower
    bounds 0, 0.315, 0.5, 0.8, 1.25, 2.0 (so 0.5 -> "fairly uncomfortable", 2.0 -> "extremely
    uncomfortable"); i.e. a band wins from its own lower bound on.
    """
    try:
        value = float(a_w)
    except (TypeError, ValueError):
        value = math.nan
    if not value >= 0.0:  # also rejects nan
        shown = repr(value) if not math.isnan(value) else repr(a_w)
        raise ValueError(f"a_w: {shown} m/s^2 is not allowed; expected a number >= 0")
    label = COMFORT_BANDS[0][2]
    for lower, _upper, band_label in COMFORT_BANDS:
        if value >= lower:
            label = band_label
    return label
