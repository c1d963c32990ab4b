"""Lagrange's equations with a Rayleigh dissipation function (paper eq. 5).

For every generalized coordinate q_j with speed q_j':

    d/dt(dT/dq_j') - dT/dq_j + dV/dq_j + dR/dq_j' = Q_j

Coordinates, speeds and the time-varying inputs (contact flags, mode shapes at the
contact points, road height, vehicle speed) are plain SymPy symbols; their time
derivatives are given by a table of rates, so the chain rule is explicit:
d/dt f(s_1, s_2, ...) = sum_k df/ds_k * rate(s_k).
"""

from __future__ import annotations

import random

import sympy as sp

#: a coefficient is factored (fewer operations, readable equations) when its numerator and
#: denominator have at most this many terms; a larger one (the static sag of a vehicle on
#: many axles, say 40 to 90 terms) is left as the quotient of two expanded polynomials:
#: factoring it costs seconds each and gains nothing at run time, where parameter-only
#: terms are computed once per run
FACTOR_TERMS = 32


def time_derivative(expr: sp.Expr, rates: dict[sp.Symbol, sp.Expr]) -> sp.Expr:
    """Total time derivative of `expr` by the chain rule over the symbols in `rates`."""
    free = expr.free_symbols
    return sp.Add(*[sp.diff(expr, s) * rate for s, rate in rates.items() if s in free])


def lagrange_equations(
    kinetic: sp.Expr,
    potential: sp.Expr,
    dissipation: sp.Expr,
    coordinates: list[sp.Symbol],
    speeds: list[sp.Symbol],
    rates: dict[sp.Symbol, sp.Expr],
    forces: list[sp.Expr] | None = None,
) -> list[sp.Expr]:
    """Residuals E_j of eq. (5); the equations of motion are E_j = 0."""
    forces = forces or [sp.S.Zero] * len(coordinates)
    residuals = []
    for q, qd, Q in zip(coordinates, speeds, forces, strict=True):
        momentum = sp.diff(kinetic, qd)
        residuals.append(
            time_derivative(momentum, rates)
            - sp.diff(kinetic, q)
            + sp.diff(potential, q)
            + sp.diff(dissipation, qd)
            - Q
        )
    return residuals


def linear_form(residuals, accelerations, speeds, coordinates):
    """Split residuals linear in (x'', x', x) into M x'' + C x' + K x - F.

    Returns (M, C, K, F) as SymPy matrices; raises ValueError if a residual is not
    linear in the states (the kernel template integrates linear systems, eq. 8).
    """
    E = sp.Matrix(residuals)
    M = E.jacobian(accelerations)
    C = E.jacobian(speeds)
    K = E.jacobian(coordinates)
    states = list(accelerations) + list(speeds) + list(coordinates)
    F = -E.xreplace({s: sp.S.Zero for s in states})  # symbols -> 0: as subs, 700x faster
    check = (M * sp.Matrix(accelerations) + C * sp.Matrix(speeds) + K * sp.Matrix(coordinates)
             - F - E)
    if any(sp.expand(c) != 0 for c in check):
        raise ValueError("equations of motion are not linear in the states")
    return M, C, K, F


def static_equilibrium(potential, coordinates, at_rest: dict) -> dict:
    """Coordinates q* with dV/dq = 0 when the inputs take the values `at_rest`.

    With gravity in V this is the sag of the vehicle on a rigid, smooth road; shifting
    q -> q* + q measures the coordinates from static equilibrium (paper eq. 3).
    """
    if not coordinates:
        return {}
    gradient = sp.Matrix([sp.diff(potential, q).subs(at_rest) for q in coordinates])
    stiffness = gradient.jacobian(coordinates)
    load = -gradient.xreplace({q: sp.S.Zero for q in coordinates})
    solutions = sp.linsolve((stiffness, load), coordinates)
    if len(solutions) != 1:
        raise ValueError("the potential has no unique static equilibrium")
    (solution,) = solutions
    if any(s.free_symbols & set(coordinates) for s in solution):
        raise ValueError("the potential has no unique static equilibrium")
    return {q: simplify_coefficient(s) for q, s in zip(coordinates, solution, strict=True)}


def shift_to_equilibrium(residual, static: dict, states, inputs) -> sp.Expr:
    """E(q* + q) written as (terms in the states) + simplified input-only terms.

    The residuals are affine in the states, so the shift q -> q* + q adds
    sum_q dE/dq q* to the state-free part E0(inputs) and changes nothing else. Each
    coefficient of E0 is simplified, so that the weight cancels against the static
    spring forces exactly (leaving e.g. f_s1 Lambda_1 phi_i(xi_1) in eq. 7). The terms
    are grouped with each q* a placeholder, then q* is put into each coefficient alone:
    the sags are never expanded into the whole residual.
    """
    residual = sp.expand(residual)
    slopes = {s: sp.diff(residual, s) for s in states}
    if any(slope.free_symbols & set(states) for slope in slopes.values()):
        raise ValueError("equations of motion are not linear in the states")
    dynamic = sp.Add(*[slope * s for s, slope in slopes.items()])
    free = residual.xreplace({s: sp.S.Zero for s in states})
    sags = {q: sp.Dummy(f"{q}_static") for q in static}
    free += sp.Add(*[slopes[q] * sags[q] for q in static])
    return dynamic + group_terms(free, inputs, {sags[q]: v for q, v in static.items()})


def group_terms(expr, symbols, given: dict | None = None) -> sp.Expr:
    """expr as a sum of monomials in `symbols`, each with a simplified coefficient
    (`given`: placeholders in the coefficients and their values, put in before)."""
    given = given or {}
    expr = sp.expand(expr)
    free = expr.free_symbols  # a property computed afresh on every access
    symbols = [s for s in symbols if s in free]
    if not symbols:
        return simplify_coefficient(expr.xreplace(given))
    poly = sp.Poly(expr, *symbols)
    return sp.Add(*[
        simplify_coefficient(coef.xreplace(given))
        * sp.Mul(*[s**e for s, e in zip(symbols, powers, strict=True)])
        for powers, coef in poly.terms()])


#: simplify_coefficient's results, and each result as its own (coefficients are grouped
#: again by the kernels' and the equations' code: the same large ones come back)
_SIMPLIFIED: dict = {}


def simplify_coefficient(expr) -> sp.Expr:
    """expr over a common denominator with the common factors cancelled, and factored
    when it is small (FACTOR_TERMS); zero when it vanishes identically."""
    if expr in _SIMPLIFIED:
        return _SIMPLIFIED[expr]
    if vanishes(expr):
        simplified = sp.S.Zero
    else:
        simplified = sp.cancel(expr)
        numerator, denominator = (sp.expand(part) for part in sp.fraction(simplified))
        if max(len(sp.Add.make_args(numerator)), len(sp.Add.make_args(denominator))) \
                <= FACTOR_TERMS:
            simplified = sp.factor(simplified)
    _SIMPLIFIED[expr] = _SIMPLIFIED[simplified] = simplified
    return simplified


def vanishes(expr, points: int = 2) -> bool:
    """True if the rational function `expr` is identically zero, by exact evaluation at
    random rational points (a non-zero rational function of degree d vanishes at a
    random point of a set of N values with probability at most d / N, Schwartz-Zippel;
    here N ~ 1e12, two points). False when not sure (a pole at the point); the caller
    then simplifies symbolically, which also finds zero."""
    symbols = sorted(expr.free_symbols, key=str)
    if not symbols:
        return expr == 0
    rng = random.Random(len(symbols))
    for _ in range(points):
        point = {s: sp.Rational(rng.randint(1, 10**6), rng.randint(1, 10**6)) for s in symbols}
        value = expr.xreplace(point)
        if not value.is_Rational or value != 0:
            return False
    return True


def spring_dampers(potential, dissipation, coordinates, speeds) -> list:
    """The vehicle's spring-dampers, read off its energies: [(force, elongation)] with
    force = k l(q) + c l(q') for each term k l^2 / 2 of V and c l'^2 / 2 of R whose l is
    linear in the coordinates (its constant, an unstretched length, dropped), a spring
    and a dashpot on the same l (up to sign) made one link; a lone dashpot has k = 0.

    A link's generalized force is -force dl/dq: the kernels evaluate each link's force
    once and load the coordinates with it, as a hand-written code does, instead of the
    expanded rows of M^-1 K and M^-1 C (the generated code's form stays an identity:
    whatever is not a link stays in the rest of each row)."""
    to_coordinates = dict(zip(speeds, coordinates, strict=True))
    to_speeds = dict(zip(coordinates, speeds, strict=True))

    def squares(expr, symbols):
        found = []
        for term in sp.Add.make_args(sp.expand(expr, multinomial=False, power_base=False,
                                               power_exp=False, log=False)):
            powers = [f for f in sp.Mul.make_args(term)
                      if f.is_Pow and f.exp == 2 and f.base.free_symbols & set(symbols)]
            if len(powers) != 1:
                continue
            base, coefficient = powers[0].base, term / powers[0]
            if coefficient.free_symbols & set(symbols):
                continue
            base = sp.expand(base)
            homogeneous = base - base.xreplace({s: sp.S.Zero for s in symbols})
            if any(sp.diff(homogeneous, s).free_symbols & set(symbols) for s in symbols):
                continue  # not linear
            found.append((2 * coefficient, homogeneous))
        return found

    springs = squares(potential, coordinates)
    dashpots = [(c, m.xreplace(to_coordinates)) for c, m in squares(dissipation, speeds)]
    links = []
    for k, elongation in springs:
        damping = sp.S.Zero
        for i, (c, m) in enumerate(dashpots):
            if sp.expand(m - elongation) == 0 or sp.expand(m + elongation) == 0:
                damping = c
                del dashpots[i]
                break
        links.append((k, damping, elongation))
    links += [(sp.S.Zero, c, m) for c, m in dashpots]
    return [(k * e + c * e.xreplace(to_speeds), e) for k, c, e in links]
