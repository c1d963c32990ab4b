"""Symbolic stage: energies -> Lagrange equations -> code (needs sympy, jinja2)."""
