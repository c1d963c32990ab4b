"""Render derived equations into Numba kernels: CSE, a code printer, Jinja templates.

The generic-mode equations (see `beam.generic`) are split in two blocks:
- the vehicle accelerations and the terms of the modal equation that do not depend
  on the mode (the contact forces), evaluated once per stage;
- the rest of the modal equation, evaluated in a loop over the n modes.
So a stage costs O(n): the modes couple only through the contact points.
"""

from __future__ import annotations

import hashlib
import logging
import time
from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from . import beam
from .lagrange import group_terms
from .system import Derived, derive

log = logging.getLogger("vbi.derivation")

HERE = Path(__file__).resolve().parent
TEMPLATES = HERE / "templates"
ENGINE_FILES = ["beam.py", "codegen.py", "lagrange.py", "model.py", "notation.py", "system.py"]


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


def split_cse(exprs: list, loop_symbols: set, n_invariant: int, printer) -> tuple[Block, Block]:
    """Joint CSE over all expressions; terms that depend on loop symbols go in the loop.

    The first `n_invariant` expressions must not depend on the loop symbols.
    """
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("term_"), order="canonical")
    dependent = set(loop_symbols)
    outer, inner = [], []
    for sym, value in replacements:
        if value.free_symbols & dependent:
            dependent.add(sym)
            inner.append((sym, value))
        else:
            outer.append((sym, value))
    for e in reduced[:n_invariant]:
        assert not e.free_symbols & dependent, "a vehicle equation depends on a single mode"

    def block(terms, results):
        ops = sum(sp.count_ops(v) for _, v in terms) + sum(sp.count_ops(e) for e in results)
        return Block([(printer.doprint(s), printer.doprint(v)) for s, v in terms],
                     [printer.doprint(e) for e in results], int(ops))

    return block(outer, reduced[:n_invariant]), block(inner, reduced[n_invariant:])


def input_hash(model, surface_velocity: str) -> str:
    """sha256 of what a generated file is made from: model, engine, templates, options."""
    h = hashlib.sha256()
    files = [Path(model.source)] + [HERE / f for f in ENGINE_FILES] + sorted(TEMPLATES.glob("*"))
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    h.update(f"surface_velocity={surface_velocity}".encode())
    h.update(f"sympy={sp.__version__}".encode())
    return h.hexdigest()


def environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def render(derived: Derived) -> str:
    """The source of the generated module for a generic-mode derivation."""
    if derived.modes != "generic":
        raise ValueError("kernels are generated from the generic-mode derivation")
    model, bm = derived.model, derived.beam
    nv, nc = derived.n_vehicle, len(model.contact_offsets)

    names = {beam.mode: "mode"}
    printer = KernelPrinter(names)
    q_i, qd_i = bm.coordinates[0], bm.speeds[0]
    phis = [c.mode_shape for c in bm.contacts]
    dphis = [c.mode_slope for c in bm.contacts]
    loop_symbols = {q_i, qd_i, beam.mode, *phis, *dphis}

    accelerations = derived.solved_accelerations()
    variables = sorted(set().union(*(e.free_symbols for e in accelerations))
                       - set(derived.parameters), key=str)
    mass = derived.mass
    vehicle = [group_terms(e * mass[r, r], variables) / mass[r, r] if mass.is_diagonal()
               else group_terms(e, variables) for r, e in enumerate(accelerations[:nv])]
    # q_i'' = sum_k phi_i(xi_k) contact_load_k + (terms of mode i alone): the contact
    # loads do not depend on the mode, so they are evaluated once, outside the loop
    modal = sp.expand(accelerations[nv])
    loads = [modal.coeff(phi) for phi in phis]
    own = group_terms(modal - sum(p * f for p, f in zip(phis, loads, strict=True)), variables)
    if any(f.free_symbols & loop_symbols for f in loads) or own.free_symbols & set(phis):
        raise ValueError("the modal equation is not linear in the mode shapes at the contacts")
    load_names = [sp.Symbol(f"contact_load_{k}") for k in range(1, nc + 1)]
    modal = own + sum(p * f for p, f in zip(phis, load_names, strict=True))
    loads = [group_terms(f, variables) for f in loads]
    outer, inner = split_cse(vehicle + loads + [modal], loop_symbols, nv + nc, printer)
    outer.targets = [f"dxdt[nq + {j}]" for j in range(nv)] + [s.name for s in load_names]
    outputs = [group_terms(e, variables) for e in derived.outputs.values()]
    outputs_block, _ = split_cse(outputs, set(), len(outputs), printer)

    parameters = [printer.doprint(p) for p in derived.parameters]
    units = {**derived.model.units, **_engine_units()}
    context = dict(
        model=model,
        hash=input_hash(model, derived.surface_velocity),
        sympy_version=sp.__version__,
        surface_velocity=derived.surface_velocity,
        vehicle_dofs=[printer.doprint(c[0]) for c in model.coordinates],
        parameters=parameters,
        units=[units[p] for p in parameters],
        offsets=[printer.doprint(o) for o in model.contact_offsets],
        n_vehicle=nv,
        n_contacts=nc,
        output_names=list(derived.outputs) + ["midspan_deflection"],
        outer=outer,
        inner=inner,
        outputs=outputs_block,
        contact_symbols=[dict(shape=printer.doprint(p), slope=printer.doprint(d),
                              flag=printer.doprint(c.flag))
                         for p, d, c in zip(phis, dphis, bm.contacts, strict=True)],
        sums=_sum_names(bm, printer),
    )
    return environment().get_template("kernel.py.j2").render(**context)


def _sum_names(bm, printer):
    """Code names of the contact sums y(xi_k), dy/dt(xi_k), dy/dx(xi_k), per contact."""
    return [dict(deflection=printer.doprint(d), velocity=printer.doprint(v),
                 slope=printer.doprint(s))
            for d, v, s in zip(bm.sums["deflection"], bm.sums["velocity"], bm.sums["slope"],
                               strict=True)]


def _engine_units():
    from .system import ENGINE_UNITS

    return ENGINE_UNITS


def variants(models) -> list[tuple[str, object, str]]:
    """(file stem, model, surface_velocity) of every generated module."""
    out = []
    for model in models:
        out.append((model.name, model, "total"))
        if model.coordinates:  # a moving force has no tyre, so no surface velocity
            out.append((f"{model.name}_partial", model, "partial"))
    return out


def generate(models, folder: Path) -> dict[str, bool]:
    """Write every generated module into `folder`; a file is rewritten only if it changed."""
    folder.mkdir(parents=True, exist_ok=True)
    changed = {}
    for stem, model, option in variants(models):
        start = time.perf_counter()
        derived = derive(model, "generic", option)
        derived_s = time.perf_counter() - start
        source = render(derived)
        rendered_s = time.perf_counter() - start - derived_s
        path = folder / f"{stem}.py"
        changed[stem] = not path.exists() or path.read_text() != source
        if changed[stem]:
            tmp = path.with_suffix(".py.tmp")
            tmp.write_text(source)
            tmp.replace(path)
        log.info("%s: derived in %.2f s, rendered in %.2f s, %s", stem, derived_s, rendered_s,
                 "written" if changed[stem] else "unchanged")
    return changed
