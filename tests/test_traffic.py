"""Traffic (several vehicles on the bridge at once) against independent truth.

- Moving forces of different sizes, speeds, arrivals and directions: the superposition of
  their closed-form modal responses (Fryba 1972, ch. 1, from rest while on the beam, then
  free vibration), to 1e-6 of the peak.
- Two identical vehicles far apart in time on a damped bridge: each equals its own single
  crossing (the bridge is at rest again between them).
- The order in which vehicles are listed changes nothing.
- Two vehicles of different models against scipy's DOP853 on dX/dt = A(t) X + f(t), A and f
  assembled from the two vehicles' own single kernels (tested against sympy in
  test_kernel_lambdify) and the bridge's modal data: to 1e-6 of each history's peak.
- Bad input: one line naming vehicles.N.field, exit 2, nothing written.
- One vehicle in the traffic kernel against that vehicle's own generated kernel: the same
  terms in the same order, so the histories agree to round-off (measured: <= 5e-14 of
  each column's peak), for every module of the library, on the analytic and the
  finite-element bridge, forward and oncoming (an oncoming vehicle on a symmetric bridge,
  its road reversed, is the mirror image of a forward one).

One file, so one test process compiles the traffic kernel (two files ran on both
processes at once, each compiling it: about a minute of CPU each).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from test_moving_force import fryba_modal, omega

import vbi
from vbi import params
from vbi.cli import main
from vbi.crossing import Crossing
from vbi.errors import InputError
from vbi.generated import traffic
from vbi.kernels import rk4
from vbi.params import Scenario
from vbi.traffic import Traffic, single_scenario

L, EI, RHO = 100.0, 3.6018e10, 2e4  # the paper's bridge


def scenario(vehicles, **overrides) -> params.Scenario:
    """A traffic scenario from [{field: value}] per vehicle and dotted overrides."""
    s = params.Scenario()
    s.vehicles = []
    for i, vehicle in enumerate(vehicles, start=1):
        params.set_field(s, f"vehicles.{i}.model", vehicle.get("model", "half_car"))
        for key, value in vehicle.items():
            if key != "model":
                params.set_field(s, f"vehicles.{i}.{key}", value)
    for dotted, value in overrides.items():
        params.set_field(s, dotted, value)
    return s.validate()


# --- closed form ----------------------------------------------------------------------------

def fryba_rate(t, j, c, v, P):
    """q_j'(t) of fryba_modal (its time derivative, by central difference of the closed
    form at 1e-6 s: relative error ~1e-10, far below the test's tolerance)."""
    h = 1e-6
    return (fryba_modal(t + h, j, L, EI, RHO, c, v, P)
            - fryba_modal(t - h, j, L, EI, RHO, c, v, P)) / (2 * h)


def moving_force_modal(t, j, c, v, P, arrival, direction):
    """q_j(t) (non-normalised sines sqrt(2/L) sin(j pi x / L)) of one force entering at
    `arrival`: 0 before, Fryba's forced response on the beam, free vibration after it
    leaves at arrival + L/v; an oncoming force at x = L - v tau has phi_j(L - x) =
    (-1)^(j+1) phi_j(x)."""
    tau = t - arrival
    T = L / v
    out = np.zeros_like(t)
    on = (tau >= 0) & (tau <= T)
    out[on] = fryba_modal(tau[on], j, L, EI, RHO, c, v, P)
    after = tau > T
    w = omega(j, L, EI, RHO)
    zeta = c / (2 * RHO * w)
    wd = w * math.sqrt(1 - zeta**2)
    q0 = fryba_modal(np.array([T]), j, L, EI, RHO, c, v, P)[0]
    r0 = fryba_rate(np.array([T]), j, c, v, P)[0]
    s = tau[after] - T
    out[after] = np.exp(-zeta * w * s) * (q0 * np.cos(wd * s)
                                          + (r0 + zeta * w * q0) / wd * np.sin(wd * s))
    return out * (1.0 if direction == "forward" else (-1.0) ** (j + 1))


FORCES = [dict(model="moving_force", P=1e5, speed_kmh=72.0, arrival=0.0),
          dict(model="moving_force", P=2.5e5, speed_kmh=108.0, arrival=1.3),
          dict(model="moving_force", P=6e4, speed_kmh=90.0, arrival=0.7,
               direction="oncoming")]


@pytest.mark.parametrize("c", [0.0, 1750.0])
def test_moving_forces_superpose_as_the_closed_form(c):
    n = 4
    s = scenario(FORCES, **{"bridge.c": c, "bridge.modes": n, "road.class": "smooth",
                            "run.run_out": 40.0, "run.dt": 5e-4})
    result = vbi.simulate(s)
    t = result.time
    x = L / 2
    want = np.zeros_like(t)
    for force in FORCES:
        v = force["speed_kmh"] / 3.6
        for j in range(1, n + 1):
            want += math.sqrt(2 / L) * math.sin(j * math.pi * x / L) * moving_force_modal(
                t, j, c, v, force["P"], force["arrival"], force.get("direction", "forward"))
    got = result["deflection_x50"]
    assert np.abs(got - want).max() <= 1e-6 * np.abs(want).max()
    # the static response: the sum over the forces on the beam of the n-mode static
    # deflection -sum_j phi_j(L/2) phi_j(a) P / omega_j^2, phi_j = sqrt(2/(rho L)) sin
    static = np.zeros_like(t)
    for force in FORCES:
        a = force["speed_kmh"] / 3.6 * (t - force["arrival"])
        a = a if force.get("direction", "forward") == "forward" else L - a
        on = (a > 0) & (a < L)
        for j in range(1, n + 1):
            static -= on * (2 / (RHO * L) * math.sin(j * math.pi * x / L)
                            * np.sin(j * math.pi * a / L) * force["P"] / omega(j, L, EI, RHO)**2)
    got = result["static_deflection_x50"]
    assert np.abs(got - static).max() <= 1e-12 * np.abs(static).max()


# --- two crossings far apart ----------------------------------------------------------------

def test_two_vehicles_far_apart_equal_two_single_crossings():
    """Two paper half cars, the second arriving 60 s after the first, on a bridge with 50 %
    modal damping (its free vibration decays as exp(-0.5 omega_1 t): 1e-14 in 50 s) and a
    smooth road (the vehicles wait in exact equilibrium): vehicle 1 equals the single
    crossing on the steps the two grids share (up to its exit), vehicle 2 and the bridge
    equal the single crossing of vehicle 2 from its entry on."""
    overrides = {"bridge.damping": "modal", "bridge.zeta": 0.5, "road.class": "smooth",
                 "run.run_out": 20.0}
    s = scenario([dict(arrival=0.0), dict(arrival=60.0)], **overrides)
    traffic = Traffic(s)
    result = traffic.run()
    names = ["y_a", "theta", "y_s1", "y_s2_ddot", "y_t1_dot", "tyre_force_1"]
    # vehicle 1 against its single crossing, to its rear contact's exit
    single = Crossing(single_scenario(s, 1, run_out=20.0)).run()
    exit_1 = traffic.crossings[0].nodes[-2]
    steps = int(np.searchsorted(single.time, exit_1)) + 1
    np.testing.assert_array_equal(result.time[:steps], single.time[:steps])
    for name in names + ["deflection_x50", "moment_x50"]:
        got = result[f"v1.{name}" if name in names else name][:steps]
        want = single[name][:steps]
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max(), name
    # vehicle 2 against its single crossing (approach 60 s x 20 m/s), from its entry on
    second = Crossing(single_scenario(s, 2, approach=1200.0, run_out=20.0)).run()
    entry = traffic.crossings[1].u0 + max(traffic.crossings[1].offsets)
    start_t = -entry / 20.0
    a = int(np.searchsorted(result.time, start_t))
    b = int(np.searchsorted(second.time, start_t))
    assert result.time[a] == pytest.approx(second.time[b], abs=1e-9)
    for name in names + ["deflection_x50"]:
        got = result[f"v2.{name}" if name in names else name][a:]
        want = second[name][b:b + got.size]
        assert got.size == want.size
        assert np.abs(got - want).max() <= 1e-9 * np.abs(want).max(), name


def test_the_order_of_the_vehicles_changes_nothing():
    """The same three vehicles listed in two orders: every history of each vehicle and of
    the bridge agrees to round-off (the modal sums add the contacts in another order)."""
    vehicles = [dict(model="quarter_car", speed_kmh=80.0, arrival=0.5),
                dict(model="half_car", speed_kmh=72.0, arrival=0.0),
                dict(model="sprung_mass", speed_kmh=60.0, direction="oncoming", arrival=0.2)]
    overrides = {"road.class": "B", "bridge.spans": [40.0, 60.0]}
    one = vbi.simulate(scenario(vehicles, **overrides))
    order = [2, 0, 1]
    two = vbi.simulate(scenario([vehicles[i] for i in order], **overrides))
    for new, old in enumerate(order, start=1):
        for name in one.vehicle(old + 1).names:
            a, b = one.vehicle(old + 1)[name], two.vehicle(new)[name]
            assert np.abs(a - b).max() <= 1e-12 * max(np.abs(a).max(), 1e-300), name


# --- an independent solve ---------------------------------------------------------------------

def assembled_system(traffic, t):
    """(A, f) of the traffic system at time t from each vehicle's own single kernel
    (Crossing.system_matrix) and the bridge's modal data: vehicle rows from its own A_i;
    modal rows q'' = -c q' - omega^2 q + the sum over vehicles of their loads."""
    n = traffic.n_modes
    sizes = [c.kernel.N_VEHICLE for c in traffic.crossings]
    nv = sum(sizes)
    nq = nv + n
    A, f = np.zeros((2 * nq, 2 * nq)), np.zeros(2 * nq)
    A[:nq, nq:] = np.eye(nq)
    own = np.zeros((n, 2 * n))  # the bridge alone: [-omega^2, -c]
    own[:, :n] = -np.diag(traffic.bridge.omega**2)
    own[:, n:] = -np.diag(traffic.bridge.damping)
    A[nq + nv:, nv:nq] = own[:, :n]
    A[nq + nv:, nq + nv:] = own[:, n:]
    start = 0
    for c, size in zip(traffic.crossings, sizes, strict=True):
        Ai, fi = c.system_matrix(t)
        mi = size + n
        rows = {"vehicle": slice(mi, mi + size), "modes": slice(mi + size, 2 * mi)}
        cols = {"p": slice(0, size), "q": slice(size, mi), "p'": slice(mi, mi + size),
                "q'": slice(mi + size, 2 * mi)}
        targets = {"p": slice(start, start + size), "q": slice(nv, nq),
                   "p'": slice(nq + start, nq + start + size), "q'": slice(nq + nv, 2 * nq)}
        vehicle_row = slice(nq + start, nq + start + size)
        for key in cols:
            A[vehicle_row, targets[key]] = Ai[rows["vehicle"], cols[key]]
        f[vehicle_row] = fi[rows["vehicle"]]
        for key in cols:
            block = Ai[rows["modes"], cols[key]]
            if key == "q":
                block = block - own[:, :n]
            if key == "q'":
                block = block - own[:, n:]
            A[nq + nv:, targets[key]] += block
        f[nq + nv:] += fi[rows["modes"]]
        start += size
    return A, f


def test_two_vehicles_against_dop853_on_the_assembled_system():
    vehicles = [dict(model="quarter_car", speed_kmh=72.0, arrival=0.0),
                dict(model="sprung_mass", speed_kmh=90.0, arrival=0.8, c_v=2e3)]
    s = scenario(vehicles, **{"road.class": "A", "road.N": 100, "bridge.modes": 3,
                              "bridge.L": 40.0, "run.dt": 2.5e-4})
    traffic = Traffic(s)
    result = traffic.run()
    state = traffic.kernel_arguments()["state0"]
    histories = [state]
    for t0, t1 in zip(traffic.nodes[:-1], traffic.nodes[1:], strict=True):
        # within a segment the flags are constant: A is evaluated strictly inside it
        def rhs(t, x, t0=t0, t1=t1):
            A, f = assembled_system(traffic, min(max(t, t0 + 1e-12), t1 - 1e-12))
            return A @ x + f

        grid = result.time[(result.time > t0) & (result.time <= t1)]
        sol = solve_ivp(rhs, (t0, t1), histories[-1][-1] if histories[-1].ndim == 2 else
                        histories[-1], method="DOP853", t_eval=grid, rtol=1e-10, atol=1e-14)
        assert sol.success
        histories.append(sol.y.T)
    want = np.vstack([histories[0][None, :]] + histories[1:])
    assert want.shape[0] == result.time.size
    names = ["v1.y_a", "v1.y_t", "v2.y_v", "q_1", "q_2", "q_3"]
    nq = want.shape[1] // 2
    for j, name in enumerate(names):
        for column, values in ((name, want[:, j]), (f"{name}_dot", want[:, nq + j])):
            got = result[column]
            assert np.abs(got - values).max() <= 1e-6 * np.abs(values).max(), column


# --- bad input ---------------------------------------------------------------------------------

BAD = {
    "overlap": ([dict(), dict(model="quarter_car")], "vehicles.2: overlaps vehicles.1"),
    "gap without a vehicle ahead": ([dict(gap=10.0)], "vehicles.1.gap: 10.0 m, but no "
                                                      "vehicle is ahead"),
    "gap and arrival": ([dict(), dict(gap=5.0, arrival=2.0)], "vehicles.2.gap: 5.0 m and "
                                                              "vehicles.2.arrival"),
    "stops before the bridge": ([dict(), dict(arrival=20.0, acceleration=-1.0)],
                                "vehicles.2.arrival: 20.0 s, but the vehicle stops"),
    "stops on the bridge": ([dict(acceleration=-2.0)], "vehicles.1.acceleration: -2.0 m/s^2"),
    "vehicle parameter": ([dict(), dict(arrival=3.0, m_a=-5.0)], "vehicles.2.m_a: -5.0 kg"),
}


@pytest.mark.parametrize("model", ["half_car", "moving_mass"])
def test_a_vehicles_system_matrix_from_rhs_is_the_one_from_rk4(model):
    """A Traffic reads each vehicle's A(t), f(t) (static state, stability bounds) off
    kernel.rhs rather than a zero-length rk4 step (so the vehicle's own rk4 is never
    compiled): the two agree to round-off mid-crossing, with both contacts of the half car
    on the bridge over a class C road, and with the moving mass riding on the beam. The
    static contact forces (from kernel.outputs, or off the zero-length rk4 step on the road
    alone) are the same bits."""
    crossing = Crossing(params.Scenario().replace(
        **{"vehicle.model": model, "road.class": "C"}).validate())
    t = 0.5 * crossing.t_end
    assert np.all((crossing.contact_positions(np.array([t])) > 0)
                  & (crossing.contact_positions(np.array([t])) < L))
    A_rk4, f_rk4 = crossing.system_matrix(t)
    static_rk4 = crossing.static_contact_forces()
    crossing.derivative_from = "rhs"
    A_rhs, f_rhs = crossing.system_matrix(t)
    np.testing.assert_array_equal(crossing.static_contact_forces(), static_rk4)
    assert static_rk4.min() > 0  # the weight on every contact
    assert np.abs(A_rhs - A_rk4).max() <= 1e-12 * np.abs(A_rk4).max()
    assert np.abs(f_rhs - f_rk4).max() <= 1e-12 * np.abs(f_rk4).max()
    assert np.abs(f_rk4[crossing.kernel.N_VEHICLE:]).max() > 0  # the road and gravity act


@pytest.mark.parametrize("case", BAD)
def test_bad_traffic_is_refused_naming_the_vehicle(case):
    vehicles, message = BAD[case]
    with pytest.raises(InputError) as caught:
        Traffic(scenario(vehicles))
    assert str(caught.value).startswith(message), str(caught.value)
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize("text,message", [
    ('[[vehicles]]\nmodel = "bus"\n', "vehicles.1.model: 'bus' is not a model of the library"),
    ('[[vehicles]]\ndirection = "sideways"\n', "vehicles.1.direction: 'sideways' is not one "
                                               "of forward, oncoming"),
    ('[vehicle]\nm_a = 1000.0\n[[vehicles]]\nmodel = "half_car"\n', "[vehicle]: not used with "
                                                                   "[[vehicles]]"),
    ('[[vehicles]]\nmodel = "quarter_car"\nm_s = 3.0\n', "vehicles.1.m_s: unknown parameter"),
])
def test_bad_traffic_files_exit_2_and_write_nothing(tmp_path, capsys, text, message):
    path = tmp_path / "traffic.toml"
    path.write_text(text)
    out = tmp_path / "run.csv"
    assert main(["simulate", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()


def test_set_reaches_vehicles_by_index():
    s = params.load(None, ["vehicles.1.model=quarter_car", "vehicles.2.model=truck_3axle",
                           "vehicles.2.gap=15", "vehicles.2.speed_kmh=65"])
    assert [v.model for v in s.vehicles] == ["quarter_car", "truck_3axle"]
    assert s.vehicles[1].gap == 15.0 and s.vehicles[1].speed_kmh == 65.0
    with pytest.raises(InputError, match="vehicles.4.speed_kmh: the scenario has 2 vehicles"):
        params.load(None, ["vehicles.1.model=quarter_car", "vehicles.2.model=half_car",
                           "vehicles.4.speed_kmh=50"])
    # the TOML round-trips, and a single-vehicle scenario's TOML has no [[vehicles]]
    import tomllib

    assert params.from_dict(tomllib.loads(params.dumps(s))) == s
    assert "[[vehicles]]" not in params.dumps(params.Scenario())


# --- the command line: a convoy of two trucks and an oncoming car --------------------------

CONVOY = """[bridge]
spans = [30.0, 40.0, 30.0]

[[vehicles]]
model = "truck_3axle"
speed_kmh = 60.0

[[vehicles]]
model = "truck_3axle"
speed_kmh = 60.0
gap = 20.0

[[vehicles]]
model = "half_car"
speed_kmh = 90.0
direction = "oncoming"
arrival = 1.0

[road]
class = "B"
"""


def test_convoy_and_oncoming_car_through_simulate_and_sweep(tmp_path, capsys):
    """The issue's done-criterion: two trucks in convoy and an oncoming car on a continuous
    bridge over a class B road, through `vbi simulate` (summary per vehicle, histories,
    plot) and `vbi sweep` (two cases over the gap); the sweep's row of the TOML's gap
    equals the simulated run's metrics."""
    import pandas as pd

    path = tmp_path / "convoy.toml"
    path.write_text(CONVOY)
    out, figure = tmp_path / "convoy.csv", tmp_path / "convoy.png"
    assert main(["simulate", str(path), "--out", str(out), "--plot", str(figure)]) == 0
    text = capsys.readouterr().out
    for line in ("traffic: 3 vehicles", "vehicle 1: rigid 3-axle truck",
                 "vehicle 2: rigid 3-axle truck", "vehicle 3:", "oncoming",
                 "with every vehicle on it:"):
        assert line in text
    assert figure.stat().st_size > 10_000
    run = vbi.Result.load(out)
    # truck 2 starts the gap behind truck 1's rear axle: b1 + b2 + s2 / 2 behind its front
    assert run["v2.x_front"][0] == pytest.approx(-20.0 - (2.375 + 2.375 + 1.3 / 2), abs=1e-9)
    study = tmp_path / "study.toml"
    study.write_text(CONVOY + '\n[axes]\n"vehicles.2.gap" = [20.0, 40.0]\n')
    table_path = tmp_path / "table.csv"
    assert main(["sweep", str(study), "--out", str(table_path), "--quiet"]) == 0
    table = pd.read_csv(table_path)
    assert list(table["vehicles.2.gap [m]"]) == [20.0, 40.0]
    for o, x in enumerate(("x15", "x50", "x85"), start=1):
        assert table[f"deflection_{o}_peak [m]"][0] == pytest.approx(
            np.abs(run[f"deflection_{x}"]).max(), rel=1e-12)
    assert table["v3.y_s1_ddot_peak [m/s^2]"][0] == pytest.approx(
        np.abs(run["v3.y_s1_ddot"]).max(), rel=1e-12)
    # a longer gap: the second truck arrives later, so the bridge's record differs
    assert table["deflection_2_peak [m]"][1] != table["deflection_2_peak [m]"][0]


def test_config_prints_a_two_vehicle_example_that_runs(tmp_path, capsys):
    assert main(["config", "--traffic"]) == 0
    text = capsys.readouterr().out
    assert text.count("[[vehicles]]") == 2 and 'direction = "oncoming"' in text
    path = tmp_path / "example.toml"
    path.write_text(text)
    s = params.load(path)
    assert [v.model for v in s.vehicles] == ["truck_3axle", "half_car"]


# --- random traffic: a Poisson stream ------------------------------------------------------

def stream(**traffic):
    s = params.Scenario()
    for key, value in traffic.items():
        params.set_field(s, f"traffic.{key}", value)
    return s.validate()


def test_the_poisson_stream_has_its_flow_mix_speeds_and_directions():
    """10 seeded streams of 150 veh/h over an hour (about 1500 vehicles): the headways are
    min_headway plus an exponential (mean 3600 / flow = 24 s; the interval cut by the end
    of the hour is missing, a bias of about 24^2 / 3600 s, far below the tolerance), the
    models and directions follow their shares and the speeds their normal law cut at
    +-2 sd; each statistic within 4 standard errors."""
    from vbi.traffic import stream_vehicles

    headways, models, oncoming, speeds = [], [], [], []
    for seed in range(10):
        s = stream_vehicles(stream(flow=150.0, duration=3600.0, seed=seed, min_headway=0.5,
                                   mix={"half_car": 0.7, "truck_3axle": 0.3}, oncoming=0.25,
                                   speed_kmh=80.0, speed_sd_kmh=5.0))
        arrivals = [v.arrival for v in s.vehicles]
        assert arrivals == sorted(arrivals) and arrivals[-1] < 3600.0
        headways += list(np.diff(arrivals))
        models += [v.model == "truck_3axle" for v in s.vehicles]
        oncoming += [v.direction == "oncoming" for v in s.vehicles]
        speeds += [v.speed_kmh for v in s.vehicles]
    headways, speeds = np.array(headways), np.array(speeds)
    assert headways.min() >= 0.5
    mean, n = 3600.0 / 150.0, headways.size
    assert abs(headways.mean() - mean) <= 4 * (mean - 0.5) / math.sqrt(n)
    for share, drawn in ((0.3, models), (0.25, oncoming)):
        assert abs(np.mean(drawn) - share) <= 4 * math.sqrt(share * (1 - share) / len(drawn))
    assert 70.0 <= speeds.min() and speeds.max() <= 90.0
    assert abs(speeds.mean() - 80.0) <= 4 * 5.0 / math.sqrt(speeds.size)
    # the same seed gives the same stream
    one = stream_vehicles(stream(flow=900.0, duration=30.0, seed=7))
    two = stream_vehicles(stream(flow=900.0, duration=30.0, seed=7))
    assert one == two


@pytest.mark.parametrize("traffic,message", [
    (dict(flow=4000.0), "traffic.flow: 4000 veh/h is one vehicle every 0.9 s, no more than "
                        "traffic.min_headway = 1 s allows"),
    (dict(flow=3000.0, duration=600.0), "traffic.duration: 600 s at 3000 veh/h brings about "
                                        "500 vehicles"),
    (dict(flow=100.0, mix={"bus": 1.0}), "traffic.mix: 'bus' is not a model of the library"),
    (dict(flow=1000.0, speed_kmh=10.0, mix={"truck_3axle": 1.0}),
     "traffic.min_headway: 1 s at 10 km/h (the slowest speed drawn) is 2.78 m, less than a "
     "truck_3axle (5.4 m"),
    (dict(flow=100.0, mix={"half_car": -1.0}), "traffic.mix.half_car: -1.0 is not allowed"),
])
def test_bad_streams_are_refused_in_one_line(traffic, message):
    from vbi.traffic import stream_vehicles

    with pytest.raises(InputError) as caught:
        stream_vehicles(stream(**traffic))
    assert str(caught.value).startswith(message), str(caught.value)


def test_a_stream_and_vehicles_together_are_refused():
    with pytest.raises(InputError, match=r"traffic.flow: 600.0 veh/h draws the vehicles, but "
                                         r"\[\[vehicles\]\] lists them too"):
        params.load(None, ["traffic.flow=600", "vehicles.1.model=half_car"])


def test_sweep_over_the_flow_of_a_stream(tmp_path):
    """Two flows of one seeded stream: the table's counts and bridge metrics are those of
    the single runs of the same scenarios."""
    import pandas as pd

    path = tmp_path / "study.toml"
    path.write_text('[traffic]\nflow = 600.0\nduration = 8.0\nmix = {half_car = 0.5, '
                    'quarter_car = 0.5}\noncoming = 0.5\nseed = 3\n\n[road]\nclass = "A"\n\n'
                    '[axes]\n"traffic.flow" = [600.0, 1500.0]\n')
    out = tmp_path / "table.csv"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    table = pd.read_csv(out)
    for row, flow in enumerate((600.0, 1500.0)):
        s = params.load(None, ["traffic.flow=" + str(flow), "traffic.duration=8",
                               "traffic.mix={half_car = 0.5, quarter_car = 0.5}",
                               "traffic.oncoming=0.5", "traffic.seed=3", "road.class=A"])
        traffic = Traffic(s)
        result = traffic.run()
        assert table["vehicles [-]"][row] == len(traffic.crossings)
        assert table["deflection_1_peak [m]"][row] == pytest.approx(
            np.abs(result["deflection_x50"]).max(), rel=1e-12)
    assert table["vehicles [-]"][1] > table["vehicles [-]"][0]


def test_sweep_over_the_mix_of_a_stream(tmp_path):
    """traffic.mix as an axis (tables as values, in the table as their TOML text): the
    seeded stream with trucks in its mix loads the bridge more than the cars alone, and
    each row equals the single run of its scenario."""
    import pandas as pd

    path = tmp_path / "study.toml"
    path.write_text('[traffic]\nflow = 900.0\nduration = 8.0\n\n[road]\nclass = "A"\n\n'
                    '[axes]\n"traffic.mix" = [{half_car = 1.0}, {half_car = 0.5, '
                    'truck_3axle = 0.5}]\n')
    out = tmp_path / "table.parquet"
    assert main(["sweep", str(path), "--out", str(out), "--quiet"]) == 0
    table = pd.read_parquet(out)
    assert list(table["traffic.mix [-]"]) == ["{half_car = 1.0}",
                                              "{half_car = 0.5, truck_3axle = 0.5}"]
    s = params.load(None, ["traffic.flow=900", "traffic.duration=8", "road.class=A",
                           "traffic.mix={half_car = 0.5, truck_3axle = 0.5}"])
    result = vbi.simulate(s)
    assert table["deflection_1_static_peak [m]"][1] == pytest.approx(
        np.abs(result["static_deflection_x50"]).max(), rel=1e-12)
    assert table["deflection_1_static_peak [m]"][1] > 2 * table["deflection_1_static_peak [m]"][0]


# --- one vehicle in the traffic kernel = its own kernel ------------------------------

BRIDGES = {"analytic": {}, "FE": {"bridge.method": "fe"}}


def single_run(crossing):
    kernel = crossing.kernel
    n = crossing.initial_state().size
    states = np.zeros((crossing.time.size, n))
    accelerations = np.zeros((crossing.time.size, n // 2))
    outputs = np.zeros((crossing.time.size, len(kernel.OUTPUT_NAMES)))
    # kernel.rk4 as Crossing.run calls it (bonded tyres: its fused loop alone is compiled)
    failed = rk4(kernel, crossing.time, crossing.initial_state(), crossing.params,
                 crossing.bridge_array, crossing.road, crossing.state_limits(), False,
                 np.ones(kernel.N_CONTACTS), np.full((1, 4), np.nan), states, accelerations,
                 outputs)
    assert failed == -1
    return states, accelerations, outputs


def traffic_run(crossing, direction=1, road=None):
    kernel = crossing.kernel
    module = traffic.MODULES.index(kernel.__name__.rsplit(".", 1)[1])
    layout = np.array([[module, 0, 0, 0, direction]], dtype=np.int64)
    road = crossing.road if road is None else road
    n = crossing.initial_state().size
    states = np.zeros((crossing.time.size, n))
    accelerations = np.zeros((crossing.time.size, n // 2))
    outputs = np.zeros((crossing.time.size, len(kernel.OUTPUT_NAMES)))
    params = crossing.params[None, :].copy()
    failed = traffic.rk4(crossing.time, crossing.initial_state(), layout, params,
                         traffic.vehicle_constants(layout, params), road,
                         np.array([0, road.size]),
                         np.array(crossing.offsets), crossing.bridge_array,
                         crossing.state_limits(), states, accelerations, outputs)
    assert failed == -1
    return states, accelerations, outputs


def relative(a, b):
    scale = np.maximum(np.abs(b).max(axis=0), 1e-300)
    return float((np.abs(a - b) / scale).max())


@pytest.mark.parametrize("bridge", BRIDGES)
@pytest.mark.parametrize("module", traffic.MODULES)
def test_one_vehicle_in_the_traffic_kernel_is_its_own_kernel(module, bridge):
    surface = "partial" if module.endswith("_partial") else "total"
    model = module.removesuffix("_partial")
    scenario = Scenario().replace(**{"vehicle.model": model, "road.class": "C",
                                     "run.surface_velocity": surface, "bridge.modes": 4,
                                     "run.dt": 1e-3, **BRIDGES[bridge]})
    crossing = Crossing(scenario)
    for got, want in zip(traffic_run(crossing), single_run(crossing), strict=True):
        assert relative(got, want) <= 1e-12


def test_an_oncoming_vehicle_is_the_mirror_of_a_forward_one():
    """On a symmetric bridge, the vehicle coming from x = L reading the mirrored road sees
    the same beam as the forward one: odd modes keep their sign, even modes flip."""
    scenario = Scenario().replace(**{"road.class": "B", "bridge.modes": 4, "run.dt": 1e-3})
    crossing = Crossing(scenario)
    forward = traffic_run(crossing, 1)
    oncoming = traffic_run(crossing, -1)
    nv = crossing.kernel.N_VEHICLE
    nq = nv + 4
    sign = np.ones(2 * nq)
    for j in range(4):  # phi_j(L - x) = (-1)^(j + 1) phi_j(x)
        sign[nv + j] = sign[nq + nv + j] = (-1.0) ** j
    assert relative(oncoming[0] * sign, forward[0]) <= 1e-12
    assert relative(oncoming[2], forward[2]) <= 1e-12
