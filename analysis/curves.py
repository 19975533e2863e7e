"""Learning curves: episodic return against env steps, per seed on a common grid, then mean and bootstrap band.

Per seed, the value at grid point g is the mean return of the last ``smooth`` training episodes that ended at or
before env step g (NaN before the first episode ended and after the last: a run of 4k steps is not drawn as a
flat line out to the 20k of the others), so curves of seeds whose episodes end at different steps
share one x axis. Across seeds: the mean and the 95 % percentile bootstrap band over seeds
(:func:`analysis.stats.bootstrap_band`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .runs import Run, episodes, of_variant
from .stats import bootstrap_band

SMOOTH = 10
"""Episodes averaged into one curve point per seed (1)."""
POINTS = 100
"""Grid points of a curve (1)."""


@dataclass(frozen=True)
class Curve:
    """One variant's learning curve over its seeds."""

    variant: str
    """Variant name."""
    label: str
    """Legend text."""
    grid: np.ndarray
    """Env steps (x)."""
    per_seed: np.ndarray
    """Seeds x grid returns."""
    mean: np.ndarray
    """Mean over seeds."""
    lo: np.ndarray
    """Lower end of the 95 % bootstrap band."""
    hi: np.ndarray
    """Upper end of the 95 % bootstrap band."""


def curve_on_grid(env_step: np.ndarray, returns: np.ndarray, grid: np.ndarray, smooth: int = SMOOTH) -> np.ndarray:
    """Mean return of the last ``smooth`` episodes ended at or before each grid step (NaN before the first episode
    ended and after the last one)."""
    order = np.argsort(env_step, kind="stable")
    steps, rets = np.asarray(env_step, dtype=float)[order], np.asarray(returns, dtype=float)[order]
    csum = np.concatenate([[0.0], np.cumsum(rets)])
    k = np.searchsorted(steps, grid, side="right")
    start = np.maximum(0, k - smooth)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = (csum[k] - csum[start]) / (k - start)
    return np.where((k > 0) & (grid <= steps[-1] if len(steps) else False), out, np.nan)


def common_grid(runs: list[Run], points: int = POINTS) -> np.ndarray:
    """``points`` evenly spaced env steps up to the largest final env step of the runs."""
    last = max((float(np.max(e["env_step"])) for e in map(episodes, runs) if "env_step" in e), default=0.0)
    return np.linspace(last / points, last, points) if last > 0 else np.zeros(0)


def learning_curve(
    runs: list[Run], variant: str, grid: np.ndarray, smooth: int = SMOOTH, seed: int = 0
) -> Curve | None:
    """The curve of one variant (None when none of its seeds has a finished episode)."""
    mine = of_variant(runs, variant)
    rows = []
    for r in mine:
        e = episodes(r)
        if "env_step" in e and "return" in e:
            rows.append(curve_on_grid(e["env_step"], e["return"], grid, smooth))
    if not rows:
        return None
    per_seed = np.vstack(rows)
    mean, lo, hi = bootstrap_band(per_seed, seed=seed)
    return Curve(variant, mine[0].label, grid, per_seed, mean, lo, hi)
