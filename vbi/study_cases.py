"""The cases of the paper's study (Section 3, Figures 2-4) and of our comfort study.

The paper's bridge has EI = 207 GPa x 0.174 m^4 = 3.6018e10 N m^2; Figure 4 sweeps
EI = 4e8 ... 4e11 N m^2 on class A. Figures 2 and 3 show "different EI" without listing
them: we take the paper's EI and the most flexible of Figure 4 (4e8 N m^2), and say so
in their titles.

"Rigid" is the rigid-road limit, approximated by EI = 1e14 N m^2: its static midspan
deflection under the car is 4.4e-6 m against a class-A profile's r.m.s. of 5.6 mm, and
tests/test_reproduce.py shows it gives the a_w of a rigid road with the same profile.
"""

from __future__ import annotations

from dataclasses import dataclass

from .params import Scenario

#: the paper's flexural rigidity, E = 207 GPa, I = 0.174 m^4 (N m^2)
PAPER_EI = 207e9 * 0.174
#: the flexible bridge of Figures 2 and 3 (our choice: Figure 4's most flexible), N m^2
FLEXIBLE_EI = 4e8
#: Figure 4's sweep, N m^2
FIG4_EI = (4e8, 4e9, 4e10, 4e11)
#: the rigid-road limit (see the module docstring), N m^2
RIGID_EI = 1e14
#: the comfort map's sweep: quarter decades from 4e8 to 4e11 N m^2 (13 values, holding Fig 4's)
SWEEP_EI = tuple(4e8 * 10 ** (k / 4) for k in range(13))
#: ISO 8608 classes of the study (geometric-mean G_d(n0)); "smooth" is the reference
CLASSES = ("A", "B", "C", "D", "E")
#: the classes the paper's claims speak of
CLAIM_CLASSES = ("A", "B", "C", "D")
#: roughness realisations (phase seeds) per rough case
N_SEEDS = 20
#: the road seed of the single realisation drawn in Figures 2-4 (the scenario default)
FIGURE_SEED = 1
#: distance at speed before the bridge for the start-up transient check, m: 300 m at 20 m/s
#: is 15 s, 6 time constants 2 m_s2 / c_s2 = 2.4 s of the passenger seat (zeta = 3 %)
APPROACH_M = 300.0


@dataclass(frozen=True)
class Case:
    """One crossing: ISO 8608 class (or "smooth"), flexural rigidity EI (N m^2), road seed,
    rigid road before the bridge (m)."""

    road_class: str
    EI: float
    seed: int = FIGURE_SEED
    approach: float = 0.0

    def scenario(self, base: Scenario | None = None) -> Scenario:
        return (base or Scenario()).replace(**{
            "road.class": self.road_class, "bridge.EI": self.EI, "road.seed": self.seed,
            "run.approach": self.approach})


def ei_text(EI: float, digits: int = 3) -> str:
    """EI in the paper's style: 4e8, 3.6e10 (N m^2 left to the caller)."""
    mantissa, exponent = f"{EI:.{digits}e}".split("e")
    return f"{float(mantissa):g}e{int(exponent)}"


def bridge_name(EI: float) -> str:
    """'rigid', 'paper' or the EI value, for labels and tables."""
    if EI == RIGID_EI:
        return "rigid"
    if EI == PAPER_EI:
        return "paper"
    return ei_text(EI)


def study_rigidities() -> tuple[float, ...]:
    """The EI values of the results table, ascending, then the rigid limit (N m^2)."""
    return tuple(sorted({*SWEEP_EI, PAPER_EI})) + (RIGID_EI,)


#: Figures 2-4: (file stem, title, [(legend label, Case)])
FIGURES = (
    ("fig2", "Fig. 2: road classes A, B; EI = paper's 3.60e10 and flexible 4e8 N m$^2$ "
     "(our choice: the paper does not list Fig. 2's EI)",
     [(f"class {c}, EI = {bridge_label} N m$^2$", Case(c, EI))
      for c in "AB" for EI, bridge_label in ((PAPER_EI, "3.60e10"), (FLEXIBLE_EI, "4e8"))]),
    ("fig3", "Fig. 3: road classes C, D; EI = paper's 3.60e10 and flexible 4e8 N m$^2$ "
     "(our choice: the paper does not list Fig. 3's EI)",
     [(f"class {c}, EI = {bridge_label} N m$^2$", Case(c, EI))
      for c in "CD" for EI, bridge_label in ((PAPER_EI, "3.60e10"), (FLEXIBLE_EI, "4e8"))]),
    ("fig4", "Fig. 4: road class A, EI = 4e8, 4e9, 4e10, 4e11 N m$^2$",
     [(f"class A, EI = {ei_text(EI)} N m$^2$", Case("A", EI)) for EI in FIG4_EI]),
)
