"""The long commands' progress bar (tqdm, on stderr), without tqdm's monitor thread.

tqdm starts a thread with its first bar that lives on after the bar closes; a process
that forks workers (`vbi sweep`, `vbi reproduce`) must then run no thread whose lock a
child could inherit held, and a sweep forks only when no other thread runs (a second
sweep in the same process would fall back to a forkserver)."""

from __future__ import annotations

import functools
import sys

from .errors import require


@functools.cache
def _bar_class():
    require("a progress bar", "study", "tqdm")
    from tqdm import tqdm

    class Bar(tqdm):
        monitor_interval = 0  # tqdm's class attribute: no monitor thread

    return Bar


def progress_bar(**options):
    """tqdm(file=sys.stderr, **options), with no monitor thread."""
    return _bar_class()(file=sys.stderr, **options)
