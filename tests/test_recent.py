"""vbi.recent: a dict that keeps its most recently used values, by count and by bytes."""

import numpy as np

from vbi.recent import keep, recall


def test_recall_moves_a_value_to_the_most_recent_end_and_misses_give_the_default():
    kept = {"a": 1, "b": 2, "c": 3}
    assert recall(kept, "a") == 1 and list(kept) == ["b", "c", "a"]
    assert recall(kept, "z") is None and recall(kept, "z", 0) == 0 and list(kept) == ["b", "c", "a"]


def test_keep_drops_the_least_recently_used_beyond_the_count():
    kept = {}
    for key in "abcd":
        keep(kept, key, key.upper(), entries=3)
    assert list(kept) == ["b", "c", "d"]
    recall(kept, "b")  # used again: now the newest
    assert keep(kept, "e", "E", entries=3) == "E" and list(kept) == ["d", "b", "e"]
    keep(kept, "d", "D2", entries=3)  # kept again under its key: replaced, newest
    assert kept == {"b": "B", "e": "E", "d": "D2"} and list(kept) == ["b", "e", "d"]


def test_keep_drops_the_least_recently_used_beyond_the_bytes_and_a_value_too_large():
    kept = {}
    size = lambda a: a.nbytes  # noqa: E731
    for key, n in [("a", 100), ("b", 100), ("c", 100)]:  # 800 bytes each
        keep(kept, key, np.zeros(n), nbytes=2000, size=size)
    assert list(kept) == ["b", "c"]
    keep(kept, "big", np.zeros(300), nbytes=2000, size=size)  # 2400 bytes: nothing fits
    assert kept == {}
