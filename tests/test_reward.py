"""Reward terms against hand-computed values (pure)."""

from __future__ import annotations

import math

import pytest

from iddqn_sumo.config import RewardConfig
from iddqn_sumo.reward import positional_reward, smoothness_penalty, step_reward


def test_positional_reward_is_capped_at_one_inside_the_threshold() -> None:
    # d^2 = 0.1 < beta = 0.2 -> exp(+0.02) > 1 -> capped
    assert positional_reward(math.sqrt(0.1), 0.2, 0.2) == 1.0
    assert positional_reward(0.0, 0.2, 0.2) == 1.0


def test_positional_reward_by_hand() -> None:
    # d = 2: exp(-0.2 * (4 - 0.2)) = exp(-0.76) = 0.467666...
    assert positional_reward(2.0, 0.2, 0.2) == pytest.approx(0.4676664270, abs=1e-9)
    # d = 1: exp(-0.2 * 0.8) = exp(-0.16) = 0.852143...
    assert positional_reward(1.0, 0.2, 0.2) == pytest.approx(0.8521437890, abs=1e-9)


def test_smoothness_penalty_by_hand() -> None:
    assert smoothness_penalty([], 0.5) == 0.0
    assert smoothness_penalty([0.3], 0.5) == 0.0
    # B = [-0.8, 0.8, -0.8, 0.8]: mean 0, population std 0.8 -> -0.4
    assert smoothness_penalty([-0.8, 0.8, -0.8, 0.8], 0.5) == pytest.approx(-0.4)
    # B = [0, 0.1, 0.2, 0.3]: mean 0.15, var = (0.0225+0.0025+0.0025+0.0225)/4 = 0.0125
    assert smoothness_penalty([0.0, 0.1, 0.2, 0.3], 0.5) == pytest.approx(-0.5 * math.sqrt(0.0125))


def test_step_reward_parts_sum_to_the_total_and_crash_overrides() -> None:
    cfg = RewardConfig()
    r, parts = step_reward(1.0, [0.0, 0.1, 0.2, 0.3], False, cfg)
    assert r == pytest.approx(0.8521437890 - 0.5 * math.sqrt(0.0125))
    assert sum(parts.values()) == pytest.approx(r)
    r, parts = step_reward(0.0, [0.0], True, cfg)
    assert r == -1.0 and parts == {"r_pos": 0.0, "r_sm": 0.0, "r_cr": -1.0}
