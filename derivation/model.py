"""A vehicle model is a set of coordinates, parameters, contact points and energies.

A model file declares only that (see `models/half_car.py`); `derive()` in
`system.py` adds the bridge and the road and applies Lagrange's equations.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Surface:
    """The road surface under contact k, as the engine hands it to a model.

    height   = w_k  = Lambda_k y(xi_k, t) + r(xi_k)          (paper eq. 9)
    velocity = w_k' = d w_k / dt                              (eq. 10, or App. A.5)
    """

    height: sp.Expr
    velocity: sp.Expr


Energies = tuple[sp.Expr, sp.Expr, sp.Expr]


@dataclass(frozen=True)
class Model:
    """A vehicle declared by its energies.

    coordinates: (q, q', q'') symbol triples of the vehicle's DOFs, in state order;
    parameters: the model's own parameters, in the order of the kernel's array;
    contact_offsets: xi_k(t) = u(t) + offset_k for each contact with the road;
    energies(surfaces) -> (T, V, R): kinetic, potential (gravity included, springs
        measured from their unstretched length) and Rayleigh dissipation;
    outputs(surfaces) -> {name: expression}: quantities to report (e.g. tyre forces);
    source: the model file, hashed into the generated kernel's header.
    """

    name: str
    title: str
    coordinates: tuple
    parameters: tuple
    contact_offsets: tuple
    energies: Callable[[list[Surface]], Energies]
    outputs: Callable[[list[Surface]], dict]
    source: str
    units: dict  # parameter name -> unit, for docs and headers
