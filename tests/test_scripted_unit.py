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


def test_steers_into_the_curve_with_the_bicycle_angle() -> None:
    drv = ScriptedDriver(ego=EGO, obs=OBS)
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


def test_swerves_around_a_parked_car_in_its_lane_and_returns() -> None:
    drv = ScriptedDriver(ego=EGO, obs=OBS)
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    ob = np.zeros((16, 8), np.float32)
    ob[0] = [20.0, 0.0, 0.0, 0.0, 0.0, 4.3, 1.8, 2]  # a parked car 20 m ahead, on the route
    a = drv.act(*_inputs(straight, ob))
    assert drv._offset != 0.0 and a != 16
    drv.act(*_inputs(straight))  # obstacle gone: the driver heads back to the route
    assert drv._offset == 0.0


def test_reaction_delay_and_noise_scale_with_skill() -> None:
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    left = _arc(30.0, left=True)
    slow = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.3, steer_noise_deg=0.0), ego=EGO, obs=OBS)
    acts = [slow.act(*_inputs(straight))] + [slow.act(*_inputs(left)) for _ in range(4)]
    assert acts[:4] == [16, 16, 16, 16] and acts[4] > 16  # 3 steps (0.3 s) late
    best = ScriptedDriver(DriverConfig(skill=1.0), ego=EGO, obs=OBS)
    assert [best.act(*_inputs(straight)), best.act(*_inputs(left))][1] > 16
    noisy = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.0, steer_noise_deg=6.0, seed=1), ego=EGO)
    assert len({noisy.act(*_inputs(straight)) for _ in range(30)}) > 3
    again = ScriptedDriver(DriverConfig(skill=0.0, reaction_delay_s=0.0, steer_noise_deg=6.0, seed=1), ego=EGO)
    noisy.reset(seed=1)
    assert [noisy.act(*_inputs(straight)) for _ in range(10)] == [again.act(*_inputs(straight)) for _ in range(10)]


def test_bad_driver_config() -> None:
    with pytest.raises(ConfigError, match="skill"):
        DriverConfig(skill=1.5)
