"""The scripted driver's obstacle avoidance by closed-loop prediction (``DriverConfig.avoid_model = 'closed_loop'``).

Every step, when an obstacle is near, the driver tries a set of *plans* "keep the current aim offset for ``delay``
seconds, then move the aim to ``target`` metres beside the route" (``DELAYS_S`` x ``TARGETS_M``) and predicts,
for each plan, what its own pure pursuit would make the car do: the aim point moving sideways at the driver's aim
rate, the steering quantised to the env's actions, the wheel's rate limit and the speed that falls in curves (the
env's kinematic bicycle, :mod:`iddqn_sumo.dynamics`, same equations). So the prediction knows that the car cuts
the inside of a curve, that a shift takes time, and that "wait until the oncoming car has passed, then pass behind
the animal" is a plan. The obstacles are predicted as before (:func:`human_oracle.scripted` docstring): animals
walk straight at constant velocity, vehicles keep their lateral place on the route and move along it, parked cars
stand still. A plan is *safe* when the car's box (turned with the car's heading against the route) stays
``margin_m`` clear of every predicted obstacle box and its outline, widened by ``ROAD_MARGIN_M``, stays on the
drivable channel of the newest raster. Among safe plans the driver takes the one nearest its current target and
the route, preferring more clearance up to ``COMFORT_M``; with no safe plan, the one with most clearance.

It reads only what the old avoidance read: ``info['obstacles']``, ``info['route_ahead']``, the speed and wheel
angle in ``info`` and the drivable channel of ``obs['image']``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from iddqn_sumo.config import EgoConfig, ObsConfig

TARGETS_M = (0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.4, -2.4, 3.0, -3.0, 3.6, -3.6)
"""Lateral aim offsets a plan may move to (m, positive = left)."""
DELAYS_S = (0.0, 0.5, 1.0, 1.5)
"""How long a plan keeps the current aim before it moves to its target (s)."""
ROAD_MARGIN_M = 0.5
"""Road a safe plan wants beyond the car's outline, unless the route itself gives less (m)."""
OFFROAD_GAP_M = -1.0
"""Clearance a plan whose outline leaves the road counts as (m): as bad as a 1 m overlap."""
ROBUST_M = 0.3
"""Clearance beyond the margin that a plan needs to be preferred over plans that are only just clear (m)."""
COMFORT_M = 1.0
"""Clearance above the margin beyond which more clearance is worth nothing (m)."""
CLEARANCE_WEIGHT = 2.0
"""Worth of a metre of predicted clearance, up to COMFORT_M (racing an animal across, 0.1 s of hesitation costs
a quarter of a metre: prefer room to a small offset)."""
TARGET_COST = 0.05
"""Price per metre of a plan's target beside the route (m of clearance per m)."""
CHANGE_COST = 0.1
"""Price per metre of a plan's target away from the current target (m of clearance per m): commit to a side."""
ONCOMING_D_M = 3.3
"""Where a vehicle beyond the end of the route ahead is predicted across the route (m, left positive): an oncoming
one in the lane beside the ego's (lanes are 3.2-3.5 m), one going the same way in the ego's lane; the straight
continuation of the route's end would put a car on a curve metres off its lane."""
FLIP_COST = 1.0
"""Price of a plan that swaps the side the driver is passing on (m of clearance): commit to a side."""
BEHIND_SAME_LANE_M = 1.0
"""A vehicle behind the ego and this close to its line across the route follows it (keeps to its speed); one
further across (the ego has moved out of its lane to pass something) keeps its own speed and may hit the ego when
it moves back (m)."""
PARKED_MARGIN_M = 0.3
"""Clearance kept to parked cars (m): they do not move, and coastal's lay-bys put them 0.45 m beyond the margin
kept to moving things, so that margin would make every plan unsafe beside them and hide the animal that matters."""
ROAD_LEVEL = 40
"""Drivable-channel grey level below which a pixel is not road."""


@dataclass(frozen=True)
class Pursuit:
    """What the closed-loop prediction needs of the driver's own steering."""

    lookahead_s: float
    lookahead_min_m: float
    aim_rate_mps: float
    dt: float
    horizon_s: float
    margin_m: float


def with_origin(path: np.ndarray) -> np.ndarray:
    """The route-ahead points with one more in front, at the nearest route waypoint (they start 2 m past it)."""
    first = path[0] - (path[1] - path[0]) if len(path) > 1 else path[0]
    return np.vstack([first, path])


def normals(pts: np.ndarray) -> np.ndarray:
    """Unit left normals of a polyline (N, 2) at its points (zero where the points repeat)."""
    t = np.gradient(pts, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)
    return np.stack([-t[:, 1], t[:, 0]], axis=1)


def frenet(
    xy: np.ndarray, pts: np.ndarray, s_nodes: np.ndarray, beyond: bool = False
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arc length s, signed lateral offset d (left positive) and segment index of points (N, 2) on a polyline;
    ``beyond``: points past its end are measured along and across the straight line that continues its end."""
    a = pts[:-1]
    ab = pts[1:] - a
    len2 = np.maximum((ab**2).sum(axis=1), 1e-12)
    rel = xy[:, None, :] - a[None, :, :]
    u = np.clip((rel * ab[None]).sum(axis=2) / len2[None], 0.0, 1.0)
    proj = a[None] + u[..., None] * ab[None]
    dist2 = ((xy[:, None, :] - proj) ** 2).sum(axis=2)
    k = np.argmin(dist2, axis=1)
    idx = np.arange(len(xy))
    s = s_nodes[k] + u[idx, k] * np.sqrt(len2[k])
    cross = ab[k, 0] * rel[idx, k, 1] - ab[k, 1] * rel[idx, k, 0]
    d = np.sign(cross) * np.sqrt(dist2[idx, k])
    before = (k == 0) & (u[idx, k] <= 0.0)  # behind the first point: distance back along the first segment
    s[before] = -np.hypot(*(xy[before] - pts[0]).T) if before.any() else s[before]
    after = (k == len(ab) - 1) & (u[idx, k] >= 1.0) if beyond else np.zeros(len(xy), bool)
    if after.any():
        t = ab[-1] / math.sqrt(len2[-1])
        rel_end = xy[after] - pts[-1]
        s[after] = s_nodes[-1] + rel_end @ t
        d[after] = t[0] * rel_end[:, 1] - t[1] * rel_end[:, 0]
    return s, d, k


def half_extent_across(ob: np.ndarray) -> float:
    """Half of an obstacle's extent across the ego's heading (m)."""
    yaw = ob[2]
    return 0.5 * (abs(ob[5] * math.sin(yaw)) + abs(ob[6] * math.cos(yaw)))


def simulate(
    pts: np.ndarray, aims: np.ndarray, speed: float, steer: float, ego: EgoConfig, p: Pursuit
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The car under its pure pursuit on the route ahead ``pts`` shifted by ``aims`` (N plans x T steps, m), from
    the ego's pose (the origin) at ``speed`` (m/s) and wheel angle ``steer`` (rad): x, y, yaw after each step."""
    n, horizon = aims.shape
    nrm = normals(np.vstack([[0.0, 0.0], pts]))[1:]  # the driver's offset path (scripted._offset_path)
    lr, wb = ego.rear_axle_to_cg_m, ego.wheelbase_m
    max_steer, step = math.radians(ego.max_steer_deg), math.radians(ego.steer_step_deg)
    dmax = math.radians(ego.steer_rate_deg_s) * p.dt if ego.steer_rate_deg_s > 0 else math.inf
    vmin, vmax = ego.speed_min_kmh / 3.6, ego.speed_max_kmh / 3.6
    alpha = 1.0 - math.exp(-p.dt / ego.speed_time_constant_s)
    x, y, yaw = np.zeros(n), np.zeros(n), np.zeros(n)
    v, wheel = np.full(n, speed), np.full(n, steer)
    out = np.empty((3, n, horizon))
    for t in range(horizon):
        aim_pts = pts[None] + aims[:, t, None, None] * nrm[None]
        c, s = np.cos(yaw), np.sin(yaw)
        rx, ry = aim_pts[..., 0] - (x - lr * c)[:, None], aim_pts[..., 1] - (y - lr * s)[:, None]
        lx, ly = rx * c[:, None] + ry * s[:, None], -rx * s[:, None] + ry * c[:, None]
        dist = np.hypot(lx, ly)
        ld = np.maximum(p.lookahead_min_m, p.lookahead_s * v)
        ok = (dist >= ld[:, None]) & (lx > 0)
        j = np.where(ok.any(axis=1), ok.argmax(axis=1), len(pts) - 1)
        tx, ty = lx[np.arange(n), j], ly[np.arange(n), j]
        cmd = np.arctan(2.0 * wb * np.sin(np.arctan2(ty, tx)) / np.maximum(np.hypot(tx, ty), 1e-3))
        cmd = np.clip(np.round((cmd + max_steer) / step) * step - max_steer, -max_steer, max_steer)
        wheel = wheel + np.clip(cmd - wheel, -dmax, dmax) if dmax < math.inf else cmd
        v = np.clip(v + alpha * (vmax - (vmax - vmin) * np.abs(wheel) / max_steer - v), vmin, vmax)
        slip = np.arctan(lr / wb * np.tan(wheel))
        dyaw = v / lr * np.sin(slip) * p.dt
        mid = yaw + 0.5 * dyaw
        x, y, yaw = x + v * np.cos(mid + slip) * p.dt, y + v * np.sin(mid + slip) * p.dt, yaw + dyaw
        out[0, :, t], out[1, :, t], out[2, :, t] = x, y, yaw
    return out[0], out[1], out[2]


def aim_schedules(
    aim: float, target: float, p: Pursuit, steps: int, pending: tuple[float, float] | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every plan's aim offset at every predicted step (N, T), its target and its delay (N,); plan 0 is "to the
    route, now". A delayed plan whose target is the current one is the same as no delay and is left out; the
    plan the driver committed to (``pending``: target, delay left) is the last one."""
    grid = [(d, g) for d in DELAYS_S for g in TARGETS_M if d == 0.0 or g != target]
    if pending is not None:
        grid.append((pending[1], pending[0]))
    delays = np.array([d for d, _ in grid])
    targets = np.array([g for _, g in grid])
    goal = np.where(p.dt * np.arange(steps)[None] < delays[:, None], target, targets[:, None])
    rate = p.aim_rate_mps * p.dt
    aims = np.empty((len(grid), steps))
    a = np.full(len(grid), aim)
    for k in range(steps):
        a = a + np.clip(goal[:, k] - a, -rate, rate)
        aims[:, k] = a
    return aims, targets, delays


def obstacle_tracks(
    obstacles: np.ndarray, pts: np.ndarray, s_nodes: np.ndarray, times: np.ndarray, d_ego: float, speed: float
) -> list[tuple[np.ndarray, np.ndarray, float, float, int]]:
    """Each obstacle's predicted route coordinates s, d (T,), half extents along and across the route (m), kind."""
    seg = np.diff(pts, axis=0)
    tracks = []
    for ob in obstacles:
        kind = int(ob[7])
        if kind == 3:  # animal: straight line at constant velocity
            s_o, d_o, _ = frenet(ob[None, 0:2] + times[:, None] * ob[None, 3:5], pts, s_nodes, True)
        else:  # vehicle: keeps its place across the route and moves along it; parked car: stands
            s_c, d_c, k = frenet(ob[None, 0:2], pts, s_nodes, True)
            t = seg[k[0]] / max(float(np.hypot(*seg[k[0]])), 1e-9)
            v_s = float(ob[3] * t[0] + ob[4] * t[1]) if kind == 1 else 0.0
            if s_c[0] < -1.0 and abs(d_c[0] - d_ego) < BEHIND_SAME_LANE_M:
                v_s = min(v_s, speed)  # a vehicle right behind us brakes for us, but stays there
            if kind == 1 and s_c[0] > s_nodes[-1]:  # beyond the route ahead: follows its lane, in its lane
                v_s = math.copysign(math.hypot(ob[3], ob[4]), v_s)
                d_c[0] = ONCOMING_D_M if v_s < 0 else 0.0
                s_o, d_o = s_c[0] + v_s * times, np.full_like(times, d_c[0])
                tracks.append((s_o, d_o, ob[5] / 2, ob[6] / 2, kind))
                continue
            s_o, d_o = s_c[0] + v_s * times, np.full_like(times, d_c[0])
        tracks.append((s_o, d_o, max(ob[5], ob[6]) / 2, half_extent_across(ob), kind))
    return tracks


def plan_gaps(
    xs: np.ndarray,
    ys: np.ndarray,
    yaws: np.ndarray,
    obstacles: np.ndarray,
    path: np.ndarray,
    ego: EgoConfig,
    margin: float,
    dt: float,
    speed: float,
) -> np.ndarray:
    """Smallest predicted clearance of each plan (N,) to every obstacle (m beyond ``margin``; negative = a hit);
    ``speed`` is the ego's (m/s)."""
    n, horizon = xs.shape
    pts = with_origin(path)
    seg = np.diff(pts, axis=0)
    s_nodes = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
    times = dt * np.arange(1, horizon + 1)
    s_e, d_e, k = frenet(np.stack([xs.ravel(), ys.ravel()], axis=1), pts, s_nodes, True)
    s_e, d_e = s_e.reshape(n, horizon), d_e.reshape(n, horizon)
    psi = yaws - np.arctan2(seg[k, 1], seg[k, 0]).reshape(n, horizon)  # heading against the route
    along = 0.5 * (ego.length_m * np.abs(np.cos(psi)) + ego.width_m * np.abs(np.sin(psi)))
    across = 0.5 * (ego.length_m * np.abs(np.sin(psi)) + ego.width_m * np.abs(np.cos(psi)))
    _, d0, _ = frenet(np.zeros((1, 2)), pts, s_nodes)
    worst = np.full(n, np.inf)
    for s_o, d_o, h_along, h_across, kind in obstacle_tracks(obstacles, pts, s_nodes, times, float(d0[0]), speed):
        m = min(margin, PARKED_MARGIN_M) if kind == 2 else margin
        gap_s = np.abs(s_o[None] - s_e) - along - h_along - m
        gap_d = np.abs(d_o[None] - d_e) - across - h_across - m
        worst = np.minimum(worst, np.maximum(gap_s, gap_d).min(axis=1))
    return worst


def _room(px: np.ndarray, py: np.ndarray, inside_m: np.ndarray, cfg: ObsConfig) -> np.ndarray:
    """Road between points (ego frame, m) and the road's edge in the raster (m; negative = off; inf = unseen)."""
    cols = np.rint(cfg.width_px / 2 - py / cfg.m_per_px).astype(int)
    rows = np.rint(cfg.ego_row - px / cfg.m_per_px).astype(int)
    seen = (cols >= 0) & (cols < cfg.width_px) & (rows >= 0) & (rows < cfg.height_px)
    room = np.full(px.shape, np.inf)
    room[seen] = inside_m[rows[seen], cols[seen]] - 0.5 * cfg.m_per_px  # from the pixel's centre to its edge
    return room


def road_ok(
    xs: np.ndarray,
    ys: np.ndarray,
    yaws: np.ndarray,
    targets: np.ndarray,
    path: np.ndarray,
    drivable: np.ndarray | None,
    cfg: ObsConfig | None,
    ego: EgoConfig,
) -> np.ndarray:
    """Does each plan (N,) keep the car's outline ``ROAD_MARGIN_M`` inside the road the raster shows, or at least
    as far inside as plan 0 (the route: how the driver drives anyway, so the coarse raster and the pure pursuit's
    corner cutting do not make the route look unsafe)? Checked on the predicted outline and, since the car keeps
    its target beyond the horizon, on the target's offset path seen in the raster, a car's width wide."""
    n = xs.shape[0]
    if drivable is None or cfg is None:
        return np.ones(n, bool)
    inside_m = cv2.distanceTransform((drivable >= ROAD_LEVEL).astype(np.uint8), cv2.DIST_L2, 3) * cfg.m_per_px
    hl, hw = ego.length_m / 2, ego.width_m / 2
    c, s = np.cos(yaws), np.sin(yaws)
    clear = np.full(n, np.inf)
    for fx, fy in ((hl, hw), (hl, -hw), (-hl, hw), (-hl, -hw), (0.0, hw), (0.0, -hw)):
        room = _room(xs + fx * c - fy * s, ys + fx * s + fy * c, inside_m, cfg)
        clear = np.minimum(clear, room.min(axis=1))
    nrm = normals(np.vstack([[0.0, 0.0], path]))[1:]
    static = np.full(n, np.inf)
    for side in (-hw, hw):
        q = path[None] + (targets[:, None, None] + side) * nrm[None]  # (N, P, 2)
        static = np.minimum(static, _room(q[..., 0], q[..., 1], inside_m, cfg).min(axis=1))
    return (clear >= min(float(clear[0]), ROAD_MARGIN_M)) & (static >= min(float(static[0]), ROAD_MARGIN_M))


def choose_target(
    path: np.ndarray,
    obstacles: np.ndarray,
    speed: float,
    steer: float,
    aim: float,
    target: float,
    drivable: np.ndarray | None,
    cfg: ObsConfig | None,
    ego: EgoConfig,
    p: Pursuit,
    return_margin: float,
    pending: tuple[float, float] | None = None,
) -> tuple[float, tuple[float, float] | None]:
    """The aim offset (m) the driver moves toward now and the delayed plan it commits to, if any (target, delay
    left, s); ``target`` is its current offset, ``aim`` its current aim, ``pending`` the plan it committed to at
    the last step (so a wait is not put off at every step)."""
    if not len(obstacles):
        return 0.0, None
    steps = max(1, int(round(p.horizon_s / p.dt)))
    aims, targets, delays = aim_schedules(aim, target, p, steps, pending)
    xs, ys, yaws = simulate(path, aims, speed, steer, ego, p)
    gap = plan_gaps(xs, ys, yaws, obstacles, path, ego, p.margin_m, p.dt, speed)
    road = road_ok(xs, ys, yaws, targets, path, drivable, cfg, ego)
    gap = np.where(road, gap, np.minimum(gap, OFFROAD_GAP_M))
    if gap[0] >= (0.0 if target == 0.0 else return_margin):  # plan 0: to the route, now
        return 0.0, None
    cost = TARGET_COST * np.abs(targets) + CHANGE_COST * np.abs(targets - target) + FLIP_COST * (targets * target < 0)
    cost = cost - CLEARANCE_WEIGHT * np.minimum(gap, COMFORT_M)
    robust, safe, now = gap >= ROBUST_M, gap >= 0.0, delays <= 0.0
    if safe.any():  # the cheapest plan with room to spare for what the prediction gets wrong, else the cheapest safe
        i = int(np.argmin(np.where(robust if robust.any() else safe, cost, np.inf)))
    else:  # no safe plan: act now with the most clearance, on the road if any plan stays on it (it is certain)
        keep = now & (road | ~(road & now).any())
        i = int(np.argmax(np.where(keep, gap, -np.inf) - 1e-3 * cost))
    if now[i]:
        return float(targets[i]), None
    return float(target), (float(targets[i]), float(delays[i]) - p.dt)  # wait (e.g. for an oncoming car to pass)
