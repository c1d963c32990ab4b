"""vbi's performance against its targets, measured side by side in one run (`make bench`).

A report, not a test: it prints the environment, then one table with each measure, its
target and PASS/FAIL, and exits 0 whatever the verdicts. Every timing goes through
bench/timing.py (thread CPU time, contenders interleaved round by round, paired ratios:
min and median); cold costs are measured in fresh processes. What each line means and
how it is measured: bench/README.md.
"""

from __future__ import annotations

import importlib
import os
import platform
import re
import statistics
import sys
import tempfile
import time
import traceback
from collections import defaultdict
from pathlib import Path

# one BLAS thread, as `vbi` itself sets (vbi/cli.py): the crossings timed here are what
# `vbi simulate` pays (the FE eigensolve with OpenBLAS threads on a shared machine is slower)
for _variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

import numba  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402

import vbi  # noqa: E402
from vbi import motion, stability  # noqa: E402
from vbi import road as road_module  # noqa: E402
from vbi.params import Scenario  # noqa: E402
from vbi.result import Result  # noqa: E402

crossing_module = importlib.import_module("vbi.crossing")
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import baseline  # noqa: E402  (bench/baseline.py, next to this file)
import c_reference  # noqa: E402
import timing  # noqa: E402

ROUNDS = 9  # rounds of interleaved in-process timings
STEP_MODES = (4, 16, 64)
STEP_DT = 2.5e-4  # s: RK4 is stable for all of STEP_MODES (limit ~5e-4 s at n = 64)
STEP_TARGET = 1.3  # kernel / C per RK4 step
CROSSING_TARGET = 1.5  # one default crossing / the kernel alone
CROSSING_DTS = (1e-3, 1e-4)  # s
BASELINE_DT = 1e-3  # s: the vbi run the SciPy baselines are compared with
AGREEMENT = 1e-10  # C vs kernel: max |difference| / peak
#: C variants that each do one thing the generated kernel's way (bench/c/rk4_core.h)
C_VARIANTS = {
    "SERIAL_SHAPES": "shapes: sin + cos per contact and instant, serial recurrence",
    "SERIAL_SUMS": "modal loops apart, one accumulator per sum, no vectors",
    "STAGE_ROAD": "the road read at every stage, 8 lookups per step instead of 4",
}
VARIANT_MODES = (4, 64)
IMPORT_ROWS = 8  # packages listed from the import profile
PYTHON = sys.executable
CLI = Path(PYTHON).parent / "vbi"
ROOT = HERE.parent

rows = []  # (section, measure, value, target, verdict)
LIB = None  # the half car's C reference, once built (None: no C compiler)
LIBS = {}  # every model's C reference, by model
VARIANTS = {}  # the half car's profiling variants, by -D switch


def row(section, measure, value, target="-", verdict="info"):
    rows.append((section, measure, value, target, verdict))
    print(f"  {measure}: {value}" + (f"  [target {target}: {verdict}]" if target != "-" else ""),
          flush=True)


def verdict(ok: bool) -> str:
    return "PASS" if ok else "FAIL"


def load_average() -> float:
    return os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")


def scenario(road="C", dt=1e-3, modes=4, model=None) -> Scenario:
    """The paper's scenario (half car at 72 km/h over the 100 m bridge), varied (`model`:
    another library vehicle, with its defaults)."""
    vehicle = {} if model is None else {"vehicle.model": model}
    return Scenario().replace(**{"road.class": road, "run.dt": dt, "bridge.modes": modes,
                                 **vehicle})


def last_line(text: str) -> str:
    lines = text.strip().splitlines()
    return lines[-1] if lines else "(no output)"


def clear_caches():
    """Forget what vbi keeps in the process between crossings (the bridges built from a
    [bridge] section, their parsed layout and highest sine frequency, the stability
    verdicts, the ISO 8608 amplitudes and phases, the road FFT's twiddle table, the road
    tables kept for common roads, a model's parameter fields), so that a timed crossing pays
    what the first one of a `vbi simulate` pays."""
    from vbi import params
    from vbi.bridge import config

    config._build.cache_clear()
    config._layout.cache_clear()
    config._sine_frequency_limit.cache_clear()
    crossing_module._STABILITY.clear()
    road_module._iso8608_amplitudes.cache_clear()
    road_module._kept_phases.cache_clear()
    road_module.clear_kept_tables()
    road_module._random_phases.cache_clear()
    params._MODEL_FIELDS.clear()


def histories(c):
    x0 = c.initial_state()
    return (x0, np.zeros((c.time.size, x0.size)), np.zeros((c.time.size, x0.size // 2)),
            np.zeros((c.time.size, len(c.kernel.OUTPUT_NAMES))))


def rk4_call(c):
    """The kernel's fused RK4 loop over the crossing's grid, arrays allocated beforehand."""
    x0, states, accelerations, outputs = histories(c)
    limits, contact, events = c.state_limits(), np.ones(c.kernel.N_CONTACTS), np.full((1, 4), 0.0)
    return lambda: c.kernel.rk4(c.time, x0, c.params, c.bridge_array, c.road, limits, False,
                                contact, events, states, accelerations, outputs)


def road_then_kernel(c):
    """The floor of a cold crossing: its road table computed from its harmonics, as the
    crossing gets it (Crossing.road_for: road.shared_table, which computes it anew:
    clear_caches runs before each timed call), then the kernel alone on arrays allocated
    beforehand; no other set-up."""
    kernel = rk4_call(c)

    def call():
        c.road_for(c.scenario.road, c.harmonics)
        kernel()
    return call


def ratio_text(t: timing.Timings, a, b, clock="thread") -> str:
    low, mid = t.ratio(a, b, clock)
    return f"{mid:.2f} (min {low:.2f})"


# --- the sections ------------------------------------------------------------------------


def environment():
    cpus = os.cpu_count()
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else cpus
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    model = "?"
    try:
        model = next(line.split(":", 1)[1].strip() for line in
                     Path("/proc/cpuinfo").read_text().splitlines()
                     if line.startswith("model name"))
    except (OSError, StopIteration):
        model = platform.processor() or "?"
    print(f"python {platform.python_version()} on {platform.machine()} {platform.system()}; "
          f"CPU: {model}; {cpus} CPUs ({usable} usable); load average {load[0]:.2f} "
          f"{load[1]:.2f} {load[2]:.2f}")
    print(f"numpy {np.__version__}, numba {numba.__version__}, scipy {scipy.__version__}, "
          f"vbi {vbi.__version__}; NUMBA_CACHE_DIR="
          f"{os.environ.get('NUMBA_CACHE_DIR', '(default)')}")
    print("timings: thread CPU time unless a line says wall; ratios paired round by round, "
          "median (min)")
    if timing.BYTECODE_WAS_OFF:
        print(timing.BYTECODE_NOTE)
    if load[0] > 0.5 * usable:
        print(f"NOTE: load average {load[0]:.2f} on {usable} CPUs: other work is running; "
              "absolute times are noisy, read the paired ratios.")
    return load


def set_up():
    """Load (or compile) the kernels once; build the C reference."""
    global LIB, LIBS
    start = time.perf_counter()
    vbi.Crossing(scenario("C", 1e-3)).run()
    row("0", "warm-up: first crossing (numba cache load or compile), wall",
        f"{time.perf_counter() - start:.2f} s")
    if c_reference.compiler() is None:
        row("0", "C reference: no C compiler ($CC or cc) found; the C lines are skipped", "-")
        return
    start = time.perf_counter()
    folder = tempfile.mkdtemp(prefix="vbi-bench-c-")
    LIBS = {model: c_reference.build(model, folder=folder) for model in c_reference.MODELS}
    LIB = LIBS["half_car"]
    row("0", f"C references built ({', '.join(c_reference.MODELS)}): "
        f"{c_reference.compiler_version()} {' '.join(c_reference.CFLAGS)}",
        f"{time.perf_counter() - start:.2f} s")
    for define in C_VARIANTS:
        VARIANTS[define] = c_reference.build("half_car", (define,), folder=folder)


def kernel_against_c():
    """ns per RK4 step, generated kernel vs the hand-written C, n = 4, 16, 64."""
    crossings, calls = {}, {}
    for n in STEP_MODES:
        c = vbi.Crossing(scenario("C", STEP_DT, n))  # raises if STEP_DT is unstable for n
        crossings[n] = c
        calls[f"kernel {n}"] = rk4_call(c)
        if LIB is not None:
            calls[f"C {n}"] = c_reference.rk4_call(LIB, c_reference.c_inputs(LIB, c))
        if n in VARIANT_MODES:
            for define, lib in VARIANTS.items():
                calls[f"{define} {n}"] = c_reference.rk4_call(lib,
                                                              c_reference.c_inputs(lib, c))
    t = timing.paired(calls, rounds=ROUNDS)
    cost = {}
    for n in STEP_MODES:
        steps = crossings[n].time.size - 1
        cost[n] = t.median(f"kernel {n}") / steps * 1e9
        limit = stability.step_limit(*crossings[n].stability_bounds())
        if LIB is None:
            row("1", f"n = {n:2d}: kernel ns per step (dt {STEP_DT:g} s, stable <= "
                f"{limit:.2g} s)", f"{cost[n]:.0f}")
            continue
        c_cost = t.median(f"C {n}") / steps * 1e9
        row("1", f"n = {n:2d}: kernel / C per RK4 step, paired (kernel {cost[n]:.0f} ns, "
            f"C {c_cost:.0f} ns)", ratio_text(t, f"kernel {n}", f"C {n}"),
            f"<= {STEP_TARGET}", verdict(t.ratio(f"kernel {n}", f"C {n}")[1] <= STEP_TARGET))
    lo, mid, hi = STEP_MODES
    b = (cost[hi] - cost[lo]) / (hi - lo)
    a = cost[lo] - b * lo
    off = abs(cost[mid] - (a + b * mid)) / cost[mid]
    row("1", f"kernel cost({hi})/cost({lo})   (n ratio {hi / lo:g})",
        f"{cost[hi] / cost[lo]:.2f}", f"<= {hi / lo:g}", verdict(cost[hi] / cost[lo] <= hi / lo))
    row("1", f"kernel cost({mid}) off the line a + b n (a {a:.0f} ns, b {b:.1f} ns/mode)",
        f"{100 * off:.0f} %", "<= 25 %", verdict(off <= 0.25))
    if LIB is None:
        return
    for define, what in C_VARIANTS.items():
        costs = [f"n {n}: {t.ratio(f'{define} {n}', f'C {n}')[1]:.2f}" for n in VARIANT_MODES]
        row("1", f"C variant {define} / C, paired: {what}", "; ".join(costs))
    for label, s, blocks in (("paper's scenario (class A, n 4, dt 1e-3 s)", Scenario(), False),
                             ("class C (n 4, dt 1e-3 s)", scenario("C"), False),
                             (f"class C, n 64, dt {STEP_DT:g} s (modes by block)",
                              scenario("C", STEP_DT, 64), True)):
        worst = agreement(vbi.Crossing(s), blocks)
        row("1", f"C vs kernel, max |diff| / peak: {label}", f"{worst:.1e}",
            f"<= {AGREEMENT:g}", verdict(worst <= AGREEMENT))


def every_model_against_c():
    """Each library model's kernel against its own hand-written C, per RK4 step at
    n = 4, 16, 64 (class C, dt STEP_DT), all interleaved in one paired timing; and the
    two's agreement on class C at n = 4."""
    from vbi.kernels import available_models

    if not LIBS:  # no C compiler: row 0 says so
        return
    others = [m for m in available_models() if m != "half_car"]
    for model in others:
        if model not in LIBS:
            row("1", f"{model}: no hand-written C ({c_reference.WITHOUT_C.get(model, '-')})",
                "-")
    models = [m for m in others if m in LIBS]
    crossings, calls = {}, {}
    for model in models:
        for n in STEP_MODES:
            c = vbi.Crossing(scenario("C", STEP_DT, n, model))
            crossings[model, n] = c
            calls[f"kernel {model} {n}"] = rk4_call(c)
            calls[f"C {model} {n}"] = c_reference.rk4_call(LIBS[model],
                                                           c_reference.c_inputs(LIBS[model], c))
    t = timing.paired(calls, rounds=ROUNDS)
    for model in models:
        ratios = [t.ratio(f"kernel {model} {n}", f"C {model} {n}") for n in STEP_MODES]
        c_ns = [t.median(f"C {model} {n}") / (crossings[model, n].time.size - 1) * 1e9
                for n in STEP_MODES]
        row("1", f"{model}: kernel / C per RK4 step at n = "
            f"{', '.join(map(str, STEP_MODES))} (C {', '.join(f'{ns:.0f}' for ns in c_ns)} ns)",
            ", ".join(f"{mid:.2f} ({low:.2f})" for low, mid in ratios), f"<= {STEP_TARGET}",
            verdict(max(mid for _, mid in ratios) <= STEP_TARGET))
    worst = {model: agreement(vbi.Crossing(scenario("C", model=model)), lib=LIBS[model])
             for model in models}
    model = max(worst, key=worst.get)
    row("1", f"C vs kernel, max |diff| / peak, class C, n 4, each of the {len(models)} "
        f"(largest: {model})", f"{worst[model]:.1e}", f"<= {AGREEMENT:g}",
        verdict(worst[model] <= AGREEMENT))


def agreement(crossing, modes_by_block=False, lib=None) -> float:
    """max over history columns of max |kernel - C| / max |kernel|; with modes_by_block the
    modal columns are measured against the largest of their kind (q, q', q'') instead
    (the high modes' q'' is a small residual of much larger terms): tests/test_c_reference.py."""
    lib = LIB if lib is None else lib
    inputs = c_reference.c_inputs(lib, crossing)
    kernel, _ = c_reference.kernel_histories(crossing, inputs)
    c = c_reference.histories(inputs)
    c_reference.rk4(lib, inputs, *c)
    nv = crossing.kernel.N_VEHICLE
    nq = nv + crossing.n_modes
    worst = 0.0
    for k, cc, block_starts in zip(kernel, c, ((nv, nq + nv), (nv,), ()), strict=True):
        blocks = [range(s, s + crossing.n_modes) for s in block_starts] if modes_by_block \
            else []
        in_block = {j for b in blocks for j in b}
        for j in range(k.shape[1]):
            if j not in in_block:
                peak = np.abs(k[:, j]).max()
                worst = max(worst, np.abs(k[:, j] - cc[:, j]).max() / peak if peak else 0.0)
        for b in blocks:
            cols = list(b)
            worst = max(worst, np.abs(k[:, cols] - cc[:, cols]).max() / np.abs(k[:, cols]).max())
    return worst


#: what Crossing(scenario).run() spends its time in: (owner, attribute) per part
def crossing_parts():
    crossing = crossing_module.Crossing
    return {
        "scenario validation": (Scenario, "validate"),
        "road harmonics (ISO 8608 draw)": (road_module, "from_config"),
        "road table": (road_module, "road_table"),
        "time grid": (motion, "step_grid"),
        "stability check (bound over the crossing)": (crossing, "_check_stability"),
        "initial state (static equilibrium)": (crossing, "initial_state"),
        "kernel rk4 inside run (fresh histories)": (crossing_module, "rk4"),
        "Result (columns, metadata)": (Result, "from_kernel"),
    }


def crossing_against_kernel():
    """One default crossing end to end vs the kernel alone, and where the rest goes."""
    s = Scenario()  # the paper's scenario: what `vbi simulate` runs by default
    c = vbi.Crossing(s)
    t = timing.paired({"crossing": lambda: vbi.Crossing(s).run(), "kernel": rk4_call(c),
                       "road and kernel": road_then_kernel(c)},
                      rounds=ROUNDS, before=clear_caches)
    steps = c.time.size - 1
    row("2", f"default crossing: Crossing(scenario).run() / kernel rk4 alone ({steps} steps; "
        f"{t.median('crossing') * 1e3:.2f} ms vs {t.median('kernel') * 1e3:.2f} ms)",
        ratio_text(t, "crossing", "kernel"), f"<= {CROSSING_TARGET}",
        verdict(t.ratio("crossing", "kernel")[1] <= CROSSING_TARGET))
    row("2", "  floor: the crossing's road table (cold) then the kernel, no other set-up / "
        f"kernel alone ({t.median('road and kernel') * 1e3:.2f} ms)",
        ratio_text(t, "road and kernel", "kernel"))
    process_over_thread = t.median("crossing", "process") / t.median("crossing")
    row("2", "  crossing: process CPU / thread CPU (> 1: other threads work, e.g. BLAS)",
        f"{process_over_thread:.2f}")
    # the breakdown: the same crossing, instrumented, rounds of its own
    totals, spent = defaultdict(list), []
    missing = []
    for _ in range(ROUNDS):
        clear_caches()
        with timing.Attribution(crossing_parts()) as parts:
            start = time.thread_time_ns()
            vbi.Crossing(s).run()
            spent.append((time.thread_time_ns() - start) * 1e-9)
        missing = parts.missing
        for name, seconds in parts.totals.items():
            totals[name].append(seconds)
    total = statistics.median(spent)
    kernel_alone = t.median("kernel")
    accounted = 0.0
    for name, samples in totals.items():
        if name in missing:
            row("2", f"  of which {name}: (not found in this vbi)", "-")
            continue
        part = statistics.median(samples)
        accounted += part
        row("2", f"  of which {name}", f"{part * 1e3:.2f} ms = {100 * part / total:.0f} %")
    rest = total - accounted
    row("2", "  of which the rest (Crossing set-up: parameters, events, checks)",
        f"{rest * 1e3:.2f} ms = {100 * rest / total:.0f} %")
    inside = statistics.median(totals["kernel rk4 inside run (fresh histories)"]) \
        if "kernel rk4 inside run (fresh histories)" not in missing else float("nan")
    row("2", "  kernel inside run / kernel alone (first touch of the new history arrays)",
        f"{inside / kernel_alone:.2f}")
    # road cost: class C against a smooth road, at two steps
    scenarios = {(dt, road): scenario(road, dt) for dt in CROSSING_DTS for road in ("smooth", "C")}
    t = timing.paired({f"{dt} {road}": (lambda s=s: vbi.Crossing(s).run())
                       for (dt, road), s in scenarios.items()}, rounds=5, before=clear_caches)
    for dt in CROSSING_DTS:
        row("2", f"crossing class C / smooth road, dt {dt:g} s "
            f"({t.median(f'{dt} C') * 1e3:.1f} ms vs {t.median(f'{dt} smooth') * 1e3:.1f} ms)",
            ratio_text(t, f"{dt} C", f"{dt} smooth"), "<= 3",
            verdict(t.ratio(f"{dt} C", f"{dt} smooth")[1] <= 3))


def peak_difference(accelerations, result) -> float:
    """Worse relative difference of the peak |acceleration| of the two seats."""
    worst = 0.0
    for j, column in ((2, "y_s1_ddot"), (3, "y_s2_ddot")):
        reference = np.abs(accelerations[:, j]).max()
        worst = max(worst, abs(np.abs(result[column]).max() - reference) / reference)
    return worst


def against_scipy():
    """scipy solve_ivp: on vbi's own compiled rhs (honest), and on a lambdified NumPy rhs."""
    s = scenario("C", BASELINE_DT)
    crossing = vbi.Crossing(s)
    result = crossing.run()
    # the honest line: the same compiled equations, adaptive RK45 against fixed-step RK4
    honest = {}

    def kernel_rhs():
        honest["out"] = baseline.solve_kernel_rhs(crossing)

    t = timing.paired({"solve_ivp": kernel_rhs, "kernel": rk4_call(crossing),
                       "crossing": lambda: vbi.Crossing(s).run()}, rounds=3, warmup=0,
                      number={"solve_ivp": 1, "kernel": 5, "crossing": 5}, before=clear_caches)
    _, accelerations, evaluations = honest["out"]
    worst = peak_difference(accelerations, result)
    row("3", f"solve_ivp RK45 on kernel.rhs vs vbi RK4: peak seat accel. (class C, dt "
        f"{BASELINE_DT:g} s)", f"{worst:.1e} rel", "<= 1e-3", verdict(worst <= 1e-3))
    row("3", f"solve_ivp RK45 on kernel.rhs ({evaluations} rhs calls, {t.median('solve_ivp'):.3f}"
        f" s) / kernel rk4 ({t.median('kernel') * 1e3:.1f} ms)",
        ratio_text(t, "solve_ivp", "kernel"))
    row("3", f"solve_ivp RK45 on kernel.rhs / vbi crossing ({t.median('crossing') * 1e3:.1f} ms)",
        ratio_text(t, "solve_ivp", "crossing"))
    # the ordinary way: lambdified NumPy matrices (set-up untimed)
    spent = time.perf_counter()
    system = baseline.LambdifiedHalfCar(modes=4)
    row("3", "lambdified baseline set-up: derive + lambdify (untimed, wall)",
        f"{time.perf_counter() - spent:.1f} s")
    solved = {}

    def lambdified():
        solved["out"] = baseline.solve_crossing(system, crossing.params, crossing.bridge,
                                                s.road, crossing.nodes, crossing.time)

    t = timing.paired({"baseline": lambdified, "vbi": lambda: vbi.Crossing(s).run()},
                      rounds=3, warmup=0, number={"baseline": 1, "vbi": 5},
                      before=clear_caches)
    states, harmonics, evaluations = solved["out"]
    post = time.thread_time()
    accelerations = baseline.accelerations(system, crossing.params, crossing.bridge, harmonics,
                                           crossing.nodes, crossing.time, states)
    post = time.thread_time() - post
    worst = peak_difference(accelerations, result)
    row("3", "lambdified NumPy RK45 vs vbi RK4: peak seat accel.", f"{worst:.1e} rel",
        "<= 1e-3", verdict(worst <= 1e-3))
    low, mid = t.ratio("baseline", "vbi")
    row("3", f"lambdified NumPy RK45 / vbi crossing ({evaluations} rhs calls; "
        f"{t.median('baseline'):.2f} s vs {t.median('vbi') * 1e3:.1f} ms)",
        f"{mid:.0f} (min {low:.0f})", ">= 300", verdict(mid >= 300))
    row("3", f"  with the baseline's accelerations at vbi's grid (+{post:.2f} s, one run)",
        f"{(t.median('baseline') + post) / t.median('vbi'):.0f}")


def import_profile(argv, env=None, cwd=None) -> list[tuple[str, float]]:
    """Self time (s) of the imports of `python -X importtime argv`, summed per package
    (numpy.f2py, numba.core, ... : the first two components), largest first."""
    done = timing.run_once([PYTHON, "-X", "importtime", *argv], env=env, cwd=cwd)
    per = defaultdict(float)
    for line in done.stderr.splitlines():
        m = re.match(r"import time:\s+(\d+) \|\s+\d+ \| *(\S+)", line)
        if m:
            per[".".join(m.group(2).split(".")[:2])] += int(m.group(1)) * 1e-6
    return sorted(per.items(), key=lambda item: -item[1])


FIRST_RUN_PROBE = """
import time
t0, w0 = time.thread_time(), time.perf_counter()
import vbi
t1, w1 = time.thread_time(), time.perf_counter()
vbi.Crossing(vbi.Scenario()).run()
t2, w2 = time.thread_time(), time.perf_counter()
print(t1 - t0, w1 - w0, t2 - t1, w2 - w1)
"""

STARTUP_PROBE = """
import sys
from vbi import cli
cli.build_parser()
heavy = ("numba", "scipy.signal", "scipy.stats", "scipy.integrate", "matplotlib", "sympy")
print(",".join(m for m in heavy if m in sys.modules) or "none")
"""

IMPORT_PROBE = """
import sys
import vbi
heavy = [m for m in ("sympy", "jinja2") if m in sys.modules]
vbi.simulate()
heavy_after_run = [m for m in ("sympy", "jinja2") if m in sys.modules]
print(",".join(heavy) or "-", ",".join(heavy_after_run) or "-")
"""


def command_line():
    """`vbi simulate` and `import vbi` as a user pays them: fresh processes."""
    with tempfile.TemporaryDirectory(prefix="vbi-bench-numba-") as cache, \
            tempfile.TemporaryDirectory(prefix="vbi-bench-cwd-") as cwd:
        warm_env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        commands = {"simulate": [str(CLI), "simulate"],
                    "import vbi": [PYTHON, "-c", "import vbi"],
                    "python": [PYTHON, "-c", "pass"]}
        cold, _ = timing.processes({"simulate": commands["simulate"]}, rounds=1, env=warm_env,
                                   cwd=cwd)
        probe_cold = timing.run_once([PYTHON, "-c", FIRST_RUN_PROBE],
                                     env=dict(os.environ, NUMBA_CACHE_DIR=tempfile.mkdtemp(
                                         prefix="vbi-bench-numba-", dir=cwd)), cwd=cwd)
        t, _ = timing.processes(commands, rounds=5, env=warm_env, cwd=cwd)
        probe = timing.run_once([PYTHON, "-c", FIRST_RUN_PROBE], env=warm_env, cwd=cwd)
        imports = import_profile([str(CLI), "simulate"], warm_env, cwd)
        sweep = [str(CLI), "sweep", str(ROOT / "examples" / "small_study.toml"), "--out",
                 str(Path(cwd) / "small.parquet")]
        cold_sweep, swept = timing.processes({"sweep": sweep}, rounds=1, env=dict(
            os.environ, NUMBA_CACHE_DIR=tempfile.mkdtemp(prefix="vbi-bench-numba-", dir=cwd)),
            cwd=cwd)
    row("4", "vbi simulate, empty numba cache (compiles): whole process, wall "
        f"(CPU {cold.median('simulate', 'cpu'):.2f} s)", f"{cold.median('simulate', 'wall'):.2f} s",
        "< 5 s", verdict(cold.median("simulate", "wall") < 5))
    row("4", "vbi simulate, warm cache: whole process, wall, median of 5 "
        f"(CPU {t.median('simulate', 'cpu'):.2f} s)", f"{t.median('simulate', 'wall'):.2f} s",
        "< 1.5 s", verdict(t.median("simulate", "wall") < 1.5))
    if swept["sweep"].returncode:
        row("4", f"vbi sweep (empty cache) failed: {last_line(swept['sweep'].stderr)}", "-")
    else:
        row("4", "vbi sweep examples/small_study.toml (24 cases), empty numba cache: whole "
            f"process, wall (CPU {cold_sweep.median('sweep', 'cpu'):.2f} s)",
            f"{cold_sweep.median('sweep', 'wall'):.2f} s")
    row("4", f"python -c 'import vbi': whole process, wall (CPU {t.median('import vbi', 'cpu'):.2f}"
        f" s; bare python {t.median('python', 'wall') * 1e3:.0f} ms)",
        f"{t.median('import vbi', 'wall'):.2f} s")
    row("4", "  vbi simulate / import vbi, paired (wall)", ratio_text(t, "simulate", "import vbi",
                                                                      "wall"))
    for label, done in (("warm", probe), ("empty", probe_cold)):
        if done.returncode:
            row("4", f"first crossing probe ({label} cache) failed: {last_line(done.stderr)}",
                "-")
            continue
        imp_cpu, imp_wall, run_cpu, run_wall = map(float, done.stdout.split())
        row("4", f"  fresh process, {label} numba cache: import vbi {imp_cpu:.2f} s CPU, first "
            f"crossing (kernel load, run) CPU", f"{run_cpu:.2f} s (wall {run_wall:.2f} s)")
    if imports:
        row("4", "  imports of a warm vbi simulate (-X importtime, self time): all",
            f"{sum(s for _, s in imports) * 1e3:.0f} ms")
        for name, seconds in imports[:IMPORT_ROWS]:
            row("4", f"    of which {name}.*", f"{seconds * 1e3:.0f} ms")
    done = timing.run_once([PYTHON, "-c", STARTUP_PROBE])
    loaded = done.stdout.strip() if done.returncode == 0 else f"? ({last_line(done.stderr)})"
    row("4", f"  heavy modules the parser alone loads: {loaded}", "-")
    done = timing.run_once([PYTHON, "-c", IMPORT_PROBE])
    if done.returncode:
        raise RuntimeError(f"the import probe exited {done.returncode}: {last_line(done.stderr)}")
    heavy, heavy_after = (set(x.split(",")) - {"-"} for x in done.stdout.split())
    row("4", "modules sympy/jinja2 after import vbi", ", ".join(sorted(heavy)) or "none", "none",
        verdict(not heavy))
    row("4", "modules sympy/jinja2 after vbi.simulate()",
        ", ".join(sorted(heavy_after)) or "none", "none", verdict(not heavy_after))


def generate_cost():
    """`make generate`'s work, `python -m vbi.derivation generate`, into a scratch folder."""
    with tempfile.TemporaryDirectory(prefix="vbi-bench-generate-") as out:
        t, last = timing.processes(
            {"generate": [PYTHON, "-m", "vbi.derivation", "generate", "--out", out]}, rounds=1)
    row("5", f"make generate's work, whole process, wall (CPU {t.median('generate', 'cpu'):.1f} s)",
        f"{t.median('generate', 'wall'):.1f} s")
    row("5", f"  its own report: {last_line(last['generate'].stdout)}", "-")


FE_TARGET = 1.3  # a crossing on the FE bridge / on the analytic bridge, same n


def fe_against_analytic():
    """The paper's span as its FE Hermite table (bridge.method = "fe", automatic mesh)
    against its analytic sines, same n, class C, dt STEP_DT: the kernel's RK4 loop alone,
    then the whole crossing (the FE eigensolve included: from_config's cache is cleared
    before each), then the crossing with the bridge already built (a study's second case)."""
    from vbi.bridge import from_config

    crossings, calls, whole, warm = {}, {}, {}, {}
    for n in STEP_MODES:
        for kind in ("analytic", "fe"):
            s = scenario("C", STEP_DT, n).replace(**{"bridge.method": kind})
            c = vbi.Crossing(s)
            crossings[kind, n] = c
            calls[f"{kind} {n}"] = rk4_call(c)
            whole[f"{kind} {n}"] = lambda s=s: vbi.Crossing(s).run()
            warm[f"{kind} {n}"] = lambda s=s: vbi.Crossing(s).run()
    kernel = timing.paired(calls, rounds=ROUNDS)
    crossing = timing.paired(whole, rounds=5, before=clear_caches)
    cached = timing.paired(warm, rounds=5)
    for n in STEP_MODES:
        fe = crossings["fe", n]
        steps = fe.time.size - 1
        a, b = f"fe {n}", f"analytic {n}"
        row("6", f"n = {n:2d} ({fe.bridge.description.split(', ')[-1]}): FE / analytic, kernel "
            f"rk4 alone ({kernel.median(a) / steps * 1e9:.0f} vs "
            f"{kernel.median(b) / steps * 1e9:.0f} ns per step)", ratio_text(kernel, a, b),
            f"<= {FE_TARGET}", verdict(kernel.ratio(a, b)[1] <= FE_TARGET))
        row("6", f"n = {n:2d}: FE / analytic, whole crossing, bridge built "
            f"({crossing.median(a) * 1e3:.1f} vs {crossing.median(b) * 1e3:.1f} ms)",
            ratio_text(crossing, a, b), f"<= {FE_TARGET}",
            verdict(crossing.ratio(a, b)[1] <= FE_TARGET))
        row("6", f"n = {n:2d}: FE / analytic, whole crossing, bridge cached "
            f"({cached.median(a) * 1e3:.1f} vs {cached.median(b) * 1e3:.1f} ms)",
            ratio_text(cached, a, b))
        clear_caches()
        section = crossings["fe", n].scenario.bridge
        build = timing.paired({"fe": lambda section=section: from_config(section)}, rounds=3,
                              before=clear_caches)
        row("6", f"  n = {n:2d}: of which the FE bridge (mesh, eigsh, damping)",
            f"{build.median('fe') * 1e3:.1f} ms")


TRAFFIC_VEHICLES = (1, 2, 4, 8)
TRAFFIC_LINEARITY = 1.3  # largest / smallest cost per added vehicle


def traffic_call(t):
    """The traffic kernel's RK4 loop over a Traffic's grid, arrays allocated beforehand."""
    from vbi.generated import traffic

    args = t.kernel_arguments()
    n = args["state0"].size
    states, accelerations = np.zeros((t.time.size, n)), np.zeros((t.time.size, n // 2))
    outputs = np.zeros((t.time.size, args["n_outputs"]))
    return lambda: traffic.rk4(t.time, args["state0"], args["layout"], args["params"],
                               args["const"], args["roads"], args["road_start"], args["offsets"],
                               t.bridge_array, args["limits"], states, accelerations, outputs)


def traffic_per_vehicle():
    """A convoy of N paper half cars (5 m apart) on the paper's bridge, class C, n = 4,
    dt STEP_DT: the traffic kernel's cost per RK4 step for N = 1, 2, 4, 8, its increase
    per added vehicle, and one vehicle against the half car's own kernel."""
    from vbi.traffic import Traffic

    runs, calls = {}, {}
    for count in TRAFFIC_VEHICLES:
        s = scenario("C", STEP_DT, 4)
        for i in range(1, count + 1):
            s = s.replace(**{f"vehicles.{i}.model": "half_car"})
            if i > 1:
                s = s.replace(**{f"vehicles.{i}.gap": 5.0})
        runs[count] = Traffic(s.validate())
        calls[f"{count} vehicles"] = traffic_call(runs[count])
    single = vbi.Crossing(scenario("C", STEP_DT, 4))
    calls["single kernel"] = rk4_call(single)
    t = timing.paired(calls, rounds=ROUNDS)
    per_step = {n: t.median(f"{n} vehicles") / (runs[n].time.size - 1) for n in runs}
    for n in TRAFFIC_VEHICLES:
        row("7", f"{n} vehicle{'s' if n > 1 else ' '}: traffic kernel per RK4 step",
            f"{per_step[n] * 1e9:.0f} ns")
    added = [(per_step[b] - per_step[a]) / (b - a)
             for a, b in zip(TRAFFIC_VEHICLES[:-1], TRAFFIC_VEHICLES[1:], strict=True)]
    spread = max(added) / min(added)
    row("7", "cost per added vehicle, 1->2, 2->4, 4->8 (ns per step): "
        + ", ".join(f"{a * 1e9:.0f}" for a in added) + "; largest / smallest",
        f"{spread:.2f}", f"<= {TRAFFIC_LINEARITY}", verdict(spread <= TRAFFIC_LINEARITY))
    steps = single.time.size - 1
    row("7", f"1 vehicle: traffic kernel / the half car's own kernel "
        f"({t.median('single kernel') / steps * 1e9:.0f} ns per step)",
        f"{per_step[1] / (t.median('single kernel') / steps):.2f}")


SECTIONS = (
    ("0", "set-up: kernels warm, C reference built", set_up),
    ("1", "the generated kernel against the hand-written C, per RK4 step", kernel_against_c),
    ("1", "every library model's kernel against its own hand-written C", every_model_against_c),
    ("2", "one crossing end to end against the kernel alone", crossing_against_kernel),
    ("3", "against scipy solve_ivp", against_scipy),
    ("4", "start-up: vbi simulate and import vbi in fresh processes", command_line),
    ("5", "the symbolic stage: make generate", generate_cost),
    ("6", "a crossing on the FE bridge against one on the analytic bridge, same n",
     fe_against_analytic),
    ("7", "traffic: the cost per RK4 step against the number of vehicles", traffic_per_vehicle),
)


def print_table(load_before, loads, seconds):
    load_after = load_average()
    width = max(len(r[1]) for r in rows)
    value_width = max(len(r[2]) for r in rows)
    line = "=" * (width + value_width + 28)
    print(f"\n{line}\nvbi bench: results (load average {load_before[0]:.2f} before, "
          f"{load_after:.2f} after, {os.cpu_count()} CPUs; {seconds:.0f} s)\n{line}")
    print(f"{'':2} {'measure':<{width}}  {'value':>{value_width}}  {'target':<9} verdict")
    last = None
    for section, measure, value, target, result in rows:
        if section != last:
            if last is not None:
                print("-" * len(line))
            print(f"{section:2} [load average {loads.get(section, float('nan')):.2f}]")
        last = section
        print(f"{section:2} {measure:<{width}}  {value:>{value_width}}  {target:<9} {result}")
    judged = [r[4] for r in rows if r[4] != "info"]
    print(line)
    print(f"{judged.count('PASS')} PASS, {judged.count('FAIL')} FAIL"
          + ("" if "FAIL" in judged else ": all targets met"))
    for section, measure, value, target, result in rows:
        if result == "FAIL":
            print(f"  FAIL [{section}] {measure}: {value}, target {target}")
    print(line)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    chosen = set(argv)  # section numbers to run (all by default); 0 always runs
    start = time.perf_counter()
    load = environment()
    loads = {}
    for number, title, section in SECTIONS:
        if chosen and number != "0" and number not in chosen:
            continue
        loads[number] = load_average()
        print(f"\n[{number}] {title} (load average {loads[number]:.2f})", flush=True)
        try:
            section()
        except Exception as e:  # a report: one broken section must not hide the others
            traceback.print_exc()
            row(number, f"did not run: {type(e).__name__}: {e}"[:72], "-", "runs", "FAIL")
    print_table(load, loads, time.perf_counter() - start)
    return 0


if __name__ == "__main__":
    sys.exit(main())
