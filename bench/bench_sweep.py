"""bench_sweep: crossings per second of the paper's scenario, batched kernel vs the rest.

    .venv/bin/python bench/bench_sweep.py [--cases 64] [--repeats 5]

A report, not a test (exit 0 whatever the verdicts). The paper's scenario (half car at
72 km/h over the 100 m bridge, 4 modes, dt = 1e-3 s, class A road of 1000 harmonics),
one road realisation per case (seeds 1..N), all metrics of `vbi sweep` per case. Rates
in crossings per second, best (and median) of interleaved repeats, all in this run:

1. batched kernel: `vbi.batch.integrate` (crossing_metrics_bonded_cases, 4 cases per
   call, on threads) on prepared, packed cases, with numba.set_num_threads(1) and (2);
   target: 2 threads / 1 thread >= 1.8; and on 1 thread one case per call
   (crossing_metrics_bonded, `together=False`), as information. Beside it, the machine's
   own two-core scaling, the ceiling of every two-core figure here: the hand-written C
   half car (bench/c, through ctypes, which releases the GIL) on its own crossings, two
   threads at once against one thread doing the work of both, interleaved with the rest.
2. the sweep's pipeline: `vbi.batch.prepare` (one Crossing per case: validation,
   step-size checks, road table, grid, on 2 threads) + `vbi.batch.run`.
3. a Python loop over the single-case path, as a user writes it:
   `Crossing(scenario).run()` then `vbi.summary.summarize` (peaks, RMS, ISO 2631-1 a_w
   and VDV, deflection, tyre forces) and the peak static deflection (numpy) per case;
   target: batched kernel (2 threads) / loop >= 5.
4. scipy.integrate.solve_ivp per case (RK45, rtol 1e-6, atol 1e-9) on the generated
   kernel's right-hand side (the same equations and road table; a fresh array per call),
   piecewise between the entry and exit instants, states at the same grid, metrics as
   in 3; a few cases, one after the other (best and median of their times).
5. `vbi sweep` as a whole command (fresh processes, wall time, interleaved rounds) on
   examples/million.toml scaled down to --command-cases cases and twice that: the cost
   per case (the slope between the two sizes) over the batched kernel's on 2 threads
   (target <= 1.5); 1 core over 2 cores (CPU affinity set before numba starts; one core
   runs the chunks in the sweep's own process, two in two worker processes) for the
   smaller sweep and for the million extrapolated from both sizes on each, round by
   round (target >= 1.8); the peak RSS at both sizes (flat) of the sweep's process and
   of it with its workers; the million crossings extrapolated, the fixed cost plus 1e6
   times the slope (target < 10 min); and the same study with independent roads (a road
   per case) as information.
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import numba
import numpy as np

from vbi import batch
from vbi import study as study_module
from vbi.crossing import Crossing
from vbi.params import Scenario
from vbi.summary import summarize

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
import baseline  # noqa: E402  (bench/baseline.py, next to this file)
import c_reference  # noqa: E402
import timing  # noqa: E402

ROWS = []


def row(measure, value, target="-", ok=None):
    verdict = "info" if ok is None else ("PASS" if ok else "FAIL")
    ROWS.append((measure, value, target, verdict))
    print(f"  {measure}: {value}" + (f"  [target {target}: {verdict}]" if ok is not None else ""),
          flush=True)


def scenarios(n):
    return [Scenario().replace(**{"road.seed": seed}) for seed in range(1, n + 1)]


def user_metrics(crossing, result):
    """What a user computes per case from the histories (all of vbi sweep's metrics:
    summarize has the peaks, RMS, ISO 2631-1 a_w and VDV, deflection and tyre forces)."""
    out = summarize(result)
    static = np.abs(crossing.static_response()[:, 0]).max()
    out["daf"] = np.abs(result["deflection_x50"]).max() / static
    return out


def python_loop(cases):
    return [user_metrics(c := Crossing(s), c.run()) for s in cases]


def solve_ivp_case(scenario):
    """One case by solve_ivp on the kernel's rhs (bench/baseline.py: the same equations
    and road table, piecewise between the entry and exit instants, states, accelerations
    and outputs at the grid), then the user's metrics (see docstring)."""
    crossing = Crossing(scenario)
    kernel, time_grid = crossing.kernel, crossing.time
    outputs = np.empty((time_grid.size, len(kernel.OUTPUT_NAMES)))
    states, accelerations, evaluations = baseline.solve_kernel_rhs(crossing, outputs=outputs)
    x_front = crossing.u0 + max(crossing.offsets) + crossing.speed * time_grid
    from vbi.result import Result

    result = Result.from_kernel(kernel, crossing, time_grid, x_front, states, accelerations,
                                outputs)
    return user_metrics(crossing, result), evaluations


#: the example study of one million crossings; run here scaled down (fewer realisations)
MILLION = ROOT / "examples" / "million.toml"
#: `vbi sweep` of a study, its CPUs set before numba is imported (it sizes its threads by
#: the affinity, as vbi.sweep its preparing processes)
SWEEP_ON = ("import os, sys; os.sched_setaffinity(0, {int(c) for c in sys.argv[1].split(',')}); "
            f"sys.path.insert(0, {str(Path(__file__).resolve().parent)!r}); import timing; "
            "timing.sample_tree_rss(sys.argv[2]); "
            "from vbi.cli import console; sys.exit(console(sys.argv[3:]))")


def scaled_study(folder: Path, realisations: int, common: bool = True) -> Path:
    """examples/million.toml with `realisations` road realisations per configuration; with
    common=False its roads independent (common_roads = false: a road per case)."""
    text = MILLION.read_text()
    text, count = re.subn(r"(?m)^road\.realisations = \d+", f"road.realisations = {realisations}",
                          text)
    assert count == 1, "examples/million.toml has no road.realisations line"
    if not common:
        text, count = re.subn(r"(?m)^common_roads = true", "common_roads = false", text)
        assert count == 1, "examples/million.toml has no common_roads = true line"
    path = folder / f"million_{realisations}{'' if common else '_independent'}.toml"
    path.write_text(text)
    return path


def whole_command(args, kernel_rate, kernel_typical, cores):
    """`vbi sweep` as a user runs it (fresh processes: imports, validation, preparing,
    the batched kernel, the parts and the table) on the million study scaled down to
    `--command-cases` and twice that: per case against the batched kernel (2 threads),
    2 cores against 1, and the million extrapolated from the slope between the two sizes
    (start-up excluded from the slope, added once)."""
    configurations = study_module.load(MILLION).n_configurations
    small = max(1, args.command_cases // configurations)
    sizes = {"small": small, "large": 2 * small}
    all_cpus = ",".join(str(c) for c in sorted(os.sched_getaffinity(0))[:2])
    with tempfile.TemporaryDirectory(prefix="vbi-bench-sweep-") as folder:
        folder = Path(folder)
        paths = {k: scaled_study(folder, r) for k, r in sizes.items()}
        paths.update({f"independent {k}": scaled_study(folder, r, common=False)
                      for k, r in sizes.items()})

        def command(name, cpus):
            stem = f"{name.replace(' ', '_')}_{cpus}"
            return [sys.executable, "-c", SWEEP_ON, cpus, str(folder / f"{stem}.rss"), "sweep",
                    str(paths[name]), "--out", str(folder / f"{stem}.parquet"), "--force",
                    "--quiet"]

        commands = {"small 2": command("small", all_cpus), "large 2": command("large", all_cpus),
                    "independent small 2": command("independent small", all_cpus),
                    "independent large 2": command("independent large", all_cpus)}
        if cores >= 2:
            commands["small 1"] = command("small", "0")
            commands["large 1"] = command("large", "0")
        t, last = timing.processes(commands, rounds=args.command_rounds, cwd=folder)
        tree_rss = {k: int(Path(argv[4]).read_text()) for k, argv in commands.items()}
    n = {k: r * configurations for k, r in sizes.items()}
    wall = {k: t.median(k, "wall") for k in commands}

    def costs(prefix="", cores_used=2):
        """Round by round, (s per case: the slope between the two sizes, s fixed) of the
        sweeps `prefix` on `cores_used` cores (the two sizes of a round run one after the
        other: the host's drift over minutes moves both)."""
        out = []
        for small, large in zip(t.of(f"{prefix}small {cores_used}", "wall"),
                                t.of(f"{prefix}large {cores_used}", "wall"), strict=True):
            slope = (large - small) / (n["large"] - n["small"])
            out.append((slope, small - slope * n["small"]))
        return out

    def cost(prefix="", cores_used=2):
        """The median slope and the median fixed cost of `costs`."""
        rounds = costs(prefix, cores_used)
        return (statistics.median(s for s, _ in rounds),
                statistics.median(f for _, f in rounds))

    def million(rounds):
        """The million's whole command (s) of each round: fixed + 1e6 x slope."""
        return [fixed + slope * 1e6 for slope, fixed in rounds]

    per_case, start_up = cost()
    row(f"vbi sweep, whole command, {n['small']} / {n['large']} cases, 2 cores: wall [s]",
        f"{wall['small 2']:.1f} / {wall['large 2']:.1f}")
    row("  per case (slope between the two) [ms]; fixed (start-up, validation) [s]",
        f"{per_case * 1e3:.2f}; {start_up:.1f}")
    mid = per_case * kernel_rate
    row("  per case / batched kernel per case (2 threads; median kernel rate)",
        f"{mid:.2f} ({per_case * kernel_typical:.2f})", "<= 1.5", mid <= 1.5)
    whole = wall["small 2"] / n["small"]
    row("  whole command per case incl. start-up / batched kernel per case",
        f"{whole * kernel_rate:.2f}")
    if cores >= 2:
        mid, low = (statistics.median(t.ratios("small 1", "small 2", "wall")),
                    min(t.ratios("small 1", "small 2", "wall")))
        row(f"  {n['small']} cases: 1 core / 2 cores, whole command, paired (wall)",
            f"{mid:.2f} (min {low:.2f})", ">= 1.8", mid >= 1.8)
    rss = {k: last[k].max_rss / 2**20 for k in ("small 2", "large 2")}
    row("  peak RSS of the sweep process, small / large study [MiB] (flat: no growth)",
        f"{rss['small 2']:.0f} / {rss['large 2']:.0f}")
    rss = {k: tree_rss[k] / 2**20 for k in ("small 2", "large 2")}
    row("  peak RSS of it and its worker processes together (sampled every 0.2 s) [MiB]",
        f"{rss['small 2']:.0f} / {rss['large 2']:.0f}")
    two_cores = million(costs())
    million_s = statistics.median(two_cores)
    row("examples/million.toml (1e6 crossings, common roads), extrapolated, 2 cores [min]",
        f"{million_s / 60:.1f} (rounds {min(two_cores) / 60:.1f} to {max(two_cores) / 60:.1f})",
        "< 10", million_s < 600)
    if cores >= 2:
        one_core = million(costs(cores_used=1))
        ratios = [a / b for a, b in zip(one_core, two_cores, strict=True)]
        mid = statistics.median(ratios)
        row("  extrapolated on 1 core [min]; 1 core / 2 cores, whole command of the million, "
            "paired round by round", f"{statistics.median(one_core) / 60:.1f}; {mid:.2f} "
            f"(min {min(ratios):.2f})", ">= 1.8", mid >= 1.8)
    per_case, start_up = cost("independent ")
    row("  the same with independent roads (common_roads = false): per case [ms]; 1e6 [min]",
        f"{per_case * 1e3:.2f}; {(start_up + per_case * 1e6) / 60:.1f}")


#: runs of the C per thread and round in the machine's two-core scaling (about 0.1 s)
C_RUNS = 200


def c_on_threads(crossing):
    """{"c1": one thread, 2 C_RUNS runs; "c2": two threads of C_RUNS runs each} of the
    hand-written C half car on `crossing` (each thread its own histories), or {} without a
    C compiler or for another model."""
    if crossing.scenario.model not in c_reference.MODELS:
        return {}
    lib = c_reference.build(crossing.scenario.model)
    if lib is None:
        return {}
    inputs = c_reference.c_inputs(lib, crossing)
    runs = [c_reference.rk4_call(lib, inputs) for _ in range(2)]

    def work(run, count):
        for _ in range(count):
            run()

    def two_threads():
        threads = [threading.Thread(target=work, args=(run, C_RUNS)) for run in runs]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()

    return {"c1": lambda: work(runs[0], 2 * C_RUNS), "c2": two_threads}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=64, help="cases per batch")
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--loop-cases", type=int, default=16)
    parser.add_argument("--ivp-cases", type=int, default=3)
    # 8000: between 4000 and 8000 cases the slope still held the worker processes' first
    # chunks (1.0 ms a case against 0.64 between 8000 and 16 000, by hand, minutes apart;
    # the extrapolations from 4000 / 8000 were 17.8 and 19.1 min where the full runs took
    # 12.9 and 12.2)
    parser.add_argument("--command-cases", type=int, default=8000,
                        help="cases of the smaller whole-command sweep (the larger: twice)")
    parser.add_argument("--command-rounds", type=int, default=5)
    args = parser.parse_args()
    cores = len(os.sched_getaffinity(0))
    load = os.getloadavg()
    print(f"python {platform.python_version()}, numba {numba.__version__}, {cores} CPUs, "
          f"load average {load[0]:.2f}")
    if load[0] > 0.5:
        print("NOTE: the machine is busy; the ratios are the numbers to trust")
    if timing.BYTECODE_WAS_OFF:
        print(timing.BYTECODE_NOTE)

    cases = scenarios(args.cases)
    crossings = batch.prepare(cases, cores)
    kernel = crossings[0].kernel
    packed = batch.pack(crossings)
    batch.integrate(kernel, packed)  # load or compile the kernels
    batch.integrate(kernel, packed, together=False)
    print(f"{crossings[0].time.size - 1} RK4 steps per crossing; {args.cases} cases per batch "
          "(threads of Python's ThreadPoolExecutor, the kernel without the GIL)")

    def kernel_run(threads, together=True):
        def call():  # integrate overwrites only the metrics and failures of `packed`
            numba.set_num_threads(threads)
            batch.integrate(kernel, packed, together)
        return call

    def packing():
        batch.pack(crossings)

    def pipeline():
        numba.set_num_threads(min(2, cores))
        batch.run(batch.prepare(cases, min(2, cores)), together=True)  # as a large study

    loop_cases = cases[:args.loop_cases]
    python_loop(loop_cases[:1])
    # interleaved round by round (bench/timing.py), wall time: the batched kernel runs on
    # several threads, and a rate is what a user waits for
    c_threads = c_on_threads(crossings[0]) if cores >= 2 else {}
    paired = timing.paired({"pack": packing, "k1": kernel_run(1), "k1_alone": kernel_run(1, False),
                            "k2": kernel_run(min(2, cores)),
                            "pipeline": pipeline, "loop": lambda: python_loop(loop_cases),
                            **c_threads},
                           rounds=args.repeats, warmup=0)
    timings = {k: paired.of(k, "wall")
               for k in ("pack", "k1", "k1_alone", "k2", "pipeline", "loop")}
    numba.set_num_threads(cores)
    counts = dict(k1=args.cases, k1_alone=args.cases, k2=args.cases, pipeline=args.cases,
                  loop=args.loop_cases)
    rate = {k: counts[k] / min(timings[k]) for k in counts}  # best of the repeats
    typical = {k: counts[k] / statistics.median(timings[k]) for k in counts}
    t = {"pack": statistics.median(timings["pack"])}

    # solve_ivp per case, and the check that it agrees with the batched kernel
    ivp, ivp_times = [], []
    for s in cases[:args.ivp_cases]:
        start = time.perf_counter()
        ivp.append(solve_ivp_case(s))
        ivp_times.append(time.perf_counter() - start)
    rate["ivp"], typical["ivp"] = 1 / min(ivp_times), 1 / statistics.median(ivp_times)
    table = batch.run(crossings[:args.ivp_cases])
    worst = max(abs(m["passenger seat: peak |a|"] / table["y_s2_ddot_peak [m/s^2]"][i] - 1)
                for i, (m, _) in enumerate(ivp))

    print(f"\nrates: best of {args.repeats} interleaved repeats (median in brackets); "
          "speed-ups: the median (min) of the ratios paired round by round, wall time; "
          "the verdicts use the median")

    def both(k):
        return f"{rate[k]:.1f} ({typical[k]:.1f})"

    def speedup(a, b):
        """median, min over the rounds of rate_a / rate_b = (t_b / n_b) / (t_a / n_a)."""
        ratios = [(tb / counts[b]) / (ta / counts[a])
                  for ta, tb in zip(timings[a], timings[b], strict=True)]
        return statistics.median(ratios), min(ratios)

    row("batched kernel, 1 thread [crossings/s]", both("k1"))
    row("batched kernel, 1 thread, one case per call [crossings/s]", both("k1_alone"))
    mid, low = speedup("k1", "k1_alone")
    row("  CASES cases per call (rk4_bonded_cases) / one per call, 1 thread",
        f"{mid:.2f} (min {low:.2f})")
    row("batched kernel, 2 threads [crossings/s]", both("k2"))
    mid, low = speedup("k2", "k1")
    row("  2 threads / 1 thread", f"{mid:.2f} (min {low:.2f})", ">= 1.8", mid >= 1.8)
    if c_threads:  # the same work on both sides: one thread's time / two threads'
        low, mid = paired.ratio("c1", "c2", "wall")
        row("  the machine's two-core scaling: the hand-written C, 2 threads / 1 thread "
            "(independent crossings)", f"{mid:.2f} (min {low:.2f})")
    else:
        row("  the machine's two-core scaling: not measured (no C compiler, or one core)", "-")
    row("packing (initial states, Wk sections) per case [ms]",
        f"{1e3 * t['pack'] / args.cases:.2f}")
    row("sweep pipeline (prepare + batch.run), 2 threads [crossings/s]", both("pipeline"))
    row("Python loop over Crossing.run() + metrics [crossings/s]", both("loop"))
    mid, low = speedup("k2", "loop")
    row("  batched kernel (2 threads) / Python loop", f"{mid:.1f} (min {low:.1f})", ">= 5",
        mid >= 5)
    mid, low = speedup("pipeline", "loop")
    row("  sweep pipeline (2 threads) / Python loop", f"{mid:.1f} (min {low:.1f})")
    row(f"solve_ivp RK45 per case [crossings/s] ({ivp[0][1]} rhs calls)", both("ivp"))
    row("  batched kernel (2 threads) / solve_ivp", f"{rate['k2'] / rate['ivp']:.0f} "
        f"({typical['k2'] / typical['ivp']:.0f})")
    row("  solve_ivp vs batched: peak passenger-seat accel. rel. diff", f"{worst:.1e}",
        "<= 1e-3", worst <= 1e-3)
    whole_command(args, rate["k2"], typical["k2"], cores)
    load = os.getloadavg()
    fails = [r[0].strip() for r in ROWS if r[3] == "FAIL"]
    print(f"{sum(r[3] == 'PASS' for r in ROWS)} PASS, {len(fails)} FAIL"
          + (f" ({'; '.join(fails)})" if fails else "") + f"; load average {load[0]:.2f} after")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
