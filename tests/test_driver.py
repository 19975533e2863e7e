"""Acceptance: the roads are drivable with 33 angles at 32-40 km/h, and crashes are detected.

The scripted driver (its default steering, 'plan', on the env's road map) at its best skill must finish >= 90 % of
20 seeded episodes with success (return > 1000) and no crash on each network; a uniformly random policy must crash
in >= 95 % of episodes. Episodes are seeded, so the outcome is reproducible (same seed, same config -> same returns).
"""

from __future__ import annotations

import numpy as np
import pytest

from human_oracle import HumanPolicy, ScriptedDriver
from human_oracle.scripted import DriverConfig
from iddqn_sumo.env import DrivingEnv

pytestmark = pytest.mark.sumo


def _drive(scenario: str, seeds: range, policy: str) -> list[dict]:
    env = DrivingEnv(scenario, preset="fast")
    driver = ScriptedDriver.for_env(DriverConfig(skill=1.0), env)  # the default driver, as training builds it
    assert isinstance(driver, HumanPolicy)
    rng = np.random.default_rng(123)
    out = []
    try:
        for seed in seeds:
            obs, info = env.reset(seed=seed)
            driver.reset()
            while True:
                a = driver.act(obs, info) if policy == "scripted" else int(rng.integers(env.action_space.n))
                obs, _, term, trunc, info = env.step(a)
                if term or trunc:
                    break
            out.append(info)
    finally:
        env.close()
    return out


@pytest.mark.parametrize("scenario", ["residential", "coastal_v0"])
def test_scripted_driver_succeeds(scenario: str) -> None:
    infos = _drive(scenario, range(20), "scripted")
    ok = [i["success"] and not i["crashed"] for i in infos]
    outcomes = [("success" if i["success"] else i["crash_kind"] or i["truncation_reason"]) for i in infos]
    assert sum(ok) >= 18, outcomes
    assert all(i["episode_return"] > 1000 for i, good in zip(infos, ok, strict=True) if good)


@pytest.mark.parametrize("scenario", ["residential", "coastal_v0"])
def test_random_policy_crashes(scenario: str) -> None:
    infos = _drive(scenario, range(20), "random")
    assert sum(i["crashed"] for i in infos) >= 19
    assert not any(i["success"] for i in infos)


def test_scripted_returns_are_reproducible() -> None:
    a = [i["episode_return"] for i in _drive("residential", range(2), "scripted")]
    b = [i["episode_return"] for i in _drive("residential", range(2), "scripted")]
    assert a == b
