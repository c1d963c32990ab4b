"""The paper's study (`vbi reproduce`): its static reference, its rigid-road limit, the
paper's three claims measured on a reduced study, and the all-or-nothing output.

Reduced study. Claims (a) and (b) compare spreads of means that differ by a factor of 5 to
15 in the full 20-seed study (figures/results.md): 8 realisations give means with a
standard error of ~5 % of the value (seed-to-seed std of a_w ~14 %, / sqrt(8)), far below
the margins asserted, and the common seeds make every comparison paired. Claim (c) is a
ratio of two 2.5 s windows of a narrow-band (2.2 Hz, zeta = 3 %) seat response, whose
logarithm scatters by ~0.33 per realisation: it needs 20 realisations for a growth of 25 %
to stand at 3-4 standard errors, so it is run on class A only (the classes are the same
phases scaled, so their roughness-driven growth is the same; class A carries the largest
share of the bridge's own part).
"""

import math
import os
import sys

import numpy as np
import pytest

from vbi import road
from vbi.comfort import comfort_metrics
from vbi.crossing import Crossing
from vbi.params import Scenario
from vbi.reproduce import (
    aggregate,
    claims,
    find,
    reproduce,
    run_cases,
    study_cases,
)
from vbi.study_cases import APPROACH_M, FLEXIBLE_EI, PAPER_EI, RIGID_EI, Case

TABLE_EI = (4e8, 4e9, PAPER_EI, 4e10, 4e11, RIGID_EI)
TABLE_SEEDS = 8
TRANSIENT_EI = (FLEXIBLE_EI, PAPER_EI, RIGID_EI)
TRANSIENT_SEEDS = 20


@pytest.fixture(scope="module")
def table():
    cases = study_cases(("smooth", "A", "B", "C", "D"), TABLE_EI, seeds=TABLE_SEEDS)
    return aggregate(cases, run_cases(cases, progress=False))


@pytest.fixture(scope="module")
def transient():
    """Class A from rest at the entrance and arriving at speed (APPROACH_M of road first)."""
    cases = [Case("A", EI, seed, approach) for approach in (0.0, APPROACH_M)
             for EI in TRANSIENT_EI for seed in range(TRANSIENT_SEEDS)]
    return aggregate(cases, run_cases(cases, progress=False))


# --- the static reference of the DAF -------------------------------------------------------
def influence_midspan(xi, L, EI):
    """Euler-Bernoulli: midspan deflection of a simply supported beam under a unit load
    at xi (m/N), P c (3 L^2 - 4 c^2) / (48 EI) with c the distance to the nearer support."""
    c = np.minimum(xi, L - xi)
    return np.where((xi > 0) & (xi < L), c * (3 * L**2 - 4 * c**2) / (48 * EI), 0.0)


def test_static_contact_forces_match_eq3_and_carry_the_whole_weight():
    crossing = Crossing(Scenario())
    f_s1, f_s2 = crossing.static_contact_forces()
    # hand-worked values of /work/shared/notes/paper-notes.md (eq. 3)
    assert f_s1 == pytest.approx(11608.14, abs=0.01)
    assert f_s2 == pytest.approx(9698.69, abs=0.01)
    v = crossing.scenario.vehicle
    total = (v.m_a + v.m_s1 + v.m_s2 + v.m_t1 + v.m_t2) * v.g
    assert f_s1 + f_s2 == pytest.approx(total, rel=1e-12)


@pytest.mark.parametrize("modes, tolerance", [(4, 3e-3), (64, 1e-6)])
def test_n_mode_static_deflection_converges_to_the_beam_formula(modes, tolerance):
    """Sine modes of a simply supported beam sum to the exact static deflection; the
    truncation error at midspan is the sum of the missing odd modes (4 modes: 1 + 3^-4 vs
    pi^4 / 96, 0.2 %; 64 modes: below 1e-6). Compared on the same positions."""
    scenario = Scenario().replace(**{"bridge.modes": modes, "run.dt": 4e-4})
    crossing = Crossing(scenario)
    L, EI, v = scenario.bridge.L, scenario.bridge.EI, scenario.vehicle
    f_s1, f_s2 = crossing.static_contact_forces()
    front = crossing.u0 + v.b1 + crossing.speed * crossing.time
    exact = -(f_s1 * influence_midspan(front, L, EI)
              + f_s2 * influence_midspan(front - v.b1 - v.b2, L, EI))
    model = crossing.static_response()[:, 0]
    assert np.abs(model).max() == pytest.approx(np.abs(exact).max(), rel=tolerance)
    np.testing.assert_allclose(model, exact, atol=tolerance * np.abs(exact).max())


def test_creep_crossing_peak_deflection_is_the_static_solution():
    """At 2 km/h the speed parameter v / (2 f_1 L) is 4e-3 (EI = 4e11, f_1 = 0.70 Hz): the
    crossing is quasi-static, so its midspan deflection follows the static one (DAF = 1)."""
    scenario = Scenario().replace(**{"road.class": "smooth", "bridge.EI": 4e11,
                                     "vehicle.speed_kmh": 2.0, "run.dt": 0.002})
    crossing = Crossing(scenario)
    result = crossing.run()
    static = crossing.static_response()[:, 0]
    peak = np.abs(result["deflection_x50"]).max()
    assert peak / np.abs(static).max() == pytest.approx(1.0, abs=1e-3)
    # along the way the loads' entries excite free vibration of relative size ~ alpha
    L, EI, rho = scenario.bridge.L, scenario.bridge.EI, scenario.bridge.rho
    alpha = crossing.speed / (2 * L * (np.pi / (2 * L**2)) * np.sqrt(EI / rho))
    np.testing.assert_allclose(result["deflection_x50"], static,
                               atol=alpha * np.abs(static).max())


def test_rigid_limit_gives_the_a_w_of_a_rigid_road_with_the_same_profile(tmp_path):
    """EI = 1e14 against a truly rigid road: the same profile shifted by D = L + b1 + b2
    (phase + 2 pi n D) and run with D of rigid approach, so the first t3 seconds cross
    the bridge's profile on rigid ground, from the same static equilibrium."""
    base = Scenario().replace(**{"road.seed": 3})
    limit = Crossing(base.replace(**{"bridge.EI": RIGID_EI})).run()
    D = base.bridge.L + base.vehicle.b1 + base.vehicle.b2
    h = road.from_config(base.road)
    shifted = road.Harmonics(h.n, h.amplitude, h.phase + 2 * np.pi * h.n * D)
    road.write_harmonics(shifted, tmp_path / "shifted.csv")
    rigid = Crossing(base.replace(**{"road.harmonics_csv": str(tmp_path / "shifted.csv"),
                                     "run.approach": D})).run()
    before = rigid.time <= limit.time[-1] + 1e-9
    assert rigid["x_front"][before][-1] == pytest.approx(0.0, abs=1e-9)

    def rate(t):
        return (t.size - 1) / (t[-1] - t[0])

    for column in ("y_s2_ddot", "y_s1_ddot", "y_a_ddot", "y_t1_ddot"):
        on_limit = comfort_metrics(limit[column], rate(limit.time)).a_w
        on_rigid = comfort_metrics(rigid[column][before], rate(rigid.time[before])).a_w
        # measured <= 9e-5 relative (the two RK4 grids differ by < 1 step per segment)
        assert on_limit == pytest.approx(on_rigid, rel=5e-4), column


# --- the paper's claims ----------------------------------------------------------------------
def test_claim_a_rigidity_beats_roughness_does_not_hold(table):
    """(a) "bridge rigidity affects the vehicle's accelerations more than road roughness for
    classes A-D". Measured on the means over realisations of Q = passenger seat a_w, body
    a_w and passenger seat peak |a|: S_EI(c) = max - min of Q over EI in [4e8, 4e11] at
    class c, S_class(EI) = max - min over classes A-D at that EI. The claim would need
    S_EI > S_class; it fails even in its weakest form (some class, some EI) when
    max_c S_EI(c) < min_EI S_class(EI). The model: roughness wins by a factor of 5 (peak) to
    15-20 (a_w); rigidity is visible only on class A with the most flexible bridges."""
    found = claims(table)["a"]
    for quantity, a in found.items():
        numbers = (f"{quantity}: S_EI = {a['over_EI']}, S_class = {a['over_class']}, "
                   f"ratio {a['ratio']:.2f}")
        assert not a["holds"], numbers
        assert a["fails_weakest"], numbers
        assert a["ratio"] > 3.0, numbers
    # what rigidity does do: on class A the most flexible bridge raises the passenger's a_w
    # (0.196 vs 0.136 m/s^2 in the 20-seed study), by many standard errors
    flexible, stiff = find(table, "A", 4e8), find(table, "A", RIGID_EI)
    se = math.hypot(flexible["passenger seat|a_w|std"], stiff["passenger seat|a_w|std"]) \
        / math.sqrt(TABLE_SEEDS)
    rise = flexible["passenger seat|a_w|mean"] - stiff["passenger seat|a_w|mean"]
    assert rise > 3 * se, f"rise {rise:.3g} m/s^2, SE {se:.3g}"
    # and no bridge moves the class-A passenger out of "not uncomfortable"
    assert flexible["passenger seat|comfort"] == stiff["passenger seat|comfort"] == \
        "not uncomfortable"


def test_claim_b_roughness_drives_the_tyre_holds(table):
    """(b) "roughness matters for the tyre": front tyre rms acceleration spreads over classes
    A-D at every EI by more than over EI in [4e8, 4e11] at any class. Also exact for a
    linear model on the same phases: class D's roughness part is sqrt(G_d(D)/G_d(A)) = 8
    times class A's, so D/A = 8 up to the bridge's own part (smooth road: 0.28 of 2.2 m/s^2
    at EI = 4e8, < 5 % on the ratio); and EI changes the tyre's rms by < 3 %."""
    b = claims(table)["b"]
    assert b["holds"], b
    for EI, ratio in b["factor_D_over_A"].items():
        assert ratio == pytest.approx(8.0, rel=0.05), (EI, ratio)
    assert max(b["relative_over_EI"].values()) < 0.03, b["relative_over_EI"]


def test_claim_c_from_rest_seats_and_body_grow_and_peak_after_midspan_tyre_does_not(transient):
    """(c) "accelerations grow while the vehicle crosses and peak after midspan". Per
    realisation g = ln(rms while the centre of mass is beyond midspan / rms before it);
    the claim holds at a case if mean g > 2 standard errors and more than half the
    realisations peak after midspan. From rest at the entrance (the paper's time line) it
    holds for both seats and the body at every EI, not for the front tyre (whose 8-10 Hz
    response settles in a fraction of a second: g within 2 SE of 0)."""
    found = claims(transient)["c"]
    for label in ("driver seat", "passenger seat", "body"):
        c = found[label]
        assert c["holds"], f"{label}: {c['cases']}"
    tyre = found["front tyre"]
    assert not tyre["holds"]
    for case, g in tyre["cases"].items():
        assert abs(g["g"]) < 2 * g["se"], (case, g)


def test_claim_c_on_stiff_bridges_is_the_vehicle_starting_at_rest(transient):
    """Why (c) holds: the vehicle starts at rest on the bridge and its passenger seat
    (c_s2 / (2 m_s2) = 0.41 1/s: time constant 2.4 s, half the crossing) takes the first half
    to build up. Arriving at speed after APPROACH_M m of the same kind of road, on the paper's
    EI and the rigid limit: no growth (|mean g| < 2 SE) and the peaks fall evenly; the first
    half from rest is lower than arriving by > 3 SE while the second halves agree within
    2 SE. On the most flexible bridge (4e8) the growth remains arriving at speed: that part
    is the bridge's."""
    found = claims(transient)["c"]
    for label in ("passenger seat", "body"):
        arriving = found[label]["arriving"]
        for EI in (PAPER_EI, RIGID_EI):
            g = arriving["A", EI]
            assert abs(g["g"]) < 2 * g["se"], (label, EI, g)
            assert not g["holds"]
        assert arriving["A", FLEXIBLE_EI]["holds"], arriving["A", FLEXIBLE_EI]
    for EI in (PAPER_EI, RIGID_EI):
        rest, moving = find(transient, "A", EI), find(transient, "A", EI, APPROACH_M)
        first, second = (_gap(rest, moving, f"passenger seat|{h}") for h in ("rms1", "rms2"))
        assert first < -3, (EI, first)
        assert abs(second) < 2, (EI, second)


def _gap(a, b, key) -> float:
    """(mean_a - mean_b) / standard error of the difference (independent samples)."""
    se = math.hypot(a[key + "|std"], b[key + "|std"]) / math.sqrt(a["realisations"])
    return (a[key + "|mean"] - b[key + "|mean"]) / se


def test_claim_c_the_bridges_own_part_grows_and_peaks_after_midspan(table):
    """On a smooth road every acceleration is the bridge's: for EI <= 4e10 the passenger
    seat's and body's rms grows beyond midspan and the peak comes after it."""
    found = claims(table)["c"]
    for label in ("passenger seat", "body"):
        for EI, g in found[label]["smooth"].items():
            if EI <= 4e10:
                assert g["ratio"] > 1.0 and g["after"] == 1.0, (label, EI, g)


# --- output -------------------------------------------------------------------------------
def test_reproduce_writes_everything_or_leaves_the_old_folder_untouched(tmp_path, monkeypatch):
    out = tmp_path / "figures"
    out.mkdir()
    (out / "fig2.png").write_text("old")
    small = dict(seeds=2, classes=("A",), rigidities=(4e8, PAPER_EI, RIGID_EI),
                 progress=False)

    import vbi.reproduce as module

    def broken(*args, **kwargs):
        raise RuntimeError("plotting failed")

    monkeypatch.setattr(module, "comfort_map", broken)
    with pytest.raises(RuntimeError):
        reproduce(out, **small)
    assert (out / "fig2.png").read_text() == "old"
    assert sorted(os.listdir(out)) == ["fig2.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figures"]  # no staging left
    monkeypatch.undo()

    done = reproduce(out, **small)
    names = {"fig2.png", "fig3.png", "fig4.png", "comfort_map.png", "results.csv",
             "results.md"}
    assert set(os.listdir(out)) == names
    assert all((out / n).stat().st_size > 1000 for n in names)
    text = (out / "results.md").read_text()
    assert "passenger seat" in text and "(c) accelerations grow" in text
    header = (out / "results.csv").read_text().splitlines()[0]
    assert "passenger seat a_w Wk mean [m/s^2]" in header
    row = find(done["rows"], "A", PAPER_EI)
    assert row["realisations"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figures"]


def test_reproduce_without_tqdm_is_refused_in_one_line_before_any_work(tmp_path, capsys,
                                                                      monkeypatch):
    """`make simulate` installs no study extra: `vbi reproduce` names tqdm (its progress
    bar) and the extra in one line, exit 2, and writes nothing."""
    from vbi.cli import main

    monkeypatch.setitem(sys.modules, "tqdm", None)  # find_spec and import: not there
    assert main(["reproduce", "--out", str(tmp_path / "figures")]) == 2
    err = capsys.readouterr().err
    assert err == ("vbi: error: vbi reproduce needs tqdm, which is not installed; install it "
                   "with pip install 'vbi[study]'\n")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("other_thread, method", [(False, "fork"), (True, "forkserver")])
def test_jobs_give_the_one_process_metrics_forked_only_where_that_is_safe(monkeypatch,
                                                                         other_thread,
                                                                         method):
    """run_cases(jobs=2) starts its processes from vbi.processes.context, as the sweep
    does: forked from a process that runs no other Python thread (and has not started
    numba's thread pool), else from a forkserver (a thread of the caller's, a notebook's,
    could hold a lock a forked child would wait on for ever). Either way the metrics are
    those of one process, exactly."""
    import multiprocessing
    import threading

    from vbi import processes, reproduce

    if method == "forkserver" and "forkserver" not in multiprocessing.get_all_start_methods():
        pytest.skip("no forkserver here")
    if not processes.FORK:
        method = "forkserver"
    used = []
    chosen = processes.context

    def recorded(preload):
        mp_context = chosen(preload)
        used.append(mp_context.get_start_method())
        return mp_context

    monkeypatch.setattr(reproduce, "context", recorded)
    cases = [Case(road_class, 4e9, seed, 0.0) for road_class in ("A", "C") for seed in (0, 1)]
    alone = run_cases(cases, progress=False)
    release = threading.Event()
    waiting = threading.Thread(target=release.wait)
    if other_thread:
        waiting.start()
    try:
        if not other_thread and not processes.can_fork():  # an earlier test left a thread
            method = "forkserver"  # (or started numba's pool) in this test process
        together = run_cases(cases, jobs=2, progress=False)
    finally:
        release.set()
    assert used == [method]
    assert together == alone
    assert len({m["driver seat|a_w"] for m in alone}) == len(cases)  # four distinct cases
