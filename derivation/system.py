"""Vehicle + bridge + road: derive the coupled equations of motion of a model.

    M x'' + C(t) x' + K(t) x = F(t)        (hence x' = A(t) x + f(t), paper eq. 8)

The road surface under contact k is w_k = Lambda_k y(xi_k, t) + r(xi_k) (eq. 9), with
xi_k = u(t) + offset_k. Its velocity is the total derivative (eq. 10, default)

    w_k' = Lambda_k (dy/dt + u' dy/dx) + u' r'(xi_k)

or, with surface_velocity="partial", the form of Appendix A.5 that drops the beam's
convective term u' dy/dx (notes, erratum 3). The time-varying inputs stay named
symbols: Lambda_k, phi_i(xi_k), phi_i'(xi_k), r(xi_k), r'(xi_k), u'(t), u''(t).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import sympy as sp

from . import beam as beam_module
from .lagrange import (
    lagrange_equations,
    linear_form,
    shift_to_equilibrium,
    static_equilibrium,
    time_derivative,
)
from .model import Model, Surface
from .notation import symbol, u_ddot, u_dot

SURFACE_VELOCITY = ("total", "partial")

# Parameters the engine adds to every model: the bridge and the motion
# u(t) = u0 + v t + a t^2 / 2 of the reference point (contacts sit at fixed offsets).
u0, v, a = (symbol(n, n) for n in ("u0", "v", "a"))
BRIDGE_PARAMETERS = (beam_module.L, beam_module.EI, beam_module.rho, beam_module.c)
MOTION_PARAMETERS = (u0, v, a)
ENGINE_UNITS = {"L": "m", "EI": "N m^2", "rho": "kg/m", "c": "N s/m^2",
                "u0": "m", "v": "m/s", "a": "m/s^2"}


def road_symbols(k):
    """r(xi_k), r'(xi_k), r''(xi_k)."""
    return (symbol(f"r_{k}", rf"r(\xi_{{{k}}})"),
            symbol(f"dr_{k}", rf"r'(\xi_{{{k}}})"),
            symbol(f"ddr_{k}", rf"r''(\xi_{{{k}}})"))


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
    residuals: list  # E_j = 0, eq. (5), vehicle DOFs measured from static equilibrium
    mass: sp.Matrix
    static: dict  # vehicle DOF -> its static equilibrium (sag) on a rigid road
    surfaces: list
    outputs: dict
    rest: dict  # inputs and states at rest (rigid, smooth road, no motion)
    timings: dict = field(default_factory=dict)

    @property
    def n_vehicle(self) -> int:
        return len(self.model.coordinates)

    @property
    def parameters(self) -> tuple:
        """Kernel parameter order: bridge, motion, then the model's own."""
        return BRIDGE_PARAMETERS + MOTION_PARAMETERS + tuple(self.model.parameters)

    def matrices(self):
        """(M, C, K, F) of M x'' + C x' + K x = F (explicit modes only)."""
        if self.modes == "generic":
            raise ValueError("matrices need explicit modes: derive(model, modes=n)")
        return linear_form(self.residuals, self.accelerations, self.speeds, self.coordinates)

    def solved_accelerations(self) -> list:
        """x'' = M^-1 (rest of the residuals), M constant and block diagonal."""
        zero = {s: 0 for s in self.accelerations}
        rest = sp.Matrix([e.subs(zero) for e in self.residuals])
        nv = self.n_vehicle
        M = self.mass
        if M.free_symbols & set(self.coordinates + self.speeds):
            raise ValueError("mass matrix depends on the state; the kernel needs it constant")
        if any(M[r, s] != 0 for r in range(M.rows) for s in range(M.cols)
               if (r < nv) != (s < nv) or (r >= nv and s >= nv and r != s)):
            raise ValueError("inertial coupling between vehicle and beam modes (a moving mass) "
                             "is not supported by the kernel template")
        if M[:nv, :nv].is_diagonal():
            return [-rest[r] / M[r, r] for r in range(M.rows)]
        vehicle = -M[:nv, :nv].LUsolve(rest[:nv, :])
        return list(vehicle) + [-rest[r] / M[r, r] for r in range(nv, M.rows)]


def derive(model: Model, modes="generic", surface_velocity: str = "total") -> Derived:
    """Apply Lagrange's equations to the model on the modal beam.

    modes: "generic" (one representative mode i, for the kernels) or n (modes 1..n).
    """
    if surface_velocity not in SURFACE_VELOCITY:
        raise ValueError(f"surface_velocity: {surface_velocity!r} is not one of "
                         f"{', '.join(SURFACE_VELOCITY)}")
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
        velocity = time_derivative(height, {**rates, **chosen, **road_rates})
        surfaces.append(Surface(height, sp.expand(velocity)))
        rates.update(contact.total_rates)
        rates.update(road_rates)
        at_rest.update({r: 0, dr: 0, ddr: 0})
    # the bridge at rest: modal coordinates and the remainders of the generic form
    at_rest.update({s: 0 for s in bm.coordinates + bm.speeds})
    at_rest.update({s: 0 for s in bm.restore})

    T_v, V_v, R_v = model.energies(surfaces)
    T, V, R = T_v + bm.kinetic, V_v + bm.potential, R_v + bm.dissipation

    static = static_equilibrium(V, vehicle_q, at_rest)
    timings["energies"] = time.perf_counter() - start

    coordinates = vehicle_q + bm.coordinates
    speeds = vehicle_qd + bm.speeds
    accelerations = vehicle_qdd + bm.accelerations
    residuals = lagrange_equations(T, V, R, coordinates, speeds, rates)
    outputs = model.outputs(surfaces)
    if bm.restore:  # generic form: the remainders become the contact sums
        residuals = [e.subs(bm.restore) for e in residuals]
        outputs = {n: e.subs(bm.restore) for n, e in outputs.items()}
        surfaces = [Surface(sp.expand(s.height.subs(bm.restore)),
                            sp.expand(s.velocity.subs(bm.restore))) for s in surfaces]
    # measure the vehicle DOFs from static equilibrium on a rigid, smooth road
    states = accelerations + speeds + coordinates
    inputs = sorted(set().union(*(e.free_symbols for e in residuals + list(outputs.values())))
                    - set(states) - set(model.parameters) - set(BRIDGE_PARAMETERS)
                    - {beam_module.mode}, key=str)
    residuals = [shift_to_equilibrium(e, static, states, inputs) for e in residuals]
    outputs = {n: shift_to_equilibrium(e, static, states, inputs) for n, e in outputs.items()}
    mass = sp.Matrix(residuals).jacobian(accelerations)
    timings["lagrange"] = time.perf_counter() - start - timings["energies"]

    rest = dict(at_rest)
    rest.update({s: 0 for s in coordinates + speeds + accelerations})
    for syms in bm.sums.values():
        rest.update({s: 0 for s in syms})
    return Derived(model, modes, surface_velocity, bm, coordinates, speeds, accelerations,
                   residuals, mass, static, surfaces, outputs, rest, timings)
