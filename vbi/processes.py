"""Worker processes for many crossings (`vbi sweep`'s chunks, `vbi reproduce --jobs`):
forked from the caller when that is safe, so that they inherit its imports, kernel
modules and numba's CPU target; otherwise from a forkserver (or spawned where there is
none)."""

from __future__ import annotations

import contextlib
import gc
import sys

#: fork the worker processes (Linux): they inherit this process's imports, kernel modules
#: and numba's CPU target (a sweep's validation has set them up). From a forkserver a
#: sweep's worker took 0.6 s to start and 0.7 s more for its first chunk (numba's first
#: dispatch); the 8000 cases of bench_sweep.py's whole command on 2 cores: 4.0 against
#: 4.6 s wall (median of 8 paired whole-process runs)
FORK = sys.platform.startswith("linux")


def can_fork() -> bool:
    """FORK, and this process runs no other Python thread (a caller's could hold a lock
    that a child would wait on for ever) and has not started numba's thread pool (GNU
    OpenMP's cannot run in a forked child: "fork() called from a process already using
    GNU OpenMP")."""
    import threading

    import numba

    if not FORK or threading.active_count() > 1:
        return False
    try:
        numba.threading_layer()  # a ValueError until the pool is started
    except ValueError:
        return True
    return False


def context(preload: list[str]):
    """The multiprocessing context to start workers with: "fork" if `can_fork()` (numpy's
    BLAS pool re-forms itself in a child, and multiprocessing flushes stdout and stderr
    before it forks), else a forkserver that imports the modules `preload` (not the
    caller's __main__; each worker imports that as multiprocessing does: a script that
    starts workers needs a __name__ guard), else "spawn"."""
    import multiprocessing

    if can_fork():
        return multiprocessing.get_context("fork")
    if "forkserver" in multiprocessing.get_all_start_methods():
        server = multiprocessing.get_context("forkserver")
        server.set_forkserver_preload(preload)
        return server
    return multiprocessing.get_context("spawn")


@contextlib.contextmanager
def frozen_heap():
    """The objects alive now kept out of the garbage collector's generations (gc.freeze)
    for the block, and given back after it (gc.unfreeze; left alone if the caller had
    frozen some). A full collection then skips numba's, SciPy's and the study's objects
    (60 to 90 ms each after a sweep's validation, two or three a sweep), and a forked
    worker's collections do not write to the pages it shares with its parent (Python's
    `gc` documentation: freeze before fork)."""
    mine = gc.get_freeze_count() == 0
    if mine:
        gc.freeze()
    try:
        yield
    finally:
        if mine:
            gc.unfreeze()
