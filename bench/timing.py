"""The bench's timing harness: every timing line of `make bench` goes through it.

Method (bench/README.md says the same):

- In-process code is timed in the CPU time of the calling thread (`time.thread_time_ns`):
  on a shared machine, another process taking the core stops that clock, where it would
  not stop a wall clock. Each sample also records the process's CPU time (all its
  threads: BLAS or numba worker threads show up as process > thread) and the wall time.
- Contenders are interleaved round by round (A, B, A, B, ...), after `warmup` untimed
  rounds (numba compilation or cache loading, first-touch page faults of the output
  arrays). A drift in the machine's speed then hits the contenders of one round alike.
- A ratio A/B is formed round by round (the PAIRED ratio A_i / B_i) and reported as the
  min and median over the rounds; each contender's own min and median come with it.
  The median paired ratio is what a target is checked against.
- A user's cold costs are measured apart, in fresh processes (`processes`): the
  whole process from start to exit, its wall time (a monotonic clock around the child)
  and its CPU time (user + system of the reaped child, os.wait4's rusage), again with
  the contenders interleaved and the ratios paired.
"""

from __future__ import annotations

import functools
import inspect
import os
import statistics
import subprocess
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field

#: clocks of an in-process sample (s): the calling thread's CPU, the process's CPU, wall
CLOCKS = ("thread", "process", "wall")

#: the fresh processes timed here run as a user's do, with Python's default of caching
#: bytecode: True if this environment had turned that off (PYTHONDONTWRITEBYTECODE, which
#: makes every start compile the imported modules' source again), now removed for them
BYTECODE_WAS_OFF = os.environ.pop("PYTHONDONTWRITEBYTECODE", None) is not None
BYTECODE_NOTE = ("NOTE: PYTHONDONTWRITEBYTECODE was set here; the timed fresh processes run "
                 "without it (Python's default: imported modules' bytecode cached)")


def _now() -> tuple[int, int, int]:
    return time.thread_time_ns(), time.process_time_ns(), time.perf_counter_ns()


@dataclass
class Timings:
    """Samples (s) per contender and clock, one per round, rounds aligned across contenders.

    Clocks: "thread", "process", "wall" in process (`paired`); "cpu", "wall" for whole
    processes (`processes`)."""

    samples: dict[str, dict[str, list[float]]] = field(default_factory=dict)

    def add(self, name: str, clock: str, seconds: float) -> None:
        self.samples.setdefault(name, {}).setdefault(clock, []).append(seconds)

    def of(self, name: str, clock: str = "thread") -> list[float]:
        return self.samples[name][clock]

    def min(self, name: str, clock: str = "thread") -> float:
        return min(self.of(name, clock))

    def median(self, name: str, clock: str = "thread") -> float:
        return statistics.median(self.of(name, clock))

    def ratios(self, a: str, b: str, clock: str = "thread") -> list[float]:
        """A_i / B_i round by round."""
        return [x / y for x, y in zip(self.of(a, clock), self.of(b, clock), strict=True)]

    def ratio(self, a: str, b: str, clock: str = "thread") -> tuple[float, float]:
        """(min, median) of the paired ratios A_i / B_i."""
        r = self.ratios(a, b, clock)
        return min(r), statistics.median(r)

    @property
    def rounds(self) -> int:
        first = next(iter(self.samples.values()))
        return len(next(iter(first.values())))


def paired(calls: dict[str, Callable[[], object]], rounds: int = 9, warmup: int = 1,
           number: int | dict[str, int] = 1, before: Callable[[], object] | None = None
           ) -> Timings:
    """Time each call `number` times per round (or number[name]), the calls interleaved
    round by round.

    `before`, if given, runs untimed before every timed call (to reset a cache, say).
    Samples are seconds per call (a round's total over its number of calls)."""
    counts = number if isinstance(number, dict) else dict.fromkeys(calls, number)
    for _ in range(warmup):
        for call in calls.values():
            if before:
                before()
            call()
    out = Timings()
    for _ in range(rounds):
        for name, call in calls.items():
            spent = [0, 0, 0]
            for _ in range(counts[name]):
                if before:
                    before()
                start = _now()
                call()
                stop = _now()
                for i in range(3):
                    spent[i] += stop[i] - start[i]
            for clock, ns in zip(CLOCKS, spent, strict=True):
                out.add(name, clock, ns * 1e-9 / counts[name])
    return out


@dataclass
class Finished:
    """One child process: wall and CPU seconds, exit code, what it printed."""

    wall: float
    cpu: float
    returncode: int
    stdout: str
    stderr: str
    max_rss: int = 0  # bytes: the child's peak resident set (os.wait4's ru_maxrss)


def processes(commands: dict[str, list[str]], rounds: int = 3, warmup: int = 0,
              env=None, cwd=None, setup: Callable[[str], dict | None] | None = None
              ) -> tuple[Timings, dict[str, Finished]]:
    """Whole-process wall and CPU time of each command, interleaved round by round.

    `setup(name)`, if given, runs before each start and returns the environment for it
    (a fresh empty cache folder, say). Timings hold "wall" and "cpu" (the child's user +
    system). Also returns each command's last run.
    """
    last: dict[str, Finished] = {}
    for _ in range(warmup):
        for name, argv in commands.items():
            run_once(argv, setup(name) if setup else env, cwd)
    out = Timings()
    for _ in range(rounds):
        for name, argv in commands.items():
            done = run_once(argv, setup(name) if setup else env, cwd)
            if done.returncode:
                raise RuntimeError(f"{' '.join(argv)} exited {done.returncode}: "
                                   f"{(done.stderr.strip().splitlines() or ['?'])[-1]}")
            out.add(name, "wall", done.wall)
            out.add(name, "cpu", done.cpu)
            last[name] = done
    return out, last


def run_once(argv, env=None, cwd=None) -> Finished:
    """One child process: wall time around it (monotonic clock, from just before the start
    to just after it is reaped) and its own user + system CPU time (os.wait4's rusage)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        start = time.perf_counter()
        child = subprocess.Popen(argv, env=env, cwd=cwd, stdout=out, stderr=err,
                                 stdin=subprocess.DEVNULL, text=True)
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        out.seek(0)
        err.seek(0)
        return Finished(wall, usage.ru_utime + usage.ru_stime, child.returncode, out.read(),
                        err.read(), usage.ru_maxrss * 1024)


class Attribution:
    """Thread CPU time spent inside chosen functions while a block runs (a breakdown).

        with Attribution({"road table": (vbi.road, "road_table")}) as parts:
            vbi.Crossing(scenario).run()
        parts.totals["road table"]   # s

    Each target (owner, attribute name) — a module function, a method, a classmethod —
    is wrapped for the block and restored after it. A call made inside another target's
    call is counted to the outer one only, so the parts do not overlap and the rest is
    the total minus their sum. A target that does not exist is listed in `missing`.
    """

    def __init__(self, targets: dict[str, tuple[object, str]]):
        self.targets = targets
        self.totals = dict.fromkeys(targets, 0.0)
        self.missing: list[str] = []
        self._restore: list[tuple[object, str, object]] = []
        self._depth = 0

    def _wrap(self, label, owner, name):
        raw = inspect.getattr_static(owner, name)
        kind = type(raw) if isinstance(raw, classmethod | staticmethod) else None
        function = raw.__func__ if kind else raw

        @functools.wraps(function)
        def timed(*args, **kwargs):
            if self._depth:
                return function(*args, **kwargs)
            self._depth += 1
            start = time.thread_time_ns()
            try:
                return function(*args, **kwargs)
            finally:
                self.totals[label] += (time.thread_time_ns() - start) * 1e-9
                self._depth -= 1

        setattr(owner, name, kind(timed) if kind else timed)
        self._restore.append((owner, name, raw))

    def __enter__(self):
        for label, (owner, name) in self.targets.items():
            if owner is None or not hasattr(owner, name):
                self.missing.append(label)
                continue
            self._wrap(label, owner, name)
        return self

    def __exit__(self, *exc):
        for owner, name, raw in reversed(self._restore):
            setattr(owner, name, raw)
        self._restore.clear()
        return False


def tree_rss(root: int, exclude: int | None = None) -> int:
    """The summed resident memory (bytes) of process `root` and of every process it
    started, and theirs (/proc, Linux), but `exclude`."""
    page = os.sysconf("SC_PAGE_SIZE")
    parent, rss = {}, {}
    for stat in os.scandir("/proc"):
        if not stat.name.isdigit():
            continue
        try:
            with open(f"/proc/{stat.name}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
            with open(f"/proc/{stat.name}/statm") as fh:
                rss[int(stat.name)] = int(fh.read().split()[1]) * page
        except (OSError, IndexError, ValueError):
            continue
        parent[int(stat.name)] = int(fields[1])
    tree, grown = {root}, True
    while grown:
        more = {p for p, pp in parent.items() if pp in tree} - tree
        tree |= more
        grown = bool(more)
    return sum(rss.get(p, 0) for p in tree - {exclude})


def sample_tree_rss(path: str, period_s: float = 0.2) -> None:
    """In a process about to be timed: sample the summed resident memory of it and of every
    process it starts, and theirs (`tree_rss`), every `period_s`, and write the peak
    (bytes) to `path` at exit. The rusage that `processes` reads gives the largest
    process, not the sum, and misses a forkserver's children. The sampler is a process
    of its own (`python timing.py sample ...`, not counted): a thread here would keep a
    sweep from forking its workers (vbi.sweep.start_processes)."""
    import atexit
    import sys

    sampler = subprocess.Popen([sys.executable, __file__, "sample", str(os.getpid()), path,
                                str(period_s)], stdin=subprocess.PIPE)

    def stop():  # the last sample, written before this process ends
        sampler.stdin.close()
        sampler.wait()

    atexit.register(stop)


def _sample(root: int, path: str, period_s: float) -> None:
    """The sampler of `sample_tree_rss`: until its stdin closes (the timed process ends;
    its forked workers hold copies of the pipe until they end too) or the timed process is
    gone without closing it (killed)."""
    import select
    import sys

    peak = 0
    while os.getppid() == root:
        peak = max(peak, tree_rss(root, exclude=os.getpid()))
        ready, _, _ = select.select([sys.stdin], [], [], period_s)
        if ready and not sys.stdin.buffer.read1(1):
            break
    with open(path, "w") as fh:
        fh.write(str(max(peak, tree_rss(root, exclude=os.getpid()))))


if __name__ == "__main__":  # python timing.py sample ROOT PATH PERIOD_S
    import sys

    if sys.argv[1:2] == ["sample"]:
        _sample(int(sys.argv[2]), sys.argv[3], float(sys.argv[4]))
