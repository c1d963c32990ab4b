"""The summary table of a crossing: peaks and RMS of the accelerations, deflection, tyre force."""

from __future__ import annotations

import numpy as np

from .result import Result, unit_of

#: (label, column) of the accelerations reported, in the paper's order of Figures 2-4
ACCELERATIONS = (
    ("driver seat", "y_s1_ddot"),
    ("passenger seat", "y_s2_ddot"),
    ("body bounce", "y_a_ddot"),
    ("body pitch", "theta_ddot"),
    ("front axle", "y_t1_ddot"),
    ("rear axle", "y_t2_ddot"),
)


def rms(signal) -> float:
    return float(np.sqrt(np.mean(np.square(signal))))


def summarize(result: Result) -> dict:
    """Scalar figures of a half-car crossing, keyed by name with units in the name."""
    out = {}
    for label, column in ACCELERATIONS:
        out[f"{label}: peak |a|"] = float(np.abs(result[column]).max())
        out[f"{label}: rms a"] = rms(result[column])
    deflection = result["midspan_deflection"]
    out["peak midspan deflection [m]"] = float(np.abs(deflection).max())
    forces = [n for n in result.names if n.startswith("tyre_force")]
    out["min tyre force [N]"] = float(min(result[n].min() for n in forces))
    out["tyre lift-off"] = bool(result["contact_loss"].any())
    return out


def format_table(result: Result, extra_rows=()) -> str:
    """A plain-text table: one row per acceleration (peak, RMS), then the bridge and tyres."""
    lines = [f"{'quantity':<22} {'peak |a|':>12} {'rms':>12}  unit"]
    for label, column in ACCELERATIONS:
        a = result[column]
        lines.append(f"{label:<22} {np.abs(a).max():12.4g} {rms(a):12.4g}  {unit_of(column)}")
    lines.extend(extra_rows)
    deflection = result["midspan_deflection"]
    lines.append(f"{'midspan deflection':<22} {np.abs(deflection).max():12.4g} "
                 f"{'':>12}  m (peak |y(L/2, t)|)")
    forces = [n for n in result.names if n.startswith("tyre_force")]
    lowest = min(result[n].min() for n in forces)
    lift = "lift-off!" if result["contact_loss"].any() else "no lift-off"
    lines.append(f"{'min tyre force':<22} {lowest:12.6g} {'':>12}  N ({lift})")
    return "\n".join(lines)
