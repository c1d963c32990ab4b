"""One crossing: the scenario -> the bridge's modal data, the vehicle's parameters, the road
table and the time grid -> the generated kernel's RK4 loop -> a Result.

The vehicle starts with its front contact at x = -approach (t = 0), in static
equilibrium on the road profile under its contacts (bridge at rest), and the run ends
when the rear contact is `run_out` beyond the bridge. The step grid is aligned to the
instants where a contact enters or leaves the bridge. Before anything is allocated, the
run's size is checked against the memory budget (vbi.budget) and RK4's step against a
stability bound that holds for every contact position (vbi.stability).
"""

from __future__ import annotations

import copy
import math
import threading

import numpy as np

from . import budget, motion, stability
from . import road as road_module
from .bridge import from_config as bridge_from_config
from .bridge import output_positions
from .errors import InputError, SimulationError
from .kernels import load, parameter_array, rk4, scenario_values
from .params import Scenario
from .recent import keep, recall
from .result import Result

#: largest |vehicle displacement| (m), |rotation| (rad) and rates (per s) a run may reach;
#: past them (or past a bridge deflection of its own length) the state is not physical
VEHICLE_DISPLACEMENT_LIMIT = 100.0
RATE_LIMIT = 1e4
#: m of road table beyond the contacts' reach at each end (`Crossing.road_span`)
ROAD_MARGIN_M = 1.0
#: tyre switches recorded per crossing (unilateral contact)
MAX_EVENTS = 100_000
#: bytes per stored sample and state entry (states, accelerations, Result columns, copies)
BYTES_PER_ENTRY = 8 * 6


#: stability verdicts kept per process, (kernel, parameters, bridge array, v_max, dt) ->
#: (r, c, stable); cleared when full
STABILITY_CACHE = 1024
_STABILITY: dict = {}

#: initial states kept per process (the most recently used): the vehicle's equilibrium on
#: a road table at t = 0, shared by the crossings of equal vehicle parameters and equal
#: tables (a study's bridge axes on common roads)
INITIAL_STATES_KEPT = 64
_INITIAL_STATES: dict = {}
_INITIAL_STATES_LOCK = threading.Lock()


def _vehicle_alone_bridge(length: float) -> np.ndarray:
    """A bridge array with no modes: the vehicle on a rigid road."""
    return np.array([length, 0.0, 0.0, 0.0])


def _smooth_road() -> np.ndarray:
    """The road table of a smooth road (zero height and slope everywhere)."""
    return road_module.road_table(road_module.smooth(), 0.0, 1.0)


def check_steps(failed: int, time) -> None:
    """SimulationError when a kernel's rk4 returned the index of a step whose state left
    its limits or became non-finite (failed >= 0)."""
    if failed >= 0:
        raise SimulationError(
            f"the state left its physical bounds or became non-finite at step {failed} "
            f"(t = {time[failed]:.6g} s): the run is unstable or the input unphysical; "
            "nothing was written")


def static_modal(bridge, positions, forces) -> np.ndarray:
    """q_j of the static response, (len(positions), n): -sum_k F_k Lambda_k phi_j(x_k) /
    omega_j^2 for the static contact forces F_k (N) at positions x_k (m, columns of
    `positions`; Lambda_k = 1 on the bridge, 0 < x_k < L)."""
    L = bridge.length
    modal = np.zeros((positions.shape[0], bridge.n_modes))
    for k, force in enumerate(forces):
        on = np.flatnonzero((positions[:, k] > 0) & (positions[:, k] < L))
        if on.size and on[-1] - on[0] + 1 == on.size:  # one stretch of the grid
            on = slice(on[0], on[-1] + 1)
        modal[on] -= force * shapes_on(bridge, positions[on, k])
    return modal / bridge.omega**2


def shapes_on(bridge, x) -> np.ndarray:
    """phi_j(x), (len(x), n), for 0 < x < L; on the sine bridge by the recurrence
    sin((j + 1) a) = 2 cos(a) sin(j a) - sin((j - 1) a), a = pi x / L (two
    transcendentals a point instead of n; within 3e-15 of numpy's sines, relative to
    the amplitude, at n = 4 and 1.3e-13 at n = 64), else `bridge.shape`."""
    if bridge.kind != "sine":
        return bridge.shape(x)
    n = bridge.n_modes
    angle = np.pi / bridge.length * x
    out = np.empty((x.size, n))
    out[:, 0] = np.sin(angle)
    if n > 1:
        twice_cos = 2.0 * np.cos(angle)
        out[:, 1] = twice_cos * out[:, 0]
        for j in range(2, n):
            out[:, j] = twice_cos * out[:, j - 1] - out[:, j - 2]
    out *= bridge.amplitude
    return out


def static_outputs(bridge, output_x, modal, derivative: int = 0, probes=None) -> np.ndarray:
    """Deflection (m, derivative 0) or bending moment (N m, derivative 2) at the output
    points of the modal static response `modal` (static_modal); probes: phi_j(x_o)."""
    if derivative == 0:
        probes = bridge.shape(output_x) if probes is None else probes
        return modal @ probes.T
    return bridge.moment(output_x, modal)


class Crossing:
    """A scenario made ready for its kernel: bridge, parameters, road table, time grid."""

    #: the kernel function system_matrix reads dX/dt from: "rk4" (a zero-length step: the
    #: function run compiles anyway) or "rhs" (compiles in a tenth of the time: for a
    #: Crossing that is never run itself, as each vehicle of a Traffic)
    derivative_from = "rk4"

    def __init__(self, scenario: Scenario, model: str | None = None):
        if model is not None and model != scenario.model:
            scenario = scenario.replace(**{"vehicle.model": model})
        scenario.validate()
        self.scenario = scenario
        self._rest_stiffness = self._state_limits = None
        self.kernel = load(scenario.model, scenario.run.surface_velocity)
        if scenario.run.contact == "unilateral" and all(
                i < 0 for i, _, _ in self.kernel.TYRE_PARAMETERS):
            raise InputError(f"run.contact: 'unilateral' lets tyres leave the road, and "
                             f"{scenario.model} has none (its contacts are a force or a mass "
                             "on the surface); allowed: 'bonded'")
        self.bridge = bridge_from_config(scenario.bridge)
        self.bridge_array = self.bridge.kernel_array()
        self.n_modes = self.bridge.n_modes
        self.output_x = output_positions(scenario.bridge, self.bridge)
        self.probes = np.ascontiguousarray(self.bridge.shape(self.output_x))
        L = self.bridge.length
        v = scenario.vehicle
        values = scenario_values(scenario, 0.0)
        at_zero = parameter_array(self.kernel, values)  # u0 = 0: the contacts' offsets
        offsets = [self.kernel.contact_position(0.0, at_zero, k)
                   for k in range(self.kernel.N_CONTACTS)]
        values["u0"] = -scenario.run.approach - max(offsets)  # front contact at -approach
        self.params = parameter_array(self.kernel, values)
        self.offsets = offsets
        speed, accel = v.speed_kmh / 3.6, v.acceleration
        distance = L + scenario.run.run_out - (values["u0"] + min(offsets))
        self.t_end = motion.time_to_travel(distance, speed, accel)
        if not math.isfinite(self.t_end):
            stop = -speed**2 / (2 * accel)
            # the smallest deceleration that still gets there, rounded toward the allowed side
            least = -math.floor(speed**2 / (2 * distance) * 1e4) / 1e4
            raise InputError(
                f"vehicle.acceleration: {accel} m/s^2 stops the vehicle after {stop:.4g} m, "
                f"but its rear contact must travel {distance:.4g} m, to the end of the run "
                f"(x = L + run.run_out = {L + scenario.run.run_out:g} m); allowed: "
                f"vehicle.acceleration >= {least:g} m/s^2, or a shorter run.run_out")
        self.u0, self.speed, self.accel = values["u0"], speed, accel
        self.v_max = max(speed, speed + accel * self.t_end)
        self._check_size(histories=False)
        nodes = [0.0] + motion.crossing_events(values["u0"], speed, accel, offsets, L,
                                               self.t_end) + [self.t_end]
        self.nodes = nodes
        self.harmonics = road_module.from_config(scenario.road)
        self._check_road_resolution()
        x_lo = values["u0"] + min(offsets)  # rear contact at t = 0
        x_hi = L + scenario.run.run_out + max(offsets) - min(offsets)  # front at t_end
        self.road_span = (x_lo, x_hi)  # m: the contacts' reach, the table's less its margin
        self.road, self.road_key = self.road_for(scenario.road, self.harmonics)
        self.time = motion.step_grid(nodes, scenario.run.dt)
        self.unilateral = scenario.run.contact == "unilateral"
        self._check_stability()

    def with_road_seed(self, scenario: Scenario) -> Crossing:
        """This crossing for `scenario`, which differs from this one's scenario in road.seed
        alone (a study's realisations of one configuration): the same bridge, parameters,
        grid and checks (none of them reads the road's phases), the scenario's own road
        (its fields checked as by `Scenario.validate`)."""
        if self.kernel.N_VEHICLE:
            self.rest_stiffness()  # computed once, for every realisation
        self.state_limits()  # and these
        crossing = copy.copy(self)
        crossing.scenario = scenario
        crossing.harmonics = road_module.realisation(self.harmonics, scenario.road)
        crossing.road, crossing.road_key = self.road_for(scenario.road, crossing.harmonics)
        return crossing

    def road_for(self, road, harmonics) -> tuple:
        """(the kernel's road table of `harmonics` over road_span and ROAD_MARGIN_M beyond
        each end, its key): road.shared_table, which keeps the tables of common roads."""
        return (road_module.shared_table(road, harmonics, *self.road_span, margin=ROAD_MARGIN_M),
                road_module.table_key(road, *self.road_span, margin=ROAD_MARGIN_M))

    # --- checks before the run ----------------------------------------------------------
    def _check_size(self, histories: bool = True) -> None:
        """Refuse, before allocating, a time grid (histories=False: what every crossing
        keeps) or a run's histories (the columns of its Result) beyond the memory budget."""
        s = self.scenario
        steps = self.t_end / s.run.dt + 2 * (self.kernel.N_CONTACTS + 1)
        entries = 3 * (self.kernel.N_VEHICLE + self.n_modes) + len(self.kernel.OUTPUT_NAMES) \
            + 7 * len(self.output_x) + self.kernel.N_CONTACTS + 3 if histories else 1

        def what():
            kept = f"steps of {entries} columns" if histories else "steps of the time grid"
            return (f"{steps:.3g} {kept} ({self.t_end:.4g} s of "
                    f"{self.bridge.length + s.run.approach + s.run.run_out:.4g} m at "
                    f"{s.vehicle.speed_kmh:g} km/h, run.dt = {s.run.dt:g} s)")

        def field():  # the field that makes the run long: the one furthest from the paper's
            factors = {"run.dt": 1e-3 / s.run.dt,
                       "vehicle.speed_kmh": 72.0 / s.vehicle.speed_kmh,
                       "run.approach": s.run.approach / 100.0,
                       "run.run_out": s.run.run_out / 100.0,
                       "bridge.L": self.bridge.length / 100.0}
            return max(factors, key=factors.get)

        budget.check_memory(field, steps * entries * BYTES_PER_ENTRY, what)

    def _check_road_resolution(self):
        road_module.check_road_step(self.scenario.run.dt, self.harmonics.shortest_wavelength,
                                    self.v_max)

    def vehicle_matrix(self) -> np.ndarray:
        """A = [[0, I], [-M^-1 K, -M^-1 C]] of the vehicle alone on a rigid road (1/s)."""
        nv = self.kernel.N_VEHICLE
        return self._matrix_at_rest()[:2 * nv, :2 * nv]

    def _matrix_at_rest(self, columns: int | None = None) -> np.ndarray:
        """A of the vehicle alone (no modes) on a smooth road at t = 0, its first `columns`
        columns (all if None)."""
        A, _ = self.system_matrix(0.0, columns=columns, road=_smooth_road(), n_modes=0,
                                  bridge=_vehicle_alone_bridge(self.bridge.length))
        return A

    def vehicle_bounds(self) -> tuple[float, float, list]:
        """(lambda_max(M^-1 K_v), lambda_max(M^-1 C_v), tyres) of the vehicle for
        vbi.stability: tyres as (k_t, c_t, 1/m of the DOF the tyre holds) per tyre contact."""
        kernel = self.kernel
        M, C, K = kernel.surface_matrices(self.params)[:3]  # the kernel's own: tests/test_library
        vehicle_k, vehicle_c = stability.vehicle_norms(M, C, K)
        inverse_mass = np.linalg.inv(M) if kernel.N_VEHICLE else np.zeros((0, 0))
        names = list(kernel.PARAMETER_NAMES)
        tyres = [(self.params[names.index(k)], self.params[names.index(c)] if c else 0.0,
                  inverse_mass[i, i])
                 for i, k, c in kernel.TYRE_PARAMETERS if i >= 0]
        return vehicle_k, vehicle_c, tyres

    def stability_bounds(self) -> tuple[float, float]:
        """(r, c) of vbi.stability for this crossing: |lambda| <= r, Re lambda >= -c (1/s),
        for every contact position."""
        vehicle_k, vehicle_c, tyres = self.vehicle_bounds()
        S, S_slope = self.bridge.max_shape_square()
        k, c = stability.coupled_bounds(vehicle_k, vehicle_c, float(self.bridge.omega.max()),
                                        float(self.bridge.damping.max()), tyres, S, S_slope,
                                        self.v_max)
        return stability.eigenvalue_bound(k, c), c

    def _check_stability(self):
        dt = self.scenario.run.dt
        # the bound depends on the vehicle's parameters, the bridge array and v_max alone:
        # a study's realisations share it (the road never enters)
        key = (self.kernel.__name__, self.params.tobytes(), self.bridge_array.tobytes(),
               self.v_max, dt)
        r, c, ok = _STABILITY.get(key) or (*self.stability_bounds(), None)
        if ok is None:
            ok = stability.stable(dt, r, c)
            if len(_STABILITY) >= STABILITY_CACHE:
                _STABILITY.clear()
            _STABILITY[key] = (r, c, ok)
        if ok:
            return
        limit = stability.step_limit(r, c)
        raise InputError(
            f"run.dt: {dt:g} s is too large for RK4's stability: the system's eigenvalues "
            f"reach {r / (2 * np.pi):.4g} Hz (bridge.modes = {self.n_modes}, highest mode "
            f"{self.bridge.frequencies_hz.max():.4g} Hz); allowed: run.dt <= "
            f"{stability.format_step(limit)} s")

    # --- the kernel ---------------------------------------------------------------------
    def state_limits(self) -> np.ndarray:
        """|X_m| beyond which a state is not physical: VEHICLE_DISPLACEMENT_LIMIT and
        RATE_LIMIT for the vehicle, a deflection of the bridge's length (and its rate at
        the mode's frequency, times RATE_LIMIT) for the modes."""
        if self._state_limits is None:  # once per configuration (`with_road_seed`)
            nv, n = self.kernel.N_VEHICLE, self.n_modes
            peak_shape = np.abs(self.bridge.shapes).max(axis=0) if self.bridge.shapes.size \
                else np.full(n, self.bridge.amplitude)
            modal = self.bridge.length / np.maximum(peak_shape, 1e-300)
            self._state_limits = np.concatenate([
                np.full(nv, VEHICLE_DISPLACEMENT_LIMIT), modal, np.full(nv, RATE_LIMIT),
                modal * np.maximum(self.bridge.omega, 1.0) * RATE_LIMIT])
        return self._state_limits.copy()

    def system_matrix(self, t: float, columns: int | None = None, bridge=None, road=None,
                      n_modes: int | None = None):
        """(A, f) of dX/dt = A(t) X + f(t) at time t, every tyre on the road, Lambda_k from
        the contacts' positions at t; only the first `columns` of A if given.

        Column by column (exact: the right-hand side is affine in the state), each read off a
        zero-length step of the kernel's own rk4 (its first stage is dX/dt at (t, X)), so no
        other kernel function has to be compiled for it; or off kernel.rhs with the flags
        at t (kernel.contact_flags) when derivative_from is "rhs"."""
        kernel = self.kernel
        bridge = self.bridge_array if bridge is None else bridge
        road = self.road if road is None else road
        n_modes = self.n_modes if n_modes is None else n_modes
        nq = kernel.N_VEHICLE + n_modes
        size = 2 * nq
        if self.derivative_from == "rhs":
            flags, derivative = np.empty(kernel.N_CONTACTS), np.empty(size)
            contact = np.ones(kernel.N_CONTACTS)
            kernel.contact_flags(t, self.params, bridge, flags)

            def acceleration(state):  # dX/dt = [state[nq:], this]
                kernel.rhs(t, state, self.params, bridge, road, flags, contact, derivative)
                return derivative[nq:]
        else:
            first_stage = self._first_stage(t, size, bridge, road)

            def acceleration(state):
                return first_stage(state)[0]

        unit = np.zeros(size)
        f = np.zeros(size)
        f[nq:] = acceleration(unit)
        A = np.zeros((size, size))
        for j in range(size if columns is None else columns):
            unit[j] = 1.0
            A[:nq, j] = unit[nq:] - f[:nq]
            with np.errstate(invalid="ignore"):  # a non-finite road is reported by the run
                A[nq:, j] = acceleration(unit) - f[nq:]
            unit[j] = 0.0
        return A, f

    def _first_stage(self, t: float, size: int, bridge, road):
        """state -> (accelerations, outputs) at (t, state), every tyre on the road, Lambda_k
        from the contacts' positions at t: the first stage of a zero-length step of the
        kernel's own rk4 (what `run` compiles anyway); the arrays are reused by each call."""
        kernel = self.kernel
        time = np.array([t, t])
        states, accelerations = np.empty((2, size)), np.empty((2, size // 2))
        outputs = np.empty((2, len(kernel.OUTPUT_NAMES)))
        limits, events = np.full(size, np.inf), np.full((1, 4), np.nan)
        contact = np.ones(kernel.N_CONTACTS)

        def first_stage(state):
            rk4(kernel, time, state, self.params, bridge, road, limits, False, contact,
                events, states, accelerations, outputs)
            return accelerations[0], outputs[0]
        return first_stage

    def static_contact_forces(self) -> np.ndarray:
        """Contact forces of the vehicle at rest on a rigid, smooth road, N (the kernel's
        CONTACT_FORCES outputs at t = 0, X = 0, no contact on the bridge): the static axle
        loads f_s1, f_s2 of eq. (3) for the half car. From kernel.outputs when A(t) is read
        off kernel.rhs, else off a zero-length rk4 step on the road alone (no other kernel
        function compiled for it)."""
        kernel, n = self.kernel, 2 * (self.kernel.N_VEHICLE + self.n_modes)
        smooth = _smooth_road()
        if self.derivative_from == "rhs":
            out = np.empty(len(kernel.OUTPUT_NAMES))
            kernel.outputs(0.0, np.zeros(n), self.params, self.bridge_array, smooth,
                           np.zeros(kernel.N_CONTACTS), np.ones(kernel.N_CONTACTS), out)
        else:  # on the road alone (no modes): as initial_state
            size = 2 * kernel.N_VEHICLE
            alone = _vehicle_alone_bridge(self.bridge.length)
            out = self._first_stage(0.0, size, alone, smooth)(np.zeros(size))[1]
        return out[[kernel.OUTPUT_NAMES.index(name) for name in kernel.CONTACT_FORCES]]

    def contact_positions(self, time=None) -> np.ndarray:
        """xi_k(t), m, (len(time), N_CONTACTS) on the step grid (or `time`)."""
        time = self.time if time is None else time
        u = self.u0 + self.speed * time + 0.5 * self.accel * time**2
        return u[:, None] + np.array(self.offsets)[None, :]

    def static_response(self, derivative: int = 0) -> np.ndarray:
        """The n-mode static response at the output points on the step grid,
        (len(time), len(output_x)): deflection (m, derivative 0, negative downward) or
        bending moment (N m, derivative 2, EI y''), under the static contact forces F_k at
        the contacts' positions: y_static(x_o) = -sum_j phi_j(x_o) sum_k F_k Lambda_k
        phi_j(xi_k) / omega_j^2. Its largest magnitude is the denominator of the dynamic
        amplification factor (the same modes as the run, for every bridge)."""
        return self.static_outputs(self.static_coordinates(), derivative)

    def static_coordinates(self, xi=None) -> np.ndarray:
        """q_j of the static response on the step grid, (len(time), n) (see
        `static_modal`); xi: the contact positions on the grid if already at hand."""
        xi = self.contact_positions() if xi is None else xi
        return static_modal(self.bridge, xi, self.static_contact_forces())

    def static_outputs(self, modal, derivative: int = 0) -> np.ndarray:
        """Deflection (derivative 0) or moment (2) at the output points of `modal`."""
        return static_outputs(self.bridge, self.output_x, modal, derivative, self.probes)

    def initial_state(self) -> np.ndarray:
        """Static equilibrium on the road at t = 0: vehicle accelerations vanish with all
        velocities zero and the bridge at rest, K q = -f(0) with K the displacement columns
        (`rest_stiffness`) and f(0) the vehicle's accelerations at rest on this road. At
        t = 0 no contact is on the bridge (the front one is at x = -approach <= 0), so the
        vehicle's equations alone decide it."""
        nv = self.kernel.N_VEHICLE
        state = np.zeros(2 * (nv + self.n_modes))
        if nv == 0:
            return state
        # what it reads: the kernel, the vehicle's parameters, the span and the road table
        # (equal tables: equal road_key; none for a road whose table is not shared)
        key = None if self.road_key is None else (
            self.kernel.__name__, self.derivative_from, self.params.tobytes(),
            self.bridge.length, self.road_key)
        with _INITIAL_STATES_LOCK:  # a sweep's threads prepare cases side by side
            kept = recall(_INITIAL_STATES, key)
        if kept is None:
            _, f = self.system_matrix(0.0, columns=0, n_modes=0,
                                      bridge=_vehicle_alone_bridge(self.bridge.length))
            kept = np.linalg.solve(self.rest_stiffness(), -f[nv:2 * nv])
            if key is not None:
                with _INITIAL_STATES_LOCK:
                    keep(_INITIAL_STATES, key, kept, INITIAL_STATES_KEPT)
        state[:nv] = kept
        return state

    def rest_stiffness(self) -> np.ndarray:
        """d(accelerations)/d(displacements) of the vehicle alone at t = 0 (1/s^2), read on a
        smooth road (the road enters f alone, never the matrix; on a rough road each column
        would carry the rounding of r(x) subtracted again), read-only. Once per
        configuration: kept, and shared by the crossings of `with_road_seed`."""
        if self._rest_stiffness is None:
            nv = self.kernel.N_VEHICLE
            self._rest_stiffness = self._matrix_at_rest(nv)[nv:2 * nv, :nv]
            self._rest_stiffness.flags.writeable = False
        return self._rest_stiffness

    def run(self, state0=None) -> Result:
        self._check_size()
        kernel, time = self.kernel, self.time
        state0 = self.initial_state() if state0 is None else np.asarray(state0, float)
        n = state0.size
        states = np.zeros((time.size, n))
        accelerations = np.zeros((time.size, n // 2))
        outputs = np.zeros((time.size, len(kernel.OUTPUT_NAMES)))
        events = np.full((MAX_EVENTS if self.unilateral else 1, 4), np.nan)
        contact = np.ones(kernel.N_CONTACTS)
        failed = rk4(kernel, time, state0, self.params, self.bridge_array, self.road,
                     self.state_limits(), self.unilateral, contact, events, states,
                     accelerations, outputs)
        if failed == -2:
            raise SimulationError(f"the tyres left and met the road more than {MAX_EVENTS} "
                                  f"times, or more than {kernel.MAX_SWITCHES_PER_STEP} times "
                                  "in one step (chatter); nothing was written")
        check_steps(failed, time)
        x_front = self.u0 + max(self.offsets) + self.speed * time + 0.5 * self.accel * time**2
        events = events[np.isfinite(events[:, 0])]
        return Result.from_kernel(kernel, self, time, x_front, states, accelerations, outputs,
                                  events)


def simulate(scenario: Scenario | None = None, model: str | None = None) -> Result:
    """Run one crossing of the scenario (the paper's defaults if None); `model` replaces
    the scenario's vehicle by that library model at its default parameters."""
    scenario = scenario or Scenario()
    if scenario.is_traffic:  # traffic: several vehicles at once
        from .traffic import Traffic

        if model is not None:
            raise InputError("model: not used with [[vehicles]] (each vehicle names its own)")
        return Traffic(scenario).run()
    return Crossing(scenario, model).run()
