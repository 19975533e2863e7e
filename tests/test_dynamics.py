"""Bicycle model, action mapping and box geometry (pure)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from iddqn_sumo import dynamics
from iddqn_sumo.config import EgoConfig
from iddqn_sumo.geometry import box_corners, boxes_overlap, local_to_world, resample_polyline, world_to_local

CFG = EgoConfig()


def test_action_mapping_spans_the_papers_range() -> None:
    assert dynamics.action_to_steer_deg(0, CFG) == -32.0
    assert dynamics.action_to_steer_deg(16, CFG) == 0.0
    assert dynamics.action_to_steer_deg(32, CFG) == 32.0
    assert dynamics.action_to_steer_deg(17, CFG) == 2.0
    assert dynamics.action_to_sim_steer(0, CFG) == pytest.approx(-0.8)
    assert dynamics.action_to_sim_steer(32, CFG) == pytest.approx(0.8)
    assert [dynamics.steer_deg_to_action(d, CFG) for d in (-40, -31, 0.9, 1.1, 50)] == [0, 0, 16, 17, 32]
    with pytest.raises(ValueError):
        dynamics.action_to_steer_deg(33, CFG)


def test_straight_line_at_constant_speed() -> None:
    s = dynamics.EgoState(x=0.0, y=0.0, yaw=math.pi / 2, speed=10.0)
    for _ in range(10):
        s = dynamics.step(s, 0.0, 0.1, CFG)
    # speed target at zero steering is the top of the band (40 km/h); it moves toward it
    assert 10.0 < s.speed <= 40 / 3.6
    assert s.x == pytest.approx(0.0, abs=1e-9) and 10.0 < s.y < 11.2


def test_speed_stays_inside_the_band_and_drops_in_curves() -> None:
    cfg = EgoConfig(steer_rate_deg_s=0.0)
    s = dynamics.EgoState(x=0, y=0, yaw=0, speed=40 / 3.6)
    for _ in range(200):
        s = dynamics.step(s, math.radians(32), 0.1, cfg)
        assert 32 / 3.6 - 1e-9 <= s.speed <= 40 / 3.6 + 1e-9
    assert s.speed == pytest.approx(32 / 3.6, rel=1e-3)


def test_turning_radius_matches_the_kinematic_bicycle() -> None:
    cfg = EgoConfig(steer_rate_deg_s=0.0)
    delta = math.radians(10)
    s = dynamics.EgoState(x=0, y=0, yaw=0, speed=10.0)
    pts = []
    for _ in range(400):
        s = dynamics.step(s, delta, 0.01, cfg)
        pts.append((s.x, s.y))
    p = np.array(pts)
    # the cg moves on a circle of radius R = l_r / sin(slip), slip = atan(l_r / L * tan(delta))
    slip = math.atan(cfg.rear_axle_to_cg_m / cfg.wheelbase_m * math.tan(delta))
    radius = cfg.rear_axle_to_cg_m / math.sin(slip)
    centre = np.array([-radius * math.sin(slip), radius * math.cos(slip)])
    assert np.hypot(*(p - centre).T) == pytest.approx(np.full(len(p), radius), rel=2e-3)


def test_steering_rate_limit() -> None:
    cfg = EgoConfig(steer_rate_deg_s=100.0)
    s = dynamics.EgoState(x=0, y=0, yaw=0, speed=10.0)
    s = dynamics.step(s, math.radians(32), 0.1, cfg)
    assert math.degrees(s.steer) == pytest.approx(10.0)


def test_box_corners_and_overlap_by_hand() -> None:
    c = box_corners(0, 0, 0, 4, 2)
    assert np.allclose(c, [[2, 1], [2, -1], [-2, -1], [-2, 1]])
    ego = np.array([0, 0, 0, 4, 2])
    others = np.array(
        [
            [3.9, 0, 0, 4, 2],  # overlaps by 0.1 m longitudinally
            [4.1, 0, 0, 4, 2],  # 0.1 m gap
            [0, 2.05, 0, 4, 2],  # 0.05 m gap sideways
            [2.8, 1.4, math.pi / 4, 2, 2],  # rotated box over ego's front-left corner (2, 1)
            [2.6, 1.6, math.pi / 4, 1, 1],  # projections overlap on ego's axes; separated on its own
        ]
    )
    assert boxes_overlap(ego, others).tolist() == [True, False, False, True, False]
    assert boxes_overlap(ego, np.zeros((0, 5))).shape == (0,)


def test_frames_and_polylines() -> None:
    loc = world_to_local(np.array([[1.0, 1.0]]), 1.0, 0.0, math.pi / 2)
    assert np.allclose(loc, [[1.0, 0.0]])  # 1 m ahead of a car heading north
    assert np.allclose(local_to_world(loc, 1.0, 0.0, math.pi / 2), [[1.0, 1.0]])
    p = resample_polyline(np.array([[0, 0], [10, 0], [10, 5]]), 0.5)
    assert len(p) == 31 and np.allclose(p[-1], [10, 5])


def test_rollout_is_step_for_many_plans_at_once() -> None:
    """The scripted driver's search predicts with exactly the env's model."""
    cfg = EgoConfig()
    start = dynamics.EgoState(3.0, -2.0, 0.4, 9.5, 0.1)
    rng = np.random.default_rng(0)
    cmds = rng.uniform(-0.7, 0.7, size=(5, 12))  # beyond the lock too: both clip the same way
    x, y, yaw = dynamics.rollout(start, cmds, 0.1, cfg)
    for n in range(len(cmds)):
        s = start
        for t in range(cmds.shape[1]):
            s = dynamics.step(s, float(cmds[n, t]), 0.1, cfg)
            assert (x[n, t], y[n, t], yaw[n, t]) == pytest.approx((s.x, s.y, s.yaw), abs=1e-12)
