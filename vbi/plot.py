"""Figures of a crossing, laid out like the paper's Figure 2 (panels a-c)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from .result import Result, check_output_path

PANELS = (
    ("a) passenger seat", "y_s2_ddot"),
    ("b) vehicle body", "y_a_ddot"),
    ("c) front tyre (unsprung mass)", "y_t1_ddot"),
)


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: Path) -> None:
    """Write a figure atomically (temporary file, then rename)."""
    with tempfile.NamedTemporaryFile(dir=path.parent, suffix=path.suffix, delete=False) as tmp:
        tmp_path = Path(tmp.name)
    try:
        fig.savefig(tmp_path, dpi=120)
        os.replace(tmp_path, path)
    finally:
        tmp_path.unlink(missing_ok=True)


def plot_accelerations(runs: dict[str, Result], path, title: str = "") -> Path:
    """Acceleration histories against the front axle's position, one panel per body.

    runs: legend label -> Result (several runs share the axes, as in Figs 2-4).
    """
    path = Path(path)
    check_output_path(path, (".png", ".pdf", ".svg"))
    plt = pyplot()
    fig, axes = plt.subplots(len(PANELS), 1, figsize=(8, 8.5), sharex=True)
    for ax, (label, column) in zip(axes, PANELS, strict=True):
        for name, result in runs.items():
            ax.plot(result["x_front"], result[column], lw=0.8, label=name)
        length = next(iter(runs.values())).meta.get("bridge_length_m")
        if length:
            ax.axvspan(0, float(length), color="0.92", zorder=0,
                       label="front axle on the bridge")
        ax.set_ylabel("acceleration [m/s$^2$]")
        ax.set_title(label, loc="left", fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper left", ncol=2)
    axes[-1].set_xlabel("front axle position x [m]")
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return path
