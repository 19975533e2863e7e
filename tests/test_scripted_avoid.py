"""The closed-loop avoidance (human_oracle/avoid.py) on hand-built crossings, driven in the env's bicycle model
(pure: no SUMO). A straight two-lane road, the ego in the right lane (route = its centre line), the oncoming lane
to its left, the road's edge 0.85 m beside the car on the right; one animal walks straight across."""

from __future__ import annotations

import math

import numpy as np
import pytest

from human_oracle.scripted import DriverConfig, ScriptedDriver
from iddqn_sumo.config import EgoConfig, ObsConfig
from iddqn_sumo.dynamics import EgoState, action_to_steer_deg, step
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.geometry import boxes_overlap, world_to_local
from iddqn_sumo.obstacles import KIND_ANIMAL, Obstacles, ego_table

EGO = EgoConfig()
OBS = ObsConfig(height_px=64, width_px=128, m_per_px=0.75, ego_row=54)
ROAD = (-1.75, 5.25)
"""The road's right and left edges, world y (m): the ego's lane is centred on y = 0."""
ANIMAL_LW = (1.0, 0.5)


def _raster(e: EgoState) -> np.ndarray:
    """The drivable channel of a frame at the ego's pose (newest frame last, channel 0 of 3)."""
    rows, cols = np.mgrid[0 : OBS.height_px, 0 : OBS.width_px]
    lx, ly = (OBS.ego_row - rows) * OBS.m_per_px, (OBS.width_px / 2 - cols) * OBS.m_per_px
    wy = e.y + lx * math.sin(e.yaw) + ly * math.cos(e.yaw)
    img = np.zeros((12, OBS.height_px, OBS.width_px), np.uint8)
    img[-3] = np.where((wy >= ROAD[0]) & (wy <= ROAD[1]), 255, 0)
    return img


def _drive(model: str, animal_x: float, animal_speed: float, from_left: bool) -> str:
    """Drive 6 s past an animal that starts 7 m beside the route at ``animal_x`` and walks across: the outcome."""
    drv = ScriptedDriver(DriverConfig(avoid_model=model), ego=EGO, obs=OBS)
    e = EgoState(0.0, 0.0, 0.0, 40 / 3.6)
    side = 1.0 if from_left else -1.0
    ax, ay, vy = animal_x, 7.0 * side, -side * animal_speed
    for _ in range(int(6.0 / 0.1)):
        box = np.array([[ax, ay, math.atan2(vy, 0.0), *ANIMAL_LW]])
        ob = Obstacles(
            box, np.array([[0.0, vy]]), np.array([KIND_ANIMAL]), np.array([(ax - e.x) ** 2 + (ay - e.y) ** 2])
        )
        route = world_to_local(np.stack([e.x + 2.0 * np.arange(1, 21), np.zeros(20)], axis=1), e.x, e.y, e.yaw)
        obs = {"image": _raster(e), "sensors": np.zeros(6, np.float32)}
        info = {"route_ahead": route, "obstacles": ego_table(ob, e.x, e.y, e.yaw), "speed_kmh": e.speed * 3.6}
        info["steer_deg"] = math.degrees(e.steer)
        e = step(e, math.radians(action_to_steer_deg(drv.act(obs, info), EGO)), 0.1, EGO)
        ay += vy * 0.1
        if boxes_overlap(np.array([e.x, e.y, e.yaw, EGO.length_m, EGO.width_m]), box)[0]:
            return "animal"
        corners = [
            (e.x + fx * math.cos(e.yaw) - fy * math.sin(e.yaw), e.y + fx * math.sin(e.yaw) + fy * math.cos(e.yaw))
            for fx in (-2.25, 2.25)
            for fy in (-0.9, 0.9)
        ]
        if any(not ROAD[0] <= cy <= ROAD[1] for _, cy in corners):
            return "offroad"
    return "success"


def test_an_animal_from_the_oncoming_side_the_linear_shift_hits_and_the_closed_loop_plan_passes() -> None:
    """Crossing from the oncoming side at 1.3 m/s, starting 45 m ahead: the old choice (a fixed offset, predicted as
    a linear shift over 1.2 s) hits it; the plan predicted with the driver's own pursuit and the bicycle passes."""
    assert _drive("offsets", 45.0, 1.3, from_left=True) == "animal"
    assert _drive("closed_loop", 45.0, 1.3, from_left=True) == "success"


def test_the_closed_loop_avoidance_passes_every_crossing_of_a_grid_that_the_old_one_passes_and_more() -> None:
    grid = [(x, v, left) for x in (25.0, 33.0, 41.0, 45.0) for v in (1.3, 2.5) for left in (True, False)]
    old = [_drive("offsets", *g) == "success" for g in grid]
    new = [_drive("closed_loop", *g) == "success" for g in grid]
    assert all(n for o, n in zip(old, new, strict=True) if o) and sum(new) > sum(old), (old, new)


def test_the_default_avoidance_is_unchanged_and_bad_values_are_rejected() -> None:
    assert DriverConfig().avoid_model == "offsets"  # closed_loop is opt-in: measured worse on mountain (driver2 note)
    with pytest.raises(ConfigError, match="driver.avoid_model='mpc': use 'offsets' or 'closed_loop'"):
        DriverConfig(avoid_model="mpc")
    with pytest.raises(ConfigError, match="plan_horizon_s"):
        DriverConfig(plan_horizon_s=9.0)
