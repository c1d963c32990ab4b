"""Traffic: several vehicles of any library models on the bridge at once.

Each vehicle i has its own model, parameters and motion u_i(t) = u0_i + v_i t + a_i t^2 / 2
along its own coordinate xi (forward: x = xi; oncoming: x = L - xi, entering at x = L), and
its own road table in that coordinate (the shared profile, read from x = L by an oncoming
vehicle, or its own lane's profile with `road_seed`). The vehicles couple only through the
bridge's modal equations, q_j'' + c_j q_j' + omega_j^2 q_j = sum_i sum_k phi_j(x_ik) P_ik,
which the generated traffic kernel (generated/traffic.py, every model in one RK4) integrates:
the cost per step is linear in the vehicles and in the modes, and any mix runs without
regenerating code.

Entry: vehicle i's front contact reaches the bridge at `arrival` (s), or starts `gap` (m)
behind the rear contact of the vehicle ahead (the previous one listed with the same
direction); the vehicle without either arrives at t = 0. Every vehicle starts off the
bridge, at rest on the road in static equilibrium, and the run ends when every rear contact
is `run.run_out` beyond the bridge. The step grid is aligned to every contact's entry and
exit. Each vehicle is first made ready as a single crossing (vbi.crossing: its fields,
road resolution, memory), then the whole is checked for RK4 stability with every tyre on
the bridge.
"""

from __future__ import annotations

import functools
import math
import re

import numpy as np

from . import budget, motion, stability
from . import road as road_module
from .bridge import from_config as bridge_from_config
from .bridge import output_positions
from .crossing import (
    BYTES_PER_ENTRY,
    ROAD_MARGIN_M,
    Crossing,
    check_steps,
    static_modal,
    static_outputs,
)
from .errors import InputError
from .kernels import call_logged, load, parameter_array, scenario_values
from .params import VEHICLES, Scenario, Section, section_fields
from .result import Result, bridge_columns, bridge_meta, model_meta, scenario_text, vehicle_columns

#: columns of the traffic kernel's layout (generated/traffic.py)
MODULE, DOF, OUTPUT, CONTACT, DIRECTION = range(5)


def single_scenario(scenario: Scenario, index: int, approach: float = 0.0,
                    run_out: float | None = None) -> Scenario:
    """Vehicle `index` (1-based) of a traffic scenario as a one-vehicle scenario: its model,
    parameters and motion in [vehicle], the front contact `approach` (m) before the bridge
    at t = 0, the road of its lane (its road_seed, if given)."""
    vehicle = scenario.vehicles[index - 1]
    single = scenario.replace()
    single.vehicles = []
    single.vehicle = Section("vehicle", {f.name: getattr(vehicle, f.name)
                                         for f in section_fields("vehicle", vehicle.model)})
    single.run.approach = float(approach)
    if run_out is not None:
        single.run.run_out = float(run_out)
    if vehicle.road_seed is not None:
        single.road.seed = vehicle.road_seed
    return single


def _renamed(error: InputError, index: int) -> InputError:
    """A single crossing's error about [vehicle] as one about vehicles.N."""
    text = str(error)
    if text.startswith("vehicle."):
        text = f"{VEHICLES}.{index}." + text[len("vehicle."):]
    elif text.startswith(("run.approach", "run.run_out")):
        text = f"{VEHICLES}.{index}: {text}"
    return InputError(text)


def vehicle_offsets(scenario: Scenario) -> list[float]:
    """Contact offsets from u(t) of a one-vehicle scenario's model, m (front first)."""
    kernel = load(scenario.model, scenario.run.surface_velocity)
    params = parameter_array(kernel, scenario_values(scenario, 0.0))
    return [kernel.contact_position(0.0, params, k) for k in range(kernel.N_CONTACTS)]


def reversed_table(table: np.ndarray, length: float) -> np.ndarray:
    """The road table of a profile read from x = L backwards: xi = L - x, r(xi) = r(L - x),
    dr/dxi = -r'(x)."""
    x0, h = table[0], table[1]
    heights, slopes = table[2::2], table[3::2]
    out = np.empty_like(table)
    out[0], out[1] = length - (x0 + h * (heights.size - 1)), h
    out[2::2], out[3::2] = heights[::-1], -slopes[::-1]
    return out


#: the most vehicles a Poisson stream may bring (each is a vehicle of the kernel's loop)
MAX_STREAM_VEHICLES = 200


def stream_vehicles(scenario: Scenario) -> Scenario:
    """The scenario with [[vehicles]] drawn from its [traffic] Poisson stream: arrivals with
    headways min_headway + Exp(3600 / flow - min_headway) s over [0, duration), the first
    at t = 0 (the stream seen from an arrival: every case has a vehicle), each
    vehicle's model from `mix`, speed normal (mean speed_kmh, sd speed_sd_kmh, cut at +-2
    sd, to 0.1 km/h), oncoming with probability `oncoming`; every model at its defaults. One
    seeded generator (numpy PCG64) draws them in that order, so a seed gives one stream."""
    from .kernels import available_models
    from .params import DEFAULT_MODEL, set_field

    t = scenario.traffic
    mix = t.mix
    models = available_models()
    if not isinstance(mix, dict) or not mix:
        raise InputError(f"traffic.mix: {mix!r} is not allowed; it must be a table of "
                         f"model = share, e.g. {{{DEFAULT_MODEL} = 1.0}}; models: "
                         f"{', '.join(models)}")
    for model, share in mix.items():
        if model not in models:
            raise InputError(f"traffic.mix: {model!r} is not a model of the library; allowed: "
                             f"{', '.join(models)}")
        if isinstance(share, bool) or not isinstance(share, int | float) or \
                not (math.isfinite(share) and share >= 0):
            raise InputError(f"traffic.mix.{model}: {share!r} is not allowed; it must be a "
                             "share >= 0")
    total = sum(mix.values())
    if total <= 0:
        raise InputError("traffic.mix: every share is 0; at least one must be > 0")
    mean_headway = 3600.0 / t.flow
    if mean_headway <= t.min_headway:
        raise InputError(f"traffic.flow: {t.flow:g} veh/h is one vehicle every "
                         f"{mean_headway:.4g} s, no more than traffic.min_headway = "
                         f"{t.min_headway:g} s allows; allowed: traffic.flow < "
                         f"{3600.0 / t.min_headway:g} veh/h")
    # vehicles of a lane at the least headway must not stand on each other
    slowest = max(t.speed_kmh - 2 * t.speed_sd_kmh, 1.0) / 3.6
    lengths = {m: (lambda o: max(o) - min(o))(vehicle_offsets(Scenario(m))) for m in mix
               if mix[m] > 0}
    longest = max(lengths, key=lengths.get)
    if slowest * t.min_headway <= lengths[longest]:
        raise InputError(f"traffic.min_headway: {t.min_headway:g} s at {slowest * 3.6:.4g} km/h "
                         f"(the slowest speed drawn) is {slowest * t.min_headway:.3g} m, less "
                         f"than a {longest} ({lengths[longest]:.3g} m between its first and "
                         "last axle): the vehicles would stand on each other; allowed: "
                         f"traffic.min_headway > {lengths[longest] / slowest:.3g} s")
    expected = t.duration / mean_headway
    if expected > MAX_STREAM_VEHICLES:
        raise InputError(f"traffic.duration: {t.duration:g} s at {t.flow:g} veh/h brings about "
                         f"{expected:.0f} vehicles; allowed: at most {MAX_STREAM_VEHICLES} "
                         f"(traffic.duration <= {MAX_STREAM_VEHICLES * mean_headway:.4g} s)")
    rng = np.random.default_rng(t.seed)
    arrivals = [0.0]  # the stream seen from an arrival: the first vehicle at t = 0
    while True:
        now = arrivals[-1] + t.min_headway + rng.exponential(mean_headway - t.min_headway)
        if now >= t.duration:
            break
        arrivals.append(now)
    names = sorted(mix)
    shares = np.array([mix[m] for m in names], float) / total
    out = scenario.replace()
    out.vehicles = []
    for i, arrival in enumerate(arrivals, start=1):
        model = names[int(rng.choice(len(names), p=shares))]
        speed = t.speed_kmh + t.speed_sd_kmh * float(np.clip(rng.standard_normal(), -2, 2))
        oncoming = bool(rng.random() < t.oncoming)
        set_field(out, f"{VEHICLES}.{i}.model", model)
        set_field(out, f"{VEHICLES}.{i}.speed_kmh", max(round(speed, 1), 1.0))  # 0.1 km/h
        set_field(out, f"{VEHICLES}.{i}.arrival", float(arrival))
        set_field(out, f"{VEHICLES}.{i}.direction", "oncoming" if oncoming else "forward")
    out.traffic = Section("traffic", dict(scenario.traffic._values, flow=0.0))
    return out.validate()


class Traffic:
    """A traffic scenario made ready for the traffic kernel ([[vehicles]], or vehicles
    drawn from the [traffic] stream)."""

    def __init__(self, scenario: Scenario):
        scenario.validate()
        self.stream = bool(scenario.traffic.flow)
        if self.stream:  # the vehicles of one direction may overtake (lanes of their own)
            scenario = stream_vehicles(scenario)
        if not scenario.vehicles:
            raise InputError(f"[[{VEHICLES}]]: the scenario has no traffic (one [vehicle]: "
                             "use vbi.crossing.Crossing)")
        if scenario.run.contact != "bonded":
            raise InputError(f"run.contact: {scenario.run.contact!r} is not available with "
                             f"[[{VEHICLES}]] (traffic runs bonded tyres, reporting lift-off); "
                             "allowed: bonded")
        self.scenario = scenario
        self.bridge = bridge_from_config(scenario.bridge)
        self.bridge_array = self.bridge.kernel_array()
        self.n_modes = self.bridge.n_modes
        self.output_x = output_positions(scenario.bridge, self.bridge)
        self.probes = np.ascontiguousarray(self.bridge.shape(self.output_x))
        L = self.bridge.length
        count = len(scenario.vehicles)
        singles = [single_scenario(scenario, i) for i in range(1, count + 1)]
        offsets = [vehicle_offsets(s) for s in singles]
        self.directions = [1 if v.direction == "forward" else -1 for v in scenario.vehicles]
        approach = self._approaches(singles, offsets)
        # the end: every rear contact run_out beyond the bridge
        run_out = scenario.run.run_out
        ends = []
        for i, s in enumerate(singles, start=1):
            v, a = s.vehicle.speed_kmh / 3.6, s.vehicle.acceleration
            length = max(offsets[i - 1]) - min(offsets[i - 1])
            ends.append(motion.time_to_travel(approach[i - 1] + length + L + run_out, v, a))
            if not math.isfinite(ends[-1]):
                raise InputError(
                    f"{VEHICLES}.{i}.acceleration: {a} m/s^2 stops the vehicle before its "
                    f"rear contact is run.run_out = {run_out:g} m beyond the bridge; allowed: "
                    "a smaller deceleration or a shorter run.run_out")
        self.t_end = max(ends)
        self.crossings = []
        for i, s in enumerate(singles, start=1):
            v, a = s.vehicle.speed_kmh / 3.6, s.vehicle.acceleration
            if a < 0 and v + a * self.t_end <= 0:
                raise InputError(
                    f"{VEHICLES}.{i}.acceleration: {a} m/s^2 stops the vehicle at t = "
                    f"{-v / a:.4g} s, before the run ends at t = {self.t_end:.4g} s (when "
                    "the last vehicle has left the bridge); allowed: a smaller deceleration")
            length = max(offsets[i - 1]) - min(offsets[i - 1])
            travelled = v * self.t_end + 0.5 * a * self.t_end**2
            own_run_out = max(run_out, travelled - approach[i - 1] - length - L)
            single = single_scenario(scenario, i, approach[i - 1], own_run_out)
            try:
                crossing = Crossing(single)
            except InputError as e:
                raise _renamed(e, i) from None
            crossing.derivative_from = "rhs"  # its own rk4 never runs: not compiled
            self.crossings.append(crossing)
        self._check_size()
        nodes = {0.0, self.t_end}
        for c in self.crossings:
            nodes.update(motion.crossing_events(c.u0, c.speed, c.accel, c.offsets, L,
                                                self.t_end))
        self.nodes = sorted(t for t in nodes if 0.0 <= t <= self.t_end)
        self.time = motion.step_grid(self.nodes, scenario.run.dt)
        self.roads = [self._road(i, c) for i, c in enumerate(self.crossings)]
        self._check_stability()

    @property
    def module(self):
        """The generated traffic kernel (every model in one)."""
        from .generated import traffic

        return traffic

    @property
    def kernel(self) -> str:
        """The traffic kernel's module name (as batch.Case.kernel)."""
        return self.module.__name__

    # --- entry of each vehicle ----------------------------------------------------------
    def _approaches(self, singles, offsets) -> list[float]:
        """Distance (m) of each front contact before its bridge end at t = 0, from its arrival
        or its gap; vehicles of one direction may not overlap at t = 0."""
        out = []
        ahead = {}  # direction -> index of the last vehicle listed with it
        for i, s in enumerate(singles):
            vehicle = self.scenario.vehicles[i]
            name = f"{VEHICLES}.{i + 1}"
            direction = self.directions[i]
            v, a = s.vehicle.speed_kmh / 3.6, s.vehicle.acceleration
            if vehicle.gap is not None:
                if direction not in ahead:
                    raise InputError(f"{name}.gap: {vehicle.gap} m, but no vehicle is ahead of "
                                     f"{name} ({vehicle.direction}: it is the first listed "
                                     "in its direction); give its arrival instead")
                j = ahead[direction]
                length = max(offsets[j]) - min(offsets[j])
                out.append(out[j] + length + vehicle.gap)
            else:
                arrival = vehicle.arrival or 0.0
                if a < 0 and v + a * arrival <= 0:
                    raise InputError(f"{name}.arrival: {arrival} s, but the vehicle stops at t "
                                     f"= {-v / a:.4g} s before reaching the bridge; allowed: "
                                     f"arrival < {-v / a:.4g} s")
                out.append(v * arrival + 0.5 * a * arrival**2)
            if out[-1] > 1e5:
                raise InputError(f"{name}: its front starts {out[-1]:.4g} m before the bridge "
                                 "(from its arrival or gap); allowed: at most 1e+05 m")
            for j in range(i):  # same direction: [rear, front] at t = 0 must not overlap
                if self.directions[j] != direction or self.stream:
                    continue
                front_i, rear_i = -out[i], -out[i] - (max(offsets[i]) - min(offsets[i]))
                front_j, rear_j = -out[j], -out[j] - (max(offsets[j]) - min(offsets[j]))
                if rear_i <= front_j and rear_j <= front_i:
                    raise InputError(
                        f"{name}: overlaps {VEHICLES}.{j + 1} at t = 0 (its contacts over "
                        f"[{rear_i:.4g}, {front_i:.4g}] m, the other's over [{rear_j:.4g}, "
                        f"{front_j:.4g}] m before the bridge); give {name}.gap > 0 or a "
                        f"{name}.arrival that differs")
            ahead[direction] = i
        return out

    # --- the road of each vehicle -------------------------------------------------------
    def _road(self, i: int, crossing: Crossing) -> np.ndarray:
        """Vehicle i's road table in its own coordinate: its crossing's for a forward vehicle
        or a lane of its own; the shared profile read from x = L for an oncoming one."""
        vehicle = self.scenario.vehicles[i]
        if self.directions[i] == 1 or vehicle.road_seed is not None:
            return crossing.road
        L = self.bridge.length
        x_lo = crossing.u0 + min(crossing.offsets)
        x_hi = crossing.u0 + crossing.speed * self.t_end + 0.5 * crossing.accel * self.t_end**2 \
            + max(crossing.offsets)
        table = road_module.road_table(crossing.harmonics, L - x_hi, L - x_lo,
                                       self.scenario.road.contact_length, margin=ROAD_MARGIN_M)
        return reversed_table(table, L)

    # --- checks -------------------------------------------------------------------------
    def _check_size(self) -> None:
        s = self.scenario
        steps = self.t_end / s.run.dt + 2 * sum(c.kernel.N_CONTACTS + 1 for c in self.crossings)
        entries = sum(3 * c.kernel.N_VEHICLE + len(c.kernel.OUTPUT_NAMES)
                      + 2 * c.kernel.N_CONTACTS + 2 for c in self.crossings) \
            + 3 * self.n_modes + 7 * len(self.output_x) + 1
        budget.check_memory("run.dt", steps * entries * BYTES_PER_ENTRY,
                            f"{steps:.3g} steps of {entries} columns ({self.t_end:.4g} s for "
                            f"{len(self.crossings)} vehicles, run.dt = {s.run.dt:g} s)")

    def stability_bounds(self) -> tuple[float, float]:
        """(r, c) of vbi.stability with every vehicle's tyres on the bridge at once: the
        vehicles' own norms are those of a block-diagonal matrix (the largest), the tyres'
        couplings add up."""
        vehicle_k = vehicle_c = 0.0
        tyres = []
        for c in self.crossings:
            k, damping, own = c.vehicle_bounds()
            vehicle_k, vehicle_c = max(vehicle_k, k), max(vehicle_c, damping)
            tyres += own
        S, S_slope = self.bridge.max_shape_square()
        v_max = max(c.v_max for c in self.crossings)
        k, c = stability.coupled_bounds(vehicle_k, vehicle_c, float(self.bridge.omega.max()),
                                        float(self.bridge.damping.max()), tyres, S, S_slope,
                                        v_max)
        return stability.eigenvalue_bound(k, c), c

    def _check_stability(self):
        dt = self.scenario.run.dt
        r, c = self.stability_bounds()
        if not stability.stable(dt, r, c):
            raise InputError(
                f"run.dt: {dt:g} s is too large for RK4's stability with every vehicle on "
                f"the bridge (eigenvalues up to {r / (2 * np.pi):.4g} Hz); allowed: run.dt <= "
                f"{stability.format_step(stability.step_limit(r, c))} s")

    # --- the kernel ---------------------------------------------------------------------
    def kernel_arguments(self) -> dict:
        """The traffic kernel's inputs: layout, params, const (their terms), roads,
        road_start, offsets, limits, and the initial state (every vehicle at rest on its
        road, the bridge at rest)."""
        from .generated import traffic

        rows, params, offsets, dofs = [], [], [], [0, 0, 0]
        for c, direction in zip(self.crossings, self.directions, strict=True):
            module = traffic.MODULES.index(c.kernel.__name__.rsplit(".", 1)[1])
            rows.append([module, dofs[0], dofs[1], dofs[2], direction])
            dofs = [dofs[0] + c.kernel.N_VEHICLE, dofs[1] + len(c.kernel.OUTPUT_NAMES),
                    dofs[2] + c.kernel.N_CONTACTS]
            params.append(c.params)
            offsets += c.offsets
        width = max(p.size for p in params)
        padded = np.zeros((len(params), width))
        for i, p in enumerate(params):
            padded[i, :p.size] = p
        road_start = np.cumsum([0] + [r.size for r in self.roads])
        nv, n = dofs[0], self.n_modes
        state0 = np.zeros(2 * (nv + n))
        limits = np.zeros(2 * (nv + n))
        modal = self.crossings[0].state_limits()
        nv0 = self.crossings[0].kernel.N_VEHICLE
        limits[nv:nv + n], limits[2 * nv + n:] = modal[nv0:nv0 + n], modal[2 * nv0 + n:]
        for c, row in zip(self.crossings, rows, strict=True):
            start, size = row[DOF], c.kernel.N_VEHICLE
            own = c.state_limits()
            state0[start:start + size] = c.initial_state()[:size]
            limits[start:start + size] = own[:size]
            limits[nv + n + start:nv + n + start + size] = own[size + n:2 * size + n]
        layout = np.array(rows, dtype=np.int64)
        return dict(layout=layout, params=padded,
                    const=traffic.vehicle_constants(layout, padded),
                    roads=np.concatenate(self.roads), road_start=road_start.astype(np.int64),
                    offsets=np.array(offsets), limits=limits, state0=state0,
                    n_outputs=dofs[1])

    def positions(self, i: int, time=None) -> np.ndarray:
        """Where vehicle i's contacts are on the bridge axis x, m, (len(time), contacts)."""
        c = self.crossings[i]
        xi = c.contact_positions(self.time if time is None else time)
        return xi if self.directions[i] == 1 else self.bridge.length - xi

    def run(self) -> Result:
        from .generated import traffic

        args = self.kernel_arguments()
        time = self.time
        n = args["state0"].size
        states = np.zeros((time.size, n))
        accelerations = np.zeros((time.size, n // 2))
        outputs = np.zeros((time.size, args["n_outputs"]))
        failed = call_logged(traffic, "rk4", time, args["state0"], args["layout"],
                             args["params"], args["const"], args["roads"],
                             args["road_start"], args["offsets"], self.bridge_array,
                             args["limits"], states, accelerations, outputs)
        check_steps(failed, time)
        return self._result(args, states, accelerations, outputs)

    def _result(self, args, states, accelerations, outputs) -> Result:
        time, n = self.time, self.n_modes
        nv = int(sum(c.kernel.N_VEHICLE for c in self.crossings))
        nq = nv + n
        columns = {"time": time}
        modal = np.zeros((time.size, n))
        vehicles = []
        for i, (c, row) in enumerate(zip(self.crossings, args["layout"], strict=True)):
            kernel, size = c.kernel, c.kernel.N_VEHICLE
            start, out = int(row[DOF]), int(row[OUTPUT])
            prefix = f"v{i + 1}."
            x = self.positions(i)
            columns[f"{prefix}x_front"] = x[:, 0]
            own = vehicle_columns(kernel, states[:, start:start + size],
                                  states[:, nq + start:nq + start + size],
                                  accelerations[:, start:start + size],
                                  outputs[:, out:out + len(kernel.OUTPUT_NAMES)],
                                  functools.partial(road_module.hermite, self.roads[i],
                                                    c.contact_positions(time), slope=False))
            columns.update({prefix + name: v for name, v in own.items()})
            modal += static_modal(self.bridge, x, c.static_contact_forces())
            v = self.scenario.vehicles[i]
            vehicles.append(dict(model_meta(kernel), speed_kmh=float(v.speed_kmh),
                                 acceleration=float(v.acceleration), direction=v.direction,
                                 arrival_s=motion.time_to_travel(-c.u0 - max(c.offsets),
                                                                 c.speed, c.accel),
                                 contact=self.scenario.run.contact))
        columns.update(bridge_columns(self.bridge, self.output_x, states[:, nv:nq],
                                      states[:, nq + nv:], accelerations[:, nv:],
                                      functools.partial(static_outputs, self.bridge,
                                                        self.output_x, modal, 0, self.probes),
                                      functools.partial(static_outputs, self.bridge,
                                                        self.output_x, modal, 2)))
        meta = dict(model="traffic", title=f"{len(vehicles)} vehicles",
                    **bridge_meta(self.bridge, self.output_x, self.scenario.run.dt),
                    vehicles=vehicles, contact=self.scenario.run.contact,
                    scenario_toml=scenario_text(self.scenario))
        return Result(columns, meta)


def simulate(scenario: Scenario) -> Result:
    """Run a traffic scenario (its [[vehicles]])."""
    return Traffic(scenario).run()


def metrics(traffic: Traffic, result: Result, groups) -> dict[str, float]:
    """A traffic run's study metrics (vbi.batch's, per vehicle as `v<i>.<metric>`): each
    vehicle's peak and RMS DOF accelerations, ISO 2631-1 a_w and VDV at its comfort points,
    minimum tyre forces and lift-off; the bridge's peak deflection with every vehicle on
    it, the peak static deflection under all their static loads, and DAF, per output point."""
    from . import batch, comfort
    from .summary import sampling_rate

    fs = sampling_rate(result.time, traffic.scenario.run.dt)
    keep = [batch.METRIC_GROUPS[g] for g in groups]
    out = {}
    for i, crossing in enumerate(traffic.crossings, start=1):
        kernel, prefix = crossing.kernel, f"v{i}."
        weightings, units = batch._weightings(kernel), batch._dof_units(kernel)
        values = {}
        for dof in kernel.VEHICLE_DOFS:
            a = result[f"{prefix}{dof}_ddot"]
            values[f"{dof}_ddot_peak"] = float(np.abs(a).max())
            values[f"{dof}_ddot_rms"] = float(np.sqrt(np.mean(a * a)))
        for j, weighting in batch.comfort_channels(kernel):
            dof = kernel.VEHICLE_DOFS[j]
            m = comfort.comfort_metrics(result[f"{prefix}{dof}_ddot"], fs, weighting)
            values[f"{dof}_ddot_a_w"], values[f"{dof}_ddot_vdv"] = m.a_w, m.vdv
        forces = [n for n, tyre in zip(kernel.CONTACT_FORCES, kernel.TYRES, strict=True) if tyre]
        for name in forces:
            values[f"{name}_min"] = float(result[f"{prefix}{name}"].min())
        for name, value in values.items():
            if any(k(name) for k in keep):
                out[prefix + batch._column(name, weightings, units)] = value
        if forces and any(k(batch.LIFT_OFF) for k in keep):
            out[f"{prefix}{batch.LIFT_OFF}"] = bool(any(values[f"{n}_min"] < 0 for n in forces))
    from .result import output_names

    for o, name in enumerate(output_names(traffic.output_x), start=1):
        peak = float(np.abs(result[f"deflection_{name}"]).max())
        static = float(np.abs(result[f"static_deflection_{name}"]).max())
        values = {f"deflection_{o}_peak [m]": peak, f"deflection_{o}_static_peak [m]": static,
                  batch.daf_column(o): peak / static if static else math.nan}
        out.update({k: v for k, v in values.items() if any(g(k.split(" [")[0]) for g in keep)})
    return out


def stream_metrics(traffic: Traffic, result: Result, groups) -> dict[str, float]:
    """A [traffic] stream's study metrics (its cases have different vehicles, so fixed
    columns): the number of vehicles, the largest and mean ISO 2631-1 a_w over every
    vehicle's Wk (translational) comfort points, the lowest tyre force and the number of
    vehicles with a tyre that would pull; the bridge's as in `metrics`."""
    every = metrics(traffic, result, groups)
    out = {"vehicles [-]": float(len(traffic.crossings))}
    a_w = [v for k, v in every.items() if VEHICLE_METRIC.match(k) and "_a_w_Wk " in k]
    if a_w:
        out["a_w_Wk_max [m/s^2]"] = max(a_w)
        out["a_w_Wk_mean [m/s^2]"] = float(np.mean(a_w))
    tyres = [v for k, v in every.items() if VEHICLE_METRIC.match(k) and k.endswith("_min [N]")]
    if tyres:
        out["tyre_force_min [N]"] = min(tyres)
        out["lift_off_vehicles [-]"] = float(sum(v for k, v in every.items()
                                                 if k.endswith(".lift_off [-]")))
    out.update({k: v for k, v in every.items() if not VEHICLE_METRIC.match(k)})
    return out


#: a per-vehicle metric column: v1.y_s1_ddot_a_w_Wk [m/s^2], ...
VEHICLE_METRIC = re.compile(r"v\d+\.")
