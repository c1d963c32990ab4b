"""Several crossings in one kernel call (the generated rk4_bonded_cases: CASES cases, one
per lane of a vector): each case's histories and metrics are the single-case kernel's bit
for bit, on sine and tabulated (FE) bridges, for models of one, two and three contacts;
vbi.batch groups only the cases that can share a call and falls back to one by one when a
case of a group fails."""

import numpy as np
import pytest

from vbi import batch
from vbi.crossing import Crossing
from vbi.errors import SimulationError
from vbi.params import Scenario


def _lanes_of(crossings):
    """The arguments of rk4_bonded_cases for CASES crossings of one configuration."""
    cases = batch.cases_of(crossings)
    return (cases[0].time, np.array([c.state0 for c in cases]),
            np.array([c.params for c in cases]), np.array([c.bridge for c in cases]),
            np.stack([c.road for c in cases], axis=1), np.array([c.limits for c in cases]))


# Four cases each: the road (class, seed), the bridge's stiffness and the vehicle's masses
# and springs differ from lane to lane; the motion, the contacts' offsets and the mode
# shapes are shared (the FE modes of another EI differ in their last bits: not grouped).
VARIANTS = {
    "half car, sine bridge, 4 modes": (Scenario(), [
        {"road.class": "A", "road.seed": 1},
        {"road.class": "C", "road.seed": 1, "bridge.EI": 4e9},
        {"road.class": "E", "road.seed": 2, "vehicle.m_a": 1100.0, "vehicle.k_s1": 9e3},
        {"road.class": "B", "road.seed": 3, "bridge.EI": 4e11, "vehicle.c2": 2000.0}]),
    # 5 modes: a padded block of zero modes
    "half car, FE bridge of two spans, 5 modes": (
        Scenario().replace(**{"bridge.spans": [30.0, 40.0], "bridge.modes": 5,
                              "vehicle.speed_kmh": 90.0}), [
            {"road.class": "B"}, {"road.class": "D", "road.seed": 7},
            {"road.class": "C", "road.seed": 11, "vehicle.k_t2": 4e5},
            {"road.class": "A", "road.seed": 12, "vehicle.m_t1": 150.0}]),
    "quarter car": (Scenario().replace(**{"vehicle.model": "quarter_car"}), [
        {"road.class": "C"}, {"road.class": "D", "road.seed": 4},
        {"road.class": "C", "road.seed": 5, "vehicle.k_s": 3e4},
        {"road.class": "B", "bridge.EI": 4e9}]),
    "three-axle truck": (Scenario().replace(**{"vehicle.model": "truck_3axle",
                                               "bridge.modes": 3}), [
        {"road.class": "B"}, {"road.class": "C", "road.seed": 9},
        {"road.class": "B", "road.seed": 6, "vehicle.m_a": 2.2e4},
        {"road.class": "A", "bridge.EI": 2e11}]),
}


@pytest.fixture(scope="module", params=list(VARIANTS))
def four(request):
    base, changes = VARIANTS[request.param]
    return [Crossing(base.replace(**change)) for change in changes]


def test_each_lane_is_the_single_case_kernel_bit_for_bit(four):
    kernel = four[0].kernel
    assert kernel.CASES == 4
    time, state0, params, bridges, road, limits = _lanes_of(four)
    assert len({bytes(r) for r in road.T}) == 4  # four different roads
    n, nq, n_out = state0.shape[1], state0.shape[1] // 2, len(kernel.OUTPUT_NAMES)
    states = np.empty((time.size, 4 * n))
    accelerations = np.empty((time.size, 4 * nq))
    outputs = np.empty((time.size, 4 * n_out))
    assert kernel.rk4_bonded_cases(time, state0, params, bridges, road, limits, states,
                                   accelerations, outputs) == -1
    for lane in range(4):
        one = (np.empty((time.size, n)), np.empty((time.size, nq)),
               np.empty((time.size, n_out)))
        assert kernel.rk4_bonded(time, state0[lane], params[lane], bridges[lane],
                                 np.ascontiguousarray(road[:, lane]), limits[lane], *one) == -1
        for got, expected in zip((states, accelerations, outputs), one, strict=True):
            np.testing.assert_array_equal(got[:, lane::4], expected)
    # the lanes differ: not one case four times
    assert len({bytes(states[:, lane::4]) for lane in range(4)}) == 4


@pytest.mark.parametrize("bound", ["vehicle rate", "mode", "NaN"])
def test_a_lane_past_its_limits_stops_the_call_where_the_single_case_kernel_stops(four,
                                                                                  bound):
    """The lanes kernel's limit check (one vector comparison per state entry, NaN counted
    as beyond): with one lane's bound on a vehicle rate, a mode or NaN, it returns the step
    that the single-case kernel returns for that lane (1 + the step after which the state
    left its limits); the other lanes alone run to the end."""
    kernel = four[0].kernel
    time, state0, params, bridges, road, limits = _lanes_of(four)
    n, nq, n_out = state0.shape[1], state0.shape[1] // 2, len(kernel.OUTPUT_NAMES)
    entry = {"vehicle rate": nq, "mode": kernel.N_VEHICLE, "NaN": n - 1}[bound]
    limits = limits.copy()
    limits[1, entry] = np.nan if bound == "NaN" else 1e-9
    steps = []
    for lane in range(4):
        one = (np.empty((time.size, n)), np.empty((time.size, nq)),
               np.empty((time.size, n_out)))
        steps.append(kernel.rk4_bonded(time, state0[lane], params[lane], bridges[lane],
                                       np.ascontiguousarray(road[:, lane]), limits[lane],
                                       *one))
    assert steps[0] == steps[2] == steps[3] == -1 and steps[1] >= 1
    together = (np.empty((time.size, 4 * n)), np.empty((time.size, 4 * nq)),
                np.empty((time.size, 4 * n_out)))
    assert kernel.rk4_bonded_cases(time, state0, params, bridges, road, limits,
                                   *together) == steps[1]


def test_metrics_of_one_call_are_each_case_alone_bit_for_bit(four):
    kernel = four[0].kernel
    packed = batch.pack(four)
    groups, alone = batch._lane_groups(kernel, packed)
    assert groups == [[0, 1, 2, 3]] and alone == []
    together = batch.integrate(kernel, packed, together=True)
    for i, crossing in enumerate(four):
        alone = batch.integrate(kernel, batch.pack([crossing]), together=False)[0]
        np.testing.assert_array_equal(together[i], alone)
    # the road tables left apart (as batch.run packs them): the same call, the same bits
    apart = batch.pack(four, roads_joined=False)
    assert isinstance(apart[9], tuple) and apart[10] is None
    assert batch._lane_groups(kernel, apart) == (groups, [])
    np.testing.assert_array_equal(batch.integrate(kernel, apart, together=True), together)
    np.testing.assert_array_equal(batch.integrate(kernel, apart, together=False), together)


def test_a_configurations_realisations_are_grouped_without_comparing_them(monkeypatch):
    """Cases made from one Crossing by with_road_seed share its grid, parameters, bridge
    array and output points in memory (batch.memory_classes: one class); batch.run groups
    them for the lanes and the static peaks comparing only each class's first case, and
    the groups, the representatives and the metrics are those found by comparing every
    case. A Crossing built anew for the same scenario is another class (other memory) and
    is still found alike by the comparison; another speed is another grid."""
    base = Scenario()
    template, softer = Crossing(base), Crossing(base.replace(**{"bridge.EI": 4e9}))
    crossings = [template, Crossing(base.replace(**{"vehicle.speed_kmh": 54.0}))]
    crossings += [template.with_road_seed(base.replace(**{"road.seed": s})) for s in (5, 6)]
    crossings += [softer.with_road_seed(base.replace(**{"bridge.EI": 4e9, "road.seed": s}))
                  for s in (7, 8, 9)]
    crossings += [Crossing(base), softer]
    cases = batch.cases_of(crossings)
    classes = batch.memory_classes(cases)
    assert len(set(classes)) == 4  # the template's; the other speed; softer's; the anew one
    assert classes[0] == classes[2] == classes[3] and classes[4] == classes[5] == classes[8]
    assert classes[7] != classes[0]
    kernel = template.kernel
    packed = batch.pack(cases, roads_joined=False)
    compared = []
    first_alike = batch._first_alike

    def counted(keys, arrays):
        compared.append(len(keys))
        return first_alike(keys, arrays)

    monkeypatch.setattr(batch, "_first_alike", counted)
    static = batch._static_representatives(kernel, packed, classes)
    groups = batch._lane_groups(kernel, packed, classes)
    assert compared == [4, 4]  # the classes' first cases only
    np.testing.assert_array_equal(static, batch._static_representatives(kernel, packed))
    np.testing.assert_array_equal(static, [0, 1, 0, 0, 4, 4, 4, 0, 4])
    assert groups == batch._lane_groups(kernel, packed)
    assert groups == ([[0, 2, 3, 4], [5, 6, 7, 8]], [1])
    np.testing.assert_array_equal(batch.integrate(kernel, packed, True, classes),
                                  batch.integrate(kernel, batch.pack(cases), True))


def test_only_cases_that_can_share_a_call_are_grouped():
    base = Scenario()
    same = [Crossing(base.replace(**{"road.class": c})) for c in "ABCDEAB"]
    faster = Crossing(base.replace(**{"vehicle.speed_kmh": 90.0}))  # another motion and grid
    longer = Crossing(base.replace(**{"bridge.L": 60.0}))  # other mode shapes
    farther = Crossing(base.replace(**{"vehicle.b1": 1.4}))  # a contact's offset
    flying = Crossing(base.replace(**{"run.contact": "unilateral"}))  # the general loop
    crossings = same[:5] + [faster, longer, farther, flying] + same[5:]
    packed = batch.pack(crossings)
    groups, alone = batch._lane_groups(same[0].kernel, packed)
    assert groups == [[0, 1, 2, 3], [4, 9, 10]]
    assert alone == [5, 6, 7, 8]
    # the same grid's ends, length and middle, one time inside moved: another grid
    times = packed[0].copy()
    times[packed[1][1] + 100] += 1e-9
    groups, alone = batch._lane_groups(same[0].kernel, (times,) + packed[1:])
    assert groups == [[0, 2, 3, 4], [9, 10]] and alone == [1, 5, 6, 7, 8]
    # a group of three is padded to four lanes; each case is still its own
    table = batch.run(crossings, together=True)
    for i in (4, 9, 10, 5, 8):
        single = batch.run([crossings[i]], together=False)
        for column, values in single.items():
            assert table[column][i] == values[0], (i, column)


def test_a_failing_case_of_a_group_is_found_one_by_one():
    """A state out of its limits in one lane: the group's cases run one by one, the others'
    metrics are their own, and the error names the failing case and its step as the
    single-case path does."""
    crossings = [Crossing(Scenario().replace(**{"road.class": c})) for c in "ABCD"]
    packed = batch.pack(crossings)
    kernel = crossings[0].kernel
    n = packed[3][1] - packed[3][0]  # state size
    tight = packed[11].copy()
    tight[2 * n:3 * n] = 1e-6  # case 2: any motion leaves the limits
    packed = packed[:11] + (tight,) + packed[12:]
    alone = [batch.pack([c]) for c in crossings]
    alone[2] = alone[2][:11] + (tight[2 * n:3 * n].copy(),) + alone[2][12:]
    with pytest.raises(SimulationError) as grouped:
        batch.integrate(kernel, packed, together=True)
    with pytest.raises(SimulationError) as single:
        batch.integrate(kernel, alone[2])
    assert grouped.value.case == 2
    assert str(grouped.value).split(":")[1] == str(single.value).split(":")[1]
    metrics = packed[-2]
    for i in (0, 1, 3):
        np.testing.assert_array_equal(metrics[i], batch.integrate(kernel, alone[i])[0])
    assert np.isnan(metrics[2]).all()


def test_small_calls_go_one_by_one_and_large_ones_together(monkeypatch):
    """Below TOGETHER_MIN_CASES cases (by default) no lanes kernel is called (nor compiled:
    a few cases do not pay for it); from it on, CASES per call; a sweep decides by its
    study's size, so its chunks of 32 go together in a large study."""
    kernel = Crossing(Scenario()).kernel
    crossings = [Crossing(Scenario().replace(**{"road.seed": s})) for s in range(1, 9)]
    calls = []
    monkeypatch.setattr(kernel, "crossing_metrics_bonded_cases",
                        lambda *a, f=kernel.crossing_metrics_bonded_cases: calls.append(1)
                        or f(*a))
    small = batch.run(crossings)
    assert calls == []
    monkeypatch.setattr(batch, "TOGETHER_MIN_CASES", 8)
    large = batch.run(crossings)
    assert len(calls) == 2
    for column, values in small.items():
        np.testing.assert_array_equal(values, large[column], err_msg=column)
