"""The batched path (vbi.batch: crossing_metrics per case on threads; the kernels' rk4_batch)
against the single-case path and closed forms."""

import numba
import numpy as np
import pytest

from vbi import batch, comfort
from vbi.crossing import Crossing
from vbi.errors import InputError, SimulationError
from vbi.params import Scenario
from vbi.summary import sampling_rate

#: the comfort channels of `vbi simulate`'s summary (ISO 2631-1 Table A.2 weightings)
CHANNELS = (("y_s1_ddot", "Wk"), ("y_s2_ddot", "Wk"), ("y_a_ddot", "Wk"), ("theta_ddot", "We"))
#: the static axle loads of eq. (3) for the paper's vehicle (paper notes, worked by hand)
STATIC_AXLE_LOADS_N = (11608.14, 9698.69)

SCENARIOS = [
    Scenario(),
    Scenario().replace(**{"road.class": "C", "road.seed": 11, "vehicle.speed_kmh": 108.0}),
    Scenario().replace(**{"bridge.modes": 8, "bridge.EI": 4e9, "road.class": "B",
                          "run.approach": 5.0, "run.run_out": 3.0}),
    Scenario().replace(**{"vehicle.acceleration": 1.5, "vehicle.speed_kmh": 50.0,
                          "road.class": "D", "run.surface_velocity": "partial"}),
    # the rear axle enters the bridge at step 256, a window boundary of crossing_metrics
    Scenario().replace(**{"vehicle.speed_kmh": 42.09}),
    # shorter than one window of crossing_metrics (WINDOW_STEPS rows)
    Scenario().replace(**{"bridge.L": 4.0, "bridge.modes": 1, "vehicle.speed_kmh": 108.0,
                          "road.class": "B"}),
]


def reference_metrics(crossing):
    """The metrics of a single run, from its Result histories with numpy and vbi.comfort."""
    result = crossing.run()
    fs = (result.time.size - 1) / result.time[-1]
    out = {}
    for dof in crossing.kernel.VEHICLE_DOFS:
        a = result[f"{dof}_ddot"]
        out[f"{dof}_ddot_peak"] = np.abs(a).max()
        out[f"{dof}_ddot_rms"] = np.sqrt(np.mean(a**2))
    for column, weighting in CHANNELS:
        a = result[column]
        if result.time[-1] >= 1.0:  # comfort_metrics needs 1 s for its MTVV
            iso = comfort.comfort_metrics(a, fs, weighting)
            a_w, vdv = iso.a_w, iso.vdv
        else:
            weighted = comfort.weight(a, fs, weighting)
            a_w, vdv = np.sqrt(np.mean(weighted**2)), (np.sum(weighted**4) / fs) ** 0.25
        out[f"{column}_a_w_{weighting}"], out[f"{column}_vdv_{weighting}"] = a_w, vdv
    for force in ("tyre_force_1", "tyre_force_2"):
        out[f"{force}_min"] = result[force].min()
    first = f"deflection_x{result.meta['bridge_outputs_m'][0]:g}"
    out["deflection_1_peak"] = np.abs(result[first]).max()
    return out


@pytest.fixture(scope="module")
def crossings():
    return [Crossing(s) for s in SCENARIOS]


def test_batched_cases_equal_single_crossing_runs_to_1e_12(crossings):
    kernels = {c.kernel.__name__ for c in crossings}
    assert kernels == {"vbi.generated.half_car", "vbi.generated.half_car_partial"}
    table = batch.run(crossings)
    window = crossings[0].kernel.WINDOW_STEPS
    assert crossings[-1].time.size - 1 < window
    assert crossings[-2].time[window] == crossings[-2].nodes[1]
    for i, crossing in enumerate(crossings):
        for name, expected in reference_metrics(crossing).items():
            column = next(c for c in table if c.startswith(name + " ["))
            assert table[column][i] == pytest.approx(expected, rel=1e-12, abs=0), (i, name)
        lift = crossing.run()["contact_loss"].any()
        assert table["lift_off [-]"][i] == lift


def test_weighted_a_w_equals_comfort_metrics_of_the_same_history(crossings):
    crossing = crossings[1]  # class C road at 108 km/h
    table = batch.run([crossing], groups=("comfort",))
    result = crossing.run()
    fs = sampling_rate(crossing.time)
    assert fs == pytest.approx(1 / crossing.scenario.run.dt, rel=2e-3)
    for column, weighting in CHANNELS:
        iso = comfort.comfort_metrics(result[column], fs, weighting)
        unit = "rad" if column == "theta_ddot" else "m"
        assert table[f"{column}_a_w_{weighting} [{unit}/s^2]"][0] == pytest.approx(
            iso.a_w, rel=1e-12)
        assert table[f"{column}_vdv_{weighting} [{unit}/s^1.75]"][0] == pytest.approx(
            iso.vdv, rel=1e-12)
        assert iso.a_w > 0.1  # a rough road: the metric is not trivially zero
    assert len(table) == 2 * len(CHANNELS)


def test_metrics_do_not_depend_on_chunk_order_or_threads(crossings):
    previous = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        alone = [batch.run([c]) for c in crossings]
        numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
        together = batch.run(crossings[::-1])
    finally:
        numba.set_num_threads(previous)
    n = len(crossings)
    for i in range(n):
        for column, values in alone[i].items():
            assert values[0] == together[column][n - 1 - i], (i, column)  # bit for bit


def test_rk4_batch_equals_the_threaded_path_bit_for_bit(crossings):
    """The generated rk4_batch (one numba prange call, for people importing the kernels)
    gives the metrics and failures of vbi.batch.integrate (crossing_metrics per case on
    threads), bit for bit: the total-reading cases (sine bridge, one to eight modes, one
    window and several)."""
    kernel = crossings[0].kernel
    same = [c for c in crossings if c.kernel is kernel]
    assert len(same) == 5
    threaded = batch.pack(same)
    batch.integrate(kernel, threaded)
    parallel = batch.pack(same)
    kernel.rk4_batch(*parallel)
    np.testing.assert_array_equal(parallel[-1], threaded[-1])
    np.testing.assert_array_equal(parallel[-2], threaded[-2])
    assert (threaded[-1] == -1).all() and np.isfinite(threaded[-2]).all()


def influence_midspan(xi, L, EI):
    """Midspan deflection of a simply supported beam under a unit load at xi (m/N)."""
    a = np.minimum(xi, L - xi)
    return np.where((xi > 0) & (xi < L), a * (3 * L**2 - 4 * a**2) / (48 * EI), 0.0)


def test_static_peak_deflection_matches_the_euler_bernoulli_influence_line():
    scenario = Scenario().replace(**{"bridge.modes": 16, "road.class": "smooth"})
    crossing = Crossing(scenario)
    table = batch.run([crossing], groups=("deflection",))
    L, EI = scenario.bridge.L, scenario.bridge.EI
    v = scenario.vehicle
    front = np.linspace(0, L + v.b1 + v.b2, 200001)
    p1, p2 = STATIC_AXLE_LOADS_N
    static = (p1 * influence_midspan(front, L, EI)
              + p2 * influence_midspan(front - v.b1 - v.b2, L, EI))
    # 16 sine modes: the truncated series is within 1e-5 of the closed form at midspan
    assert table["deflection_1_static_peak [m]"][0] == pytest.approx(static.max(),
                                                                           rel=1e-4)
    # and it is the single run's definition (numpy, on the same grid), to rounding
    single = np.abs(crossing.static_response()[:, 0]).max()
    assert table["deflection_1_static_peak [m]"][0] == pytest.approx(single, rel=1e-12)


def test_daf_tends_to_one_for_a_slow_crossing_of_a_stiff_bridge():
    # f1 = 0.70 Hz, v = 1 m/s: speed parameter v / (2 f1 L) = 0.007, quasi-static
    slow = Scenario().replace(**{"bridge.EI": 4e11, "road.class": "smooth",
                                 "vehicle.speed_kmh": 3.6})
    fast = slow.replace(**{"vehicle.speed_kmh": 120.0})
    table = batch.run([Crossing(slow), Crossing(fast)], groups=("deflection",))
    assert table["daf_1 [-]"][0] == pytest.approx(1.0, abs=0.01)
    assert table["daf_1 [-]"][1] > 1.02  # and dynamic amplification at speed


def test_non_finite_state_raises_simulation_error(crossings):
    crossing = crossings[0]
    arguments = list(batch.pack([crossing]))
    arguments[2] = arguments[2].copy()
    arguments[2][0] = np.nan  # initial body displacement
    with pytest.raises(SimulationError, match="non-finite at step 1"):
        batch.integrate(crossing.kernel, arguments)
    assert np.isnan(arguments[-2]).all()


def _same_crossing(a, b):
    """Every array and number a Crossing hands to its kernel, equal bit for bit."""
    for name in ("params", "bridge_array", "probes", "road", "time"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert (a.u0, a.speed, a.accel, a.t_end, a.offsets) == (b.u0, b.speed, b.accel, b.t_end,
                                                          b.offsets)


@pytest.mark.parametrize("seed", [2, 12345, 2**53 - 1])
def test_a_realisation_from_its_configuration_equals_a_crossing_built_in_full(seed):
    base = SCENARIOS[1]
    template = Crossing(base)
    scenario = base.replace(**{"road.seed": seed})
    shared, full = template.with_road_seed(scenario), Crossing(scenario)
    _same_crossing(shared, full)
    assert not np.array_equal(shared.road, template.road)  # its own road, not the template's
    assert shared.bridge is template.bridge and shared.scenario is scenario
    a, b = shared.run(), full.run()
    for column in ("y_s1_ddot", "tyre_force_2", "q_1", "road_1", "deflection_x50"):
        np.testing.assert_array_equal(a[column], b[column], err_msg=column)
    np.testing.assert_array_equal(template.run()["y_s1_ddot"], Crossing(base).run()["y_s1_ddot"])


def test_initial_state_is_static_equilibrium_on_its_own_road_from_one_shared_matrix():
    """The initial state solves K q = -f(0) with K read once per configuration on a smooth
    road (shared by the realisations) and f on the case's road: the vehicle's accelerations
    there vanish (to rounding of the static loads), K is the matrix read on the rough road
    to rounding, and the realisations' K is the template's own array."""
    base = SCENARIOS[1].replace(**{"road.class": "E"})
    template = Crossing(base)
    rough = template.with_road_seed(base.replace(**{"road.seed": 77}))
    assert rough.rest_stiffness() is template.rest_stiffness()
    nv = template.kernel.N_VEHICLE
    alone = np.zeros(template.kernel.HEADER)
    alone[0] = template.bridge.length
    for crossing in (template, rough):
        state = crossing.initial_state()
        assert np.abs(state[:nv]).max() > 1e-4  # the road at x = -approach lifts the tyres
        A, f = crossing.system_matrix(0.0, bridge=alone, n_modes=0)
        np.testing.assert_allclose(A[nv:, :nv], crossing.rest_stiffness(), rtol=1e-12,
                                   atol=1e-12 * np.abs(A[nv:, :nv]).max())
        accelerations = A[nv:, :nv] @ state[:nv] + f[nv:]
        assert np.abs(accelerations).max() < 1e-12 * np.abs(f[nv:]).max() + 1e-9


def test_initial_states_are_shared_exactly_where_the_vehicle_and_road_table_are_equal(
        monkeypatch):
    """Crossings of equal vehicle parameters on equal road tables (a study's bridge axes on
    common roads) share one initial state, computed once: bit for bit the state each
    computes alone; another class, seed or vehicle parameter computes its own; a road whose
    table is not shared (smooth) is never kept."""
    from vbi import crossing as crossing_module

    base = SCENARIOS[0].replace(**{"road.class": "C", "road.seed": 41})
    variants = {"EI": {"bridge.EI": 4e8}, "modes": {"bridge.modes": 2},
                "class": {"road.class": "D"}, "seed": {"road.seed": 42},
                "mass": {"vehicle.m_a": 1500.0}, "smooth": {"road.class": "smooth"}}
    crossings = {"base": Crossing(base)} | {name: Crossing(base.replace(**o))
                                            for name, o in variants.items()}
    alone = {}
    for name, c in crossings.items():
        crossing_module._INITIAL_STATES.clear()
        alone[name] = c.initial_state()
    crossing_module._INITIAL_STATES.clear()
    computed = []
    original = Crossing.system_matrix
    monkeypatch.setattr(Crossing, "system_matrix",
                        lambda self, *a, **k: computed.append(1) or original(self, *a, **k))
    for name in ["base", "EI", "modes", "class", "seed", "mass", "smooth", "EI", "base"]:
        state = crossings[name].initial_state()
        assert state.dtype == alone[name].dtype and np.array_equal(state, alone[name]), name
        state[:] = 7.0  # the caller's own array: the kept state is unchanged
    # base, class, seed, mass and smooth computed; EI and modes share base's (twice each)
    assert len(computed) == 5
    assert not np.array_equal(alone["class"], alone["base"])
    assert alone["modes"].size == alone["base"].size - 4  # 2 modes fewer, the vehicle's alike


def test_prepare_by_configuration_equals_prepare_one_by_one():
    """batch.prepare with configuration keys (realisations share their configuration's
    bridge, grid and checks) gives the Crossings of preparing each case in full, and the
    same metrics."""
    scenarios = [SCENARIOS[0].replace(**{"road.seed": s, "road.class": c})
                 for c in ("A", "D") for s in (1, 2, 3)]
    keys = [c for c in ("A", "D") for _ in range(3)]
    shared = batch.prepare(scenarios, threads=2, configurations=keys)
    alone = batch.prepare(scenarios)
    for a, b in zip(shared, alone, strict=True):
        _same_crossing(a, b)
    one, other = batch.run(shared), batch.run(alone)
    for column in one:
        np.testing.assert_array_equal(one[column], other[column], err_msg=column)


def test_templates_kept_across_calls_give_the_crossings_prepared_in_full(monkeypatch):
    """batch.prepare's templates (a sweep's chunks): a configuration met in an earlier call
    is not prepared again, its realisations equal those prepared in full; the
    TEMPLATES_KEPT most recently used are kept."""
    monkeypatch.setattr(batch, "TEMPLATES_KEPT", 2)
    made = []
    prepared = batch._prepared
    monkeypatch.setattr(batch, "_prepared", lambda s: made.append(s) or prepared(s))
    classes = ("A", "D", "E")
    scenario = {(c, seed): SCENARIOS[0].replace(**{"road.seed": seed, "road.class": c})
                for c in classes for seed in (1, 2, 3, 4)}
    templates = {}
    calls = [[("A", 1), ("A", 2), ("D", 1)], [("D", 2), ("A", 3)], [("E", 1), ("D", 3)],
             [("A", 4)]]
    in_full, kept = [], []
    for call in calls:
        made.clear()
        crossings = batch.prepare([scenario[c] for c in call],
                                  configurations=[c for c, _ in call], templates=templates)
        in_full.append([(s.road.class_, s.road.seed) for s in made])
        kept.append(list(templates))
        for crossing, case in zip(crossings, call, strict=True):
            full = Crossing(scenario[case])
            _same_crossing(crossing, full)
            np.testing.assert_array_equal(crossing.initial_state(), full.initial_state())
            np.testing.assert_array_equal(crossing.state_limits(), full.state_limits())
    # the second call reuses A and D; the third makes E and drops A (least recently used)
    assert in_full == [[("A", 1), ("D", 1)], [], [("E", 1)], [("A", 4)]]
    assert kept == [["A", "D"], ["D", "A"], ["E", "D"], ["D", "A"]]


def test_a_bad_seed_is_refused_for_a_realisation_as_for_a_crossing():
    template = Crossing(SCENARIOS[0])
    scenario = SCENARIOS[0].replace()
    scenario.road.seed = -1  # past replace's checks, as a hand-made scenario may be
    with pytest.raises(InputError, match="road.seed"):
        template.with_road_seed(scenario)


def per_step_static_peaks(case):
    """The peak static deflection at each output point as crossing_metrics computed it
    step by step before it skipped the contacts off the bridge: shape_at at every
    contact, times its flag, every mode's load summed over all contacts (Python floats:
    the same IEEE operations in the same order)."""
    kernel = case.module
    n = case.state0.size
    n_modes = n // 2 - kernel.N_VEHICLE
    contacts = kernel.N_CONTACTS
    smooth = np.zeros(6)
    smooth[1] = 1.0
    static = np.empty(len(kernel.OUTPUT_NAMES))
    kernel.outputs(0.0, np.zeros(n), case.params, case.bridge, smooth, np.zeros(contacts),
                   np.ones(contacts), static)
    probes = case.probes.reshape(-1, n_modes)
    omega2 = case.bridge[kernel.HEADER:kernel.HEADER + n_modes]
    phi, dphi = np.empty(n_modes), np.empty(n_modes)
    peaks = [0.0] * len(probes)
    for t in case.time:
        rows = []
        for k in range(contacts):
            xi = kernel.contact_position(t, case.params, k)
            on = 1.0 if 0.0 < xi < case.bridge[0] else 0.0
            kernel.shape_at(xi, case.bridge, phi, dphi)
            rows.append([float(p) * on for p in phi])
        for o, probe in enumerate(probes):
            y = 0.0
            for j in range(n_modes):
                load = 0.0
                for k in range(contacts):
                    load += float(static[k]) * rows[k][j]
                y -= float(probe[j]) * load / float(omega2[j])
            peaks[o] = max(peaks[o], abs(y))
    return peaks


@pytest.mark.parametrize("overrides", [
    {},  # sine modes, the approach and run-out off the bridge
    {"bridge.spans": [30.0, 40.0, 30.0], "road.class": "B"},  # table modes, 3 output points
    {"bridge.L": 4.0, "bridge.modes": 1, "vehicle.speed_kmh": 108.0},  # under one window
])
def test_static_peak_is_the_per_step_sum_over_all_contacts_bit_for_bit(overrides):
    case = batch.Case.of(Crossing(Scenario().replace(**overrides)))
    kernel = case.module
    packed = batch.pack([case])
    metrics = batch.integrate(kernel, packed)[0]
    names = kernel.batch_metric_names(batch._weighted(kernel), case.n_probes)
    expected = per_step_static_peaks(case)
    assert len(expected) == case.n_probes
    for o, value in enumerate(expected, start=1):
        assert value > 0.0
        assert metrics[names.index(f"deflection_{o}_static_peak")] == value, o


def test_cases_of_one_configuration_share_their_static_peaks_bit_for_bit():
    """vbi.batch computes the static deflection peaks (kernel.static_peaks: grid, parameters,
    bridge and output points alone) once per configuration: road realisations and classes
    of one configuration take their first case's; another EI or speed its own. Each equals
    the case's own peaks, computed alone (with_static True), bit for bit; rk4_batch (every
    case its own) gives the same metrics; and a grid that differs inside alone is not
    shared."""
    base = Scenario().replace(**{"bridge.outputs": [12.5, 25.0]})
    template = Crossing(base)
    softer = Crossing(base.replace(**{"bridge.EI": 4e9}))
    crossings = [template,
                 template.with_road_seed(base.replace(**{"road.seed": 5})),
                 Crossing(base.replace(**{"road.class": "C"})),
                 softer,
                 Crossing(base.replace(**{"vehicle.speed_kmh": 54.0})),
                 softer.with_road_seed(base.replace(**{"bridge.EI": 4e9, "road.seed": 9}))]
    packed = batch.pack(crossings)
    kernel = template.kernel
    np.testing.assert_array_equal(batch._static_representatives(kernel, packed),
                                  [0, 0, 0, 3, 4, 3])
    shared = batch.integrate(kernel, packed)
    names = kernel.batch_metric_names(batch._weighted(kernel), 2)
    static = [names.index(f"deflection_{o}_static_peak") for o in (1, 2)]
    for i, crossing in enumerate(crossings):
        alone = batch.integrate(kernel, batch.pack([crossing]))[0]
        np.testing.assert_array_equal(shared[i], alone)
    # y_static = sum of F phi phi / omega^2, omega^2 proportional to EI: the peaks scale as 1/EI
    assert shared[0, static[0]] > 0
    np.testing.assert_allclose(shared[3, static] / shared[0, static], base.bridge.EI / 4e9,
                               rtol=1e-12)
    assert shared[4, static[0]] != shared[0, static[0]]  # another speed: another grid
    parallel = batch.pack(crossings)
    kernel.rk4_batch(*parallel)
    np.testing.assert_array_equal(parallel[-2], shared)
    # the same ends and length, one time inside moved: computed on its own
    doctored = list(batch.pack(crossings[:2]))
    times = doctored[0].copy()
    times[doctored[1][1] + 100] += 1e-9
    doctored[0] = times
    np.testing.assert_array_equal(batch._static_representatives(kernel, doctored), [0, 1])
