"""The paper's claims against run folders: the hierarchical bootstrap by hand and against scipy, the verdicts."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy import stats as sps
from synthetic_study import make_study

from analysis import claims, runs


def test_one_seed_each_matches_scipys_two_sample_bootstrap() -> None:
    rng = np.random.default_rng(5)
    a, b = rng.normal(3.0, 1.0, 50), rng.normal(2.0, 1.5, 40)
    diff, lo, hi = claims.difference_ci([a], [b], n_resamples=20_000)
    ref = sps.bootstrap((a, b), lambda x, y, axis=-1: x.mean(axis) - y.mean(axis), n_resamples=20_000,
                        method="percentile", random_state=np.random.default_rng(2)).confidence_interval  # fmt: skip
    se = math.sqrt(a.var() / len(a) + b.var() / len(b))
    assert diff == pytest.approx(a.mean() - b.mean())
    assert lo == pytest.approx(ref.low, abs=0.1 * se) and hi == pytest.approx(ref.high, abs=0.1 * se)


def test_seed_level_by_hand() -> None:
    # No spread within seeds: the resampled mean of (10, 20) is 10, 15 or 20 with probability 1/4, 1/2, 1/4, so the
    # 95 % interval of the difference to a constant c is [10 - c, 20 - c].
    better = [np.full(5, 10.0), np.full(5, 20.0)]
    for c, want in ((0.0, "supported"), (12.0, "not resolved"), (25.0, "contradicted")):
        diff, lo, hi = claims.difference_ci(better, [np.full(5, c)], n_resamples=4_000)
        assert (diff, lo, hi) == (pytest.approx(15.0 - c), pytest.approx(10.0 - c), pytest.approx(20.0 - c))
        assert claims.verdict(lo, hi) == want
    assert claims.verdict(math.nan, math.nan) == "not run"


def test_seeds_weigh_by_their_episodes() -> None:
    # seed means 0 (1 episode) and 30 (3 episodes): the pooled mean is 22.5, as the point estimate says.
    diff, _, _ = claims.difference_ci([np.zeros(1), np.full(3, 30.0)], [np.zeros(2)], n_resamples=100)
    assert diff == pytest.approx(22.5)
    boot = claims.hierarchical_mean([np.zeros(1), np.full(3, 30.0)], np.random.default_rng(0), 20_000)
    assert set(np.round(np.unique(boot), 6)) == {0.0, 22.5, 30.0}
    assert boot.mean() == pytest.approx(0.25 * 0 + 0.5 * 22.5 + 0.25 * 30.0, abs=0.3)


def test_claims_on_the_synthetic_study(tmp_path: Path) -> None:
    rs = runs.load_runs(make_study(tmp_path / "study"))
    rows = {(r["better"], r["worse"]): r for r in claims.check_claims(rs)}
    # synthetic returns grow with the variant's index: iddqn-decay 0, iddqn-1.0 1, ddqn 2, hg-dagger 3
    r = rows[("iddqn-decay", "iddqn-1.0")]
    assert r["residential_diff"] == pytest.approx(-100.0) and r["coastal_diff"] == pytest.approx(-100.0)
    assert r["residential_verdict"] == r["coastal_verdict"] == r["training_verdict"] == "contradicted"
    assert r["training_diff"] == pytest.approx(-100.0) and r["residential_seeds"] == (2, 2)
    assert rows[("iddqn-decay", "hg-dagger")]["residential_verdict"] == "contradicted"
    assert rows[("iddqn-decay", "hg-dagger")]["training_verdict"] == "not run"  # no RL episodes for HG-DAgger
    assert rows[("iddqn-decay", "iddqn-0.5")]["coastal_verdict"] == "not run"  # not in the study
    assert claims.tally(list(rows.values()))["coastal"]["not run"] == 8


def test_paper_comparison_ranks(tmp_path: Path) -> None:
    rs = runs.load_runs(make_study(tmp_path / "study"))
    rows = {(r["variant"], r["scenario"]): r for r in claims.paper_comparison(rs)}
    assert rows[("iddqn-decay", "residential")]["paper_rank"] == 1 and rows[("bc", "coastal")]["paper_rank"] == 7
    assert rows[("hg-dagger", "coastal")]["rank"] == 1 and rows[("iddqn-decay", "coastal")]["rank"] == 4
    assert rows[("iddqn-decay", "residential")]["mean"] == pytest.approx(35.0)  # 0..30 and 40..70
    assert math.isnan(rows[("bc", "residential")]["mean"]) and rows[("bc", "residential")]["seeds"] == 0


def test_a_run_still_training_has_no_training_verdict(tmp_path: Path) -> None:
    study = make_study(tmp_path / "study")
    (study / "cells" / "iddqn-1.0__s1" / "complete.json").unlink()  # seed 1 of iddqn-1.0 is still training
    rs = runs.load_runs(study)
    row = [r for r in claims.check_claims(rs) if (r["better"], r["worse"]) == ("iddqn-decay", "iddqn-1.0")][0]
    assert row["training_seeds"] == (2, 1) and row["residential_seeds"] == (2, 2)
    (study / "cells" / "iddqn-1.0__s1" / "stages").mkdir()
    (study / "cells" / "iddqn-1.0__s1" / "stages" / "train.json").write_text("{}")  # training done, EPM pending
    row = [r for r in claims.check_claims(runs.load_runs(study)) if r["worse"] == "iddqn-1.0"][0]
    assert row["training_seeds"] == (2, 2)
