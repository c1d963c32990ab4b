"""ModalBridge: the kernel layout and its reference, shapes, integrals, responses, damping.

Truths: the closed-form sine beam (phi_j = sqrt(2/(rho L)) sin(j pi x/L)), the consistent
mass matrix of the FE model (an independent route to int mu phi_j phi_k dx), the
Hermite element's polynomial degree, and the damping definitions of the [bridge] section.
"""

from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np
import pytest

from vbi.bridge import from_config, shapes_from_array, simply_supported

EI, RHO, L = 3.6018e10, 2e4, 100.0


@pytest.fixture(scope="module")
def sine():
    return simply_supported(L, EI, RHO, 5)


@pytest.fixture(scope="module")
def table():
    """Three continuous spans with a damaged zone and a heavier middle span."""
    return from_config(NS(spans=[30.0, 40.0, 30.0], modes=6,
                          sections=[dict(start=30.0, end=70.0, rho=2.5e4)],
                          damage=[dict(x=20.0, extent=3.0, severity=0.3)]))


def test_kernel_array_layout(sine, table):
    """[L, n, m, amplitude, omega^2 (n), c (n), nodes (m), table (m * 2 * n)],
    table[(i * 2 + v) * n + j] = phi_j(x_i) (v = 0) or phi_j'(x_i) (v = 1)."""
    a = sine.kernel_array()
    n = 5
    assert a.dtype == np.float64 and a.size == 4 + 2 * n
    assert list(a[:4]) == [L, n, 0, np.sqrt(2 / (RHO * L))]
    np.testing.assert_array_equal(a[4:4 + n], sine.omega**2)
    np.testing.assert_array_equal(a[4 + n:], sine.damping)
    a = table.kernel_array()
    n, m = 6, table.nodes.size
    assert a.size == 4 + 2 * n + m + 2 * m * n and list(a[:4]) == [table.length, n, m, 0]
    np.testing.assert_array_equal(a[4 + 2 * n:4 + 2 * n + m], table.nodes)
    t = a[4 + 2 * n + m:]
    for i in (0, 7, m - 1):
        for j in range(n):
            assert t[(i * 2 + 0) * n + j] == table.shapes[i, j]
            assert t[(i * 2 + 1) * n + j] == table.slopes[i, j]


@pytest.mark.parametrize("kind", ["sine", "table"])
def test_shapes_from_array_equal_shape(kind, sine, table):
    """The kernel's reference arithmetic = shape(), on and between nodes and up to one
    element beyond each end; further out the table is clamped there (finite)."""
    bridge = sine if kind == "sine" else table
    h0, h1 = np.diff(table.nodes)[[0, -1]]
    x = np.concatenate([np.linspace(-h0, L + h1, 3001), table.nodes])
    phi, dphi, d2phi = shapes_from_array(bridge.kernel_array(), x)
    for d, value in enumerate((phi, dphi, d2phi)):
        np.testing.assert_allclose(value, bridge.shape(x, d), rtol=0,
                                   atol=1e-12 * np.abs(bridge.shape(x, d)).max())
    if kind == "table":
        far = shapes_from_array(bridge.kernel_array(), [-50.0, 1e9])[0]
        np.testing.assert_array_equal(far, bridge.shape([-h0, L + h1]))


def test_sine_shapes_are_the_closed_form(sine):
    x = np.linspace(0, L, 101)
    k = np.arange(1, 6) * np.pi / L
    a = np.sqrt(2 / (RHO * L))
    np.testing.assert_allclose(sine.omega**2, EI * k**4 / RHO, rtol=1e-14)
    for d, f in enumerate((np.sin, np.cos, lambda t: -np.sin(t), lambda t: -np.cos(t))):
        np.testing.assert_allclose(sine.shape(x, d), a * k**d * f(np.outer(x, k)),
                                   rtol=1e-13, atol=1e-13 * a * k[-1] ** d)
    # the stored sample is the same function
    np.testing.assert_allclose(sine.shapes, sine.shape(sine.nodes), atol=1e-18)


def test_table_shapes_are_the_elements_cubics(table):
    """Between nodes the shapes are cubic Hermite: phi''' constant and phi'' linear within
    each element, phi and phi' continuous at the nodes (phi'' may jump)."""
    x0, x1 = table.nodes[10], table.nodes[11]
    inside = np.linspace(x0, x1, 7)[1:-1]
    d3 = table.shape(inside, 3)
    np.testing.assert_allclose(d3, np.broadcast_to(d3[0], d3.shape), rtol=1e-9)
    d2 = table.shape(inside, 2)
    np.testing.assert_allclose(np.diff(d2, 2, axis=0), 0, atol=1e-9 * np.abs(d2).max())
    eps = 1e-9
    for d in (0, 1):
        left, right = table.shape([x1 - eps], d), table.shape([x1 + eps], d)
        np.testing.assert_allclose(left, right, atol=1e-6 * np.abs(table.shape(table.nodes,
                                                                               d)).max())
        np.testing.assert_allclose(table.shape(table.nodes, d),
                                   table.shapes if d == 0 else table.slopes, atol=1e-20)


def test_table_shapes_are_mass_normalised_and_orthogonal(table):
    """int mu phi_j phi_k dx by quadrature of the Hermite shapes = delta_jk, and the same
    integral as phi^T M phi with the FE consistent mass matrix (M_e = mu h / 420 [...])."""
    G = table.integrals()
    np.testing.assert_allclose(G, np.eye(6), atol=1e-10)
    model = table.model
    full = np.zeros((2 * model.nodes.size, 6))
    full[0::2], full[1::2] = table.shapes, table.slopes
    ones = model.mass(np.ones(model.elements))
    np.testing.assert_allclose(table.integrals(lambda x: np.ones_like(x)),
                               full.T @ (ones @ full), rtol=1e-10, atol=1e-16)


def test_square_integrals_are_the_diagonal_of_the_integrals(sine, table):
    """ModalBridge.square_integrals = diag(integrals) (the same quadrature) for the sine and
    the table bridge, mass-weighted and with another weight."""
    for b in (sine, table):
        for weight in (None, lambda x: np.ones_like(x), lambda x: 1.0 + x / L):
            np.testing.assert_allclose(b.square_integrals(weight), np.diag(b.integrals(weight)),
                                       rtol=1e-13)
    np.testing.assert_array_equal(sine.square_integrals(), np.ones(5))


def test_responses_from_modal_coordinates(sine):
    """y = sum phi_j q_j; M = EI y'' (sagging +: a downward sine bulge has M > 0);
    V = dM/dx; histories (T, n) give (T, len(x))."""
    x = np.array([25.0, 50.0])
    k, a = np.pi / L, np.sqrt(2 / (RHO * L))
    q = np.zeros((3, 5))
    q[:, 0] = [-1.0, 0.0, 2.0]
    np.testing.assert_allclose(sine.deflection(x, q), np.outer(q[:, 0], a * np.sin(k * x)))
    M = sine.moment(x, q)
    np.testing.assert_allclose(M, np.outer(q[:, 0], -EI * a * k**2 * np.sin(k * x)))
    assert M[0, 1] > 0 and sine.deflection(x, q)[0, 1] < 0
    np.testing.assert_allclose(sine.shear(x, q), np.outer(q[:, 0], -EI * a * k**3 * np.cos(k * x)),
                               atol=1e-9)
    assert sine.velocity(x, q).shape == sine.acceleration(x, q).shape == (3, 2)


def test_shear_is_the_derivative_of_the_moment(table):
    """V = dM/dx, checked by central differences inside an element (M is linear there)."""
    q = np.linspace(1.0, -0.5, 6)
    x = 0.5 * (table.nodes[40] + table.nodes[41])
    dx = 1e-3 * (table.nodes[41] - table.nodes[40])
    dM = (table.moment([x + dx], q) - table.moment([x - dx], q)) / (2 * dx)
    np.testing.assert_allclose(table.shear([x], q), dM, rtol=1e-7)


def test_max_shape_square(sine, table):
    """Sine: n 2/(rho L) bounds sum phi_j^2 and sum phi_j'^2 peaks at x = 0,
    sum (j pi/L)^2 2/(rho L). Table: at least the maximum of a dense sampling (1000 per
    element) and within its 1 % margin of it."""
    dense = np.linspace(0, L, 200001)
    shape_max, slope_max = sine.max_shape_square()
    assert shape_max >= np.sum(sine.shape(dense) ** 2, axis=1).max()
    np.testing.assert_allclose(slope_max, np.sum(sine.shape([0.0], 1) ** 2), rtol=1e-14)
    s = np.linspace(0, 1, 1001)
    dense = (table.nodes[:-1, None] + np.diff(table.nodes)[:, None] * s).ravel()
    for d, bound in enumerate(table.max_shape_square()):
        true = np.sum(table.shape(dense, d) ** 2, axis=1).max()
        assert true <= bound <= 1.011 * true


def test_damping_rules():
    """viscous: c_j = c int phi_j^2 dx = c / rho for uniform mass; modal: 2 zeta_j omega_j;
    rayleigh: alpha + beta omega_j^2; zero allowed."""
    for method in ("analytic", "fe"):
        b = from_config(NS(method=method, c=1750.0))
        np.testing.assert_allclose(b.damping, 1750.0 / RHO, rtol=1e-10)
        assert b.damping_ratios[0] == pytest.approx(0.0330, abs=5e-5)  # README: 3.3 %
    b = from_config(NS(damping="modal", zeta=[0.01, 0.02, 0.03, 0.04]))
    np.testing.assert_allclose(b.damping, 2 * np.array([0.01, 0.02, 0.03, 0.04]) * b.omega)
    np.testing.assert_allclose(b.damping_ratios, [0.01, 0.02, 0.03, 0.04])
    b = from_config(NS(damping="modal", zeta=0.05, spans=[40.0, 40.0]))
    np.testing.assert_allclose(b.damping_ratios, 0.05)
    b = from_config(NS(damping="rayleigh", alpha=0.1, beta=1e-3, spans=[40.0, 40.0]))
    np.testing.assert_allclose(b.damping, 0.1 + 1e-3 * b.omega**2)
    assert np.all(from_config(NS(c=0.0)).damping == 0)


def test_viscous_damping_with_varying_mass_is_c_times_int_phi_squared(table):
    """c_j = c int phi_j^2 dx (the diagonal; with mu varying the off-diagonal terms are
    dropped): against phi^T M_1 phi, M_1 the consistent mass of unit mass per length."""
    b = from_config(NS(spans=[30.0, 40.0, 30.0], modes=6, c=1000.0,
                       sections=[dict(start=30.0, end=70.0, rho=2.5e4)],
                       damage=[dict(x=20.0, extent=3.0, severity=0.3)]))
    model = b.model
    full = np.zeros((2 * model.nodes.size, 6))
    full[0::2], full[1::2] = b.shapes, b.slopes
    unit = np.einsum("ij,ij->j", full, model.mass(np.ones(model.elements)) @ full)
    np.testing.assert_allclose(b.damping, 1000.0 * unit, rtol=1e-10)
    assert np.all(b.damping < 1000.0 / RHO) and np.all(b.damping > 1000.0 / 2.5e4)
