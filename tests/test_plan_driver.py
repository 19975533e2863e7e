"""Issue 16: the planned turns of ``driver.control = 'plan'`` on a real-style city net, in the CI tier.

The grid quarter of ``sumo_scenarios/citynets.py`` has sharp 90-degree corners between 3.2 m lanes. With traffic,
parked cars and animals switched off only the steering decides an episode: the default pure pursuit cuts the
inside of the corners and leaves the road, the planner (the route sampler's feasibility search run from the car's
state on the road map) keeps the car's body on it. The full probes with traffic are in docs/scenarios.md section 7
and tests/test_citynet_driver.py (slow)."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace
from pathlib import Path

import pytest

from tests.helpers import built_citynets

pytestmark = pytest.mark.sumo

SEEDS = range(4)


@pytest.fixture(scope="module")
def grid(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return built_citynets(tmp_path_factory)["grid_quarter"]


def _outcomes(net: Path, control: str) -> Counter[str]:
    from iddqn_sumo.config import AnimalConfig, EnvConfig, TrafficConfig
    from iddqn_sumo.env import DrivingEnv
    from sumo_scenarios.probe import Probe, run_probe

    base = EnvConfig.preset("fast")
    cfg = replace(base, traffic=replace(TrafficConfig(), n_vehicles=0, parked_cars=False),
                  animals=replace(AnimalConfig(), rate_scale=0.0))  # fmt: skip
    env = DrivingEnv(str(net), config=cfg)
    try:
        return Counter(run_probe(env, Probe("skill1", 1.0), list(SEEDS), control)["outcomes"])
    finally:
        env.close()


def test_planned_turns_keep_the_car_on_the_road_where_pursuit_leaves_it(grid: Path) -> None:
    pursuit = _outcomes(grid, "pursuit")
    plan = _outcomes(grid, "plan")
    assert pursuit["offroad"] >= len(SEEDS) // 2, f"the corners should defeat pure pursuit: {pursuit}"
    assert plan["offroad"] == 0, f"planned turns left the road: {plan}"
    assert plan["success"] == len(SEEDS), plan


def test_the_diagnosis_finds_the_way_the_pursuit_missed(grid: Path) -> None:
    """``python -m sumo_scenarios.driver_diagnosis``: on dev seed 1000 the pursuit leaves the road at a corner, and
    the feasibility search from the car's state 1 s before the crash still finds a way through."""
    from sumo_scenarios.driver_diagnosis import diagnose

    (row,) = diagnose(str(grid), "pursuit", range(1000, 1001))
    assert row["outcome"] == "offroad", row
    assert row["way_1s_before"]["within_3.5m"], row
    assert abs(row["route_turn_deg_around_crash"]) > 60, row


def test_the_diagnosis_describes_the_car_it_hit() -> None:
    """A vehicle crash's row names the other car's place, heading, speed and its turn over the last second, the
    same car matched by where it was (here one circling left at 20 deg/s, 8 m/s, 3 m ahead and 2 m to the right)."""
    import math

    import numpy as np

    from sumo_scenarios.driver_diagnosis import _other_vehicle

    def table(pose: tuple[float, float, float], heading: float, wx: float, wy: float) -> np.ndarray:
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly = (wx - x) * c + (wy - y) * s, -(wx - x) * s + (wy - y) * c
        vx, vy = 8.0 * math.cos(heading), 8.0 * math.sin(heading)
        car = [lx, ly, heading - yaw, vx * c + vy * s, -vx * s + vy * c, 4.5, 1.8, 1]
        animal = [lx - 1.0, ly, 0.0, 0.0, 0.0, 0.5, 0.5, 3]  # nearer, but not a vehicle
        return np.array([animal, car, [0.0] * 8])

    rate, r = math.radians(20.0), 8.0 / math.radians(20.0)  # the other car's yaw rate and radius
    pose_now, pose_then = (10.0, 0.0, 0.1), (0.0, 0.0, 0.1)
    h_now = 0.4
    cx, cy = 13.0 - r * math.sin(h_now), -2.0 + r * math.cos(h_now)  # its circle's centre
    h_then = h_now - rate * 1.0
    then = table(pose_then, h_then, cx + r * math.sin(h_then), cy - r * math.cos(h_then))
    now = table(pose_now, h_now, 13.0, -2.0)
    row = _other_vehicle((pose_now, now), (pose_then, then), 1.0, 38.0)
    assert row["speed_kmh"] == 29 and row["ego_speed_kmh"] == 38 and row["heading_deg"] == 17
    assert row["turned_deg_last_1s"] == 20
    assert (row["x_m"], row["y_m"]) == (round(float(now[1, 0]), 1), round(float(now[1, 1]), 1))
    lost = table(pose_then, h_then, 100.0, 100.0)  # nothing where it would have been
    assert _other_vehicle((pose_now, now), (pose_then, lost), 1.0, 38.0)["turned_deg_last_1s"] is None
    assert _other_vehicle((pose_now, now[[0, 2]]), (pose_then, then), 1.0, 38.0) == {}  # no vehicle seen
