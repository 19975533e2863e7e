"""Issue 15: the test scenarios are harder than residential, measured from the scenarios alone, and drivable.

Tiers: the stats and raster tests need only sumolib; the ``sumo`` ones start libsumo; the 20-episode driver
acceptance is ``slow`` (its cheaper CI version drives fewer episodes and can still fail).
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import iddqn_sumo  # noqa: F401  (registers the ids)
import sumo_scenarios
from sumo_scenarios import Appearance, stats
from sumo_scenarios.probe import PROBES, probe_scenario

ROOT = Path(__file__).resolve().parents[1]
SUITE_TEST_SCENARIOS = ("residential_routes", "mountain", "coastal")
NEW_IDS = ("iddqn_sumo/Coastal-v1", "iddqn_sumo/Mountain-v0", "iddqn_sumo/ResidentialRoutes-v0")


def _stats_rows() -> dict[str, dict]:
    """The rows of ``python -m sumo_scenarios stats --json`` (the command's own output, not a re-computation)."""
    out = subprocess.run(
        [sys.executable, "-m", "sumo_scenarios", "stats", "residential", *SUITE_TEST_SCENARIOS, "--json"],
        cwd=ROOT, capture_output=True, text=True, check=True, env={**os.environ, "PYTHONPATH": str(ROOT)},
    )  # fmt: skip
    rows = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    return {r["scenario"]: r for r in rows}


def test_every_test_scenario_is_at_least_as_hard_as_residential() -> None:
    rows = _stats_rows()
    base = rows["residential"]
    for name in SUITE_TEST_SCENARIOS:
        assert stats.harder_or_equal(rows[name], base) == [], name


def test_new_networks_lie_outside_the_training_range() -> None:
    rows = _stats_rows()
    base = rows["residential"]
    for name in ("coastal", "mountain"):
        beyond = stats.outside_range(rows[name], base)
        assert len(beyond) >= 2, (name, beyond)
    # the issue's examples: tighter curves than any in residential, narrower lanes, more frequent night
    c = rows["coastal"]
    assert c["radius_p1_m"] < base["radius_p1_m"] and c["lane_width_mean_m"] < base["lane_width_mean_m"]
    assert c["p_night"] > base["p_night"] and c["mean_noise_std"] > base["mean_noise_std"]
    assert c["appearance"] and not base["appearance"]


def test_old_coastal_stays_available_and_was_easier() -> None:
    spec = sumo_scenarios.SCENARIOS["coastal_v0"]
    assert spec.net_file.is_file() and spec.appearance.is_default
    assert gym.spec("iddqn_sumo/Coastal-v0").kwargs["scenario"] == "coastal_v0"
    assert gym.spec("iddqn_sumo/Coastal-v1").kwargs["scenario"] == "coastal"
    rows = {r["scenario"]: r for r in map(stats.scenario_stats, ("residential", "coastal_v0"))}
    # what issue 15 measured: the first coastal was easier than the training env on curvature and junctions
    assert rows["coastal_v0"]["share_r50"] < rows["residential"]["share_r50"]
    assert rows["coastal_v0"]["junctions3"] == 0
    smoke = (ROOT / "studies" / "smoke.toml").read_text()
    assert 'eval_scenarios = ["residential", "coastal_v0"]' in smoke


def test_appearance_validation() -> None:
    with pytest.raises(ValueError, match="centre_line"):
        Appearance(centre_line="wavy")
    with pytest.raises(ValueError, match="shoulder_cover"):
        Appearance(shoulder_cover=0.0)
    assert Appearance().is_default and not sumo_scenarios.SCENARIOS["coastal"].appearance.is_default


def test_coastal_raster_shows_what_training_never_shows() -> None:
    from iddqn_sumo.config import EnvConfig
    from iddqn_sumo.observation import Rasterizer
    from iddqn_sumo.scenario import load_scenario

    cfg = EnvConfig.fast()
    res = cfg.obs.m_per_px
    coastal, resid = load_scenario("coastal"), load_scenario("residential")
    for sc in (coastal, resid):
        ras = Rasterizer(sc, cfg.obs, cfg.light)
        values = set(np.unique(ras.drivable).tolist())
        if sc is resid:
            assert values == {0, 255} and ras._posts is None  # binary road, empty obstacle layer
            assert ras.light_cfg == cfg.light
        else:
            # sand beside the road (never on it) and posts off the road
            assert values == {0, sumo_scenarios.SCENARIOS["coastal"].appearance.shoulder_level, 255}
            _, drivable, _ = sc.layers(res)
            assert not (ras.drivable[drivable > 0] != 255).any()
            assert ras._posts is not None and ras._posts.any() and not (ras._posts & drivable).any()
            assert ras.light_cfg.noise_std[0] > 0 and ras.light_cfg.intensity[0] < 1.0  # noisy, dimmer days

    # dashed centre line, no edge lines: far less marking per lane metre than residential's solid lines
    def marking_per_lane_m(sc):  # noqa: ANN001, ANN202
        _, drivable, markings = sc.layers(res)
        return (markings > 0).sum() / (drivable > 0).sum()

    assert marking_per_lane_m(coastal) < 0.4 * marking_per_lane_m(resid)


@pytest.mark.sumo
def test_residential_is_byte_identical_to_before_issue_15() -> None:
    """Residential's rasters and two scripted episodes hash to what they gave before the appearance and traffic
    fields existed (computed at commit 4bef8cd). If a later change to the env is meant to change residential,
    recompute the hashes with this test's code and say so in the commit. Recomputed once since: the episode hash
    for the held-out route split (issue 15 item 4b: residential's ego routes never take the 11 held-out junction
    movements, so its episodes are drawn anew); the raster hash is unchanged."""
    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.env import DrivingEnv

    env = DrivingEnv("residential", preset="fast")
    h = hashlib.sha256()
    _, d, m = env.scenario.layers(env.cfg.obs.m_per_px)
    h.update(d.tobytes())
    h.update(m.tobytes())
    assert h.hexdigest() == "46bc383a8fc8196f5d9e445d1e170a0874021abaff7a7d964d667553a8cdeb53"
    drv = ScriptedDriver(DriverConfig(skill=0.75, control="pursuit"), ego=env.cfg.ego, obs=env.cfg.obs)
    try:
        for seed in (0, 1):
            obs, info = env.reset(seed=seed)
            drv.reset(seed=seed)
            for _ in range(300):
                obs, r, term, trunc, info = env.step(drv.act(obs, info))
                h.update(obs["image"].tobytes())
                h.update(np.float64(r).tobytes())
                h.update(info["obstacles"].tobytes())
                if term or trunc:
                    break
    finally:
        env.close()
    assert h.hexdigest() == "de74f2792660e72504d97d4d836c7d407278ceebb7d06170f312bd4b576bbeb7"


@pytest.mark.sumo
@pytest.mark.parametrize("env_id", NEW_IDS)
def test_check_env_passes_for_the_new_ids(env_id: str) -> None:
    env = gym.make(env_id, preset="tiny")
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


@pytest.mark.sumo
@pytest.mark.parametrize("scenario", ["coastal", "mountain", "residential_routes"])
def test_new_scenarios_are_deterministic(scenario: str) -> None:
    from iddqn_sumo.env import DrivingEnv

    env = DrivingEnv(scenario, preset="tiny")
    try:
        runs = []
        for _ in range(2):
            obs, info = env.reset(seed=11)
            frames, rewards = [obs["image"].copy()], []
            for k in range(40):
                obs, r, term, trunc, info = env.step(16 + (k % 3) - 1)
                frames.append(obs["image"].copy())
                rewards.append(r)
                if term or trunc:
                    break
            runs.append((np.stack(frames), rewards, info["episode_seed"]))
        assert np.array_equal(runs[0][0], runs[1][0]) and runs[0][1] == runs[1][1]
        if scenario == "coastal":
            assert env.sim.background_count() <= round(5 * 1.3)  # tiny preset: 5 vehicles, scaled by 1.3
    finally:
        env.close()


def _rates(scenario: str, episodes: int, names: tuple[str, ...]) -> dict[str, float]:
    probes = [p for p in PROBES if p.name in names]
    return {r["probe"]: r["success_rate"] for r in probe_scenario(scenario, episodes, "fast", probes)}


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["residential", *SUITE_TEST_SCENARIOS])
def test_scripted_driver_finishes_80_percent_of_20_episodes(scenario: str) -> None:
    assert _rates(scenario, 20, ("skill1",))["skill1"] >= 0.8


@pytest.mark.sumo
@pytest.mark.slow
def test_weaker_probes_do_worse_on_coastal_than_on_residential() -> None:
    names = ("skill0.5", "lanekeep")
    coastal, resid = _rates("coastal", 20, names), _rates("residential", 20, names)
    assert coastal["skill0.5"] < resid["skill0.5"] and coastal["lanekeep"] < resid["lanekeep"]


@pytest.mark.sumo
def test_scripted_driver_on_the_new_networks_ci_tier() -> None:
    """The CI tier of the two slow tests above: skill 1 on 8 seeded episodes (it fails if the networks become
    undrivable), and issue 15's acceptance that skill 0.5 does worse on coastal than on residential on the 20 seeded
    episodes it is stated on. 8 episodes cannot tell them apart: on seeds 0-7 both finish 3/8 with the plan driver
    (and 0.375 both with the pursuit, after the route split), against 8/20 and 11/20 on seeds 0-19."""
    for scenario in ("coastal", "mountain"):
        assert _rates(scenario, 8, ("skill1",))["skill1"] >= 0.75, scenario
    assert _rates("coastal", 20, ("skill0.5",))["skill0.5"] < _rates("residential", 20, ("skill0.5",))["skill0.5"]
