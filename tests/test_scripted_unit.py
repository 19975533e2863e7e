"""The scripted driver on hand-made inputs (pure: no SUMO)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from human_oracle import HumanPolicy, ScriptedDriver
from human_oracle.scripted import DriverConfig
from iddqn_sumo.config import EgoConfig, ObsConfig
from iddqn_sumo.errors import ConfigError

EGO = EgoConfig()
OBS = ObsConfig(height_px=64, width_px=128, m_per_px=0.75, ego_row=54)


def _arc(radius: float, left: bool) -> np.ndarray:
    """Route-ahead points every 2 m on a circle through the ego, in the ego frame."""
    s = 2.0 * np.arange(1, 21)
    sign = 1.0 if left else -1.0
    return np.stack([radius * np.sin(s / radius), sign * radius * (1 - np.cos(s / radius))], axis=1)


def _inputs(route: np.ndarray, obstacles: np.ndarray | None = None) -> tuple[dict, dict]:
    obs = {"image": np.full((12, OBS.height_px, OBS.width_px), 255, np.uint8), "sensors": np.zeros(6, np.float32)}
    info = {
        "route_ahead": route.astype(np.float32),
        "speed_kmh": 36.0,
        "obstacles": np.zeros((16, 8), np.float32) if obstacles is None else obstacles,
    }
    return obs, info


def test_it_is_a_human_policy() -> None:
    assert isinstance(ScriptedDriver(), HumanPolicy)


def test_pursuit_steers_into_the_curve_with_the_bicycle_angle() -> None:
    drv = ScriptedDriver(DriverConfig(control="pursuit"), ego=EGO, obs=OBS)
    radius = 40.0
    left = drv.steer_deg(*_inputs(_arc(radius, left=True)))
    drv.reset()
    right = drv.steer_deg(*_inputs(_arc(radius, left=False)))
    assert left > 0 > right and left == pytest.approx(-right, rel=1e-6)
    # on a circle of radius R through the centre of gravity the bicycle needs about atan(L / R); pursuit from the
    # rear axle (behind the circle) asks for less, and the car settles slightly outside the route in steady state
    need = math.degrees(math.atan(EGO.wheelbase_m / radius))
    assert 0.5 * need < left < need
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    assert drv.act(*_inputs(straight)) == 16


def test_search_steers_into_the_curve_with_the_bicycle_angle() -> None:
    drv = ScriptedDriver(DriverConfig(control="search"), ego=EGO, obs=OBS)
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    assert drv.act(*_inputs(straight)) == 16
    for radius in (12.0, 40.0):
        need = math.degrees(math.atan(EGO.wheelbase_m / radius))  # the bicycle's steady angle on the circle
        obs, info = _inputs(_arc(radius, left=True))
        info["steer_deg"] = need  # already in the curve
        left = drv.steer_deg(obs, info)
        obs, info = _inputs(_arc(radius, left=False))
        info["steer_deg"] = -need
        right = drv.steer_deg(obs, info)
        assert left == pytest.approx(-right) and abs(left - need) <= 2 * EGO.steer_step_deg, (radius, left, need)


def test_search_keeps_the_body_on_the_road_rather_than_the_centre_on_the_route() -> None:
    """A route 0.5 m right of the car along a road edge 1.2 m right of it: following the route would put the car's
    right side (0.9 m from its centre) off the road, so the search steers left of the route; pursuit does not."""
    path = np.stack([2.0 * np.arange(1, 21), np.full(20, -0.5)], axis=1)
    obs, info = _inputs(path)
    edge_col = int(OBS.width_px / 2 + 1.2 / OBS.m_per_px)
    obs["image"][-3][:, edge_col:] = 0  # drivable channel of the newest frame: nothing right of the edge
    search = DriverConfig(control="search")
    assert ScriptedDriver(search, ego=EGO, obs=OBS).act(obs, info) >= 16
    assert ScriptedDriver(DriverConfig(control="pursuit"), ego=EGO, obs=OBS).act(obs, info) < 16
    free = _inputs(path)
    assert ScriptedDriver(search, ego=EGO, obs=OBS).act(*free) < 16  # with road everywhere it heads for the route


def test_search_plans_are_the_envs_actions() -> None:
    from human_oracle.search import coarse_plans, plans, refined_plans

    coarse = coarse_plans(EGO.n_actions)
    assert len(coarse) == 9 * 9 * 5 + 33 and coarse.min() == 0 and coarse.max() == EGO.n_actions - 1
    cmds = plans(EGO, 24, (3, 10), coarse[:2])
    assert np.allclose(np.degrees(cmds[0]), -EGO.max_steer_deg) and cmds.shape == (2, 24)
    ref = refined_plans(np.array([0, 16, 32]), EGO.n_actions)
    assert set(ref[:, 0]) == set(range(EGO.n_actions)) and len(ref) == 33 * 9 and ref.min() >= 0 and ref.max() <= 32


def test_swerves_around_a_parked_car_in_its_lane_and_returns() -> None:
    drv = ScriptedDriver(ego=EGO, obs=OBS)
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    ob = np.zeros((16, 8), np.float32)
    ob[0] = [20.0, 0.0, 0.0, 0.0, 0.0, 4.3, 1.8, 2]  # a parked car 20 m ahead, on the route
    acts = [drv.act(*_inputs(straight, ob)) for _ in range(3)]  # the aim moves sideways at AIM_RATE_MPS
    assert drv._offset > 0.0 and max(acts) > 16
    drv.act(*_inputs(straight))  # obstacle gone: the driver heads back to the route
    assert drv._offset == 0.0


def test_reaction_delay_and_noise_scale_with_skill() -> None:
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    slow = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.3, steer_noise_deg=0.0), ego=EGO, obs=OBS)
    seen = [_inputs(straight)] + [_inputs(_arc(r, left=True)) for r in (60.0, 30.0, 20.0, 15.0, 12.0)]
    acts = [slow.act(*s) for s in seen]
    best = ScriptedDriver(DriverConfig(skill=1.0), ego=EGO, obs=OBS)
    now = [best.act(*s) for s in seen]
    assert acts[:4] == [now[0]] * 4 and acts[4:] == now[1:3]  # 3 steps (0.3 s) late
    assert now[-1] > 16
    noisy = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.0, steer_noise_deg=6.0, seed=1), ego=EGO)
    assert len({noisy.act(*_inputs(straight)) for _ in range(30)}) > 3
    again = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.0, steer_noise_deg=6.0, seed=1), ego=EGO)
    noisy.reset(seed=1)
    assert [noisy.act(*_inputs(straight)) for _ in range(10)] == [again.act(*_inputs(straight)) for _ in range(10)]


def test_bad_driver_config() -> None:
    with pytest.raises(ConfigError, match="skill"):
        DriverConfig(skill=1.5)
    with pytest.raises(ConfigError, match="driver.control='mpc': use 'pursuit', 'plan' or 'search'"):
        DriverConfig(control="mpc")


def test_the_default_steering_is_plan_and_an_old_saved_config_keeps_pursuit(tmp_path) -> None:
    """Issue 16: 'plan' is the default since it met the rule of docs/scenarios.md section 7; a run config written
    before that left ``control`` out at its old default, 'pursuit', and must keep steering so when resumed."""
    import tomli_w

    from iddqn_sumo.config import load_saved, load_toml, save_toml, to_dict
    from iddqn_sumo.runs import TrainConfig
    from sumo_scenarios.probe import DEFAULT_CONTROL, PROBES

    assert DriverConfig().control == DEFAULT_CONTROL == "plan"
    assert {p.name: p.control for p in PROBES}["lanekeep"] == "pursuit"
    cfg = TrainConfig.preset("tiny")
    save_toml(cfg, tmp_path / "new.toml")  # a run written now names its steering
    assert 'control = "plan"' in (tmp_path / "new.toml").read_text()
    assert load_saved(TrainConfig, tmp_path / "new.toml") == cfg
    old = to_dict(cfg, omit_unused=True)
    del old["driver"]["control"]  # what every run wrote before the switch
    (tmp_path / "old.toml").write_text(tomli_w.dumps(old))
    assert load_saved(TrainConfig, tmp_path / "old.toml").driver.control == "pursuit"
    assert load_toml(TrainConfig, tmp_path / "old.toml").driver.control == "plan"  # a user's partial file: defaults
