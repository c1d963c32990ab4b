"""Scenario parameters: typed, range-checked, the paper's values by default (Section 3).

A scenario has four sections: `bridge`, `vehicle`, `road`, `run`. Each field has a type,
a unit, a one-line meaning and a physical range, checked before any computation. The
`vehicle` section belongs to a model of the library (`vehicle.model`, default the paper's
`half_car`): its fields are that model's parameters, as its generated kernel declares them
(`MODEL_PARAMETERS`), plus the motion (`speed_kmh`, `acceleration`). Scenarios load from and
save to TOML, and any field can be overridden with `section.key=value` (as
`vbi simulate --set bridge.EI=4e9`).

Traffic: an array of vehicle tables (`[[vehicles]]`, reached as `vehicles.N.key`, N = 1, 2,
...) replaces the single `[vehicle]`: each is a model of the library with its own
parameters and motion, its entry (`arrival` time or `gap` to the vehicle ahead), its
`direction` and optionally its own lane's road (`road_seed`). vbi.traffic runs them.

Types are strict: a TOML string is never read as a number, a boolean never as a number or
a path. On the command line a value is read as TOML (numbers, [lists], {tables}) and, for
text and choice fields, also as bare text.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from dataclasses import dataclass
from dataclasses import replace as replace_field
from pathlib import Path

from .errors import InputError

SECTIONS = ("bridge", "vehicle", "road", "run")
DEFAULT_MODEL = "half_car"


@dataclass(frozen=True)
class Field:
    """One parameter: its TOML key, Python attribute, type, default, unit, meaning, range.

    kind: "float", "int", "choice" (one of `choices`, matched case-insensitively), "text"
    (a name), "path" (a file name), "floats" (a list of numbers, each in the range), "value" (a TOML
    value: a number, a list or tables, checked by the module that reads it, e.g.
    vbi.bridge for bridge.spans or bridge.damage).
    check: "positive" (lower < x <= upper), "nonnegative" / "range" (lower <= x <= upper).
    """

    section: str
    key: str
    kind: str
    default: object
    unit: str
    doc: str
    check: str = "positive"
    lower: float = 0.0
    upper: float = math.inf
    choices: tuple = ()

    @property
    def name(self) -> str:
        """The attribute name (`class` is a Python keyword: `road.class_`)."""
        return "class_" if self.key == "class" else self.key

    @property
    def dotted(self) -> str:
        return f"{self.section}.{self.key}"

    @property
    def metadata(self) -> dict:
        return {"unit": self.unit, "doc": self.doc}

    def rule(self) -> str:
        """What is allowed, for error messages."""
        if self.kind == "choice":
            return f"one of {', '.join(self.choices)}"
        if self.kind in ("text", "path"):
            return "text"
        low = ">" if self.check == "positive" else ">="
        high = f" and <= {self.upper:g}" if math.isfinite(self.upper) else ""
        what = "an integer " if self.kind == "int" else "a list of numbers, each " \
            if self.kind == "floats" else ""
        return f"{what}{low} {self.lower:g}{high}"


def _f(section, key, default, unit, doc, check="positive", lower=0.0, upper=math.inf,
       kind=None, choices=()):
    kind = kind or ("int" if isinstance(default, int) and not isinstance(default, bool) else
                    "float" if isinstance(default, float) else "floats"
                    if isinstance(default, list) else "text")
    return Field(section, key, kind, default, unit, doc, check, float(lower), float(upper),
                 tuple(choices))


ROAD_CLASSES = ("smooth", "A", "B", "C", "D", "E", "F", "G", "H")
AMPLITUDE_CONVENTIONS = ("paper", "variance")
SURFACE_VELOCITIES = ("total", "partial")
CONTACT_MODELS = ("bonded", "unilateral")

STATIC_FIELDS = {
    "bridge": (
        _f("bridge", "L", 100.0, "m", "length of a single-span bridge (with bridge.spans: "
           "their sum)", "range", lower=1.0, upper=1e4),
        _f("bridge", "spans", [], "m", "span lengths of a continuous bridge, e.g. [30, 40, 30] "
           "(default []: one span of bridge.L)", kind="value"),
        _f("bridge", "supports", [], "-", "one per support point, ends and interior: pinned, "
           "fixed, free or sliding, e.g. [\"fixed\", \"pinned\"] (default []: all pinned)",
           kind="value"),
        _f("bridge", "EI", 207e9 * 0.174, "N m^2", "flexural rigidity (the paper: E = 207 GPa, "
           "I = 0.174 m^4, EI = 3.6018e10)", "range", lower=1.0, upper=1e16),
        _f("bridge", "rho", 20000.0, "kg/m", "mass per unit length", "range", lower=1.0,
           upper=1e7),
        _f("bridge", "sections", [], "-", "piecewise EI [N m^2] and rho [kg/m] over "
           "[start, end) m: [{start = 0, end = 30, EI = 4e10}]", kind="value"),
        _f("bridge", "springs", [], "-", "springs to ground: [{x = 50, vertical = 1e8, "
           "rotational = 0}] (m, N/m, N m/rad)", kind="value"),
        _f("bridge", "damage", [], "-", "stiffness loss EI (1 - severity) over [x - extent/2, "
           "x + extent/2]: [{x = 45, extent = 2, severity = 0.3}] (m, m, -)", kind="value"),
        _f("bridge", "damping", "viscous", "-", "viscous (c per unit length, the paper), modal "
           "(bridge.zeta) or rayleigh (bridge.alpha, bridge.beta)", kind="choice",
           choices=("viscous", "modal", "rayleigh")),
        _f("bridge", "c", 1750.0, "N s/m^2", "viscous damping per unit length, "
           "R = 1/2 int c y_t^2 dx (0: undamped)", "nonnegative", upper=1e9),
        _f("bridge", "zeta", 0.02, "-", "modal damping ratio: one value, or a list of one per "
           "mode (bridge.damping = modal)", kind="value"),
        _f("bridge", "alpha", 0.0, "1/s", "Rayleigh damping C = alpha M + beta K "
           "(bridge.damping = rayleigh)", "nonnegative", upper=1e3),
        _f("bridge", "beta", 0.0, "s", "Rayleigh damping C = alpha M + beta K",
           "nonnegative", upper=1.0),
        _f("bridge", "modes", 4, "-", "number of modes n", "range", lower=1, upper=10000),
        _f("bridge", "method", "auto", "-", "auto (analytic sines for one uniform pinned span, "
           "else finite elements), analytic or fe", kind="choice",
           choices=("auto", "analytic", "fe")),
        _f("bridge", "elements", 0, "-", "finite elements (0: enough for the modes asked)",
           "range", upper=100000),
        _f("bridge", "modes_file", "", "-", "CSV of modes (mode, frequency [Hz], x [m], "
           "phi [1/sqrt(kg)]; see vbi/bridge/modes_file.py): replaces the computed modes",
           kind="path"),
        _f("bridge", "outputs", [], "m", "positions of the bridge responses (deflection, "
           "velocity, acceleration, moment, shear); default []: midspan of each span",
           kind="value"),
    ),
    "vehicle": (
        _f("vehicle", "model", DEFAULT_MODEL, "-", "vehicle model of the library "
           "(`vbi models` lists them)", kind="text"),
        _f("vehicle", "speed_kmh", 72.0, "km/h", "speed when the front contact reaches "
           "x = -approach", "range", lower=1e-6, upper=500.0),
        _f("vehicle", "acceleration", 0.0, "m/s^2", "constant acceleration a (eq. 10)", "range",
           -20.0, 20.0),
    ),
    "road": (
        _f("road", "class", "A", "-", "ISO 8608 class A-H (G_d(n0) = the class's geometric "
           "mean, 16e-6 * 4^k m^3) or smooth", kind="choice", choices=ROAD_CLASSES),
        _f("road", "G_d", 0.0, "1e-6 m^3", "explicit G_d(n0) at n0 = 0.1 cycles/m; overrides "
           "the class when > 0", "nonnegative", upper=1e6),
        _f("road", "seed", 1, "-", "seed of the random phases", "nonnegative", upper=2**64 - 1),
        _f("road", "n_min", 0.011, "cycles/m", "lowest spatial frequency (ISO 8608 band)",
           upper=100.0),
        _f("road", "n_max", 2.83, "cycles/m", "highest spatial frequency (ISO 8608 band)",
           upper=100.0),
        _f("road", "N", 1000, "-", "number of harmonics (dn = 2.8e-3 cycles/m: the envelope "
           "repeats every 355 m, more than a crossing)", "range", lower=1, upper=1e6),
        _f("road", "waviness", 2.0, "-", "PSD exponent w: G_d(n) = G_d(n0) (n/n0)^-w",
           upper=10.0),
        _f("road", "amplitude", "paper", "-", "amplitude sqrt(4 G_d dn) (paper, eq. 12: PSD = "
           "2 G_d) or sqrt(2 G_d dn) (variance: PSD = G_d, variance = its integral)",
           kind="choice", choices=AMPLITUDE_CONVENTIONS),
        _f("road", "harmonics_csv", "", "-", "CSV of harmonics (n [cycles/m], amplitude [m], "
           "phase [rad]); replaces the generated road", kind="path"),
        _f("road", "profile_csv", "", "-", "CSV of a measured profile (x [m] strictly "
           "increasing, elevation [m]), read as a cubic spline; replaces the generated road "
           "and must cover the axles' path", kind="path"),
        _f("road", "contact_length", 0.0, "m", "tyre contact-patch length l: the road is "
           "averaged over l (transfer sin(pi n l)/(pi n l)); 0 = off, about 0.24 for a car "
           "tyre", "nonnegative", upper=10.0),
    ),
    "run": (
        _f("run", "dt", 1e-3, "s", "RK4 step (the grid is aligned to the entry and exit "
           "instants)", upper=1.0),
        _f("run", "approach", 0.0, "m", "rigid road before the bridge: the front contact starts "
           "at x = -approach", "nonnegative", upper=1e5),
        _f("run", "run_out", 0.0, "m", "distance the rear contact travels after leaving the "
           "bridge", "nonnegative", upper=1e5),
        _f("run", "surface_velocity", "total", "-", "tyre surface velocity: total derivative "
           "(eq. 10) or partial (App. A.5)", kind="choice", choices=SURFACE_VELOCITIES),
        _f("run", "contact", "bonded", "-", "tyres: bonded (the paper: they can pull; a "
           "negative force is reported as lift-off) or unilateral (a tyre whose force "
           "reaches zero flies and lands again)", kind="choice", choices=CONTACT_MODELS),
    ),
}


DIRECTIONS = ("forward", "oncoming")
#: where the vehicles of a traffic scenario are: `vehicles.1`, `vehicles.2`, ...
VEHICLES = "vehicles"
#: a vehicle's fields in traffic, beyond its model's and its motion (None: not given)
TRAFFIC_FIELDS = (
    _f(VEHICLES, "arrival", None, "s", "instant its front contact reaches the bridge (x = 0 "
       "forward, x = L oncoming); omitted with no gap: 0", "nonnegative", upper=1e5,
       kind="float"),
    _f(VEHICLES, "gap", None, "m", "instead of arrival: distance from the rear contact of the "
       "vehicle ahead (the previous one listed with the same direction) to its front contact "
       "at t = 0", upper=1e5, kind="float"),
    _f(VEHICLES, "direction", "forward", "-", "forward (enters at x = 0) or oncoming (enters "
       "at x = L)", kind="choice", choices=DIRECTIONS),
    _f(VEHICLES, "road_seed", None, "-", "seed of its own lane's profile (the [road] settings "
       "otherwise); omitted: the shared road, read from x = L by an oncoming vehicle",
       "nonnegative", upper=2**64 - 1, kind="int"),
)


#: random traffic (a Poisson stream of arrivals), read by vbi.traffic; off while flow = 0
TRAFFIC = "traffic"
TRAFFIC_STREAM_FIELDS = (
    _f(TRAFFIC, "flow", 0.0, "veh/h", "flow of a Poisson stream of vehicles (both directions "
       "together); 0: off, the vehicles are [[vehicles]]", "nonnegative", upper=20000.0),
    _f(TRAFFIC, "duration", 60.0, "s", "arrivals at the bridge within [0, duration), the "
       "first at t = 0",
       upper=3600.0),
    _f(TRAFFIC, "mix", {DEFAULT_MODEL: 1.0}, "-", "share of each library model (`vbi "
       f"models` lists them), e.g. {{{DEFAULT_MODEL} = 0.8, <model> = 0.2}} (normalised)",
       kind="value"),
    _f(TRAFFIC, "speed_kmh", 72.0, "km/h", "mean speed", "range", lower=1e-6, upper=500.0),
    _f(TRAFFIC, "speed_sd_kmh", 0.0, "km/h", "standard deviation of the speed (normal, cut "
       "at +-2 sd)", "nonnegative", upper=100.0),
    _f(TRAFFIC, "oncoming", 0.0, "-", "share of the vehicles coming from x = L", "range",
       upper=1.0),
    _f(TRAFFIC, "seed", 1, "-", "seed of the arrivals, models, speeds and directions",
       "nonnegative", upper=2**64 - 1),
    _f(TRAFFIC, "min_headway", 1.0, "s", "least time between two arrivals (the headways are "
       "min_headway + an exponential)", upper=60.0),
)


def vehicle_fields(index: int, model: str = DEFAULT_MODEL) -> tuple[Field, ...]:
    """The fields of traffic vehicle `index` (1-based): `vehicles.N.key`."""
    section = f"{VEHICLES}.{index}"
    return tuple(replace_field(f, section=section)
                 for f in section_fields("vehicle", model) + TRAFFIC_FIELDS)


def _vehicle_index(section: str) -> int | None:
    """N of a section named `vehicles.N` (None for another section)."""
    head, _, number = section.partition(".")
    if head != VEHICLES:
        return None
    if not number.isdigit() or int(number) < 1:
        raise InputError(f"{section}: not a vehicle; traffic vehicles are vehicles.1, "
                         "vehicles.2, ...")
    return int(number)


def model_fields(model: str) -> tuple[Field, ...]:
    """The [vehicle] fields of a model: its parameters as its generated kernel declares them."""
    from .kernels import model_module

    kernel = model_module(model)
    fields = _MODEL_FIELDS.get(kernel)
    if fields is None:  # once per kernel module (a regenerated model is a new module)
        fields = _MODEL_FIELDS[kernel] = tuple(
            _f("vehicle", name, float(default), unit, doc, check, lower, upper, kind="float")
            for name, default, unit, doc, check, lower, upper in kernel.MODEL_PARAMETERS)
    return fields


#: the [vehicle] fields of each loaded kernel module (model_fields)
_MODEL_FIELDS: dict = {}


def _other_models_hint(key: str, model: str) -> str:
    """'; key is a parameter of A, B, not of model (...)' when other library models have a
    parameter of that name, else ''."""
    from .kernels import available_models

    owners = [m for m in available_models() if m != model
              and any(f.key == key for f in model_fields(m))]
    if not owners:
        return ""
    return (f"; {key} is a parameter of {', '.join(owners)}, not of {model} (set vehicle.model "
            f"to one of them; `vbi models show {model}` lists {model}'s)")


def section_fields(section: str, model: str = DEFAULT_MODEL) -> tuple[Field, ...]:
    """Every field of a section, in order (the vehicle's depend on its model)."""
    if section == "vehicle":
        fields = STATIC_FIELDS["vehicle"]
        return fields[:1] + model_fields(model) + fields[1:]
    return STATIC_FIELDS[section]


class Section:
    """The values of one section, read and set as attributes (`scenario.bridge.EI`): each
    an instance attribute (read without a method call: a sweep reads a few dozen per
    case); `_values` is a copy of them as a dict."""

    def __init__(self, name: str, values: dict):
        self.__dict__.update(values)
        object.__setattr__(self, "_name", name)

    @property
    def _values(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k != "_name"}

    def __getattr__(self, key):  # only for a name that is not a field
        if key.startswith("_"):  # not a field (e.g. pickle looking for __setstate__)
            raise AttributeError(key)
        raise AttributeError(f"{self._name}.{key}")

    def __setattr__(self, key, value):
        if key.startswith("_"):
            raise AttributeError(f"{self._name}.{key}: not a field")
        self.__dict__[key] = value

    def __eq__(self, other):
        return isinstance(other, Section) and self._values == other._values

    def __getstate__(self):
        return self._name, self._values

    def __setstate__(self, state):
        self.__dict__.update(state[1])
        object.__setattr__(self, "_name", state[0])

    def __repr__(self):
        return f"Section({self._name!r}, {self._values!r})"


def _copied(section: Section) -> Section:
    """A copy of a section (its values are numbers, strings and lists or tables that are
    replaced, never changed in place: the copy may share them)."""
    out = Section.__new__(Section)
    out.__dict__.update(section.__dict__)
    return out


class Scenario:
    """A whole scenario: bridge, vehicle (a model of the library), road, run."""

    def __init__(self, model: str = DEFAULT_MODEL):
        for section in SECTIONS:
            fields = section_fields(section, model)
            setattr(self, section, Section(section, {f.name: f.default for f in fields}))
        self.vehicle.model = model
        self.vehicles: list[Section] = []  # traffic: [[vehicles]] (empty: one [vehicle])
        self.traffic = Section(TRAFFIC, {f.name: f.default for f in TRAFFIC_STREAM_FIELDS})

    @property
    def model(self) -> str:
        return self.vehicle.model

    @property
    def is_traffic(self) -> bool:
        """Whether several vehicles run at once ([[vehicles]] or a [traffic] stream)."""
        return bool(self.vehicles) or bool(self.traffic.flow)

    @property
    def sections(self) -> list[str]:
        """Names of the sections in use: vehicle.* or vehicles.1, vehicles.2, ..."""
        stream = [TRAFFIC] if self.traffic.flow else []
        if not self.vehicles:
            return list(SECTIONS) + stream
        return ["bridge", *(f"{VEHICLES}.{i}" for i in range(1, len(self.vehicles) + 1)),
                "road", "run", *stream]

    def section(self, name: str) -> Section:
        index = _vehicle_index(name)
        return getattr(self, name) if index is None else self.vehicles[index - 1]

    def fields(self, section: str) -> tuple[Field, ...]:
        if section == TRAFFIC:
            return TRAFFIC_STREAM_FIELDS
        index = _vehicle_index(section)
        if index is not None:
            return vehicle_fields(index, self.vehicles[index - 1].model)
        return section_fields(section, self.model)

    def validate(self) -> Scenario:
        for section in self.sections:
            values = self.section(section)._values
            for f in self.fields(section):
                check(f, values[f.name])
        values = self.traffic._values
        for f in TRAFFIC_STREAM_FIELDS:
            check(f, values[f.name])
        if self.traffic.flow and self.vehicles:
            raise InputError(f"traffic.flow: {self.traffic.flow} veh/h draws the vehicles, but "
                             f"[[{VEHICLES}]] lists them too; give one (traffic.flow = 0: off)")
        for i, vehicle in enumerate(self.vehicles, start=1):
            if vehicle.arrival is not None and vehicle.gap is not None:
                raise InputError(f"{VEHICLES}.{i}.gap: {vehicle.gap} m and {VEHICLES}.{i}."
                                 f"arrival: {vehicle.arrival} s are both given; give one")
        from .bridge import from_config
        from .road import check_road
        from .stability import check_highest_mode

        check_road(self.road)  # fields that must agree (band, tyre patch)
        check_highest_mode(self)  # before the bridge's mode tables are built
        from_config(self.bridge)  # the bridge's own fields and their consistency
        return self

    def to_dict(self) -> dict:
        out = {s: {f.key: getattr(getattr(self, s), f.name) for f in self.fields(s)}
               for s in SECTIONS}
        if self.vehicles:
            out[VEHICLES] = [{f.key: getattr(v, f.name) for f in self.fields(f"{VEHICLES}.{i}")}
                             for i, v in enumerate(self.vehicles, start=1)]
        if self.traffic.flow:
            out[TRAFFIC] = dict(self.traffic._values)
        return out

    def _copy(self) -> Scenario:
        out = Scenario.__new__(Scenario)
        for section in SECTIONS:
            setattr(out, section, _copied(getattr(self, section)))
        out.vehicles = [_copied(v) for v in self.vehicles]
        out.traffic = _copied(self.traffic)
        return out

    def with_road_seed(self, seed: int) -> Scenario:
        """`replace(**{"road.seed": seed})` for an integer seed (a study's realisations)."""
        from .road import check_seed

        check_seed(seed)
        out = self._copy()
        out.road.seed = seed
        return out

    def replace(self, **overrides) -> Scenario:
        """A copy with `section.key=value` overrides given as {"bridge.EI": 4e9}; a
        `vehicle.model` override is applied first (its parameters start at its defaults)."""
        out = self._copy()
        model = overrides.pop("vehicle.model", None)
        if model is not None:
            set_field(out, "vehicle.model", model)
        for dotted, value in sorted(overrides.items(), key=lambda p: not _is_model(p[0])):
            set_field(out, dotted, value)
        return out

    def __eq__(self, other):
        return isinstance(other, Scenario) and self.to_dict() == other.to_dict()

    def __repr__(self):
        return f"Scenario(model={self.model!r})"


def _is_model(dotted: str) -> bool:
    """Whether a dotted name sets a vehicle's model (set first: it decides the parameters)."""
    return dotted == "vehicle.model" or (dotted.startswith(f"{VEHICLES}.")
                                         and dotted.endswith(".model"))


def known_names(scenario: Scenario | None = None) -> list[str]:
    """Every dotted name of a scenario (of its vehicle models)."""
    scenario = scenario or Scenario()
    return [f.dotted for s in scenario.sections for f in scenario.fields(s)]


def _split(dotted: str) -> tuple[str, str]:
    """('vehicles.2', 'speed_kmh') of 'vehicles.2.speed_kmh'; ('bridge', 'EI') of 'bridge.EI'."""
    section, _, key = dotted.partition(".")
    if section == VEHICLES:
        number, _, key = key.partition(".")
        section = f"{VEHICLES}.{number}"
    return section, key


def field_spec(dotted: str, scenario: Scenario | None = None):
    """(section, Field) of 'section.key' (or 'vehicles.N.key'); suggests the closest name on
    a typo. vehicles.N with N one more than the scenario's vehicles is a new vehicle."""
    scenario = scenario or Scenario()
    section, key = _split(dotted)
    index = _vehicle_index(section)
    if index is not None:
        count = len(scenario.vehicles)
        if index > count + 1:
            raise InputError(f"{dotted}: the scenario has {count} vehicles; the next one is "
                             f"{VEHICLES}.{count + 1}")
        model = scenario.vehicles[index - 1].model if index <= count else DEFAULT_MODEL
        for f in vehicle_fields(index, model):
            if f.key == key:
                return section, f
        close = difflib.get_close_matches(key, [f.key for f in vehicle_fields(index, model)],
                                          n=1, cutoff=0.5)
        hint = _other_models_hint(key, model) or (
            f"; did you mean '{section}.{close[0]}'?" if close else
            f"; model {model} has no such parameter (`vbi models show {model}` lists them)")
        raise InputError(f"{dotted}: unknown parameter{hint}")
    if section in (*SECTIONS, TRAFFIC):
        for f in scenario.fields(section):
            if f.key == key:
                return section, f
    close = difflib.get_close_matches(dotted, known_names(scenario), n=1, cutoff=0.5)
    hint = f"; did you mean '{close[0]}'?" if close else "; see `vbi simulate --help`"
    if section == "vehicle":
        hint = _other_models_hint(key, scenario.model) or (hint if close else (
            f"; model {scenario.model} has no such parameter (`vbi models show "
            f"{scenario.model}` lists them)"))
    raise InputError(f"{dotted}: unknown parameter{hint}")


def set_field(scenario: Scenario, dotted: str, value, source: str = "toml") -> None:
    """Set one field from a TOML value (source "toml") or command-line text ("text")."""
    section, f = field_spec(dotted, scenario)
    value = convert(f, value, source)
    index = _vehicle_index(section)
    if index is not None and index > len(scenario.vehicles):  # a new vehicle, at defaults
        scenario.vehicles.append(Section(section, {g.name: g.default
                                                   for g in vehicle_fields(index)}))
    target = scenario.section(section)
    if f.key == "model" and f.section in ("vehicle", section):
        from .kernels import available_models

        models = available_models()
        if value not in models:
            close = difflib.get_close_matches(value, models, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise InputError(f"{f.dotted}: {value!r} is not a model of the library; allowed: "
                             f"{', '.join(models)}{hint}")
        if value != target.model:  # another model: its own parameters, at their defaults
            fields = vehicle_fields(index, value) if index else section_fields("vehicle", value)
            keep = {g.name for g in STATIC_FIELDS["vehicle"] + TRAFFIC_FIELDS} - {"model"}
            values = {g.name: target._values[g.name] if g.name in keep else g.default
                      for g in fields}
            values["model"] = value
            fresh = Section(section, values)
            if index:
                scenario.vehicles[index - 1] = fresh
            else:
                scenario.vehicle = fresh
        return
    setattr(target, f.name, value)


def _parse_text(text: str):
    """A command-line value as TOML (number, list, table, quoted string) or None."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return None


def convert(f: Field, value, source: str = "toml"):
    """The field's value from a TOML value or command-line text; one-line InputError."""
    shown = repr(value)
    if source == "text":
        parsed = _parse_text(value.strip())
        if f.kind in ("choice", "text", "path") and not isinstance(parsed, str):
            parsed = value.strip()
        if parsed is None and f.kind == "value":  # a bare list: 30,40,30 or fixed,pinned
            items = [_parse_text(v.strip()) for v in value.split(",")]
            parsed = [v if v is not None else w.strip()
                      for v, w in zip(items, value.split(","), strict=True)]
        if parsed is None:
            parsed = value
        value = parsed
    if f.kind == "int":
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(f"{f.dotted}: {shown} is not allowed; it must be an integer")
        if isinstance(value, float) and not (math.isfinite(value) and value == int(value)):
            raise InputError(f"{f.dotted}: {shown} is not allowed; it must be an integer")
        return int(value)
    if f.kind == "float":
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(f"{f.dotted}: {shown} is not allowed; it must be a number")
        return float(value)
    if f.kind == "value":
        return value
    if f.kind == "floats":
        if isinstance(value, int | float) and not isinstance(value, bool):
            value = [value]
        if not isinstance(value, list) or any(isinstance(v, bool) or not isinstance(v, int | float)
                                              for v in value):
            raise InputError(f"{f.dotted}: {shown} is not allowed; it must be a list of numbers")
        return [float(v) for v in value]
    if not isinstance(value, str):
        raise InputError(f"{f.dotted}: {shown} is not allowed; it must be text")
    if f.kind == "choice":
        for choice in f.choices:
            if value.lower() == choice.lower():
                return choice
        raise InputError(f"{f.dotted}: {shown} is not one of {', '.join(f.choices)}")
    if any(ch in value for ch in "\n\r\0"):
        raise InputError(f"{f.dotted}: {shown} is not allowed; it must be one line of text")
    return value


def check(f: Field, value) -> None:
    """InputError unless `value` is within the field's range (names the field, value, rule)."""
    if value is None and f.default is None:
        return  # an optional field not given
    if f.kind == "value":
        return  # checked by the module that reads it (Scenario.validate builds the bridge)
    if f.kind in ("choice", "text", "path"):
        if f.kind == "choice" and value not in f.choices:
            raise InputError(f"{f.dotted}: {value!r} is not one of {', '.join(f.choices)}")
        return
    positive = f.check == "positive"
    for v in (value if f.kind == "floats" else (value,)):
        if (v > f.lower if positive else v >= f.lower) and v <= f.upper and math.isfinite(v):
            continue
        shown = f"{v}" if f.unit == "-" else f"{v} {f.unit}"
        if not math.isfinite(v):
            raise InputError(f"{f.dotted}: {shown} is not allowed; it must be finite")
        raise InputError(f"{f.dotted}: {shown} is not allowed; it must be {f.rule()}")


def from_dict(data: dict, base: Scenario | None = None) -> Scenario:
    """A scenario from nested {section: {key: value}} (and `vehicles`: a list of vehicle
    tables); unknown keys are errors."""
    scenario = (base or Scenario()).replace()
    data = dict(data)
    vehicles = data.pop(VEHICLES, None)
    for section, values in data.items():
        if section not in (*SECTIONS, TRAFFIC) or not isinstance(values, dict):
            close = difflib.get_close_matches(section, (*SECTIONS, VEHICLES, TRAFFIC), n=1)
            hint = f"; did you mean [{close[0]}]?" if close else ""
            raise InputError(f"[{section}]: unknown section; allowed: "
                             f"{', '.join(SECTIONS)}, [[{VEHICLES}]], [{TRAFFIC}]{hint}")
    if vehicles is not None:
        if not isinstance(vehicles, list) or not vehicles or \
                not all(isinstance(v, dict) for v in vehicles):
            raise InputError(f"[[{VEHICLES}]]: must be an array of tables, one per vehicle "
                             f"([[{VEHICLES}]] then model = ..., speed_kmh = ...)")
        if "vehicle" in data:
            raise InputError(f"[vehicle]: not used with [[{VEHICLES}]]; describe every vehicle "
                             f"in its own [[{VEHICLES}]] table")
        scenario.vehicles = []
        for i, values in enumerate(vehicles, start=1):
            set_field(scenario, f"{VEHICLES}.{i}.model", values.get("model", DEFAULT_MODEL))
            for key, value in values.items():
                if key != "model":
                    set_field(scenario, f"{VEHICLES}.{i}.{key}", value)
    vehicle = data.get("vehicle", {})
    if "model" in vehicle:  # first: it decides which parameters the section has
        set_field(scenario, "vehicle.model", vehicle["model"])
    for section, values in data.items():
        for key, value in values.items():
            if not (section == "vehicle" and key == "model"):
                set_field(scenario, f"{section}.{key}", value)
    return scenario


def apply_overrides(scenario: Scenario, overrides) -> Scenario:
    """`section.key=value` texts (vbi ... --set); vehicle.model first."""
    pairs = []
    for item in overrides:
        dotted, sep, value = item.partition("=")
        if not sep:
            raise InputError(f"--set: {item!r} is not of the form section.key=value (write "
                             "--set key=value, with '=')")
        pairs.append((dotted.strip(), value))
    pairs.sort(key=lambda p: not _is_model(p[0]))
    for dotted, value in pairs:
        if scenario.vehicles and dotted.startswith("vehicle."):
            raise InputError(f"--set: {dotted}: the scenario's vehicles are [[{VEHICLES}]]; "
                             f"set {VEHICLES}.N.{dotted.partition('.')[2]} (N = 1.."
                             f"{len(scenario.vehicles)})")
        set_field(scenario, dotted, value, source="text")
    return scenario


def read_toml(path, field: str = "config") -> dict:
    """The TOML table of a file; one-line InputError if it cannot be read or parsed."""
    from .files import read_text

    path = Path(path)
    try:
        return tomllib.loads(read_text(path, field))
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{field}: {path} is not valid TOML ({e})") from None


def load(path: str | Path | None = None, overrides=()) -> Scenario:
    """The scenario of a TOML file (or the paper's defaults) with `key=value` overrides."""
    scenario = Scenario() if path is None else from_dict(read_toml(path))
    return apply_overrides(scenario, overrides).validate()


def toml_value(value) -> str:
    """A TOML literal of a field's value (strings escaped, so any text round-trips)."""
    if isinstance(value, str):
        escaped = (value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
                   .replace("\r", "\\r").replace("\t", "\\t"))
        return f'"{escaped}"'
    if isinstance(value, list | tuple):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


def dumps(scenario: Scenario) -> str:
    """TOML text of a scenario, with each field's unit and meaning as a comment."""
    lines = []
    for section in scenario.sections:
        index = _vehicle_index(section)
        lines.append(f"[[{VEHICLES}]]  # {section}" if index else f"[{section}]")
        for f in scenario.fields(section):
            if getattr(scenario.section(section), f.name) is None:
                continue  # not given (TOML has no null)
            value = toml_value(getattr(scenario.section(section), f.name))
            unit = "" if f.unit == "-" else f" [{f.unit}]"
            doc = f.doc
            if f.dotted == "bridge.EI" and value != toml_value(f.default):
                doc = "flexural rigidity"
            lines.append(f"{f.key} = {value}  # {doc}{unit}")
        lines.append("")
    return "\n".join(lines)


def describe(model: str = DEFAULT_MODEL) -> str:
    """Every field with its default, unit, meaning and, for numbers, its range (for --help)."""
    out = []
    for section in SECTIONS:
        for f in section_fields(section, model):
            unit = "" if f.unit == "-" else f" [{f.unit}]"
            allowed = f" (allowed: {f.rule()})" if f.kind in ("float", "int", "floats") else ""
            out.append(f"  {f.dotted} = {toml_value(f.default)}{unit}: {f.doc}{allowed}")
    return "\n".join(out)
