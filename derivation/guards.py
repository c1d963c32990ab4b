"""Model-authoring guards: what `make generate` refuses, in one line naming the symbol.

- a name that collides with the engine's (bridge, motion, contact inputs) or with a local
  name of the kernel template, or that is not a plain identifier;
- a parameter default outside its declared range;
- equations of motion that are not linear in the states (the kernels integrate
  dX/dt = A(t) X + f(t), paper eq. 8);
- inertial coupling the template cannot integrate: a mass matrix that depends on the
  state, or couples a vehicle DOF with the beam's modes.
"""

from __future__ import annotations

import keyword
import re

import sympy as sp


class ModelError(ValueError):
    """A model file the engine cannot derive or the template cannot integrate."""


#: names the engine and the kernel template use for their own quantities and locals
RESERVED = frozenset("""
    L EI rho c u0 v a u u_dot u_ddot t x i j k m n s w mode n_modes nq dt shift weight
    params road flags contact airborne dxdt out row phi dphi ddphi q_i q_i_dot q_i_ddot
    q_j q_j_dot state state0 states time accelerations outputs stage slope increment
    total amplitude midspan bridge numpy numba math FASTMATH g_rest
    min max abs range len float int bool sum any all tuple
    a0 ahead angle at b0 base beam_acceleration beam_curvature beam_slope c0 const
    constants contact_mass contact_position contact_vehicles cosine cosine1 curvature
    curvature_at d00 d01 d10 d11 damping deflection dof e00 e01 e10 e11 final first gram h
    h00 h01 h10 h11 half has_mass hi inertia kinematics l last layout limits lo loads
    masses matrix middle modal module moments n_all n_contacts n_nodes n_steps n_table
    n_vehicles nodes now nv o0 offsets omega2 owner position road_at road_curvature_at
    road_segment_at road_start roads sine sine1 slope_velocity slot stage_index system
    table tau tau2 tau3 ts tt velocity wavenumber where which within xi
""".split())  # the second part: locals of the generated functions (tests/test_library.py
#             lists every name they use beside the parameters and fails on a new one). Not
#             a1 (the FE table's second row, a local of functions that take no parameter):
#             the tractor's a1 runs through every test of the library.

#: name patterns of the engine's per-contact and per-term symbols
RESERVED_PATTERNS = re.compile(
    r"(term|out_term|lift_term|Lambda|gamma|airborne|r|dr|ddr|phi|dphi|ddphi|deflection|"
    r"velocity|slope|curvature|acceleration|contact_load|contact_moment|q|"
    r"vehicle_acceleration|slope_velocity)_\d+.*"
    r"|(term|out_term|lift_term)_(const|shared)_\d+"  # the hoisted parameter-only terms
    r"|(omega2|damping|q)_i|.*_rest|.*_(dot|ddot)"
    r"|_.*"  # the templates' private helpers (_solve_small, ...)
    r"|[A-Z][A-Z0-9]*(_[A-Z0-9]+)+"  # the generated modules' constants (N_VEHICLE, ...)
    r"|ACCELERATION|CONTACT|CURVATURE|DEFLECTION|DIRECTION|DOF|FLAG|HEADER|HEIGHT|M|MODULE"
    r"|OUTPUT|SLOPE|VELOCITY")


def check_names(model) -> None:
    """Coordinates and parameters: identifiers, unique, clear of the engine's names."""
    seen = {}
    kinds = [("coordinate", c[0].name) for c in model.coordinates]
    kinds += [("parameter", p.name) for p in model.parameters]
    for kind, name in kinds:
        where = f"{model.name}: {kind} {name!r}"
        if not name.isidentifier() or keyword.iskeyword(name):
            raise ModelError(f"{where} is not a Python identifier; rename it")
        if name in RESERVED or RESERVED_PATTERNS.fullmatch(name):
            raise ModelError(f"{where} collides with a name of the engine or of the kernel "
                             f"template (bridge, motion, contact inputs, template locals); "
                             "rename it")
        if name in seen:
            raise ModelError(f"{where} is declared twice (also as a {seen[name]})")
        seen[name] = kind
    for p in model.parameters:
        lower, upper = p.bounds
        ok = (lower < p.default if p.check == "positive" else lower <= p.default)
        if not (ok and p.default <= upper):
            raise ModelError(f"{model.name}: parameter {p.name!r} default {p.default:g} "
                             f"{p.unit} lies outside its range ({lower:g}, {upper:g}]")
    if not model.contacts:
        raise ModelError(f"{model.name}: a vehicle needs at least one contact with the road")


def check_linear(model, coordinates, residuals, states) -> None:
    """Each residual is affine in the states (coordinates, speeds, accelerations)."""
    for q, e in zip(coordinates, residuals, strict=True):
        e = sp.expand(e)
        for s in states:
            slope = sp.diff(e, s)
            bad = slope.free_symbols & set(states)
            if bad or slope.has(sp.Function) and slope.free_symbols & {s}:
                other = sorted(bad, key=str)[0] if bad else s
                raise ModelError(f"{model.name}: the equation of {q} is not linear in the "
                                 f"states (it has a term in {s} * {other}); the kernels "
                                 "integrate linear systems (eq. 8): linearise the energies")


def check_mass(model, mass, coordinates, speeds, n_vehicle) -> None:
    """A constant mass matrix with no inertial coupling between vehicle DOFs and modes."""
    varying = mass.free_symbols & set(coordinates + speeds)
    if varying:
        raise ModelError(f"{model.name}: the mass matrix depends on the state "
                         f"({', '.join(sorted(map(str, varying)))}); the kernels need it "
                         "constant: linearise the kinetic energy")
    for r in range(n_vehicle):
        for col in range(n_vehicle, mass.cols):
            if mass[r, col] != 0 or mass[col, r] != 0:
                raise ModelError(
                    f"{model.name}: the kinetic energy couples {coordinates[r]} with the "
                    f"beam's modes (mass term {mass[r, col] or mass[col, r]}); the template "
                    "integrates vehicles whose DOFs are absolute displacements: write the "
                    "vehicle's kinetic energy in absolute coordinates (a mass riding on the "
                    "surface is a contact mass, see models/moving_mass.py)")
