"""The driver with foresight (``driver.foresight``, issue 16): the beam search against forecast traffic on hand-made
roads (pure), the planner's forecast-then-plan rounds with a fake forecast (pure), and the simulation's forecast
itself (libsumo): what it records is what the traffic then does, and forecasting leaves the episode unchanged."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from human_oracle import foresight as fs
from human_oracle.scripted import DriverConfig, ScriptedDriver
from iddqn_sumo import dynamics
from iddqn_sumo.config import EgoConfig, EnvConfig
from iddqn_sumo.feasibility import BodyCheck, MovingDiscs, TurnLimits, poses_clear
from iddqn_sumo.scenario import WAYPOINT_SPACING_M

EGO = EgoConfig()
DT = 0.1
LIMITS = TurnLimits.from_ego(EGO, DT)
STEPS = int(round(fs.HORIZON_S / DT))
LANE = 1.75
"""The ego's lane centre is y = -LANE, the other lane's y = +LANE, on a 7 m road |y| <= 3.5."""


def two_lane_road(p: np.ndarray) -> np.ndarray:
    return (np.abs(p[:, 1]) <= 2 * LANE) & (p[:, 0] >= -50) & (p[:, 0] <= 600)


ROUTE = np.column_stack([np.arange(-10, 200, WAYPOINT_SPACING_M), np.full(840, -LANE)])


def slow_cars(*cars: tuple[float, float, float]) -> MovingDiscs:
    """Cars (x0, y, speed along +x) as three discs each, like ``turns.obstacle_discs``, over the beam's horizon."""
    t = DT * np.arange(STEPS + 1)
    track, rad = [], []
    for x0, y, v in cars:
        for along in (-1.5, 0.0, 1.5):
            track.append(np.column_stack([x0 + along + v * t, np.full_like(t, y)]))
            rad.append(math.hypot(0.75, 0.9))
    return MovingDiscs(np.stack(track, axis=1), np.array(rad))


def drive(commands_deg: list[float]) -> np.ndarray:
    s = dynamics.EgoState(x=0.0, y=-LANE, yaw=0.0, speed=10.0)
    poses = []
    for c in commands_deg:
        s = dynamics.step(s, math.radians(c), DT, EGO)
        poses.append((s.x, s.y, s.yaw))
    return np.array(poses)


START = (0.0, -LANE, 0.0, 10.0, 0.0)


def test_the_beam_passes_a_slower_car_that_holding_the_lane_hits() -> None:
    cars = slow_cars((16.0, -LANE, 5.0))
    body = BodyCheck(two_lane_road, LIMITS, cars, horizon_s=fs.HORIZON_S + 0.01)
    assert not poses_clear(drive([0.0] * STEPS), LIMITS, two_lane_road, cars)  # straight on: into its back
    plan = fs.beam_plan(START, ROUTE, LIMITS, body, STEPS)
    assert plan is not None and len(plan) == STEPS
    poses = drive(plan)
    for t, (x, y, yaw) in enumerate(poses):  # the env's motion model follows the plan: body clear at every step
        assert body(np.array([x]), np.array([y]), np.array([yaw]), t + 1)[0], t
    assert poses[:, 1].max() > 0.0  # it went by in the other lane
    assert all(a in np.arange(-32, 33, 2 * fs.ANGLE_EVERY) for a in np.round(plan, 6))  # action angles only


def test_the_beam_gives_up_where_both_lanes_are_blocked() -> None:
    """A car that cannot go below 32 km/h closes on two cars at 18 km/h side by side: nothing survives 6 s."""
    cars = slow_cars((16.0, -LANE, 5.0), (16.0, LANE, 5.0))
    body = BodyCheck(two_lane_road, LIMITS, cars, horizon_s=fs.HORIZON_S + 0.01)
    assert fs.beam_plan(START, ROUTE, LIMITS, body, STEPS) is None


class FakeForecast:
    """A slow car ahead in the ego's lane whatever the ego does; records the ego's commands of each forecast."""

    def __init__(self) -> None:
        self.calls: list[list[int]] = []

    def vehicles(self, info: dict[str, Any], steer: Any, steps: int) -> np.ndarray:
        self.calls.append([steer(info, i) for i in range(steps)])
        t = DT * np.arange(steps + 1)
        return np.stack([np.column_stack([16.0 + 5.0 * t, np.full_like(t, -LANE), 0 * t, 0 * t + 4.5, 0 * t + 1.8])],
                        axis=1)  # fmt: skip

    def route(self, back_m: float, ahead_m: float) -> np.ndarray:
        return ROUTE


def _info(x: float = 0.0) -> dict[str, Any]:
    ahead = np.column_stack([np.arange(1, 21) * 2.0, np.zeros(20)])
    return {"route_ahead": ahead, "ego_pose": np.array([x, -LANE, 0.0]), "speed_kmh": 36.0, "steer_deg": 0.0}


def _obstacles(x: float) -> np.ndarray:
    """One vehicle row (ego frame) ``x`` m ahead in the lane, 5 m/s slower than the ego."""
    return np.array([[x, 0.0, 0.0, -5.0, 0.0, 4.5, 1.8, 1.0]])


def test_the_planner_forecasts_again_with_its_own_plan_and_holds_each_decision() -> None:
    fc = FakeForecast()
    planner = fs.ForesightPlanner(LIMITS, two_lane_road, fc, lambda deg: dynamics.steer_deg_to_action(deg, EGO))
    pursuit = lambda info: 0.0  # noqa: E731
    assert planner.steer_deg(_info(), _obstacles(40.0), pursuit) is None and not fc.calls  # nobody within 30 m
    deg = planner.steer_deg(_info(), _obstacles(16.0), pursuit)
    assert deg is not None and len(fc.calls) == fs.ITERATIONS
    assert fc.calls[0] == [16] * STEPS  # first round: the ego on pure pursuit (straight on here)
    assert fc.calls[1] != fc.calls[0] and fc.calls[1][0] == dynamics.steer_deg_to_action(deg, EGO)
    for _ in range(fs.SEG_STEPS - 1):  # the first command is held, with no new forecast
        planner.new_step()
        assert planner.steer_deg(_info(), _obstacles(16.0), pursuit) == deg
    assert len(fc.calls) == fs.ITERATIONS
    planner.new_step()
    planner.steer_deg(_info(), _obstacles(16.0), pursuit)
    assert len(fc.calls) == 2 * fs.ITERATIONS


@pytest.mark.sumo
def test_the_forecast_is_what_the_traffic_then_does_and_changes_nothing() -> None:
    """Forecast with some commands, then drive those commands: every vehicle where the forecast put it, at every
    step; and an episode whose driver forecasts is step for step the one whose driver does not."""
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.forecast import EnvForecast

    env = DrivingEnv("residential", config=EnvConfig.tiny())
    keeper = ScriptedDriver.for_env(DriverConfig(control="pursuit", avoid=False), env)

    def lane_keeper(info: dict[str, Any], i: int = 0) -> int:  # pure pursuit of the route, no state
        return dynamics.steer_deg_to_action(keeper.steer_deg({}, info), EGO)

    try:
        obs, info = env.reset(seed=5)
        for _ in range(30):
            obs, _, _, _, info = env.step(lane_keeper(info))
        ids = env.traffic()[0]
        assert len(ids) >= 3
        boxes = EnvForecast(env).vehicles(info, lane_keeper, 20)
        assert boxes.shape == (21, len(ids), 5)
        for i in range(20):
            _, _, term, trunc, info = env.step(lane_keeper(info))
            assert not (term or trunc)
            now, real, _ = env.traffic()
            for k, vid in enumerate(now):
                if vid in ids:
                    np.testing.assert_array_equal(boxes[i + 1, ids.index(vid)], real[k])
        assert np.abs(boxes[-1, :, :2] - boxes[0, :, :2]).max() > 5.0  # the traffic moved

        def episode(forecast: bool) -> list[tuple[Any, ...]]:
            obs, info = env.reset(seed=8)
            out = []
            for _ in range(120):
                a = lane_keeper(info)
                if forecast:  # a wilder ego inside the fork
                    EnvForecast(env).vehicles(info, lambda inf, i, a=a: 32 - a, 15)
                obs, r, term, trunc, info = env.step(a)
                out.append((obs["image"].tobytes(), r, term, trunc, env.traffic()[1].tobytes()))
                if term or trunc:
                    break
            return out

        plain = episode(False)
        assert len(plain) > 60
        assert episode(True) == plain
    finally:
        env.close()


@pytest.mark.sumo
def test_a_driver_with_foresight_gives_the_same_episode_for_the_same_seed() -> None:
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.forecast import EnvForecast

    class Counting(EnvForecast):
        calls = 0

        def vehicles(self, *args: Any) -> np.ndarray:
            Counting.calls += 1
            return super().vehicles(*args)

    env = DrivingEnv("residential", config=EnvConfig.tiny())
    try:
        c = env.cfg
        drv = ScriptedDriver(
            DriverConfig(foresight=True), c.ego, c.obs, c.sim.step_length_s, env.on_road, Counting(env)
        )
        assert drv.foresight_active
        runs = []
        for _ in range(2):
            obs, info = env.reset(seed=4)  # a seed with traffic near the car
            drv.reset(seed=4)
            steps = []
            for _ in range(200):
                a = drv.act(obs, info)
                obs, r, term, trunc, info = env.step(a)
                steps.append((a, r))
                if term or trunc:
                    break
            runs.append(steps)
        assert runs[0] == runs[1]
        assert Counting.calls > 0  # it really planned with foresight
        slow = ScriptedDriver.for_env(DriverConfig(foresight=True, skill=0.5), env)
        assert not slow.foresight_active  # a delayed driver plans without it
    finally:
        env.close()
