"""Many crossings through the generated kernels' crossing_metrics, metrics only.

Each case is made ready by `vbi.crossing.Crossing` (the validation and step-size
checks of a single run, its road table, time grid and initial state); the cases are
packed into flat arrays and integrated by the kernel's `crossing_metrics`, in parallel
over numba.get_num_threads() threads (one case per thread at a time; the kernel runs
without the GIL), which calls the single-case `rk4` and keeps running metrics instead
of histories (the kernel's `rk4_batch` does the same in one prange call). So a case's
metrics are those of `Crossing(scenario).run()`, whatever the chunk or the number of
threads.

Metrics (columns with units):
- accelerations: peak |p''| and RMS p'' of each vehicle DOF (seats, body bounce and
  pitch, axles) over the run's samples;
- comfort: ISO 2631-1 a_w (eq. 1) and VDV (eq. 5) of the channels of `vbi simulate`'s
  summary (the model's COMFORT_POINTS; for the half car seats and body bounce with Wk,
  pitch with We;
  vbi.comfort.digital_weighting, filter started at rest) at the grid's mean sampling
  rate, as comfort.comfort_metrics of the same history;
- deflection: peak |y(L/2, t)|, the peak static deflection under the static axle
  loads at the same positions (same modes), and DAF = their ratio;
- tyres: minimum force of each tyre (static + dynamic, N) and lift-off (any < 0).
"""

from __future__ import annotations

import functools
import importlib
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numba
import numpy as np

from . import comfort
from .crossing import Crossing
from .errors import InputError, SimulationError
from .kernels import bonded
from .recent import keep
from .result import unit_of
from .summary import sampling_rate

#: a second-order section that passes its input unchanged (pads a shorter weighting)
IDENTITY_SECTION = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
#: an extra column derived from the kernel's metrics: any tyre force below zero
LIFT_OFF = "lift_off [-]"

def comfort_channels(kernel) -> list[tuple[int, str]]:
    """(index in VEHICLE_DOFS, ISO 2631-1 weighting) of each of the model's comfort points."""
    return [(kernel.VEHICLE_DOFS.index(dof), weighting)
            for _, dof, weighting in kernel.COMFORT_POINTS]


@functools.lru_cache(maxsize=1024)
def weighting_sections(weightings: tuple, fs_hz: float) -> np.ndarray:
    """(channel, section, 6) array of comfort.digital_weighting(w, fs_hz) for each weighting,
    padded with IDENTITY_SECTION; once per sampling rate (cases on the same grid share it;
    designing the filters costs about as much as a case's RK4)."""
    designs = [comfort.digital_weighting(w, fs_hz) for w in weightings]
    n = max((len(d) for d in designs), default=1)
    sections = np.array([np.vstack([d] + [IDENTITY_SECTION] * (n - len(d))) for d in designs])
    sections = sections.reshape(len(designs), n, 6)
    sections.flags.writeable = False
    return sections


#: configurations' prepared Crossings a sweep keeps from chunk to chunk (`prepare`'s
#: templates; the most recently used; a paper crossing holds about 0.3 MB)
TEMPLATES_KEPT = 32


def prepare(scenarios, threads: int = 1, configurations=None, templates=None
            ) -> list[Crossing]:
    """A Crossing per scenario (validated as a single run, and sampled finely enough for
    the ISO 2631-1 weightings), built by `threads` threads (the road tables' FFTs run
    without the GIL). configurations: a key per scenario, equal for scenarios that differ
    in road.seed alone (a study's realisations): the first of each key is prepared in
    full, the others from it with their own road (Crossing.with_road_seed). templates: a
    dict {key: prepared Crossing} kept from call to call (a sweep's chunks): a key found
    there is not prepared again; the TEMPLATES_KEPT most recently used are kept."""
    keys = list(range(len(scenarios)) if configurations is None else configurations)
    templates = {} if templates is None else templates
    first = {}
    for i, key in enumerate(keys):
        first.setdefault(key, i)
    firsts = sorted(i for key, i in first.items() if key not in templates)
    out = dict(zip(firsts, _map(_prepared, [scenarios[i] for i in firsts], threads),
                   strict=True))
    chosen = {key: templates[key] if key in templates else out[i] for key, i in first.items()}
    for key, template in chosen.items():
        keep(templates, key, template, TEMPLATES_KEPT)
    rest = [i for i in range(len(scenarios)) if i not in out]
    made = _map(lambda i: with_road_seed(chosen[keys[i]], scenarios[i]), rest, threads)
    out.update(zip(rest, made, strict=True))
    return [out[i] for i in range(len(scenarios))]


def _map(function, items, threads: int) -> list:
    if threads <= 1 or len(items) < 2:
        return [function(item) for item in items]
    with ThreadPoolExecutor(threads) as pool:
        return list(pool.map(function, items))


def with_road_seed(template, scenario):
    """`template` (a prepared Crossing) for a scenario that differs from its own in road.seed
    alone; a traffic case is prepared in full."""
    if isinstance(template, Crossing):
        return template.with_road_seed(scenario)
    return _prepared(scenario)


def _prepared(scenario) -> Crossing:
    """A Crossing, or for a scenario with [[vehicles]] a vbi.traffic.Traffic."""
    if scenario.is_traffic:
        from .traffic import Traffic

        crossing = Traffic(scenario)
    else:
        crossing = Crossing(scenario)
    sampling_rate(crossing.time, scenario.run.dt)
    return crossing


def _column(name: str, weighting: dict, dof_units: dict) -> str:
    """Column name with unit of one of the kernel's metric names; a_w and VDV carry their
    weighting (y_s1_ddot_a_w_Wk [m/s^2], theta_ddot_vdv_We [rad/s^1.75])."""
    if name.endswith("_lift_offs"):
        return f"{name} [-]"
    if name.endswith("_airborne"):
        return f"{name} [s]"
    for suffix in ("_peak", "_rms", "_a_w", "_vdv", "_min"):
        if name.endswith(suffix):
            base = name[: -len(suffix)].removesuffix("_static")
            unit = unit_of(base, dof_units)
            if suffix in ("_a_w", "_vdv"):
                name = f"{name}_{weighting[base]}"
                unit = unit.replace("s^2", "s^1.75") if suffix == "_vdv" else unit
            return f"{name} [{unit}]"
    raise ValueError(f"unknown metric {name}")


def _dof_units(kernel) -> dict:
    return dict(zip(kernel.VEHICLE_DOFS, kernel.DOF_UNITS, strict=True))


def _weightings(kernel) -> dict:
    return {f"{kernel.VEHICLE_DOFS[j]}_ddot": w for j, w in comfort_channels(kernel)}


METRIC_GROUPS = {
    "accelerations": lambda name: name.endswith(("_ddot_peak", "_ddot_rms")),
    "comfort": lambda name: name.endswith(("_a_w", "_vdv")),
    "deflection": lambda name: name.startswith(("deflection_", "daf_")),
    "tyres": lambda name: name.endswith(("_min", "_lift_offs", "_airborne"))
    or name == LIFT_OFF,
}


def daf_column(o: int) -> str:
    """The DAF column of bridge output point o (from 1)."""
    return f"daf_{o} [-]"


def metric_columns(kernel, n_probes: int, groups=tuple(METRIC_GROUPS)) -> list[str]:
    """Columns (with units) of the metric groups, in the kernel's order, for n_probes
    bridge output points (deflection_o_... and daf_o for o = 1..n_probes)."""
    derived = [daf_column(o) for o in range(1, n_probes + 1)] + [LIFT_OFF]
    names = [*kernel.batch_metric_names(_weighted(kernel), n_probes), *derived]
    keep = [n for n in names if any(METRIC_GROUPS[g](n) for g in groups)]
    weightings, units = _weightings(kernel), _dof_units(kernel)
    return [n if n in derived else _column(n, weightings, units) for n in keep]


def _weighted(kernel) -> np.ndarray:
    return np.array([j for j, _ in comfort_channels(kernel)], dtype=np.int64)


def _offsets(arrays) -> np.ndarray:
    return np.concatenate([[0], np.cumsum([a.size for a in arrays])]).astype(np.int64)


def n_probes(crossings) -> int:
    """The number of bridge output points, the same for every crossing of a batch."""
    counts = {c.n_probes if isinstance(c, Case) else len(c.output_x) for c in crossings}
    if len(counts) > 1:
        raise InputError(f"bridge.outputs: the cases have {sorted(counts)} output points; "
                         "a study's cases must all have the same number (set bridge.outputs)")
    return counts.pop()


@dataclass(frozen=True)
class Case:
    """What the batched kernel reads of one prepared crossing (picklable: a process can
    prepare it): its kernel module's name, grid, initial state, parameters, bridge array,
    output-point shapes, road table, state limits, contact law and sampling rate (Hz)."""

    kernel: str
    time: np.ndarray
    state0: np.ndarray
    params: np.ndarray
    bridge: np.ndarray
    probes: np.ndarray
    road: np.ndarray
    limits: np.ndarray
    unilateral: bool
    fs: float
    n_probes: int

    @classmethod
    def of(cls, crossing) -> Case:
        return cls(crossing.kernel.__name__, crossing.time, crossing.initial_state(),
                   crossing.params, crossing.bridge_array, crossing.probes.ravel(),
                   crossing.road, crossing.state_limits(), crossing.unilateral,
                   sampling_rate(crossing.time), len(crossing.output_x))

    @property
    def module(self):
        return importlib.import_module(self.kernel)


def cases_of(crossings) -> list[Case]:
    """Each Crossing as its Case (a Case is kept as it is)."""
    return [Case.of(c) if isinstance(c, Crossing) else c for c in crossings]  # traffic: as is


def pack(crossings, roads_joined: bool = True) -> tuple:
    """The arguments of rk4_batch for crossings (or Cases) sharing one kernel (metrics
    zeroed). roads_joined=False: the road tables left as they are, a tuple of one per
    case, and road_start None (`integrate` reads either; rk4_batch needs them joined):
    joining a chunk's tables copied 160 kB a paper case, 24 us."""
    cases = cases_of(crossings)
    kernel = cases[0].module
    times = [c.time for c in cases]
    states = [c.state0 for c in cases]
    roads = [c.road for c in cases]
    bridges = [c.bridge for c in cases]
    probes = [c.probes for c in cases]
    fs = np.array([c.fs for c in cases])
    weightings = tuple(w for _, w in comfort_channels(kernel))
    weighting = np.array([weighting_sections(weightings, f) for f in fs])
    weighted = _weighted(kernel)
    n_metrics = len(kernel.batch_metric_names(weighted, n_probes(cases)))
    return (np.concatenate(times), _offsets(times), np.concatenate(states), _offsets(states),
            np.array([c.params for c in cases]), np.concatenate(bridges),
            _offsets(bridges), np.concatenate(probes), _offsets(probes),
            np.concatenate(roads) if roads_joined else tuple(roads),
            _offsets(roads) if roads_joined else None,
            np.concatenate([c.limits for c in cases]),
            np.array([c.unilateral for c in cases]), weighting, fs, weighted,
            np.zeros((len(cases), n_metrics)), np.zeros(len(cases), dtype=np.int64))


def memory_classes(cases) -> list:
    """A class per Case: equal for Cases that hold the same time grid, parameter and bridge
    arrays (the same objects) and output points in the same memory (a configuration's
    realisations, made by Crossing.with_road_seed, share them; each Case's output points
    are its own view), with the same contact law and road table length, start and step.
    Cases of a class are alike for `_static_representatives` and `_lane_groups` with
    nothing to compare (the Cases are alive, so the same object or memory holds the same
    numbers); only the first of each class is compared with the others."""
    def memory(a):
        interface = a.__array_interface__
        return (interface["data"][0], interface["shape"], interface["strides"],
                interface["typestr"])
    return [(id(c.time), id(c.params), id(c.bridge), memory(c.probes), bool(c.unilateral),
             c.road.size, float(c.road[0]), float(c.road[1])) for c in cases]


def _heads(classes, n: int) -> tuple[list[int], np.ndarray]:
    """(the first case of each class, in order; for each case the position of its class's
    first in that list); every case a class of its own when classes is None."""
    if classes is None:
        return list(range(n)), np.arange(n)
    positions, heads, of = {}, [], np.empty(n, dtype=np.int64)
    for i, c in enumerate(classes):
        if c not in positions:
            positions[c] = len(heads)
            heads.append(i)
        of[i] = positions[c]
    return heads, of


def _first_alike(keys, arrays) -> np.ndarray:
    """For each case the first case of the same key (hashable, cheap) whose arrays (a tuple
    per case, compared exactly: the time grid, shapes) are equal to its own."""
    first = np.arange(len(keys))
    buckets = {}
    for i, key in enumerate(keys):
        candidates = buckets.setdefault(key, [])
        for j in candidates:
            if all(np.array_equal(a, b) for a, b in zip(arrays[i], arrays[j], strict=True)):
                first[i] = j
                break
        else:
            candidates.append(i)
    return first


def _slices(arguments):
    """Each case's time grid and bridge array (views into the packed arguments)."""
    times, time_start, _, _, params, bridges, bridge_start = arguments[:7]
    return ([times[time_start[i]:time_start[i + 1]] for i in range(len(params))],
            [bridges[bridge_start[i]:bridge_start[i + 1]] for i in range(len(params))])


def _road(roads, road_start, i: int) -> np.ndarray:
    """Case i's road table of packed arguments, joined or not (`pack`)."""
    return roads[i] if road_start is None else roads[road_start[i]:road_start[i + 1]]


def _grid_key(time) -> tuple:
    return time.size, time[0], time[-1], time[time.size // 2]


def _static_representatives(kernel, arguments, classes=None) -> np.ndarray:
    """For each case of packed arguments the first case of the same time grid, parameters,
    bridge array, output points and contact law: its static deflection peaks are this
    case's (kernel.static_peaks reads nothing else), computed once for all of them (a
    study's road realisations and classes: a fifth of a case's time in the kernel).
    classes: `memory_classes` of the cases, if known (only each class's first compared)."""
    params, probes, probe_start, unilateral = (arguments[4], arguments[7], arguments[8],
                                               arguments[12])
    times, bridges = _slices(arguments)
    heads, of = _heads(classes, len(params))
    keys = [(_grid_key(times[i]), params[i].tobytes(), bridges[i].tobytes(),
             probes[probe_start[i]:probe_start[i + 1]].tobytes(),
             bool(bonded(kernel, unilateral[i]))) for i in heads]
    first = _first_alike(keys, [(times[i],) for i in heads])
    return np.array(heads, dtype=np.int64)[first][of]


def _lane_groups(kernel, arguments, classes=None) -> tuple[list[list[int]], list[int]]:
    """Cases of packed arguments that one call of the kernel's rk4_bonded_cases can take
    together, in groups of 2 to kernel.CASES (in order), and the rest, one by one: bonded
    tyres on the same time grid, SHARED_PARAMETERS (the motion and the contacts' offsets),
    bridge mode shapes (the bridge arrays but for omega^2 and damping), output points,
    sampling rate and state size, and road tables of one length, start and step.
    classes: `memory_classes` of the cases, if known (only each class's first compared)."""
    (_, _, _, state_start, params, _, _, probes, probe_start, roads, road_start, _,
     unilateral, _, fs_hz) = arguments[:15]
    if not hasattr(kernel, "rk4_bonded_cases"):
        return [], list(range(len(params)))
    shared = [kernel.PARAMETER_NAMES.index(p) for p in kernel.SHARED_PARAMETERS]
    times, bridges = _slices(arguments)
    header = kernel.HEADER
    is_bonded = [bool(bonded(kernel, u)) for u in unilateral]
    heads, of = _heads(classes, len(params))
    bonded_heads = [i for i in heads if is_bonded[i]]  # a class shares its contact law
    shapes = [bridges[i][header + 2 * int(bridges[i][1]):] for i in bonded_heads]
    keys = []
    for i in bonded_heads:
        road = _road(roads, road_start, i)
        keys.append((_grid_key(times[i]), params[i, shared].tobytes(),
                     bridges[i][:header].tobytes(), shapes[len(keys)].size,
                     probes[probe_start[i]:probe_start[i + 1]].tobytes(), fs_hz[i],
                     state_start[i + 1] - state_start[i], road.size, road[0], road[1]))
    first = _first_alike(keys, [(times[i], shape) for i, shape in zip(bonded_heads, shapes,
                                                                          strict=True)])
    # a class's first case (its position among the heads) -> the first case alike to it
    group_of = {int(of[i]): bonded_heads[first[position]]
                for position, i in enumerate(bonded_heads)}
    alike = {}
    for i in range(len(params)):
        if is_bonded[i]:
            alike.setdefault(group_of[int(of[i])], []).append(i)
    groups = []
    alone = [i for i in range(len(params)) if not is_bonded[i]]
    for members in alike.values():
        for g in range(0, len(members), kernel.CASES):
            group = members[g:g + kernel.CASES]
            if len(group) > 1:
                groups.append(group)
            else:
                alone.extend(group)
    return groups, sorted(alone)


#: calls of at least this many cases (or a sweep of a study of as many) take CASES cases per
#: call of the lanes kernel where they can; smaller ones go one by one: compiling it (about
#: 17 s, once per machine: numba caches it) is not worth a few cases
TOGETHER_MIN_CASES = 200


def integrate(kernel, arguments, together: bool | None = None, classes=None) -> np.ndarray:
    """The kernel's crossing_metrics for each case of packed arguments (those of its
    rk4_batch, the same numbers; crossing_metrics_bonded for bonded tyres where the model
    has the fused loop; crossing_metrics_bonded_cases for up to CASES bonded cases that
    can share a call, `_lane_groups`, if together; None: for TOGETHER_MIN_CASES cases or
    more), on numba.get_num_threads() threads, one call at a time per thread (the kernels
    run without the GIL); the metrics array, or SimulationError naming the first failed
    case. classes: the cases' `memory_classes`, if known (`run` knows them).
    Threads rather than rk4_batch's prange: the parallel loop's first compilation links
    and re-optimises every kernel it calls (15 to 30 s per model, cold), and this path
    never compiles it; nor the general loop, for bonded tyres."""
    (times, time_start, states0, state_start, params, bridges, bridge_start, probes,
     probe_start, roads, road_start, limits, unilateral, sos, fs_hz, weighted, metrics,
     failed) = arguments

    first = _static_representatives(kernel, arguments, classes)

    def case_of(i):
        n_modes = (state_start[i + 1] - state_start[i]) // 2 - kernel.N_VEHICLE
        rows = (probe_start[i + 1] - probe_start[i]) // max(n_modes, 1)
        return (times[time_start[i]:time_start[i + 1]],
                states0[state_start[i]:state_start[i + 1]], params[i],
                bridges[bridge_start[i]:bridge_start[i + 1]],
                probes[probe_start[i]:probe_start[i + 1]].reshape((rows, n_modes)),
                _road(roads, road_start, i),
                limits[state_start[i]:state_start[i + 1]])

    def one(i):
        with_static = first[i] == i
        case = case_of(i)
        if bonded(kernel, unilateral[i]):  # as vbi.kernels.rk4 decides
            failed[i] = kernel.crossing_metrics_bonded(*case, sos[i], fs_hz[i], weighted,
                                                       with_static, metrics[i])
        else:
            failed[i] = kernel.crossing_metrics(*case, unilateral[i], sos[i], fs_hz[i],
                                                weighted, with_static, metrics[i])

    def in_one_call(members):
        """CASES cases in one call of crossing_metrics_bonded_cases (padded with copies of
        the last; the copies' metrics dropped); one by one if any fails."""
        lanes = list(members) + [members[-1]] * (kernel.CASES - len(members))
        cases = [case_of(i) for i in lanes]
        out = np.zeros((kernel.CASES, metrics.shape[1]))
        with_static = np.array([first[i] == i for i in members]
                               + [False] * (kernel.CASES - len(members)))
        time, _, _, _, shapes, _, _ = cases[0]
        status = kernel.crossing_metrics_bonded_cases(
            time, np.array([c[1] for c in cases]), np.array([c[2] for c in cases]),
            np.array([c[3] for c in cases]), shapes, np.stack([c[5] for c in cases], axis=1),
            np.array([c[6] for c in cases]), sos[members[0]], fs_hz[members[0]], weighted,
            with_static, out)
        if status != -1:
            for i in members:
                one(i)
            return
        metrics[members] = out[:len(members)]
        failed[members] = -1

    if together is None:
        together = len(params) >= TOGETHER_MIN_CASES
    groups, alone = (_lane_groups(kernel, arguments, classes) if together
                     else ([], list(range(len(params)))))
    work = [(in_one_call, g) for g in groups] + [(one, i) for i in alone]
    _map(lambda item: item[0](item[1]), work, min(numba.get_num_threads(), len(work)))
    shared = np.flatnonzero(first != np.arange(len(first)))
    if shared.size:  # the static peaks of their first case of the same configuration
        n_modes = (state_start[1] - state_start[0]) // 2 - kernel.N_VEHICLE
        names = kernel.batch_metric_names(weighted, (probe_start[1] - probe_start[0])
                                          // max(n_modes, 1))
        static = [j for j, name in enumerate(names) if name.endswith("_static_peak")]
        ok = shared[failed[shared] == -1]
        metrics[np.ix_(ok, static)] = metrics[np.ix_(first[ok], static)]
    bad = np.flatnonzero(failed != -1)
    if bad.size:
        i = int(bad[0])
        what = ("its tyres switched too often (chatter)" if failed[i] == -2 else
                f"the state left its physical bounds or became non-finite at step {failed[i]}")
        error = SimulationError(f"case {i} of the chunk: {what}; nothing was written for its "
                                "chunk")
        error.case = i  # its index in the chunk
        raise error
    return metrics


def run(crossings, groups=tuple(METRIC_GROUPS), together: bool | None = None
        ) -> dict[str, np.ndarray]:
    """{column: values} of the metric groups for each crossing (or Case), in order;
    together: as `integrate` (None: for TOGETHER_MIN_CASES crossings or more)."""
    if not crossings:
        return {}
    if not isinstance(crossings[0], Crossing | Case):  # traffic: each case in the traffic kernel
        from .traffic import metrics, stream_metrics

        rows = []
        for i, case in enumerate(crossings):
            try:
                rows.append((stream_metrics if case.stream else metrics)(case, case.run(),
                                                                        groups))
            except SimulationError as e:
                e.case = i
                raise
        return {c: np.array([row[c] for row in rows]) for c in rows[0]}
    cases = cases_of(crossings)
    if together is None:  # the whole call's size decides, not each kernel's share
        together = len(cases) >= TOGETHER_MIN_CASES
    by_kernel = {}
    for i, c in enumerate(cases):
        by_kernel.setdefault(c.kernel, []).append(i)
    kernel = cases[0].module
    probes = n_probes(cases)
    names = kernel.batch_metric_names(_weighted(kernel), probes)
    values = np.empty((len(cases), len(names)))
    for indices in by_kernel.values():
        group = [cases[i] for i in indices]
        try:
            values[indices] = integrate(group[0].module, pack(group, roads_joined=False),
                                        together, memory_classes(group))
        except SimulationError as e:
            e.case = indices[e.case]  # its index among `crossings`
            raise
    weightings, units = _weightings(kernel), _dof_units(kernel)
    table = {_column(n, weightings, units): values[:, j] for j, n in enumerate(names)}
    for o in range(1, probes + 1):
        table[daf_column(o)] = (table[f"deflection_{o}_peak [m]"]
                                / table[f"deflection_{o}_static_peak [m]"])
    forces = [f"{n}_min [N]" for n, tyre in zip(kernel.CONTACT_FORCES, kernel.TYRES,
                                                 strict=True) if tyre]
    table[LIFT_OFF] = np.any([table[c] < 0 for c in forces], axis=0) if forces else \
        np.zeros(len(crossings), bool)
    return {c: table[c] for c in metric_columns(kernel, probes, groups)}
