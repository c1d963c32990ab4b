"""Vehicle + bridge + road: derive the coupled equations of motion of a model.

    M x'' + C(t) x' + K(t) x = F(t)        (hence x' = A(t) x + f(t), paper eq. 8)

The bridge is modal data (beam.py): mass-normalised modes with frequencies omega_j,
damping c_j and shapes phi_j at the contacts. The road surface under contact k is
w_k = Lambda_k y(xi_k, t) + r(xi_k) (eq. 9), with
xi_k = u(t) + offset_k. Its velocity is the total derivative (eq. 10, default)

    w_k' = Lambda_k (dy/dt + u' dy/dx) + u' r'(xi_k)

or, with surface_velocity="partial", the form of Appendix A.5 that drops the beam's
convective term u' dy/dx (notes, erratum 3). The time-varying inputs stay named
symbols: Lambda_k, phi_i(xi_k), phi_i'(xi_k), omega_i^2, c_i, r(xi_k), r'(xi_k), u'(t),
u''(t), and gamma_k (tyre k on the road).
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import sympy as sp

from . import beam as beam_module
from . import guards
from .lagrange import (
    lagrange_equations,
    linear_form,
    shift_to_equilibrium,
    simplify_coefficient,
    static_equilibrium,
    time_derivative,
)
from .model import Model, Surface
from .notation import symbol, u_ddot, u_dot

SURFACE_VELOCITY = ("total", "partial")

# Parameters the engine adds to every model: the motion u(t) = u0 + v t + a t^2 / 2 of
# the reference point (contacts sit at fixed offsets). The bridge is not a parameter: it
# is modal data (beam.py), read by the kernels from their `bridge` array.
u0, v, a = (symbol(n, n) for n in ("u0", "v", "a"))
MOTION_PARAMETERS = (u0, v, a)
ENGINE_UNITS = {"u0": "m", "v": "m/s", "a": "m/s^2"}


def road_symbols(k):
    """r(xi_k), r'(xi_k), r''(xi_k)."""
    return (symbol(f"r_{k}", rf"r(\xi_{{{k}}})"),
            symbol(f"dr_{k}", rf"r'(\xi_{{{k}}})"),
            symbol(f"ddr_{k}", rf"r''(\xi_{{{k}}})"))


def contact_symbols(k):
    """gamma_k (1 while tyre k touches the road) and airborne_k = 1 - gamma_k."""
    return (symbol(f"gamma_{k}", rf"\gamma_{{{k}}}"),
            symbol(f"airborne_{k}", rf"(1 - \gamma_{{{k}}})"))


def tyre_energies(tyre, surface, gamma):
    """(V, R) of a tyre: gamma k (q - w)^2 / 2 and gamma c (q' - w')^2 / 2."""
    q, qd = tyre.coordinate[0], tyre.coordinate[1]
    return (gamma * tyre.stiffness * (q - surface.height) ** 2 / 2,
            gamma * tyre.damping * (qd - surface.velocity) ** 2 / 2)


def tyre_force(tyre, surface, gamma):
    """gamma [k (w - q) + c (w' - q')]: the tyre's compression force on the road, N."""
    q, qd = tyre.coordinate[0], tyre.coordinate[1]
    return gamma * (tyre.stiffness * (surface.height - q)
                    + tyre.damping * (surface.velocity - qd))


def contact_force_names(model) -> list[str]:
    """tyre_force_k for a tyre contact, contact_force_k for a direct one (k from 1)."""
    return [f"{'tyre' if c.tyre else 'contact'}_force_{k}"
            for k, c in enumerate(model.contacts, start=1)]


@dataclass
class Derived:
    """The equations of motion of a model on the bridge."""

    model: Model
    modes: object  # int n, or "generic"
    surface_velocity: str
    beam: beam_module.Beam
    coordinates: list  # vehicle DOFs, then modal coordinates
    speeds: list
    accelerations: list
    residuals: list  # E_j = 0, eq. (5), vehicle DOFs measured from static equilibrium,
    #                  every tyre on the road
    airborne: list  # [contact k][j]: E_j + sum_k airborne_k airborne[k][j] = 0 when tyre k
    #                 flies (airborne_k = 1 - gamma_k = 1): what its forces take away
    mass: sp.Matrix
    static: dict  # vehicle DOF -> its static equilibrium (sag) on a rigid road
    surfaces: list
    outputs: dict  # contact forces (contact_force_names order), then the model's own outputs
    rest: dict  # inputs and states at rest (rigid, smooth road, no motion)
    timings: dict = field(default_factory=dict)

    @property
    def n_vehicle(self) -> int:
        return len(self.model.coordinates)

    @property
    def contact_forces(self) -> list[str]:
        """Names of the outputs that are the contact forces, one per contact."""
        return contact_force_names(self.model)

    @property
    def parameters(self) -> tuple:
        """Kernel parameter order: motion, then the model's own."""
        return MOTION_PARAMETERS + tuple(self.model.parameters)

    def matrices(self):
        """(M, C, K, F) of M x'' + C x' + K x = F (explicit modes only)."""
        if self.modes == "generic":
            raise ValueError("matrices need explicit modes: derive(model, modes=n)")
        return linear_form(self.residuals, self.accelerations, self.speeds, self.coordinates)

    def solved_accelerations(self, residuals=None, placeholders: dict | None = None) -> list:
        """x'' = -M^-1 (rest of the residuals), M constant and block diagonal.

        residuals: other right-hand sides with the same mass matrix (default: the
        equations of motion), e.g. an airborne correction (whose solution is then the
        change of x'' it makes). placeholders: a dict that receives {symbol: entry} of
        M^-1 where M is not diagonal, the symbols standing for the entries in x'' (for
        group_terms' `given`: the entries are not expanded into the residuals)."""
        zero = {s: sp.S.Zero for s in self.accelerations}
        rest = sp.Matrix([e.xreplace(zero) for e in (residuals or self.residuals)])
        nv = self.n_vehicle
        M = self.mass
        if M[:nv, :nv].is_diagonal():
            return [-rest[r] / M[r, r] for r in range(M.rows)]
        inverse = inverse_mass(M[:nv, :nv])
        if placeholders is not None:
            entries = {(r, col): sp.Dummy(f"inverse_mass_{r}_{col}") for r in range(nv)
                       for col in range(nv) if inverse[r, col] != 0}
            placeholders.update({s: inverse[rc] for rc, s in entries.items()})
            inverse = sp.Matrix(nv, nv, lambda r, col: entries.get((r, col), 0))
        vehicle = [-sp.Add(*[inverse[r, col] * rest[col] for col in range(nv)
                             if inverse[r, col] != 0]) for r in range(nv)]
        return vehicle + [-rest[r] / M[r, r] for r in range(nv, M.rows)]


def inverse_mass(M: sp.Matrix) -> sp.Matrix:
    """M^-1 block by block (the groups of DOFs M couples), each entry simplified: an
    articulated vehicle couples a few body DOFs, not its axles."""
    inverse = sp.zeros(*M.shape)
    for block in M.connected_components():
        block_inverse = M.extract(block, block).inv(method="ADJ")
        for i, r in enumerate(block):
            for j, col in enumerate(block):
                inverse[r, col] = simplify_coefficient(block_inverse[i, j])
    return inverse


#: a derivation is a pure function of (model, modes, surface_velocity): one per process
@functools.cache
def derive(model: Model, modes="generic", surface_velocity: str = "total") -> Derived:
    """Apply Lagrange's equations to the model on the modal beam.

    modes: "generic" (one representative mode i, for the kernels) or n (modes 1..n).
    """
    if surface_velocity not in SURFACE_VELOCITY:
        raise ValueError(f"surface_velocity: {surface_velocity!r} is not one of "
                         f"{', '.join(SURFACE_VELOCITY)}")
    guards.check_names(model)
    timings = {}
    start = time.perf_counter()
    nc = len(model.contact_offsets)
    bm = beam_module.generic(nc) if modes == "generic" else beam_module.explicit(int(modes), nc)

    vehicle_q = [c[0] for c in model.coordinates]
    vehicle_qd = [c[1] for c in model.coordinates]
    vehicle_qdd = [c[2] for c in model.coordinates]
    rates = dict(zip(vehicle_q + vehicle_qd, vehicle_qd + vehicle_qdd, strict=True))
    rates.update(bm.rates)
    rates[u_dot] = u_ddot

    surfaces, at_rest = [], {}
    for k, contact in enumerate(bm.contacts, start=1):
        r, dr, ddr = road_symbols(k)
        road_rates = {r: dr * u_dot, dr: ddr * u_dot}
        chosen = contact.total_rates if surface_velocity == "total" else contact.partial_rates
        height = contact.flag * contact.deflection + r
        velocity = sp.expand(time_derivative(height, {**rates, **chosen, **road_rates}))
        acceleration = time_derivative(velocity, {**rates, **chosen, **road_rates})
        surfaces.append(Surface(height, velocity, sp.expand(acceleration)))
        rates.update(contact.total_rates)
        rates.update(road_rates)
        at_rest.update({r: 0, dr: 0, ddr: 0})
    # the bridge at rest: modal coordinates and the remainders of the generic form
    at_rest.update({s: 0 for s in bm.coordinates + bm.speeds})
    at_rest.update({s: 0 for s in bm.restore})

    T_v, V_v, R_v = model.energies(surfaces)
    T, V, R = T_v + bm.kinetic, V_v + bm.potential, R_v + bm.dissipation
    gammas, airborne = zip(*(contact_symbols(k) for k in range(1, nc + 1)), strict=True)
    direct = model.contact_forces(surfaces) if model.contact_forces else [None] * nc
    contact_forces = []
    for contact, surface, gamma, force in zip(model.contacts, surfaces, gammas, direct,
                                              strict=True):
        if contact.tyre is None:
            if force is None:
                raise ValueError(f"{model.name}: contact {contact.label!r} has no tyre, so "
                                 "contact_forces must give its force")
            contact_forces.append(sp.sympify(force))
            continue
        V_t, R_t = tyre_energies(contact.tyre, surface, gamma)
        V, R = V + V_t, R + R_t
        contact_forces.append(tyre_force(contact.tyre, surface, gamma))
    at_rest.update({gamma: 1 for gamma in gammas})

    guards.check_linear(model, vehicle_q, [sp.diff(V, q) for q in vehicle_q],
                        vehicle_q + vehicle_qd)
    static = static_equilibrium(V, vehicle_q, at_rest)
    timings["energies"] = time.perf_counter() - start

    coordinates = vehicle_q + bm.coordinates
    speeds = vehicle_qd + bm.speeds
    accelerations = vehicle_qdd + bm.accelerations
    residuals = lagrange_equations(T, V, R, coordinates, speeds, rates)
    states = accelerations + speeds + coordinates
    guards.check_linear(model, coordinates, residuals, states)
    outputs = dict(zip(contact_force_names(model), contact_forces, strict=True))
    outputs.update(model.outputs(surfaces) if model.outputs else {})
    if bm.restore:  # generic form: the remainders become the contact sums
        residuals = [e.subs(bm.restore) for e in residuals]
        outputs = {n: e.subs(bm.restore) for n, e in outputs.items()}
        surfaces = [Surface(*(sp.expand(e.subs(bm.restore)) for e in
                              (s.height, s.velocity, s.acceleration))) for s in surfaces]
    # measure the vehicle DOFs from static equilibrium on a rigid, smooth road
    inputs = sorted(set().union(*(e.free_symbols for e in residuals + list(outputs.values())))
                    - set(states) - set(model.parameters), key=str)
    # with every tyre on the road (gamma_k = 1), then what a flying tyre k takes away:
    # the residuals are affine in gamma_k, E = E(1) + (gamma_k - 1) dE/dgamma_k
    on_road = {gamma: 1 for gamma in gammas}
    airborne_terms = [[-shift_to_equilibrium(sp.diff(e, gamma), static, states, inputs)
                       for e in residuals] for gamma in gammas]
    residuals = [shift_to_equilibrium(e.subs(on_road), static, states, inputs)
                 for e in residuals]
    outputs = {n: shift_to_equilibrium(e.subs(on_road), static, states, inputs)
               for n, e in outputs.items()}
    mass = sp.Matrix(residuals).jacobian(accelerations)
    guards.check_mass(model, mass, coordinates, speeds, len(vehicle_q))
    timings["lagrange"] = time.perf_counter() - start - timings["energies"]

    rest = dict(at_rest)
    rest.update({s: 0 for s in coordinates + speeds + accelerations})
    for syms in bm.sums.values():
        rest.update({s: 0 for s in syms})
    return Derived(model, modes, surface_velocity, bm, coordinates, speeds, accelerations,
                   residuals, airborne_terms, mass, static, surfaces, outputs, rest, timings)


def on_a_given_surface(model: Model) -> dict:
    """The vehicle's equations with the surface under each contact a given signal W_k(t)
    (every tyre on the road, vehicle DOFs from static equilibrium on W = 0):

        M p'' + C p' + K p = B W + D W' + E W''

    Returns {"M", "C", "K", "B", "D", "E"} as SymPy matrices (E is non-zero only for a mass
    riding on the surface). For drive-by monitoring: from a vehicle's measured response,
    B W + D W' + E W'' is known, so the contact-point response W follows (vbi.scan)."""
    from .equations import surface_symbols

    nc = len(model.contacts)
    surfaces = [surface_symbols(k) for k in range(1, nc + 1)]
    T, V, R = model.energies(surfaces)
    for contact, surface in zip(model.contacts, surfaces, strict=True):
        if contact.tyre is not None:
            V_t, R_t = tyre_energies(contact.tyre, surface, 1)
            V, R = V + V_t, R + R_t
    q = [c[0] for c in model.coordinates]
    qd = [c[1] for c in model.coordinates]
    qdd = [c[2] for c in model.coordinates]
    rates = dict(zip(q + qd, qd + qdd, strict=True))
    for s in surfaces:
        rates.update({s.height: s.velocity, s.velocity: s.acceleration})
    residuals = lagrange_equations(T, V, R, q, qd, rates)
    signals = [[s.height for s in surfaces], [s.velocity for s in surfaces],
               [s.acceleration for s in surfaces]]
    if not residuals:  # no vehicle DOFs (a force or a mass on the surface)
        return {name: sp.zeros(0, 0 if name in "MCK" else nc) for name in "MCKBDE"}
    E = sp.Matrix(residuals)
    out = {"M": E.jacobian(qdd), "C": E.jacobian(qd), "K": E.jacobian(q)}
    for name, symbols in zip("BDE", signals, strict=True):
        out[name] = -E.jacobian(symbols)
    return out
