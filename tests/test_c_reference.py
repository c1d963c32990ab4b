"""The bench's hand-written C references (bench/c/<model>_rk4.c on bench/c/rk4_core.h) integrate
the same systems as the generated kernels: second, independent implementations (each
vehicle's equations and statics written by hand from its energies), so they must agree
to round-off.

Skipped when the system has no C compiler (the bench skips its C lines then too).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import vbi
from vbi.kernels import available_models
from vbi.params import Scenario

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bench"))
import c_reference  # noqa: E402  (bench/c_reference.py)

#: static contact loads (N) on a rigid, smooth road, worked by hand: the paper's vehicle
#: (paper notes, eq. 3), and the models' docstrings (derivation/models/<model>.py; the
#: three- and five-axle vehicles are statically indeterminate, the loads from the
#: stiffnesses, given there to 1 N)
STATIC_LOADS_N = {
    "half_car": (11608.14, 9698.69),
    "half_car_4dof": (60331.5, 60331.5),  # 9.81 (10500 / 2 + 900) each
    "quarter_car": (89271.0,),  # 9.81 (8000 + 1100)
    "sprung_mass": (11772.0,),  # 9.81 x 1200
    "moving_force": (1e5,),  # P
    "truck_3axle": (81233.0, 71683.0, 34454.0),
    "tractor_semitrailer": (55162.0, 105278.0, 78252.0, 77320.0, 76387.0),
}
#: the documented loads' rounding (N)
STATIC_ROUNDING_N = {"truck_3axle": 0.5, "tractor_semitrailer": 0.5}

pytestmark = pytest.mark.skipif(c_reference.compiler() is None, reason="no C compiler")


@pytest.fixture(scope="module")
def libs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("c-reference")
    return {model: c_reference.build(model, folder=folder) for model in c_reference.MODELS}


@pytest.fixture(scope="module")
def lib(libs):
    return libs["half_car"]


def test_every_library_model_has_a_c_reference_or_a_reason():
    """The C references and the stated exceptions cover the library, and name no model
    that is not in it."""
    assert set(c_reference.MODELS) | set(c_reference.WITHOUT_C) == set(available_models())
    assert not set(c_reference.MODELS) & set(c_reference.WITHOUT_C)


def both(lib, scenario, state0=None):
    """(kernel, C) histories (states, accelerations, outputs: the contact forces and the
    midspan deflection, the kernel's from its states) of one crossing, and their return
    codes."""
    crossing = vbi.Crossing(scenario)
    inputs = c_reference.c_inputs(lib, crossing, state0)
    kernel, failed_kernel = c_reference.kernel_histories(crossing, inputs)
    c = c_reference.histories(inputs)
    failed_c = c_reference.rk4(lib, inputs, *c)
    return crossing, kernel, c, (failed_kernel, failed_c)


def worst_relative(a, b, columns=None):
    """max over columns of max |a - b| / max |a| (each column against its own peak)."""
    a, b = (x if columns is None else x[:, columns] for x in (a, b))
    peak = np.abs(a).max(axis=0)
    assert np.all(peak > 0)
    return (np.abs(a - b).max(axis=0) / peak).max()


def assert_agree_by_kind(crossing, kernel, c, failed):
    """Both ran to the end; the vehicle's columns and the outputs of the C within 1e-10 of
    their own peaks from the kernel's; the modal coordinates, rates and accelerations within
    1e-10 of the largest of their kind."""
    assert failed == (-1, -1)
    nv = crossing.kernel.N_VEHICLE
    nq = nv + crossing.n_modes
    (states, accelerations, outputs), (states_c, accelerations_c, outputs_c) = kernel, c
    vehicle = list(range(nv))
    if nv:
        assert worst_relative(states, states_c, vehicle + [nq + j for j in vehicle]) < 1e-10
        assert worst_relative(accelerations, accelerations_c, vehicle) < 1e-10
    assert worst_relative(outputs, outputs_c) < 1e-10
    for a, b in ((states[:, nv:nq], states_c[:, nv:nq]),
                 (states[:, nq + nv:], states_c[:, nq + nv:]),
                 (accelerations[:, nv:], accelerations_c[:, nv:])):
        assert np.abs(a - b).max() / np.abs(a).max() < 1e-10


@pytest.mark.parametrize("road", ["A", "C"])
def test_c_reference_matches_the_kernel_on_the_papers_scenario(lib, road):
    """The paper's scenario (4 modes, dt 1e-3 s), class A (the default) and C: every
    history column of the C within 1e-10 of its peak from the kernel's."""
    _, kernel, c, failed = both(lib, Scenario().replace(**{"road.class": road}))
    assert failed == (-1, -1)
    for k, cc in zip(kernel, c, strict=True):
        assert worst_relative(k, cc) < 1e-10


@pytest.mark.parametrize("model", [m for m in c_reference.MODELS if m != "half_car"])
def test_each_models_c_reference_matches_its_kernel(libs, model):
    """Each other model with its defaults over the paper's bridge, class C, 5 modes (one
    padded group of LANES), dt 1e-3 s: every history column of the C within 1e-10 of its
    peak from the kernel's (the vehicle's columns; the modal ones against the largest of
    their kind, as at 64 modes below)."""
    scenario = Scenario().replace(**{"vehicle.model": model, "road.class": "C",
                                     "bridge.modes": 5})
    assert_agree_by_kind(*both(libs[model], scenario))


def test_c_reference_matches_the_kernel_at_64_modes(lib):
    """64 modes, class C, dt 2.5e-4 s: vehicle columns and outputs against their own
    peaks; the modal coordinates, rates and accelerations against the largest of their
    kind (in the high, quasi-static modes q_j'' is the small residual of terms up to 300
    times larger, so its own peak would measure that cancellation, not the C)."""
    scenario = Scenario().replace(**{"road.class": "C", "run.dt": 2.5e-4, "bridge.modes": 64})
    assert_agree_by_kind(*both(lib, scenario))


@pytest.mark.parametrize("model", c_reference.MODELS)
def test_c_reference_holds_the_static_loads_before_the_bridge(libs, model):
    """Smooth road, vehicle in static equilibrium 10 m before the bridge: until the first
    contact reaches it the C's contact forces are the static loads worked by hand (its own
    statics, from the model's parameters) and the vehicle does not move."""
    scenario = Scenario().replace(**{"vehicle.model": model, "road.class": "smooth",
                                     "run.approach": 10.0})
    crossing, _, (states, accelerations, outputs), failed = both(libs[model], scenario)
    assert failed[1] == -1
    before = crossing.time < crossing.nodes[1]  # first event: the first contact enters
    assert before.sum() > 100
    rounding = STATIC_ROUNDING_N.get(model, 0.01)
    for k, load in enumerate(STATIC_LOADS_N[model]):
        np.testing.assert_allclose(outputs[before, k], load, atol=rounding, rtol=0)
    nv = crossing.kernel.N_VEHICLE
    assert np.abs(accelerations[before, :nv]).max(initial=0.0) < 1e-9
    nq = states.shape[1] // 2  # positions are measured from the static equilibrium
    assert np.abs(states[before][:, [*range(nv), *range(nq, nq + nv)]]).max(initial=0.0) \
        < 1e-12


def test_c_reference_reports_the_first_non_finite_step_as_the_kernel(lib):
    """A non-finite initial rate: both return step 1 (the first state not finite)."""
    crossing = vbi.Crossing(Scenario())
    state0 = crossing.initial_state()
    state0[-1] = np.inf
    _, _, _, failed = both(lib, Scenario(), state0)
    assert failed == (1, 1)
