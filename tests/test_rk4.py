"""The fused RK4 loop of the generated kernels: order, a second integrator, step size, grid.

The step grid (vbi.motion.step_grid) is aligned to the instants where an axle enters or
leaves the bridge, so every grid shares those event nodes and no step straddles a jump
of the contact flags Lambda_k; the flags are taken at each step's midpoint.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from vbi.crossing import Crossing
from vbi.params import Scenario

VEHICLE_DOFS = ("y_s1", "y_s2", "y_a", "theta", "y_t1", "y_t2")


def final_state(result, crossing):
    return np.array([result[name][-1] for name in crossing.kernel.state_names(crossing.n_modes)])


def history(result, crossing):
    return np.array([result[name] for name in crossing.kernel.state_names(crossing.n_modes)]).T


@pytest.mark.parametrize("surface_velocity", ["total", "partial"])
def test_rk4_converges_with_order_4(surface_velocity):
    """The paper's crossing (class A road, 72 km/h) at dt, dt/2, dt/4 against dt/16.

    Error at the common final time, each state scaled by its peak |value| over the
    reference crossing (the states have different units), max over the states; observed
    order p = log2(e(dt) / e(dt/2)). The road enters through a C1 cubic Hermite table
    (spacing 5.4 mm, i.e. 0.27 ms at 20 m/s); dt = 1 ms spans several of its nodes.
    """
    base = Scenario().replace(**{"run.surface_velocity": surface_velocity})
    dt = base.run.dt

    def run(step):
        crossing = Crossing(base.replace(**{"run.dt": step}))
        result = crossing.run()
        return crossing, result

    crossing, reference = run(dt / 16)
    scale = np.abs(history(reference, crossing)).max(axis=0)
    exact = final_state(reference, crossing)
    errors = []
    for m in range(3):
        c, result = run(dt / 2**m)
        assert result.time[-1] == reference.time[-1] == crossing.nodes[-1]
        errors.append(np.max(np.abs(final_state(result, c) - exact) / scale))
    orders = [math.log2(errors[m] / errors[m + 1]) for m in range(2)]
    assert all(3.7 <= p <= 4.3 for p in orders), (errors, orders)


def integrate_dop853(crossing):
    """solve_ivp(DOP853) segment by segment between the event nodes, Lambda_k fixed on each
    segment (contact_flags at its midpoint); states on the crossing's own time grid."""
    kernel, params, road = crossing.kernel, crossing.params, crossing.road
    x = crossing.initial_state()
    flags = np.empty(kernel.N_CONTACTS)
    times, states = [], []
    for start, end in zip(crossing.nodes[:-1], crossing.nodes[1:], strict=True):
        kernel.contact_flags(0.5 * (start + end), params, crossing.bridge_array, flags)
        segment_flags = flags.copy()

        def f(t, y, segment_flags=segment_flags):
            dydt = np.empty_like(y)  # a fresh array each call: solve_ivp keeps references
            kernel.rhs(t, y, params, crossing.bridge_array, road, segment_flags,
                       np.ones(kernel.N_CONTACTS), dydt)
            return dydt

        grid = crossing.time[(crossing.time >= start) & (crossing.time <= end)]
        sol = solve_ivp(f, (start, end), x, method="DOP853", rtol=1e-11, atol=1e-13,
                        t_eval=grid)
        assert sol.success
        x = sol.y[:, -1]
        accelerations = np.array([f(t, y)[y.size // 2:] for t, y in zip(sol.t, sol.y.T,
                                                                         strict=True)])
        times.append(sol.t)
        states.append(np.hstack([sol.y.T, accelerations]))
    return np.concatenate(times), np.vstack(states)


def test_rk4_matches_scipy_dop853():
    """Kernel RK4 at the default step vs DOP853 (rtol 1e-11) on the same right-hand side:
    final state (each state scaled by its peak over the crossing) and peak seat
    accelerations agree to 1e-7."""
    crossing = Crossing(Scenario())
    result = crossing.run()
    time, dop = integrate_dop853(crossing)
    n = 2 * (crossing.kernel.N_VEHICLE + crossing.n_modes)
    rk4 = history(result, crossing)
    scale = np.abs(rk4).max(axis=0)
    assert time[-1] == result.time[-1]
    assert np.max(np.abs(dop[-1, :n] - rk4[-1]) / scale) <= 1e-7
    for k, seat in ((2, "y_s1"), (3, "y_s2")):
        peak_rk4 = np.abs(result[f"{seat}_ddot"]).max()
        peak_dop = np.abs(dop[:, n + k]).max()
        assert abs(peak_rk4 - peak_dop) <= 1e-7 * peak_dop, seat


def test_default_step_peak_accelerations_within_0_1_percent():
    """The paper's scenario at the default dt: peak |acceleration| of each vehicle DOF
    within 0.1 % of a run with dt / 10."""
    scenario = Scenario()
    dt = scenario.run.dt
    coarse = Crossing(scenario).run()
    fine = Crossing(scenario.replace(**{"run.dt": dt / 10})).run()
    for dof in VEHICLE_DOFS:
        peak_coarse = np.abs(coarse[f"{dof}_ddot"]).max()
        peak_fine = np.abs(fine[f"{dof}_ddot"]).max()
        assert peak_fine > 0
        assert abs(peak_coarse - peak_fine) <= 1e-3 * peak_fine, dof


def test_grid_is_aligned_to_entry_and_exit():
    """Eq. (7): rear axle enters at t1 = (b1 + b2)/v, front leaves at t2 = L/v, rear
    leaves at t3 = (L + b1 + b2)/v (front axle at x = 0 at t = 0)."""
    scenario = Scenario()
    b1, b2, L = scenario.vehicle.b1, scenario.vehicle.b2, scenario.bridge.L
    v = scenario.vehicle.speed_kmh / 3.6
    crossing = Crossing(scenario)
    expected = [0.0, (b1 + b2) / v, L / v, (L + b1 + b2) / v]
    assert len(crossing.nodes) == 4
    for node, t in zip(crossing.nodes, expected, strict=True):
        assert math.isclose(node, t, rel_tol=1e-12, abs_tol=1e-15)
    assert set(crossing.nodes) <= set(crossing.time.tolist())  # each node exactly
    assert np.all(np.diff(crossing.time) > 0)
    assert np.diff(crossing.time).max() <= scenario.run.dt * (1 + 1e-12)
    # flags at step midpoints: (1, 0) before t1, (1, 1) to t2, (0, 1) to t3
    flags = np.empty(2)
    for start, end, want in zip(crossing.nodes[:-1], crossing.nodes[1:],
                                [(1, 0), (1, 1), (0, 1)], strict=True):
        crossing.kernel.contact_flags(0.5 * (start + end), crossing.params,
                                      crossing.bridge_array, flags)
        assert tuple(flags) == want


@pytest.mark.parametrize("acceleration", [2.0, -1.5])
def test_event_times_with_constant_acceleration(acceleration):
    """u0 + v t + a t^2 / 2 + offset_k = 0 or L at each node (roots of the quadratic by
    numpy), and the kernel's contact_position puts the axle on the edge there."""
    scenario = Scenario().replace(**{"vehicle.acceleration": acceleration})
    crossing = Crossing(scenario)
    v, a, u0, L = crossing.speed, acceleration, crossing.u0, scenario.bridge.L
    expected = []
    for offset in crossing.offsets:
        for edge in (0.0, L):
            roots = np.roots([a / 2, v, u0 + offset - edge])
            real = roots[np.isreal(roots)].real
            t = real[real >= 0].min()
            if 1e-9 < t <= crossing.t_end * (1 + 1e-12):
                expected.append((t, offset, edge))
    expected.sort()
    assert len(expected) == 3  # rear enters, front leaves, rear leaves (= the end)
    nodes = crossing.nodes[1:]
    assert len(nodes) == 3
    for node, (t, offset, edge) in zip(nodes, expected, strict=True):
        assert math.isclose(node, t, rel_tol=1e-12)
        k = crossing.offsets.index(offset)
        xi = crossing.kernel.contact_position(node, crossing.params, k)
        assert abs(xi - edge) <= 1e-12 * L
        assert xi == pytest.approx(u0 + v * node + a * node**2 / 2 + offset, abs=1e-12 * L)
    assert set(crossing.nodes) <= set(crossing.time.tolist())


@pytest.mark.parametrize("bridge", [{}, {"bridge.method": "fe", "bridge.elements": 40,
                                         "bridge.spans": [15.0, 15.0]}])
def test_the_fused_loop_is_the_general_loop_for_bonded_tyres(bridge):
    """rk4_bonded (the fused loop: one pass over the modes per stage) and _rk4_general (stage
    by stage through _evaluate) are two codings of the same RK4 of the same equations: on
    a class C road over the sine bridge and over a two-span FE bridge (tabulated shapes)
    every history column agrees to round-off (1e-11 of its peak; the two sum in different
    orders), and vbi.kernels.rk4 (what Crossing.run calls) is rk4 bit for bit."""
    from vbi.kernels import rk4

    crossing = Crossing(Scenario().replace(**{"road.class": "C", **bridge}))
    kernel, time, state0 = crossing.kernel, crossing.time, crossing.initial_state()

    def run(function, *contact_args):
        states = np.zeros((time.size, state0.size))
        accelerations = np.zeros_like(states)
        outputs = np.zeros((time.size, len(kernel.OUTPUT_NAMES)))
        failed = function(time, state0, crossing.params, crossing.bridge_array, crossing.road,
                          crossing.state_limits(), *contact_args, states, accelerations,
                          outputs)
        assert failed == -1
        return states, accelerations, outputs

    contact = (False, np.ones(kernel.N_CONTACTS), np.full((1, 4), np.nan))
    fused = run(kernel.rk4_bonded)
    general = run(kernel._rk4_general, *contact)
    for a, b in zip(fused, general, strict=True):
        peak = np.abs(a).max(axis=0)
        assert np.all(np.abs(a - b).max(axis=0) <= 1e-11 * np.maximum(peak, 1e-300))
    dispatched = run(lambda *args: rk4(kernel, *args[:6], *contact, *args[6:]))
    direct = run(kernel.rk4, *contact)
    for a, b in zip(dispatched, direct, strict=True):
        assert np.array_equal(a, b)


@pytest.mark.parametrize("entry", ["last mode", "last mode rate", "NaN bound"])
def test_the_fused_loop_stops_at_the_first_state_past_its_limit(entry):
    """rk4_bonded checks the modes against their limits LANES at a time, over modes padded
    to a multiple of LANES: with 7 modes (one padded group) and one bound on the last
    mode's position or rate set to a third of that entry's peak in a free run, it returns
    the first step whose state is past it, found in the free run's history; a NaN bound
    stops it at step 1 (NaN is never within)."""
    crossing = Crossing(Scenario().replace(**{"road.class": "C", "bridge.modes": 7}))
    kernel, time, state0 = crossing.kernel, crossing.time, crossing.initial_state()
    nq = state0.size // 2

    def run(limits):
        histories = (np.zeros((time.size, state0.size)), np.zeros((time.size, nq)),
                     np.zeros((time.size, len(kernel.OUTPUT_NAMES))))
        failed = kernel.rk4_bonded(time, state0, crossing.params, crossing.bridge_array,
                                   crossing.road, limits, *histories)
        return failed, histories[0]

    free_limits = crossing.state_limits()
    failed, states = run(free_limits)
    assert failed == -1
    column = {"last mode": nq - 1, "last mode rate": 2 * nq - 1, "NaN bound": 2 * nq - 1}[entry]
    limits = free_limits.copy()
    limits[column] = np.nan if entry == "NaN bound" else np.abs(states[:, column]).max() / 3
    expected = 1 if entry == "NaN bound" else \
        int(np.argmax(np.abs(states[:, column]) > limits[column]))
    assert expected >= 1
    assert run(limits)[0] == expected
