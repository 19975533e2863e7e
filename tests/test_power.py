"""The power analysis (``python -m analysis power``) against textbook cases and simulated pilots."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from analysis import power
from analysis.__main__ import main
from analysis.runs import load_runs
from tests.synthetic_study import make_study


def test_textbook_sample_sizes() -> None:
    # two-sided two-sample t-test, alpha 0.05, power 0.8: d = 0.5 -> 64, 0.8 -> 26, 1.0 -> 17 per group (Cohen 1988)
    assert [power.seeds_needed(d, 1.0) for d in (0.5, 0.8, 1.0)] == [64, 26, 17]
    assert power.seeds_needed(50.0, 100.0) == 64  # only the ratio matters
    assert power.power(0.5, 1.0, 64) == pytest.approx(0.80, abs=0.01)
    assert power.seeds_needed(0.0, 1.0) is None and power.seeds_needed(0.01, 1.0) is None  # beyond MAX_SEEDS


def test_power_of_a_huge_effect_is_one_not_nan() -> None:
    # scipy's nct returned NaN here (ncp 38.7, df 18): power must be 1, and seeds_needed must not skip past it
    assert power.power(38.7 * (2 * 300 / 10) ** 0.5, 300**0.5, 10) == pytest.approx(1.0)


def test_variance_components_recover_a_simulated_pilot() -> None:
    rng = np.random.default_rng(0)
    sigma_b, sigma_w = 30.0, 100.0
    groups = [[mu + rng.normal(0, sigma_b) + rng.normal(0, sigma_w, 200) for _ in range(60)] for mu in (0.0, 500.0)]
    sb2, sw2, n = power.variance_components(groups)
    assert n == 200
    assert math.sqrt(sw2) == pytest.approx(sigma_w, rel=0.03)
    assert math.sqrt(sb2) == pytest.approx(sigma_b, rel=0.2)


def test_no_seed_spread_gives_zero_seed_variance() -> None:
    same = [np.array([0.0, 10.0]), np.array([10.0, 0.0])]  # identical seed means
    sb2, sw2, n = power.variance_components([same])
    assert sb2 == 0.0 and sw2 == pytest.approx(50.0) and n == 2


def test_table_from_a_study_and_the_cli(tmp_path: Path) -> None:
    study = make_study(tmp_path / "study")
    rows = power.power_table(load_runs(study), episodes=50)
    r = next(r for r in rows if (r["better"], r["worse"], r["metric"]) == ("iddqn-decay", "ddqn", "residential"))
    assert r["paper_delta"] == pytest.approx(858.90 - 762.00)
    sigma = math.sqrt(r["sigma_seed"] ** 2 + r["sigma_episode"] ** 2 / 50)
    assert r["seeds_for_paper_delta"] == power.seeds_needed(r["paper_delta"], sigma)
    assert r["pilot_delta"] < 0  # the synthetic study's DDQN scores above iDDQN
    out = tmp_path / "power.csv"
    assert main(["power", str(study), "--out", str(out)]) == 0
    with out.open() as f:
        assert len(list(csv.DictReader(f))) == len(rows)
    assert main(["power", str(study), "--alpha", "2", "--out", str(tmp_path / "x.csv")]) != 0
    assert not (tmp_path / "x.csv").exists()
