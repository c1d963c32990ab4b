"""The traffic kernel (every model in one RK4, vehicles coupled through the modal equations)
with one vehicle against that vehicle's own generated kernel: the same terms in the same
order, so the histories agree to round-off (measured: <= 5e-14 of each column's peak), for
every module of the library, on the analytic and the finite-element bridge, forward and
oncoming (an oncoming vehicle on a symmetric bridge, its road reversed, is the mirror image
of a forward one)."""

from __future__ import annotations

import numpy as np
import pytest

from vbi.crossing import Crossing
from vbi.generated import traffic
from vbi.kernels import rk4
from vbi.params import Scenario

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
