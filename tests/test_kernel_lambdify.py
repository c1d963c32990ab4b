"""The generated Numba kernels against sympy.lambdify of the derived matrices.

Oracle: x'' = M^-1 (F - C x' - K x) from Derived.matrices() of the explicit-mode
derivation (n = 1 and 3), evaluated by lambdify with the mode shapes at the contacts
from phi_j(x) = sqrt(2/L) sin(j pi x / L) (beam.mode_shape) and the road values
r(xi_k), r'(xi_k) taken from the kernel's road_at on a random (nonzero) road table.

Tolerance: component i must agree to 1e-12 times the magnitude of its terms,
scale_i = sum_j |M^-1|_ij sum_terms |term| over the monomials of the expanded
residual (C x' + K x - F)_j at the sample: rounding in either evaluation is a few
ulps of the largest term, whatever cancellation happens between terms.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp

from vbi.derivation import beam
from vbi.kernels import load, parameter_array

KERNELS = [("half_car", "total"), ("half_car", "partial"), ("moving_force", "total")]
SAMPLES = 24
RTOL = 1e-12

shape = sp.lambdify((beam.mode, beam.x, beam.L), beam.mode_shape(beam.mode), "numpy")
slope = sp.lambdify((beam.mode, beam.x, beam.L), sp.diff(beam.mode_shape(beam.mode), beam.x),
                    "numpy")


def term_magnitude(expr):
    """sum |term| over the monomials of expr (a symbolic expression)."""
    return sp.Add(*[sp.Abs(t) for t in sp.Add.make_args(sp.expand(expr))])


@functools.cache
def oracle(derivation, model, n, surface_velocity):
    """Numeric functions of the symbol values: (M, C, K, F, scales, outputs, output scales)."""
    derived = derivation(model, n, surface_velocity)
    M, C, K, F = derived.matrices()
    states = sp.Matrix(derived.speeds), sp.Matrix(derived.coordinates)
    rest = C * states[0] + K * states[1] - F
    outputs = list(derived.outputs.values())
    exprs = [M, C, K, F, [term_magnitude(e) for e in rest], outputs,
             [term_magnitude(e) for e in outputs]]
    symbols = sorted(set().union(*(sp.sympify(e).free_symbols for e in
                                   [M, C, K, F, *exprs[4], *outputs])), key=str)
    fn = sp.lambdify(symbols, exprs, "numpy")
    names = [s.name for s in symbols]
    return lambda values: fn(*[values[name] for name in names]), list(derived.outputs)


def random_parameters(kernel, rng, paper):
    """Section 3 values times random factors in [0.5, 2]; random motion."""
    base = dict(paper, P=1e5)
    values = {name: base[name] * rng.uniform(0.5, 2.0) for name in kernel.PARAMETER_NAMES
              if name in base}
    values.update(v=rng.uniform(5.0, 40.0), a=rng.uniform(-2.0, 2.0), u0=0.0)
    return values


def random_road(L, rng, h=0.25):
    """Road table [x0, h, r0, r'0, ...] with random heights (m) and slopes, over the bridge."""
    x0 = -0.5 * L - 10.0
    points = int((2.0 * L + 20.0) / h) + 1
    table = np.empty(2 + 2 * points)
    table[0], table[1] = x0, h
    table[2::2] = rng.normal(0.0, 5e-3, points)
    table[3::2] = rng.normal(0.0, 5e-2, points)
    return table


def symbol_values(kernel, n, t, state, values, road, flags, positions):
    """Values of every symbol of the derivation at one instant."""
    L = values["L"]
    out = dict(values)
    out.update(u_dot=values["v"] + values["a"] * t, u_ddot=values["a"])
    for k, xi in enumerate(positions, start=1):
        out[f"Lambda_{k}"] = flags[k - 1]
        out[f"r_{k}"], out[f"dr_{k}"] = kernel.road_at(road, xi)
        for j in range(1, n + 1):
            out[f"phi_{j}_{k}"] = shape(j, xi, L)
            out[f"dphi_{j}_{k}"] = slope(j, xi, L)
    for name, value in zip(kernel.state_names(n), state, strict=True):
        out[name] = value
    return out


def compare(evaluate, kernel, n, t, state, values, road, flags):
    """(kernel's dX/dt, oracle's x'', scale of x'')."""
    params = parameter_array(kernel, values)
    positions = [kernel.contact_position(t, params, k) for k in range(kernel.N_CONTACTS)]
    M, C, K, F, sizes, _, _ = evaluate(symbol_values(kernel, n, t, state, values, road, flags,
                                                     positions))
    nq = state.size // 2
    M, C, K, F = (np.array(m, dtype=float) for m in (M, C, K, F))
    x, xd = state[:nq], state[nq:]
    accel = np.linalg.solve(M, F.ravel() - C @ xd - K @ x)
    scale = np.abs(np.linalg.inv(M)) @ np.array(sizes, dtype=float)
    dxdt = np.empty_like(state)
    kernel.rhs(t, state, params, road, flags, dxdt)
    return dxdt, accel, scale


@pytest.mark.parametrize("n", [1, 3])
@pytest.mark.parametrize("model,surface_velocity", KERNELS)
def test_rhs_matches_lambdify(derivation, paper, model, surface_velocity, n):
    kernel = load(model, surface_velocity)
    evaluate, output_names = oracle(derivation, model, n, surface_velocity)
    rng = np.random.default_rng(1000 * n + len(model) + len(surface_velocity))
    nq = kernel.N_VEHICLE + n
    combos = 2**kernel.N_CONTACTS
    seen = set()
    for s in range(SAMPLES):
        values = random_parameters(kernel, rng, paper)
        L = values["L"]
        t = rng.uniform(0.0, 2.0)
        target = rng.uniform(-0.1 * L, 1.1 * L)  # reference point, so contacts straddle
        values["u0"] = target - values["v"] * t - 0.5 * values["a"] * t * t
        params = parameter_array(kernel, values)
        positions = [kernel.contact_position(t, params, k) for k in range(kernel.N_CONTACTS)]
        on = [0.0 < xi < L for xi in positions]
        # every flag combination in turn; Lambda_k = 1 only where contact k is on the span
        flags = np.array([float((s % combos) >> k & 1 and on[k])
                          for k in range(kernel.N_CONTACTS)])
        seen.add(tuple(flags))
        state = np.concatenate([rng.normal(0.0, 1e-2, nq), rng.normal(0.0, 1e-1, nq)])
        road = random_road(L, rng)
        dxdt, accel, scale = compare(evaluate, kernel, n, t, state, values, road, flags)
        assert np.array_equal(dxdt[:nq], state[nq:])
        relative = np.abs(dxdt[nq:] - accel) / scale
        assert relative.max() <= RTOL, (s, flags, relative)
        # outputs: contact forces (lambdified Derived.outputs) and the midspan deflection
        out = np.empty(len(kernel.OUTPUT_NAMES))
        kernel.outputs(t, state, params, road, flags, out)
        *_, forces, sizes = evaluate(symbol_values(kernel, n, t, state, values, road, flags,
                                                   positions))
        for name, want, size in zip(output_names, forces, sizes, strict=True):
            got = out[kernel.OUTPUT_NAMES.index(name)]
            assert abs(got - want) <= RTOL * size, (name, got, want)
        modes = state[kernel.N_VEHICLE:nq]
        midspan = [shape(j, 0.5 * L, L) * modes[j - 1] for j in range(1, n + 1)]
        got = out[kernel.OUTPUT_NAMES.index("midspan_deflection")]
        assert abs(got - sum(midspan)) <= RTOL * sum(np.abs(midspan))
    assert len(seen) == combos  # every combination of flags was exercised


@pytest.mark.parametrize("surface_velocity", ["total", "partial"])
@pytest.mark.parametrize("support", ["entry", "exit"])
def test_rhs_keeps_the_slope_at_the_supports(derivation, paper, support, surface_velocity):
    """RK4 takes Lambda_k from each step's midpoint and evaluates its last stage at the
    step's end, where a contact sits exactly on a support (xi = 0 or L) with
    Lambda_k = 1. On that segment the equations are continuous up to its end, so the
    stage must see the one-sided limit phi_j'(0+) = sqrt(2/L) j pi / L (or at L-), i.e.
    the convective damping c_tk Lambda_k u' y_x(xi_k) of eq. (10); dropping it there
    makes the whole RK4 scheme first order (see test_rk4_converges_with_order_4)."""
    n = 3
    kernel = load("half_car", surface_velocity)
    evaluate, _ = oracle(derivation, "half_car", n, surface_velocity)
    values = dict(random_parameters(kernel, np.random.default_rng(5), paper), L=100.0, b1=1.25,
                  b2=1.5, a=0.0)
    # binary-exact numbers put the contact exactly on the support at t = 0
    values["u0"] = values["L"] - values["b1"] if support == "exit" else values["b2"]
    params = parameter_array(kernel, values)
    k = 0 if support == "exit" else 1
    assert kernel.contact_position(0.0, params, k) == (values["L"] if support == "exit" else 0.0)
    rng = np.random.default_rng(7)
    state = np.concatenate([rng.normal(0.0, 1e-2, 6 + n), rng.normal(0.0, 1e-1, 6 + n)])
    road = random_road(values["L"], rng)
    dxdt, accel, scale = compare(evaluate, kernel, n, 0.0, state, values, road,
                                 np.array([1.0, 1.0]))
    relative = np.abs(dxdt[6 + n:] - accel) / scale
    worst = int(np.argmax(relative))
    assert relative.max() <= RTOL, f"{kernel.state_names(n)[worst]}'': {relative[worst]:.3g}"


def test_shape_at_matches_numpy_for_64_modes():
    """The angle-addition recurrence of shape_at vs numpy sin/cos, n = 64 modes."""
    kernel = load("half_car")
    rng = np.random.default_rng(11)
    n = 64
    j = np.arange(1, n + 1)
    for L in (37.0, 100.0, 250.0):
        xs = np.concatenate([rng.uniform(0.0, L, 40), [1e-9 * L, 0.5 * L, L * (1 - 1e-9)]])
        for x in xs:
            phi, dphi = np.empty(n), np.empty(n)
            kernel.shape_at(x, L, phi, dphi)
            amplitude = np.sqrt(2.0 / L)
            want = amplitude * np.sin(j * np.pi * x / L)
            dwant = amplitude * j * np.pi / L * np.cos(j * np.pi * x / L)
            assert np.all(np.abs(phi - want) <= 1e-12 * amplitude)
            assert np.all(np.abs(dphi - dwant) <= 1e-12 * amplitude * j * np.pi / L)
