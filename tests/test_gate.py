"""The risk gate (HG-DAgger's expert gate and the risk-gated takeover), on hand-made infos."""

from __future__ import annotations

import math

import numpy as np
import pytest

from human_oracle.gate import GateConfig, RiskGate, risk_reason, time_to_collision
from iddqn_sumo.errors import ConfigError


def info(lat: float = 0.0, head_deg: float = 0.0, speed_kmh: float = 36.0, obstacles=None) -> dict:
    table = np.zeros((16, 8), np.float32)
    if obstacles is not None:
        table[: len(obstacles)] = obstacles
    return {"lateral_error_m": lat, "heading_error_rad": math.radians(head_deg), "speed_kmh": speed_kmh,
            "obstacles": table}  # fmt: skip


def test_centred_state_is_safe_and_edge_state_is_not() -> None:
    cfg = GateConfig()
    assert risk_reason(info(), cfg) == ""
    assert risk_reason(info(lat=1.3), cfg) == "lateral"
    assert risk_reason(info(lat=-1.3), cfg) == "lateral"
    assert risk_reason(info(head_deg=25), cfg) == "heading"


def test_imminent_offroad() -> None:
    cfg = GateConfig()
    # 0.5 m off centre, heading 10 deg further out at 10 m/s: 0.5 + 10 * 1 * sin(10 deg) = 2.24 m > 0.8 m
    assert risk_reason(info(lat=0.5, head_deg=10, speed_kmh=36), cfg) == "offroad_ahead"
    # heading 5 deg back toward the centre: |0.5 - 10 t sin(5 deg)| <= 0.5 m over the next second
    assert risk_reason(info(lat=0.5, head_deg=-5, speed_kmh=36), cfg) == ""


def test_obstacle_time_to_collision_by_hand() -> None:
    cfg = GateConfig()
    parked = [12.25, 0.3, 0.0, 0.0, 0.0, 4.5, 1.8, 2]  # 12.25 - 2.25 - 2.25 = 7.75 m gap, closing 10 m/s
    assert time_to_collision(info(obstacles=[parked]), cfg) == pytest.approx(0.775)
    assert risk_reason(info(obstacles=[parked]), cfg) == "obstacle"
    beside = [12.25, 4.0, 0.0, 0.0, 0.0, 4.5, 1.8, 2]  # outside the corridor
    behind = [-8.0, 0.0, 0.0, 0.0, 0.0, 4.5, 1.8, 1]
    same_speed = [8.0, 0.0, 0.0, 10.0, 0.0, 4.5, 1.8, 1]  # leading car as fast as the ego
    assert time_to_collision(info(obstacles=[beside, behind, same_speed]), cfg) == math.inf


def test_hysteresis_and_budget() -> None:
    gate = RiskGate(GateConfig(min_takeover_steps=3))
    assert not gate.update(info())
    assert gate.update(info(lat=1.5)) and gate.last_reason == "lateral"
    # still in control while the minimum takeover runs, even once calm
    assert gate.update(info()) and gate.update(info())
    assert not gate.update(info())  # 3 steps in control and calm: hand back
    # not calm enough to hand back: 0.45 m is below the takeover threshold but above the hand-back one
    assert gate.update(info(lat=1.2))
    for _ in range(5):
        assert gate.update(info(lat=0.45))
    assert gate.takeovers == 2
    gate.reset()
    assert not gate.update(info(lat=1.5), allowed=False)  # a spent budget forbids a new takeover
    assert gate.takeovers == 2


def test_bad_thresholds() -> None:
    with pytest.raises(ConfigError, match="hand_back_lateral_m"):
        GateConfig(hand_back_lateral_m=2.0)


def test_offroad_prediction_follows_the_steering_arc_along_the_route_ahead() -> None:
    cfg = GateConfig()
    straight = np.stack([2.0 * np.arange(1, 21), np.zeros(20)], axis=1)
    ok = {**info(speed_kmh=36), "route_ahead": straight, "steer_deg": 0.0}
    assert risk_reason(ok, cfg) == ""
    # hard left on a straight road: after 1 s at 10 m/s the arc of curvature tan(20 deg) / 2.7 m is ~6 m off
    assert risk_reason({**ok, "steer_deg": 20.0}, cfg) == "offroad_ahead"
    # the same steering on a road that curves with that curvature is safe
    kappa = math.tan(math.radians(20.0)) / 2.7
    s = 2.0 * np.arange(1, 21)
    curve = np.stack([np.sin(kappa * s) / kappa, (1 - np.cos(kappa * s)) / kappa], axis=1)
    assert risk_reason({**ok, "steer_deg": 20.0, "route_ahead": curve}, cfg) == ""
