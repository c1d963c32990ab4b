"""A parametric study: a base scenario, axes over any of its parameters, the full grid.

A study file is a scenario file (the [bridge], [vehicle], [road], [run] sections of
`vbi config`, the base of every case) plus

    [axes]                                    # one axis per parameter, in this order
    bridge.EI = [4e8, 4e9, 4e10, 4e11]        # a list of values
    vehicle.speed_kmh = {start = 36, stop = 144, num = 19}   # numpy.linspace
    bridge.L = {start = 20, stop = 160, num = 8, log = true} # numpy.geomspace
    road.realisations = 100                   # R roughness realisations per case

    [study]
    metrics = ["accelerations", "comfort", "deflection", "tyres"]   # columns kept
    chunk = 32              # cases per batched-kernel call (and per result part file)
    common_roads = false    # true: realisation r has the same road in every case

Cases are the cartesian product of the axes in file order, the last one varying
fastest; the case index is the row-major index of the grid. With road.realisations,
case i's road seed is drawn from numpy.random.SeedSequence(entropy = the base
road.seed, spawn_key = (i,)), or (r,) with common_roads: it depends on the case (or
realisation) index alone, never on chunks, order or workers, and a case reruns alone
with `vbi simulate --set road.seed=<its seed>`. With common_roads and road.realisations
the first axis, the cases of a realisation are next to each other and share its road
table (vbi.road.shared_table: a few tables are kept).

File names (road.harmonics_csv, road.profile_csv: every text-valued field names a file)
are read relative to the study file's folder, wherever the sweep is started; the cases
get the resolved absolute path. Every file a study reads is fingerprinted (resolved path
and sha256) so that a run, its workers and a later --resume all read the same bytes.
A study may have at most 10 million cases (`vbi sweep --max-cases N`) and an axis at
most 100 000 values; the grid's size is checked before any axis is expanded.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import math
import os
import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from . import budget, params
from .errors import InputError
from .params import Scenario
from .recent import keep, recall

REALISATIONS = "road.realisations"
#: the column of the realisation index and of the derived road seed
REALISATION, SEED = "road.realisation", "road.seed"
#: metric groups a study can keep (see vbi.batch.METRIC_GROUPS)
METRICS = ("accelerations", "comfort", "deflection", "tyres")
STUDY_KEYS = {"metrics": METRICS, "chunk": 32, "common_roads": False}
RANGE_KEYS = ("start", "stop", "num", "log")
#: default limit on a study's number of cases (`vbi sweep --max-cases N` overrides it)
MAX_CASES = 10_000_000
#: values one axis may list (each is validated as a single run's field, about 50 us each);
#: many road realisations need no list: road.realisations = R
MAX_AXIS_VALUES = 100_000


@dataclass(frozen=True)
class Input:
    """A file a study reads: the field naming it, its resolved absolute path, its sha256
    (and size and mtime, to skip re-hashing an untouched file)."""

    field: str
    path: str
    sha256: str
    size: int
    mtime_ns: int

    def to_json(self) -> dict:
        return dict(field=self.field, path=self.path, sha256=self.sha256)

    @classmethod
    def read(cls, field: str, path: str) -> Input:
        """The fingerprint of `path` now; one-line InputError if it cannot be read."""
        try:
            with open(path, "rb") as fh:
                stat = os.fstat(fh.fileno())
                digest = hashlib.file_digest(fh, "sha256").hexdigest()
        except FileNotFoundError:
            raise InputError(f"{field}: {path} does not exist") from None
        except IsADirectoryError:
            raise InputError(f"{field}: {path} is a folder, not a file") from None
        except OSError as e:
            raise InputError(f"{field}: cannot read {path} ({e.strerror or e})") from None
        return cls(field, path, digest, stat.st_size, stat.st_mtime_ns)

    def check(self) -> None:
        """InputError naming the file if its content is no longer the fingerprinted one."""
        try:
            stat = os.stat(self.path)
        except OSError:
            raise InputError(f"{self.field}: {self.path} was read when the sweep started and "
                             "is gone; restore it, or start over with --force") from None
        if (stat.st_size, stat.st_mtime_ns) == (self.size, self.mtime_ns):
            return
        now = Input.read(self.field, self.path)
        if now.sha256 != self.sha256:
            raise InputError(f"{self.field}: {self.path} has changed since the sweep started "
                             f"(sha256 {self.sha256[:12]} then, {now.sha256[:12]} now); "
                             "restore it, or start over with --force")


@dataclass(frozen=True)
class Axis:
    """One swept parameter: its dotted name, its values (converted), its unit."""

    name: str
    values: tuple
    unit: str

    @property
    def column(self) -> str:
        return f"{self.name} [{self.unit}]"


@dataclass(frozen=True)
class Study:
    """The grid of cases of a study file; `case(i)` gives case i's axis values and scenario."""

    path: str
    text: str
    base: Scenario
    axes: tuple[Axis, ...]
    realisations: int  # 0: no realisations axis (the road seed is the base's or an axis)
    realisation_position: int  # index of the realisations axis among all axes
    metrics: tuple[str, ...]
    chunk: int
    common_roads: bool
    inputs: tuple[Input, ...] = ()  # every file the cases read (resolved path, sha256)
    #: the scenarios of the configurations met last (`case`), at most SCENARIOS_KEPT
    _scenarios: dict = field(default_factory=dict, compare=False, repr=False)

    def check_inputs(self) -> None:
        """InputError naming the first input file whose content is not the fingerprinted
        one (a worker calls it before each chunk: every chunk reads the same bytes)."""
        for item in self.inputs:
            item.check()

    def with_chunk(self, chunk: int) -> Study:
        return replace(self, chunk=chunk)

    @property
    def sha256(self) -> str:
        """sha256 of the study file's text: a partial run resumes only the same file."""
        return hashlib.sha256(self.text.encode()).hexdigest()

    @property
    def shape(self) -> tuple[int, ...]:
        sizes = [len(a.values) for a in self.axes]
        if self.realisations:
            sizes.insert(self.realisation_position, self.realisations)
        return tuple(sizes)

    @property
    def n_cases(self) -> int:
        return math.prod(self.shape)

    @property
    def n_chunks(self) -> int:
        return -(-self.n_cases // self.chunk)

    def chunk_cases(self, chunk: int) -> range:
        """Case indices of chunk number `chunk`."""
        return range(chunk * self.chunk, min((chunk + 1) * self.chunk, self.n_cases))

    def columns(self) -> list[str]:
        """Axis columns with units, in the table's order (case index first)."""
        names = ["case [-]"] + [a.column for a in self.axes]
        if self.realisations:
            at = 1 + self.realisation_position
            names[at:at] = [f"{REALISATION} [-]", f"{SEED} [-]"]
        return names

    def road_seed(self, case: int, realisation: int) -> int:
        """Road seed of a case: SeedSequence(base road.seed, spawn_key=(index,)), 53 bits."""
        return _spawned_seed(self.base.road.seed, realisation if self.common_roads else case)

    def case(self, i: int) -> tuple[dict, Scenario]:
        """({column: value} of the axes, scenario) of case i (row-major grid index)."""
        index = grid_index(i, self.shape)
        row, overrides = {"case [-]": i}, {}
        position = list(index)
        if self.realisations:
            realisation = int(position.pop(self.realisation_position))
        for axis, k in zip(self.axes, position, strict=True):
            value = axis.values[k]  # a list or table in the table as its TOML text
            row[axis.column] = params.toml_value(value) if isinstance(value, list | dict) \
                else value
            overrides[axis.name] = value
        if not self.realisations:
            return {c: row[c] for c in self.columns()}, self.base.replace(**overrides)
        seed = self.road_seed(i, realisation)
        row[f"{REALISATION} [-]"], row[f"{SEED} [-]"] = realisation, seed
        # a configuration's realisations: its scenario (kept) with the case's seed
        key = tuple(position)
        scenario = recall(self._scenarios, key)
        if scenario is None:
            scenario = keep(self._scenarios, key, self.base.replace(**overrides),
                            SCENARIOS_KEPT)
        return {c: row[c] for c in self.columns()}, scenario.with_road_seed(seed)

    def configuration_of(self, i: int) -> tuple[int, ...]:
        """The indices of case i along the axes other than the road's phases (seed,
        realisations): cases with the same differ in road.seed alone."""
        index = grid_index(i, self.shape)
        if self.realisations:
            index.pop(self.realisation_position)
        return tuple(int(k) for a, k in zip(self.axes, index, strict=True) if a.name != SEED)

    def configurations(self) -> list[tuple[dict, Scenario]]:
        """({axis: value}, scenario) per combination of the axes other than the road's
        phases (seed, realisations): every check of a single run (validation, RK4
        stability, road resolution) depends on nothing else, so these cover every case."""
        return [self.configuration(k) for k in range(self.n_configurations)]

    @property
    def configuration_shape(self) -> tuple[int, ...]:
        return tuple(len(a.values) for a in self.axes if a.name != SEED)

    @property
    def n_configurations(self) -> int:
        return math.prod(self.configuration_shape)

    def configuration(self, k: int) -> tuple[dict, Scenario]:
        """({axis: value}, scenario) of configuration k (row-major over the axes other
        than the road's phases)."""
        axes = [a for a in self.axes if a.name != SEED]
        index = np.unravel_index(k, self.configuration_shape) if axes else ()
        values = {a.name: a.values[int(i)] for a, i in zip(axes, index, strict=True)}
        return values, self.base.replace(**values)


#: configurations' scenarios a Study keeps for its cases (`Study.case`)
SCENARIOS_KEPT = 64


def grid_index(i: int, shape: tuple[int, ...]) -> list[int]:
    """numpy.unravel_index(i, shape) (row-major) as a list of ints, without numpy's call
    (a sweep takes two a case)."""
    rest, index = int(i), []
    for size in reversed(shape):
        rest, k = divmod(rest, size)
        index.append(k)
    if rest or i < 0:
        raise IndexError(f"case {i} is outside a grid of shape {shape}")
    return index[::-1]


@functools.lru_cache(maxsize=256)
def _spawned_seed(entropy: int, key: int) -> int:
    """SeedSequence(entropy, spawn_key=(key,))'s first 53 bits (kept: on common roads a
    realisation's cases, next to each other, share it)."""
    sequence = np.random.SeedSequence(entropy, spawn_key=(key,))
    # 53 bits: exact as a float, so `--set road.seed=...` reads it back unchanged
    return int(sequence.generate_state(1, np.uint64)[0] >> np.uint64(11))


def known_parameters(base: Scenario | None = None) -> list[str]:
    """Every dotted name an axis may use (the parameters of the base's vehicle model)."""
    return params.known_names(base) + [REALISATIONS]


def _unknown(name: str, base: Scenario | None = None) -> InputError:
    close = difflib.get_close_matches(name, known_parameters(base), n=1, cutoff=0.5)
    hint = f"; did you mean '{close[0]}'?" if close else "; see `vbi simulate --help`"
    return InputError(f"[axes] {name}: unknown parameter{hint}")


def _flatten_axes(table: dict) -> dict:
    """{'section.key': spec} from [axes], written `bridge.EI = ...` or `"bridge.EI" = ...`."""
    out = {}
    for key, value in table.items():
        if "." in key:
            items = [(key, value)]
        elif isinstance(value, dict) and key in params.SECTIONS:
            items = [(f"{key}.{k}", v) for k, v in value.items()]
        else:
            raise _unknown(key)
        for name, spec in items:
            if name in out:
                raise InputError(f"[axes] {name}: given twice")
            out[name] = spec
    return out


def _file_order(text: str, names) -> list[str]:
    """The axis names in the order they are written: TOML groups dotted keys by their
    first part (road.class and road.realisations together), so find each key's line."""
    def position(item):
        index, name = item
        section, key = (re.escape(p) for p in name.split(".", 1))
        pattern = (rf'^[ \t]*(?:"?{section}"?[ \t]*\.[ \t]*"?{key}"?|"{section}\.{key}")'
                   rf"[ \t]*=")
        match = re.search(pattern, text, re.MULTILINE)
        return (match.start() if match else math.inf, index)

    return [name for _, name in sorted(enumerate(names), key=position)]


def _values(name: str, spec, structured: bool = False) -> list:
    """The raw values of an axis: a list, or a {start, stop, num[, log]} range; for a field
    whose values are lists or tables (structured: bridge.spans, traffic.mix), a list of
    them."""
    if structured and isinstance(spec, list) and all(isinstance(v, list | dict) for v in spec):
        if not spec:
            raise InputError(f"[axes] {name}: the axis is empty; give at least one value")
        return spec
    if isinstance(spec, list):
        values = spec
    elif isinstance(spec, dict):
        bad = [k for k in spec if k not in RANGE_KEYS]
        if bad or not {"start", "stop", "num"} <= spec.keys():
            raise InputError(f"[axes] {name}: a range is {{start = ..., stop = ..., num = ...}} "
                             f"(optional log = true); got keys {', '.join(spec) or 'none'}")
        start, stop, num, log = (spec.get(k, False) for k in RANGE_KEYS)
        numbers = [v for v in (start, stop) if isinstance(v, int | float)
                   and not isinstance(v, bool)]
        if len(numbers) < 2:
            raise InputError(f"[axes] {name}: range start and stop must be numbers, got "
                             f"{start!r} and {stop!r}")
        if isinstance(num, bool) or not isinstance(num, int) or num < 0:
            raise InputError(f"[axes] {name}: range num = {num!r} is not allowed; it must be "
                             "an integer >= 1")
        if not isinstance(log, bool):
            raise InputError(f"[axes] {name}: log = {log!r} must be true or false")
        if log and not (start > 0 and stop > 0):
            raise InputError(f"[axes] {name}: a log range needs start > 0 and stop > 0, got "
                             f"{start!r} and {stop!r}")
        values = (np.geomspace if log else np.linspace)(start, stop, num).tolist()
    else:
        values = [spec]
    if not values:
        raise InputError(f"[axes] {name}: the axis is empty; give at least one value")
    for v in values:
        if isinstance(v, list | dict):
            raise InputError(f"[axes] {name}: {v!r} is not a single value")
    return values


def names_file(f) -> bool:
    """Whether a field's value is a file name (road.harmonics_csv, road.profile_csv,
    bridge.modes_file: the fields of kind "path")."""
    return f.kind == "path"


def resolve_file(name: str, value: str, folder: Path) -> str:
    """The absolute, symlink-free path of a file name relative to `folder` ('' stays '')."""
    if not value:
        return value
    try:
        return str((folder / Path(value).expanduser()).resolve())
    except (OSError, RuntimeError) as e:  # RuntimeError: a symlink loop
        raise InputError(f"{name}: {value!r} cannot be resolved ({e})") from None


def _size(spec) -> int | None:
    """The number of values of an axis spec without expanding it (None: not yet known)."""
    if isinstance(spec, list):
        return len(spec)
    if isinstance(spec, dict):
        num = spec.get("num")
        return num if isinstance(num, int) and not isinstance(num, bool) else None
    return 1


def _check_cases(specs: dict, limit: int) -> None:
    """Refuse a grid of more than `limit` cases before any axis is expanded, naming its
    largest axis."""
    sizes = {}
    for name, spec in specs.items():
        size = spec if name == REALISATIONS else _size(spec)
        if isinstance(size, int) and not isinstance(size, bool) and size >= 1:
            sizes[name] = size
        if name != REALISATIONS and name in sizes and size > MAX_AXIS_VALUES:
            raise InputError(f"[axes] {name}: {size:.4g} values; an axis may list at most "
                             f"{MAX_AXIS_VALUES} (each is validated as a single run's); for "
                             "many roads use road.realisations = R")
    total = math.prod(sizes.values())
    if total > limit:
        name = max(sizes, key=sizes.get)
        rest = total // sizes[name]
        budget.check_count(f"[axes] {name}", total, limit,
                           f"the study's number of cases ({sizes[name]} x {rest} of the "
                           "other axes)", "--max-cases")


def _axis(base: Scenario, name: str, spec, folder: Path) -> Axis:
    """An axis whose every value is converted and validated as in a single run (a file
    name resolved against `folder`)."""
    if name == "vehicle.model":
        raise InputError("[axes] vehicle.model: not an axis (each model has its own "
                         "parameters and result columns); run one study per model, with "
                         "vehicle.model in the study's [vehicle] section")
    try:
        section, f = params.field_spec(name, base)
    except InputError:
        raise _unknown(name, base) from None
    values = []
    for raw in _values(name, spec, structured=f.kind == "value"):
        try:
            scenario = base.replace(**{name: raw}).validate()
        except InputError as e:
            raise InputError(f"[axes] {e}") from None
        value = getattr(scenario.section(section), f.name)
        values.append(resolve_file(f"[axes] {name}", value, folder) if names_file(f)
                      else value)
    if len({params.toml_value(v) for v in values}) < len(values):
        raise InputError(f"[axes] {name}: a value repeats in {values}")
    return Axis(name, tuple(values), f.metadata["unit"])


def _study_options(table: dict) -> dict:
    options = dict(STUDY_KEYS)
    for key, value in table.items():
        if key not in STUDY_KEYS:
            close = difflib.get_close_matches(key, STUDY_KEYS, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise InputError(f"[study] {key}: unknown key; allowed: "
                             f"{', '.join(STUDY_KEYS)}{hint}")
        options[key] = value
    metrics = options["metrics"]
    if not isinstance(metrics, list | tuple) or not metrics:
        raise InputError(f"[study] metrics: {metrics!r} is not allowed; give a non-empty list "
                         f"of {', '.join(METRICS)}")
    for m in metrics:
        if m not in METRICS:
            close = difflib.get_close_matches(str(m), METRICS, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise InputError(f"[study] metrics: {m!r} is not one of {', '.join(METRICS)}{hint}")
    chunk = options["chunk"]
    if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
        raise InputError(f"[study] chunk: {chunk!r} is not allowed; it must be an integer >= 1")
    if not isinstance(options["common_roads"], bool):
        raise InputError(f"[study] common_roads: {options['common_roads']!r} must be true or "
                         "false")
    options["metrics"] = tuple(m for m in METRICS if m in metrics)
    return options


def _inputs(base: Scenario, axes) -> tuple[Input, ...]:
    """Fingerprints of every file the cases read: file-name fields of the base that no
    axis overrides, and every value of a file-name axis."""
    names = {}
    swept = {a.name for a in axes}
    for section in params.SECTIONS:
        for f in base.fields(section):
            name = f.dotted
            value = getattr(base.section(section), f.name)
            if names_file(f) and value and name not in swept:
                names.setdefault(value, name)
    for axis in axes:
        if names_file(params.field_spec(axis.name, base)[1]):
            for value in axis.values:
                if value:
                    names.setdefault(value, f"[axes] {axis.name}")
    return tuple(Input.read(field, path) for field, path in
                 sorted((field, path) for path, field in names.items()))


def parse(text: str, path: str = "<study>", folder=None, max_cases: int = MAX_CASES) -> Study:
    """The study of a TOML text (see the module docstring); one-line InputError if bad.
    File names are resolved against `folder` (default: the current folder); a grid of
    more than `max_cases` cases is refused before it is expanded."""
    folder = Path.cwd() if folder is None else Path(folder)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"study: {path} is not valid TOML ({e})") from None
    axes_table = data.pop("axes", {})
    options = _study_options(data.pop("study", {}))
    allowed = (*params.SECTIONS, params.VEHICLES, params.TRAFFIC, "axes", "study")
    for section, value in data.items():
        if section in (params.VEHICLES, params.TRAFFIC):  # checked by params.from_dict
            continue
        if section not in params.SECTIONS or not isinstance(value, dict):
            close = difflib.get_close_matches(section, allowed, n=1)
            hint = f"; did you mean [{close[0]}]?" if close else ""
            raise InputError(f"[{section}]: unknown section; allowed: "
                             f"{', '.join(allowed)}{hint}")
    base = params.from_dict(data).validate()
    for section in params.SECTIONS:
        for f in base.fields(section):
            if names_file(f):
                value = getattr(getattr(base, section), f.name)
                setattr(getattr(base, section), f.name, resolve_file(f.dotted, value, folder))
    if not isinstance(axes_table, dict):
        raise InputError("[axes]: must be a table of section.key = values")
    specs = _flatten_axes(axes_table)
    _check_cases(specs, max_cases)
    axes, realisations, position = [], 0, 0
    for name in _file_order(text, list(specs)):
        spec = specs[name]
        if name == REALISATIONS:
            if isinstance(spec, bool) or not isinstance(spec, int) or spec < 1:
                raise InputError(f"[axes] {REALISATIONS}: {spec!r} is not allowed; it must be "
                                 "an integer >= 1 (the number of road realisations)")
            realisations, position = spec, len(axes)
            continue
        axes.append(_axis(base, name, spec, folder))
    if realisations and (base.road.harmonics_csv
                         or any(a.name == "road.harmonics_csv" for a in axes)):
        raise InputError(f"[axes] {REALISATIONS}: not allowed with road.harmonics_csv, whose "
                         "road has no random phases to draw")
    if realisations and any(a.name == SEED for a in axes):
        raise InputError(f"[axes] {SEED}: not allowed with {REALISATIONS}, which draws "
                         "each case's seed (set the entropy as [road] seed)")
    return Study(str(path), text, base, tuple(axes), realisations, position,
                 options["metrics"], options["chunk"], options["common_roads"],
                 _inputs(base, axes))


def load(path, max_cases: int = MAX_CASES) -> Study:
    """The study of a TOML file (read by `files.read_text`: UTF-8, a BOM allowed; one-line
    errors for a missing, unreadable or non-regular file); its file names are read relative
    to the file's folder."""
    from .files import read_text

    path = Path(path)
    return parse(read_text(path, "study"), str(path), folder=path.absolute().parent,
                 max_cases=max_cases)
