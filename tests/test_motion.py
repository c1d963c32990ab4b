"""vbi.motion.step_grid: the instants of each segment as np.linspace makes them, bit for bit
(step_grid computes them without linspace's per-call overhead; every crossing's grid, and so
every history, depends on these bits)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vbi import motion


def linspace_grid(nodes, dt):
    """The grid as it was made with np.linspace: the reference."""
    pieces = []
    for start, end in zip(nodes[:-1], nodes[1:], strict=True):
        steps = max(1, math.ceil((end - start) / dt - 1e-9))
        pieces.append(np.linspace(start, end, steps + 1)[:-1])
    pieces.append(np.array([nodes[-1]]))
    return np.concatenate(pieces)


@pytest.mark.parametrize("nodes, dt", [
    ([0.0, 0.1555, 5.0, 5.1555, 5.1455], 1e-3),  # the paper's crossing: entries and exits
    ([0.0, 0.1555, 5.0, 5.1555, 5.1455], 1e-4),
    ([0.0, 1.0 / 3.0, 2.0 / 3.0, 7.000000000000001], 7e-4),
    ([0.0, 1e-12, 2.5e-4, 10.0], 2.5e-4),  # a segment shorter than one step
    ([0.0, 5e-324, 1e-3], 1e-3),  # a subnormal segment: linspace's special case
    ([0.0, 3.0], 3.0),  # one step
])
def test_step_grid_is_linspace_bit_for_bit(nodes, dt):
    nodes = sorted(nodes)
    grid = motion.step_grid(nodes, dt)
    reference = linspace_grid(nodes, dt)
    assert grid.dtype == reference.dtype == np.float64
    assert grid.shape == reference.shape
    assert np.array_equal(grid.view(np.int64), reference.view(np.int64))


def test_step_grid_of_random_event_sets_is_linspace_bit_for_bit():
    rng = np.random.default_rng(8)
    for _ in range(200):
        nodes = [0.0] + sorted(rng.uniform(0.0, 9.0, rng.integers(0, 6)).tolist()) + [9.0]
        dt = float(rng.choice([1e-3, 2.5e-4, 7.3e-4, 0.05]))
        grid, reference = motion.step_grid(nodes, dt), linspace_grid(nodes, dt)
        assert np.array_equal(grid.view(np.int64), reference.view(np.int64))
        assert np.all(np.diff(grid) <= dt * (1 + 1e-9))
