"""ISO 8608 roughness (vbi.road) against closed forms, a second method and the notes' values.

Independent truths used here: the class table and check values of
/work/shared/notes/iso-notes.md (typed below, not read from vbi), the trigamma closed form
of the generator's Riemann sum, the direct sum of cosines (for the FFT paths), cubic
Hermite error bounds (Birkhoff & Priver 1967: |f - H| <= h^4 max|f''''| / 384,
|f' - H'| <= sqrt(3)/216 h^3 max|f''''|), complete cubic spline bounds (Hall & Meyer 1976:
5/384 h^4, 1/24 h^3), scipy's CubicSpline and welch, and the moving average's transfer
function sin(pi n l)/(pi n l).
"""

import math

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.signal import welch
from scipy.special import polygamma

from vbi import road
from vbi.crossing import Crossing
from vbi.errors import InputError
from vbi.generated.half_car import road_at
from vbi.params import Scenario

# iso-notes.md: G_d(n0) in 1e-6 m^3, lower limit / geometric mean / upper limit
NOTES_CLASSES = {
    "A": (None, 16, 32), "B": (32, 64, 128), "C": (128, 256, 512), "D": (512, 1024, 2048),
    "E": (2048, 4096, 8192), "F": (8192, 16384, 32768), "G": (32768, 65536, 131072),
    "H": (131072, 262144, None),
}
# iso-notes.md: sigma over 0.01-4 cycles/m, geometric means, consistent form, in mm
NOTES_SIGMA_MM = {"A": 3.99, "B": 7.99, "C": 15.98, "D": 31.96}
N0 = 0.1


def rms_of(h):
    """Ensemble r.m.s. of height and slope of a random-phase sum: sqrt(sum A^2 / 2)."""
    k = 2 * np.pi * h.n
    return math.sqrt(np.sum(h.amplitude**2) / 2), math.sqrt(np.sum((k * h.amplitude) ** 2) / 2)


def kernel_road(table, x):
    out = np.array([road_at(table, float(v)) for v in x])
    return out[:, 0], out[:, 1]


def nodes_of(table):
    return table[0] + table[1] * np.arange((len(table) - 2) // 2)


# --- classes and conventions -------------------------------------------------------------

def test_class_values_are_the_iso_geometric_means_and_bounds_of_the_notes():
    for c, (lower, mean, upper) in NOTES_CLASSES.items():
        assert road.CLASS_GD[c] == pytest.approx(mean * 1e-6, rel=1e-15)
        lo, hi = road.CLASS_BOUNDS[c]
        assert lo == pytest.approx((lower or 0) * 1e-6, rel=1e-15)
        assert hi == (math.inf if upper is None else pytest.approx(upper * 1e-6, rel=1e-15))
        # the geometric mean is the centre of the class in log G_d
        if lower and upper:
            assert math.sqrt(lower * upper) == pytest.approx(mean, rel=1e-15)
        assert road.iso_class(mean * 1e-6) == c
        if upper:
            assert road.iso_class(upper * 1e-6 * (1 - 1e-12)) == c
            assert road.iso_class(upper * 1e-6) != c  # bounds are [lower, upper)


def test_paper_amplitude_is_the_2k_form_and_variance_form_is_its_half_power():
    # iso-notes: sqrt(dn) 2^k 1e-3 (n0/n_i), k = 3 (A) ... 9 (H), equals sqrt(4 G_d dn) at the
    # class's geometric mean; the consistent form is sqrt(2 G_d dn).
    for k, c in enumerate("ABCDEFGH", start=3):
        paper = road.iso8608(road.CLASS_GD[c], N=1000, amplitude="paper")
        variance = road.iso8608(road.CLASS_GD[c], N=1000, amplitude="variance")
        dn = (2.83 - 0.011) / 1000
        two_k = math.sqrt(dn) * 2.0**k * 1e-3 * (N0 / paper.n)
        np.testing.assert_allclose(paper.amplitude, two_k, rtol=1e-13)
        np.testing.assert_allclose(variance.amplitude, two_k / math.sqrt(2), rtol=1e-13)
        np.testing.assert_array_equal(paper.phase, variance.phase)  # same seed, same phases


def test_default_band_and_count_give_a_355_m_envelope_longer_than_the_crossing():
    h = road.from_config(Scenario().road)
    dn = h.n[1] - h.n[0]
    assert (h.n[0], len(h)) == (0.011, 1000)
    assert h.n[-1] + dn == pytest.approx(2.83, rel=1e-12)
    assert 1 / dn == pytest.approx(354.7, abs=0.05)
    crossing_path = 100.0 + 1.271 + 1.716  # rear axle at x = -b1 - b2 to front at L + b1 + b2
    assert 1 / dn > crossing_path
    # the complex envelope of the sum repeats after 1/dn: r(x + 1/dn) = Re[e^{2 pi j n1/dn} E]
    x = np.linspace(0.0, 20.0, 50)
    e = (h.amplitude * np.exp(1j * (2 * np.pi * np.outer(x, h.n - h.n[0]) + h.phase))).sum(1)
    later = (h.amplitude * np.exp(1j * (2 * np.pi * np.outer(x + 1 / dn, h.n - h.n[0])
                                        + h.phase))).sum(1)
    np.testing.assert_allclose(later, e, atol=1e-12 * np.abs(e).max())


# --- variance ------------------------------------------------------------------------------

def test_harmonic_variance_is_the_left_riemann_sum_and_converges_to_iso_check_values():
    # sigma^2 = sum A_i^2 / 2 = G_d(n0) n0^2 dn sum_i 1/(n_min + i dn)^2 (variance form)
    #         = G_d(n0) n0^2 (psi'(a) - psi'(a + N)) / dn, a = n_min / dn (trigamma).
    for c, sigma_mm in NOTES_SIGMA_MM.items():
        G0 = road.CLASS_GD[c]
        iso = math.sqrt(G0 * N0**2 * (1 / 0.01 - 1 / 4.0))
        assert iso * 1e3 == pytest.approx(sigma_mm, abs=0.005)  # the notes round to 0.01 mm
        for N in (1000, 100_000):
            h = road.iso8608(G0, 0.01, 4.0, N, amplitude="variance")
            dn = 3.99 / N
            closed = G0 * N0**2 * (polygamma(1, 0.01 / dn) - polygamma(1, 0.01 / dn + N)) / dn
            sigma = rms_of(h)[0]
            assert sigma**2 == pytest.approx(closed, rel=1e-10)
            paper = road.iso8608(G0, 0.01, 4.0, N, amplitude="paper")
            assert rms_of(paper)[0] ** 2 == pytest.approx(2 * closed, rel=1e-12)
            # the band is in effect [n_min - dn/2, n_max - dn/2]: excess ~ dn / (2 n_min)
            excess = sigma**2 / iso**2 - 1
            assert excess == pytest.approx(dn / (2 * 0.01), rel=0.2)
        # measured: N = 1000 -> 4.42 mm for A (+10.7 %); N = 1e5 -> 3.999 mm (+0.1 %)


def test_sample_variance_of_class_a_profiles_matches_iso_sigma_3_99_mm():
    # 40 seeded class-A profiles, consistent form, 0.01-4 cycles/m, N = 1e5 harmonics
    # (band-edge excess 0.2 % in sigma^2, see above), each 2 km long; the grid
    # dx = 1/(2^18 dn) makes profile_on_grid one exact FFT. Scatter: the standard error of
    # the mean sigma^2 from the spread over seeds (measured 1.9 %).
    G0, N = road.CLASS_GD["A"], 100_000
    dn = 3.99 / N
    dx = 1.0 / (2**18 * dn)
    count = round(2000.0 / dx)
    var = []
    for seed in range(40):
        h = road.iso8608(G0, 0.01, 4.0, N, seed=seed, amplitude="variance")
        z, _ = road.profile_on_grid(h, 0.0, dx, count)
        var.append(np.mean(z**2))
    var = np.array(var)
    se = var.std(ddof=1) / math.sqrt(var.size)
    iso = G0 * N0**2 * (1 / 0.01 - 1 / 4.0)
    assert abs(var.mean() - iso) < 3 * se, (math.sqrt(var.mean()) * 1e3, se / iso)
    assert se / iso < 0.05  # the test can tell 3.99 mm from the paper form's 5.65 mm


# --- PSD -----------------------------------------------------------------------------------

@pytest.mark.parametrize(("convention", "factor", "seeds"),
                         [("variance", 1.0, range(40)), ("paper", 2.0, range(100, 140))])
def test_ensemble_welch_psd_matches_target_within_10_percent(convention, factor, seeds):
    # 40 realisations of class C, default band and N, 2 km at dx = 0.1 m; welch with Hann
    # segments of 2048 points (204.8 m, shorter than the 355 m envelope period, so the
    # harmonics' line spectrum averages to a smooth PSD), 50 % overlap. Bins compared:
    # 3 Welch bins (3/204.8 m = 0.0146 cycles/m, past the Hann main lobe) inside the band,
    # 0.0256-2.815 cycles/m. "paper" must show exactly twice G_d.
    # Measured worst: +3.1 % (variance, seeds 0-39) and +4.0 % (paper, seeds 100-139), both
    # at the lowest bins (0.03 cycles/m), where the Hann window's smoothing of the n^-2
    # curvature adds ~(1/(L_seg n))^2 = 2 %; elsewhere within the sampling scatter (median
    # standard error of a bin's mean: 0.8 %).
    G0, dx, nperseg = road.CLASS_GD["C"], 0.1, 2048
    count = round(2000.0 / dx) + 1
    mean = 0.0
    for seed in seeds:
        h = road.iso8608(G0, seed=seed, amplitude=convention)
        z, _ = road.profile_on_grid(h, 0.0, dx, count)
        n, p = welch(z, fs=1 / dx, window="hann", nperseg=nperseg, noverlap=nperseg // 2)
        mean = mean + p / len(seeds)
    delta = 1 / (nperseg * dx)
    keep = (n >= 0.011 + 3 * delta) & (n <= 2.83 - 3 * delta)
    target = factor * G0 * (n[keep] / N0) ** -2
    deviation = mean[keep] / target - 1
    assert keep.sum() > 500
    assert np.abs(deviation).max() < 0.10, (np.abs(deviation).max(), n[keep][np.argmax(
        np.abs(deviation))])
    # and the conventions differ by a factor 2, not sqrt(2): the mean log-ratio is ~ln 2/1
    assert abs(np.mean(np.log(mean[keep] / (G0 * (n[keep] / N0) ** -2))) - math.log(factor)) \
        < 0.02


# --- FFT paths -----------------------------------------------------------------------------

def test_fft_road_table_equals_direct_sum_at_the_nodes():
    # the crossing's table (x = -4 to 104 m, h = 1/(2^k dn)) by inverse FFT vs the sum of
    # 1000 cosines, relative to the profile's r.m.s. (measured 6e-14 and 7e-13)
    h = road.iso8608(road.CLASS_GD["B"], seed=7, amplitude="paper")
    table = road.road_table(h, -2.987, 102.987, margin=1.0)
    x = nodes_of(table)
    assert table[0] == pytest.approx(-3.987) and x[-1] >= 103.987
    assert table[1] <= h.shortest_wavelength / road.POINTS_PER_WAVELENGTH
    rms, slope_rms = rms_of(h)
    assert np.abs(table[2::2] - h.profile(x)).max() < 1e-12 * rms
    assert np.abs(table[3::2] - h.slope(x)).max() < 1e-12 * slope_rms


@pytest.mark.parametrize("dx", [0.05, 0.0123, 1.0 / (4096 * (2.83 - 0.011) / 1000)])
def test_profile_on_grid_equals_direct_sum(dx):
    # any spacing (chirp z-transform) and the FFT-exact one (1/(dn dx) = 4096), over a 200 m
    # profile starting at -50 m. Both evaluations round the argument 2 pi n x (|x| <= 150 m):
    # 1e-12 of the r.m.s. is their shared accuracy (measured <= 1e-13 height, 9e-13 slope).
    h = road.iso8608(road.CLASS_GD["D"], seed=3, amplitude="variance")
    count = int(200 / dx) + 1
    x = -50.0 + dx * np.arange(count)
    r, s = road.profile_on_grid(h, -50.0, dx, count)
    rms, slope_rms = rms_of(h)
    assert np.abs(r - h.profile(x)).max() < 1e-12 * rms
    assert np.abs(s - h.slope(x)).max() < 1e-12 * slope_rms


@pytest.mark.parametrize("period, count", [(32768, 9975), (2048, 5000), (512, 2000)])
def test_periodic_sums_equal_the_direct_sum_on_every_path(period, count):
    # 1/(dn dx) = P: the polyphase split into P/1024 inverse FFTs of 1024 points (the
    # crossing's table, P = 32768), the same with the table longer than the period
    # (count > P: the sums repeat, the carrier does not), and more harmonics than the
    # period (N = 1000 > P = 512: folded into one FFT). Against the sum of 1000 cosines,
    # relative to the r.m.s., from x0 = -53.7 m. Both round the argument 2 pi n x: each
    # phase is off by up to eps 2 pi n_max |x|, so their shared accuracy is a multiple of
    # that, 10 eps 2 pi n_max max|x| (|x| up to 1330 m here; measured 2.6 of those 10 on
    # the slopes, as before the polyphase split)
    h = road.iso8608(road.CLASS_GD["C"], seed=11, amplitude="paper")
    dx = 1.0 / (period * (h.n[1] - h.n[0]))
    assert road._grid_plan(h, dx, count) == ("fft", period)
    r, s = road.profile_on_grid(h, -53.7, dx, count)
    x = -53.7 + dx * np.arange(count)
    rms, slope_rms = rms_of(h)
    tolerance = 10 * np.finfo(float).eps * 2 * np.pi * h.n.max() * np.abs(x).max()
    assert np.abs(r - h.profile(x)).max() < tolerance * rms
    assert np.abs(s - h.slope(x)).max() < tolerance * slope_rms


def test_uneven_harmonics_use_the_direct_sum():
    h = road.Harmonics(np.array([0.05, 0.3, 1.7]), np.array([1e-3, 2e-4, 1e-5]),
                       np.array([0.1, 2.0, 4.0]))
    r, s = road.profile_on_grid(h, 1.0, 0.01, 500)
    x = 1.0 + 0.01 * np.arange(500)
    np.testing.assert_array_equal(r, h.profile(x))
    np.testing.assert_array_equal(s, h.slope(x))


def _hermite_bounds(h, spacing):
    """Per-harmonic cubic Hermite bounds summed: |e| <= sum A k^4 h^4/384, |e'| <= sum A k^4
    h^3 sqrt(3)/216 (linear in the function, so the sum bounds the sum)."""
    k4 = h.amplitude * (2 * np.pi * h.n) ** 4
    return k4.sum() * spacing**4 / 384, k4.sum() * spacing**3 * math.sqrt(3) / 216


def test_kernel_road_at_between_nodes_is_within_the_hermite_bound():
    # 20000 random points of the crossing: the kernel's road_at (cubic Hermite on the FFT
    # table) vs the direct sum. Measured: 12 % of either bound (the bound adds 1000 worst
    # cases); the bounds are 1.5e-7 (height) and 8e-5 (slope) of the r.m.s.
    h = road.iso8608(road.CLASS_GD["A"], seed=5, amplitude="paper")
    table = road.road_table(h, -2.987, 102.987, margin=1.0)
    x = np.random.default_rng(0).uniform(-2.987, 102.987, 20000)
    r, s = kernel_road(table, x)
    bound_r, bound_s = _hermite_bounds(h, table[1])
    err_r, err_s = np.abs(r - h.profile(x)).max(), np.abs(s - h.slope(x)).max()
    assert err_r <= bound_r and err_s <= bound_s, (err_r / bound_r, err_s / bound_s)
    # at the nodes the kernel returns the table's values exactly
    xn = nodes_of(table)[::97]
    np.testing.assert_allclose(kernel_road(table, xn)[0], table[2::2][::97], rtol=0,
                               atol=1e-13 * rms_of(h)[0])  # rounding of (x - x0)/h


def test_hermite_bound_is_sharp_on_a_single_cosine():
    # one cosine at n_max: the error peaks mid-cell at A k^4 h^4/384 (height) and at
    # tau = (3 -+ sqrt 3)/6 at sqrt(3)/216 A k^4 h^3 (slope); the kernel must come within a
    # few % of both (measured 0.9998 of each; a linear interpolant or a mis-scaled slope
    # would be far above).
    h = road.Harmonics(np.array([2.83]), np.array([1e-3]), np.array([0.4]))
    table = road.road_table(h, 0.0, 2.0)
    x = np.linspace(0.0, 2.0, 40001)
    r, s = kernel_road(table, x)
    bound_r, bound_s = _hermite_bounds(h, table[1])
    ratio_r = np.abs(r - h.profile(x)).max() / bound_r
    ratio_s = np.abs(s - h.slope(x)).max() / bound_s
    assert 0.9 < ratio_r <= 1.0 and 0.9 < ratio_s <= 1.0, (ratio_r, ratio_s)


# --- tyre filter ---------------------------------------------------------------------------

@pytest.mark.parametrize("n", [0.5, 1.7, 1 / 0.24, 1.5 / 0.24])
def test_moving_average_filter_has_the_sinc_transfer_function(n):
    # road r = A cos(2 pi n x + p), patch l = 0.24 m: the moving average is
    # A sinc(n l) cos(2 pi n x + p) (np.sinc(u) = sin(pi u)/(pi u)): 0.75 at 1.7 cycles/m,
    # zero at n l = 1, negative at n l = 1.5. Node tolerance: the table's Hermite error
    # (A k^4 h^4/384, averaged over the window it stays below its maximum), and 2/l times
    # that for the slope (a difference of two interpolated heights over l).
    A, p, l = 1e-3, 0.3, 0.24
    h = road.Harmonics(np.array([n]), np.array([A]), np.array([p]))
    table = road.road_table(h, 0.0, 10.0, contact_length=l)
    x = nodes_of(table)
    assert table[0] == 0.0 and x[-1] >= 10.0
    gain = np.sinc(n * l)
    k = 2 * np.pi * n
    bound = A * (k * table[1]) ** 4 / 384
    assert np.abs(table[2::2] - A * gain * np.cos(k * x + p)).max() <= bound + 1e-18
    assert np.abs(table[3::2] + A * gain * k * np.sin(k * x + p)).max() <= 2 * bound / l + 1e-15
    # least-squares gain of the filtered table, within the same interpolation bound
    basis = np.column_stack([np.cos(k * x + p), np.sin(k * x + p)])
    fitted = np.linalg.lstsq(basis, table[2::2] / A, rcond=None)[0]
    assert fitted[0] == pytest.approx(gain, abs=bound / A) and abs(fitted[1]) < bound / A


def test_filter_of_the_crossing_road_is_the_moving_average_of_the_direct_sum():
    # a 1000-harmonic road through the 0.24 m patch, checked against an independent
    # moving average: Gauss-Legendre quadrature (64 points) of the direct sum over the window.
    h = road.iso8608(road.CLASS_GD["C"], seed=2)
    l = 0.24
    table = road.road_table(h, 0.0, 30.0, contact_length=l)
    x = nodes_of(table)[::211]
    t, w = np.polynomial.legendre.leggauss(64)
    window = x[:, None] + (l / 2) * t[None, :]
    average = (h.profile(window) * w).sum(1) / 2
    bound_r, _ = _hermite_bounds(h, table[1])
    assert np.abs(table[2::2][::211] - average).max() <= bound_r
    filtered_rms = math.sqrt(np.sum((h.amplitude * np.sinc(h.n * l)) ** 2) / 2)
    assert filtered_rms < rms_of(h)[0]  # sanity: the filter removes power


# --- tables shared by common roads -----------------------------------------------------

def road_section(**fields):
    """The [road] section of the default scenario with these fields ("class" for class)."""
    return Scenario().replace(**{f"road.{k}": v for k, v in fields.items()}).road


@pytest.mark.parametrize("contact_length", [0.0, 0.24])
def test_shared_tables_of_the_classes_are_the_tables_computed_anew(monkeypatch,
                                                                    contact_length):
    # one realisation (seed) on classes A-E, in mixed order, then the same class again and a
    # G_d(n0) 3 times class C's: every table equals road_table of its own harmonics bit for
    # bit; one FFT table is made for the classes (4^k times each other's G_d(n0): 2^k the
    # table), a new one for the G_d that is no power of 4 away, and none for a repeat
    road.clear_kept_tables()
    made = []
    original = road.road_table
    monkeypatch.setattr(road, "road_table", lambda *a, **k: made.append(1) or original(*a, **k))
    def realisation(**fields):
        return road_section(seed=11, contact_length=contact_length, **fields)

    sections = [realisation(**{"class": c}) for c in "CAEBDC"] + [realisation(G_d=3 * 256.0)]
    for section in sections:
        surface = road.from_config(section)
        shared = road.shared_table(section, surface, -2.987, 102.987, margin=1.0)
        anew = original(surface, -2.987, 102.987, contact_length, margin=1.0)
        assert shared.dtype == anew.dtype and np.array_equal(shared, anew)
    assert len(made) == 2
    # the caller's copy: changing it leaves the kept table as it was
    d = realisation(**{"class": "D"})
    surface = road.from_config(d)
    first = road.shared_table(d, surface, -2.987, 102.987, margin=1.0)
    first[2:] = 0.0
    again = road.shared_table(d, surface, -2.987, 102.987, margin=1.0)
    assert np.array_equal(again, original(surface, -2.987, 102.987, contact_length,
                                          margin=1.0))


def test_power_of_two_scale_of_the_classes_and_of_extreme_ratios():
    # the classes are 4^k apart exactly (scale 2^k); another ratio, or one beyond 4^16 (a
    # road.G_d of 1e-300 after a class: the ratio overflows a float), shares nothing
    scale = road._power_of_two_scale
    gd = road.CLASS_GD
    assert [scale(gd[c], gd["C"]) for c in "ABCDEFGH"] == [0.25, 0.5, 1, 2, 4, 8, 16, 32]
    assert scale(3 * gd["C"], gd["C"]) is None and scale(gd["C"] * (1 + 2**-52), gd["C"]) is None
    assert scale(1e-308, 1e6) is None and scale(1e6, 1e-308) is None and scale(0.0, 1.0) is None


def test_tables_are_not_shared_across_seeds_or_spans():
    road.clear_kept_tables()
    for section, span in [(road_section(seed=1), (0.0, 50.0)), (road_section(seed=2), (0.0, 50.0)),
                          (road_section(seed=1), (0.0, 60.0))]:
        surface = road.from_config(section)
        assert np.array_equal(road.shared_table(section, surface, *span),
                              road.road_table(surface, *span))


def test_kept_tables_stay_within_their_byte_budget(monkeypatch):
    # the most recently used tables up to ROAD_TABLES_BYTES: room for two keeps the one
    # used again (3) and the newest (5), and a table larger than the budget is not kept
    road.clear_kept_tables()
    section, span = road_section(seed=3), (0.0, 50.0)
    size = road.road_table(road.from_config(section), *span).nbytes
    monkeypatch.setattr(road, "ROAD_TABLES_BYTES", 2 * size)
    for seed in (3, 4, 3, 5):
        section = road_section(seed=seed)
        road.shared_table(section, road.from_config(section), *span)
    assert [key[0] for key in road._TABLES] == [3, 5]
    monkeypatch.setattr(road, "ROAD_TABLES_BYTES", size - 1)
    road.clear_kept_tables()
    road.shared_table(section, road.from_config(section), *span)
    assert not road._TABLES


def test_crossings_of_a_common_road_on_two_classes_keep_their_own_tables():
    # what a study on common roads does: the class B crossing after the class A one of the
    # same seed gets twice its table, and Crossing.with_road_seed its own seed's
    road.clear_kept_tables()
    a = Crossing(Scenario().replace(**{"road.class": "A", "road.seed": 5}))
    b = Crossing(Scenario().replace(**{"road.class": "B", "road.seed": 5}))
    assert np.array_equal(b.road[2:], 2.0 * a.road[2:]) and np.array_equal(b.road[:2], a.road[:2])
    other = b.with_road_seed(Scenario().replace(**{"road.class": "B", "road.seed": 6}))
    fresh = road.road_table(other.harmonics, *b.road_span, margin=1.0)
    assert np.array_equal(other.road, fresh) and not np.array_equal(other.road, b.road)


# --- measured profiles ---------------------------------------------------------------------

def write_csv(path, x, z, header="x [m],elevation [m]"):
    rows = zip(np.asarray(x, float).tolist(), np.asarray(z, float).tolist(), strict=True)
    path.write_text(header + "\n" + "".join(f"{a!r},{b!r}\n" for a, b in rows))
    return path


def test_evenly_spaced_profile_table_is_exactly_its_cubic_spline(tmp_path):
    # nodes = the points, so each Hermite cell is the spline's own cubic: road_at equals
    # scipy's not-a-knot CubicSpline between the points (value and slope).
    rng = np.random.default_rng(4)
    x = -20.0 + 0.1 * np.arange(1500)
    z = np.cumsum(rng.normal(0, 1e-3, x.size))
    profile = road.read_profile(write_csv(tmp_path / "p.csv", x, z))
    table = road.road_table(profile, -2.987, 102.987, margin=1.0)
    assert table[1] == pytest.approx(0.1, rel=1e-12)
    spline = CubicSpline(x, z)
    xs = rng.uniform(-2.987, 102.987, 5000)
    r, s = kernel_road(table, xs)
    scale = np.abs(z).max()
    assert np.abs(r - spline(xs)).max() < 1e-12 * scale
    assert np.abs(s - spline(xs, 1)).max() < 1e-10 * np.abs(spline(x, 1)).max()


def test_generated_profile_round_trips_through_csv_within_spline_bounds(tmp_path):
    # write a 1000-harmonic road at dx = 0.05 m, read it back as the road: interior errors of
    # a cubic spline are <= 5/384 h^4 max|f''''| (height) and 1/24 h^3 max|f''''| (slope);
    # per harmonic A k^4, summed. The path lies > 900 cells from the ends, where the
    # not-a-knot end conditions have decayed (by (2 - sqrt 3)^j).
    h = road.iso8608(road.CLASS_GD["B"], seed=9, amplitude="variance")
    dx, count = 0.05, 4001
    x = -50.0 + dx * np.arange(count)
    z, _ = road.profile_on_grid(h, -50.0, dx, count)
    road.write_profile(tmp_path / "p.csv", x, z, ["test"])
    profile = road.read_profile(tmp_path / "p.csv")
    np.testing.assert_array_equal(profile.x, x)
    np.testing.assert_array_equal(profile.elevation, z)
    table = road.road_table(profile, -2.987, 102.987, margin=1.0)
    xs = np.random.default_rng(1).uniform(-2.987, 102.987, 5000)
    r, s = kernel_road(table, xs)
    k4 = np.sum(h.amplitude * (2 * np.pi * h.n) ** 4)
    err_r, err_s = np.abs(r - h.profile(xs)).max(), np.abs(s - h.slope(xs)).max()
    assert err_r <= 5 / 384 * dx**4 * k4 and err_s <= dx**3 / 24 * k4, (
        err_r / (5 / 384 * dx**4 * k4), err_s / (dx**3 / 24 * k4))


def test_filtered_measured_profile_has_the_sinc_transfer(tmp_path):
    A, n, l, dx = 2e-3, 1.3, 0.24, 0.02
    x = np.arange(0.0, 40.0 + dx / 2, dx)
    z = A * np.cos(2 * np.pi * n * x)
    profile = road.MeasuredProfile(x, z, "cosine")
    table = road.road_table(profile, 5.0, 30.0, contact_length=l, margin=1.0)
    xn = nodes_of(table)
    assert xn[0] <= 5.0 and xn[-1] >= 30.0 - 1e-9
    k = 2 * np.pi * n
    bound = 5 / 384 * A * (k * dx) ** 4  # spline error, averaged over the window
    assert np.abs(table[2::2] - A * np.sinc(n * l) * np.cos(k * xn)).max() <= bound
    assert np.abs(table[3::2] + A * np.sinc(n * l) * k * np.sin(k * xn)).max() <= 2 * bound / l


def test_profile_shorter_than_the_crossing_names_field_and_both_ranges(tmp_path):
    x = np.linspace(0.0, 50.0, 501)
    profile = road.read_profile(write_csv(tmp_path / "short.csv", x, 0 * x))
    with pytest.raises(InputError) as e:
        road.road_table(profile, -2.987, 102.987, margin=1.0)
    message = str(e.value)
    assert message.startswith("road.profile_csv:") and "\n" not in message
    assert "covers x = 0 to 50 m" in message and "needs x = -2.987 to 102.987 m" in message
    # with the tyre filter, half the patch more each side
    x = np.linspace(-2.987, 102.987, 1001)
    profile = road.MeasuredProfile(x, 0 * x, "exact.csv")
    road.road_table(profile, -2.987, 102.987)  # exactly the path: fine
    with pytest.raises(InputError, match=r"needs x = -3.107 to 103.107 m"):
        road.road_table(profile, -2.987, 102.987, contact_length=0.24)


@pytest.mark.parametrize(("text", "message"), [
    ("x,elevation\n0,0\n1,nan\n2,0\n3,0\n", "elevation on row 2 (line 3) is nan"),
    ("x,elevation\n0,0\n1,0\nnan,0\n3,0\n", "x on row 3 (line 4) is nan"),
    ("x,elevation\n0,0\n2,0\n1,0\n3,0\n", "x on row 3 (line 4) is 1 m, not above the previous"),
    ("x,elevation\n0,0\n1,0\n1,0\n3,0\n", "x must increase strictly"),
    ("x,height\n0,0\n1,0\n2,0\n3,0\n", "lacks column(s) elevation; needs x, elevation"),
    ("x,elevation\n0,0\n1,abc\n2,0\n3,0\n", "elevation on row 2 (line 3) is 'abc', not a number"),
    ("x,elevation\n0,0\n1,0\n", "has 2 point(s); needs at least 4"),
])
def test_bad_profile_csv_is_one_line_naming_the_field(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(InputError) as e:
        road.read_profile(path)
    assert str(e.value).startswith("road.profile_csv:") and message in str(e.value)
    assert "\n" not in str(e.value)


def test_crossing_reads_a_measured_profile_and_the_tyre_filter(tmp_path):
    # the lead's Crossing builds its road table from road.profile_csv and contact_length
    h = road.iso8608(road.CLASS_GD["C"], seed=4)
    x = -10.0 + 0.1 * np.arange(1301)
    z, _ = road.profile_on_grid(h, -10.0, 0.1, x.size)
    road.write_profile(tmp_path / "c.csv", x, z)
    scenario = Scenario().replace(**{"road.profile_csv": str(tmp_path / "c.csv")})
    crossing = Crossing(scenario)
    path = (-1.271 - 1.716, 100.0 + 1.271 + 1.716)
    np.testing.assert_array_equal(crossing.road, road.road_table(
        road.read_profile(tmp_path / "c.csv"), *path, margin=1.0))
    xs = np.linspace(*path, 300)
    spline = CubicSpline(x, z)
    assert np.abs(kernel_road(crossing.road, xs)[0] - spline(xs)).max() < 1e-14
    filtered = Crossing(scenario.replace(**{"road.contact_length": 0.24}))
    m = road.moving_average(road.MeasuredProfile(x, z).grid_table(), 0.24, xs)[0]
    assert np.abs(kernel_road(filtered.road, xs)[0] - m).max() < 1e-6 * np.abs(z).max()
    # generated road with the filter: the table is the filtered one, same extent as before
    generated = Crossing(Scenario().replace(**{"road.contact_length": 0.24}))
    plain = Crossing(Scenario())
    assert generated.road[0] == plain.road[0] and generated.road[1] == plain.road[1]
    assert np.std(generated.road[2::2]) < np.std(plain.road[2::2])


# --- validation ----------------------------------------------------------------------------

@pytest.mark.parametrize(("kwargs", "message"), [
    (dict(n_min=3.0, n_max=2.83), "road.n_min: 3.0 cycles/m is not allowed; it must be below"),
    (dict(n_min=2.83, n_max=2.83), "road.n_min: 2.83 cycles/m is not allowed"),
    (dict(n_min=0.0), "road.n_min: 0.0 cycles/m is not allowed; it must be > 0"),
    (dict(n_min=-0.1), "road.n_min: -0.1 cycles/m is not allowed; it must be > 0"),
    (dict(N=0), "road.N: 0 is not allowed; it must be an integer >= 1"),
    (dict(amplitude="rms"), "road.amplitude: 'rms' is not one of paper, variance"),
])
def test_bad_band_count_or_convention_is_refused(kwargs, message):
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        road.iso8608(16e-6, **kwargs)


def test_unknown_class_is_refused_by_the_scenario():
    from vbi.params import load

    with pytest.raises(InputError, match=r"road.class: 'Z' is not one of smooth, A, B"):
        load(None, ["road.class=Z"])
    with pytest.raises(InputError, match=r"road.contact_length: -0.1 m is not allowed"):
        load(None, ["road.contact_length=-0.1"])


def test_profile_and_harmonics_csv_together_are_refused():
    r = Scenario().road
    r.profile_csv, r.harmonics_csv = "a.csv", "b.csv"
    with pytest.raises(InputError, match="road.profile_csv: 'a.csv' and road.harmonics_csv"):
        road.from_config(r)


# --- classification ------------------------------------------------------------------------

@pytest.mark.parametrize("convention", ["variance", "paper"])
def test_classify_recovers_every_class_it_was_generated_with(convention):
    # classes A-H, 500 m at 0.05 m (welch segments of 2048 points = 102.4 m), seed 10 + k.
    # Measured over 30 seeds (class A): G_d(n0) within 3.5 % of the geometric mean (the
    # class boundaries are a factor 2 away).
    for k, c in enumerate("ABCDEFGH"):
        h = road.iso8608(road.CLASS_GD[c], seed=10 + k, amplitude=convention)
        z, _ = road.profile_on_grid(h, 0.0, 0.05, 10001)
        result = road.classify(0.05 * np.arange(10001), z, convention)
        assert result.road_class == c
        assert result.G_d0 == pytest.approx(road.CLASS_GD[c], rel=0.1)
        assert result.waviness_fit == pytest.approx(2.0, abs=0.1)
    assert (result.nperseg, result.segment_length) == (2048, pytest.approx(102.4))


def test_paper_profile_classified_as_variance_shows_twice_the_psd():
    # a profile made by eq. (12) has twice the PSD: read as the true PSD, the class's
    # geometric mean turns into its upper bound (the notes' "2^k form = consistent form at
    # the class's upper limit").
    h = road.iso8608(road.CLASS_GD["C"], seed=3, amplitude="paper")
    z, _ = road.profile_on_grid(h, 0.0, 0.05, 20001)
    as_variance = road.classify(0.05 * np.arange(20001), z, "variance")
    as_paper = road.classify(0.05 * np.arange(20001), z, "paper")
    assert as_variance.G_d0 / as_paper.G_d0 == pytest.approx(2.0, rel=1e-12)
    assert as_variance.G_d0 == pytest.approx(road.CLASS_BOUNDS["C"][1], rel=0.1)


@pytest.mark.parametrize("field, value", [("class", "D"), ("G_d", 37.5), ("N", 40)])
def test_a_realisation_of_a_configuration_is_from_config_of_its_seed(field, value):
    """road.realisation (a study's realisations): the surface of another seed is the one
    from_config makes, bit for bit (the same frequencies and amplitudes, the seed's phases)."""
    first = Scenario().replace(**{f"road.{field}": value, "road.seed": 3}).road
    other = Scenario().replace(**{f"road.{field}": value, "road.seed": 2**53 - 5}).road
    made = road.realisation(road.from_config(first), other)
    full = road.from_config(other)
    for name in ("n", "amplitude", "phase"):
        np.testing.assert_array_equal(getattr(made, name), getattr(full, name))
    assert not np.array_equal(made.phase, road.from_config(first).phase)
    assert made.evenly_spaced() == full.evenly_spaced()


def test_a_realisation_of_a_smooth_or_given_road_is_that_road(tmp_path):
    smooth = Scenario().replace(**{"road.class": "smooth"}).road
    surface = road.from_config(smooth)
    assert road.realisation(surface, smooth) is surface
    given = tmp_path / "road.csv"
    given.write_text("n,amplitude,phase\n0.1,1e-3,0.5\n")
    section = Scenario().replace(**{"road.harmonics_csv": str(given), "road.seed": 9}).road
    surface = road.from_config(section)
    assert road.realisation(surface, section) is surface
    section.seed = -1
    with pytest.raises(InputError, match="road.seed: -1 is not allowed"):
        road.realisation(surface, section)


def test_a_surface_that_is_not_its_sections_gets_its_own_table():
    # shared_table's check of the amplitudes (once per amplitude array): a surface whose
    # amplitudes are not 2^k times the kept table's, under the same key, is computed anew,
    # before and after the classes' arrays have been checked
    road.clear_kept_tables()
    span = (-2.987, 102.987)
    section_c = road_section(seed=8, **{"class": "C"})
    section_d = road_section(seed=8, **{"class": "D"})
    for section in (section_c, section_d, section_d):
        surface = road.from_config(section)
        assert np.array_equal(road.shared_table(section, surface, *span),
                              road.road_table(surface, *span))
    surface = road.from_config(section_d)
    odd = road.Harmonics(surface.n, 3.0 * surface.amplitude, surface.phase)
    assert np.array_equal(road.shared_table(section_d, odd, *span), road.road_table(odd, *span))
    assert np.array_equal(road.shared_table(section_d, surface, *span),
                          road.road_table(surface, *span))


def test_table_keys_are_equal_exactly_when_shared_tables_are():
    span = (-2.987, 102.987)
    key = lambda **f: road.table_key(road_section(**f), *span, margin=1.0)  # noqa: E731
    assert key(seed=1) == key(seed=1) != key(seed=2)
    assert key(seed=1, **{"class": "B"}) != key(seed=1, **{"class": "C"})
    assert key(seed=1, contact_length=0.2) != key(seed=1)
    assert key(**{"class": "smooth"}) is None
    assert road.table_key(road_section(seed=1), 0.0, 50.0) != key(seed=1)


@pytest.mark.parametrize("n", [
    0.011 + (2.83 - 0.011) / 1000 * np.arange(1000),  # the ISO band's harmonics
    np.array([0.5, 1.0]),
    np.array([0.1, 0.2, 0.3 + 3e-11, 0.4]),  # a step 3e-10 off: within 1e-9 relative
    np.array([0.1, 0.2, 0.3 + 3e-10, 0.4]),  # 3e-9 off: not even
    np.array([0.4, 0.3, 0.2]),  # decreasing
    np.array([0.2, 0.2, 0.2]),  # zero step
    np.array([1.0]),
    np.array([1e-4, 1e-4 + 1e-12, 1e-4 + 2e-12]),
])
def test_evenly_spaced_is_allclose_of_the_steps(n):
    """Harmonics.evenly_spaced (which decides the FFT path) is numpy's allclose of the steps
    to the first (rtol 1e-9) with a positive first step, computed without allclose."""
    step = np.diff(n)
    expected = len(n) >= 2 and bool(np.allclose(step, step[0], rtol=1e-9, atol=0)
                                    and step[0] > 0)
    assert road.Harmonics(n, np.ones_like(n), np.zeros_like(n)).evenly_spaced() is expected
