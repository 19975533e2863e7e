"""Schedules as functions of the env-step counter (pure)."""

from __future__ import annotations

import pytest

from iddqn_sumo.errors import ConfigError
from iddqn_sumo.schedules import (
    EpsilonConfig,
    InterventionConfig,
    LambdaConfig,
    epsilon,
    intervention_index,
    interventions_started,
    lambda_h,
)


def test_epsilon_linear_to_the_floor() -> None:
    cfg = EpsilonConfig()
    assert epsilon(0, cfg) == 1.0
    assert epsilon(5_000, cfg) == pytest.approx(0.5)
    assert epsilon(9_800, cfg) == pytest.approx(0.02)
    assert epsilon(10**6, cfg) == 0.02


@pytest.mark.parametrize("value", [0.0, 0.5, 1.0])
def test_constant_lambda(value: float) -> None:
    cfg = LambdaConfig(schedule="constant", value=value)
    assert lambda_h(0, cfg) == lambda_h(10**6, cfg) == value


def test_lambda_decays_over_env_steps() -> None:
    cfg = LambdaConfig(schedule="decay", decay_steps=80_000)
    assert [lambda_h(s, cfg) for s in (0, 20_000, 40_000, 80_000, 120_000)] == [1.0, 0.75, 0.5, 0.0, 0.0]


def test_intervention_windows_and_budget() -> None:
    cfg = InterventionConfig(h_freq=20_000, h_steps=1_000, h_limit=5)
    assert intervention_index(0, cfg) == 0 and intervention_index(999, cfg) == 0
    assert intervention_index(1_000, cfg) == -1
    assert intervention_index(20_000, cfg) == 1 and intervention_index(80_999, cfg) == 4
    assert intervention_index(100_000, cfg) == -1  # budget of 5 used up
    assert sum(intervention_index(s, cfg) >= 0 for s in range(0, 200_000, 50)) == 5 * 1_000 // 50
    assert interventions_started(0, cfg) == 1 and interventions_started(19_999, cfg) == 1
    assert interventions_started(10**6, cfg) == 5
    doubled = InterventionConfig(h_freq=10_000, h_steps=1_000, h_limit=10)  # the ablation's doubled frequency
    assert interventions_started(10**6, doubled) == 10


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"schedule": "constant", "value": 1.5}, "outside [0, 1]"),
        ({"schedule": "constant", "value": -0.1}, "outside [0, 1]"),
        ({"schedule": "cosine"}, "unknown"),
    ],
)
def test_bad_lambda(kwargs: dict, needle: str) -> None:
    with pytest.raises(ConfigError, match=needle.replace("[", r"\[").replace("]", r"\]")):
        LambdaConfig(**kwargs)


def test_bad_interventions() -> None:
    with pytest.raises(ConfigError, match="h_steps"):
        InterventionConfig(h_freq=10, h_steps=20)
