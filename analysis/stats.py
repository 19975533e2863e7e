"""Statistics of the report: mean and standard deviation, the interquartile mean, bootstrap confidence intervals.

* ``std`` is the population standard deviation (``ddof = 0``), as ``iddqn_sumo.evaluate`` writes it.
* IQM (interquartile mean): the mean of the middle 50 % of the values, ``scipy.stats.trim_mean(x, 0.25)``
  (Agarwal et al. 2021, "Deep RL at the edge of the statistical precipice").
* Confidence intervals are percentile bootstrap intervals (10,000 resamples, 95 %, a fixed seed, so the report is
  reproducible). For Table III the resampling is *stratified by seed*: every resample draws, for each seed, as
  many evaluation episodes as that seed has, with replacement, from that seed's own episodes, and pools them; so
  each seed keeps its weight and the interval reflects the spread within seeds (Agarwal et al.'s stratified
  bootstrap, with seeds as strata). Learning-curve bands resample the seeds (the per-seed curves) with replacement.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from scipy import stats as sps

N_RESAMPLES = 10_000
"""Bootstrap resamples (1)."""
CONFIDENCE = 0.95
"""Confidence level of every interval (1)."""


def iqm(x: np.ndarray, axis: int | None = None) -> np.ndarray | float:
    """Interquartile mean: the mean after dropping the lowest and highest 25 % (``trim_mean(x, 0.25)``)."""
    return sps.trim_mean(np.asarray(x, dtype=float), 0.25, axis=axis)


def mean_std(x: np.ndarray) -> tuple[float, float]:
    """Mean and population standard deviation."""
    x = np.asarray(x, dtype=float)
    return float(np.mean(x)), float(np.std(x))


def percentile_interval(samples: np.ndarray, confidence: float) -> tuple[float, float]:
    """The central ``confidence`` interval of bootstrap ``samples`` (their percentiles)."""
    alpha = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(samples, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def bootstrap_ci(
    x: np.ndarray, statistic: Callable[..., np.ndarray | float] = np.mean, n_resamples: int = N_RESAMPLES,
    confidence: float = CONFIDENCE, seed: int = 0,
) -> tuple[float, float]:  # fmt: skip
    """Percentile bootstrap interval of ``statistic`` over the values of ``x`` (resampled with replacement).

    ``statistic`` must accept ``axis``; the point estimate is ``statistic(x)``.
    """
    x = np.asarray(x, dtype=float)
    if len(x) == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(x), size=(n_resamples, len(x)))
    return percentile_interval(np.asarray(statistic(x[idx], axis=1)), confidence)


def stratified_bootstrap_ci(
    strata: Sequence[np.ndarray], statistic: Callable[..., np.ndarray | float] = iqm,
    n_resamples: int = N_RESAMPLES, confidence: float = CONFIDENCE, seed: int = 0,
) -> tuple[float, float]:  # fmt: skip
    """Percentile bootstrap interval of ``statistic`` of the pooled values, resampling within each stratum."""
    strata = [np.asarray(s, dtype=float) for s in strata if len(s)]
    if not strata:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    parts = [s[rng.integers(0, len(s), size=(n_resamples, len(s)))] for s in strata]
    return percentile_interval(np.asarray(statistic(np.concatenate(parts, axis=1), axis=1)), confidence)


def bootstrap_band(
    curves: np.ndarray, n_resamples: int = N_RESAMPLES, confidence: float = CONFIDENCE, seed: int = 0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and percentile bootstrap band over the rows (seeds) of ``curves`` (seeds x grid), NaN-aware.

    A grid point where no seed has a value is NaN in all three.
    """
    curves = np.asarray(curves, dtype=float)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, curves.shape[0], size=(n_resamples, curves.shape[0]))
    with np.errstate(all="ignore"), _quiet():
        mean = np.nanmean(curves, axis=0)
        boot = np.nanmean(curves[idx], axis=1)  # resamples x grid
        alpha = (1.0 - confidence) / 2.0
        lo = np.nanquantile(boot, alpha, axis=0)
        hi = np.nanquantile(boot, 1.0 - alpha, axis=0)
    return mean, lo, hi


class _quiet:
    """Silence numpy's 'mean of empty slice' warnings for grid points without data."""

    def __enter__(self) -> None:
        import warnings

        self._w = warnings.catch_warnings()
        self._w.__enter__()
        warnings.simplefilter("ignore", category=RuntimeWarning)

    def __exit__(self, *exc: object) -> None:
        self._w.__exit__(*exc)
