"""The finite-element beam (vbi.bridge.fe) against closed forms of Euler-Bernoulli beams.

Frequencies: omega = (lambda / l)^2 sqrt(EI / rho), lambda = beta l the roots of each
case's characteristic equation (Blevins, Formulas for Natural Frequency and Mode Shape,
1979, table 8-1; Clough & Penzien, Dynamics of Structures, 1993, ch. 18), solved here
with brentq from the equations. Statics: Roark's Formulas for Stress and Strain (7th
ed., table 8.1) and the AISC Manual's beam diagrams (table 3-23).
"""

from __future__ import annotations

import math
from types import SimpleNamespace as NS

import numpy as np
import pytest
from scipy.optimize import brentq

from vbi.bridge import from_config, simply_supported

EI, RHO = 3.6018e10, 2e4  # the paper's bridge (N m^2, kg/m)


def bridge(**fields):
    return from_config(NS(EI=EI, rho=RHO, **fields))


def roots(f, n, lo=0.5, step=0.01):
    """The first n roots of f(lambda) > lo: sign changes on a grid, refined by brentq."""
    out, a = [], lo
    while len(out) < n:
        b = a + step
        if np.sign(f(a)) != np.sign(f(b)):
            out.append(brentq(f, a, b, xtol=1e-14, rtol=1e-15))
        a = b
    return np.array(out)


def omega(lam, span):
    return (np.asarray(lam) / span) ** 2 * math.sqrt(EI / RHO)


# characteristic equations, each scaled by 1/cosh to stay finite
def pinned_pinned(x):
    return np.sin(x)  # sin(lambda) = 0


def fixed_fixed(x):
    return np.cos(x) - 1 / np.cosh(x)  # cos(lambda) cosh(lambda) = 1


def fixed_free(x):
    return np.cos(x) + 1 / np.cosh(x)  # cos(lambda) cosh(lambda) = -1


def fixed_pinned(x):
    return np.sin(x) - np.cos(x) * np.tanh(x)  # tan(lambda) = tanh(lambda)


def pinned_sliding(x):
    return np.cos(x)  # w = M = 0 at x = 0, w' = V = 0 at x = l


def three_spans(sign):
    """N equal spans l on pinned supports (dynamic three-moment equation): with
    curvatures k_i at the supports, slope continuity gives
    G k_(i-1) + 2 F k_i + G k_(i+1) = 0, F = cot(lambda) - coth(lambda),
    G = csch(lambda) - csc(lambda), k_0 = k_N = 0: a tridiagonal Toeplitz matrix,
    singular when F + G cos(r pi / N) = 0, r = 1..N-1; besides, every lambda = k pi
    (each span a sine, supports moment-free). N = 2: F = 0, tan = tanh (the
    fixed-pinned span); N = 3: F +- G / 2 = 0, times sin sinh / cosh below."""
    def f(x):
        return (np.cos(x) * np.tanh(x) - np.sin(x)
                + sign * (np.sin(x) / np.cosh(x) - np.tanh(x)) / 2)
    return f


def test_simply_supported_fe_matches_the_sines():
    """FE pinned-pinned beam = sqrt(2/(rho L)) sin(j pi x/L), omega_j^2 = EI (j pi/L)^4/rho:
    frequencies and shapes (between nodes too) to 1e-6."""
    fe = bridge(method="fe", modes=6, elements=240)
    exact = simply_supported(100.0, EI, RHO, 6)
    assert fe.kind == "table" and exact.kind == "sine"
    np.testing.assert_allclose(fe.omega, exact.omega, rtol=1e-6)
    np.testing.assert_allclose(exact.omega, omega(np.arange(1, 7) * np.pi, 100.0), rtol=1e-14)
    x = np.linspace(0, 100, 2001)
    err = np.abs(fe.shape(x) - exact.shape(x)).max(axis=0) / exact.amplitude
    assert err.max() < 1e-6
    # the automatic mesh (10 elements per half-wavelength): 1e-5
    auto = bridge(method="fe", modes=6)
    np.testing.assert_allclose(auto.omega, exact.omega, rtol=1e-5)


def test_dense_and_sparse_eigensolvers_give_the_same_modes(monkeypatch):
    """BeamModel.modes solves small models by dense eigh, larger ones by ARPACK shift-invert
    (fe.SPARSE_DOFS): on the same models (a two-span beam of 78 free DOFs and a simply
    supported one of 160, the largest solved dense) both give the same omega to 1e-12 and
    the same mass-normalised, signed shapes and slopes to 1e-9 of their largest value."""
    import vbi.bridge.fe as fe

    models = [(bridge(spans=[40.0, 60.0], supports=["pinned", "pinned", "fixed"],
                      method="fe", modes=4, elements=40).model, 4),
              (bridge(method="fe", modes=8, elements=80).model, 8)]
    assert [m.free_dofs().size for m, _ in models] == [78, fe.SPARSE_DOFS]
    for model, n in models:
        dense = model.modes(n)
        monkeypatch.setattr(fe, "SPARSE_DOFS", 0)
        sparse = model.modes(n)
        monkeypatch.undo()
        np.testing.assert_allclose(dense[0], sparse[0], rtol=1e-12)
        for a, b in zip(dense[1:], sparse[1:], strict=True):
            assert np.abs(a - b).max() <= 1e-9 * np.abs(b).max()


def test_the_sparse_eigensolve_has_the_dense_modes_at_1280_dofs():
    """The automatic mesh of 64 modes (640 elements, 1280 free DOFs: ARPACK shift-invert,
    its K^-1 by banded Cholesky) against dense eigh of the same matrices: the
    mass-normalised signed shapes to 1e-9 of their largest value (2.7e-10 measured; eigsh's
    default sparse LU in that place gave 1.0e-8 at mode 2), and omega, each shape's Rayleigh
    quotient (BeamModel.modes), to 1e-12 of the dense shapes' quotient."""
    import scipy.linalg

    model = bridge(method="fe", modes=64).model
    free = model.free_dofs()
    assert free.size == 1280
    omega, shapes, _ = model.modes(64)
    kept = np.ix_(free, free)
    M, K = model.mass(dense=True)[kept], model.stiffness(dense=True)[kept]
    # as the small models are solved: M phi = (1 / omega^2) K phi, the largest 1 / omega^2
    # (K's rounding spoils the lowest modes of K phi = omega^2 M phi: 1.3e-9 at mode 1)
    _, vectors = scipy.linalg.eigh(M, K, subset_by_index=[free.size - 64, free.size - 1])
    full = np.zeros((2 * model.nodes.size, 64))
    full[free] = vectors[:, ::-1] / np.sqrt(np.einsum("ij,ij->j", vectors, M @ vectors))[::-1]
    dense, dense_slopes = full[0::2], full[1::2]
    first = np.argmax(np.abs(dense) >= 0.5 * np.abs(dense).max(axis=0), axis=0)
    sign = np.sign(dense[first, np.arange(64)])
    dense, dense_slopes = dense * sign, dense_slopes * sign
    assert (np.abs(shapes - dense).max(axis=0) <= 1e-9 * np.abs(dense).max(axis=0)).all()
    np.testing.assert_allclose(omega, np.sqrt(2 * model.strain_energy(dense, dense_slopes)),
                               rtol=1e-12)


def _mass_normalised(vectors, K, M, like=None):
    """(phi^T K phi increasing, the vectors mass-normalised in that order), each vector's
    sign that of its projection on the same column of `like` (when given)."""
    vectors = vectors / np.sqrt(np.einsum("ij,ij->j", vectors, M @ vectors))
    quotient = np.einsum("ij,ij->j", vectors, K @ vectors)
    order = np.argsort(quotient)
    vectors = vectors[:, order]
    if like is not None:
        vectors = vectors * np.sign(np.einsum("ij,ij->j", vectors, like))
    return quotient[order], vectors


def test_lanczos_modes_are_the_dense_modes_of_clustered_spans():
    """fe._lanczos_modes (the standard form U^-T M U^-1 y = y / omega^2, K = U^T U) on six
    equal continuous spans with a fixed end, a spring and damage (300 free DOFs): its
    modes come in clusters of six (adjacent frequencies 6 % apart), where a Lanczos solve
    loses a mode or mixes a cluster if anything is off. Against dense eigh of the same
    matrices, solved as the small models are (M phi = (1 / omega^2) K phi, the largest
    1 / omega^2: K's rounding spoils the lowest modes of eigh(K, M), 6e-10 here): the
    mass-normalised shapes up to sign to 1e-9 of their largest value, and each shape's
    quotient phi^T K phi to 1e-12 of the dense shape's."""
    import scipy.linalg

    import vbi.bridge.fe as fe

    model = bridge(spans=[40.0] * 6, supports=["fixed"] + ["pinned"] * 6, method="fe",
                   modes=12, springs=[dict(x=100.0, vertical=2e7)],
                   damage=[dict(x=60.0, extent=4.0, severity=0.3)]).model
    free = model.free_dofs()
    assert free.size > fe.SPARSE_DOFS
    K, M = model.stiffness()[free][:, free], model.mass()[free][:, free]

    omega2, shapes = _mass_normalised(fe._lanczos_modes(K, M, 12), K, M)
    _, dense_vectors = scipy.linalg.eigh(M.toarray(), K.toarray(),
                                         subset_by_index=[free.size - 12, free.size - 1])
    dense_omega2, dense = _mass_normalised(dense_vectors, K, M, shapes)
    assert np.sqrt(dense_omega2[1:] / dense_omega2[:-1]).min() < 1.07  # clustered
    assert np.abs(shapes - dense).max() <= 1e-9 * np.abs(dense).max()
    np.testing.assert_allclose(omega2, dense_omega2, rtol=1e-12)


def test_lanczos_modes_fall_back_to_shift_invert_when_k_is_not_positive_definite(monkeypatch):
    """When K's banded Cholesky fails, fe._lanczos_modes solves by eigsh's shift-invert
    about 0 (its own sparse LU): the same modes, here forced on a 640-DOF mesh of 16 modes
    by a Cholesky that refuses. To 1e-7 in omega^2 and in each mass-normalised shape up to
    sign: the sparse LU's rounding (3.4e-9 measured in omega_1^2; 1.0e-8 in a shape at
    1280 DOFs, test_the_sparse_eigensolve_has_the_dense_modes_at_1280_dofs)."""
    import scipy.linalg

    import vbi.bridge.fe as fe

    model = bridge(method="fe", modes=16, elements=320).model
    free = model.free_dofs()
    K, M = model.stiffness()[free][:, free], model.mass()[free][:, free]

    standard = _mass_normalised(fe._lanczos_modes(K, M, 16), K, M)

    def refuse(*args, **kwargs):
        raise np.linalg.LinAlgError("not positive definite")

    monkeypatch.setattr(scipy.linalg, "cholesky_banded", refuse)
    shifted = _mass_normalised(fe._lanczos_modes(K, M, 16), K, M, standard[1])
    np.testing.assert_allclose(shifted[0], standard[0], rtol=1e-7)
    assert np.abs(shifted[1] - standard[1]).max() <= 1e-7 * np.abs(standard[1]).max()


def test_dense_assembly_has_the_sparse_entries_bit_for_bit():
    """The small models' dense K and M (BeamModel.stiffness/mass(dense=True), what eigh
    solves) hold exactly the entries of the sparse assembly (COO summed into CSR), on a
    two-span beam with a spring support, a damaged stretch and elements of two lengths."""
    model = bridge(spans=[40.0, 60.0], supports=["pinned", "pinned", "fixed"], method="fe",
                   springs=[dict(x=20.0, vertical=1e7, rotational=1e8)], modes=4,
                   damage=[dict(x=70.0, extent=4.0, severity=0.3)]).model
    assert np.unique(np.round(np.diff(model.nodes), 9)).size > 1
    assert len({s.x for s in model.supports}) == 4  # the spring is a support point
    for name in ("stiffness", "mass"):
        sparse, dense = getattr(model, name)().toarray(), getattr(model, name)(dense=True)
        assert dense.shape == sparse.shape and np.array_equal(dense, sparse)


@pytest.mark.parametrize("supports, equation", [
    (["fixed", "fixed"], fixed_fixed),
    (["fixed", "free"], fixed_free),
    (["free", "fixed"], fixed_free),
    (["fixed", "pinned"], fixed_pinned),
    (["pinned", "fixed"], fixed_pinned),
    (["pinned", "sliding"], pinned_sliding),
])
def test_single_span_frequencies_match_characteristic_equations(supports, equation):
    fe = bridge(L=40.0, supports=supports, modes=6, elements=200)
    np.testing.assert_allclose(fe.omega, omega(roots(equation, 6), 40.0), rtol=1e-6)


def test_two_equal_spans_alternate_pinned_and_fixed_pinned_frequencies():
    """Two equal spans: antisymmetric modes are each span's sine (lambda = k pi), symmetric
    ones the fixed-pinned span's (tan = tanh), alternating."""
    fe = bridge(spans=[30.0, 30.0], modes=8, elements=240)
    lam = np.sort(np.concatenate([roots(pinned_pinned, 4, lo=1), roots(fixed_pinned, 4)]))
    assert np.all(np.isclose(lam[0::2] / np.pi, np.arange(1, 5)))  # alternating
    np.testing.assert_allclose(fe.omega, omega(lam, 30.0), rtol=1e-6)


def test_three_equal_spans_frequencies_match_the_three_moment_equation():
    fe = bridge(spans=[30.0, 30.0, 30.0], supports=["pinned"] * 4, modes=9, elements=300)
    lam = np.sort(np.concatenate([roots(pinned_pinned, 3, lo=1), roots(three_spans(+1), 3),
                                  roots(three_spans(-1), 3)]))
    np.testing.assert_allclose(fe.omega, omega(lam, 30.0), rtol=1e-6)


def test_fine_meshes_keep_the_lowest_frequencies():
    """At 3200 elements K's rounding alone would shift omega_1 by about 1e-5 (eps over
    (k_1 h)^4); the element-wise Rayleigh quotient keeps it and omega_2 at 1e-9."""
    fe = bridge(method="fe", modes=2, elements=3200)
    np.testing.assert_allclose(fe.omega, omega([np.pi, 2 * np.pi], 100.0), rtol=1e-9)


# ---- statics -----------------------------------------------------------------------

P = 1e5  # N, downward


def _static(fe, a, x):
    return fe.model.static([(a, P)], x)


def test_static_simply_supported_point_load_matches_roark():
    """Roark 8.1 case 1e (b = L - a): y = -P b x (L^2 - b^2 - x^2) / (6 EI L) for x <= a,
    M = P b x / L, V = P b / L; mirrored for x > a. Exact on any mesh (7 or 640 elements)."""
    L, a = 100.0, 30.0
    b = L - a
    x = np.array([0.0, 10.0, 30.0, 55.0, 80.0, 100.0])
    y, M, V = _static(bridge(method="fe", modes=1, elements=7), a, x)
    np.testing.assert_allclose(_static(bridge(method="fe", modes=4, elements=640), a, x)[0],
                               y, rtol=1e-12, atol=1e-18)
    left = x <= a
    xr = L - x
    y_exact = np.where(left, -P * b * x * (L**2 - b**2 - x**2),
                       -P * a * xr * (L**2 - a**2 - xr**2)) / (6 * EI * L)
    np.testing.assert_allclose(y, y_exact, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(M, np.where(left, P * b * x / L, P * a * xr / L),
                               rtol=1e-9, atol=1e-6 * P)
    np.testing.assert_allclose(V, np.where(x < a, P * b / L, -P * a / L), rtol=1e-9)


def test_static_cantilever_point_load_matches_roark():
    """Roark 8.1 case 1a, fixed at 0, load at a: y = -P x^2 (3a - x) / (6 EI) for x <= a,
    -P a^2 (3x - a) / (6 EI) beyond; M = -P (a - x), V = P for x < a; zero beyond."""
    L, a = 40.0, 25.0
    fe = bridge(L=L, supports=["fixed", "free"], modes=1, elements=5)
    x = np.array([0.0, 10.0, 25.0, 32.0, 40.0])
    y, M, V = _static(fe, a, x)
    y_exact = np.where(x <= a, -P * x**2 * (3 * a - x), -P * a**2 * (3 * x - a)) / (6 * EI)
    np.testing.assert_allclose(y, y_exact, rtol=1e-9)
    np.testing.assert_allclose(M, np.where(x <= a, -P * (a - x), 0.0), rtol=1e-9,
                               atol=1e-6 * P)
    np.testing.assert_allclose(V, np.where(x < a, P, 0.0), rtol=1e-9, atol=1e-6 * P)


def test_static_fixed_fixed_point_load_matches_roark():
    """Roark 8.1 case 1d: M_A = -P a b^2 / L^2, R_A = P b^2 (3a + b) / L^3,
    y = -P b^2 x^2 (3 a L - (3a + b) x) / (6 EI L^3) for x <= a; under the load
    y = -P a^3 b^3 / (3 EI L^3), M = 2 P a^2 b^2 / L^3."""
    L, a = 40.0, 15.0
    b = L - a
    fe = bridge(L=L, supports=["fixed", "fixed"], modes=1, elements=6)
    x = np.array([0.0, 5.0, 15.0])
    y, M, _ = _static(fe, a, x)
    M_A, R_A = -P * a * b**2 / L**2, P * b**2 * (3 * a + b) / L**3
    y_exact = -P * b**2 * x**2 * (3 * a * L - (3 * a + b) * x) / (6 * EI * L**3)
    np.testing.assert_allclose(y, y_exact, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(M, M_A + R_A * x, rtol=1e-9)
    np.testing.assert_allclose(y[2], -P * a**3 * b**3 / (3 * EI * L**3), rtol=1e-9)
    np.testing.assert_allclose(M[2], 2 * P * a**2 * b**2 / L**3, rtol=1e-9)


def test_static_fixed_pinned_point_load_matches_superposition():
    """Propped cantilever (fixed at 0, pinned at L), load at a: the prop's reaction
    R = P a^2 (3L - a) / (2 L^3) (Roark 8.1 case 1c) makes the cantilever's tip
    deflection vanish; y = cantilever under P + cantilever under R at the tip
    (R x^2 (3L - x) / (6 EI)); M(x) = R (L - x) - P (a - x) for x <= a."""
    L, a = 40.0, 15.0
    R = P * a**2 * (3 * L - a) / (2 * L**3)
    fe = bridge(L=L, supports=["fixed", "pinned"], modes=1, elements=9)
    x = np.array([0.0, 7.0, 15.0, 30.0, 40.0])
    y, M, _ = _static(fe, a, x)
    y_exact = (np.where(x <= a, -P * x**2 * (3 * a - x), -P * a**2 * (3 * x - a))
               + R * x**2 * (3 * L - x)) / (6 * EI)
    np.testing.assert_allclose(y, y_exact, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(M, R * (L - x) - P * np.maximum(a - x, 0), rtol=1e-9,
                               atol=1e-6 * P)


def test_static_fixed_sliding_end_load():
    """Guided cantilever, load P at the sliding end: y(L) = -P L^3 / (12 EI),
    M(0) = -P L / 2, M(L) = +P L / 2 (Roark 8.1 case 1, w' = 0 at both ends)."""
    L = 40.0
    fe = bridge(L=L, supports=["fixed", "sliding"], modes=1, elements=4)
    y, M, V = _static(fe, L, [0.0, L])
    np.testing.assert_allclose(y[1], -P * L**3 / (12 * EI), rtol=1e-9)
    np.testing.assert_allclose(M, [-P * L / 2, P * L / 2], rtol=1e-9)


def test_static_two_spans_load_at_midspan_matches_aisc():
    """Two equal spans l, P at the middle of span 1 (AISC table 3-23 case 30):
    R_1 = 13 P / 32, M under the load = 13 P l / 64, M over the middle support = -3 P l / 32.
    Deflections by superposition on a simply supported beam of 2 l with the middle
    support's reaction R_2 = 11 P / 16 upward (Roark 8.1 case 1e)."""
    l = 30.0
    fe = bridge(spans=[l, l], modes=1, elements=8)
    x = np.array([10.0, l / 2, l, 45.0])
    y, M, _ = _static(fe, l / 2, x)
    np.testing.assert_allclose(M[1:3], [13 * P * l / 64, -3 * P * l / 32], rtol=1e-9)

    def ss(force, a, x, L=2 * l):
        b = L - a
        xr = L - x
        return np.where(x <= a, -force * b * x * (L**2 - b**2 - x**2),
                        -force * a * xr * (L**2 - a**2 - xr**2)) / (6 * EI * L)
    np.testing.assert_allclose(y, ss(P, l / 2, x) + ss(-11 * P / 16, l, x), rtol=1e-9,
                               atol=1e-15)
    np.testing.assert_allclose(y[2], 0.0, atol=1e-15)


def test_modal_static_deflection_converges_to_the_fe_solve():
    """The modal sum y_n = -sum_j phi_j(x) P phi_j(a) / omega_j^2 (the DAF's definition)
    approaches K u = F as n grows; on the simply supported beam its tail is bounded by
    sum_{j > n} 2 P L^3 / (EI pi^4 j^4) (the sine series of the exact solution)."""
    L, a, x = 100.0, 30.0, np.array([50.0])
    truth = None
    errors = []
    for n in (4, 16, 64):
        fe = bridge(method="fe", modes=n)
        truth = fe.model.static([(a, P)], x)[0] if truth is None else truth
        y = fe.static_deflection(x, [(a, P)])
        tail = sum(2 * P * L**3 / (EI * math.pi**4 * j**4) for j in range(n + 1, 100000))
        assert abs(y - truth)[0] <= tail + 1e-5 * abs(truth[0])
        errors.append(abs(y - truth)[0])
    assert errors[0] > errors[1] > errors[2]
    # continuous spans: no series bound, but deflection and moment converge too
    deflection, moment = [], []
    for n in (3, 12, 48):
        fe = bridge(spans=[30.0, 40.0, 30.0], modes=n)
        x = [15.0, 50.0, 85.0]
        y, M, _ = fe.model.static([(45.0, P)], x)
        deflection.append(np.abs(fe.static_deflection(x, [(45.0, P)]) - y).max())
        moment.append(np.abs(fe.static_moment(x, [(45.0, P)]) - M).max())
    assert deflection[0] > deflection[1] > deflection[2]
    assert moment[1] > moment[2]


def test_modal_static_deflection_of_the_sine_bridge_is_the_truncated_series():
    """Sine bridge: y_n(x) = -sum_{j<=n} 2 P L^3 sin(j pi a/L) sin(j pi x/L) / (EI pi^4 j^4)."""
    L, a = 100.0, 30.0
    sine = simply_supported(L, EI, RHO, 8)
    x = np.array([20.0, 50.0, 75.0])
    j = np.arange(1, 9)
    series = -(2 * P * L**3 / (EI * np.pi**4) * np.sin(j * np.pi * a / L) / j**4
               * np.sin(np.outer(x, j) * np.pi / L)).sum(axis=1)
    np.testing.assert_allclose(sine.static_deflection(x, [(a, P)]), series, rtol=1e-12)
    # loads off the bridge (the contacts before and after it) carry nothing
    np.testing.assert_array_equal(sine.static_deflection(x, [(a, P), (-1.0, P), (L, P),
                                                             (120.0, P)]),
                                  sine.static_deflection(x, [(a, P)]))


# ---- damage and springs against exact transfer matrices ---------------------------

#: per support kind: the components of z = (w, w', M, V) left free at the start, and
#: those that vanish at the end
_FREE_AT_START = {"pinned": (1, 3), "fixed": (2, 3), "free": (0, 1), "sliding": (0, 2)}
_ZERO_AT_END = {"pinned": (0, 2), "fixed": (0, 1), "free": (2, 3), "sliding": (1, 3)}


def exact_frequencies(segments, n, supports=("pinned", "pinned"), springs=(), top=60.0):
    """Exact frequencies (rad/s) of a beam of uniform segments [(length, EI, mu)] by
    transfer matrices of z = (w, w', M = EI w'', V = EI w''') (Pestel & Leckie, Matrix
    Methods in Elastomechanics, 1963): over a segment z(x) = F(beta x) z(0) with Krylov's
    functions S, T, U, V (beta^4 = omega^2 mu / EI); a spring (x, k_v, k_r) to ground
    adds the jumps dV = -k_v w (its upward force) and dM = +k_r w'. The end conditions
    give a 2 x 2 determinant in omega, whose sign changes brentq refines."""
    springs = sorted(springs)
    length = sum(s[0] for s in segments)

    def point(kv, kr):
        P = np.eye(4)
        P[3, 0], P[2, 1] = -kv, kr
        return P

    def field(dx, ei, mu, w):
        b = (w**2 * mu / ei) ** 0.25
        z = b * dx
        S, T, U, V = ((np.cosh(z) + np.cos(z)) / 2, (np.sinh(z) + np.sin(z)) / 2,
                      (np.cosh(z) - np.cos(z)) / 2, (np.sinh(z) - np.sin(z)) / 2)
        return np.array([[S, T / b, U / (ei * b**2), V / (ei * b**3)],
                         [b * V, S, T / (ei * b), U / (ei * b**2)],
                         [ei * b**2 * U, ei * b * V, S, T / b],
                         [ei * b**3 * T, ei * b**2 * U, b * V, S]])

    def determinant(w):
        Z = np.eye(4)[:, list(_FREE_AT_START[supports[0]])]
        x = 0.0
        for seg_length, ei, mu in segments:
            end = x + seg_length
            for sx, kv, kr in springs:
                if x <= sx < end or (sx == end == length):
                    Z = point(kv, kr) @ field(sx - x, ei, mu, w) @ Z
                    x = sx
            Z = field(end - x, ei, mu, w) @ Z
            x = end
        return np.linalg.det(Z[list(_ZERO_AT_END[supports[1]])])

    grid = np.linspace(0.01, top, 12000)
    values = [determinant(w) for w in grid]
    found = [brentq(determinant, a, b, xtol=1e-14, rtol=1e-15)
             for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True)
             if np.sign(fa) != np.sign(fb)]
    return np.array(found[:n])


def test_transfer_matrices_reproduce_uniform_beams():
    """The exact solver above against the characteristic equations (its own check)."""
    np.testing.assert_allclose(exact_frequencies([(100.0, EI, RHO)], 4),
                               omega(np.arange(1, 5) * np.pi, 100.0), rtol=1e-10)
    np.testing.assert_allclose(exact_frequencies([(40.0, EI, RHO)], 4, ("fixed", "free"), top=120),
                               omega(roots(fixed_free, 4), 40.0), rtol=1e-10)


def test_damaged_beam_frequencies_match_the_exact_stepped_beam():
    """EI (1 - 0.4) over 45-55 m of the paper's bridge: FE = exact stepped beam to 1e-6;
    the damage edges are element boundaries, so another mesh agrees too."""
    damage = [dict(x=50.0, extent=10.0, severity=0.4)]
    fe = bridge(method="fe", damage=damage, modes=5, elements=300)
    exact = exact_frequencies([(45.0, EI, RHO), (10.0, 0.6 * EI, RHO), (45.0, EI, RHO)], 5)
    healthy = simply_supported(100.0, EI, RHO, 5).omega
    np.testing.assert_allclose(fe.omega, exact, rtol=1e-6)
    assert np.all(fe.omega < healthy) and (1 - fe.omega[0] / healthy[0]) > 0.05
    other = bridge(damage=damage, modes=5, elements=433)  # method "auto" -> FE
    assert other.nodes.size != fe.nodes.size
    np.testing.assert_allclose(other.omega, fe.omega, rtol=1e-6)


def test_small_damage_matches_first_order_perturbation_and_zero_is_healthy():
    """Rayleigh's first-order perturbation: d(omega_j^2) = -s int_damage EI phi_j''^2 dx for
    EI -> EI (1 - s), with phi_j'' = -a k^2 sin(k x), a^2 = 2/(rho L). Severity 0 is the
    healthy beam itself."""
    L, x0, e, s = 100.0, 30.0, 4.0, 1e-3
    healthy = bridge(method="fe", modes=4, elements=200)
    damaged = bridge(method="fe", modes=4, elements=200,
                     damage=[dict(x=x0, extent=e, severity=s)])
    k = np.arange(1, 5) * np.pi / L
    lo, hi = x0 - e / 2, x0 + e / 2
    integral = (hi - lo) / 2 - (np.sin(2 * k * hi) - np.sin(2 * k * lo)) / (4 * k)
    predicted = -s * EI * (2 / (RHO * L)) * k**4 * integral
    np.testing.assert_allclose(damaged.omega**2 - healthy.omega**2, predicted, rtol=2e-3)
    zero = dict(x=x0, extent=e, severity=0.0)
    np.testing.assert_array_equal(
        bridge(method="fe", modes=4, elements=200, damage=[zero]).omega, healthy.omega)
    assert bridge(damage=[zero]).kind == "sine"


def test_stiff_midspan_spring_approaches_two_spans():
    """A vertical spring k at midspan: as k grows the frequencies tend to those of two
    equal spans (pinned-pinned-pinned), the error falling as 1/k."""
    exact = omega(np.sort(np.concatenate([roots(pinned_pinned, 2, lo=1),
                                          roots(fixed_pinned, 2)])), 50.0)
    errors = []
    for k in (1e6, 1e7):  # times 48 EI / L^3, the beam's own midspan stiffness
        spring = dict(x=50.0, vertical=k * 48 * EI / 100.0**3)
        fe = bridge(method="fe", modes=4, elements=200, springs=[spring])
        errors.append(np.abs(fe.omega / exact - 1).max())
    assert errors[1] < 1e-5 and errors[1] < errors[0] / 5


def test_stiff_rotational_spring_approaches_fixed():
    """A rotational spring k_r at the pinned end x = 0 tends to a fixed end as k_r grows."""
    exact = omega(roots(fixed_pinned, 4), 100.0)
    errors = []
    for k in (1e5, 1e6):  # times EI / L
        spring = dict(x=0.0, rotational=k * EI / 100.0)
        fe = bridge(method="fe", modes=4, elements=200, springs=[spring])
        errors.append(np.abs(fe.omega / exact - 1).max())
    assert errors[1] < 1e-5 and errors[1] < errors[0] / 5


@pytest.mark.parametrize("supports, springs", [
    # a free-free beam on two bearings: bounce and pitch on them, then bending
    (["free", "free"], [(0.0, 100.0, 0.0), (100.0, 100.0, 0.0)]),
    # a pinned beam with a rotational spring at one end and a vertical one inside
    (["pinned", "pinned"], [(0.0, 0.0, 10.0), (30.0, 1000.0, 0.0)]),
    # a cantilever propped by a spring at its tip
    (["fixed", "free"], [(100.0, 50.0, 0.0)]),
])
def test_springs_match_exact_transfer_matrices(supports, springs):
    """Springs (k_v in EI/L^3, k_r in EI/L) against the exact solution, to 1e-6."""
    L = 100.0
    springs = [(x, kv * EI / L**3, kr * EI / L) for x, kv, kr in springs]
    fe = bridge(supports=supports, modes=5, elements=300,
                springs=[dict(x=x, vertical=kv, rotational=kr) for x, kv, kr in springs])
    exact = exact_frequencies([(L, EI, RHO)], 5, supports, springs)
    np.testing.assert_allclose(fe.omega, exact, rtol=1e-6)
