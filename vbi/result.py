"""The histories of one crossing, with units: saved as .npz, .csv (+ sidecar .json), .nc
(netCDF) or .mat (MATLAB) and loaded back; handed to pandas or xarray.

Columns follow the paper's notation: y_a (body bounce), theta (pitch), y_s1, y_s2
(driver and passenger seats), y_t1, y_t2 (front and rear unsprung masses), q_j (modal
coordinates); `_dot` and `_ddot` are velocities and accelerations (from the equations
of motion, not finite differences). Vertical quantities are positive upward; vehicle
DOFs are measured from static equilibrium on a rigid, smooth road.
"""

from __future__ import annotations

import csv
import functools
import hashlib
import io
import json
import re
import zipfile
from collections.abc import MutableMapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import InputError, require
from .files import atomic_write, atomic_write_text, check_readable, check_writable, read_text


def output_names(positions) -> list[str]:
    """Column suffixes of bridge output points: x50, x37.5 (m)."""
    return [f"x{float(x):g}" for x in positions]


def unit_of(name: str, dof_units: dict | None = None) -> str:
    """SI unit of a result column; dof_units: {vehicle DOF: "m" or "rad"} of the model
    (default: theta* in rad, other DOFs in m)."""
    base, order = name, 0
    for suffix, k in (("_ddot", 2), ("_dot", 1)):
        if name.endswith(suffix):
            base, order = name[: -len(suffix)], k
            break
    if base in ("time",):
        return "s"
    if base.startswith(("tyre_force", "contact_force")):
        return "N"
    if base == "contact_loss":
        return "-"
    if base.startswith("road_"):
        return "m"
    if base.startswith(("moment_", "static_moment_")):
        return "N m"
    if base.startswith("shear_"):
        return "N"
    if base.startswith("q_"):
        length = "m kg^(1/2)"
    elif dof_units and base in dof_units:
        length = dof_units[base]
    elif base.startswith("theta"):
        length = "rad"
    else:
        length = "m"
    return length + ("", "/s", "/s^2")[order]


#: a traffic run's column of one vehicle: v1.y_a, v12.tyre_force_1, ...
VEHICLE_COLUMN = re.compile(r"v\d+\.")


class Deferred(MutableMapping):
    """A mapping, in insertion order, whose values may be given as functions of no
    arguments: each is called at the first access to its key and its value kept. A run's
    derived columns (the road under each contact, the bridge's outputs and static
    response) and its scenario's TOML text are made only when read; pickling, saving and
    iterating over the values make them all."""

    def __init__(self, values=()):
        self._values = dict(values)

    def __getitem__(self, key):
        value = self._values[key]
        if callable(value):
            value = self._values[key] = value()
        return value

    def __setitem__(self, key, value):
        self._values[key] = value

    def __delitem__(self, key):
        del self._values[key]

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)

    def __contains__(self, key):
        return key in self._values

    def __getstate__(self):
        return {key: self[key] for key in self._values}

    def __setstate__(self, state):
        self._values = dict(state)

    def __repr__(self):
        return f"Deferred({list(self._values)})"


def vehicle_columns(kernel, positions, rates, accelerations, outputs, road_under) -> dict:
    """A vehicle's columns: its DOFs with `_dot` and `_ddot` (arrays (T, N_VEHICLE)), its
    kernel's outputs (contact forces first), the road under each contact `road_k` (m;
    road_under() gives r(xi_k) as (T, N_CONTACTS), called when a road_k is first read)
    and, for tyres, `contact_loss` (1 where a tyre would pull)."""
    columns = {}
    for j, name in enumerate(kernel.VEHICLE_DOFS):
        columns[name] = positions[:, j]
        columns[f"{name}_dot"] = rates[:, j]
        columns[f"{name}_ddot"] = accelerations[:, j]
    for j, name in enumerate(kernel.OUTPUT_NAMES):
        columns[name] = outputs[:, j] + 0.0  # a flying tyre's 0 * (negative) is 0, not -0
    under = _once(road_under)
    for k in range(kernel.N_CONTACTS):  # r(xi_k): the profile under contact k
        columns[f"road_{k + 1}"] = functools.partial(_column_of, under, k)
    forces = [columns[n] for n, tyre in zip(kernel.CONTACT_FORCES, kernel.TYRES, strict=True)
              if tyre]
    if forces:
        columns["contact_loss"] = lambda: np.any([f < 0 for f in forces], axis=0) * 1.0
    return columns


def _once(make):
    """A function of no arguments that returns make(), made at its first call and kept."""
    kept = []

    def value():
        if not kept:
            kept.append(make())
        return kept[0]

    return value


def _column_of(table, k: int) -> np.ndarray:
    return np.ascontiguousarray(table()[:, k])


def bridge_columns(bridge, output_x, q, q_dot, q_ddot, static_deflection,
                   static_moment) -> dict:
    """The modal coordinates q_j with their rates, and at each output point the deflection
    with its rates, bending moment, shear and the static deflection and moment
    (static_deflection() and static_moment() give them as (T, len(output_x)), called when
    first read; the others are made when read too)."""
    columns = {}
    for j in range(q.shape[1]):
        columns[f"q_{j + 1}"] = q[:, j]
        columns[f"q_{j + 1}_dot"] = q_dot[:, j]
        columns[f"q_{j + 1}_ddot"] = q_ddot[:, j]
    static_deflection, static_moment = _once(static_deflection), _once(static_moment)
    for o, (x, name) in enumerate(zip(output_x, output_names(output_x), strict=True)):
        at = [x]
        columns[f"deflection_{name}"] = functools.partial(_at, bridge.deflection, at, q)
        columns[f"deflection_{name}_dot"] = functools.partial(_at, bridge.deflection, at, q_dot)
        columns[f"deflection_{name}_ddot"] = functools.partial(_at, bridge.deflection, at,
                                                               q_ddot)
        columns[f"moment_{name}"] = functools.partial(_at, bridge.moment, at, q)
        columns[f"shear_{name}"] = functools.partial(_at, bridge.shear, at, q)
        columns[f"static_deflection_{name}"] = functools.partial(_column_of, static_deflection,
                                                                 o)
        columns[f"static_moment_{name}"] = functools.partial(_column_of, static_moment, o)
    return columns


def _at(response, x, modal) -> np.ndarray:
    """response(x, modal) at the one point x, as a column."""
    return response(x, modal)[:, 0]


def model_meta(kernel) -> dict:
    """What a Result says about the vehicle model that produced it."""
    from . import __version__

    return dict(model=kernel.MODEL, title=kernel.TITLE,
                vehicle_dofs=list(kernel.VEHICLE_DOFS), dof_labels=list(kernel.DOF_LABELS),
                dof_units=dict(zip(kernel.VEHICLE_DOFS, kernel.DOF_UNITS, strict=True)),
                contact_labels=list(kernel.CONTACT_LABELS),
                contact_forces=list(kernel.CONTACT_FORCES),
                comfort_points=[list(p) for p in kernel.COMFORT_POINTS],
                surface_velocity=kernel.SURFACE_VELOCITY,
                kernel_hash=kernel.INPUT_HASH, vbi_version=__version__)


def bridge_meta(bridge, output_x, dt: float) -> dict:
    """What a Result says about the bridge and the step."""
    return dict(n_modes=bridge.n_modes, dt_s=float(dt), bridge_length_m=float(bridge.length),
                bridge=bridge.description,
                bridge_frequencies_hz=[float(f) for f in bridge.frequencies_hz],
                bridge_outputs_m=[float(x) for x in output_x],
                supports_m=[float(s.x) for s in bridge.supports if s.kind != "spring"])


def scenario_text(scenario):
    """params.dumps of the scenario as it is now, made when first read (a function for a
    Deferred mapping: the scenario is copied, so a later change to it does not show)."""
    from .params import dumps

    copy = scenario.replace()
    return lambda: dumps(copy)


@dataclass
class Result:
    """A run's columns (time first) and metadata; both are Deferred mappings: derived
    columns are made when first read."""

    columns: dict[str, np.ndarray]
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        if not isinstance(self.columns, Deferred):
            self.columns = Deferred(self.columns)
        if not isinstance(self.meta, Deferred):
            self.meta = Deferred(self.meta)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    @property
    def time(self) -> np.ndarray:
        return self.columns["time"]

    @property
    def names(self) -> list[str]:
        return list(self.columns)

    def unit(self, name: str) -> str:
        """SI unit of a column (the model's DOF units)."""
        return unit_of(name, self.meta.get("dof_units"))

    @classmethod
    def from_kernel(cls, kernel, crossing, time, x_front, states, accelerations, outputs,
                    events=()):
        """The columns of a run: time, front contact position, every state with its rates,
        the kernel's outputs (contact forces first), lift-off, and the bridge's responses
        at its output points (deflection and its rates, bending moment, shear)."""
        from .road import hermite

        nv, nq = kernel.N_VEHICLE, kernel.N_VEHICLE + crossing.n_modes
        xi = _once(lambda: crossing.contact_positions(time))
        static = _once(lambda: crossing.static_coordinates(xi()))
        vehicle = vehicle_columns(kernel, states[:, :nv], states[:, nq:nq + nv],
                                  accelerations[:, :nv], outputs,
                                  lambda: hermite(crossing.road, xi(), slope=False))
        bridge = bridge_columns(crossing.bridge, crossing.output_x, states[:, nv:nq],
                                states[:, nq + nv:], accelerations[:, nv:],
                                lambda: crossing.static_outputs(static(), 0),
                                lambda: crossing.static_outputs(static(), 2))
        # the states first (vehicle DOFs, then modes), then the outputs, then the bridge's
        dofs, modes = 3 * nv, 3 * crossing.n_modes
        order = (list(vehicle)[:dofs] + list(bridge)[:modes] + list(vehicle)[dofs:]
                 + list(bridge)[modes:])
        both = vehicle | bridge
        columns = {"time": time, "x_front": x_front} | {n: both[n] for n in order}
        meta = dict(model_meta(kernel), contact=crossing.scenario.run.contact,
                    **bridge_meta(crossing.bridge, crossing.output_x, crossing.scenario.run.dt),
                    events=[[float(v) for v in e] for e in events],
                    scenario_toml=scenario_text(crossing.scenario))
        return cls(columns, meta)

    def vehicle(self, index: int) -> Result:
        """Vehicle `index` (1-based) of a traffic run as a one-vehicle Result: its columns
        `v<index>.name` as `name`, with the bridge's and its own metadata, so that every
        summary of a single run applies."""
        vehicles = self.meta.get("vehicles") or []
        if not 1 <= index <= len(vehicles):
            raise InputError(f"vehicle: {index} is not a vehicle of this run (1..{len(vehicles)})")
        prefix = f"v{index}."
        columns = {"time": self.time}
        columns.update({n[len(prefix):]: v for n, v in self.columns.items()
                        if n.startswith(prefix)})
        columns.update({n: v for n, v in self.columns.items()
                        if n != "time" and not VEHICLE_COLUMN.match(n)})
        meta = {k: v for k, v in self.meta.items() if k != "vehicles"}
        return Result(columns, dict(meta, **vehicles[index - 1]))

    def __repr__(self) -> str:
        names = self.names
        shown = ", ".join(names[:6]) + (", ..." if len(names) > 6 else "")
        time = self.columns.get("time")
        span = (f"{time[-1] - time[0]:.4g} s, {len(time) - 1} steps, " if time is not None
                and len(time) else "")
        return (f"Result({self.meta.get('model', '?')}, {span}{len(names)} columns: "
                f"{shown})")

    @property
    def units(self) -> dict[str, str]:
        """{column: SI unit}."""
        return {n: unit_of(n) for n in self.columns}

    # --- other tools --------------------------------------------------------------
    def to_pandas(self):
        """DataFrame indexed by time (s), one column per history (names as in the Result);
        `attrs["units"]` gives each column's unit, the other attrs are `meta`."""
        pd = _require("pandas", "Result.to_pandas")
        data = {n: v for n, v in self.columns.items() if n != "time"}
        frame = pd.DataFrame(data, index=pd.Index(self.time, name="time"))
        frame.attrs = {"units": self.units, **self.meta}
        return frame

    def to_xarray(self):
        """xarray.Dataset over the dimension `time` (s; `x_front`, the front axle's
        position, as a second coordinate): one variable per history with its `units`
        attribute; the metadata (model, kernel hash, dt, the scenario as TOML in
        `scenario_toml`) as the Dataset's attributes."""
        xr = _require("xarray", "Result.to_xarray")
        coords = {"time": ("time", self.time, {"units": "s", "long_name": "time"})}
        if "x_front" in self.columns:
            coords["x_front"] = ("time", self["x_front"],
                                 {"units": "m", "long_name": "front axle position"})
        data = {n: ("time", v, {"units": unit_of(n)}) for n, v in self.columns.items()
                if n not in coords}
        return xr.Dataset(data, coords=coords, attrs=_plain_attributes(self.meta))

    # --- output -----------------------------------------------------------------
    def save(self, path, field: str = "--out") -> Path:
        """Write the run, atomically, by suffix: .npz (all columns + metadata), .csv (one
        header row `name [unit]`, then the data; metadata in the sidecar `<path>.json`),
        .nc (netCDF 3 through xarray's scipy engine: `to_xarray`), .mat (MATLAB, via
        scipy.io.savemat: the columns as column vectors, `units` and `meta` structs)."""
        path = check_output(path, field)
        if path.suffix == ".npz":
            atomic_write(path, lambda fh: np.savez(
                fh, **self.columns, __meta__=np.array(json.dumps(dict(self.meta)))), field)
        elif path.suffix == ".csv":
            text = self._csv_text()
            sidecar = dict(self.meta, columns=self.names, units=self.units,
                           csv_sha256=hashlib.sha256(text.encode()).hexdigest())
            atomic_write_text(sidecar_path(path), json.dumps(sidecar, indent=1) + "\n", field)
            atomic_write_text(path, text, field)
        elif path.suffix == ".nc":
            data = bytes(self.to_xarray().to_netcdf(engine="scipy"))
            atomic_write(path, lambda fh: fh.write(data), field)
        else:
            from scipy.io import savemat

            names = matlab_names(self.names)
            content = {names[n]: v for n, v in self.columns.items()}
            content["units"] = {names[n]: u for n, u in self.units.items()}
            content["meta"] = {k: "" if v is None else v for k, v in self.meta.items()}
            content["column_names"] = np.array(self.names, dtype=object)
            atomic_write(path, lambda fh: savemat(fh, content, oned_as="column",
                                                  long_field_names=True), field)
        return path

    def _csv_text(self) -> str:
        out = io.StringIO()
        w = csv.writer(out, lineterminator="\n")
        w.writerow([f"{n} [{unit_of(n)}]" for n in self.columns])
        w.writerows(np.column_stack(list(self.columns.values())).tolist())
        return out.getvalue()

    @classmethod
    def load(cls, path) -> Result:
        """A run written by `save` (.npz, .csv with its sidecar .json, .nc, .mat)."""
        path = Path(path)
        field = "Result.load"
        if path.suffix == ".npz":
            check_readable(path, field)
            try:
                with np.load(path) as data:
                    meta = json.loads(str(data["__meta__"])) if "__meta__" in data else {}
                    return cls({k: data[k] for k in data.files if k != "__meta__"}, meta)
            except (OSError, ValueError, zipfile.BadZipFile) as e:
                raise InputError(f"{field}: {path} is not a .npz written by vbi ({e})"
                                 ) from None
        if path.suffix == ".nc":
            xr = _require("xarray", "Result.load of .nc")
            with xr.open_dataset(path, engine="scipy") as ds:
                columns = {"time": ds["time"].values}
                columns.update({n: ds[n].values for n in ds.coords if n != "time"})
                columns.update({n: ds[n].values for n in ds.data_vars})
                meta = {k: _matlab_scalar(v) for k, v in ds.attrs.items()}
            return cls(columns, meta)
        if path.suffix == ".mat":
            from scipy.io import loadmat

            check_readable(path, field)
            data = loadmat(path, squeeze_me=True, chars_as_strings=True)
            names = [str(n) for n in np.atleast_1d(data["column_names"])]
            safe = matlab_names(names)
            meta_struct = data["meta"]
            meta = {k: _matlab_scalar(meta_struct[k]) for k in meta_struct.dtype.names or ()}
            return cls({n: np.atleast_1d(data[safe[n]]).astype(float) for n in names}, meta)
        text = read_text(path, field)
        meta, lines = {}, text.splitlines()
        while lines and lines[0].startswith("# "):  # files written before the sidecar
            key, _, value = lines.pop(0)[2:].partition(": ")
            meta[key] = value
        header = next(csv.reader(lines[:1]))
        names = [h.rsplit(" [", 1)[0] for h in header]
        sidecar = sidecar_path(path)
        if sidecar.exists():
            meta = json.loads(read_text(sidecar, field))
            digest = meta.pop("csv_sha256", None)
            if digest and digest != hashlib.sha256(text.encode()).hexdigest():
                raise InputError(f"{field}: {sidecar} describes another version of {path} "
                                 "(sha256 differs); the two files do not belong together")
            meta.pop("columns", None)
            meta.pop("units", None)
        values = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
        return cls({n: values[:, j] for j, n in enumerate(names)}, meta)


#: what `Result.save` writes
OUTPUT_SUFFIXES = (".npz", ".csv", ".nc", ".mat")


def sidecar_path(path) -> Path:
    """`run.csv` -> `run.csv.json`: the CSV's metadata (as vbi sweep's tables)."""
    return Path(f"{path}.json")


def check_output(path, field: str = "--out") -> Path:
    """Refuse, before any work, a results path `Result.save` could not write: its suffix
    (OUTPUT_SUFFIXES), its folder (`files.check_writable`), xarray missing for .nc."""
    path = check_writable(path, field, OUTPUT_SUFFIXES)
    if path.suffix == ".nc":
        _require("xarray", f"{field} {path}")
    return path


def _require(module: str, what: str):
    """Import an optional package of the `io` extra; a one-line InputError if missing."""
    import importlib

    require(what, "io", module)
    return importlib.import_module(module)


def matlab_names(names) -> dict[str, str]:
    """{name: MATLAB-safe name}: a letter first, then letters, digits, '_', at most 63
    characters, unique."""
    out, used = {}, set()
    for name in names:
        safe = re.sub(r"[^A-Za-z0-9_]", "_", name)
        if not safe or not safe[0].isalpha():
            safe = "v_" + safe
        safe = safe[:63]
        stem, k = safe, 1
        while safe in used:
            k += 1
            safe = f"{stem[:60]}_{k}"
        used.add(safe)
        out[name] = safe
    return out


def _matlab_scalar(value):
    """A loadmat leaf or a netCDF attribute back to a Python str, int or float."""
    value = np.asarray(value)
    if value.dtype.kind in "US":
        return str(value)
    if value.size == 1:
        item = value.item()
        return int(item) if isinstance(item, int | np.integer) else item
    return value


def _plain_attributes(meta: dict) -> dict:
    """netCDF attributes: str, int or float (None -> '', bool -> 0/1)."""
    out = {}
    for key, value in meta.items():
        if value is None:
            value = ""
        elif isinstance(value, bool):
            value = int(value)
        elif not isinstance(value, str | int | float):
            value = json.dumps(value)
        out[key] = value
    return out


def check_output_path(path: Path, suffixes, field: str = "--out") -> None:
    """Fail before any work if an output cannot be written where asked (see
    `files.check_writable`)."""
    check_writable(path, field, suffixes)
