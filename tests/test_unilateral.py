"""Tyres that leave the road (run.contact = "unilateral", issue 7 section 3).

A tyre cannot pull: when its compression force reaches zero the wheel flies (its spring
and damper carry nothing, the bridge feels nothing from it) until the force it would carry
is positive again. The kernel locates each switch inside its RK4 step (Illinois method on
RK4 sub-steps) and finishes the step from there. Checked on a pothole the half car's
wheels fly over (12 cm deep, 0.6 m long, at 90 km/h):
- against an independent solve: scipy's DOP853 (rtol 1e-12) on the kernel's own
  right-hand side, with terminal events at the zero crossings of the tyre forces;
- RK4's observed order stays 4 through the switches (without locating them it would fall
  to 1: the contact force's derivative jumps at a switch);
- while a wheel flies its force is exactly 0; the summary reports lift-offs, time off the
  road and the landing force.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import vbi
from vbi.crossing import Crossing
from vbi.summary import contact_events, format_table

SPEED_KMH = 90.0


@pytest.fixture(scope="module")
def pothole(tmp_path_factory):
    """A measured profile (0.1 m grid) with a cos^2 pothole 12 cm deep, 0.6 m long at 30 m."""
    x = np.arange(-50.0, 120.0, 0.1)
    x0, length, depth = 30.0, 0.6, 0.12
    inside = (x > x0) & (x < x0 + length)
    elevation = np.where(inside, -depth * np.sin(np.pi * (x - x0) / length) ** 2, 0.0)
    path = tmp_path_factory.mktemp("pothole") / "pothole.csv"
    np.savetxt(path, np.column_stack([x, elevation]), delimiter=",",
               header="x [m],elevation [m]", comments="")
    return path


def scenario(pothole, contact="unilateral", dt=2e-4, **more):
    # a 33 m span: the run ends 0.1 s after the rear wheel's flight, the motion still large
    return vbi.Scenario().replace(**{"road.profile_csv": str(pothole), "run.contact": contact,
                                     "vehicle.speed_kmh": SPEED_KMH, "bridge.L": 33.0,
                                     "run.dt": dt, **more})


#: no tyre damping: the tyre force then reads the road's height only (the road table is
#: C1, its slope has kinks at the table's nodes, which a damper would feel), so the
#: switches are the only non-smooth events of the run
UNDAMPED_TYRES = {"vehicle.c_t1": 0.0, "vehicle.c_t2": 0.0}


def final_state(result):
    return np.array([result[n][-1] for n in ("y_a", "theta", "y_t1", "y_t2", "y_a_dot",
                                             "theta_dot", "y_t1_dot", "y_t2_dot")])


def test_both_wheels_fly_and_their_forces_are_zero_in_flight(pothole):
    result = Crossing(scenario(pothole)).run()
    events = result.meta["events"]
    for k, name in enumerate(("tyre_force_1", "tyre_force_2")):
        own = [(t, kind) for t, contact, kind, _ in events if int(contact) == k]
        assert [kind for _, kind in own] == [-1.0, 1.0]  # one flight: lift-off, landing
        (left, _), (landed, _) = own
        flying = (result.time > left) & (result.time < landed)
        assert flying.sum() >= 5
        assert np.all(result[name][flying] == 0.0)
        assert np.all(result[name][~flying] >= -1e-9 * result[name].max())
    reported = contact_events(result)
    assert reported[0]["lift_offs"] == 1 and reported[1]["lift_offs"] == 1
    assert 1e-3 < reported[0]["airborne_s"] < 0.05
    table = format_table(result)
    assert "1 lift-offs" in table and "s off the road" in table
    # bonded tyres would pull: negative forces, reported as lift-off
    bonded = Crossing(scenario(pothole, "bonded")).run()
    assert bonded["tyre_force_1"].min() < 0 and "the tyre would pull" in format_table(bonded)


def kernel_rhs_with_events(crossing):
    """States at crossing.time by DOP853 on kernel.rhs, the tyres switched at the zero
    crossings of the forces they would carry (terminal events), piecewise between the
    entry and exit instants."""
    kernel, params, bridge, road = (crossing.kernel, crossing.params, crossing.bridge_array,
                                    crossing.road)
    flags = np.empty(kernel.N_CONTACTS)
    contact = np.ones(kernel.N_CONTACTS)
    forces = np.empty(len(kernel.OUTPUT_NAMES))

    def rhs(t, x):
        out = np.empty_like(x)
        kernel.rhs(t, x, params, bridge, road, flags, contact, out)
        return out

    def force(k):
        """Tyre k's force as it would carry it; a switch when it falls through 0 on the road,
        or rises through 0 in flight (so a restart at the switch does not find it again)."""
        def event(t, x):
            kernel.outputs(t, x, params, bridge, road, flags, np.ones(kernel.N_CONTACTS),
                           forces)
            return forces[k]
        event.terminal = True
        event.direction = -1.0 if contact[k] == 1.0 else 1.0
        return event

    state = crossing.initial_state()
    out = np.empty((crossing.time.size, state.size))
    for start, end in zip(crossing.nodes[:-1], crossing.nodes[1:], strict=True):
        kernel.contact_flags(0.5 * (start + end), params, bridge, flags)
        grid = crossing.time[(crossing.time >= start) & (crossing.time <= end)]
        t = start
        while True:
            events = [force(k) for k in range(kernel.N_CONTACTS)]
            sol = solve_ivp(rhs, (t, end), state, method="DOP853", rtol=1e-12, atol=1e-13,
                            dense_output=True, events=events)
            assert sol.status >= 0
            done = grid[(grid >= t) & (grid <= sol.t[-1])]
            if done.size:
                out[np.searchsorted(crossing.time, done)] = sol.sol(done).T
            state = sol.y[:, -1]
            if sol.status == 0:
                break
            k = next(i for i, e in enumerate(sol.t_events) if e.size)
            contact[k] = 1.0 - contact[k]  # the switch: lift-off or landing
            t = sol.t[-1]
            state = sol.y[:, -1]
    return out


def test_unilateral_rk4_equals_an_event_driven_dop853(pothole):
    crossing = Crossing(scenario(pothole, dt=1e-4, **UNDAMPED_TYRES))
    result = crossing.run()
    want = kernel_rhs_with_events(crossing)
    nq = want.shape[1] // 2
    for j, name in enumerate(crossing.kernel.VEHICLE_DOFS):
        deviation = np.abs(want[:, j] - want[0, j]).max()
        assert np.abs(result[name] - want[:, j]).max() <= 1e-6 * deviation, name
        rate = np.abs(want[:, nq + j]).max()
        assert np.abs(result[f"{name}_dot"] - want[:, nq + j]).max() <= 1e-6 * rate, name


def test_rk4_keeps_its_order_through_the_switches(pothole):
    """Errors against a run at dt = 3.125e-6 s, for dt = 4e-4, 2e-4, 1e-4 s: the state when
    the front wheel leaves the bridge (a node of every grid, 0.1 s after that wheel flew)
    and the lift-off and landing instants of both wheels; each converges with order
    log2(e(dt) / e(dt/2)) >= 3.5 (measured: 4.0 for the state, 4.0-4.2 for the instants).
    A switch placed at the end of its step instead would cost RK4 its order (a jump in the
    contact force's rate)."""
    def run(dt):
        crossing = Crossing(scenario(pothole, dt=dt, **UNDAMPED_TYRES))
        result = crossing.run()
        front_leaves = int(np.searchsorted(crossing.time, crossing.nodes[2]))
        state = np.array([result[n][front_leaves] for n in (
            "y_a", "theta", "y_t1", "y_t2", "y_a_dot", "theta_dot", "y_t1_dot", "y_t2_dot")])
        instants = np.array([e[0] for e in result.meta["events"]])
        assert instants.size == 4
        return state, instants

    state_ref, instants_ref = run(3.125e-6)
    runs = [run(dt) for dt in (4e-4, 2e-4, 1e-4)]
    for errors in ([np.abs(s - state_ref).max() for s, _ in runs],
                   [np.abs(i - instants_ref).max() for _, i in runs]):
        orders = [math.log2(errors[k] / errors[k + 1]) for k in range(2)]
        assert all(order >= 3.5 for order in orders), (errors, orders)


def test_the_batched_metrics_count_the_flights_of_the_single_run(pothole):
    """vbi.batch in one call: the unilateral case through crossing_metrics (rk4's general
    loop), the bonded one through crossing_metrics_bonded (the fused loop); each against
    its own run's histories: lift-offs and time off the road per tyre (from the run's
    switch events), minimum tyre force and peak body acceleration."""
    from vbi import batch

    crossings = [Crossing(scenario(pothole)), Crossing(scenario(pothole, "bonded"))]
    table = batch.run(crossings)
    for i, crossing in enumerate(crossings):
        result = crossing.run()
        reported = contact_events(result)
        for k in (1, 2):
            flights = reported.get(k - 1, {"lift_offs": 0, "airborne_s": 0.0})
            assert table[f"tyre_force_{k}_lift_offs [-]"][i] == flights["lift_offs"]
            assert table[f"tyre_force_{k}_airborne [s]"][i] == pytest.approx(
                flights["airborne_s"], rel=1e-12, abs=1e-15)
            assert table[f"tyre_force_{k}_min [N]"][i] == pytest.approx(
                result[f"tyre_force_{k}"].min(), rel=1e-12)
        assert table["y_a_ddot_peak [m/s^2]"][i] == pytest.approx(
            np.abs(result["y_a_ddot"]).max(), rel=1e-12)
    assert list(table["tyre_force_1_lift_offs [-]"]) == [1.0, 0.0]  # the bonded tyre pulls
    assert table["tyre_force_1_min [N]"][1] < 0 == table["tyre_force_1_min [N]"][0]
