"""The gymnasium env on real SUMO (integration tier, tiny configs)."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from helpers import city_net

import iddqn_sumo
from iddqn_sumo.config import EnvConfig
from iddqn_sumo.env import DrivingEnv
from iddqn_sumo.errors import SimulationError

pytestmark = pytest.mark.sumo

INFO_KEYS = {"crashed", "crash_kind", "success", "reward_parts", "distance_to_route", "route_progress_m"}
INFO_KEYS |= {"intervened", "human_action", "truncation_reason", "route_ahead", "obstacles", "light"}


@pytest.mark.parametrize("env_id", ["iddqn_sumo/Residential-v0", "iddqn_sumo/Coastal-v0"])
def test_check_env_passes_for_registered_ids(env_id: str) -> None:
    env = gym.make(env_id, preset="tiny")
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


def test_check_env_passes_for_a_custom_network(tmp_path: Path) -> None:
    env = gym.make("iddqn_sumo/Custom-v0", net_file=str(city_net(tmp_path)), preset="tiny")
    try:
        check_env(env.unwrapped, skip_render_check=True)
        obs, info = env.reset(seed=0)
        assert obs["image"].shape == EnvConfig.tiny().obs.shape
    finally:
        env.close()


def test_ids_are_registered() -> None:
    assert set(iddqn_sumo.ENV_IDS) <= set(gym.registry)
    from iddqn_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="net_file"):
        gym.make("iddqn_sumo/Custom-v0")


def test_spaces_and_info() -> None:
    env = DrivingEnv("residential", preset="tiny")
    try:
        assert env.action_space == gym.spaces.Discrete(33)
        obs, info = env.reset(seed=3)
        assert obs["image"].dtype == np.uint8 and obs["image"].shape == (12, 32, 64)
        assert obs["sensors"].shape == (6,) and obs["sensors"].dtype == np.float32
        assert set(info) >= INFO_KEYS
        obs, r, term, trunc, info = env.step(16)
        assert set(info) >= INFO_KEYS
        assert info["intervened"] is False and info["human_action"] == -1
        assert set(info["reward_parts"]) == {"r_pos", "r_sm", "r_cr"}
        assert sum(info["reward_parts"].values()) == pytest.approx(r)
        assert env.observation_space.contains(obs)
        # sensors: speed inside the band, pitch 0 on a flat map, heading aligned with the route at the start
        yaw, pitch, vx, vy, speed, steer = obs["sensors"]
        assert 32 / 3.6 - 1e-4 <= speed <= 40 / 3.6 + 1e-4 and pitch == 0.0 and abs(yaw) < 0.2
    finally:
        env.close()


def _rollout_hash(scenario: str, seed: int, actions: list[int], cfg: EnvConfig) -> tuple[str, list[float]]:
    env = DrivingEnv(scenario, config=cfg)
    h = hashlib.sha256()
    rewards = []
    try:
        obs, info = env.reset(seed=seed)
        h.update(obs["image"].tobytes())
        for a in actions:
            obs, r, term, trunc, info = env.step(a)
            h.update(obs["image"].tobytes())
            h.update(obs["sensors"].tobytes())
            h.update(np.float64(r).tobytes())
            h.update(info["obstacles"].tobytes())
            h.update(repr((info["crash_kind"], info["reward_parts"], info["light"])).encode())
            rewards.append(r)
            if term or trunc:
                obs, info = env.reset()
                h.update(obs["image"].tobytes())
    finally:
        env.close()
    return h.hexdigest(), rewards


def test_same_seed_same_actions_same_everything() -> None:
    """Determinism: two runs with the same seed and the same actions give identical hashes and returns."""
    rng = np.random.default_rng(0)
    actions = [int(a) for a in np.clip(16 + np.cumsum(rng.integers(-1, 2, 400)) // 4, 10, 22)]
    cfg = EnvConfig.tiny()
    a = _rollout_hash("residential", 11, actions, cfg)
    b = _rollout_hash("residential", 11, actions, cfg)
    c = _rollout_hash("residential", 12, actions, cfg)
    assert a == b
    assert a[0] != c[0]


_CHILD = """
import hashlib, sys
import numpy as np
from iddqn_sumo.env import DrivingEnv
env = DrivingEnv("coastal", preset="tiny")
h = hashlib.sha256()
obs, info = env.reset(seed=21)
for a in [16, 17, 18, 17, 16, 15, 14, 15, 16] * 20:
    obs, r, term, trunc, info = env.step(a)
    h.update(obs["image"].tobytes()); h.update(np.float64(r).tobytes())
    if term or trunc:
        break
env.close()
print(h.hexdigest())
"""


def test_same_episode_in_another_process() -> None:
    """libsumo is deterministic across processes too (parallel evaluation relies on it)."""
    import subprocess
    import sys

    runs = [subprocess.run([sys.executable, "-c", _CHILD], capture_output=True, text=True, check=True) for _ in "ab"]
    assert runs[0].stdout == runs[1].stdout and len(runs[0].stdout.strip()) == 64


def test_reset_with_a_seed_does_not_depend_on_history() -> None:
    env = DrivingEnv("residential", preset="tiny")
    try:
        first, _ = env.reset(seed=5)
        for a, seed in ((20, 99), (12, 7)):
            for _ in range(30):
                _, _, term, trunc, _ = env.step(a)
                if term or trunc:
                    break
            env.reset(seed=seed)
        again, _ = env.reset(seed=5)
        assert np.array_equal(first["image"], again["image"])
        assert np.array_equal(first["sensors"], again["sensors"])
    finally:
        env.close()


def test_a_second_env_in_one_process_is_refused() -> None:
    a = DrivingEnv("residential", preset="tiny")
    b = DrivingEnv("coastal", preset="tiny")
    try:
        a.reset(seed=0)
        with pytest.raises(SimulationError, match="one simulation per process"):
            b.reset(seed=0)
        a.close()
        a.close()  # idempotent
        b.reset(seed=0)  # free again once the first is closed
    finally:
        a.close()
        b.close()


def test_straight_ahead_eventually_leaves_the_road_and_terminates() -> None:
    env = DrivingEnv("residential", config=replace(EnvConfig.tiny(), max_episode_steps=3000))
    try:
        env.reset(seed=1)
        for _ in range(3000):
            _, r, term, trunc, info = env.step(32)  # full left lock: off the road within seconds
            if term or trunc:
                break
        assert term and info["crashed"] and info["crash_kind"] in ("offroad", "vehicle", "parked_car", "animal")
        assert r == -1.0 and info["reward_parts"]["r_cr"] == -1.0
        with pytest.raises(RuntimeError, match="reset"):
            env.step(16)
    finally:
        env.close()


def test_time_limit_truncates() -> None:
    env = DrivingEnv("coastal", config=replace(EnvConfig.tiny(), max_episode_steps=5))
    try:
        env.reset(seed=0)
        for _ in range(5):
            _, _, term, trunc, info = env.step(16)
        assert trunc and not term and info["truncation_reason"] == "time_limit"
    finally:
        env.close()


def test_render_rgb_array() -> None:
    env = DrivingEnv("residential", preset="tiny", render_mode="rgb_array")
    try:
        env.reset(seed=0)
        env.step(16)
        img = env.render()
        assert img is not None and img.shape == (128, 128, 3) and img.dtype == np.uint8
        assert img.std() > 5  # not a blank picture
    finally:
        env.close()


def test_bad_render_mode() -> None:
    from iddqn_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="render_mode"):
        DrivingEnv("residential", preset="tiny", render_mode="ansi")  # "human" is supported (test_gym_api.py)


def test_async_vector_env_one_sumo_per_subprocess() -> None:
    envs = gym.vector.AsyncVectorEnv(
        [lambda: DrivingEnv("residential", preset="tiny"), lambda: DrivingEnv("coastal", preset="tiny")],
        context="spawn",
    )
    try:
        obs, info = envs.reset(seed=[1, 2])
        assert obs["image"].shape == (2, 12, 32, 64)
        for _ in range(5):
            obs, r, term, trunc, info = envs.step(np.array([16, 16]))
        assert r.shape == (2,) and info["route_ahead"].shape == (2, 20, 2)
    finally:
        envs.close()


def test_gui_option_runs_sumo_gui_through_traci() -> None:
    """sumo-gui needs a display, so only the choice of backend and binary is checked here."""
    from iddqn_sumo.sim import _backend

    assert _backend(True).__name__ == "traci" and _backend(False).__name__ == "libsumo"
    env = DrivingEnv("residential", preset="tiny", gui=True)
    assert env.cfg.sim.gui is True
    env.close()


def _obstacle_hash(env: DrivingEnv, seed: int, steps: int) -> str:
    """Hash of what the car sees of the traffic over an episode's first ``steps`` steps, steered by the pursuit."""
    import hashlib

    from human_oracle.scripted import DriverConfig, ScriptedDriver

    driver = ScriptedDriver.for_env(DriverConfig(control="pursuit"), env)
    obs, info = env.reset(seed=seed)
    driver.reset(seed=seed)
    h = hashlib.sha256()
    for _ in range(steps):
        obs, _, term, trunc, info = env.step(driver.act(obs, info))
        h.update(np.asarray(info["obstacles"]).tobytes())
        if term or trunc:
            break
    return h.hexdigest()


def test_an_episode_on_a_net_with_signals_does_not_depend_on_the_episodes_before_it(
    tmp_path_factory: pytest.TempPathFactory,
) -> None:
    """The signals' phases are drawn from the episode's seed, not left where the last episode's end put them
    (issue 16: the city nets have signals; episode seeds, e.g. probes', must mean the same episode in any order)."""
    from tests.helpers import built_citynets

    net = built_citynets(tmp_path_factory)["district"]
    env = DrivingEnv(str(net), preset="fast")  # the fast preset's traffic meets the signals within 300 steps
    try:
        first = _obstacle_hash(env, 5, 300)
        _obstacle_hash(env, 3, 137)  # an episode of another length moves the simulation's clock on
        assert _obstacle_hash(env, 5, 300) == first
    finally:
        env.close()
