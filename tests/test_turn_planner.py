"""The planned turns of the scripted driver (``driver.control = 'plan'``, issue 16): pure unit tests on hand-made
maps, no SUMO. The planner is the route sampler's own feasibility search, run from the car's real state with its
body (and the obstacles) checked, so a plan driven through the env's motion model must keep the body on the road."""

from __future__ import annotations

import math

import numpy as np
import pytest

from human_oracle.scripted import DriverConfig, ScriptedDriver
from human_oracle.turns import TurnPlanner
from iddqn_sumo import dynamics
from iddqn_sumo.config import EgoConfig
from iddqn_sumo.feasibility import MovingDiscs, TurnLimits, path_feasible, plan_path

EGO = EgoConfig()
DT = 0.1
LIMITS = TurnLimits.from_ego(EGO, DT)
ANGLES = np.radians(-EGO.max_steer_deg + EGO.steer_step_deg * np.arange(EGO.n_actions))


def corner_road(width: float) -> tuple[np.ndarray, callable]:
    """A road heading east along y = 0 that turns left at x = 60 into a road heading north, both ``width`` wide
    with a sharp (square) inside kerb; the route keeps to the right lane (a quarter of the width from the
    right kerb... here: the centre of the right half). Returns (route polyline, on_road)."""
    half = width / 2
    lane = width / 4  # centre of the right-hand lane

    def on_road(p: np.ndarray) -> np.ndarray:
        x, y = p[:, 0], p[:, 1]
        east = (x <= 60 + half) & (np.abs(y) <= half) & (x >= -100)
        north = (np.abs(x - 60) <= half) & (y >= -half) & (y <= 200)
        return east | north

    a = np.linspace(-math.pi / 2, 0, 30)
    r = 4.0  # the lane's own corner: tighter than the car's turning circle (R 4.5 m)
    cx, cy = 60 + lane - r, -lane + r
    arc = np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])
    route = np.vstack([np.column_stack([np.arange(-40, cx, 1.0), np.full(len(np.arange(-40, cx, 1.0)), -lane)]),
                       arc, np.column_stack([np.full(40, 60 + lane), cy + np.arange(1, 41)])])  # fmt: skip
    return route, on_road


def drive(start: dynamics.EgoState, commands: np.ndarray) -> list[dynamics.EgoState]:
    states, s = [], start
    for cmd in commands:
        s = dynamics.step(s, float(cmd), DT, EGO)
        states.append(s)
    return states


def body_on_road(states: list[dynamics.EgoState], on_road) -> bool:  # noqa: ANN001
    from iddqn_sumo.geometry import box_corners

    return all(on_road(box_corners(s.x, s.y, s.yaw, EGO.length_m, EGO.width_m)).all() for s in states)


def test_a_plan_takes_a_corner_that_the_lane_centre_cannot() -> None:
    route, on_road = corner_road(width=8.0)
    start = dynamics.EgoState(-20.0, -2.0, 0.0, 38 / 3.6, 0.0)
    plan = plan_path(route[route[:, 0] > -21], (start.x, start.y, start.yaw, start.speed, start.steer), LIMITS, on_road)
    assert plan is not None
    # every command is one of the env's actions, and the env's own motion model keeps the body on the road
    assert np.abs(plan[:, None] - ANGLES[None, :]).min(axis=1).max() < 1e-9
    states = drive(start, plan)
    assert body_on_road(states, on_road)
    assert states[-1].y > 20 and abs(states[-1].x - 60) < 3, "the plan ends on the north road"
    # the lane centre itself is tighter than the car can turn: following it exactly is impossible
    assert not path_feasible(route, 0.05, LIMITS)


def test_no_plan_where_the_roads_are_too_narrow_for_the_body() -> None:
    route, on_road = corner_road(width=3.4)
    start = (-20.0, -0.85, 0.0, 38 / 3.6, 0.0)
    assert plan_path(route[route[:, 0] > -21], start, LIMITS, on_road) is None


def test_a_plan_keeps_clear_of_an_obstacle_on_its_track() -> None:
    straight = np.column_stack([np.arange(0, 60, 1.0), np.full(60, -1.75)])

    def on_road(p: np.ndarray) -> np.ndarray:
        return np.abs(p[:, 1]) <= 3.5

    start = (0.0, -1.75, 0.0, 38 / 3.6, 0.0)
    free = plan_path(straight, start, LIMITS, on_road)
    assert free is not None
    # an animal walking across the lane, timed to meet the car at x ~ 30 m
    t = np.arange(31)[:, None] * DT
    animal = np.stack([np.full((31, 1), 30.0), -6.0 + 1.5 * t], axis=-1)
    discs = MovingDiscs(animal, np.array([0.9]))
    plan = plan_path(straight, start, LIMITS, on_road, obstacles=discs)
    assert plan is not None
    states = drive(dynamics.EgoState(*start), plan)
    for k, s in enumerate(states[:30]):
        gap = math.hypot(s.x - animal[k + 1, 0, 0], s.y - animal[k + 1, 0, 1])
        assert gap > 0.9 + EGO.width_m / 2, f"step {k}: {gap:.2f} m from the animal"
    assert body_on_road(states, on_road)
    assert len(plan) != len(free) or not np.allclose(plan, free), "the obstacle changed the plan"


def test_the_planner_only_plans_for_tight_bends_or_threats() -> None:
    _, on_road = corner_road(width=8.0)
    planner = TurnPlanner(EGO, DT, on_road)
    straight = np.column_stack([np.arange(2.0, 42.0, 2.0), np.zeros(20)])
    info = {"ego_pose": np.array([-20.0, -2.0, 0.0]), "speed_kmh": 38.0, "steer_deg": 0.0}
    assert planner.steer_deg(straight, info, np.zeros((0, 8)), threat=False) is None


@pytest.mark.parametrize("control", ["plan", "pursuit"])
def test_plan_without_a_road_map_steers_as_pursuit(control: str) -> None:
    path = np.column_stack([np.arange(2.0, 42.0, 2.0), 0.02 * np.arange(2.0, 42.0, 2.0) ** 1.5])
    obs = {"image": np.zeros((12, 64, 128), np.uint8)}
    info = {"route_ahead": path, "speed_kmh": 36.0, "steer_deg": 0.0, "obstacles": np.zeros((0, 8))}
    plain = ScriptedDriver(DriverConfig(avoid=False), ego=EGO)
    other = ScriptedDriver(DriverConfig(avoid=False, control=control), ego=EGO)
    assert other.act(obs, info) == plain.act(obs, info)


def _seen(s: dynamics.EgoState, route: np.ndarray) -> dict:
    """What the env would report of state ``s`` on ``route``: the route ahead (ego frame, 40 m), pose, speed,
    wheel angle and the route-relative errors."""
    from iddqn_sumo.geometry import world_to_local

    i = int(np.argmin(np.hypot(route[:, 0] - s.x, route[:, 1] - s.y)))
    j = min(i + 1, len(route) - 1)
    seg = route[j] - route[max(j - 1, 0)]
    route_yaw = math.atan2(seg[1], seg[0])
    local = world_to_local(route[i + 1 : i + 41], s.x, s.y, s.yaw)
    lat = world_to_local(route[i : i + 1], s.x, s.y, route_yaw)[0, 1]
    return {"route_ahead": local, "ego_pose": np.array([s.x, s.y, s.yaw]), "speed_kmh": s.speed * 3.6,
            "steer_deg": math.degrees(s.steer), "heading_error_rad": math.remainder(s.yaw - route_yaw, math.tau),
            "lateral_error_m": float(lat), "obstacles": np.zeros((0, 8))}  # fmt: skip


@pytest.mark.parametrize("skill", [1.0, 0.75, 0.5])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_an_imperfect_driver_still_takes_the_planned_corner(skill: float, seed: int) -> None:
    """Reaction delay (1-2 steps) and steering noise (1.5-3 deg) push the car off an open-loop plan, and a plan
    through a corner leaves no room for that: the planner carries its stale view forward with the commands it gave
    and plans again when the car leaves the plan, so the body stays on the road and the car ends on the north road."""
    route, on_road = corner_road(width=6.0)
    drv = ScriptedDriver(DriverConfig(skill=skill, seed=seed, avoid=False), ego=EGO, step_length_s=DT, road=on_road)
    s = dynamics.EgoState(-20.0, -1.5, 0.0, 38 / 3.6, 0.0)
    states = []
    for _ in range(110):
        a = drv.act({}, _seen(s, route))
        s = dynamics.step(s, math.radians(dynamics.action_to_steer_deg(a, EGO)), DT, EGO)
        states.append(s)
    assert body_on_road(states, on_road)
    assert states[-1].y > 20 and abs(states[-1].x - 61.5) < 1.5, (states[-1].x, states[-1].y)


@pytest.mark.parametrize(("where", "replans"), [((8.0, 0.0), 2), ((8.0, 30.0), 1)])
def test_a_running_plan_is_dropped_when_an_obstacle_would_touch_it(
    monkeypatch: pytest.MonkeyPatch, where: tuple[float, float], replans: int
) -> None:
    """A plan made on a clear road is replayed while it stays clear; a car that appears on its track (here one
    standing in the lane 8 m ahead) makes the planner plan again at once, one off to the side does not."""
    import human_oracle.turns as turns

    calls = []

    def counting(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
        calls.append(kwargs.get("obstacles"))
        return plan_path(*args, **kwargs)

    monkeypatch.setattr(turns, "plan_path", counting)
    route, on_road = corner_road(width=8.0)
    planner = TurnPlanner(EGO, DT, on_road)
    start = dynamics.EgoState(40.0, -2.0, 0.0, 38 / 3.6, 0.0)
    ahead = route[route[:, 0] > start.x] - [start.x, start.y]  # ego frame (the car heads east)
    info = {"ego_pose": np.array([start.x, start.y, 0.0]), "speed_kmh": 38.0, "steer_deg": 0.0}
    first = planner.steer_deg(ahead, info, np.zeros((0, 8)), threat=False)
    assert first is not None and len(calls) == 1 and calls[0] is None  # the bend ahead: a plan, no obstacles
    (s1,) = drive(start, np.radians([first]))
    rot = np.array([[math.cos(s1.yaw), math.sin(s1.yaw)], [-math.sin(s1.yaw), math.cos(s1.yaw)]])
    ahead1 = (route[route[:, 0] > s1.x] - [s1.x, s1.y]) @ rot.T
    parked = np.array([[*where, 0.0, 0.0, 0.0, 4.5, 1.8, 2.0]])  # ego frame: x ahead, y left; kind 2 = parked
    info1 = {
        "ego_pose": np.array([s1.x, s1.y, s1.yaw]),
        "speed_kmh": s1.speed * 3.6,
        "steer_deg": math.degrees(s1.steer),
    }
    planner.steer_deg(ahead1, info1, parked, threat=False)
    assert len(calls) == replans
    if replans == 2:
        assert calls[1] is not None  # planned again with the car it now sees
