"""RK4's step limit over the whole crossing (issue 13, section 3), against the eigenvalues.

The light, stiff case of the issue: bridge.rho = 1 kg/m, 2 modes, tyres of 1e8 N/m, smooth
road. Independent truth: the eigenvalues lambda of A(t) (dX/dt = A(t) X + f(t), read off
the kernel by `Crossing.system_matrix`) at 200 contact positions along the crossing, and
RK4's amplification R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (Hairer & Wanner, Solving ODEs
II, section IV.2): the largest dt with |R(lambda dt)| <= 1 for every lambda at every
position. The issue measured about 1.07e-3 s; vbi accepted 1.1e-3 and 1.2e-3 s and wrote
accelerations of 5e10 and 3.6e273 m/s^2.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from vbi import Scenario, crossing, stability
from vbi.crossing import Crossing
from vbi.errors import InputError, SimulationError

LIGHT_STIFF = {"bridge.rho": 1.0, "bridge.modes": 2, "vehicle.k_t1": 1e8,
               "vehicle.k_t2": 1e8, "road.class": "smooth"}
POSITIONS = 200


def rk4_growth(z):
    """|R(z)| of classical RK4."""
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def eigenvalues_along_the_crossing(c: Crossing) -> np.ndarray:
    """Every eigenvalue of A(t) (1/s) at POSITIONS instants from t = 0 to the end."""
    return np.concatenate([np.linalg.eigvals(c.system_matrix(t)[0])
                           for t in np.linspace(0.0, c.t_end, POSITIONS)])


def true_step_limit(lam: np.ndarray) -> float:
    """The largest dt (s) with |R(lambda dt)| <= 1 for all lambda: a scan, then bisection."""
    def stable(dt):
        return bool(rk4_growth(lam * dt).max() <= 1 + 1e-12)

    grid = np.geomspace(1e-6, 1e-1, 2000)
    first_unstable = next(dt for dt in grid if not stable(dt))
    lo, hi = grid[np.searchsorted(grid, first_unstable) - 1], first_unstable
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo


@pytest.fixture(scope="module")
def limit() -> float:
    """The true RK4 limit of the light, stiff case (a crossing built at a safe step)."""
    c = Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 1e-4}))
    return true_step_limit(eigenvalues_along_the_crossing(c))


def test_true_limit_of_the_light_stiff_case_is_the_issues(limit):
    assert 1.04e-3 < limit < 1.10e-3, limit  # the issue: about 1.07e-3 s


@pytest.mark.parametrize("dt", [1.1e-3, 1.2e-3])
def test_steps_above_the_true_limit_are_refused(limit, dt):
    assert dt > limit
    with pytest.raises(InputError, match=r"^run\.dt: .* too large for RK4's stability"):
        Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": dt}))


def test_the_printed_limit_is_accepted_and_safe(limit):
    """'allowed: run.dt <= X': X itself is accepted, and X is within the true limit."""
    with pytest.raises(InputError) as refused:
        Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 1.2e-3}))
    printed = float(re.search(r"allowed: run\.dt <= ([0-9.e+-]+) s$", str(refused.value))[1])
    assert printed <= limit
    Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": printed}))  # no InputError


def test_an_unstable_run_stops_with_simulation_error(limit, monkeypatch):
    """With the check bypassed, a step 3 % above the true limit grows without bound: the
    kernel stops the run at its physical bounds instead of writing it."""
    monkeypatch.setattr(Crossing, "_check_stability", lambda self: None)
    dt = 1.03 * limit
    run = Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": dt}))
    with pytest.raises(SimulationError, match="left its physical bounds"):
        run.run()


def test_just_below_the_true_limit_the_same_run_is_bounded(limit, monkeypatch):
    """The second half of the eigenvalue prediction: 3 % below the limit (check bypassed:
    vbi's own bound is more conservative) the run ends with physical values."""
    monkeypatch.setattr(Crossing, "_check_stability", lambda self: None)
    result = Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 0.97 * limit})).run()
    for name in ("y_a_ddot", "y_t1_ddot", "tyre_force_1"):
        assert np.all(np.isfinite(result[name]))
    assert np.abs(result["y_a"]).max() < crossing.VEHICLE_DISPLACEMENT_LIMIT
    assert np.abs(result["y_t1_ddot"]).max() < 1e3  # m/s^2: no blow-up on a smooth road


def test_a_kept_verdict_is_the_fresh_one(limit):
    """The verdicts kept per process (vbi.crossing._STABILITY) are keyed by everything
    the bound reads: a second refusal is the first's, a stable step is not refused
    because an unstable one was seen, and another road (seed) reuses the verdict."""
    from vbi import crossing

    crossing._STABILITY.clear()
    refusals = []
    for _ in range(2):
        with pytest.raises(InputError) as refused:
            Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 1.2e-3}))
        refusals.append(str(refused.value))
    assert refusals[0] == refusals[1] and len(crossing._STABILITY) == 1
    Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 1e-4}))
    Crossing(Scenario().replace(**LIGHT_STIFF, **{"run.dt": 1e-4, "road.seed": 9}))
    assert len(crossing._STABILITY) == 2


def test_a_step_too_large_for_the_highest_sine_mode_is_refused_before_the_tables(monkeypatch):
    """bridge.modes = 5000 at the default dt (issue 13: the 100 001 x 5000 sine tables took
    minutes before the stability check refused the run): refused from the fields alone,
    omega_5000 = (5000 pi / 100)^2 sqrt(3.6018e10 / 2e4) = 3.311e7 rad/s (5.27e6 Hz), the
    step limit RK4_EXTENT / omega; the tables are never built."""
    import math

    from vbi import params
    from vbi.bridge import analytic
    from vbi.errors import InputError
    from vbi.stability import RK4_EXTENT

    def never(*args, **kwargs):
        raise AssertionError("the mode tables were built")

    monkeypatch.setattr(analytic, "simply_supported", never)
    with pytest.raises(InputError) as caught:
        params.load(None, ["bridge.modes=5000", "bridge.EI=3.6018e10", "bridge.rho=2e4"])
    omega = (5000 * math.pi / 100) ** 2 * math.sqrt(3.6018e10 / 2e4)
    assert str(caught.value).startswith(
        f"run.dt: 0.001 s is too large for RK4's stability: bridge mode 5000 alone is at "
        f"{omega / (2 * math.pi):.4g} Hz; allowed: run.dt <= ")
    assert RK4_EXTENT / omega == pytest.approx(8.759e-8, rel=1e-3)


def test_the_half_disk_taken_at_once_lies_in_rk4s_stability_region():
    """stable() answers at once for r dt <= HALF_DISK: |R(z)| <= 1 on the half-disk's
    boundary, the imaginary axis (|R(iy)|^2 = 1 - y^6/72 + y^8/576) and the arc, densely
    sampled, and a little beyond it the region ends (the constant is not loose)."""
    y = np.linspace(0.0, stability.HALF_DISK, 20001)
    assert stability.rk4_amplification(1j * y).max() <= 1.0 + 1e-15
    angle = np.linspace(np.pi / 2, np.pi, 20001)
    arc = stability.HALF_DISK * np.exp(1j * angle)
    assert stability.rk4_amplification(arc).max() <= 1.0
    assert stability.rk4_amplification(2.7 * np.exp(1j * angle)).max() > 1.0
    # the boundary sampling agrees with the half-disk wherever both apply
    for r in np.linspace(0.1, stability.HALF_DISK, 25):
        for c in (0.0, 0.3 * r, r):
            assert stability.rk4_amplification(stability._boundary(r, c)).max() <= 1 + 1e-12
