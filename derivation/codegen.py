"""Render derived equations into Numba kernels: CSE, a code printer, Jinja templates.

The generic-mode equations (see `beam.generic`) are split in two blocks:
- the vehicle accelerations and the terms of the modal equation that do not depend
  on the mode (the contact forces), evaluated once per stage;
- the rest of the modal equation, evaluated in a loop over the n modes.
So a stage costs O(n): the modes couple only through the contact points.
"""

from __future__ import annotations

import functools
import logging
import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from .guards import ModelError
from .lagrange import group_terms, simplify_coefficient, spring_dampers
from .provenance import TEMPLATES, input_hash, traffic_hash
from .system import Derived, derive, on_a_given_surface, road_symbols

log = logging.getLogger("vbi.derivation")


class KernelPrinter(NumPyPrinter):
    """NumPy printer for scalar Numba code: integer powers stay `x**2`, names are mapped."""

    def __init__(self, names: dict):
        super().__init__({"fully_qualified_modules": True, "strict": False})
        self._names = names

    def _print_Symbol(self, expr):
        return self._names.get(expr, expr.name)

    def _print_Pow(self, expr, rational=False):
        if expr.exp == sp.Rational(1, 2):
            return f"numpy.sqrt({self._print(expr.base)})"
        if expr.exp.is_Integer and expr.exp < 0:
            return f"1.0/({self._print(sp.Pow(expr.base, -expr.exp))})"
        return super()._print_Pow(expr, rational=rational)


@dataclass
class Block:
    """Intermediate terms (name, code) and the results (target, code) of one code block."""

    terms: list
    results: list
    operations: int
    targets: list | None = None
    constants: list = field(default_factory=list)  # (name, code) of parameter-only terms
    local_targets: list | None = None


def hoist_parameters(exprs: list, parameters, prefix: str) -> tuple[list, list]:
    """(exprs with every largest subexpression of the parameters alone replaced by a
    symbol, [(symbol, its value)] in an order that computes each after what it uses).

    A coefficient such as k1*k2*(m_a + m_t) / (J k_t) or the parameter factors of a
    product (c1*term_56*term_68 * y') are then computed once per run instead of at every
    RK4 stage: CSE alone lifts only the repeated ones. The values are CSE'd among
    themselves (the same denominator in many coefficients); numbers alone stay in place."""
    fixed = frozenset(parameters)
    if not fixed:
        return list(exprs), []
    found: dict = {}  # value -> symbol, in the order first met (deterministic)
    names = sp.numbered_symbols(f"{prefix}const_")

    def constant(value):
        if value not in found:
            found[value] = next(names)
        return found[value]

    def alone(e):
        return e.free_symbols <= fixed

    def walk(e):
        if e.is_Atom:
            return e
        if alone(e):
            return constant(e) if e.free_symbols else e
        if e.is_Add or e.is_Mul:
            own = [a for a in e.args if alone(a)]
            rest = [walk(a) for a in e.args if not alone(a)]
            if len(own) > 1 or (own and not own[0].is_Atom):
                together = e.func(*own)
                own = [constant(together) if together.free_symbols else together]
            return e.func(*own, *rest)
        return e.func(*[walk(a) for a in e.args])

    exprs = [walk(sp.sympify(e)) for e in exprs]
    values = list(found)
    replacements, reduced = sp.cse(values, symbols=sp.numbered_symbols(f"{prefix}shared_"),
                                   order="canonical")
    return exprs, replacements + [(found[v], r) for v, r in zip(values, reduced, strict=True)]


def split_cse(exprs: list, loop_symbols: set, n_invariant: int, printer,
              parameters=(), prefix: str = "term_") -> tuple[Block, Block]:
    """Joint CSE over all expressions; terms that depend on loop symbols go in the loop,
    terms of the parameters alone in `constants` (computed once per run, not per stage).

    The first `n_invariant` expressions must not depend on the loop symbols.
    """
    exprs, constants = hoist_parameters(exprs, parameters, prefix)
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(prefix),
                                   order="canonical")
    dependent = set(loop_symbols)
    constant = set(parameters) | {sym for sym, _ in constants}
    outer, inner = [], []
    for sym, value in replacements:
        if value.free_symbols & dependent:
            dependent.add(sym)
            inner.append((sym, value))
        elif constant and value.free_symbols <= constant:
            constant.add(sym)
            constants.append((sym, value))
        else:
            outer.append((sym, value))
    for e in reduced[:n_invariant]:
        assert not e.free_symbols & dependent, "a vehicle equation depends on a single mode"

    def block(terms, results, constants=()):
        ops = sum(sp.count_ops(v) for _, v in terms) + sum(sp.count_ops(e) for e in results)
        return Block([(printer.doprint(s), printer.doprint(v)) for s, v in terms],
                     [printer.doprint(e) for e in results], int(ops),
                     constants=[(printer.doprint(s), printer.doprint(v)) for s, v in constants])

    return (block(outer, reduced[:n_invariant], constants),
            block(inner, reduced[n_invariant:]))


def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.filters["pyrepr"] = _literal
    return env


def _literal(value) -> str:
    """A Python literal of a string or number (infinity as numpy.inf)."""
    if isinstance(value, float) and math.isinf(value):
        return "numpy.inf" if value > 0 else "-numpy.inf"
    return repr(value)


def render(derived: Derived, context: dict | None = None) -> str:
    """The source of the generated module for a generic-mode derivation (`context`: its
    kernel_context, if already made)."""
    return environment().get_template("kernel.py.j2").render(
        **(context or kernel_context(derived)))


def kernel_context(derived: Derived) -> dict:
    """What the templates need of a model's generic-mode derivation: its code blocks (the
    vehicle block, the modal block, the airborne change, the outputs) and its constants."""
    if derived.modes != "generic":
        raise ValueError("kernels are generated from the generic-mode derivation")
    model, bm = derived.model, derived.beam
    nv, nc = derived.n_vehicle, len(model.contacts)

    names = {}
    printer = KernelPrinter(names)
    q_i, qd_i = bm.coordinates[0], bm.speeds[0]
    phis = [c.mode_shape for c in bm.contacts]
    dphis = [c.mode_slope for c in bm.contacts]
    ddphis = [c.mode_curvature for c in bm.contacts]
    loop_symbols = {q_i, qd_i, *bm.inputs, *phis, *dphis, *ddphis}
    contact_accelerations = bm.sums["acceleration"]

    inverse = {}  # M^-1's entries, by placeholder, where M is not diagonal
    accelerations = derived.solved_accelerations(placeholders=inverse)
    variables = sorted(set().union(*(e.free_symbols for e in accelerations))
                       - set(derived.parameters) - set(inverse), key=str)
    mass = derived.mass
    tyres = _tyre_forces(derived, variables)
    vehicle = _linked_rows(derived, accelerations[:nv], variables, inverse, tyres)
    for q, e in zip(model.coordinates, vehicle, strict=True):
        if e.free_symbols & set(contact_accelerations):
            raise ModelError(f"{model.name}: the equation of {q[0]} holds the beam's "
                             "acceleration under a contact (a vehicle DOF inertially coupled "
                             "to the surface); the template cannot integrate it: write the "
                             "vehicle's kinetic energy in absolute coordinates")
    # q_i'' = sum_k [phi_i(xi_k) contact_load_k + phi_i'(xi_k) contact_moment_k] + (terms of
    # mode i alone): the contact loads and moments do not depend on the mode, so they are
    # evaluated once, outside the loop
    own, loads, moments = _modal_split(accelerations[nv], phis, dphis, loop_symbols, variables)
    # a mass riding on the surface: contact_load_k = load_k(A = 0) - sum_l M_kl A_l, with
    # A_l = sum_j phi_j(xi_l) q_j'' the beam's acceleration under contact l
    masses = [[-sp.diff(f, A) for A in contact_accelerations] for f in loads]
    loads = [_tyre_form(group_terms(f.xreplace({A: sp.S.Zero for A in contact_accelerations}),
                                    variables), tyres, variables)
             for f in loads]
    if any(m.free_symbols & (loop_symbols | set(contact_accelerations)) for row in masses
           for m in row) or any(f.free_symbols & set(contact_accelerations) for f in moments):
        raise ModelError(f"{model.name}: a contact's mass term depends on the state or acts "
                         "through the slope; the template cannot integrate it")
    contact_mass = any(m != 0 for row in masses for m in row)
    load_names = [sp.Symbol(f"contact_load_{k}") for k in range(1, nc + 1)]
    moment_names = [sp.Symbol(f"contact_moment_{k}") for k in range(1, nc + 1)]
    mass_names = [f"contact_mass[{k}, {m}]" for k in range(nc) for m in range(nc)]
    modal = own + sum(p * f for p, f in zip(phis, load_names, strict=True)) \
        + sum(d * f for d, f, g in zip(dphis, moment_names, moments, strict=True) if g != 0)
    masses = [m for row in masses for m in row] if contact_mass else []
    outer, inner = split_cse(vehicle + loads + [g for g in moments if g != 0] + masses + [modal],
                             loop_symbols, nv + nc + sum(g != 0 for g in moments) + len(masses),
                             printer, derived.parameters)
    outer.targets = ([f"dxdt[nq + {j}]" for j in range(nv)] + [s.name for s in load_names]
                     + [s.name for s, g in zip(moment_names, moments, strict=True) if g != 0]
                     + (mass_names if contact_mass else []))
    # the same block in the fused RK4 loop: the vehicle's accelerations into locals
    outer.local_targets = [f"vehicle_acceleration_{j}" for j in range(nv)] + outer.targets[nv:]
    # what flying tyres take away: sum_k airborne_k (change of x'' per flying tyre k)
    airborne = [sp.Symbol(f"airborne_{k}") for k in range(1, nc + 1)]
    changes = [derived.solved_accelerations(terms, inverse) for terms in derived.airborne]
    vehicle_changes = [sp.Add(*[a * _vehicle_form(ch[r], mass, r, variables, inverse)
                                for a, ch in zip(airborne, changes, strict=True)])
                       for r in range(nv)]
    load_changes = [sp.S.Zero] * nc
    for a, ch in zip(airborne, changes, strict=True):
        own_change, loads_change, moments_change = _modal_split(ch[nv], phis, dphis,
                                                                loop_symbols, variables)
        if own_change != 0 or any(m != 0 for m in moments_change):
            raise ValueError("a flying tyre changes the beam's own modal terms")
        load_changes = [total + a * f for total, f in zip(load_changes, loads_change,
                                                            strict=True)]
    lift, _ = split_cse(vehicle_changes + load_changes, loop_symbols, nv + nc, printer,
                        derived.parameters, "lift_term_")
    lift.targets = outer.targets
    contact_forces = derived.contact_forces
    outputs = [group_terms(e, variables) for e in derived.outputs.values()]
    outputs_block, _ = split_cse(outputs, set(), len(outputs), printer, derived.parameters,
                                 "out_term_")
    outputs_block.targets = [(f"gamma_{derived.contact_forces.index(n) + 1}"
                              if n in contact_forces and model.contacts[
                                  contact_forces.index(n)].tyre else "")
                             for n in derived.outputs]

    parameters = [printer.doprint(p) for p in derived.parameters]
    # what a stage reads of the per-run constants: the parameters and the hoisted terms
    # its code names (not the intermediates shared among the constants alone)
    named = _names_in(outer, inner, lift, outputs_block)
    constant_names = parameters + [
        name for name, _ in outer.constants + lift.constants + outputs_block.constants
        if name in named]
    units = {**derived.model.units, **_engine_units()}
    used = sorted(s.name for s in set().union(*(sp.sympify(e).free_symbols for e in
                                                vehicle + loads + moments + masses + [modal]
                                                + list(derived.outputs.values()))))
    needs_curvature = any(name.startswith(("curvature_", "ddr_")) for name in used)
    sums = _sum_names(bm, printer)
    # the contact sums the fused RK4 loop keeps: (name, row of its mode shape in the loop's
    # shape array: phi under contact k, or phi' (N_CONTACTS + k); of q or of q')
    fused_sums = [dict(name=sums[k][kind], row=k + nc * slope, rate=rate)
                  for k in range(nc)
                  for kind, slope, rate in (("deflection", 0, False), ("velocity", 0, True),
                                            ("slope", 1, False), ("slope_velocity", 1, True))
                  if sums[k][kind] in used]
    equations_text, equations_latex = equations_of(model)
    context = dict(
        equations_text=equations_text,
        equations_latex=equations_latex,
        model=model,
        title=model.title,
        dof_labels=[c.label for c in model.coordinates],
        dof_units=[c.unit for c in model.coordinates],
        model_parameters=[dict(name=p.name, default=p.default, unit=p.unit, doc=p.doc,
                               check=p.check, lower=p.bounds[0], upper=p.bounds[1])
                          for p in model.parameters],
        defaults_source=model.defaults_source,
        contact_labels=[c.label for c in model.contacts],
        tyres=[c.tyre is not None for c in model.contacts],
        contact_forces=derived.contact_forces,
        comfort=[(p.label, p.coordinate[0].name, p.weighting) for p in model.comfort],
        hash=input_hash(model, derived.surface_velocity),
        sympy_version=sp.__version__,
        surface_velocity=derived.surface_velocity,
        vehicle_dofs=[printer.doprint(c[0]) for c in model.coordinates],
        parameters=parameters,
        units=[units[p] for p in parameters],
        offsets=[printer.doprint(o) for o in model.contact_offsets],
        # the parameters of the motion and of the contacts' positions: one value for all the
        # cases of a call of rk4_bonded_cases (the others are a lane each)
        kinematic=sorted({"u0", "v", "a"} | {str(sym) for o in model.contact_offsets
                                              for sym in o.free_symbols}),
        n_vehicle=nv,
        n_contacts=nc,
        output_names=list(derived.outputs),
        vehicle_mass=[(r, col, printer.doprint(mass[r, col])) for r in range(nv)
                      for col in range(nv) if mass[r, col] != 0],
        surface_matrices={name: [(r, col, printer.doprint(m[r, col])) for r in range(m.rows)
                                 for col in range(m.cols) if m[r, col] != 0]
                          for name, m in on_a_given_surface(model).items()},
        tyre_parameters=[dict(dof=[q[0] for q in model.coordinates].index(c.tyre.coordinate[0]),
                              stiffness=printer.doprint(c.tyre.stiffness),
                              damping=printer.doprint(c.tyre.damping)) if c.tyre else
                         dict(dof=-1, stiffness="", damping="") for c in model.contacts],
        modal=dict(omega2=printer.doprint(bm.inputs[0]), damping=printer.doprint(bm.inputs[1])),
        contact_mass=contact_mass,
        needs_curvature=any(name.startswith("curvature_") for name in used),
        used=used,
        # the fused RK4 loop (bonded tyres): not with masses riding on the beam, nor with
        # the curvature of the beam or of the road under a contact
        fused=not contact_mass and not needs_curvature,
        fused_sums=fused_sums,
        outer=outer,
        inner=inner,
        constant_names=constant_names,
        lift=lift,
        outputs=outputs_block,
        contact_symbols=[dict(shape=printer.doprint(p), slope=printer.doprint(d),
                              curvature=printer.doprint(dd), flag=printer.doprint(c.flag),
                              gamma=f"gamma_{k}", airborne=f"airborne_{k}")
                         for k, (p, d, dd, c) in enumerate(zip(phis, dphis, ddphis, bm.contacts,
                                                               strict=True), start=1)],
        sums=sums,
        own_modal=own,
    )
    return context


@functools.cache
def equations_of(model) -> tuple[str, str]:
    """equations.as_text(model), once per model (both readings' kernels print it)."""
    from .equations import as_text

    return as_text(model)


def render_traffic(models, contexts: dict | None = None) -> str:
    """The source of generated/traffic.py: every generated module's vehicle block, outputs
    and constants, dispatched by module id, coupled through the modal equations
    q_j'' = -c_j q_j' - omega_j^2 q_j + sum_k (phi_j(x_k) P_k + phi_j'(x_k) Q_k).
    contexts: {stem: kernel_context} already made (the others are made here)."""
    blocks = []
    for stem, model, option in variants(models):
        derived = derive(model, "generic", option)
        context = dict((contexts or {}).get(stem) or kernel_context(derived))
        bm = derived.beam
        omega2, damping = bm.inputs[:2]
        if sp.expand(context["own_modal"] + damping * bm.speeds[0]
                     + omega2 * bm.coordinates[0]) != 0:
            raise ModelError(f"{model.name}: its modal equation holds terms of the mode "
                             f"alone beyond -c q' - omega^2 q ({context['own_modal']}); "
                             "the traffic kernel cannot couple it")
        context["stem"] = stem
        # a contact mass goes straight into the traffic kernel's masses over all contacts
        context["traffic_targets"] = [
            re.sub(r"contact_mass\[(\d+), (\d+)\]", r"masses[c0 + \1, c0 + \2]", target)
            for target in context["outer"].local_targets]
        # each function loads the constants its own code names (u_dot = v + a t: v, a)
        index = {name: k for k, name in enumerate(context["constant_names"])}
        for key, block in (("stage_constants", context["outer"]),
                           ("output_constants", context["outputs"])):
            used = _names_in(block) | {"v", "a"}
            context[key] = [(k, name) for name, k in index.items() if name in used]
        blocks.append(context)
    return environment().get_template("traffic.py.j2").render(
        models=blocks, hash=traffic_hash(models), sympy_version=sp.__version__)


def _names_in(*blocks) -> set:
    """The identifiers the terms and results of code blocks name."""
    code = [c for b in blocks for c in [v for _, v in b.terms] + list(b.results)]
    return set(re.findall(r"[A-Za-z_]\w*", " ".join(code)))


def _vehicle_form(acceleration, mass, row, variables, inverse):
    """A vehicle acceleration grouped by the variables (over its mass when M is diagonal;
    else with M^-1's entries as the placeholders `inverse`, put into each coefficient)."""
    if mass.is_diagonal():
        return group_terms(acceleration * mass[row, row], variables) / mass[row, row]
    return group_terms(acceleration, variables, inverse)


def _tyre_forces(derived, variables) -> list:
    """[(F_k, r_k, its contact's inputs)] for each tyre contact k: the tyre force (the
    output tyre_force_k, grouped), the road's height under it and the symbols only it
    brings into the equations (the road's height and slopes and the beam's sums under
    contact k)."""
    sums = derived.beam.sums
    tyres = []
    for k, contact in enumerate(derived.model.contacts):
        if contact.tyre is None:
            continue
        r, dr, ddr = road_symbols(k + 1)
        inputs = {r, dr, ddr} | {sums[name][k] for name in sums}
        tyres.append((group_terms(derived.outputs[f"tyre_force_{k + 1}"], variables), r,
                      inputs))
    return tyres


def _tyre_form(expr, tyres, variables):
    """expr as sum_k alpha_k F_k + the rest, where it holds tyre k's inputs only through its
    force F_k (alpha_k = d expr / d r_k over d F_k / d r_k; the rest then free of those
    inputs): the joint CSE evaluates each tyre force once for the axle's row and the
    contact's load, as a hand-written code does. Else expr as it is."""
    factored, rest = [], expr
    for force, road, inputs in tyres:
        if not expr.free_symbols & inputs:
            continue
        alpha = simplify_coefficient(sp.diff(rest, road) / sp.diff(force, road))
        remainder = group_terms(sp.expand(rest - alpha * force), variables)
        if alpha == 0 or remainder.free_symbols & inputs:
            return expr
        factored.append(alpha * force)
        rest = remainder
    return sp.Add(*factored) + rest if factored else expr


def _linked_rows(derived, accelerations, variables, inverse, tyres):
    """The vehicle's accelerations as sum_j G_rj force_j + the rest of row r: force_j the
    spring-dampers' link forces (lagrange.spring_dampers, written unexpanded so that the
    joint CSE evaluates each once for every row it loads), G = -M^-1 (dl/dq)^T, and the
    rest (tyres, inputs: -M^-1 of the residuals less the links' loads) grouped as
    _vehicle_form groups a row, its tyre forces factored out (_tyre_form)."""
    model, mass = derived.model, derived.mass
    coordinates = [c[0] for c in model.coordinates]
    speeds = [c[1] for c in model.coordinates]
    _, potential, dissipation = model.energies(derived.surfaces)
    links = spring_dampers(potential, dissipation, coordinates, speeds)
    if not links:
        return [_tyre_form(_vehicle_form(e, mass, r, variables, inverse), tyres, variables)
                for r, e in enumerate(accelerations)]
    nv, n_rows = len(coordinates), len(derived.residuals)
    forces = [sp.Dummy(f"link_force_{j}") for j in range(len(links))]

    def loads(values):  # the links' terms of the residuals, sum_j force_j dl_j/dq
        return [sp.Add(*[f * sp.diff(e, q) for f, (_, e) in zip(values, links, strict=True)])
                for q in coordinates]

    solved = derived.solved_accelerations(loads(forces) + [sp.S.Zero] * (n_rows - nv),
                                          inverse)
    link_loads = loads([f for f, _ in links])
    rests = derived.solved_accelerations(
        [sp.expand(e - load) for e, load in zip(derived.residuals[:nv], link_loads, strict=True)]
        + derived.residuals[nv:], inverse)
    rows = []
    for r in range(nv):
        gains = [simplify_coefficient(sp.diff(solved[r], f).xreplace(inverse))
                 for f in forces]
        rest = _vehicle_form(rests[r], mass, r, variables, inverse)
        rows.append(sp.Add(*[g * f for g, (f, _) in zip(gains, links, strict=True)])
                    + _tyre_form(rest, tyres, variables))
    return rows


def _modal_split(modal, phis, dphis, loop_symbols, variables):
    """(own terms of mode i, [load at contact k], [moment at contact k]) of
    q_i'' = own + sum_k (phi_k load_k + phi'_k moment_k)."""
    modal = sp.expand(modal)
    loads = [modal.coeff(phi) for phi in phis]
    rest = sp.expand(modal - sum(p * f for p, f in zip(phis, loads, strict=True)))
    moments = [rest.coeff(d) for d in dphis]
    own = group_terms(rest - sum(d * g for d, g in zip(dphis, moments, strict=True)),
                      variables)
    if any((f.free_symbols & loop_symbols) for f in loads + moments) or \
            own.free_symbols & (set(phis) | set(dphis)):
        raise ModelError("the modal equation is not linear in the mode shapes at the contacts")
    return (own, [group_terms(f, variables) for f in loads],
            [group_terms(g, variables) for g in moments])


def _sum_names(bm, printer):
    """Code names of the contact sums per contact: y(xi_k), dy/dt, dy/dx, d2y/dxdt, d2y/dx2
    (and the acceleration d2y/dt2, found by the contact-mass solve)."""
    return [{name: printer.doprint(bm.sums[name][k]) for name in bm.sums}
            for k in range(len(bm.contacts))]


def _engine_units():
    from .system import ENGINE_UNITS

    return ENGINE_UNITS


def variants(models) -> list[tuple[str, object, str]]:
    """(file stem, model, surface_velocity) of every generated module: each model with the
    total surface velocity, and `<name>_partial` (App. A.5) where the reading changes its
    equations (not for a moving force, which reads no surface velocity)."""
    out = []
    for model in models:
        out.append((model.name, model, "total"))
        total, partial = (derive(model, "generic", option) for option in ("total", "partial"))
        if any(sp.expand(a - b) != 0 for a, b in zip(total.residuals, partial.residuals,
                                                     strict=True)):
            out.append((f"{model.name}_partial", model, "partial"))
    return out


def generate(models, folder: Path, quiet: bool = False) -> dict[str, bool]:
    """Write every generated module into `folder` (each model's, then traffic.py, which
    runs them all together); a file is rewritten only if it changed (`quiet`: no log line
    per file, as when checking against a temporary folder)."""
    folder.mkdir(parents=True, exist_ok=True)
    changed, contexts = {}, {}
    for stem, model, option in variants(models):
        start = time.perf_counter()
        derived = derive(model, "generic", option)
        derived_s = time.perf_counter() - start
        contexts[stem] = kernel_context(derived)
        changed[stem] = _write(folder / f"{stem}.py", render(derived, contexts[stem]))
        if not quiet:
            log.info("%s: derived in %.2f s, rendered in %.2f s, %s", stem, derived_s,
                     time.perf_counter() - start - derived_s,
                     "written" if changed[stem] else "unchanged")
    start = time.perf_counter()
    changed["traffic"] = _write(folder / "traffic.py", render_traffic(models, contexts))
    if not quiet:
        log.info("traffic: rendered in %.2f s, %s", time.perf_counter() - start,
                 "written" if changed["traffic"] else "unchanged")
    return changed


def _write(path: Path, source: str) -> bool:
    """Write `source` to `path` atomically unless it holds it already; True if written."""
    if path.exists() and path.read_text() == source:
        return False
    tmp = path.with_suffix(".py.tmp")
    tmp.write_text(source)
    tmp.replace(path)
    return True
