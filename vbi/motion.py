"""Prescribed motion u(t) = u0 + v t + a t^2 / 2 and the RK4 step grid aligned to it.

Contact k enters the bridge when xi_k = u + offset_k = 0 and leaves when xi_k = L
(paper eq. 7: t1 = (b1 + b2)/v, t2 = L/v, t3 = (L + b1 + b2)/v at constant speed).
"""

from __future__ import annotations

import math

import numpy as np


def time_to_travel(distance: float, v: float, a: float) -> float:
    """Smallest t >= 0 with v t + a t^2 / 2 = distance (inf if the vehicle never gets there)."""
    if distance <= 0:
        return 0.0
    if a == 0:
        return distance / v if v > 0 else math.inf
    disc = v * v + 2 * a * distance
    if disc < 0:
        return math.inf
    root = math.sqrt(disc)
    # numerically stable root of a/2 t^2 + v t - distance = 0
    t = 2 * distance / (v + root) if v + root > 0 else (-v - root) / a
    return t if t >= 0 else math.inf


def crossing_events(u0: float, v: float, a: float, offsets, L: float, t_end: float):
    """Sorted instants in (0, t_end) where a contact enters (xi = 0) or leaves (xi = L)."""
    events = set()
    for offset in offsets:
        for edge in (0.0, L):
            t = time_to_travel(edge - (u0 + offset), v, a)
            if 0 < t < t_end:
                events.add(t)
    return sorted(events)


def step_grid(nodes, dt: float) -> np.ndarray:
    """Steps of at most dt between consecutive nodes, equal within each segment: each
    segment's instants start + k (end - start) / steps, k < steps, as np.linspace makes
    them (bit for bit: tests/test_motion.py), then the last node."""
    pieces = []
    for start, end in zip(nodes[:-1], nodes[1:], strict=True):
        steps = max(1, math.ceil((end - start) / dt - 1e-9))
        step = (end - start) / steps
        k = np.arange(steps, dtype=float)
        if step == 0:  # a subnormal delta, as np.linspace treats it
            k /= steps
            k *= end - start
        else:
            k *= step
        k += start
        pieces.append(k)
    pieces.append(np.array([nodes[-1]], dtype=float))
    return np.concatenate(pieces)
