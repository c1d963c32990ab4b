"""`vbi reproduce`: the paper's Figures 2-4, a results table over roughness realisations,
a comfort map, and the paper's three claims measured.

Every crossing is the paper's (Section 3: 72 km/h, L = 100 m, 4 modes), starting with the
front axle at the bridge entrance in static equilibrium (eq. 7's time line) and ending
when the rear axle leaves: 5.149 s, over which every metric is taken. Comfort by ISO
2631-1 (Wk, a_w, VDV, Annex C, vbi.comfort). Rough cases are averaged over seeded
realisations of the ISO 8608 profile (road.seed = 0 ... n - 1); the same seeds serve
every class and EI, so classes differ only by the amplitude sqrt(G_d(n0)) of the same
profile (common random numbers: differences between cases are paired).

Dynamic amplification: DAF = peak |y(L/2, t)| / peak |y_static(L/2, t)|, with y_static
the n-mode static midspan deflection under the static axle loads f_s1, f_s2 (eq. 3) at
the axles' positions (Crossing.static_response, the definition vbi sweep uses;
within 0.2 % of the Euler-Bernoulli beam at 4 modes).
"""

from __future__ import annotations

import math
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from . import comfort
from .crossing import Crossing
from .errors import InputError, require
from .params import Scenario
from .processes import context, frozen_heap
from .progress import progress_bar
from .result import output_names
from .study_cases import (
    APPROACH_M,
    CLAIM_CLASSES,
    CLASSES,
    FIGURES,
    FLEXIBLE_EI,
    N_SEEDS,
    PAPER_EI,
    RIGID_EI,
    Case,
    bridge_name,
    ei_text,
    study_rigidities,
)
from .summary import result_sampling_rate

COMMAND = "reproduce"

#: (label, column) of the comfort locations (Wk)
SEATS = (("driver seat", "y_s1_ddot"), ("passenger seat", "y_s2_ddot"), ("body", "y_a_ddot"))
#: (label, column) of the unsprung mass of claim (b): no comfort weighting
TYRE = ("front tyre", "y_t1_ddot")
#: the EI range of the paper's Figure 4, in which claim (a) is judged (N m^2)
EI_RANGE = (4e8, 4e11)
#: per-location quantities: (key, column header, unit)
SEAT_QUANTITIES = (("peak", "peak |a|", "m/s^2"), ("rms", "rms a", "m/s^2"),
                   ("a_w", "a_w Wk", "m/s^2"), ("vdv", "VDV Wk", "m/s^1.75"),
                   ("rms1", "rms a 1st half", "m/s^2"), ("rms2", "rms a 2nd half", "m/s^2"),
                   ("growth", "ln(rms 2nd half / rms 1st half)", "-"),
                   ("after", "peak after midspan", "-"))
TYRE_QUANTITIES = tuple(q for q in SEAT_QUANTITIES if q[0] not in ("a_w", "vdv"))
BRIDGE_QUANTITIES = (("deflection", "peak |midspan deflection|", "m"), ("daf", "DAF", "-"))


# --- one crossing -------------------------------------------------------------------------
def crossing_metrics(case: Case) -> dict:
    """Scalars of one crossing over the bridge (front axle at x >= 0; the whole record when
    case.approach = 0): for each of SEATS peak |a|, rms, Wk a_w and VDV (weighted from
    t = 0, so the filter has settled when an approach precedes the bridge); for SEATS and
    TYRE the rms over each half (split where the centre of mass passes midspan), the
    growth ln(rms 2nd half / rms 1st half) and whether the peak |a| comes after midspan
    (1 or 0); the peak |midspan deflection| (m) and the DAF."""
    scenario = case.scenario()
    crossing = Crossing(scenario)
    result = crossing.run()
    fs = result_sampling_rate(result)
    on = result["x_front"] > -1e-6  # the bridge and beyond (x_front[0] = 0 up to round-off)
    centre = result["x_front"][on] - scenario.vehicle.b1
    second = centre >= scenario.bridge.L / 2
    out = {}
    for label, column in (*SEATS, TYRE):
        a = result[column][on]
        rms1, rms2 = np.sqrt(np.mean(a[~second] ** 2)), np.sqrt(np.mean(a[second] ** 2))
        m = {"peak": float(np.abs(a).max()), "rms": float(np.sqrt(np.mean(a * a))),
             "rms1": float(rms1), "rms2": float(rms2), "growth": float(np.log(rms2 / rms1)),
             "after": float(second[np.argmax(np.abs(a))])}
        if (label, column) != TYRE:
            weighted = comfort.weight(result[column], fs, "Wk")[on]
            metrics = comfort.weighted_metrics(weighted, fs)
            m.update(a_w=metrics.a_w, vdv=metrics.vdv)
        out.update({f"{label}|{key}": value for key, value in m.items()})
    midspan = output_names([scenario.bridge.L / 2])[0]
    deflection = float(np.abs(result[f"deflection_{midspan}"][on]).max())
    out["bridge|deflection"] = deflection
    static = np.abs(result[f"static_deflection_{midspan}"][on]).max()
    out["bridge|daf"] = deflection / static
    return out


def run_cases(cases, jobs: int = 1, progress: bool = True) -> list[dict]:
    """crossing_metrics of each case, in order; `jobs` processes (vbi.processes.context:
    forked where that is safe, the heap frozen while they run: vbi.processes.frozen_heap);
    tqdm bar on stderr."""
    bar = progress_bar(total=len(cases), desc="crossings", unit="run", disable=not progress,
                       smoothing=0.1)
    with frozen_heap():
        try:
            if jobs <= 1:
                out = []
                for case in cases:
                    out.append(crossing_metrics(case))
                    bar.update()
                return out
            with context(["vbi.reproduce"]).Pool(jobs) as pool:
                out = []
                for metrics in pool.imap(crossing_metrics, cases, chunksize=16):
                    out.append(metrics)
                    bar.update()
                return out
        finally:
            bar.close()


# --- the study ------------------------------------------------------------------------------
def study_cases(classes=CLASSES, rigidities=None, seeds=N_SEEDS, approach=0.0) -> list[Case]:
    """Cases of the results table: the smooth road once per EI (deterministic), each rough
    class with `seeds` realisations (seeds 0 ... seeds - 1)."""
    rigidities = study_rigidities() if rigidities is None else tuple(rigidities)
    cases = []
    for road_class in classes:
        for EI in rigidities:
            for seed in ([0] if road_class == "smooth" else range(seeds)):
                cases.append(Case(road_class, EI, seed, approach))
    return cases


def columns() -> list[tuple[str, str, str, str]]:
    """(metric key, statistic, column header, unit) of the table's numeric columns."""
    out = []
    for group, quantities in ([(label, SEAT_QUANTITIES) for label, _ in SEATS]
                              + [(TYRE[0], TYRE_QUANTITIES), ("bridge", BRIDGE_QUANTITIES)]):
        for key, header, unit in quantities:
            name = header if group == "bridge" else f"{group} {header}"
            for stat in ("mean", "std"):
                out.append((f"{group}|{key}", stat, f"{name} {stat}", unit))
    return out


def aggregate(cases, metrics) -> list[dict]:
    """One row per (class, EI, approach): mean and sample standard deviation (ddof = 1; 0 for
    the smooth road's single deterministic run) over the realisations, and the Annex C
    label of the mean a_w at each of SEATS."""
    groups: dict[tuple, list[dict]] = {}
    for case, m in zip(cases, metrics, strict=True):
        groups.setdefault((case.road_class, case.EI, case.approach), []).append(m)
    rows = []
    for (road_class, EI, approach), runs in groups.items():
        row = {"road class": road_class, "bridge": bridge_name(EI), "EI": EI,
               "approach": approach, "realisations": len(runs)}
        for key in runs[0]:
            values = np.array([m[key] for m in runs])
            row[f"{key}|mean"] = float(values.mean())
            row[f"{key}|std"] = float(values.std(ddof=1)) if values.size > 1 else 0.0
        for label, _ in SEATS:
            row[f"{label}|comfort"] = comfort.comfort_label(row[f"{label}|a_w|mean"])
        rows.append(row)
    return rows


def find(rows, road_class: str, EI: float, approach: float = 0.0) -> dict:
    for row in rows:
        if (row["road class"], row["EI"], row["approach"]) == (road_class, EI, approach):
            return row
    raise KeyError(f"no row for class {road_class}, EI = {EI:g}, approach = {approach:g} m")


# --- the paper's claims ----------------------------------------------------------------------
def _spreads(rows, quantity: str, classes, rigidities):
    """(spread over EI at each class, spread over classes at each EI) of a row mean."""
    value = {(c, EI): find(rows, c, EI)[f"{quantity}|mean"] for c in classes for EI in rigidities}
    over_EI = {c: max(value[c, EI] for EI in rigidities) - min(value[c, EI] for EI in rigidities)
               for c in classes}
    over_class = {EI: max(value[c, EI] for c in classes) - min(value[c, EI] for c in classes)
                  for EI in rigidities}
    return over_EI, over_class


def claims(rows) -> dict:
    """The paper's claims (a)-(c) measured on the table's rows.

    (a) "bridge rigidity affects the vehicle's accelerations more than road roughness for
        classes A-D". For a quantity Q (passenger seat and body a_w, passenger seat peak),
        from rest (approach = 0): S_EI(c) = max - min of mean Q over EI in [4e8, 4e11] at
        class c; S_class(EI) = max - min of mean Q over classes A-D at that EI. The claim
        holds if min_c S_EI(c) > max_EI S_class(EI); it fails even in its weakest form
        ("for some class, rigidity matters more than roughness does at some EI") if
        max_c S_EI(c) < min_EI S_class(EI); ratio = min_EI S_class / max_c S_EI.
    (b) "roughness matters for the tyre": front tyre rms acceleration. Holds if at every EI
        it spreads over classes A-D more than it changes over EI at any class
        (min_EI S_class > max_c S_EI). Also: the factor D/A at each EI (a linear model on
        the same phases gives sqrt(G_d(D) / G_d(A)) = 8 from roughness alone) and the
        largest change over EI relative to the rigid-limit value.
    (c) "accelerations grow while the vehicle crosses and peak after midspan". Growth g =
        ln(rms while the centre of mass is beyond midspan / rms before it), per realisation.
        At a location it holds for a case if mean g > 2 standard errors (of the mean) and
        more than half the realisations peak after midspan; `holds` = for every rough case
        from rest (approach = 0). `smooth`: the bridge's own part (no roughness, one run).
        `arriving`: rows of a vehicle arriving at speed (approach > 0), whose on-bridge
        record has no start-up transient.
    """
    out = {"a": {}, "b": {}, "c": {}}
    rest = [r for r in rows if r["approach"] == 0.0]
    rigidities = sorted({r["EI"] for r in rest if EI_RANGE[0] <= r["EI"] <= EI_RANGE[1]})
    classes = [c for c in CLAIM_CLASSES
               if all(_has(rows, c, EI, 0.0) for EI in rigidities)]
    out.update(classes=classes, rigidities=rigidities)
    if len(classes) >= 2 and len(rigidities) >= 2:
        for quantity in ("passenger seat|a_w", "body|a_w", "passenger seat|peak"):
            over_EI, over_class = _spreads(rows, quantity, classes, rigidities)
            out["a"][quantity] = dict(
                over_EI=over_EI, over_class=over_class,
                max_over_EI=max(over_EI.values()), min_over_class=min(over_class.values()),
                holds=min(over_EI.values()) > max(over_class.values()),
                fails_weakest=max(over_EI.values()) < min(over_class.values()),
                ratio=min(over_class.values()) / max(over_EI.values()))
        over_EI, over_class = _spreads(rows, "front tyre|rms", classes, rigidities)
        stiffest = rigidities[-1]
        out["b"] = dict(
            over_EI=over_EI, over_class=over_class,
            relative_over_EI={c: over_EI[c] / find(rows, c, stiffest)["front tyre|rms|mean"]
                              for c in classes},
            factor_D_over_A={EI: find(rows, classes[-1], EI)["front tyre|rms|mean"]
                             / find(rows, classes[0], EI)["front tyre|rms|mean"]
                             for EI in rigidities},
            holds=min(over_class.values()) > max(over_EI.values()))
    for label in [s for s, _ in SEATS] + [TYRE[0]]:
        cases = {(r["road class"], r["EI"]): _growth(r, label) for r in rest
                 if r["road class"] in CLAIM_CLASSES}
        smooth = {r["EI"]: _growth(r, label) for r in rest if r["road class"] == "smooth"}
        arriving = {(r["road class"], r["EI"]): _growth(r, label) for r in rows
                    if r["approach"] > 0}
        out["c"][label] = dict(
            cases=cases, smooth=smooth, arriving=arriving,
            holds=bool(cases) and all(g["holds"] for g in cases.values()),
            holds_arriving={k: g["holds"] for k, g in arriving.items()})
    return out


def _has(rows, road_class, EI, approach) -> bool:
    return any((r["road class"], r["EI"], r["approach"]) == (road_class, EI, approach)
               for r in rows)


def _growth(row, label) -> dict:
    """Claim (c) at one row: mean growth g and its standard error, rms ratio exp(g), the
    fraction peaking after midspan, and whether g > 2 SE with that fraction > 1/2."""
    n = row["realisations"]
    g, se = row[f"{label}|growth|mean"], row[f"{label}|growth|std"] / math.sqrt(n)
    after = row[f"{label}|after|mean"]
    return dict(g=g, se=se, ratio=math.exp(g), after=after, n=n,
                rms1=row[f"{label}|rms1|mean"], rms2=row[f"{label}|rms2|mean"],
                holds=g > 2 * se and after > 0.5)


# --- output -----------------------------------------------------------------------------------
def write_csv(rows, path: Path) -> None:
    """results.csv: one row per case, headers `name [unit]`; atomically."""
    import csv

    from .files import atomic_write

    atomic_write(path, lambda fh: _write_rows(csv.writer(fh), rows), "--out", text=True)


def _write_rows(w, rows) -> None:
    cols = columns()
    w.writerow(["road class", "bridge", "EI [N m^2]", "approach [m]", "realisations"]
               + [f"{header} [{unit}]" for _, _, header, unit in cols]
               + [f"{label} comfort (ISO 2631-1 Annex C, of mean a_w)" for label, _ in SEATS])
    for r in rows:
        w.writerow([r["road class"], r["bridge"], repr(r["EI"]), repr(r["approach"]),
                    r["realisations"]]
                   + [repr(r[f"{key}|{stat}"]) for key, stat, _, _ in cols]
                   + [r[f"{label}|comfort"] for label, _ in SEATS])


def _pm(row, key, digits=3) -> str:
    mean, std = row[f"{key}|mean"], row[f"{key}|std"]
    if row["realisations"] == 1:
        return f"{mean:.{digits}g}"
    return f"{mean:.{digits}g} ± {std:.2g}"


def _table_rigidities() -> tuple[float, ...]:
    return (4e8, 4e9, PAPER_EI, 4e10, 4e11, RIGID_EI)


def markdown(rows, found: dict, seeds: int) -> str:
    """results.md: set-up, tables (mean ± std over realisations), the claims measured."""
    scenario = Scenario()
    b, v = scenario.bridge, scenario.vehicle
    duration = (b.L + v.b1 + v.b2) / (v.speed_kmh / 3.6)
    lines = [
        "# The paper's study reproduced: passenger comfort on a flexible bridge",
        "",
        f"Written by `vbi reproduce` ({seeds} roughness realisations per rough case). "
        f"Half car at {v.speed_kmh:g} km/h over L = {b.L:g} m, "
        f"{b.modes} modes, rho = {b.rho:g} kg/m, c = {b.c:g} N s/m^2 (paper Section 3). "
        f"Each crossing starts with the front axle at the entrance (vehicle at rest in "
        f"static equilibrium, bridge undeflected) and ends when the rear axle leaves: "
        f"every metric covers those {duration:.3f} s.",
        "",
        "- Road: ISO 8608 geometric-mean G_d(n0) per class, the paper's amplitude "
        "sqrt(4 G_d dn) (eq. 12), 0.011-2.83 cycles/m, 1000 harmonics; road.seed = 0 ... "
        f"{seeds - 1}, the same seeds for every class and EI (classes differ only by "
        "amplitude). `smooth`: no roughness, one deterministic run.",
        "- Comfort: ISO 2631-1 Wk-weighted r.m.s. a_w and VDV of the vertical "
        "acceleration of the seat masses (y_s1, y_s2) and the body's centre (y_a); the "
        "label is Annex C's for the mean a_w (bands overlap; a band wins from its lower "
        "bound).",
        f"- `rigid`: the rigid-road limit, EI = {ei_text(RIGID_EI)} N m^2 (tests show it gives "
        "the a_w of a rigid road with the same profile to 1e-4); `paper`: EI = 3.6018e10 "
        "N m^2.",
        "- DAF = peak |midspan deflection| / static midspan deflection of the 4-mode model "
        "under f_s1, f_s2 (eq. 3) with the centre of mass at midspan. At the rigid limit "
        "the static deflection is 4 micrometres and the DAF measures the roughness-driven "
        "tyre forces instead.",
        "- Claim (c): growth = r.m.s. acceleration while the centre of mass is beyond "
        "midspan over that before it (results.csv holds its logarithm and both halves); "
        "peak after midspan: fraction of realisations whose peak |a| comes after the "
        "centre passes midspan.",
        "- Peak midspan deflection is taken during the crossing only: on the most flexible "
        "bridges (f_1 = 0.02 Hz at EI = 4e8) the largest deflection comes after the "
        "vehicle has left, outside the record, hence DAF < 1 there.",
        "- Mean ± sample standard deviation over realisations. All EI of the sweep are in "
        "results.csv; the tables show decades, the paper's EI (3.6018e10) and the rigid "
        "limit.",
        "",
        *answer_markdown(rows),
    ]
    shown = [r for r in rows if r["approach"] == 0.0 and r["EI"] in _table_rigidities()]
    for label, _ in SEATS:
        lines += [f"## {label}", "",
                  "| class | EI [N m^2] | peak [m/s^2] | rms [m/s^2] | a_w [m/s^2] | "
                  "VDV [m/s^1.75] | comfort (of mean a_w) |",
                  "|---|---|---|---|---|---|---|"]
        for r in shown:
            lines.append(f"| {r['road class']} | {r['bridge']} | {_pm(r, label + '|peak')} | "
                         f"{_pm(r, label + '|rms')} | {_pm(r, label + '|a_w')} | "
                         f"{_pm(r, label + '|vdv')} | {r[label + '|comfort']} |")
        lines.append("")
    lines += ["## front tyre and bridge", "",
              "| class | EI [N m^2] | tyre peak [m/s^2] | tyre rms [m/s^2] | "
              "peak midspan deflection [m] | DAF [-] |", "|---|---|---|---|---|---|"]
    for r in shown:
        lines.append(f"| {r['road class']} | {r['bridge']} | {_pm(r, 'front tyre|peak')} | "
                     f"{_pm(r, 'front tyre|rms')} | {_pm(r, 'bridge|deflection')} | "
                     f"{_pm(r, 'bridge|daf')} |")
    lines += ["", *claims_markdown(rows, found), ""]
    return "\n".join(lines)


def answer_markdown(rows) -> list[str]:
    """The paper's question answered: passenger seat a_w and its Annex C label per class at
    the most flexible, the paper's and the stiffest EI and at the rigid limit."""
    columns = [EI for EI in (FLEXIBLE_EI, PAPER_EI, 4e11, RIGID_EI)
               if any(r["EI"] == EI for r in rows)]
    lines = ["## The answer: passenger seat a_w [m/s^2] (mean ± std) and comfort", "",
             "| class | " + " | ".join(_ei_header(EI) for EI in columns) + " |",
             "|---|" + "---|" * len(columns)]
    for road_class in ("smooth", *CLASSES):
        cells = [f"{_pm(r, 'passenger seat|a_w')} ({r['passenger seat|comfort']})"
                 for EI in columns if _has(rows, road_class, EI, 0.0)
                 for r in [find(rows, road_class, EI)]]
        if len(cells) == len(columns):
            lines.append(f"| {road_class} | " + " | ".join(cells) + " |")
    return lines + [""]


def _ei_header(EI: float) -> str:
    name = {PAPER_EI: " (paper)", RIGID_EI: " (rigid limit)"}.get(EI, "")
    return f"EI = {ei_text(EI)} N m^2{name}"


def claims_markdown(rows, found: dict) -> list[str]:
    """The claims section of results.md, with the measured numbers."""
    lines = ["## The paper's claims, measured", ""]
    rig = found["rigidities"]
    if found["a"]:
        lines.append(f"**(a) bridge rigidity affects the vehicle's accelerations more than road "
                     f"roughness (classes {', '.join(found['classes'])})**: spread of the mean "
                     f"over EI in [{ei_text(rig[0])}, {ei_text(rig[-1])}] N m^2 ({len(rig)} "
                     "values) at fixed class vs. over the classes at fixed EI.")
        lines.append("")
        for quantity, a in found["a"].items():
            verdict = ("holds" if a["holds"] else "does not hold" if a["fails_weakest"]
                       else "holds only for some classes/EI")
            per_class = ", ".join(f"{c} {s:.3g}" for c, s in a["over_EI"].items())
            lines.append(f"- {quantity.replace('|', ' ')}: over EI {per_class} m/s^2; over "
                         f"classes {a['min_over_class']:.3g} to "
                         f"{max(a['over_class'].values()):.3g} m/s^2: roughness spreads it at "
                         f"least {a['ratio']:.1f} times more than rigidity: **{verdict}**.")
        if _has(rows, "A", FLEXIBLE_EI, 0.0) and _has(rows, "B", PAPER_EI, 0.0):
            a_peak = found["a"]["passenger seat|peak"]["over_EI"]["A"]
            step = (find(rows, "B", PAPER_EI)["passenger seat|peak|mean"]
                    - find(rows, "A", PAPER_EI)["passenger seat|peak|mean"])
            lines.append(f"- Where rigidity shows: on class A the passenger seat peak spreads "
                         f"by {a_peak:.3g} m/s^2 over EI, against one class step (A to B at "
                         f"the paper's EI: {step:.3g} m/s^2); its a_w by "
                         f"{found['a']['passenger seat|a_w']['over_EI']['A']:.3g} m/s^2 ("
                         + ", ".join(f"{bridge_name(EI)}: "
                                     f"{find(rows, 'A', EI)['passenger seat|a_w|mean']:.3g}"
                                     for EI in found["rigidities"] if EI in _table_rigidities())
                         + " m/s^2).")
    if found["b"]:
        b = found["b"]
        lines += ["", f"**(b) roughness matters for the tyre** (front tyre rms): over classes "
                  f"{min(b['over_class'].values()):.3g} to {max(b['over_class'].values()):.3g}"
                  f" m/s^2 (D/A = {min(b['factor_D_over_A'].values()):.2f} to "
                  f"{max(b['factor_D_over_A'].values()):.2f}; roughness alone gives 8); over EI"
                  f" at most {max(b['relative_over_EI'].values()):.1%} of its value: "
                  f"**{'holds' if b['holds'] else 'does not hold'}**, and rigidity hardly "
                  "matters for the tyre.", ""]
    lines.append("**(c) accelerations grow while the vehicle crosses and peak after midspan**: "
                 "growth = rms while the centre of mass is beyond midspan / rms before it "
                 "(geometric mean over realisations), after = fraction of realisations "
                 "peaking beyond midspan; holds where ln(growth) > 2 standard errors and "
                 "after > 0.5.")
    lines.append("")
    shown = set(_table_rigidities())
    for label, c in found["c"].items():
        if not c["cases"]:
            continue
        ratio = [v["ratio"] for v in c["cases"].values()]
        t = [v["g"] / v["se"] if v["se"] > 0 else math.inf for v in c["cases"].values()]
        after = [v["after"] for v in c["cases"].values()]
        text = (f"- {label}, from rest: growth {min(ratio):.2f} to {max(ratio):.2f} "
                f"(ln growth / SE {min(t):.1f} to {max(t):.1f}), after {min(after):.2f} to "
                f"{max(after):.2f} over classes A-D x EI: "
                f"**{'holds' if c['holds'] else 'does not hold'}**")
        smooth = {EI: v for EI, v in c["smooth"].items() if EI in shown and EI != RIGID_EI}
        if smooth:
            text += ("; smooth road (the bridge's own part): growth " + ", ".join(
                f"{bridge_name(EI)} {v['ratio']:.2f}" for EI, v in smooth.items()))
        lines.append(text + ".")
        if c["arriving"]:
            lines.append(f"  - arriving at speed ({APPROACH_M:g} m approach, no start-up "
                         "transient): " + "; ".join(
                             f"class {k[0]} EI {bridge_name(k[1])} growth {v['ratio']:.2f} "
                             f"(ln/SE {v['g'] / v['se']:.1f}), after {v['after']:.2f}: "
                             f"{'holds' if v['holds'] else 'does not hold'}"
                             for k, v in c["arriving"].items()))
    seats = [found["c"][label] for label in ("passenger seat", "body") if label in found["c"]]
    if seats and all(c["holds"] and c["arriving"] for c in seats):
        stiff = all(not c["holds_arriving"][k] for c in seats for k in c["arriving"]
                    if k[1] >= PAPER_EI)
        flexible = all(c["holds_arriving"].get(("A", FLEXIBLE_EI), False) for c in seats)
        if stiff:
            lines.append(
                "- Reading: from rest the seats and body build up over the first half "
                "(the passenger seat alone decays at c_s2 / (2 m_s2) = 0.41 1/s: a time "
                "constant of about 2.4 s, half the crossing), so (c) holds on any bridge, "
                "rigid included; arriving at speed it vanishes on the paper's and stiffer bridges"
                + (", and stays on class A at EI = 4e8, where the bridge itself makes the "
                   "accelerations grow." if flexible else "."))
    transient = [r for r in rows if r["approach"] > 0]
    if transient:
        lines += ["", f"Start-up transient of the passenger seat: from rest at the entrance "
                  f"(the paper's time line) vs. arriving after {APPROACH_M:g} m at speed "
                  "(same road on the bridge, metrics over the bridge only); rms [m/s^2] over "
                  "the halves before and beyond midspan:", "",
                  "| class | EI [N m^2] | a_w from rest | a_w arriving | 1st half from rest "
                  "| 1st half arriving | 2nd half from rest | 2nd half arriving |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in transient:
            rest = find(rows, r["road class"], r["EI"])
            cells = [f"{_pm(row, 'passenger seat|' + key)}" for key in ("a_w", "rms1", "rms2")
                     for row in (rest, r)]
            lines.append(f"| {r['road class']} | {r['bridge']} | " + " | ".join(cells) + " |")
    return lines


def comfort_map(rows, path: Path) -> Path:
    from .plot import plot_comfort_map

    curves = {}
    colours = dict(zip(CLASSES, (OKABE_ITO["blue"], OKABE_ITO["bluish green"],
                                 OKABE_ITO["orange"], OKABE_ITO["vermillion"],
                                 OKABE_ITO["reddish purple"]), strict=True))
    for road_class in ("smooth", *CLASSES):
        sweep = sorted((r for r in rows if r["road class"] == road_class
                        and r["approach"] == 0.0 and r["EI"] != RIGID_EI), key=lambda r: r["EI"])
        if not sweep:
            continue
        rigid = find(rows, road_class, RIGID_EI)["passenger seat|a_w|mean"] \
            if _has(rows, road_class, RIGID_EI, 0.0) else None
        label = ("smooth road (bridge only)" if road_class == "smooth"
                 else f"class {road_class}")
        curves[label] = dict(
            EI=[r["EI"] for r in sweep], mean=[r["passenger seat|a_w|mean"] for r in sweep],
            std=None if road_class == "smooth" else [r["passenger seat|a_w|std"] for r in sweep],
            rigid=None if road_class == "smooth" else rigid,
            color=colours.get(road_class, OKABE_ITO["black"]))
    n = max(r["realisations"] for r in rows)
    return plot_comfort_map(
        curves, path, reference_EI=PAPER_EI,
        title=f"Passenger seat comfort crossing the bridge at 72 km/h: ISO 2631-1 a$_w$ over the "
              f"5.15 s crossing\nmean ± std over {n} ISO 8608 realisations per class; zones: "
              "Annex C comfort reactions")


#: Okabe & Ito (2008), "Color Universal Design": distinguishable with every common colour
#: vision deficiency
OKABE_ITO = {"black": "#000000", "orange": "#E69F00", "sky blue": "#56B4E9",
             "bluish green": "#009E73", "yellow": "#F0E442", "blue": "#0072B2",
             "vermillion": "#D55E00", "reddish purple": "#CC79A7"}
#: Figs 2-4: one colour and one line style per curve (a curve is told by either)
CURVE_STYLES = (dict(color=OKABE_ITO["blue"], ls="-", lw=1.6),
                dict(color=OKABE_ITO["vermillion"], ls="--", lw=1.3),
                dict(color=OKABE_ITO["bluish green"], ls="-.", lw=1.1),
                dict(color=OKABE_ITO["black"], ls=":", lw=1.2))
#: curves whose r.m.s. difference is below this fraction of their r.m.s. hide each other
COINCIDE = 0.10


def _figure_styles(runs) -> dict[str, dict]:
    """Fig 2-4 styles: a distinct Okabe-Ito colour and line style per curve, drawn in order
    (later on top, thinner), so a curve hidden under another still shows its dashes."""
    return {label: dict(CURVE_STYLES[k % len(CURVE_STYLES)], zorder=2 + k)
            for k, (label, _) in enumerate(runs)}


def rms_difference(a, b) -> float:
    """r.m.s. of b - a over the r.m.s. of a."""
    return float(np.sqrt(np.mean((b - a) ** 2) / np.mean(a * a)))


def coinciding(results: dict, column: str, tolerance: float = COINCIDE) -> list[tuple]:
    """Groups of labels whose histories of `column` all differ pairwise by an r.m.s. below
    `tolerance` x the r.m.s. (`rms_difference`): in a figure they hide each other. Each
    group is (labels, the largest pairwise difference)."""
    groups: list[list[str]] = []
    for label in results:
        for group in groups:
            if all(rms_difference(results[g][column], results[label][column]) < tolerance
                   for g in group):
                group.append(label)
                break
        else:
            groups.append([label])
    return [(tuple(g), max(rms_difference(results[a][column], results[b][column])
                           for k, a in enumerate(g) for b in g[k + 1:]))
            for g in groups if len(g) > 1]


def _group_text(labels, d: float) -> str:
    """'class A, EI = 4e10, 4e11 (<= 7.2 % rms apart)' from figure labels."""
    parts = [label.replace(" N m$^2$", "").split(", ") for label in labels]
    same = [x for x in parts[0] if all(x in p for p in parts)]
    rest = [", ".join(x for x in p if x not in same) for p in parts]
    if all(r.startswith("EI = ") for r in rest):
        rest = ["EI = " + ", ".join(r[5:] for r in rest)]
    return f"{', '.join(same + rest)} (<= {d:.1%} rms apart)"


def figures(directory: Path) -> list[Path]:
    """Figures 2-4 (one realisation, seed 1) into `directory`; curves that coincide
    (`coinciding`) are named in the legend and the title."""
    from .plot import PANELS, plot_accelerations

    scenario = Scenario()
    midspan_front = scenario.bridge.L / 2 + scenario.vehicle.b1
    paths = []
    for stem, title, runs in FIGURES:
        results = {label: Crossing(case.scenario()).run() for label, case in runs}
        notes = {}
        for _, column in PANELS:
            groups = coinciding(results, column)
            if groups:
                notes[column] = "nearly coincide: " + ";\n".join(_group_text(*g) for g in groups)
        paths.append(plot_accelerations(
            results, directory / f"{stem}.png",
            title=f"{title}\nhalf car at 72 km/h, one ISO 8608 realisation (road.seed = "
                  f"{runs[0][1].seed}); later curves are drawn on top, thinner",
            marks={"vehicle's centre at midspan": midspan_front},
            styles=_figure_styles(runs), notes=notes))
    return paths


#: what reproduce writes into its folder
OUTPUTS = ("fig2.png", "fig3.png", "fig4.png", "comfort_map.png", "results.csv", "results.md")
#: memory per case held until the table is made: its 32 metrics (1.75 KiB measured with
#: tracemalloc), twice for aggregate's copies
BYTES_PER_CASE = 4096


def case_count(seeds: int, classes=CLASSES, rigidities=None) -> int:
    """Crossings of a study (`study_cases` plus the arriving cases), without building it."""
    n_ei = len(study_rigidities() if rigidities is None else tuple(rigidities))
    arriving = sum(c in classes for c in ("A", "C")) * 3 * seeds
    return n_ei * (1 + len(classes) * seeds) + arriving


def usable_cores() -> int:
    """Cores this process may run on (its affinity), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def cap_jobs(jobs: int) -> int:
    """`jobs`, capped at `usable_cores` with a message on stderr."""
    cores = usable_cores()
    if jobs > cores:
        sys.stderr.write(f"vbi: --jobs {jobs} capped at {cores}, the cores this process may "
                         "use\n")
        return cores
    return jobs


def check_out_folder(out: Path) -> Path:
    """--out: a new folder, or one holding only reproduce's OUTPUTS (it is replaced whole);
    its parent must exist and be writable. Stale temporaries of a killed run are removed
    (a folder caught between the renames of its commit is put back first)."""
    from .files import clean_stale_temporaries

    out = Path(out).absolute()
    if not out.name:
        raise InputError(f"--out: {out} is not allowed; allowed: a folder below another")
    clean_stale_temporaries(out.parent)
    if not out.parent.is_dir():
        raise InputError(f"--out: folder {out.parent} does not exist; create it first")
    if out.exists() and not out.is_dir():
        raise InputError(f"--out: {out} exists and is not a folder")
    if not os.access(out.parent, os.W_OK | os.X_OK):
        raise InputError(f"--out: folder {out.parent} is not writable")
    if out.is_dir():
        foreign = sorted(set(os.listdir(out)) - set(OUTPUTS))
        if foreign:
            shown = ", ".join(foreign[:3]) + (", ..." if len(foreign) > 3 else "")
            raise InputError(f"--out: {out} holds files vbi reproduce does not write ({shown});"
                             " it replaces the folder whole; allowed: a new folder or one "
                             "written by vbi reproduce")
    return out


def reproduce(out: Path, seeds: int = N_SEEDS, jobs: int = 1, progress: bool = True,
              classes=CLASSES, rigidities=None) -> dict:
    """Run the study, write fig2-4.png, results.csv, results.md, comfort_map.png into `out`
    (created if missing). Everything is written into a staging folder beside `out`, which
    then replaces `out` whole (`files.commit_folder`): a kill at any moment leaves the old
    folder or the new one. `classes`, `rigidities` (N m^2): the rough classes and EI
    values of the table (default: CLASSES, study_rigidities()). The rows' memory is
    checked against the budget and `jobs` capped at the cores before anything runs."""
    from .budget import check_memory
    from .files import atomic_write_text, commit_folder, staging_folder

    out = check_out_folder(out)
    count = case_count(seeds, classes, rigidities)
    check_memory("--seeds", BYTES_PER_CASE * count,
                 f"{count:.4g} crossings ({seeds} realisations per rough case)")
    jobs = cap_jobs(jobs)
    start = time.perf_counter()
    cases = study_cases(("smooth", *classes), rigidities, seeds=seeds)
    arriving = [Case(c, EI, seed, APPROACH_M) for c in ("A", "C") if c in classes
                for EI in (FLEXIBLE_EI, PAPER_EI, RIGID_EI) for seed in range(seeds)]
    metrics = run_cases(cases + arriving, jobs=jobs, progress=progress)
    rows = aggregate(cases + arriving, metrics)
    found = claims(rows)
    staging = staging_folder(out)
    try:
        figures(staging)
        comfort_map(rows, staging / "comfort_map.png")
        write_csv(rows, staging / "results.csv")
        atomic_write_text(staging / "results.md", markdown(rows, found, seeds), "--out")
        commit_folder(staging, out)
    finally:
        shutil.rmtree(staging, ignore_errors=True)  # after a failure: nothing is left
    return dict(rows=rows, claims=found, elapsed_s=time.perf_counter() - start)


# --- command line -----------------------------------------------------------------------------
def configure(subparsers) -> None:
    parser = subparsers.add_parser(
        COMMAND, help="reproduce the paper's Figs 2-4, a results table and a comfort map",
        description="Run the paper's study: Figures 2-4 (fig2.png, fig3.png, fig4.png), "
                    "results.csv and results.md (mean and std over roughness realisations "
                    "per road class and EI), comfort_map.png (passenger a_w against EI over "
                    "the ISO 2631-1 comfort bands) and the paper's claims measured.")
    parser.add_argument("--out", type=Path, default=Path("figures"),
                        help="output folder (default: figures; created if missing)")
    parser.add_argument("--seeds", type=int, default=N_SEEDS,
                        help=f"roughness realisations per rough case (default {N_SEEDS}, >= 2)")
    parser.add_argument("--jobs", type=int, default=min(2, usable_cores()),
                        help="worker processes (default: 2, or 1 on a single core; at most "
                             "the cores this process may use)")
    parser.set_defaults(run=run)


def run(args) -> int:
    if args.seeds < 2:
        raise InputError(f"--seeds: {args.seeds} is not allowed; need >= 2 for a standard "
                         "deviation")
    if args.jobs < 1:
        raise InputError(f"--jobs: {args.jobs} is not allowed; need >= 1")
    require(f"vbi {COMMAND}", "study", "tqdm")  # its progress bar
    done = reproduce(args.out, seeds=args.seeds, jobs=args.jobs)
    names = ", ".join(OUTPUTS)
    print(f"wrote {names} to {args.out}/ in {done['elapsed_s']:.1f} s")
    return 0
