"""The report's figures (matplotlib, Agg backend): learning curves of a group of variants.

The paper's two learning-curve figures are the groups ``lambda`` (the lambda_h variants) and ``methods``; its
three ablation figures are ``ablation-pos`` (delta and beta of r_pos), ``ablation-sm`` (xi of r_sm) and
``ablation-hfreq`` (doubled intervention frequency for lambda_h = 1). Each line is the mean over seeds, the band
its 95 % bootstrap interval (:mod:`analysis.curves`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .curves import SMOOTH, common_grid, learning_curve  # noqa: E402
from .runs import Run, variants  # noqa: E402

TITLES = {
    "lambda": "iDDQN: lambda_h variants",
    "methods": "iDDQN against the baselines",
    "ablation-pos": "Ablation (a): delta and beta of r_pos",
    "ablation-sm": "Ablation (b): xi of r_sm",
    "ablation-hfreq": "Ablation (c): doubled intervention frequency, lambda_h = 1",
}
"""Titles of the known groups; other groups are titled by their name."""


def learning_curve_figure(runs: list[Run], group: str, smooth: int = SMOOTH) -> Any:
    """A figure with one line and band per variant of ``group`` (x = env steps, y = episodic return)."""
    members = [r for r in runs if group in r.groups]
    grid = common_grid(members)
    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=110)
    for v in variants(members):
        c = learning_curve(members, v, grid, smooth)
        if c is None:
            continue
        n = c.per_seed.shape[0]
        (line,) = ax.plot(c.grid, c.mean, label=f"{c.label} ({n} seed{'s' if n != 1 else ''})")
        ax.fill_between(c.grid, c.lo, c.hi, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("env steps")
    ax.set_ylabel(f"episodic return (mean of last {smooth} episodes)")
    ax.set_title(TITLES.get(group, group))
    ax.grid(alpha=0.3)
    if ax.lines:
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def save_figure(fig: Any, path: Path) -> Path:
    """Write ``fig`` as PNG (through a temp file and a rename) and close it."""
    import io

    from iddqn_sumo.config import atomic_write_bytes

    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    atomic_write_bytes(path, buf.getvalue())
    return path


def png_bytes(fig: Any) -> bytes:
    """``fig`` as PNG bytes (for notebooks: ``IPython.display.Image(png_bytes(fig))``); closes it."""
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()
