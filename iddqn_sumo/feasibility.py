"""Which turns a car without brakes can take: the ego's own bicycle model searched along a path (issue 16).

The ego never drives slower than ``ego.speed_min_kmh`` and steers with at most ``ego.max_steer_deg`` of road-wheel
angle, changed at most ``ego.steer_rate_deg_s``; a junction turn or a bend tighter than that is a route the car
cannot take whatever the driver does. :func:`path_feasible` decides it for one path (a centreline polyline) and a
corridor of half-width ``lateral_m`` around it:

1. *Quick accept*: where the path's curvature, smoothed over :data:`SMOOTH_M`, stays below
   :data:`QUICK_ACCEPT_SHARE` of the car's largest curvature everywhere, the car can follow it (the steering-rate
   limit ramps full lock in under 2 m at 32 km/h), and nothing is searched. Every turn of the built-in networks
   is accepted here (their tightest junction turns have R >= 8 m; the car turns on R 4.5 m at full lock).
2. *Search* otherwise: a breadth-first search over the env's steering actions with the env's own motion model
   (:func:`.dynamics.step`, vectorised here and tested equal to it), started on the path's first point along its
   heading with the wheel straight and at the minimum speed, one env step at a time. A state survives while its
   centre of gravity stays within ``lateral_m`` of the path and its heading within 80 degrees of the path's;
   states are merged on a grid of lateral offset (:data:`GRID_LATERAL_M`), heading error (:data:`GRID_HEADING_DEG`)
   and wheel angle. The path is feasible when a state reaches its end.

The test is lenient on purpose, so that a tight but drivable turn is never removed: only the centre of gravity
has to stay in the corridor (the body may sweep beyond it), and the corridor is the lane's free width plus the
crash test's tolerance, while a junction's paved area is often wider.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .config import EgoConfig, EnvConfig
from .geometry import FloatArray, resample_polyline

SMOOTH_M = 3.0
"""Arc length over which the quick check measures the path's curvature (m)."""
QUICK_ACCEPT_SHARE = 0.8
"""A path whose smoothed curvature stays below this share of the car's largest curvature is accepted unsearched."""
STEP_M = 0.25
"""Resampling step of the searched path (m)."""
GRID_LATERAL_M = 0.2
"""Lateral-offset cell of the search's state merging (m)."""
GRID_HEADING_DEG = 2.0
"""Heading-error cell of the search's state merging (deg)."""
MAX_STATES = 600
"""States kept per search step (the ones furthest along the path, then nearest its centre)."""
MAX_HEADING_ERROR_DEG = 80.0
"""A state whose heading is further than this from the path's has left it."""
TRACK_LOOKAHEAD_M = (1.5, 2.5, 3.5, 5.0, 7.0)
"""Look-ahead distances of the quick pure-pursuit check (m)."""

OnRoad = Callable[[np.ndarray], np.ndarray]
"""World points (N, 2) -> bool (N,): does each lie on the drivable area?"""


@dataclass(frozen=True)
class TurnLimits:
    """What the ego can steer, from its config: the inputs of :func:`path_feasible`."""

    wheelbase_m: float
    """Front to rear axle (m)."""
    rear_axle_to_cg_m: float
    """l_r of the bicycle model (m)."""
    max_steer_deg: float
    """Largest road-wheel angle (deg)."""
    n_actions: int
    """Discrete steering actions over [-max, +max] (1)."""
    steer_rate_deg_s: float
    """Largest rate of the road-wheel angle; 0 = instantaneous (deg/s)."""
    speed_min_kmh: float
    """Lowest speed: the car has no brake (km/h)."""
    speed_max_kmh: float
    """Highest speed (km/h)."""
    speed_time_constant_s: float
    """Cruise controller time constant (s)."""
    dt_s: float
    """Env step (s)."""
    car_width_m: float
    """Body width (m)."""
    slack_m: float
    """How far beyond the lane the car's centre of gravity may go besides the lane's free width (m): the crash
    test's off-road tolerance."""
    car_length_m: float = 4.5
    """Body length (m); the planner of :func:`plan_path` checks the body's outline."""

    @classmethod
    def from_config(cls, cfg: EnvConfig | None = None) -> TurnLimits:
        """The limits of an env config (the default config where None)."""
        cfg = cfg if cfg is not None else EnvConfig()
        return cls.from_ego(cfg.ego, cfg.sim.step_length_s, cfg.crash.offroad_tolerance_m)

    @classmethod
    def from_ego(cls, ego: EgoConfig, dt_s: float, slack_m: float = 0.0) -> TurnLimits:
        """The limits of a car config and env step (what a driver knows of its car)."""
        return cls(
            wheelbase_m=ego.wheelbase_m, rear_axle_to_cg_m=ego.rear_axle_to_cg_m, max_steer_deg=ego.max_steer_deg,
            n_actions=ego.n_actions, steer_rate_deg_s=ego.steer_rate_deg_s, speed_min_kmh=ego.speed_min_kmh,
            speed_max_kmh=ego.speed_max_kmh, speed_time_constant_s=ego.speed_time_constant_s, dt_s=dt_s,
            car_width_m=ego.width_m, slack_m=slack_m, car_length_m=ego.length_m,
        )  # fmt: skip

    @property
    def max_curvature(self) -> float:
        """Curvature of the centre of gravity's path at full lock (1/m)."""
        slip = math.atan(self.rear_axle_to_cg_m / self.wheelbase_m * math.tan(math.radians(self.max_steer_deg)))
        return math.sin(slip) / self.rear_axle_to_cg_m

    @property
    def min_radius_m(self) -> float:
        """Tightest turning radius of the centre of gravity (m)."""
        return 1.0 / self.max_curvature

    def corridor_m(self, lane_width_m: float) -> float:
        """How far the centre of gravity may leave a lane's centreline (m)."""
        return max(0.0, (lane_width_m - self.car_width_m) / 2) + self.slack_m


def smoothed_curvature(path: FloatArray, smooth_m: float = SMOOTH_M) -> np.ndarray:
    """|heading change over ``smooth_m``| / ``smooth_m`` along a polyline resampled every :data:`STEP_M` (1/m)."""
    p = resample_polyline(np.asarray(path, dtype=np.float64), STEP_M)
    if len(p) < 3:
        return np.zeros(0)
    d = np.diff(p, axis=0)
    heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    w = max(1, int(round(smooth_m / STEP_M)))
    if len(heading) <= w:
        return np.abs(heading[-1] - heading[0:1]) / max(STEP_M * (len(heading) - 1), STEP_M)
    return np.abs(heading[w:] - heading[:-w]) / (w * STEP_M)


def step_many(x, y, yaw, v, steer, cmd, lim: TurnLimits):  # noqa: ANN001, ANN201
    """:func:`.dynamics.step` on arrays (same equations, same order), returning (x, y, yaw, v, steer)."""
    max_steer = math.radians(lim.max_steer_deg)
    cmd = np.clip(cmd, -max_steer, max_steer)
    if lim.steer_rate_deg_s > 0:
        dmax = math.radians(lim.steer_rate_deg_s) * lim.dt_s
        steer = steer + np.clip(cmd - steer, -dmax, dmax)
    else:
        steer = cmd
    kmh = 1 / 3.6
    vmin, vmax = lim.speed_min_kmh * kmh, lim.speed_max_kmh * kmh
    target = vmax - (vmax - vmin) * np.abs(steer) / max_steer
    alpha = 1.0 - math.exp(-lim.dt_s / lim.speed_time_constant_s)
    v = np.clip(v + alpha * (target - v), vmin, vmax)
    lr, wb = lim.rear_axle_to_cg_m, lim.wheelbase_m
    slip = np.arctan(lr / wb * np.tan(steer))
    dyaw = v / lr * np.sin(slip) * lim.dt_s
    mid = yaw + 0.5 * dyaw
    return x + v * np.cos(mid + slip) * lim.dt_s, y + v * np.sin(mid + slip) * lim.dt_s, yaw + dyaw, v, steer


def path_feasible(path: FloatArray, lateral_m: float, lim: TurnLimits) -> bool:
    """Can the ego follow ``path`` (N, 2) keeping its centre of gravity within ``lateral_m`` of it? (module doc)"""
    kappa = smoothed_curvature(path)
    if not len(kappa) or float(kappa.max()) <= QUICK_ACCEPT_SHARE * lim.max_curvature:
        return True
    p = resample_polyline(np.asarray(path, dtype=np.float64), STEP_M)
    return _track(p, lateral_m, lim) or _search(p, lateral_m, lim)


def _frame(p: FloatArray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents and unwrapped headings of a resampled path."""
    tang = np.gradient(p, axis=0)
    tang /= np.maximum(np.hypot(tang[:, 0], tang[:, 1]), 1e-12)[:, None]
    return tang, np.unwrap(np.arctan2(tang[:, 1], tang[:, 0]))


def _nearest(p: FloatArray, x: np.ndarray, y: np.ndarray, idx: np.ndarray, reach: int) -> np.ndarray:
    """Index of the path point nearest each (x, y), searched from 2 points behind ``idx`` to ``reach`` ahead."""
    window = np.clip(idx[:, None] + np.arange(-2, reach)[None], 0, len(p) - 1)
    d2 = (p[window, 0] - x[:, None]) ** 2 + (p[window, 1] - y[:, None]) ** 2
    return window[np.arange(len(x)), np.argmin(d2, axis=1)]


def _track(p: FloatArray, lateral_m: float, lim: TurnLimits) -> bool:
    """Quick sufficient check: pure pursuit over the env's discrete actions with look-aheads of
    :data:`TRACK_LOOKAHEAD_M`, all at once; True when one of them stays in the corridor to the path's end."""
    tang, head = _frame(p)
    n, la = len(p), np.asarray(TRACK_LOOKAHEAD_M)
    step_deg = 2 * lim.max_steer_deg / (lim.n_actions - 1)
    x, y, yaw = np.full(len(la), p[0, 0]), np.full(len(la), p[0, 1]), np.full(len(la), head[0])
    v, steer, idx = np.full(len(la), lim.speed_min_kmh / 3.6), np.zeros(len(la)), np.zeros(len(la), dtype=np.int64)
    alive = np.ones(len(la), dtype=bool)
    reach = int(math.ceil(lim.speed_max_kmh / 3.6 * lim.dt_s / STEP_M)) + 3
    lr, wb = lim.rear_axle_to_cg_m, lim.wheelbase_m
    for _ in range(int(2 * n * STEP_M / (lim.speed_min_kmh / 3.6 * lim.dt_s)) + 20):
        tgt = p[np.minimum(idx + np.round(la / STEP_M).astype(np.int64), n - 1)]
        alpha = np.arctan2(tgt[:, 1] - y, tgt[:, 0] - x) - yaw
        kappa = 2 * np.sin(alpha) / la
        slip = np.arcsin(np.clip(kappa * lr, -1.0, 1.0))
        delta = np.degrees(np.arctan(wb / lr * np.tan(slip)))
        a = np.clip(np.round((delta + lim.max_steer_deg) / step_deg), 0, lim.n_actions - 1)
        cmd = np.radians(-lim.max_steer_deg + a * step_deg)
        x, y, yaw, v, steer = step_many(x, y, yaw, v, steer, cmd, lim)
        idx = _nearest(p, x, y, idx, reach)
        lat = (x - p[idx, 0]) * -tang[idx, 1] + (y - p[idx, 1]) * tang[idx, 0]
        alive &= np.abs(lat) <= lateral_m
        if not alive.any():
            return False
        if (alive & (idx >= n - 1)).any():
            return True
    return False


def _search(p: FloatArray, lateral_m: float, lim: TurnLimits) -> bool:
    """The breadth-first search of :func:`path_feasible` on a path resampled every :data:`STEP_M`."""
    _, head = _frame(p)
    start = (p[0, 0], p[0, 1], head[0], lim.speed_min_kmh / 3.6, 0.0)
    return _bfs(p, start, lateral_m, lim, None, plan=False)[0]


@dataclass(frozen=True)
class MovingDiscs:
    """Obstacles for :func:`plan_path` as discs on predicted tracks (world frame)."""

    track: np.ndarray
    """Centres at each env step of the plan from its start, (T + 1, M, 2) (m); the last row holds beyond T."""
    radius: np.ndarray
    """Radii, clearance included (M,) (m)."""


OBSTACLE_HORIZON_S = 3.0
"""Obstacles are checked over this much of a plan; constant velocity predicts no further (s)."""
CAR_DISCS = 5
"""The car's body is covered by this many discs along its axis when checked against obstacles."""


def plan_path(
    path: FloatArray,
    start: tuple[float, float, float, float, float],
    lim: TurnLimits,
    on_road: OnRoad,
    lateral_m: float = 3.5,
    obstacles: MovingDiscs | None = None,
    max_states: int = 300,
) -> np.ndarray | None:
    """Steering commands (rad, one per env step) that take the car from ``start`` = (x, y, yaw, speed, wheel angle)
    to the end of ``path`` (world frame) with its body on the road (``on_road``) and its centre of gravity within
    ``lateral_m`` of the path, or None where the search finds none. Each command is one of the env's discrete
    actions' angles, so an env driven with them follows the search's prediction exactly (same motion model)."""
    p = resample_polyline(np.asarray(path, dtype=np.float64), STEP_M)
    if len(p) < 2:
        return None
    body = BodyCheck(on_road, lim, obstacles)
    reached, plan = _bfs(p, start, lateral_m, lim, body, plan=True, max_states=max_states)
    return plan if reached else None


def poses_clear(poses: FloatArray, lim: TurnLimits, on_road: OnRoad, obstacles: MovingDiscs | None) -> bool:
    """Whether the car's body at each of ``poses`` (T, 3: world x, y, yaw; pose ``t`` at step ``t + 1`` of the
    obstacles' tracks, as a plan's states are) is on the road and clear of the obstacles, as :func:`plan_path` checks
    its states."""
    body = BodyCheck(on_road, lim, obstacles)
    for t, (x, y, yaw) in enumerate(np.asarray(poses, dtype=np.float64)):
        if not body(np.array([x]), np.array([y]), np.array([yaw]), t + 1)[0]:
            return False
    return True


class BodyCheck:
    """Are the corners and side middles of the car's body on the road at these poses, and (given obstacles) is
    the body clear of them at this time (checked over ``horizon_s``; constant velocity predicts no further than
    :data:`OBSTACLE_HORIZON_S`, a forecast by the simulation further)?"""

    def __init__(
        self,
        on_road: OnRoad,
        lim: TurnLimits,
        obstacles: MovingDiscs | None = None,
        horizon_s: float = OBSTACLE_HORIZON_S,
    ) -> None:
        self.on_road = on_road
        self.horizon_s = horizon_s
        hl, hw = lim.car_length_m / 2, lim.car_width_m / 2
        self.local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw], [hl, 0.0], [0.0, hw], [0.0, -hw]])
        self.obstacles = obstacles if obstacles is not None and obstacles.track.shape[1] else None
        seg = lim.car_length_m / CAR_DISCS
        self.disc_x = -hl + seg * (0.5 + np.arange(CAR_DISCS))
        self.disc_r = math.hypot(seg / 2, hw)
        self.dt = lim.dt_s

    def __call__(self, x: np.ndarray, y: np.ndarray, yaw: np.ndarray, step: int = 0) -> np.ndarray:
        c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        px = x[:, None] + self.local[:, 0] * c - self.local[:, 1] * s
        py = y[:, None] + self.local[:, 0] * s + self.local[:, 1] * c
        ok = np.asarray(self.on_road(np.stack([px.ravel(), py.ravel()], axis=1)), dtype=bool).reshape(px.shape)
        ok = ok.all(axis=1)
        ob = self.obstacles
        if ob is not None and ok.any() and step * self.dt <= self.horizon_s:
            centre = ob.track[min(step, len(ob.track) - 1)]  # (M, 2) at this step's time
            cx = (x[:, None] + self.disc_x * c)[:, :, None]
            cy = (y[:, None] + self.disc_x * s)[:, :, None]
            gap = np.hypot(cx - centre[None, None, :, 0], cy - centre[None, None, :, 1]) - ob.radius - self.disc_r
            ok &= (gap >= 0).reshape(len(x), -1).all(axis=1)
        return ok


def _bfs(
    p: FloatArray,
    start: tuple[float, float, float, float, float],
    lateral_m: float,
    lim: TurnLimits,
    body: BodyCheck | None,
    plan: bool,
    max_states: int = MAX_STATES,
) -> tuple[bool, np.ndarray | None]:
    """Breadth-first search over the env's actions along ``p`` from the state ``start``: (reached the end, the
    commands of the state that did, when ``plan``)."""
    tang, head = _frame(p)
    n = len(p)
    step_deg = 2 * lim.max_steer_deg / (lim.n_actions - 1)
    cmds = np.radians(-lim.max_steer_deg + step_deg * np.arange(lim.n_actions))
    x, y, yaw, v, steer = (np.array([float(a)]) for a in start)
    idx = _nearest(p, x, y, np.zeros(1, dtype=np.int64), n + 2)
    reach = int(math.ceil(lim.speed_max_kmh / 3.6 * lim.dt_s / STEP_M)) + 3
    max_steps = int(2 * n * STEP_M / (lim.speed_min_kmh / 3.6 * lim.dt_s)) + 20
    parents: list[tuple[np.ndarray, np.ndarray]] = []  # per step: (parent state index, command) of each kept state
    for t in range(max_steps):
        rep, c, raw = _distinct_commands(steer, cmds, lim)
        x2, y2, yaw2, v2, st2 = step_many(x[rep], y[rep], yaw[rep], v[rep], steer[rep], c, lim)
        near = _nearest(p, x2, y2, idx[rep], reach)
        lat = (x2 - p[near, 0]) * -tang[near, 1] + (y2 - p[near, 1]) * tang[near, 0]
        herr = yaw2 - head[near]
        herr = (herr + math.pi) % (2 * math.pi) - math.pi
        ok = (np.abs(lat) <= lateral_m) & (np.abs(herr) <= math.radians(MAX_HEADING_ERROR_DEG))
        if body is not None and ok.any():
            ok[ok] &= body(x2[ok], y2[ok], yaw2[ok], t + 1)
        if not ok.any():
            return False, None
        done = ok & (near >= n - 1)
        if done.any():
            if not plan:
                return True, None
            k = int(np.flatnonzero(done)[np.argmin(np.abs(lat[done]))])
            return True, _unwind(parents, int(rep[k]), float(raw[k]))
        keep_ok = np.flatnonzero(ok)
        x, y, yaw, v, steer, idx, lat, herr = (a[keep_ok] for a in (x2, y2, yaw2, v2, st2, near, lat, herr))
        cell = _cell_key(lat, herr, steer, idx, step_deg)
        order = np.lexsort((np.abs(lat), -idx))
        _, first = np.unique(cell[order], return_index=True)
        keep = order[np.sort(first)][:max_states]
        if plan:
            parents.append((rep[keep_ok[keep]], raw[keep_ok[keep]]))
        x, y, yaw, v, steer, idx = x[keep], y[keep], yaw[keep], v[keep], steer[keep], idx[keep]
    return False, None


def _unwind(parents: list[tuple[np.ndarray, np.ndarray]], parent: int, last: float) -> np.ndarray:
    """The commands from the start to a final state whose parent is ``parent`` and last command ``last``."""
    out = [last]
    for rep, raw in reversed(parents):
        out.append(float(raw[parent]))
        parent = int(rep[parent])
    return np.array(out[::-1])


def _distinct_commands(
    steer: np.ndarray, cmds: np.ndarray, lim: TurnLimits
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(state index, wheel angle reached, action angle commanded) for the commands that give distinct wheel
    angles: under the rate limit every command beyond the reachable range gives the same angle as the range's
    end, so those are tried once (with one of the action angles that reach it)."""
    k = len(steer)
    rep = np.repeat(np.arange(k), len(cmds))
    raw = np.tile(cmds, k)
    c = raw
    if lim.steer_rate_deg_s > 0:
        dmax = np.radians(lim.steer_rate_deg_s) * lim.dt_s
        c = np.clip(raw, steer[rep] - dmax, steer[rep] + dmax)
        key = rep * 100_000 + np.round(np.degrees(c) * 100).astype(np.int64) + 50_000
        _, first = np.unique(key, return_index=True)
        rep, c, raw = rep[first], c[first], raw[first]
    return rep, c, raw


def _cell_key(lat: np.ndarray, herr: np.ndarray, steer: np.ndarray, idx: np.ndarray, step_deg: float) -> np.ndarray:
    """One integer per search cell: (lateral offset, heading error, wheel angle, path index) on their grids."""
    a = np.round(lat / GRID_LATERAL_M).astype(np.int64) + 500
    b = np.round(np.degrees(herr) / GRID_HEADING_DEG).astype(np.int64) + 500
    c = np.round(np.degrees(steer) / step_deg).astype(np.int64) + 500
    return ((idx.astype(np.int64) * 1000 + a) * 1000 + b) * 1000 + c
