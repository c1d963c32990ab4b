"""Keep the most recently used values of a dict (a dict keeps its insertion order: the
least recently used first). The runtime's caches whose keys are not plain arguments
(functools.lru_cache's) use it: a sweep's prepared configurations (vbi.batch.prepare),
a study's scenarios (vbi.study.Study.case), road tables (vbi.road.shared_table) and
initial states (vbi.crossing). The caller holds any lock."""

from __future__ import annotations

import math

_MISSING = object()


def recall(kept: dict, key, default=None):
    """kept[key], now the most recently used, or default when it is not kept."""
    value = kept.pop(key, _MISSING)
    if value is _MISSING:
        return default
    kept[key] = value
    return value


def keep(kept: dict, key, value, entries: float = math.inf, nbytes: float = math.inf,
         size=None):
    """kept[key] = value as the most recently used; then the least recently used are
    dropped until at most `entries` values and `nbytes` bytes (the sum of size(value)) are
    kept. Returns value."""
    kept.pop(key, None)
    kept[key] = value
    while len(kept) > entries:
        del kept[next(iter(kept))]
    if nbytes < math.inf:
        total = sum(size(v) for v in kept.values())
        while kept and total > nbytes:
            total -= size(kept.pop(next(iter(kept))))
    return value
