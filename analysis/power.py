"""How many seeds each pre-registered claim needs: variance components from a pilot, then a t-test's power.

A method's result on a metric is the mean over its seeds of each seed's mean over its episodes. With seed-level
standard deviation ``sigma_b`` (how far one seed's policy lands from the method's mean) and episode-level
``sigma_w`` (how far one episode lands from its seed's mean), a seed's mean over ``n`` episodes has variance
``sigma_b**2 + sigma_w**2 / n``. Both components are estimated from a pilot study by the one-way random-effects
ANOVA (method of moments, pooled over the pilot's methods; ``sigma_b**2`` clipped at 0).

A claim "better > worse" is tested by the two-sided two-sample t-test on the seed means (equal seeds per method,
``alpha``); its power for a true difference ``delta`` with ``k`` seeds per method comes from the noncentral t
distribution (df ``2k - 2``, noncentrality ``delta / sqrt(2 sigma**2 / k)``); the seeds needed are the smallest ``k``
that reach the target power. Two differences are tried per claim: the paper's own Table III difference (its effect
size in return units, where the paper reports both methods on that env) and the pilot's observed difference (where
the pilot ran both). A method the pilot did not run is assumed to have the pilot's pooled variance; the table says
so. ``python -m analysis power STUDY_OUT`` prints the table and writes ``power.csv``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy import stats as sps

from .claims import CLAIMS, METRICS, PAPER_TABLE_III, Claim, per_seed_returns
from .runs import Run, variants

ALPHA = 0.05
"""Two-sided significance level of the planned test (1)."""
POWER = 0.8
"""Target power (1)."""
MAX_SEEDS = 500
"""Largest seed count searched; a claim needing more is reported as '> MAX_SEEDS' (seeds)."""


def variance_components(groups: Sequence[Sequence[np.ndarray]]) -> tuple[float, float, float]:
    """``(sigma_b**2, sigma_w**2, mean episodes per seed)`` pooled over ``groups`` (one list of per-seed episode
    arrays per method), by the one-way random-effects ANOVA within each method."""
    ss_w = df_w = 0.0
    between: list[tuple[float, float]] = []  # (variance of seed means, mean episodes per seed) per method
    for seeds in groups:
        seeds = [np.asarray(s, dtype=float) for s in seeds if len(s)]
        for s in seeds:
            ss_w += float(((s - s.mean()) ** 2).sum())
            df_w += len(s) - 1
        if len(seeds) >= 2:
            between.append((float(np.var([s.mean() for s in seeds], ddof=1)), float(np.mean([len(s) for s in seeds]))))
    if df_w <= 0 or not between:
        return math.nan, math.nan, math.nan
    sigma_w2 = ss_w / df_w
    # E[var of seed means] = sigma_b^2 + sigma_w^2 / n  ->  sigma_b^2 = var(seed means) - sigma_w^2 / n
    sigma_b2 = float(np.mean([max(0.0, v - sigma_w2 / n) for v, n in between]))
    return sigma_b2, sigma_w2, float(np.mean([n for _, n in between]))


def power(delta: float, sigma: float, k: int, alpha: float = ALPHA) -> float:
    """Power of the two-sided two-sample t-test with ``k`` units per group, unit standard deviation ``sigma``, for a
    true difference ``delta``."""
    if k < 2:
        return 0.0
    df = 2 * k - 2
    ncp = abs(delta) / math.sqrt(2.0 * sigma**2 / k)
    t = sps.t.ppf(1.0 - alpha / 2.0, df)
    p = float(sps.nct.sf(t, df, ncp) + sps.nct.cdf(-t, df, ncp))
    if not math.isfinite(p):  # scipy's noncentral t gives NaN at some large ncp: the normal limit is exact there
        p = float(sps.norm.sf(t - ncp) + sps.norm.cdf(-t - ncp))
    return p


def seeds_needed(delta: float, sigma: float, alpha: float = ALPHA, target: float = POWER) -> int | None:
    """Smallest seeds per method that give ``target`` power; None when ``MAX_SEEDS`` do not (or no effect)."""
    if not math.isfinite(delta) or not math.isfinite(sigma) or delta == 0:
        return None
    if sigma == 0:
        return 2
    for k in range(2, MAX_SEEDS + 1):
        if power(delta, sigma, k, alpha) >= target:
            return k
    return None


def _paper_delta(c: Claim, metric: str) -> float:
    """The paper's Table III difference better - worse on ``metric`` (NaN where the paper has no such number)."""
    if metric not in ("residential", "coastal") or c.better not in PAPER_TABLE_III or c.worse not in PAPER_TABLE_III:
        return math.nan
    k = 0 if metric == "residential" else 1
    return PAPER_TABLE_III[c.better][k][0] - PAPER_TABLE_III[c.worse][k][0]


def _seed_mean(seeds: list[np.ndarray]) -> float:
    """The method's result: the mean over seeds of each seed's episode mean."""
    return float(np.mean([s.mean() for s in seeds]))


def power_table(
    runs: list[Run], episodes: int, claims: tuple[Claim, ...] = CLAIMS, alpha: float = ALPHA, target: float = POWER
) -> list[dict[str, Any]]:
    """One row per (claim, metric): variance components of the pilot, the two effect sizes, the seeds needed."""
    pilot = variants(runs)
    rows = []
    for m in METRICS:
        groups = {v: per_seed_returns(runs, v, m) for v in pilot}
        sb2, sw2, n_pilot = variance_components([g for g in groups.values() if g])
        n = episodes if m != "training" else n_pilot  # training episodes: as many as the pilot's runs had
        sigma = math.sqrt(sb2 + sw2 / n) if math.isfinite(sb2) else math.nan
        for c in claims:
            a, b = groups.get(c.better), groups.get(c.worse)
            pilot_delta = _seed_mean(a) - _seed_mean(b) if a and b else math.nan
            paper_delta = _paper_delta(c, m)
            rows.append({
                "id": c.id, "better": c.better, "worse": c.worse, "metric": m,
                "sigma_seed": math.sqrt(sb2) if math.isfinite(sb2) else math.nan,
                "sigma_episode": math.sqrt(sw2) if math.isfinite(sw2) else math.nan, "episodes_per_seed": n,
                "sigma_seed_mean": sigma,
                "paper_delta": paper_delta, "seeds_for_paper_delta": seeds_needed(paper_delta, sigma, alpha, target),
                "pilot_delta": pilot_delta, "seeds_for_pilot_delta": seeds_needed(pilot_delta, sigma, alpha, target),
                "variance_from": "pilot" if a and b else "pilot (pooled; a method not in the pilot)",
            })  # fmt: skip
    return rows
