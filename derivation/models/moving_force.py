"""A constant force P moving along the beam: the classic closed-form check (Fryba).

No vehicle DOFs; the force acts downward at xi(t) = u(t), so its potential is
V = P w(xi, t). It feels no roughness (a force has no wheel); the runtime runs it on a
smooth road.
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from ..model import Model
from ..notation import parameters

(P,) = parameters("P")


def energies(surface):
    (contact,) = surface
    return sp.S.Zero, P * contact.height, sp.S.Zero


def outputs(surface):
    """The contact force, N, positive in compression."""
    return {"contact_force": P}


MODEL = Model(
    name="moving_force",
    title="constant moving force",
    coordinates=(),
    parameters=(P,),
    contact_offsets=(sp.S.Zero,),
    energies=energies,
    outputs=outputs,
    source=str(Path(__file__).resolve()),
    units={"P": "N"},
)
