"""A driver who knows how the traffic will move: a 6 s beam search against forecast traffic (issue 16).

On the district's two-lane roundabout the scripted driver crashes into slower ring cars and into cars merging at
50 km/h (docs/scenarios.md, section 7): a car that cannot go below 32 km/h must weave to shed speed or hold the
other lane until past, and its 3 s constant-velocity view finds no such plan. With ``DriverConfig.foresight`` the
driver, where a vehicle is within :data:`TRIGGER_M`, plans like the hindsight search of that section, but online:

1. the simulation forecasts every vehicle over :data:`HORIZON_S` with the ego on its pure pursuit
   (:class:`iddqn_sumo.forecast.EnvForecast`: a fork, so the other cars react to the ego as they would);
2. a beam search (:func:`beam_plan`) over :data:`BEAM` states, every :data:`ANGLE_EVERY`-th of the 33 actions held
   :data:`SEG_STEPS` steps, on the env's motion model, keeps the sequences whose body stays on the road and clear of
   those tracks, and takes the one with the most route progress less :data:`DIST_WEIGHT` x its distance to the route;
3. the traffic is forecast again with the ego on that plan, and the beam run again (:data:`ITERATIONS` in all);
4. the plan's first command is steered for :data:`SEG_STEPS` steps, then all of it again.

Where every sequence crashes the driver steers as without foresight. It is a privileged driver (it reads the
simulation's future), as a scripted human may be; a driver with a reaction delay plans without it (what it sees is
older than the fork). Measured rows: docs/scenarios.md, section 7.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from iddqn_sumo.feasibility import BodyCheck, OnRoad, TurnLimits, step_many
from iddqn_sumo.scenario import WAYPOINT_SPACING_M

from .turns import obstacle_discs

HORIZON_S = 6.0
"""How far ahead the traffic is forecast and the beam plans (s)."""
SEG_STEPS = 5
"""Steps each command of a beam plan is held; the driver steers a plan's first command this long (steps)."""
BEAM = 24
"""States the beam keeps after each segment."""
ANGLE_EVERY = 4
"""The beam tries every this-many-th of the env's actions (9 of 33, both full locks included)."""
TRIGGER_M = 30.0
"""The driver plans with foresight while a vehicle's centre is this close to its own (m)."""
ITERATIONS = 2
"""Forecast-then-plan rounds per decision: the first forecast has the ego on pure pursuit, each later one on the
plan of the round before."""
MARGIN_SCALE = 0.5
"""Share of the turn planner's clearance to obstacles (``turns.MARGIN_M``) the beam keeps (1)."""
DIST_WEIGHT = 2.0
"""A plan's score is its route progress less this many times its distance to the route (m per m)."""
MAX_ROUTE_DIST_M = 6.0
"""Beam states farther than this from the route are dropped (m)."""
ROUTE_BACK_M, ROUTE_AHEAD_M = 10.0, 120.0
"""The stretch of route the beam measures progress on, behind and ahead of the car (m)."""
CELL_M, CELL_DEG = 0.5, 5.0
"""The beam keeps one state per cell of this size (position, heading)."""


class Forecast(Protocol):
    """What a driver with foresight may ask of the simulation (:class:`iddqn_sumo.forecast.EnvForecast`)."""

    def vehicles(self, info: dict[str, Any], steer: Callable[[dict[str, Any], int], int], steps: int) -> np.ndarray:
        """World boxes (steps + 1, N, 5) of the vehicles with the ego taking ``steer(info, i)`` at step ``i``."""
        ...

    def route(self, back_m: float, ahead_m: float) -> np.ndarray:
        """World points of the ego's route around the car."""
        ...


class ForesightPlanner:
    """The beam search against forecast traffic for one car (module doc)."""

    def __init__(self, limits: TurnLimits, road: OnRoad, forecast: Forecast, action_of: Callable[[float], int]):
        self.limits = limits
        self.road = road
        self.forecast = forecast
        self.action_of = action_of
        """The env action of a steering angle (deg)."""
        self._hold = 0
        self._deg = 0.0
        self._tracks: np.ndarray | None = None

    def reset(self) -> None:
        self._hold = 0
        self._tracks = None

    def new_step(self) -> None:
        """A new env step: forget this step's forecast."""
        self._tracks = None

    def pursuit_tracks(self, info: dict[str, Any], pursuit: Callable[[dict[str, Any]], float]) -> np.ndarray:
        """This step's forecast with the ego on ``pursuit`` (deg from an info), made once per step."""
        if self._tracks is None:
            steps = int(round(HORIZON_S / self.limits.dt_s))
            self._tracks = self.forecast.vehicles(info, lambda inf, i: self.action_of(pursuit(inf)), steps)
        return self._tracks

    def steer_deg(
        self, info: dict[str, Any], obstacles: np.ndarray, pursuit: Callable[[dict[str, Any]], float]
    ) -> float | None:
        """The command now (deg), or None where no vehicle is near or every sequence of the beam crashes."""
        if self._hold > 0:
            self._hold -= 1
            return self._deg
        veh = obstacles[obstacles[:, 7] == 1] if len(obstacles) else obstacles
        if not (len(veh) and (np.hypot(veh[:, 0], veh[:, 1]) < TRIGGER_M).any()):
            return None
        steps = int(round(HORIZON_S / self.limits.dt_s))
        tracks = self.pursuit_tracks(info, pursuit)
        plan: list[float] | None = None
        for it in range(ITERATIONS):
            if it > 0:
                assert plan is not None
                tracks = self.forecast.vehicles(info, self._follow(plan, pursuit), steps)
            got = self._beam(info, obstacles, tracks, steps)
            if got is None:
                break
            plan = got
        if plan is None:
            return None
        self._hold, self._deg = SEG_STEPS - 1, plan[0]
        return plan[0]

    def _follow(
        self, plan: list[float], pursuit: Callable[[dict[str, Any]], float]
    ) -> Callable[[dict[str, Any], int], int]:
        """The forecast's ego on ``plan`` (deg per step), then on ``pursuit``."""
        return lambda inf, i: self.action_of(plan[i] if i < len(plan) else pursuit(inf))

    def _beam(self, info: dict[str, Any], obstacles: np.ndarray, tracks: np.ndarray, steps: int) -> list[float] | None:
        lim = self.limits
        route_ahead = np.asarray(info["route_ahead"], dtype=np.float64)
        pose = tuple(float(v) for v in info["ego_pose"])
        discs = obstacle_discs(obstacles, route_ahead, pose, steps, lim.dt_s, MARGIN_SCALE, lambda: tracks)  # type: ignore[arg-type]
        body = BodyCheck(self.road, lim, discs, horizon_s=HORIZON_S + 0.01)
        start = (*pose, float(info["speed_kmh"]) / 3.6, math.radians(float(info["steer_deg"])))
        return beam_plan(start, self.forecast.route(ROUTE_BACK_M, ROUTE_AHEAD_M), lim, body, steps)


def beam_plan(
    start: tuple[float, ...], route: np.ndarray, lim: TurnLimits, body: BodyCheck, steps: int
) -> list[float] | None:
    """Commands (deg, one per env step) of the best surviving beam sequence from ``start`` = (x, y, yaw, speed,
    wheel angle), or None where every sequence leaves the road, touches an obstacle or the route's corridor;
    ``route``: world points every ``WAYPOINT_SPACING_M`` (progress is counted along them)."""
    step_deg = 2 * lim.max_steer_deg / (lim.n_actions - 1)
    angles = np.radians(-lim.max_steer_deg + step_deg * np.arange(0, lim.n_actions, ANGLE_EVERY))
    x, y, yaw, v, st = (np.array([float(a)]) for a in start)
    seqs = np.zeros((1, 0), dtype=np.int64)
    for seg in range(steps // SEG_STEPS):
        rep = np.repeat(np.arange(len(x)), len(angles))
        cmd = np.tile(angles, len(x))
        seq = np.column_stack([seqs[rep], np.tile(np.arange(len(angles)), len(x))])
        xs, ys, yws, vs, sts = x[rep], y[rep], yaw[rep], v[rep], st[rep]
        alive = np.ones(len(rep), bool)
        for k in range(SEG_STEPS):
            xs, ys, yws, vs, sts = step_many(xs, ys, yws, vs, sts, cmd, lim)
            alive &= body(xs, ys, yws, seg * SEG_STEPS + k + 1)
        d = np.hypot(xs[:, None] - route[None, :, 0], ys[:, None] - route[None, :, 1])
        j = d.argmin(axis=1)
        dist = d[np.arange(len(j)), j]
        ok = alive & (dist < MAX_ROUTE_DIST_M)
        if not ok.any():
            return None
        score = j * WAYPOINT_SPACING_M - DIST_WEIGHT * dist
        xs, ys, yws, vs, sts, seq, score = (a[ok] for a in (xs, ys, yws, vs, sts, seq, score))
        key = np.round(xs / CELL_M) * 1e6 + np.round(ys / CELL_M) * 1e2 + np.round(np.degrees(yws) / CELL_DEG) % 72
        order = np.argsort(-score, kind="stable")
        _, firsts = np.unique(key[order], return_index=True)
        keep = order[np.sort(firsts)][:BEAM]
        x, y, yaw, v, st, seqs = xs[keep], ys[keep], yws[keep], vs[keep], sts[keep], seq[keep]
    return [math.degrees(float(angles[a])) for a in seqs[0] for _ in range(SEG_STEPS)]
