"""Symbols with a code name (for the kernels) and a LaTeX name (paper's notation)."""

from __future__ import annotations

import sympy as sp

#: code name -> LaTeX, filled as symbols are made; read by the equation writer.
LATEX: dict[sp.Symbol, str] = {}


def symbol(name: str, latex: str | None = None, **assumptions) -> sp.Symbol:
    """A real SymPy symbol `name` printed as `latex` in docs/equations.md."""
    s = sp.Symbol(name, real=True, **assumptions)
    LATEX[s] = latex if latex is not None else name
    return s


def coordinate(name: str, latex: str) -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
    """A generalized coordinate with its speed and acceleration symbols."""
    return (
        symbol(name, latex),
        symbol(f"{name}_dot", rf"\dot{{{latex}}}"),
        symbol(f"{name}_ddot", rf"\ddot{{{latex}}}"),
    )


def parameters(spec: str) -> tuple[sp.Symbol, ...]:
    """Positive parameters from 'code:latex code:latex ...' (latex defaults to code)."""
    out = []
    for item in spec.split():
        name, _, latex = item.partition(":")
        out.append(symbol(name, latex or name, positive=True))
    return tuple(out)


# Inputs shared by every model: the vehicle's speed u'(t) and acceleration u''(t).
u_dot = symbol("u_dot", r"\dot{u}")
u_ddot = symbol("u_ddot", r"\ddot{u}")
