"""The generated Numba kernels against sympy.lambdify of the derived matrices.

Oracle: x'' = M^-1 (F - C x' - K x) from the explicit-mode derivation (n = 1 and 3),
with every tyre's state gamma_k (on the road or flying: the airborne terms added),
evaluated by lambdify with the bridge's modal data (omega_j^2, c_j and the mode shapes at
the contacts from vbi.bridge's numpy evaluation, on the analytic span and on a two-span
finite-element bridge) and the road values r(xi_k), r'(xi_k) taken from the kernel's
road_at on a random (nonzero) road table.

Tolerance: component i must agree to 1e-12 times the magnitude of its terms,
scale_i = sum_j |M^-1|_ij sum_terms |term| over the monomials of the expanded
residual (C x' + K x - F)_j at the sample: rounding in either evaluation is a few
ulps of the largest term, whatever cancellation happens between terms.
"""

from __future__ import annotations

import functools
import importlib.util

import numpy as np
import pytest
import sympy as sp

from vbi.bridge import from_config
from vbi.bridge.modal import shapes_from_array
from vbi.kernels import available_models, load, parameter_array

#: (model, surface velocity) of every generated kernel of the library
KERNELS = [(m, option) for m in available_models() for option in ("total", "partial")
           if option == "total" or importlib.util.find_spec(f"vbi.generated.{m}_partial")]
SAMPLES = 24  # samples with the contacts anywhere, after one per combination of flags
#: a damping for the random draws where a model's default is zero (N s/m)
NOMINAL_DAMPING = 1e3
RTOL = 1e-12

BRIDGES = {"analytic": dict(L=100.0),
           "two spans (FE)": dict(spans=[40.0, 60.0], supports=["pinned", "pinned", "fixed"])}


def bridge(name, n, values):
    """(ModalBridge, kernel array) of a test bridge with n modes and the sample's EI, rho."""
    b = from_config(dict(BRIDGES[name], EI=values["EI"], rho=values["rho"], c=values["c"],
                         modes=n))
    return b, b.kernel_array()


def term_magnitude(expr):
    """sum |term| over the monomials of expr (a symbolic expression)."""
    return sp.Add(*[sp.Abs(t) for t in sp.Add.make_args(sp.expand(expr))])


@functools.cache
def oracle(derivation, model, n, surface_velocity):
    """Numeric functions of the symbol values: (M, C, K, F, scales, outputs, output scales)."""
    derived = derivation(model, n, surface_velocity)
    from vbi.derivation.lagrange import linear_form

    airborne = [sp.Symbol(f"airborne_{k}", real=True) for k in range(1, len(derived.airborne) + 1)]
    residuals = [e + sum(a * terms[j] for a, terms in zip(airborne, derived.airborne, strict=True))
                 for j, e in enumerate(derived.residuals)]
    M, C, K, F = linear_form(residuals, derived.accelerations, derived.speeds,
                             derived.coordinates)
    states = sp.Matrix(derived.speeds), sp.Matrix(derived.coordinates)
    rest = C * states[0] + K * states[1] - F
    gammas = [sp.Symbol(f"gamma_{k}", real=True) for k in range(1, len(airborne) + 1)]
    outputs = [e * g if name.startswith("tyre_force") else e for (name, e), g in
               zip(derived.outputs.items(), gammas + [1] * len(derived.outputs), strict=False)]
    exprs = [M, C, K, F, [term_magnitude(e) for e in rest], outputs,
             [term_magnitude(e) for e in outputs]]
    symbols = sorted(set().union(*(sp.sympify(e).free_symbols for e in
                                   [M, C, K, F, *exprs[4], *outputs])), key=str)
    fn = sp.lambdify(symbols, exprs, "numpy")
    names = [s.name for s in symbols]
    return lambda values: fn(*[values[name] for name in names]), list(derived.outputs)


def random_parameters(kernel, rng, paper):
    """The paper's bridge (Section 3: EI, rho, c) and the model's defaults (a nominal
    damping where the default is zero) times random factors in [0.5, 2]; random motion."""
    base = dict(paper)
    for name, default, unit, *_ in kernel.MODEL_PARAMETERS:
        base[name] = default if default or unit != "N s/m" else NOMINAL_DAMPING
    values = {name: base[name] * rng.uniform(0.5, 2.0) for name in
              (*kernel.PARAMETER_NAMES, "EI", "rho", "c") if name in base}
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


def symbol_values(kernel, b, t, state, values, road, flags, contact, positions):
    """Values of every symbol of the derivation at one instant."""
    n = b.n_modes
    out = dict(values)
    out.update(u_dot=values["v"] + values["a"] * t, u_ddot=values["a"])
    for j in range(1, n + 1):
        out[f"omega2_{j}"] = b.omega[j - 1] ** 2
        out[f"damping_{j}"] = b.damping[j - 1]
    for k, xi in enumerate(positions, start=1):
        out[f"Lambda_{k}"] = flags[k - 1]
        out[f"gamma_{k}"] = contact[k - 1]
        out[f"airborne_{k}"] = 1.0 - contact[k - 1]
        out[f"r_{k}"], out[f"dr_{k}"], out[f"ddr_{k}"] = kernel.road_curvature_at(road, xi)
        phi, dphi, ddphi = (b.shape([xi], d)[0] for d in (0, 1, 2))
        for j in range(1, n + 1):
            out[f"phi_{j}_{k}"] = phi[j - 1]
            out[f"dphi_{j}_{k}"] = dphi[j - 1]
            out[f"ddphi_{j}_{k}"] = ddphi[j - 1]
    for name, value in zip(kernel.state_names(n), state, strict=True):
        out[name] = value
    for name in kernel.state_names(n)[:state.size // 2]:  # replaced by the solved ones
        out.setdefault(f"{name}_ddot", 0.0)
    return out


def compare(evaluate, kernel, b, array, t, state, values, road, flags, contact):
    """(kernel's dX/dt, oracle's x'', scale of x'')."""
    params = parameter_array(kernel, values)
    positions = [kernel.contact_position(t, params, k) for k in range(kernel.N_CONTACTS)]
    M, C, K, F, sizes, _, _ = evaluate(symbol_values(kernel, b, t, state, values, road, flags,
                                                     contact, positions))
    nq = state.size // 2
    M, C, K, F = (np.array(m, dtype=float) for m in (M, C, K, F))
    x, xd = state[:nq], state[nq:]
    accel = np.linalg.solve(M, F.ravel() - C @ xd - K @ x)
    scale = np.abs(np.linalg.inv(M)) @ np.array(sizes, dtype=float)
    dxdt = np.empty_like(state)
    kernel.rhs(t, state, params, array, road, flags, contact, dxdt)
    return dxdt, accel, scale


@pytest.mark.parametrize("bridge_name", BRIDGES)
@pytest.mark.parametrize("n", [1, 3])
@pytest.mark.parametrize("model,surface_velocity", KERNELS)
def test_rhs_matches_lambdify(derivation, paper, model, surface_velocity, n, bridge_name):
    kernel = load(model, surface_velocity)
    evaluate, output_names = oracle(derivation, model, n, surface_velocity)
    rng = np.random.default_rng(1000 * n + len(model) + len(surface_velocity) + len(bridge_name))
    nq = kernel.N_VEHICLE + n
    combos = 2**kernel.N_CONTACTS
    seen = set()
    for s in range(combos + SAMPLES):
        values = random_parameters(kernel, rng, paper)
        b, array = bridge(bridge_name, n, values)
        L = b.length
        t = rng.uniform(0.0, 2.0)
        # the reference point u(t): first with every contact on the span (one sample per
        # combination of flags), then anywhere, so that contacts straddle the supports
        offsets = [kernel.contact_position(0.0, parameter_array(kernel, dict(values, u0=0.0)),
                                           k) for k in range(kernel.N_CONTACTS)]
        if s < combos:
            target = rng.uniform(-min(offsets) + 0.01 * L, L - max(offsets) - 0.01 * L)
        else:
            target = rng.uniform(-0.1 * L, 1.1 * L)
        values["u0"] = target - values["v"] * t - 0.5 * values["a"] * t * t
        params = parameter_array(kernel, values)
        positions = [kernel.contact_position(t, params, k) for k in range(kernel.N_CONTACTS)]
        on = [0.0 < xi < L for xi in positions]
        # every flag combination in turn; Lambda_k = 1 only where contact k is on the span;
        # tyres on the road or flying at random
        flags = np.array([float((s % combos) >> k & 1 and on[k])
                          for k in range(kernel.N_CONTACTS)])
        contact = rng.integers(0, 2, kernel.N_CONTACTS).astype(float) if s % 3 else \
            np.ones(kernel.N_CONTACTS)
        seen.add(tuple(flags))
        state = np.concatenate([rng.normal(0.0, 1e-2, nq), rng.normal(0.0, 1e-1, nq)])
        road = random_road(L, rng)
        dxdt, accel, scale = compare(evaluate, kernel, b, array, t, state, values, road, flags,
                                     contact)
        assert np.array_equal(dxdt[:nq], state[nq:])
        relative = np.abs(dxdt[nq:] - accel) / scale
        assert relative.max() <= RTOL, (s, flags, contact, relative)
        # outputs: contact forces (lambdified Derived.outputs, times gamma for a tyre)
        out = np.empty(len(kernel.OUTPUT_NAMES))
        kernel.outputs(t, state, params, array, road, flags, contact, out)
        at = symbol_values(kernel, b, t, state, values, road, flags, contact, positions)
        # a moving mass's contact force holds the accelerations (the solved ones)
        at.update({f"{name}_ddot": a for name, a in zip(kernel.state_names(n)[:nq], accel,
                                                         strict=True)})
        *_, forces, sizes = evaluate(at)
        for name, want, size in zip(output_names, forces, sizes, strict=True):
            got = out[kernel.OUTPUT_NAMES.index(name)]
            assert abs(got - want) <= RTOL * size, (name, got, want)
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
    values = dict(random_parameters(kernel, np.random.default_rng(5), paper), b1=1.25,
                  b2=1.5, a=0.0)
    b, array = bridge("analytic", n, values)
    # binary-exact numbers put the contact exactly on the support at t = 0
    values["u0"] = b.length - values["b1"] if support == "exit" else values["b2"]
    params = parameter_array(kernel, values)
    k = 0 if support == "exit" else 1
    assert kernel.contact_position(0.0, params, k) == (b.length if support == "exit" else 0.0)
    rng = np.random.default_rng(7)
    state = np.concatenate([rng.normal(0.0, 1e-2, 6 + n), rng.normal(0.0, 1e-1, 6 + n)])
    road = random_road(b.length, rng)
    dxdt, accel, scale = compare(evaluate, kernel, b, array, 0.0, state, values, road,
                                 np.array([1.0, 1.0]), np.ones(2))
    relative = np.abs(dxdt[6 + n:] - accel) / scale
    worst = int(np.argmax(relative))
    assert relative.max() <= RTOL, f"{kernel.state_names(n)[worst]}'': {relative[worst]:.3g}"


@pytest.mark.parametrize("bridge_name", BRIDGES)
def test_shape_at_matches_the_bridge_for_64_modes(bridge_name):
    """The kernel's shape_at (the angle-addition recurrence of the analytic span, or the
    Hermite table of the finite elements) vs vbi.bridge's numpy evaluation and its
    reference `shapes_from_array`, n = 64 modes, including the supports and a little
    beyond them."""
    kernel = load("half_car")
    rng = np.random.default_rng(11)
    n = 64
    b, array = bridge(bridge_name, n, dict(EI=3.6e10, rho=2e4, c=0.0))
    L = b.length
    xs = np.concatenate([rng.uniform(0.0, L, 40), [0.0, 1e-9 * L, 0.5 * L, L * (1 - 1e-9), L,
                                                    -1e-9 * L, L * (1 + 1e-9)]])
    scale = np.abs(b.shape(np.linspace(0, L, 2001))).max(axis=0)
    slope_scale = np.abs(b.shape(np.linspace(0, L, 2001), 1)).max(axis=0)
    for x in xs:
        phi, dphi = np.empty(n), np.empty(n)
        kernel.shape_at(x, array, phi, dphi)
        want, dwant, _ = shapes_from_array(array, np.array([x]))
        assert np.all(np.abs(phi - want[0]) <= 1e-12 * scale), x
        assert np.all(np.abs(dphi - dwant[0]) <= 1e-12 * slope_scale), x
        if 0 <= x <= L:
            assert np.all(np.abs(phi - b.shape([x])[0]) <= 1e-12 * scale), x


@pytest.mark.parametrize("module", ["half_car", "quarter_car", "traffic"])
def test_sincos_agrees_with_libm(module):
    """The kernels' _sincos (fdlibm's reduction and polynomials, derivation/templates/
    trig.py.j2) against numpy's sin and cos (libm): within 2^-52 absolute for |x| < 1e6
    (random, and within 1e-9 of multiples of pi/2), within 1 ulp relative for |x| < pi/4
    where nothing is reduced, and exactly sin 0 = 0, cos 0 = 1."""
    import numba

    sincos = importlib.import_module(f"vbi.generated.{module}")._sincos

    @numba.njit
    def evaluate(x, s, c):
        for i in range(x.size):
            s[i], c[i] = sincos(x[i])

    rng = np.random.default_rng(5)
    quarter = np.arange(-4000, 4001) * (np.pi / 2)
    groups = {"|x| < 10": rng.uniform(-10, 10, 200_000),
              "|x| < 1e6": rng.uniform(-1e6, 1e6, 200_000),
              "near k pi/2": quarter + rng.uniform(-1e-9, 1e-9, quarter.size),
              "|x| < pi/4": rng.uniform(-np.pi / 4, np.pi / 4, 200_000)}
    for name, x in groups.items():
        s, c = np.empty_like(x), np.empty_like(x)
        evaluate(x, s, c)
        if name == "|x| < pi/4":
            assert np.all(np.abs(s - np.sin(x)) <= np.spacing(np.abs(np.sin(x)))), name
            assert np.all(np.abs(c - np.cos(x)) <= np.spacing(np.abs(np.cos(x)))), name
        else:
            assert np.abs(s - np.sin(x)).max() <= 2.0**-52, name
            assert np.abs(c - np.cos(x)).max() <= 2.0**-52, name
    s, c = np.empty(1), np.empty(1)
    evaluate(np.zeros(1), s, c)
    assert (s[0], c[0]) == (0.0, 1.0)
