"""`vbi sweep STUDY.toml`: run a parametric study into one tidy table, chunk by chunk.

The study (vbi.study) is cut into chunks of `[study] chunk` consecutive cases; a chunk
is one call of the batched kernel (vbi.batch), here or as one task on a Dask cluster
(`--workers N`: a secured local cluster; `--scheduler tcp://HOST:PORT` or `tls://...`
with `--security FILE`: see vbi.sweep_cluster). Here, a study of PROCESS_MIN_CASES cases
or more runs each chunk whole in one of a worker process per core, and this process
writes the parts. The workers are forked once the study is validated, on Linux (they
start with its imports and numba's set-up); elsewhere they come from a forkserver, and
like any such multiprocessing code, a script that calls vbi.cli.main then needs an
`if __name__ == "__main__":` guard. One sweep at a time writes an output (an OS lock on
`<out>.lock`). Each finished chunk is written at once, atomically, as a Parquet part
file in `<out>.parts/` and recorded (sha256, rows) in a manifest naming the study file's
sha256, every input file's path and sha256, the package version, the sha256 of the vbi
sources and the generated kernels' hashes (vbi.sweep_parts). A sweep killed at any
moment loses at most the chunks in flight and the parts of its last second (written, not
yet recorded: they are recomputed); `--resume` verifies the parts, recomputes any that
is damaged, and runs the missing chunks of the same study with the same inputs and code;
it reports a finished run as complete. The final table (a row per case: every axis
value, then the metrics, column names with units) is written in case order as the parts
come in (those of a resumed run's earlier chunks read back and verified) and renamed
into place at the end, with a sidecar `<out>.json` (and Parquet metadata "vbi") holding
the study file, the inputs, the version and the hashes. Results depend on the case alone
(seeds by case index), never on chunking, order or the number of workers.

Before any work the sweep checks its budgets (vbi.budget): at most `--max-cases` cases
(checked before the grid is expanded), at most MAX_PARTS part files (a larger chunk is
used), the chunks in flight within the memory budget (`--max-memory`, default: the
machine's available memory), `--workers` at most what the machine can run; it prints
the cases, chunks, memory and a conservative time estimate.

This module imports the numerical stack (vbi.batch, pandas, pyarrow, tqdm, dask) only
when a sweep runs, so `vbi --help` and `vbi simulate` stay quick.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import itertools
import os
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import __version__, budget, kernels
from . import study as study_module
from .errors import InputError, SimulationError, require
from .files import check_writable
from .processes import frozen_heap
from .sweep_parts import Assembly, OutputLock, Parts, close_inherited_locks, finished, note

COMMAND = "sweep"
SUFFIXES = (".parquet", ".csv")
#: at most this many part files: a study with more chunks gets a larger chunk
MAX_PARTS = 10_000
#: configurations validated up front at most (the grid's corners and an even sample)
MAX_VALIDATED = 2_000
#: a conservative cost of one RK4 step of the batched kernel with every metric, per core,
#: s = a + b * modes (`make bench`: 0.4 + 0.018 n us for the bare step, and 860 paper
#: crossings/s of 5150 steps on 2 cores, 1.2 us per step; a busy machine is slower)
STEP_SECONDS = (2.0e-6, 3.0e-8)
#: memory of one local Dask worker process before its chunk (Python, numpy, numba, vbi)
WORKER_PROCESS_BYTES = 256 * 1024**2
#: the least time without a finished chunk before a Dask sweep is declared stalled, s
STALL_MIN_S = 300.0


def _sources_sha256() -> str:
    """sha256 of the vbi package's Python sources as this process loaded them: a partial
    run resumes, and a worker contributes, only with the code that began it."""
    h = hashlib.sha256()
    for f in sorted(Path(__file__).resolve().parent.glob("*.py")):
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()


SOURCES_SHA256 = _sources_sha256()


# --- one chunk: cases -> a table part (runs here or on a Dask worker) -----------------

def study_kernels(study) -> dict[str, str]:
    """{generated module: INPUT_HASH} of the kernels the study's cases use."""
    options = {study.base.run.surface_velocity}
    for axis in study.axes:
        if axis.name == "run.surface_velocity":
            options = set(axis.values)
    if study.base.is_traffic:  # traffic: one kernel for every model
        from .generated import traffic

        return {traffic.__name__: traffic.INPUT_HASH}
    modules = [kernels.load(study.base.model, o) for o in sorted(options)]
    return {m.__name__: m.INPUT_HASH for m in modules}


def _dtype(study, column: str):
    if column in ("case [-]", f"{study_module.REALISATION} [-]"):
        return np.int64
    if column == f"{study_module.SEED} [-]":
        return np.uint64
    axis = next(a for a in study.axes if a.column == column)
    return {float: np.float64, int: np.int64}.get(type(axis.values[0]), object)


def _described(values: dict, error: InputError) -> InputError:
    """The error of a single run, prefixed with the axis values of the case that made it."""
    where = ", ".join(f"{k} = {v!r}" for k, v in values.items() if k != "case [-]")
    return InputError(f"[axes] {where}: {error}" if where else str(error))


def prepare_chunk(study, chunk: int, threads: int, templates=None):
    """(rows of axis values, batch.Cases) of one chunk's cases, each validated as a single
    run, from the fingerprinted input files (InputError naming one that changed); a Case
    holds its initial state, so all of a case's set-up is done here (in the thread that
    prepares the next chunk while the batched kernel integrates this one). templates: the
    configurations' Crossings kept from chunk to chunk (batch.prepare)."""
    from . import batch

    study.check_inputs()
    cases = study.chunk_cases(chunk)
    rows, scenarios = zip(*(study.case(i) for i in cases), strict=True)
    try:
        return rows, batch.cases_of(batch.prepare(list(scenarios), threads,
                                                  [study.configuration_of(i) for i in cases],
                                                  templates))
    except InputError:  # name the first case that fails
        for row, scenario in zip(rows, scenarios, strict=True):
            try:
                batch.prepare([scenario])
            except InputError as e:
                raise _described({c.split(" [")[0]: v for c, v in row.items()}, e) from None
        raise


def integrate_chunk(study, prepared):
    """(table part, provenance) of a prepared chunk (Crossings or batch.Cases): the part's
    columns, {name: values}, axis values then metrics (Parts.write makes them a Parquet
    file; no DataFrame on the way, which cost 2-3 ms a part); the provenance names the
    kernels' hashes and the vbi sources' sha256."""
    from . import batch

    rows, crossings = prepared
    crossings = batch.cases_of(crossings)
    columns = {c: np.array([r[c] for r in rows], dtype=_dtype(study, c))
               for c in study.columns()}
    try:
        columns.update(batch.run(crossings, study.metrics,
                                 together=study.n_cases >= batch.TOGETHER_MIN_CASES))
    except SimulationError as e:
        row = rows[getattr(e, "case", 0)]
        where = ", ".join(f"{c.split(' [')[0]} = {v!r}" for c, v in row.items())
        raise SimulationError(f"{where}: the state became non-finite ({e}); the parts "
                              "written so far are kept") from None
    used = dict(kernels={c.kernel: c.module.INPUT_HASH for c in crossings},
                vbi_sources_sha256=SOURCES_SHA256)
    return columns, used


def run_chunk(study, chunk: int, threads: int | None = None, templates=None):
    """(table part, provenance) of one chunk (a Dask task): its cases' axis values and
    metrics, on `threads` threads (default: numba's); templates as prepare_chunk's."""
    import numba

    if threads:
        numba.set_num_threads(threads)
    return integrate_chunk(study, prepare_chunk(study, chunk, numba.get_num_threads(),
                                                templates))


@dataclass(frozen=True)
class Needs:
    """What the validated configurations say a case needs: how many were checked, the
    largest memory a prepared case holds (bytes) and the mean number of RK4 steps."""

    validated: int
    bytes_per_case: int
    steps_per_case: float


def held_bytes(obj, depth: int = 2, seen: set | None = None) -> int:
    """Bytes of the numpy arrays an object (a Crossing) holds, through `depth` levels of
    vbi objects (its road harmonics, ...); arrays whose id is in `seen` are not counted
    (pass one set for several objects to count what they share once; without it, the
    bytes of one case as if it shared nothing: the budget's upper bound)."""
    seen = set() if seen is None else seen
    total = 0
    for value in vars(obj).values():
        if isinstance(value, np.ndarray):
            if id(value) not in seen:
                seen.add(id(value))
                total += value.nbytes
        elif depth and type(value).__module__.startswith("vbi.") and hasattr(value, "__dict__"):
            total += held_bytes(value, depth - 1, seen)
    return total


def sample(study, limit: int) -> list[int]:
    """Up to `limit` configuration indices: all of them, or the grid's corners (first and
    last value of each axis) and an even sample of the rest."""
    count = study.n_configurations
    if count <= limit:
        return list(range(count))
    shape = study.configuration_shape
    corners = {int(np.ravel_multi_index(index, shape)) for index in
               np.ndindex(*(2 if n > 1 else 1 for n in shape))
               for index in [tuple((n - 1) * k for n, k in zip(shape, index, strict=True))]}
    corners = sorted(corners)[:limit]
    rest = limit - len(corners)  # evenly between the first and the last configuration
    even = np.linspace(0, count - 1, rest + 2)[1:-1].round().astype(int).tolist()
    return sorted(set(corners) | set(even))


def validate(study, threads: int, limit: int = MAX_VALIDATED) -> Needs:
    """Build a Crossing (every check of a single run) for each configuration of the
    study (up to `limit`: the corners and an even sample), 32 at a time. Bad input raises
    InputError naming the configuration; the cases are checked again as their chunks run."""
    from . import batch

    indices = sample(study, limit)
    largest, steps = 0, 0
    for start in range(0, len(indices), 32):
        group = [study.configuration(k) for k in indices[start:start + 32]]
        try:
            crossings = batch.prepare([scenario for _, scenario in group], threads)
        except InputError:  # name the first configuration that fails
            for values, scenario in group:
                try:
                    batch.prepare([scenario])
                except InputError as e:
                    raise _described(values, e) from None
            raise
        largest = max([largest, *(held_bytes(c) for c in crossings)])
        steps += sum(c.time.size - 1 for c in crossings)
    return Needs(len(indices), largest, steps / len(indices))


# --- budgets: what the study asks of the machine, before any work ---------------------------

def duration(seconds: float) -> str:
    """'40 s', '12 min', '3.2 h', '13 days'."""
    for unit, scale in (("days", 86400), ("h", 3600), ("min", 60)):
        if seconds >= 2 * scale:
            return f"{seconds / scale:.2g} {unit}"
    return f"{seconds:.2g} s"


def cap_workers(workers):
    """--workers N, capped at what this machine can run (one per core, within the
    open-file limit), with a message."""
    if workers is None:
        return None
    from .sweep_cluster import worker_limit

    limit, why = worker_limit()
    if workers > limit:
        note(f"--workers: {workers} is more than this machine can run ({why}); using {limit}")
        return limit
    return workers


def part_files(study):
    """The study with a chunk large enough for at most MAX_PARTS part files."""
    if study.n_chunks <= MAX_PARTS:
        return study
    chunk = -(-study.n_cases // MAX_PARTS)
    note(f"[study] chunk: {study.chunk} cases per chunk would write {study.n_chunks} part "
         f"files (the limit is {MAX_PARTS}); using chunk = {chunk}")
    return study.with_chunk(chunk)


def in_flight(workers) -> tuple[int, int]:
    """(chunks held in memory at once, fixed bytes): N worker processes (local Dask
    workers, or `workers` = chunk_processes here) hold one chunk and its packed copy each,
    and themselves; this process alone, one chunk integrating (its packed copy too) and
    one prepared ahead."""
    if workers:
        return 2 * workers, workers * WORKER_PROCESS_BYTES
    return 3, 0


def check_memory(study, needs: Needs, workers, requested_chunk: int) -> int:
    """Bytes the chunks in flight need; InputError naming [study] chunk if that exceeds
    the memory budget (with the largest chunk that fits)."""
    chunk = min(study.chunk, study.n_cases)
    copies, fixed = in_flight(workers or chunk_processes(study))
    estimate = fixed + copies * chunk * needs.bytes_per_case
    limit, source = budget.memory_budget()
    if estimate <= limit:
        return estimate
    per_case = budget.format_bytes(needs.bytes_per_case)
    fits = int((limit - fixed) // (copies * max(needs.bytes_per_case, 1)))
    if chunk > requested_chunk:  # enlarged for the part-file limit
        allowed = (f"the study's {study.n_cases} cases need chunk >= {chunk} to stay within "
                   f"{MAX_PARTS} part files: reduce the study or raise --max-memory")
    elif fits >= 1:
        allowed = f"allowed: chunk <= {fits}"
    else:
        allowed = f"even one case per chunk does not fit ({per_case} per case)"
    raise InputError(f"[study] chunk: {chunk} cases per chunk ({copies} chunks in memory at "
                     f"once, {per_case} per case) would need about "
                     f"{budget.format_bytes(estimate)}; the memory budget is "
                     f"{budget.format_bytes(limit)} ({source}); {allowed}")


def step_seconds(study) -> float:
    """The conservative cost of one RK4 step per core with the study's largest number of
    modes, s."""
    modes = max([study.base.bridge.modes, *next((a.values for a in study.axes
                                                 if a.name == "bridge.modes"), [])])
    return STEP_SECONDS[0] + STEP_SECONDS[1] * modes


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" + ("" if n == 1 else "s")


def describe_plan(study, needs: Needs, memory: int | None, cores_used: int,
                  resumed: bool = False) -> str:
    """The study's size, memory and a conservative time, in one line."""
    seconds = study.n_cases * needs.steps_per_case * step_seconds(study) / max(cores_used, 1)
    chunk = min(study.chunk, study.n_cases)
    memory = "" if memory is None else \
        f", about {budget.format_bytes(memory)} of memory in flight"
    checked = ("" if resumed or needs.validated == study.n_configurations else
               f"; validated {needs.validated} of {study.n_configurations} configurations up "
               "front (the grid's corners and an even sample), the rest as their chunks run")
    return (f"{_count(study.n_cases, 'case')} in {_count(study.n_chunks, 'part file')} of "
            f"{chunk} cases{memory}, about {duration(seconds)} on "
            f"{_count(cores_used, 'core')} (at a conservative "
            f"{step_seconds(study) * 1e6:.2g} us per RK4 step){checked}")


# --- where the chunks run ---------------------------------------------------------------

def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()


#: a study of at least this many cases (and two chunks) runs its chunks whole, each
#: prepared and integrated on one thread, in `_cores()` worker processes while this one
#: writes the parts: a case's preparation is Python under the GIL (0.3 ms of a 1.2 ms
#: case), so one process's threads leave the second core partly idle (bench_sweep.py's
#: whole-command lines); forking them costs milliseconds, their first chunk (numba's
#: kernels loaded) a few tenths of a second
PROCESS_MIN_CASES = 2000


def chunk_processes(study) -> int:
    """Worker processes that run a sweep's chunks here: `_cores()` for a study of at least
    PROCESS_MIN_CASES cases and two chunks on two cores or more; 0 (this process: one
    thread prepares the next chunk while the batched kernel integrates this one)
    otherwise."""
    cores = _cores()
    if cores < 2 or study.n_cases < PROCESS_MIN_CASES or study.n_chunks < 2:
        return 0
    return cores


def _run_here(study, todo, finished, pool=None):
    """Chunk after chunk, in the worker processes of `pool` (`start_processes`) or in this
    one; here, the next chunk is prepared (Crossings: Python and FFTs) in a thread while
    the batched kernel, which runs without the GIL, integrates this one."""
    from concurrent.futures import ThreadPoolExecutor

    import numba

    if pool is not None:
        return _run_in_processes(pool, todo, finished, 2 * chunk_processes(study))
    threads, templates = numba.get_num_threads(), {}
    with ThreadPoolExecutor(1) as ahead:
        coming = ahead.submit(prepare_chunk, study, todo[0], threads, templates) \
            if todo else None
        for k, chunk in enumerate(todo):
            prepared = coming.result()
            if k + 1 < len(todo):
                coming = ahead.submit(prepare_chunk, study, todo[k + 1], threads, templates)
            part, used = integrate_chunk(study, prepared)
            finished(chunk, part, used)


_STUDY = None  # a worker process's study (`_adopt`)
_TEMPLATES: dict = {}  # and its configurations' prepared Crossings


def _adopt(study) -> None:
    """A worker process's start: keep the study (sent once, not with every chunk), load
    its kernel modules, and leave Ctrl-C to the sweep's own process, which keeps the parts
    written so far."""
    import multiprocessing
    import signal
    import threading

    global _STUDY
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    close_inherited_locks()
    _STUDY = study
    parent = multiprocessing.parent_process()
    if parent is not None:  # end with the sweep, even if it was killed (SIGKILL, OOM)
        threading.Thread(target=_end_with, args=(parent.sentinel,), daemon=True).start()
    from . import batch  # noqa: F401  (the numerical stack: a forked worker has it)

    study_kernels(study)


def _end_with(sentinel) -> None:
    """Wait for the sweep's process to end (its sentinel readable), then end this one: a
    worker blocked on the pool's queue would otherwise wait for ever."""
    from multiprocessing.connection import wait

    wait([sentinel])
    os._exit(1)


def _chunk_in_process(chunk: int):
    """run_chunk on one thread in a worker process: (chunk, table part, provenance)."""
    return (chunk, *run_chunk(_STUDY, chunk, 1, _TEMPLATES))


def start_processes(study, processes: int):
    """A pool of `processes` worker processes for the study's chunks, started after the
    sweep validated the study (vbi.processes.context: forked if that is safe; the sweep's
    own threads start later, its progress bar, and numba's thread pool only in a worker),
    each closing its copy of the output lock (`_adopt`)."""
    from concurrent.futures import ProcessPoolExecutor

    from .processes import context

    pool = ProcessPoolExecutor(processes, mp_context=context(["vbi.sweep"]),
                               initializer=_adopt, initargs=(study,))
    for _ in range(processes):  # start them now (the pool starts them at a first task)
        pool.submit(int)
    return pool


def _run_in_processes(pool, todo, finished, ahead: int, work=_chunk_in_process):
    """`todo`'s chunks, each whole (`work`: prepared, integrated, its table part made) in
    a worker process of `pool`, `ahead` submitted at a time (two per process: each has the
    next at hand); `finished` writes each part here as it comes. The first failing
    chunk's error stops the sweep (the parts written are kept); a worker that dies
    (killed, out of memory) is a SimulationError."""
    from concurrent.futures import FIRST_COMPLETED, wait
    from concurrent.futures.process import BrokenProcessPool

    coming = iter(todo)
    running = set()

    def submit(n):
        for chunk in itertools.islice(coming, n):
            running.add(pool.submit(work, chunk))

    try:
        submit(ahead)
        while running:
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            running.difference_update(done)
            for future in done:
                finished(*future.result())
            submit(len(done))
        pool.shutdown(wait=True)  # their memory back before the table is assembled
    except BrokenProcessPool:
        raise SimulationError("a worker process of the sweep ended without its chunk "
                              "(killed, or out of memory); the parts written so far are "
                              "kept: continue with --resume") from None


# --- the command ----------------------------------------------------------------------

def configure(subparsers) -> None:
    p = subparsers.add_parser(
        COMMAND, help="run a parametric study (many crossings) into one table",
        description="Run every case of a study file (a base scenario plus axes) with the "
                    "batched kernel and write one row per case: axis values and metrics "
                    "(peak and RMS accelerations, ISO 2631-1 a_w and VDV at the model's comfort "
                    "points, peak bridge deflections at the output points and their DAF, "
                    "minimum contact forces and lift-off). "
                    "Ctrl-C or a kill loses at most the chunks in flight: rerun with --resume.",
        epilog=study_module.__doc__.split("\n\n", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", type=Path, help="study TOML file")
    p.add_argument("--out", type=Path,
                   help="results table, .parquet (default: <study>.parquet here) or .csv")
    p.add_argument("--force", action="store_true",
                   help="overwrite an existing output, or discard a partial run")
    p.add_argument("--resume", action="store_true",
                   help="continue the partial run in <out>.parts/ (same study file and input "
                        "files; damaged parts are recomputed); a finished run is reported "
                        "complete")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    p.add_argument("--max-cases", type=int, default=study_module.MAX_CASES, metavar="N",
                   help=f"refuse a study of more than N cases (default {study_module.MAX_CASES})")
    p.add_argument("--max-memory", metavar="SIZE",
                   help="memory budget of the chunks in flight, e.g. 8G (default: the "
                        "machine's available memory, or VBI_MAX_MEMORY)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="run on N local Dask worker processes (127.0.0.1, TLS with "
                            "credentials made for this run, no HTTP server); capped at the "
                            "machine's cores")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="run on the Dask cluster of this scheduler (tcp:// or tls://)")
    p.add_argument("--security", type=Path, metavar="FILE",
                   help="with --scheduler tls://...: the cluster's TLS credentials, a TOML or "
                        "YAML file of distributed.security.Security arguments (tls_ca_file, "
                        "tls_client_cert, tls_client_key; paths relative to the file) or "
                        "Dask's distributed.comm.tls configuration")
    p.set_defaults(run=run)


def provenance(study) -> dict:
    """What a table is made from: the manifest of its parts and its metadata."""
    key = "realisation" if study.common_roads else "case"
    return dict(study_file=str(study.path), study_sha256=study.sha256, study_toml=study.text,
                inputs=[i.to_json() for i in study.inputs],
                vbi_version=__version__, vbi_sources_sha256=SOURCES_SHA256,
                kernels=study_kernels(study), n_cases=study.n_cases, chunk=study.chunk,
                seeds=f"numpy.random.SeedSequence(road.seed, spawn_key=({key} index,))")


def _check_output(args, study) -> Path:
    out = args.out or Path(Path(study.path).stem + ".parquet")
    # the checks of every writing command, and the stale temporaries of dead processes
    # removed (e.g. the unfinished table of a killed sweep)
    return check_writable(out, "--out", SUFFIXES)


def _check_arguments(args) -> None:
    """The options that need no study: one-line errors before anything is read."""
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: {args.workers} is not allowed; it must be >= 1")
    if args.max_cases < 1:
        raise InputError(f"--max-cases: {args.max_cases} is not allowed; it must be >= 1")
    require(f"vbi {COMMAND}", "study", "pyarrow", "pandas", "tqdm")  # the parts, CSV, bar
    if args.workers is not None:  # a local Dask cluster, with temporary TLS credentials
        require("--workers", "study", "distributed", "cryptography")
    if args.scheduler is not None:
        require("--scheduler", "study", "distributed")
    budget.set_memory_budget(args.max_memory)
    if args.scheduler is not None:
        from .sweep_cluster import check_address, security_for

        check_address(args.scheduler)
        security_for(args.scheduler, args.security)  # a bad --security file fails now
    elif args.security is not None:
        raise InputError("--security: only for a remote cluster (--scheduler tls://HOST:PORT); "
                         "--workers makes its own credentials")


def run(args) -> int:
    started = time.perf_counter()
    _check_arguments(args)
    try:
        study = study_module.load(args.study, max_cases=args.max_cases)
        out = _check_output(args, study)
        requested_chunk = study.chunk
        study = part_files(study)
        workers = cap_workers(args.workers)
        with OutputLock(out):
            return _run_locked(args, study, out, workers, requested_chunk, started)
    finally:
        budget.set_memory_budget(None)


def _start(args, study, out: Path, parts: Parts, meta: dict) -> bool:
    """Whether this is a new run (True) or resumes the partial run in `parts` (False);
    one-line errors for an output or a partial run that must not be touched."""
    manifest = parts.read()
    if manifest is None and parts.folder.exists():
        note(f"{parts.folder} has no valid manifest: a sweep stopped before it began "
             "writing; starting over")
    if args.resume and manifest is not None:
        parts.check(meta, study.path)
        return False
    if manifest is not None and not args.force:
        raise InputError(f"--out: a partial run of {out} is in {parts.folder}; continue it "
                         "with --resume, or start over with --force")
    if out.exists() and not args.force:
        why = " (it is not this study's finished table)" if args.resume else ""
        raise InputError(f"--out: {out} exists{why}; use --force to overwrite it")
    if args.resume and manifest is None and not parts.folder.exists():
        note(f"--resume: no partial run in {parts.folder}; starting a new run")
    return True


def _run_locked(args, study, out: Path, workers, requested_chunk: int, started) -> int:
    parts = Parts(out)
    meta = provenance(study)
    if args.resume and finished(out, meta):
        shutil.rmtree(parts.folder, ignore_errors=True)
        if not args.quiet:
            print(f"{out} is complete ({study.n_cases} cases of {study.path}; {out}.json); "
                  "nothing to do")
        return 0
    fresh = _start(args, study, out, parts, meta)
    cores_used = workers or _cores()
    processes = 0 if workers or args.scheduler else chunk_processes(study)
    with contextlib.ExitStack() as cleanup:
        pool = None
        if fresh:
            needs = validate(study, _cores())
        else:  # validated when it began: what a case needs, from its corners and a sample
            needs = validate(study, 1, limit=16)
        memory = None if args.scheduler else check_memory(study, needs, workers, requested_chunk)
        cleanup.enter_context(frozen_heap())  # the validated study's objects, and numba's
        if processes:  # once the study is validated and fits: forked, they start warm
            pool = start_processes(study, processes)
            cleanup.callback(pool.shutdown, wait=True, cancel_futures=True)
        chunk_s = min(study.chunk, study.n_cases) * needs.steps_per_case * step_seconds(study)
        client = cluster = None
        if args.scheduler is not None:
            from .sweep_cluster import connect

            client = connect(args.scheduler, args.security)
            cores_used = sum(client.nthreads().values())
        elif workers:
            from .sweep_cluster import local_cluster

            client, cluster = local_cluster(workers)
        if not args.quiet:
            note(describe_plan(study, needs, memory, cores_used, resumed=not fresh))
        try:
            if fresh:
                parts.start(meta)
                todo = list(range(study.n_chunks))
            else:
                todo = parts.audit(study)
            assembly = Assembly(parts, study, out, meta, todo)
            cleanup.callback(assembly.discard)  # the unfinished table, if the run stops
            _execute(args, study, parts, meta, assembly, todo, client, workers,
                     max(STALL_MIN_S, 20 * chunk_s), pool)
        except KeyboardInterrupt:
            sys.stderr.write(f"vbi: interrupted; {len(parts.recorded())} of {study.n_chunks} "
                             f"chunks are in {parts.folder}: continue with --resume\n")
            return 130
        finally:
            parts.flush()  # the parts written so far recorded, whatever stopped the run
            if client is not None:
                from .sweep_cluster import close

                close(client, cluster)
        rows = assembly.finish()
        if not args.quiet:
            elapsed = time.perf_counter() - started
            print(f"wrote {out} ({rows} cases, {len(todo)} of {study.n_chunks} chunks run now, "
                  f"{elapsed:.1f} s) and {out}.json")
        return 0


def _execute(args, study, parts, meta, assembly, todo, client, workers, stall_s,
             pool) -> None:
    """Run the chunks `todo` here or on the cluster, writing each part as it finishes (its
    file, and the table at its turn)."""
    from .progress import progress_bar

    remaining = set(todo)
    done = sum(len(study.chunk_cases(c)) for c in range(study.n_chunks) if c not in remaining)
    bar = progress_bar(total=study.n_cases, initial=done, unit="case",
                       desc=Path(study.path).stem, disable=args.quiet, smoothing=0.05,
                       dynamic_ncols=True)

    def record(chunk, part, used):
        if (used["kernels"].items() - meta["kernels"].items()
                or used["vbi_sources_sha256"] != meta["vbi_sources_sha256"]):
            raise SimulationError(f"chunk {chunk} ran other code ({used}) than this sweep "
                                  f"(kernels {meta['kernels']}, vbi sources "
                                  f"{meta['vbi_sources_sha256']}): install the same vbi "
                                  "everywhere")
        table = parts.write(chunk, part)
        assembly.add(chunk, table)
        bar.update(table.num_rows)

    try:
        if client is None:
            _run_here(study, todo, record, pool)
        else:
            from .sweep_cluster import run_chunks

            per_worker = max(1, _cores() // workers) if workers else None
            where = args.scheduler or f"the local cluster of {workers} workers"
            run_chunks(client, run_chunk, todo, (study, per_worker), record, stall_s, where)
    finally:
        bar.close()
