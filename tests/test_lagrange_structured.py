"""The derivation's structured steps (derivation/lagrange.py, system.py) against the plain
SymPy operations they replace: the same rational functions, found without expanding the
static sags into whole residuals or inverting a coupled mass matrix by nested LU.

Truth here is SymPy's own cancel/solve on small systems, and exact rational evaluation.
"""

from __future__ import annotations

import sympy as sp

from vbi.derivation.lagrange import (
    FACTOR_TERMS,
    group_terms,
    shift_to_equilibrium,
    simplify_coefficient,
    spring_dampers,
    static_equilibrium,
    vanishes,
)
from vbi.derivation.system import inverse_mass

a, b, c, d, k1, k2, k3, m, g, w, x = sp.symbols("a b c d k1 k2 k3 m g w x", positive=True)


def test_vanishes_finds_identically_zero_rational_functions_only():
    zero = (a + b) ** 2 / (c + d) - (a ** 2 + 2 * a * b + b ** 2) / (c + d)
    assert vanishes(zero) and vanishes(sp.S.Zero)
    assert simplify_coefficient(zero) == 0
    # a non-zero function that vanishes on a thin set (a = b) is not zero
    assert not vanishes((a - b) / (c + d))
    assert not vanishes(a * b - b * a + 1e-30 * c)
    assert not vanishes(sp.S(3))


def test_simplify_coefficient_is_cancel_factored_when_small_and_the_same_function():
    small = (a * c + a * d) / (b * c + b * d)
    assert simplify_coefficient(small) == sp.factor(sp.cancel(small)) == a / b
    # a numerator of more than FACTOR_TERMS terms stays a quotient of expanded polynomials
    n = FACTOR_TERMS + 1
    symbols = sp.symbols(f"s0:{n}", positive=True)
    big = sp.Add(*[s * (a + b) for s in symbols]) / (a ** 2 - b ** 2)
    out = simplify_coefficient(big)
    assert vanishes(out - big)
    assert sp.denom(out) == a - b and len(sp.Add.make_args(sp.expand(sp.numer(out)))) == n
    assert simplify_coefficient(out) == out  # idempotent


def test_static_equilibrium_of_a_beam_on_three_springs():
    """A rigid bar (bounce y at x = 0, pitch t) on springs k1, k2, k3 at x = -a, 0, b,
    weight m g at x = d: the solve equals SymPy's solve of K q = f."""
    y, t = sp.symbols("y t")
    V = (k1 * (y - a * t) ** 2 + k2 * y ** 2 + k3 * (y + b * t) ** 2) / 2 + m * g * (y + d * t)
    static = static_equilibrium(V, [y, t], {})
    truth = sp.solve([sp.diff(V, y), sp.diff(V, t)], [y, t])
    for q in (y, t):
        assert vanishes(static[q] - truth[q])


def test_shift_to_equilibrium_equals_the_expanded_shift():
    """E(q* + q) with the sags as placeholders equals the plain substitution, and the
    weight cancels exactly: no constant term is left (the vehicle row at rest)."""
    y, yd, ydd, r = sp.symbols("y y_dot y_ddot r_1")
    q_star = -m * g / (k1 + k2)
    residual = m * ydd + (k1 + k2) * y - k1 * r * w + m * g
    shifted = shift_to_equilibrium(residual, {y: q_star}, [ydd, yd, y], [r, w])
    plain = sp.expand(residual.subs(y, y + q_star))
    assert vanishes(shifted - plain)
    assert shifted.subs({y: 0, ydd: 0, r: 0}) == 0
    assert shifted == m * ydd + (k1 + k2) * y - k1 * r * w
    # and a modal-like row: the static load appears as a coefficient of its own
    modal = x + k1 * w * (y - r)
    shifted = shift_to_equilibrium(modal, {y: q_star}, [x, y], [r, w])
    assert sp.expand(shifted - (x + k1 * w * y - k1 * r * w)) == \
        group_terms(k1 * w * q_star, [w])


def test_inverse_mass_block_by_block():
    """An articulated vehicle's mass matrix: a coupled 3 x 3 block of bodies and diagonal
    axles; M M^-1 = I exactly."""
    M = sp.Matrix([[a + b, 0, -b * c, 0], [0, m, 0, 0], [-b * c, 0, d + b * c ** 2, b * x],
                   [0, 0, b * x, k1 + b * x ** 2]])
    inverse = inverse_mass(M)
    assert inverse[1, 1] == 1 / m and inverse[0, 1] == inverse[1, 3] == 0
    product = M * inverse
    for i in range(4):
        for j in range(4):
            assert vanishes(product[i, j] - (1 if i == j else 0))


def test_solved_accelerations_with_inverse_mass_placeholders(derivation):
    """The kernels' grouping keeps M^-1's entries as placeholders (codegen's `inverse`): put
    back, each acceleration is the plain M^-1 (rest) exactly (exact rational evaluation of
    the difference), on the tractor (y_1, theta1, theta2 coupled); a diagonal M gets none."""
    derived = derivation("tractor_semitrailer", "generic")
    inverse = {}
    held = derived.solved_accelerations(placeholders=inverse)
    plain = derived.solved_accelerations()
    assert len(inverse) == 9 + 5  # the 3 x 3 block of the bodies, 1 / m_tj of each axle
    assert all(not (value.free_symbols & set(inverse)) for value in inverse.values())
    for row, (h, p) in enumerate(zip(held, plain, strict=True)):
        assert vanishes(h.xreplace(inverse) - p), row
    quarter = {}
    derivation("quarter_car", "generic").solved_accelerations(placeholders=quarter)
    assert quarter == {}


def test_hoist_parameters_lifts_every_parameter_only_subexpression_and_keeps_the_value():
    """derivation.codegen.hoist_parameters: substituting its constants back (in reverse
    order of definition) gives the original expressions exactly; what stays in a hoisted
    expression has no compound subexpression of the parameters alone; each constant is
    computed from the parameters and the constants defined before it."""
    from vbi.derivation.codegen import hoist_parameters

    y, z = sp.symbols("y z")  # the state (not parameters)
    parameters = (a, b, c, d, k1, k2, k3, m, g)
    exprs = [k1 * k2 * x + (m + a) * y / (b * c) - 3 * z + k1 * k2 + g,
             x * y * k1 * k2 + sp.sqrt(k3) * (x + m * g) ** 2,
             -k1 * x + 2 * y, k1 * x, (a + b) / (x + c * d)]
    hoisted, constants = hoist_parameters(exprs, parameters, "term_")
    defined = set(parameters)
    for symbol, value in constants:
        assert value.free_symbols <= defined, (symbol, value)
        defined.add(symbol)

    def compound_of_parameters(e):
        """subexpressions of the parameters alone that are not one symbol: a compound
        node, or two or more factors (terms) of one product (sum) with a parameter"""
        found = []
        for s in sp.preorder_traversal(e):
            if not s.is_Atom and s.free_symbols and s.free_symbols <= set(parameters):
                found.append(s)
            elif s.is_Add or s.is_Mul:
                own = [t for t in s.args if t.free_symbols <= set(parameters)]
                if len(own) > 1 and any(t.free_symbols for t in own):
                    found.append(s)
        return found

    for e in hoisted:
        assert not compound_of_parameters(e), e
    back = list(hoisted)
    for symbol, value in reversed(constants):
        back = [h.xreplace({symbol: value}) for h in back]
    for original, restored in zip(exprs, back, strict=True):
        assert sp.simplify(original - restored) == 0
    # k1*k2 is one constant wherever it stands; a single parameter stays itself
    assert hoisted[3] == k1 * x
    assert len({v for _, v in constants if v == k1 * k2}) <= 1
    # no parameters: nothing is hoisted
    assert hoist_parameters(exprs, (), "term_") == (exprs, [])


def test_spring_dampers_are_the_squares_of_linear_elongations_and_their_loads_are_the_energys():
    """V = k1 (x - y)^2 / 2 + k2 (y + a)^2 / 2 + g m x + k3 x^2 y^2, R = c1 (y' - x')^2 / 2
    + c (x')^2 / 2: three links, k1 (x - y) + c1 (x' - y') (spring and dashpot on one
    elongation up to sign), k2 y (the unstretched length a dropped) and the lone dashpot
    c x'; not the quartic term. Their loads sum_j force_j dl_j/dq are dV/dq + dR/dq' less
    what is not a link (gravity, the quartic, the constant k2 a), exactly."""
    X, Y, Xd, Yd = sp.symbols("X Y Xd Yd", real=True)
    c1 = sp.Symbol("c1", positive=True)
    V = k1 * (X - Y) ** 2 / 2 + k2 * (Y + a) ** 2 / 2 + g * m * X + k3 * X ** 2 * Y ** 2
    R = c1 * (Yd - Xd) ** 2 / 2 + c * Xd ** 2 / 2
    links = spring_dampers(V, R, [X, Y], [Xd, Yd])
    forces = {sp.expand(e): sp.expand(f) for f, e in links}
    assert forces == {X - Y: sp.expand(k1 * (X - Y) + c1 * (Xd - Yd)), Y: k2 * Y, X: c * Xd}
    for q, qd in ((X, Xd), (Y, Yd)):
        loads = sum(f * sp.diff(e, q) for f, e in links)
        rest = sp.diff(V, q) + sp.diff(R, qd) - loads
        assert sp.expand(rest - sp.diff(g * m * X + k3 * X ** 2 * Y ** 2 + k2 * a * Y, q)) == 0
