"""ISO 2631-1 weighting and metrics against the tabulated factors and closed forms for sines."""

import math

import numpy as np
import pytest

from vbi import comfort
from vbi.comfort import (
    COMFORT_BANDS,
    WEIGHTINGS,
    comfort_label,
    comfort_metrics,
    running_rms,
    weight,
    weighted_metrics,
    weighting_response,
)

# Weighting factors at nominal one-third-octave frequencies (ISO 2631-1 Table 3, as quoted
# in /work/shared/notes/iso-notes.md). The standard computes them at the NOMINAL frequencies
# (1, 1.25, ... 12.5, 16, 31.5, 80 Hz), not the exact 10^(n/10) Hz: at exact frequencies the
# filter misses the table by up to 1.4 % (80 Hz), at nominal ones by less than a rounding unit.
FREQUENCIES_HZ = np.array([0.5, 1, 2, 4, 5, 6.3, 8, 10, 12.5, 16, 20, 31.5, 80])
TABLE = {
    "Wk": np.array(
        [0.418, 0.482, 0.531, 0.967, 1.039, 1.054, 1.036, 0.988, 0.902, 0.769, 0.636, 0.405, 0.132]
    ),
    "Wd": np.array(
        [0.853, 1.011, 0.890, 0.512, 0.409, 0.323, 0.253, 0.202, 0.161, 0.125, 0.100, 0.063, 0.021]
    ),
}
# The table gives three decimals: a value is exact to +-0.0005 (half a unit in the last place).
TABLE_ROUNDING = 0.0005

FS_HZ = 1000.0
SETTLE_S = 10.0  # slowest pole: 0.4 Hz high pass, decay 1/(w1/(2 Q1)) = 0.56 s; e^-18 after 10 s


def _sine(amplitude, f_hz, duration_s, fs_hz=FS_HZ):
    t = np.arange(round(duration_s * fs_hz)) / fs_hz
    return amplitude * np.sin(2.0 * np.pi * f_hz * t)


def _steady_weighted(amplitude, f_hz, name, measure_s, fs_hz=FS_HZ):
    """Weighted sine with the start transient (the first SETTLE_S) cut off."""
    y = weight(_sine(amplitude, f_hz, SETTLE_S + measure_s, fs_hz), fs_hz, name)
    return y[round(SETTLE_S * fs_hz) :]


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_analog_weighting_factor_matches_iso_table_to_its_rounding(name):
    # Tolerance: the table's own rounding, +-0.0005 absolute (0.05 % at 1.0, 2.4 % at 0.021).
    # That is far inside ISO 8041's +-1 dB (~12 %) instrument tolerance near the band, and it
    # catches the doubled upward step (0.964 instead of 0.482 at 1 Hz). Measured worst:
    # 0.00047 absolute (Wk, 80 Hz); relative 0.28 % (Wk, 80 Hz), 0.39 % (Wd, 31.5 Hz).
    gain = np.abs(weighting_response(name, FREQUENCIES_HZ))
    np.testing.assert_allclose(gain, TABLE[name], rtol=0, atol=TABLE_ROUNDING + 1e-6)


def test_we_rotational_weighting_at_its_transition_frequency():
    # We: f3 = f4 = 1 Hz, Q4 = 0.63 (Table A.2). At f = f3 = f4 the transition is
    # (1 + j)/(j/Q4), |.| = sqrt(2) Q4; Butterworth high pass at r = f/f1 = 2.5 gives
    # r^2/sqrt(1 + r^4); the 100 Hz low pass, 1/sqrt(1 + 0.01^4) = 1 - 5e-9.
    r = 1.0 / 0.4
    expected = math.sqrt(2.0) * 0.63 * r**2 / math.sqrt(1.0 + r**4)  # 0.8798
    assert abs(weighting_response("We", 1.0)) == pytest.approx(expected, rel=1e-6)
    assert WEIGHTINGS["We"].f5 is None and WEIGHTINGS["We"].f3 == 1.0


def test_upward_step_has_unit_gain_at_high_frequency_and_half_at_dc():
    # Divide Wk by its other stages, written here from the notes' equations, to isolate
    # H_s: -> 1 well above f6, -> (f5/f6)^2 = 0.5005 well below f5 (the notes' trap: the
    # step is not scaled to 1 at 0 Hz).
    wk = WEIGHTINGS["Wk"]
    f = np.array([0.02, 300.0])
    s = 2j * np.pi * f
    w1, w2, w3, w4 = (2 * np.pi * x for x in (wk.f1, wk.f2, wk.f3, wk.f4))
    q = 1 / math.sqrt(2)
    others = (
        s**2
        / (s**2 + w1 * s / q + w1**2)
        * w2**2
        / (s**2 + w2 * s / q + w2**2)
        * (1 + s / w3)
        / (1 + s / (wk.Q4 * w4) + s**2 / w4**2)
    )
    step = np.abs(weighting_response("Wk", f) / others)
    assert step[0] == pytest.approx((2.37 / 3.35) ** 2, rel=1e-3)
    assert step[1] == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_digital_filter_steady_state_gain_matches_iso_table(name):
    # Long sines at fs = 1000 Hz through the causal IIR filter; r.m.s. over 20 s (an integer
    # number of cycles at every nominal frequency) after 10 s of settling. Tolerance per
    # frequency: table rounding 0.0005/W, plus the bilinear transform's frequency compression
    # tan(pi f/fs)/(pi f/fs) - 1 (0.34 % at 31.5 Hz, 2.1 % at 80 Hz; prewarping puts the
    # corners right, but between and above them the digital response is the analog one at a
    # slightly higher frequency, and |W| falls about as 1/f there), plus 0.1 % margin.
    # Measured worst: -1.14 % at 80 Hz (both), -0.29 % below it (Wk, 31.5 Hz).
    table = TABLE[name]
    gain = np.array(
        [
            math.sqrt(2.0) * np.sqrt(np.mean(_steady_weighted(1.0, f, name, 20.0) ** 2))
            for f in FREQUENCIES_HZ
        ]
    )
    x = np.pi * FREQUENCIES_HZ / FS_HZ
    tolerance = TABLE_ROUNDING / table + (np.tan(x) / x - 1.0) + 1e-3
    relative_error = gain / table - 1.0
    assert np.all(np.abs(relative_error) <= tolerance), relative_error


@pytest.mark.parametrize(("f_hz", "w_table"), [(4.0, 0.967), (1.0, 0.482)])
def test_sine_weighted_rms_and_vdv_match_closed_forms(f_hz, w_table):
    # Steady state (start transient cut off, see _steady_weighted) over T = 20 s:
    # a_w = A |W| / sqrt(2); VDV = (int (A |W| sin)^4 dt)^(1/4) = A |W| (3 T / 8)^(1/4).
    # Tolerance: the table's rounding of |W| (0.0005/|W|, 0.1 % at 1 Hz) + 0.02 % for the
    # digital-vs-analog gain at these low frequencies (measured 4e-5).
    amplitude, duration = 2.0, 20.0
    metrics = weighted_metrics(_steady_weighted(amplitude, f_hz, "Wk", duration), FS_HZ)
    rtol = TABLE_ROUNDING / w_table + 2e-4
    assert metrics.duration_s == pytest.approx(duration, rel=1e-12)
    assert metrics.a_w == pytest.approx(amplitude * w_table / math.sqrt(2.0), rel=rtol)
    assert metrics.vdv == pytest.approx(
        amplitude * w_table * (3.0 * duration / 8.0) ** 0.25, rel=rtol
    )
    assert metrics.vdv_ratio == pytest.approx((3.0 / 8.0) ** 0.25 * math.sqrt(2.0), rel=1e-4)


@pytest.mark.parametrize(("f_hz", "w_table"), [(4.0, 0.967), (1.0, 0.482)])
def test_whole_record_metrics_include_only_a_short_start_transient(f_hz, w_table):
    # comfort_metrics on the raw 60 s record, filter started at rest. The start transient
    # decays within ~2 s (time constant 0.56 s) and costs at most the energy of about 0.5 s
    # of signal (measured 0.2 s at 1 Hz, 0.09 s at 4 Hz), so a_w is low by at most
    # 0.5/(2 T) = 0.42 % and VDV by 0.5/(4 T) = 0.21 %; plus the table rounding of |W|.
    amplitude, duration = 1.5, 60.0
    metrics = comfort_metrics(_sine(amplitude, f_hz, duration), FS_HZ, "Wk")
    rounding = TABLE_ROUNDING / w_table + 2e-4
    a_w = amplitude * w_table / math.sqrt(2.0)
    vdv = amplitude * w_table * (3.0 * duration / 8.0) ** 0.25
    assert metrics.duration_s == pytest.approx(duration)
    assert metrics.a_w == pytest.approx(a_w, rel=0.5 / (2 * duration) + rounding)
    assert metrics.vdv == pytest.approx(vdv, rel=0.5 / (4 * duration) + rounding)
    assert metrics.a_w < a_w * (1.0 + rounding)  # the transient only removes energy
    assert metrics.label == comfort_label(metrics.a_w)


def test_crest_factor_of_weighted_sine_is_sqrt2_and_mtvv_equals_a_w():
    # Steady weighted 4 Hz sine: peak/rms = sqrt(2), up to the sampled peak's shortfall
    # 1 - cos(pi f/fs) = 8e-5 at 250 samples per cycle. Every 1 s window holds exactly 4
    # cycles, so the running r.m.s. is flat and MTVV = a_w (residual transient < 1e-7).
    metrics = weighted_metrics(_steady_weighted(1.0, 4.0, "Wk", 10.0), FS_HZ)
    assert math.sqrt(2.0) * (1 - 1e-4) <= metrics.crest_factor <= math.sqrt(2.0) * (1 + 1e-7)
    assert metrics.mtvv == pytest.approx(metrics.a_w, rel=1e-6)
    assert metrics.mtvv_ratio == pytest.approx(1.0, rel=1e-6)


def test_running_rms_of_a_constant_is_the_constant():
    rms = running_rms(np.full(5000, -0.73), FS_HZ, window_s=1.0)
    assert rms.shape == (4001,)  # one value per full 1 s window
    np.testing.assert_allclose(rms, 0.73, rtol=1e-12)


def test_running_rms_equals_brute_force_sliding_window():
    # Cumulative-sum implementation vs ISO 2631-1 eq (2) summed window by window.
    rng = np.random.default_rng(2631)
    x = rng.normal(0.0, 0.8, 3000) + 0.2
    n = 500  # 0.5 s at 1000 Hz
    brute = np.array([np.sqrt(np.mean(x[i : i + n] ** 2)) for i in range(x.size - n + 1)])
    np.testing.assert_allclose(running_rms(x, FS_HZ, window_s=0.5), brute, rtol=1e-10)


def test_mtvv_catches_a_one_second_burst_that_a_w_dilutes():
    # 1 s at 2 m/s^2 r.m.s. (a 5 Hz sine of amplitude 2 sqrt 2) in 20 s of silence: MTVV = 2,
    # a_w = 2 / sqrt(20), so MTVV/a_w = sqrt(20) = 4.47 > 1.5 (eq 4 flags the basic method).
    x = np.zeros(20000)
    x[5000:6000] = 2.0 * math.sqrt(2.0) * np.sin(2 * np.pi * 5.0 * np.arange(1000) / FS_HZ)
    metrics = weighted_metrics(x, FS_HZ)
    assert metrics.mtvv == pytest.approx(2.0, rel=1e-12)
    assert metrics.a_w == pytest.approx(2.0 / math.sqrt(20.0), rel=1e-12)
    assert metrics.mtvv_ratio == pytest.approx(math.sqrt(20.0), rel=1e-12)
    assert metrics.vdv == pytest.approx(2.0 * math.sqrt(2.0) * (3.0 / 8.0) ** 0.25, rel=1e-12)


@pytest.mark.parametrize(
    ("a_w", "label"),
    [
        (0.0, "not uncomfortable"),
        (0.2, "not uncomfortable"),
        (0.3149, "not uncomfortable"),
        (0.315, "a little uncomfortable"),  # lower bound belongs to its band
        (0.4, "a little uncomfortable"),
        (0.4999, "a little uncomfortable"),
        (0.5, "fairly uncomfortable"),  # overlap 0.5-0.63: the higher band wins
        (0.6, "fairly uncomfortable"),
        (0.63, "fairly uncomfortable"),
        (0.7, "fairly uncomfortable"),
        (0.8, "uncomfortable"),  # overlap 0.8-1
        (1.0, "uncomfortable"),
        (1.2, "uncomfortable"),
        (1.25, "very uncomfortable"),  # overlap 1.25-1.6
        (1.6, "very uncomfortable"),
        (1.9999, "very uncomfortable"),
        (2.0, "extremely uncomfortable"),  # overlap 2-2.5
        (2.5, "extremely uncomfortable"),
        (10.0, "extremely uncomfortable"),
    ],
)
def test_comfort_label_inside_bands_and_at_bounds(a_w, label):
    assert comfort_label(a_w) == label


def test_comfort_bands_keep_the_standards_overlapping_bounds():
    bounds = [(lo, hi) for lo, hi, _ in COMFORT_BANDS]
    assert bounds == [
        (0.0, 0.315),
        (0.315, 0.63),
        (0.5, 1.0),
        (0.8, 1.6),
        (1.25, 2.5),
        (2.0, math.inf),
    ]
    # The rule is consistent with the bands: each label is returned at its own lower bound.
    assert [comfort_label(lo) for lo, _, _ in COMFORT_BANDS] == [b[2] for b in COMFORT_BANDS]


def test_unknown_weighting_is_rejected_naming_the_field():
    x = _sine(1.0, 4.0, 2.0)
    with pytest.raises(ValueError, match=r"^weighting: 'Wx' is not one of Wk, Wd, We$"):
        comfort_metrics(x, FS_HZ, weighting="Wx")
    with pytest.raises(ValueError, match=r"^name: 'Wx' is not one of Wk, Wd, We$"):
        weight(x, FS_HZ, name="Wx")
    with pytest.raises(ValueError, match=r"^name: 'wk' is not one of"):
        weighting_response("wk", 4.0)


def test_sampling_rate_below_250_hz_is_rejected_naming_the_field():
    x = _sine(1.0, 4.0, 2.0, fs_hz=200.0)
    with pytest.raises(
        ValueError, match=r"^fs_hz: 200\.0 Hz is not allowed; expected fs_hz >= 250 Hz$"
    ):
        weight(x, 200.0)
    with pytest.raises(ValueError, match=r"^fs_hz: 249\.9 Hz"):
        comfort_metrics(x, 249.9)
    assert weight(_sine(1.0, 4.0, 2.0, fs_hz=250.0), 250.0).shape == (500,)  # 250 Hz is allowed


def test_nan_empty_and_short_signals_are_rejected_naming_the_field():
    x = _sine(1.0, 4.0, 2.0)
    x[3] = np.nan
    with pytest.raises(ValueError, match=r"^acceleration: sample 3 is nan"):
        comfort_metrics(x, FS_HZ)
    with pytest.raises(ValueError, match=r"^acceleration: the signal is empty"):
        weight(np.array([]), FS_HZ)
    with pytest.raises(ValueError, match=r"^acceleration: the signal is empty"):
        comfort_metrics([], FS_HZ)
    with pytest.raises(ValueError, match=r"^acceleration: 500 samples last 0\.5 s"):
        comfort_metrics(np.ones(500), FS_HZ)
    with pytest.raises(ValueError, match=r"^weighted: sample 0 is inf"):
        running_rms(np.array([np.inf, 1.0]), FS_HZ)
    with pytest.raises(ValueError, match=r"^window_s: 1\.0 s spans 1000 samples"):
        running_rms(np.ones(10), FS_HZ)
    with pytest.raises(ValueError, match=r"^window_s: nan s is not allowed"):
        running_rms(np.ones(10), FS_HZ, window_s=float("nan"))
    with pytest.raises(ValueError, match=r"^a_w: -0\.1 m/s\^2"):
        comfort_label(-0.1)


@pytest.mark.parametrize("name", ["Wk", "Wd", "We"])
def test_own_bilinear_and_biquad_cascade_equal_scipy_signal(name):
    """The runtime keeps scipy.signal out (its import costs ~0.5 s per command): its
    bilinear design and section cascade must equal scipy.signal.bilinear and sosfilt."""
    from scipy import signal

    fs = 1000.0
    ref = []
    for b, a in comfort._stages(comfort.WEIGHTINGS[name],
                                lambda f: 2.0 * fs * np.tan(np.pi * f / fs)):
        bz, az = signal.bilinear(b, a, fs=fs)
        bz, az = np.pad(bz, (0, 3 - bz.size)), np.pad(az, (0, 3 - az.size))
        ref.append(np.concatenate([bz, az]) / az[0])
    sos = comfort.digital_weighting(name, fs)
    np.testing.assert_allclose(sos, np.array(ref), rtol=1e-13, atol=1e-15)
    x = np.random.default_rng(3).normal(size=4000)
    np.testing.assert_allclose(comfort.weight(x, fs, name), signal.sosfilt(sos, x),
                               rtol=1e-12, atol=1e-14)
