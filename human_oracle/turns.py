"""Tight turns and obstacles planned on the road map (``DriverConfig.control = 'plan'``; issue 16).

A car that cannot go below 32 km/h takes a 90-degree city corner only on a line a human finds by looking at the
kerbs: wide before the turn, full lock at the right moment, wide after it. Pure pursuit on the lane centre cuts the
inside. So when the route ahead has a bend tighter than :data:`TRIGGER_SHARE` of the car's turning circle, or an
obstacle comes near the route, this planner runs *the search the route sampler uses to decide that the car can take
a turn* (:func:`iddqn_sumo.feasibility.plan_path`: breadth-first over the env's actions with the env's motion
model) from the car's real state, with the car's body checked against the road map and against the obstacles on
their predicted tracks (:func:`obstacle_discs`), and the driver steers the plan's commands for :data:`EXECUTE_S`,
then looks again (and keeps planning until the car is lined up with the route). The motion model is the env's, so
the car follows a plan exactly unless something disturbs it. An imperfect driver disturbs it, and a plan through a tight
corner leaves no room for that, so the planner closes the loop like a driver who knows what it did:

* **reaction delay**: what the driver sees is ``lag`` steps old; it plans from that state carried forward with the
  steering it has commanded since (:meth:`TurnPlanner.issued`), not from the stale state itself;
* **obstacles that do not move as predicted** (a ring car that slows or drifts): every step of a running plan it
  checks the rest of the plan against the obstacles it sees now, predicted afresh, and plans again when the body
  would touch one (with no margin: only a predicted touch, not a smaller clearance, drops a plan);
* **noise, wrong actions**: every step it compares the pose it sees with the pose the plan predicted for that
  moment, and plans again when they differ by more than :data:`REPLAN_M` or :data:`REPLAN_RAD`; and a noisy driver
  plans with its body grown by ``body_margin_m`` on every side where such a plan exists (a plan that uses the
  whole road leaves no room for a wobble), else with its true body.

A driver without delay and noise follows its plans exactly, so neither ever acts for it. Where no plan reaches the
end of the route ahead, and everywhere else, the driver steers by pure pursuit with its usual avoidance.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from dataclasses import replace
from itertools import product
from typing import Any

import numpy as np

from iddqn_sumo.config import EgoConfig
from iddqn_sumo.feasibility import (
    OBSTACLE_HORIZON_S,
    MovingDiscs,
    OnRoad,
    TurnLimits,
    plan_path,
    poses_clear,
    smoothed_curvature,
    step_many,
)
from iddqn_sumo.geometry import local_to_world

TRIGGER_M = 25.0
"""A bend within this much route ahead triggers a plan (m)."""
TRIGGER_SHARE = 0.3
"""A bend triggers a plan when its curvature (smoothed as the feasibility check smooths it) exceeds this share of
the car's largest (R < 15 m at the default car): pure pursuit's 0.7 s look-ahead leaves a 3.2 m lane already in
R 10 m bends."""
ALIGNED_RAD = math.radians(8.0)
ALIGNED_M = 0.5
"""After a plan the driver plans again until the car is lined up with the route again: heading error below
ALIGNED_RAD (rad) and lateral error below ALIGNED_M (m); pursuit from a skewed exit leaves a 3.2 m lane."""
EXECUTE_S = 1.5
"""How long the driver follows a plan before it plans again (s)."""
REPLAN_M = 0.08
REPLAN_RAD = math.radians(2.0)
"""A plan is dropped, and the driver plans again, when the pose it sees is this far (m) or this much turned (rad)
from the pose the plan predicted for that moment (noise or a wrong action pushed the car off it)."""


class TurnPlanner:
    """Plans and replays the steering through tight turns and round obstacles for one car."""

    def __init__(
        self, ego: EgoConfig, dt: float, road: OnRoad, delay_steps: int = 0, body_margin_m: float = 0.0
    ) -> None:
        self.limits = TurnLimits.from_ego(ego, dt)
        grown = replace(self.limits, car_width_m=ego.width_m + 2 * body_margin_m,
                        car_length_m=ego.length_m + 2 * body_margin_m)  # fmt: skip
        self._bodies = (grown, self.limits) if body_margin_m > 0 else (self.limits,)
        self.road = road
        self.dt = dt
        self._plan: deque[float] = deque()
        self._after_plan = False
        self._horizon = int(round(OBSTACLE_HORIZON_S / dt))
        self._issued: deque[float] = deque(maxlen=max(1, delay_steps))
        self._expected: deque[tuple[float, float, float]] = deque()
        """Poses (x, y, yaw) the plan predicts for the next states the driver will see, oldest first."""
        self._to_skip = 0
        """States still to be seen that predate the plan (the reaction delay's, at its start)."""

    def reset(self) -> None:
        self._plan.clear()
        self._expected.clear()
        self._issued.clear()
        self._after_plan = False
        self._to_skip = 0

    def issued(self, steer_deg: float) -> None:
        """The driver commanded ``steer_deg`` this step (what the env executes: noise and wrong actions included)."""
        self._issued.append(steer_deg)

    def _on_plan(self, info: dict[str, Any]) -> bool:
        """Whether the pose now seen is where the plan said it would be (always, with no plan running)."""
        if self._to_skip > 0:
            self._to_skip -= 1
            return True
        if not self._expected:
            return True
        ex, ey, eyaw = self._expected.popleft()
        x, y, yaw = (float(v) for v in info["ego_pose"])
        turned = abs(math.remainder(yaw - eyaw, math.tau))
        return math.hypot(x - ex, y - ey) <= REPLAN_M and turned <= REPLAN_RAD

    def steer_deg(
        self,
        route_ahead: np.ndarray,
        info: dict[str, Any],
        obstacles: np.ndarray,
        threat: bool,
        lag: int = 0,
        tracks: Callable[[], np.ndarray] | None = None,
    ) -> float | None:
        """The planned command now (deg), or None where neither a tight turn nor a ``threat`` (an obstacle the
        route does not clear) is ahead, or no plan reaches the end of the route ahead. ``info`` is what the driver
        sees, ``lag`` steps old (its reaction delay); the commands it issued since come from :meth:`issued`.
        ``tracks``: the simulation's forecast of the vehicles, if the driver has foresight (:func:`obstacle_discs`)."""
        if not self._on_plan(info) or (self._plan and not self._still_clear(route_ahead, info, obstacles, lag, tracks)):
            self._plan.clear()
            self._expected.clear()
            self._to_skip = 0
        if self._plan:
            return self._plan.popleft()
        near = route_ahead[route_ahead[:, 0] < TRIGGER_M]
        tight = len(near) >= 2 and float(smoothed_curvature(near).max(initial=0.0)) > (
            TRIGGER_SHARE * self.limits.max_curvature
        )
        lined_up = abs(float(info.get("heading_error_rad", 0.0))) < ALIGNED_RAD and (
            abs(float(info.get("lateral_error_m", 0.0))) < ALIGNED_M
        )
        if not (tight or threat or (self._after_plan and not lined_up)):
            self._after_plan = False
            return None
        x, y, yaw = (float(v) for v in info["ego_pose"])
        world = local_to_world(np.vstack([[0.0, 0.0], route_ahead]), x, y, yaw)
        start = self._state_now(info, lag)
        self._after_plan = True
        plan = None
        for scale, body in product(MARGIN_SCALES if len(obstacles) else (0.0,), self._bodies):
            discs = obstacle_discs(obstacles, route_ahead, (x, y, yaw), self._horizon + lag, self.dt, scale, tracks)
            if discs is not None and lag > 0:  # the tracks start when the driver saw them; the plan starts now
                discs = MovingDiscs(discs.track[lag:], discs.radius)
            plan = plan_path(world, start, body, self.road, obstacles=discs)
            if plan is not None:
                break
        if plan is None:
            return None
        steps = max(1, int(round(EXECUTE_S / self.dt)))
        self._plan.extend(math.degrees(float(a)) for a in plan[:steps])
        # the poses it will see from now on: lag more of the past, then those the plan predicts
        self._expected = deque((s[0], s[1], s[2]) for s in self._roll(start, list(plan[:steps]))[1:])
        self._to_skip = lag
        return self._plan.popleft()

    def _state_now(self, info: dict[str, Any], lag: int) -> tuple[float, float, float, float, float]:
        """The car's state now: the one seen (``lag`` steps old) carried forward with the commands issued since."""
        x, y, yaw = (float(v) for v in info["ego_pose"])
        seen = (x, y, yaw, float(info["speed_kmh"]) / 3.6, math.radians(float(info["steer_deg"])))
        since = list(self._issued)[len(self._issued) - lag :] if lag > 0 else []
        return self._roll(seen, [math.radians(a) for a in since])[-1]

    def _still_clear(
        self,
        route_ahead: np.ndarray,
        info: dict[str, Any],
        obstacles: np.ndarray,
        lag: int,
        tracks: Callable[[], np.ndarray] | None = None,
    ) -> bool:
        """Whether the rest of the running plan keeps the car's body clear of the obstacles seen now (predicted
        afresh, no margin) over the obstacle horizon."""
        rest = [math.radians(a) for a in self._plan]
        pose = tuple(float(v) for v in info["ego_pose"])
        discs = obstacle_discs(obstacles, route_ahead, pose, len(rest) + lag, self.dt, 0.0, tracks)  # type: ignore[arg-type]
        if discs is None:
            return True
        if lag > 0:
            discs = MovingDiscs(discs.track[lag:], discs.radius)
        states = self._roll(self._state_now(info, lag), rest)[1:]
        return poses_clear(np.array([s[:3] for s in states]), self.limits, self.road, discs)

    def _roll(
        self, state: tuple[float, float, float, float, float], commands: list[float]
    ) -> list[tuple[float, float, float, float, float]]:
        """``state`` and the states after each of ``commands`` (rad), by the env's motion model."""
        out = [state]
        for c in commands:
            out.append(tuple(float(v) for v in step_many(*out[-1], c, self.limits)))  # type: ignore[arg-type]
        return out


MARGIN_M = {1: 0.3, 2: 0.2, 3: 0.3}
"""Clearance kept to vehicles, parked cars and animals by kind, on top of the discs (m)."""


MARGIN_SCALES = (1.0, 0.0)
"""Where no plan keeps the full :data:`MARGIN_M`, the driver tries these fractions of it, in order."""


TRACK_MATCH_M = 1.0
"""A vehicle of ``info['obstacles']`` follows the forecast track that starts this close to its centre (m)."""


def obstacle_discs(
    obstacles: np.ndarray,
    route: np.ndarray,
    pose: tuple[float, float, float],
    steps: int,
    dt: float,
    scale: float = 1.0,
    tracks: Callable[[], np.ndarray] | None = None,
) -> MovingDiscs | None:
    """The obstacles of ``info['obstacles']`` (ego frame) as world-frame discs on predicted tracks over ``steps``:
    three along a vehicle or parked car, one for an animal. Animals walk straight at constant velocity (as they do),
    parked cars stand; a vehicle moving along the route (its heading within 45 degrees of the route's, either way)
    keeps its distance beside it and its speed along it, so it follows the road's bends; other vehicles go
    straight. Vehicles right behind the car in its lane are left out (they follow it). ``route``: the route
    ahead in the ego frame, from the car; ``pose``: the car's world pose (x, y, yaw). ``tracks``: where given, the
    simulation's forecast (world boxes (T + 1, N, 5), :meth:`iddqn_sumo.forecast.EnvForecast.vehicles`, asked for
    only if a vehicle is seen): a vehicle whose centre is within :data:`TRACK_MATCH_M` of a track's start follows
    that track (held at its end) instead of the prediction."""
    rows = [o for o in obstacles if o[7] > 0 and not (o[7] == 1 and o[0] < -2.0 and abs(o[1]) < 2.0)]
    if not rows:
        return None
    times = dt * np.arange(steps + 1)
    track, rad = [], []
    guide = _extend(route)
    seg = np.diff(guide, axis=0)
    s_nodes = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
    forecast: np.ndarray | None = None
    for o in rows:
        ox, oy, oyaw, vx, vy, length, width, kind = (float(v) for v in o)
        n = 1 if kind == 3 else 3
        part = length / n
        r = math.hypot(part / 2, width / 2) + scale * MARGIN_M[int(kind)]
        future = None
        if kind == 1 and tracks is not None:
            forecast = tracks() if forecast is None else forecast
            future = _forecast_track(forecast, local_to_world(np.array([[ox, oy]]), *pose)[0], steps)
        for k in range(n):
            along = -length / 2 + part * (k + 0.5)
            if future is not None:
                x, y, yaw = future[:, 0], future[:, 1], future[:, 2]
                track.append(np.stack([x + along * np.cos(yaw), y + along * np.sin(yaw)], axis=1))
            else:
                px, py = ox + along * math.cos(oyaw), oy + along * math.sin(oyaw)
                local = _predict(px, py, oyaw, vx, vy, int(kind), times, guide, seg, s_nodes)
                track.append(local_to_world(local, *pose))
            rad.append(r)
    return MovingDiscs(np.stack(track, axis=1), np.array(rad))


def _forecast_track(forecast: np.ndarray, centre: np.ndarray, steps: int) -> np.ndarray | None:
    """The (steps + 1, 3) x, y, yaw of the forecast vehicle that starts at ``centre``, or None if none does."""
    if not forecast.shape[1]:
        return None
    d = np.hypot(forecast[0, :, 0] - centre[0], forecast[0, :, 1] - centre[1])
    k = int(d.argmin())
    if d[k] > TRACK_MATCH_M:
        return None
    t = forecast[: steps + 1, k, :3]
    return np.vstack([t, np.repeat(t[-1:], steps + 1 - len(t), axis=0)]) if len(t) < steps + 1 else t


def _extend(route: np.ndarray) -> np.ndarray:
    """The route ahead with 40 m more behind the car and ahead of its end, straight on (ego frame)."""
    pts = np.vstack([[0.0, 0.0], route])
    back = pts[0] - (pts[1] - pts[0]) / max(float(np.hypot(*(pts[1] - pts[0]))), 1e-9) * 40.0
    d = pts[-1] - pts[-2]
    front = pts[-1] + d / max(float(np.hypot(*d)), 1e-9) * 40.0
    return np.vstack([back, pts, front])


def _predict(px, py, oyaw, vx, vy, kind, times, guide, seg, s_nodes):  # noqa: ANN001, ANN202
    """Ego-frame track (T + 1, 2) of one obstacle point (see :func:`obstacle_discs`)."""
    if kind == 2:
        return np.tile([px, py], (len(times), 1))
    if kind == 1:
        a, ab = guide[:-1], seg
        l2 = np.maximum((ab**2).sum(1), 1e-12)
        u = np.clip(((px - a[:, 0]) * ab[:, 0] + (py - a[:, 1]) * ab[:, 1]) / l2, 0, 1)
        d2 = (px - a[:, 0] - u * ab[:, 0]) ** 2 + (py - a[:, 1] - u * ab[:, 1]) ** 2
        k = int(np.argmin(d2))
        t = ab[k] / math.sqrt(l2[k])
        heading = math.cos(oyaw - math.atan2(t[1], t[0]))
        if abs(heading) > math.cos(math.radians(45)) and d2[k] < 6.0**2:
            s0 = s_nodes[k] + u[k] * math.sqrt(l2[k])
            lat = (px - a[k, 0] - u[k] * ab[k, 0]) * -t[1] + (py - a[k, 1] - u[k] * ab[k, 1]) * t[0]
            sq = np.clip(s0 + (vx * t[0] + vy * t[1]) * times, 0.0, s_nodes[-1])
            gx, gy = np.interp(sq, s_nodes, guide[:, 0]), np.interp(sq, s_nodes, guide[:, 1])
            j = np.clip(np.searchsorted(s_nodes, sq) - 1, 0, len(seg) - 1)
            tn = seg[j] / np.maximum(np.hypot(seg[j, 0], seg[j, 1]), 1e-9)[:, None]
            return np.stack([gx - lat * tn[:, 1], gy + lat * tn[:, 0]], axis=1)
    return np.stack([px + vx * times, py + vy * times], axis=1)
