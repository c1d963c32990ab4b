"""Resource budgets: what a run, a profile or a study may ask of this machine.

Every command estimates what it will need (memory, cases, files) before it allocates
anything, and refuses what exceeds the budget with one line naming the field, the estimate
and the limit (`check_memory`, `check_count`). The memory budget is the machine's available
memory (MemAvailable in /proc/meminfo) unless overridden with `--max-memory SIZE` (the
command line calls `set_memory_budget`) or the environment variable VBI_MAX_MEMORY.
"""

from __future__ import annotations

import os
import re
import time

from .errors import InputError

_UNITS = {"": 1, "k": 1024, "m": 1024**2, "g": 1024**3, "t": 1024**4}
_override: int | None = None


def parse_size(text, field: str = "--max-memory") -> int:
    """Bytes of '512M', '8G', '1.5GiB' or a plain number of bytes."""
    match = re.fullmatch(r"\s*([0-9]*\.?[0-9]+(?:[eE][+-]?[0-9]+)?)\s*([kKmMgGtT]?)(?:i?[bB])?\s*",
                         str(text))
    if not match:
        raise InputError(f"{field}: {text!r} is not a size; allowed: a number of bytes with an "
                         "optional K, M, G or T suffix, e.g. 8G")
    size = float(match.group(1)) * _UNITS[match.group(2).lower()]
    if not size >= 1:
        raise InputError(f"{field}: {text!r} is not allowed; it must be at least 1 byte")
    return int(size)


def format_bytes(size: float) -> str:
    """'3.1 GiB', '512 MiB', '12 KiB'."""
    for unit, scale in (("TiB", 1024**4), ("GiB", 1024**3), ("MiB", 1024**2), ("KiB", 1024)):
        if size >= scale:
            return f"{size / scale:.3g} {unit}"
    return f"{size:.0f} B"


def available_memory() -> int:
    """Bytes of memory available to a new allocation (MemAvailable, else physical pages),
    read at most once per MEMINFO_SECONDS (a crossing checks six sizes)."""
    now = time.monotonic()
    if _meminfo and now - _meminfo[0] < MEMINFO_SECONDS:
        return _meminfo[1]
    _meminfo[:] = [now, _read_available_memory()]
    return _meminfo[1]


#: how long a reading of /proc/meminfo is used, s
MEMINFO_SECONDS = 1.0
_meminfo: list = []  # [time.monotonic() of the reading, bytes]


def _read_available_memory() -> int:
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def set_memory_budget(size) -> None:
    """Override the memory budget (bytes, or a size text such as '8G'); None: the default."""
    global _override
    _override = None if size is None else parse_size(size) if isinstance(size, str) \
        else int(size)


def memory_budget() -> tuple[int, str]:
    """(bytes, where the figure comes from) of the memory budget."""
    if _override is not None:
        return _override, "--max-memory"
    if os.environ.get("VBI_MAX_MEMORY"):
        return parse_size(os.environ["VBI_MAX_MEMORY"], "VBI_MAX_MEMORY"), "VBI_MAX_MEMORY"
    return available_memory(), "available memory; override with --max-memory"


def check_memory(field, estimate: float, what) -> None:
    """InputError if `estimate` bytes exceed the memory budget, naming the field. `field`
    and `what` are texts, or functions that give them (made only for the error: a crossing
    checks several sizes)."""
    budget, source = memory_budget()
    if estimate > budget:
        field, what = (text() if callable(text) else text for text in (field, what))
        raise InputError(f"{field}: {what} would need about {format_bytes(estimate)}; the "
                         f"memory budget is {format_bytes(budget)} ({source})")


def check_count(field: str, count: float, limit: float, what: str, override: str = "") -> None:
    """InputError if `count` exceeds `limit`, naming the field (and the option that raises it)."""
    if count > limit:
        hint = f"; raise it with {override}" if override else ""
        raise InputError(f"{field}: {what} would be {count:.4g}; the limit is {limit:.4g}{hint}")
