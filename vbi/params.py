"""Scenario parameters: typed, validated, the paper's values by default (Section 3).

A scenario has four sections, each a dataclass: `bridge`, `vehicle`, `road`, `run`.
They load from and save to TOML, and any field can be overridden with
`section.key=value` (as `vbi simulate --set bridge.EI=4e9`).
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path

from .errors import InputError
from .road import check_band


def _f(default, unit: str, doc: str, check: str = "positive", choices=None):
    """A field with its unit, a one-line description and a validation rule.

    check: "positive" (> 0), "nonnegative" (>= 0), "finite", "count" (integer >= 1),
    "integer" (any integer), "choice" (one of `choices`), "text", "optional-positive".
    """
    return field(default=default, metadata=dict(unit=unit, doc=doc, check=check,
                                                choices=choices))


@dataclass
class Bridge:
    """Simply supported Euler-Bernoulli beam (paper Section 3)."""

    L: float = _f(100.0, "m", "span")
    EI: float = _f(207e9 * 0.174, "N m^2", "flexural rigidity (E = 207 GPa, I = 0.174 m^4)")
    rho: float = _f(20000.0, "kg/m", "mass per unit length")
    c: float = _f(1750.0, "N s/m^2", "viscous damping per unit length, R = 1/2 int c y_t^2 dx")
    modes: int = _f(4, "-", "number of sine modes n", "count")


@dataclass
class Vehicle:
    """The 6-DOF half car (paper Section 3) and its motion."""

    m_a: float = _f(1794.4, "kg", "body mass")
    J: float = _f(3443.05, "kg m^2", "body pitch inertia")
    m_s1: float = _f(75.0, "kg", "driver seat mass (paper m_p1)")
    m_s2: float = _f(75.0, "kg", "passenger seat mass (paper m_p2)")
    m_t1: float = _f(87.15, "kg", "front unsprung mass (axle + tyre)")
    m_t2: float = _f(140.4, "kg", "rear unsprung mass (axle + tyre)")
    b1: float = _f(1.271, "m", "front axle ahead of the centre of mass")
    b2: float = _f(1.716, "m", "rear axle behind the centre of mass")
    d1: float = _f(0.481, "m", "driver seat ahead of the centre of mass")
    d2: float = _f(1.313, "m", "passenger seat behind the centre of mass")
    k1: float = _f(66824.4, "N/m", "front suspension stiffness")
    k2: float = _f(18615.0, "N/m", "rear suspension stiffness")
    k_t1: float = _f(101115.0, "N/m", "front tyre stiffness")
    k_t2: float = _f(101115.0, "N/m", "rear tyre stiffness")
    k_s1: float = _f(14000.0, "N/m", "driver seat stiffness")
    k_s2: float = _f(14000.0, "N/m", "passenger seat stiffness")
    c1: float = _f(1190.0, "N s/m", "front suspension damping", "nonnegative")
    c2: float = _f(1000.0, "N s/m", "rear suspension damping", "nonnegative")
    c_t1: float = _f(14.6, "N s/m", "front tyre damping", "nonnegative")
    c_t2: float = _f(14.6, "N s/m", "rear tyre damping", "nonnegative")
    c_s1: float = _f(50.2, "N s/m", "driver seat damping", "nonnegative")
    c_s2: float = _f(62.1, "N s/m", "passenger seat damping", "nonnegative")
    g: float = _f(9.81, "m/s^2", "gravitational acceleration")
    speed_kmh: float = _f(72.0, "km/h", "speed when the front axle reaches x = -approach")
    acceleration: float = _f(0.0, "m/s^2", "constant acceleration a (eq. 10)", "finite")


ROAD_CLASSES = ("smooth", "A", "B", "C", "D", "E", "F", "G", "H")
AMPLITUDE_CONVENTIONS = ("paper", "variance")


@dataclass
class Road:
    """Road roughness (vbi.road): ISO 8608 harmonics by the paper's algorithm (eq. 12,
    Table 2), given harmonics, or a measured profile; optionally seen through a tyre's
    contact patch. The band n_min < n_max is checked when the road is built."""

    class_: str = _f("A", "-", "ISO 8608 class A-H (G_d(n0) = the class's geometric mean, "
                     "16e-6 * 4^k m^3) or smooth", "choice", ROAD_CLASSES)
    G_d: float = _f(0.0, "1e-6 m^3", "explicit G_d(n0) at n0 = 0.1 cycles/m; overrides the "
                    "class when > 0", "nonnegative")
    seed: int = _f(1, "-", "seed of the random phases", "integer")
    n_min: float = _f(0.011, "cycles/m", "lowest spatial frequency (ISO 8608 band)")
    n_max: float = _f(2.83, "cycles/m", "highest spatial frequency (ISO 8608 band)")
    N: int = _f(1000, "-", "number of harmonics (dn = 2.8e-3 cycles/m: the envelope repeats "
                "every 355 m, more than a crossing)", "count")
    waviness: float = _f(2.0, "-", "PSD exponent w: G_d(n) = G_d(n0) (n/n0)^-w")
    amplitude: str = _f("paper", "-", "amplitude sqrt(4 G_d dn) (paper, eq. 12: PSD = 2 G_d) "
                        "or sqrt(2 G_d dn) (variance: PSD = G_d, variance = its integral)",
                        "choice", AMPLITUDE_CONVENTIONS)
    harmonics_csv: str = _f("", "-", "CSV of harmonics (n [cycles/m], amplitude [m], "
                            "phase [rad]); replaces the generated road", "text")
    profile_csv: str = _f("", "-", "CSV of a measured profile (x [m] strictly increasing, "
                          "elevation [m]), read as a cubic spline; replaces the generated "
                          "road and must cover the axles' path", "text")
    contact_length: float = _f(0.0, "m", "tyre contact-patch length l: the road is averaged "
                               "over l (transfer sin(pi n l)/(pi n l)); 0 = off, about 0.24 "
                               "for a car tyre", "nonnegative")


SURFACE_VELOCITIES = ("total", "partial")


@dataclass
class Run:
    """Time integration and extent of the run."""

    dt: float = _f(1e-3, "s", "RK4 step (the grid is aligned to the entry and exit instants)")
    approach: float = _f(0.0, "m", "rigid road before the bridge: the front axle starts at "
                         "x = -approach", "nonnegative")
    run_out: float = _f(0.0, "m", "distance the rear axle travels after leaving the bridge",
                        "nonnegative")
    surface_velocity: str = _f("total", "-", "tyre surface velocity: total derivative "
                               "(eq. 10) or partial (App. A.5)", "choice", SURFACE_VELOCITIES)


@dataclass
class Scenario:
    bridge: Bridge = field(default_factory=Bridge)
    vehicle: Vehicle = field(default_factory=Vehicle)
    road: Road = field(default_factory=Road)
    run: Run = field(default_factory=Run)

    def validate(self) -> Scenario:
        for section in SECTIONS:
            for f in fields(getattr(self, section)):
                _check(section, f, getattr(getattr(self, section), f.name))
        check_band(self.road.n_min, self.road.n_max, self.road.N)  # fields that must agree
        return self

    def to_dict(self) -> dict:
        return {s: {key_of(f): getattr(getattr(self, s), f.name)
                    for f in fields(getattr(self, s))} for s in SECTIONS}

    def replace(self, **overrides) -> Scenario:
        """A copy with `section.key=value` overrides given as {"bridge.EI": 4e9}."""
        out = dataclasses.replace(self, **{s: dataclasses.replace(getattr(self, s))
                                           for s in SECTIONS})
        for dotted, value in overrides.items():
            set_field(out, dotted, value)
        return out


SECTIONS = ("bridge", "vehicle", "road", "run")


def key_of(f) -> str:
    """TOML key of a field (`class_` is written `class`)."""
    return f.name.rstrip("_")


def field_spec(dotted: str):
    """(section, dataclasses.Field) of 'section.key'; suggests the closest on a typo."""
    section, _, key = dotted.partition(".")
    if section in _SECTION_TYPES:
        for f in fields(_SECTION_TYPES[section]):
            if key_of(f) == key:
                return section, f
    known = [f"{s}.{key_of(f)}" for s in SECTIONS for f in fields(_SECTION_TYPES[s])]
    close = difflib.get_close_matches(dotted, known, n=1, cutoff=0.5)
    hint = f"; did you mean '{close[0]}'?" if close else "; see `vbi simulate --help`"
    raise InputError(f"{dotted}: unknown parameter{hint}")


def set_field(scenario: Scenario, dotted: str, value) -> None:
    section, f = field_spec(dotted)
    setattr(getattr(scenario, section), f.name, _convert(dotted, f, value))


def _convert(dotted, f, value):
    """Parse a TOML or command-line value into the field's type."""
    kind = f.type if isinstance(f.type, str) else f.type.__name__
    try:
        if kind == "int":
            return _integer(value)
        if kind == "float":
            if isinstance(value, bool):
                raise ValueError
            return float(value)
        return str(value)
    except (TypeError, ValueError, OverflowError):
        expected = {"int": "an integer", "float": "a number"}.get(kind, "text")
        raise InputError(f"{dotted}: {value!r} is not allowed; it must be {expected}") from None


def _integer(value) -> int:
    """An int from an int, an integral float or text such as "7" or "1e3" (exact for
    integers of any size); ValueError otherwise."""
    if isinstance(value, bool):
        raise ValueError
    if isinstance(value, str):
        try:
            return int(value)
        except ValueError:
            value = float(value)
    if value != int(value):
        raise ValueError
    return int(value)


def _check(section, f, value) -> None:
    meta, name = f.metadata, f"{section}.{key_of(f)}"
    check, unit = meta["check"], meta["unit"]
    unit = "" if unit == "-" else f" {unit}"
    if check in ("choice",):
        if value not in meta["choices"]:
            raise InputError(f"{name}: {value!r} is not one of {', '.join(meta['choices'])}")
        return
    if check == "text":
        return
    if not math.isfinite(value):
        raise InputError(f"{name}: {value}{unit} is not allowed; it must be finite")
    if check == "positive" and not value > 0:
        raise InputError(f"{name}: {value}{unit} is not allowed; it must be > 0")
    if check == "nonnegative" and not value >= 0:
        raise InputError(f"{name}: {value}{unit} is not allowed; it must be >= 0")
    if check == "count" and not value >= 1:
        raise InputError(f"{name}: {value} is not allowed; it must be an integer >= 1")


_SECTION_TYPES = {"bridge": Bridge, "vehicle": Vehicle, "road": Road, "run": Run}


def from_dict(data: dict, base: Scenario | None = None) -> Scenario:
    """A scenario from nested {section: {key: value}}; unknown keys are errors."""
    scenario = (base or Scenario()).replace()
    for section, values in data.items():
        if section not in _SECTION_TYPES or not isinstance(values, dict):
            close = difflib.get_close_matches(section, SECTIONS, n=1)
            hint = f"; did you mean [{close[0]}]?" if close else ""
            raise InputError(f"[{section}]: unknown section; allowed: "
                             f"{', '.join(SECTIONS)}{hint}")
        for key, value in values.items():
            set_field(scenario, f"{section}.{key}", value)
    return scenario


def load(path: str | Path | None = None, overrides: list[str] = ()) -> Scenario:
    """The scenario of a TOML file (or the paper's defaults) with `key=value` overrides."""
    scenario = Scenario()
    if path is not None:
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text())
        except FileNotFoundError:
            raise InputError(f"config: {path} does not exist") from None
        except tomllib.TOMLDecodeError as e:
            raise InputError(f"config: {path} is not valid TOML ({e})") from None
        scenario = from_dict(data)
    for item in overrides:
        dotted, sep, value = item.partition("=")
        if not sep:
            raise InputError(f"--set: {item!r} is not of the form section.key=value")
        set_field(scenario, dotted.strip(), value.strip())
    return scenario.validate()


def _toml_value(value) -> str:
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(value)


def dumps(scenario: Scenario) -> str:
    """TOML text of a scenario, with each field's unit and meaning as a comment."""
    lines = []
    for section in SECTIONS:
        lines.append(f"[{section}]")
        for f in fields(getattr(scenario, section)):
            value = _toml_value(getattr(getattr(scenario, section), f.name))
            unit = f.metadata["unit"]
            unit = "" if unit == "-" else f" [{unit}]"
            lines.append(f"{key_of(f)} = {value}  # {f.metadata['doc']}{unit}")
        lines.append("")
    return "\n".join(lines)


def describe() -> str:
    """Every field with its default, unit and meaning (for --help)."""
    out = []
    for section in SECTIONS:
        for f in fields(_SECTION_TYPES[section]):
            unit = f.metadata["unit"]
            unit = "" if unit == "-" else f" [{unit}]"
            out.append(f"  {section}.{key_of(f)} = {_toml_value(f.default)}{unit}: "
                       f"{f.metadata['doc']}")
    return "\n".join(out)
