"""The [bridge] section to a ModalBridge: validation, the choice of source, damping.

Reads these attributes of any object (the scenario's bridge section; missing ones take
the defaults in `DEFAULTS`):

    L [m], spans [m], supports ("pinned" | "fixed" | "free" | "sliding", one per support
    point: len(spans) + 1), EI [N m^2], rho [kg/m], sections [{start, end, EI?, rho?}],
    springs [{x, vertical [N/m], rotational [N m/rad]}], damage [{x, extent, severity}],
    damping ("viscous" | "modal" | "rayleigh"), c [N s/m^2], zeta [-], alpha [1/s],
    beta [s], modes, method ("auto" | "analytic" | "fe"), elements, modes_file, outputs [m]

Damping c_j of q_j'' + c_j q_j' + omega_j^2 q_j = Q_j:
- "viscous": the paper's R = 1/2 int c y_t^2 dx (c per unit length), so
  C_jk = c int phi_j phi_k dx; only the diagonal c_j = c int phi_j^2 dx is kept (it is
  the whole matrix, c / mu, when mu is uniform; with varying mu the off-diagonal terms
  are dropped);
- "modal": c_j = 2 zeta_j omega_j (zeta one value or one per mode);
- "rayleigh": C = alpha M + beta K, so c_j = alpha + beta omega_j^2 exactly.

Error messages name fields as `bridge.damage[1].x` (list indices from 0).
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Mapping

import numpy as np

from ..errors import InputError
from . import analytic, fe
from .modal import SUPPORT_KINDS, ModalBridge, Sections, Support, _frozen

DEFAULTS = dict(L=100.0, spans=(), supports=(), EI=207e9 * 0.174, rho=20000.0, sections=(),
                springs=(), damage=(), damping="viscous", c=1750.0, zeta=0.02, alpha=0.0,
                beta=0.0, modes=4, method="auto", elements=0, modes_file="", outputs=())
DAMPING_KINDS = ("viscous", "modal", "rayleigh")
METHODS = ("auto", "analytic", "fe")
_TABLE_KEYS = {"sections": {"start", "end", "EI", "rho"},
               "springs": {"x", "vertical", "rotational"},
               "damage": {"x", "extent", "severity"}}


def from_config(section) -> ModalBridge:
    """The bridge of a [bridge] section (module docstring); InputError naming the field
    on bad input. Cached by the section's values, so a study's realisations share one."""
    key = _key(section)
    return _build(key)


def sine_frequency_limit(section) -> float | None:
    """omega_n = (n pi / L)^2 sqrt(EI / rho), rad/s, of the highest mode of a bridge that is
    built as the analytic span (one uniform pinned span), from its fields alone (nothing is
    built); None for another bridge. A run whose RK4 step cannot follow this mode alone is
    refused before its mode tables are made (vbi.crossing)."""
    try:
        return _sine_frequency_limit(_key(section))
    except InputError:
        return None  # reported when the bridge is built


@functools.lru_cache(maxsize=64)
def _sine_frequency_limit(key: tuple) -> float | None:
    """sine_frequency_limit of a checked section key (once per key: a study's realisations
    share it)."""
    v = dict(key)
    try:
        spans, length, supports, sections, springs = _layout(key)
        plain = (len(spans) == 1 and all(s.kind == "pinned" for s in supports)
                 and not springs and sections.is_uniform)
    except InputError:
        return None  # reported when the bridge is built
    n = v["modes"]
    if v["modes_file"] or not plain or v["method"] == "fe" or isinstance(n, bool) \
            or not isinstance(n, (int, np.integer)) or n < 1:
        return None
    return (n * np.pi / length) ** 2 * float(np.sqrt(sections.EI[0] / sections.mu[0]))


def output_positions(section, bridge: ModalBridge) -> np.ndarray:
    """bridge.outputs (m), or the midspan of each span by default."""
    outputs = _get(section, "outputs")
    if outputs is None or len(outputs) == 0:
        x = [s.x for s in bridge.supports if s.kind != "spring"]
        return 0.5 * (np.array(x[:-1]) + np.array(x[1:]))
    out = np.array([_number(f"bridge.outputs[{i}]", v) for i, v in enumerate(outputs)])
    for i, v in enumerate(out):
        if not 0 <= v <= bridge.length:
            raise InputError(f"bridge.outputs[{i}]: {v:g} m is outside the bridge "
                             f"(0 to {bridge.length:g} m)")
    return out


# ---- reading and checking ---------------------------------------------------------

def _given(section) -> Mapping:
    """The values a section gives, by field name: a dict, or a params.Section's values."""
    if isinstance(section, dict):
        return section
    values = getattr(section, "_values", None)
    if isinstance(values, dict):
        return values
    if isinstance(section, Mapping):
        return section
    return {name: getattr(section, name) for name in DEFAULTS if hasattr(section, name)}


def _get(section, name):
    return _given(section).get(name, DEFAULTS[name])


def _number(name, value, rule="finite") -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"bridge.{name.removeprefix('bridge.')}: {value!r} is not allowed; "
                         "it must be a number")
    value = float(value)
    name = f"bridge.{name.removeprefix('bridge.')}"
    if not math.isfinite(value):
        raise InputError(f"{name}: {value} is not allowed; it must be finite")
    if rule == "positive" and not value > 0:
        raise InputError(f"{name}: {value:g} is not allowed; it must be > 0")
    if rule == "nonnegative" and not value >= 0:
        raise InputError(f"{name}: {value:g} is not allowed; it must be >= 0")
    return value


def _list(name, value) -> list:
    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__"):
        raise InputError(f"bridge.{name}: {value!r} is not allowed; it must be a list")
    return list(value)


def _tables(name, value) -> list[dict]:
    """A list of tables as dicts, unknown keys refused."""
    out = []
    for i, table in enumerate(_list(name, value)):
        if not isinstance(table, Mapping):
            table = getattr(table, "__dict__", None)
        if not isinstance(table, Mapping):
            raise InputError(f"bridge.{name}[{i}]: {value[i]!r} is not allowed; it must be a "
                             f"table with keys {', '.join(sorted(_TABLE_KEYS[name]))}")
        unknown = set(table) - _TABLE_KEYS[name]
        if unknown:
            raise InputError(f"bridge.{name}[{i}]: unknown key {sorted(unknown)[0]!r}; "
                             f"allowed: {', '.join(sorted(_TABLE_KEYS[name]))}")
        out.append(dict(table))
    return out


def _key(section) -> tuple:
    """The section's values, checked for type, as a hashable tuple."""
    given = _given(section)
    values = {name: given.get(name, default) for name, default in DEFAULTS.items()}
    for name in ("spans", "supports", "outputs"):
        values[name] = tuple(_list(name, values[name]))
    for name in _TABLE_KEYS:
        values[name] = tuple(tuple(sorted(t.items())) for t in _tables(name, values[name]))
    zeta = values["zeta"]
    if not isinstance(zeta, (int, float, np.integer, np.floating)):
        if isinstance(zeta, (str, bytes, Mapping)) or not hasattr(zeta, "__len__"):
            raise InputError(f"bridge.zeta: {zeta!r} is not allowed; it must be a number or "
                             "a list of one per mode")
        values["zeta"] = tuple(zeta)
    for name in ("modes", "elements"):
        values[name] = _count(name, values[name])
    values["modes_file"] = str(values["modes_file"] or "")
    for name, value in values.items():
        try:
            hash(value)
        except TypeError:
            raise InputError(f"bridge.{name}: {value!r} is not allowed") from None
    stamp = ()
    if values["modes_file"]:
        try:
            info = os.stat(values["modes_file"])
            stamp = (info.st_mtime_ns, info.st_size)
        except OSError:
            stamp = None
    return tuple(values.items()) + (("_file_stamp", stamp),)


def _count(name, value):
    """An int from an int or an integral float; anything else is returned for the check."""
    if isinstance(value, (float, np.floating)) and math.isfinite(value) and value == int(value):
        return int(value)
    return value


@functools.lru_cache(maxsize=64)
def _layout(key: tuple) -> tuple:
    """(spans, length, supports, sections, springs) of a checked section key, each field
    checked (InputError naming it): what the step check before the build
    (`_sine_frequency_limit`) and the build itself read, parsed once per key."""
    v = dict(key)
    spans, length = _spans(v)
    return (tuple(spans), length, tuple(_supports(v, spans)), _sections(v, length),
            tuple(_springs(v, length)))


@functools.lru_cache(maxsize=64)
def _build(key: tuple) -> ModalBridge:
    v = dict(key)
    spans, length, supports, sections, springs = _layout(key)
    n = v["modes"]
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise InputError(f"bridge.modes: {n!r} is not allowed; it must be an integer >= 1")
    method = v["method"]
    if method not in METHODS:
        raise InputError(f"bridge.method: {method!r} is not one of {', '.join(METHODS)}")
    elements = v["elements"]
    if isinstance(elements, bool) or not isinstance(elements, (int, np.integer)) \
            or elements < 0:
        raise InputError(f"bridge.elements: {elements!r} is not allowed; it must be an "
                         "integer >= 0 (0: automatic)")
    points = supports + springs
    plain = (len(spans) == 1 and all(s.kind == "pinned" for s in supports) and not springs
             and sections.is_uniform and not elements)  # elements asked for: the FE beam
    if elements and (method == "analytic" or v["modes_file"]):
        source = "bridge.method = 'analytic'" if method == "analytic" else "bridge.modes_file"
        raise InputError(f"bridge.elements: {elements} is not used with {source}; elements "
                         "are the finite-element beam's (bridge.method = 'fe' or 'auto')")
    if not v["modes_file"]:
        _check_memory(n, elements, len(spans), method == "analytic" or (method == "auto"
                                                                        and plain))
    if v["modes_file"]:
        if method != "auto":
            raise InputError(f"bridge.method: {method!r} conflicts with bridge.modes_file "
                             "(the modes come from the file); use 'auto'")
        from .modes_file import read_modes
        bridge = read_modes(v["modes_file"], sections, points, n)
    elif method == "analytic" or (method == "auto" and plain):
        if not plain:
            raise InputError("bridge.method: 'analytic' needs one uniform pinned-pinned span "
                             "without springs, sections or damage; use 'fe' or 'auto'")
        bridge = analytic.simply_supported(length, sections.EI[0], sections.mu[0], n)
    else:
        breakpoints = np.unique(np.concatenate([sections.edges, [s.x for s in points]]))
        bridge = fe.modal_bridge(sections, points, breakpoints, n, int(elements),
                                 _describe(spans, supports, springs, v))
    return _with_damping(bridge, v)


#: float64 arrays of (points x modes) at the peak of building a bridge and of its stability
#: bound (`max_shape_square`), measured with tracemalloc: 3.0 (sines), 54 (FE)
_PEAK_TABLES = {True: 4, False: 60}


def _check_memory(n: int, elements: int, spans: int, sines: bool) -> None:
    """Refuse (vbi.budget) a bridge whose mode tables would exceed the memory budget, before
    any is allocated: sines are sampled at 20 n + 1 points, an FE beam has elements + 1
    nodes (automatic: about 10 per half-wavelength of mode n, at least 20 per span)."""
    from ..budget import check_memory

    if sines:
        count = analytic._SAMPLES_PER_HALF_WAVE * n + 1
    else:
        count = (elements or max(fe.ELEMENTS_PER_HALF_WAVE * n,
                                 fe.ELEMENTS_PER_SPAN * spans)) + 1
    check_memory("bridge.elements" if elements and not sines else "bridge.modes",
                 _PEAK_TABLES[sines] * 8.0 * count * n,
                 f"{n} modes at {count} {'sample points' if sines else 'FE nodes'}")


def _spans(v) -> tuple[list[float], float]:
    L = _number("L", v["L"], "positive")
    spans = [_number(f"spans[{i}]", s, "positive") for i, s in enumerate(v["spans"])]
    if not spans:
        return [L], L
    total = math.fsum(spans)
    if L != DEFAULTS["L"] and abs(L - total) > 1e-9 * total:
        raise InputError(f"bridge.L: {L:g} m differs from the sum of bridge.spans "
                         f"({total:g} m); set one of them")
    return spans, total


def _supports(v, spans) -> list[Support]:
    kinds = list(v["supports"]) or ["pinned"] * (len(spans) + 1)
    if len(kinds) != len(spans) + 1:
        raise InputError(f"bridge.supports: {len(kinds)} given; {len(spans)} span(s) need "
                         f"{len(spans) + 1} (the two ends and each interior support)")
    x = np.concatenate([[0.0], np.cumsum(spans)])
    x[-1] = math.fsum(spans)
    for i, kind in enumerate(kinds):
        if kind not in SUPPORT_KINDS:
            raise InputError(f"bridge.supports[{i}]: {kind!r} is not one of "
                             f"{', '.join(SUPPORT_KINDS)}")
    return [Support(float(p), k) for p, k in zip(x, kinds, strict=True)]


def _sections(v, length) -> Sections:
    """EI(x), mu(x): uniform values, then `sections` in order (later ones win where they
    overlap), then each damage's factor (1 - severity) on EI."""
    EI = _number("EI", v["EI"], "positive")
    rho = _number("rho", v["rho"], "positive")
    pieces = []  # (start, end, EI or None, rho or None, EI factor)
    for i, t in enumerate(dict(t) for t in v["sections"]):
        name = f"sections[{i}]"
        start, end = (_number(f"{name}.{k}", t.get(k, math.nan)) for k in ("start", "end"))
        if not 0 <= start < end <= length:
            raise InputError(f"bridge.{name}: start {start:g} m, end {end:g} m; they must "
                             f"satisfy 0 <= start < end <= L = {length:g} m")
        pieces.append((start, end,
                       _number(f"{name}.EI", t["EI"], "positive") if "EI" in t else None,
                       _number(f"{name}.rho", t["rho"], "positive") if "rho" in t else None,
                       1.0))
    for i, t in enumerate(dict(t) for t in v["damage"]):
        name = f"damage[{i}]"
        for k in ("x", "extent", "severity"):
            if k not in t:
                raise InputError(f"bridge.{name}.{k}: missing")
        x = _number(f"{name}.x", t["x"])
        extent = _number(f"{name}.extent", t["extent"], "positive")
        severity = _number(f"{name}.severity", t["severity"])
        if not 0 <= severity < 1:
            raise InputError(f"bridge.{name}.severity: {severity:g} is not allowed; it must "
                             "be in [0, 1) (the fraction of EI lost)")
        start, end = x - extent / 2, x + extent / 2
        if start < -1e-12 * length or end > length * (1 + 1e-12):
            raise InputError(f"bridge.{name}.x: the damage {start:g} to {end:g} m "
                             f"(x -/+ extent/2) is not on the bridge (0 to {length:g} m)")
        pieces.append((max(start, 0.0), min(end, length), None, None, 1 - severity))
    edges = np.unique(np.concatenate([[0.0, length]] + [[p[0], p[1]] for p in pieces]))
    middle = 0.5 * (edges[:-1] + edges[1:])
    EI_s, mu_s = np.full(middle.size, EI), np.full(middle.size, rho)
    for start, end, EI_p, rho_p, _ in pieces:
        inside = (middle > start) & (middle < end)
        EI_s[inside] = EI_s[inside] if EI_p is None else EI_p
        mu_s[inside] = mu_s[inside] if rho_p is None else rho_p
    for start, end, _, _, factor in pieces:
        EI_s[(middle > start) & (middle < end)] *= factor
    keep = np.concatenate([[True], (np.diff(EI_s) != 0) | (np.diff(mu_s) != 0)])
    edges = np.append(edges[:-1][keep], length)
    return Sections(_frozen(edges), _frozen(EI_s[keep]), _frozen(mu_s[keep]))


def _springs(v, length) -> list[Support]:
    out = []
    for i, t in enumerate(dict(t) for t in v["springs"]):
        name = f"springs[{i}]"
        if "x" not in t:
            raise InputError(f"bridge.{name}.x: missing")
        x = _number(f"{name}.x", t["x"])
        if not 0 <= x <= length:
            raise InputError(f"bridge.{name}.x: {x:g} m is outside the bridge "
                             f"(0 to {length:g} m)")
        kv = _number(f"{name}.vertical", t.get("vertical", 0.0), "nonnegative")
        kr = _number(f"{name}.rotational", t.get("rotational", 0.0), "nonnegative")
        out.append(Support(x, "spring", kv, kr))
    return out


#: largest modal damping ratio: critical damping
ZETA_MAX = 1.0


def _zeta(zeta, n) -> np.ndarray:
    """bridge.zeta: one ratio for every mode, or one per mode, each in [0, ZETA_MAX]."""
    if isinstance(zeta, tuple):
        if len(zeta) != n:
            raise InputError(f"bridge.zeta: {len(zeta)} values for {n} modes; give one value "
                             "or one per mode")
        values = [_number(f"zeta[{i}]", z, "nonnegative") for i, z in enumerate(zeta)]
        names = [f"bridge.zeta[{i}]" for i in range(n)]
    else:
        values, names = [_number("zeta", zeta, "nonnegative")], ["bridge.zeta"]
    for name, value in zip(names, values, strict=True):
        if value > ZETA_MAX:
            raise InputError(f"{name}: {value:g} is not allowed; it must be >= 0 and <= "
                             f"{ZETA_MAX:g} (critical damping)")
    return np.broadcast_to(np.asarray(values, dtype=float), (n,))


def _with_damping(bridge: ModalBridge, v) -> ModalBridge:
    import dataclasses

    kind, n = v["damping"], bridge.n_modes
    zeta = _zeta(v["zeta"], n)  # checked whatever the damping rule: no value goes unchecked
    if kind == "viscous":
        c = _number("c", v["c"], "nonnegative")
        if bridge.kind == "sine":
            coefficient = np.full(n, c / bridge.sections.mu[0])
        else:
            coefficient = c * bridge.square_integrals(lambda x: np.ones_like(x))
    elif kind == "modal":
        coefficient = 2 * zeta * bridge.omega
    elif kind == "rayleigh":
        alpha = _number("alpha", v["alpha"], "nonnegative")
        beta = _number("beta", v["beta"], "nonnegative")
        coefficient = alpha + beta * bridge.omega**2
    else:
        raise InputError(f"bridge.damping: {kind!r} is not one of {', '.join(DAMPING_KINDS)}")
    return dataclasses.replace(bridge, damping=_frozen(np.broadcast_to(coefficient, (n,))))


def _describe(spans, supports, springs, v) -> str:
    kinds = "-".join(s.kind for s in supports)
    if len(spans) == 1:
        text = f"span {spans[0]:g} m {kinds}"
    else:
        text = (f"{len(spans)} continuous spans {'+'.join(f'{s:g}' for s in spans)} m "
                f"{kinds}")
    extras = [f"{len(v[k])} {k if len(v[k]) > 1 else k.rstrip('s')}"
              for k in ("sections", "springs") if v[k]]
    for t in map(dict, v["damage"]):
        extras.append(f"damage at {t['x']:g} m (EI x {1 - t['severity']:g} over "
                      f"{t['extent']:g} m)")
    return ", ".join([text] + extras)
