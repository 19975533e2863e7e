"""Schedules that depend only on the env-step counter: epsilon, the human weight lambda_h, and interventions.

All are pure functions of the number of env steps taken so far (``step``, starting at 0), so a resumed run continues
them exactly from its step counter.

* epsilon: from ``start`` down by ``decay_per_step`` each env step to ``floor`` (paper: 1, 1e-4).
* lambda_h: constant (0, 0.5, 1) or linear from 1 to 0 over ``decay_steps`` env steps (paper: 80k).
* interventions: the k-th intervention (k = 0 ... h_limit - 1) covers env steps
  [first_step + k * h_freq, first_step + k * h_freq + h_steps). The paper gives h_freq = 20k and H_limit = 5 but
  not h_steps; we take 1,000 steps (about one successful episode, 100 s of driving at 10 Hz), so the human drives
  5k of a 100k-step run.
"""

from __future__ import annotations

from dataclasses import dataclass

from .config import _check

LAMBDA_SCHEDULES = ("constant", "decay")


@dataclass(frozen=True)
class EpsilonConfig:
    """Epsilon-greedy exploration."""

    start: float = 1.0
    """Epsilon at step 0 (1)."""
    decay_per_step: float = 1e-4
    """Linear decrease per env step (1/step)."""
    floor: float = 0.02
    """Lowest epsilon (1)."""

    def __post_init__(self) -> None:
        _check(0.0 <= self.floor <= self.start <= 1.0, "epsilon: need 0 <= floor <= start <= 1")
        _check(self.decay_per_step >= 0, "epsilon.decay_per_step must be >= 0")


@dataclass(frozen=True)
class LambdaConfig:
    """The human weight lambda_h of the combined Q-value."""

    schedule: str = "decay"
    """'constant' (value) or 'decay' (linear from 1 to 0)."""
    value: float = 1.0
    """lambda_h of the constant schedule, in [0, 1] (1)."""
    decay_steps: int = 80_000
    """Env steps over which the decay schedule goes from 1 to 0 (steps)."""

    def __post_init__(self) -> None:
        _check(
            self.schedule in LAMBDA_SCHEDULES,
            f"lambda_h schedule {self.schedule!r} is unknown; use one of {', '.join(LAMBDA_SCHEDULES)}",
        )
        _check(0.0 <= self.value <= 1.0, f"lambda_h = {self.value} is outside [0, 1]; choose a value in [0, 1]")
        _check(self.decay_steps >= 1, "lambda_h decay_steps must be >= 1")


@dataclass(frozen=True)
class InterventionConfig:
    """When the human takes over."""

    h_freq: int = 20_000
    """Env steps between the starts of two interventions (steps)."""
    h_steps: int = 1_000
    """Env steps one intervention lasts (steps)."""
    h_limit: int = 5
    """Most interventions in a run (1)."""
    first_step: int = 0
    """Env step at which the first intervention starts (steps)."""

    def __post_init__(self) -> None:
        _check(self.h_freq >= 1 and self.h_steps >= 0, "interventions: need h_freq >= 1 and h_steps >= 0")
        _check(self.h_steps <= self.h_freq, "interventions: h_steps must not exceed h_freq")
        _check(self.h_limit >= 0 and self.first_step >= 0, "interventions: h_limit and first_step must be >= 0")


def epsilon(step: int, cfg: EpsilonConfig) -> float:
    """Epsilon after ``step`` env steps."""
    return max(cfg.floor, cfg.start - cfg.decay_per_step * step)


def lambda_h(step: int, cfg: LambdaConfig) -> float:
    """lambda_h after ``step`` env steps."""
    if cfg.schedule == "constant":
        return cfg.value
    return max(0.0, 1.0 - step / cfg.decay_steps)


def intervention_index(step: int, cfg: InterventionConfig) -> int:
    """Index k of the intervention covering ``step``, or -1 when the agent drives."""
    rel = step - cfg.first_step
    if rel < 0 or cfg.h_steps == 0:
        return -1
    k, within = divmod(rel, cfg.h_freq)
    return k if k < cfg.h_limit and within < cfg.h_steps else -1


def interventions_started(step: int, cfg: InterventionConfig) -> int:
    """How many interventions have begun by (and including) env step ``step``."""
    rel = step - cfg.first_step
    if rel < 0 or cfg.h_steps == 0:
        return 0
    return min(cfg.h_limit, rel // cfg.h_freq + 1)
