"""The plan driver with one of its turn planner's search limits changed (debug only; docs/scenarios.md section 7).

    python docs/results/probes/2026-12-22/planner_variants.py VARIANT NET SEEDS

VARIANT is a comma-separated list of NAME=VALUE:
  horizon=S   obstacles are checked over S seconds of a plan (feasibility.OBSTACLE_HORIZON_S, default 3.0)
  lateral=M   the plan's centre of gravity may leave the route by M metres (plan_path's lateral_m, default 3.5)
  states=N    the search keeps N states per step (plan_path's max_states, default 300)
  survive=1   where no plan reaches the end of the route ahead and an obstacle is near, steer the plan that keeps
              the body on the road and clear longest (the search's last surviving state), instead of the pursuit
  foresight=1 vehicles are predicted by the simulation itself: once per step the env is forked and driven 4 s
              ahead with the ego on pure pursuit of its route, and each vehicle's recorded track replaces the
              planner's constant-speed prediction (an upper bound on what better predictions give this planner)
  eager=M     the planner plans whenever a vehicle is within M metres (not only on a predicted threat)
  beam=S      where a vehicle is within 30 m, the hindsight search's beam (24 states, 9 angles held 0.5 s, scored
              by route progress minus 2x the distance to the route) run S seconds ahead on the env's motion model
              against the forked tracks (foresight) replaces the driver; its first 0.5 s is steered, then again
  none        the code as it is
SEEDS: 1005,1010 or 1000:1060. Prints one line per episode and a JSON summary.

Measured at 2132de7 (output in planner_variants.txt). `beam=6,iters=2` is what became `driver.foresight`
(human_oracle/foresight.py, 0d08a0c); on later code this probe still runs (the names it patches are looked up).
"""

import json
import math
import sys
import time

import numpy as np

import human_oracle.scripted as S
import human_oracle.turns as turns
import iddqn_sumo.feasibility as feas
from human_oracle.scripted import DriverConfig, ScriptedDriver
from iddqn_sumo.dynamics import steer_deg_to_action
from iddqn_sumo.env import DrivingEnv
from iddqn_sumo.geometry import local_to_world

variant, net, spec = sys.argv[1], sys.argv[2], sys.argv[3]
seeds = [int(s) for s in spec.split(",")] if ":" not in spec else range(*map(int, spec.split(":")))
opts = dict(kv.split("=") for kv in variant.split(",") if "=" in kv)
if "horizon" in opts:
    feas.OBSTACLE_HORIZON_S = turns.OBSTACLE_HORIZON_S = float(opts["horizon"])
orig_plan = turns.plan_path
BODY_CHECK = getattr(feas, "_BodyCheck", None) or feas.BodyCheck  # renamed in 0d08a0c


def plan_path(path, start, lim, on_road, lateral_m=3.5, obstacles=None, max_states=300):
    return orig_plan(path, start, lim, on_road, float(opts.get("lateral", lateral_m)), obstacles,
                     int(opts.get("states", max_states)))  # fmt: skip


def _bfs_survive(p, start, lateral_m, lim, body, max_states):
    """feasibility._bfs with plan=True, but where every state dies it returns the commands of the last survivor."""
    F = feas
    tang, head = F._frame(p)
    n = len(p)
    step_deg = 2 * lim.max_steer_deg / (lim.n_actions - 1)
    cmds = np.radians(-lim.max_steer_deg + step_deg * np.arange(lim.n_actions))
    x, y, yaw, v, steer = (np.array([float(a)]) for a in start)
    idx = F._nearest(p, x, y, np.zeros(1, dtype=np.int64), n + 2)
    reach = int(math.ceil(lim.speed_max_kmh / 3.6 * lim.dt_s / F.STEP_M)) + 3
    max_steps = int(2 * n * F.STEP_M / (lim.speed_min_kmh / 3.6 * lim.dt_s)) + 20
    parents = []
    for t in range(max_steps):
        rep, c, raw = F._distinct_commands(steer, cmds, lim)
        x2, y2, yaw2, v2, st2 = F.step_many(x[rep], y[rep], yaw[rep], v[rep], steer[rep], c, lim)
        near = F._nearest(p, x2, y2, idx[rep], reach)
        lat = (x2 - p[near, 0]) * -tang[near, 1] + (y2 - p[near, 1]) * tang[near, 0]
        herr = (yaw2 - head[near] + math.pi) % (2 * math.pi) - math.pi
        ok = (np.abs(lat) <= lateral_m) & (np.abs(herr) <= math.radians(F.MAX_HEADING_ERROR_DEG))
        if ok.any():
            ok[ok] &= body(x2[ok], y2[ok], yaw2[ok], t + 1)
        if not ok.any():
            if not parents:
                return None
            rep_l, raw_l = parents.pop()
            return F._unwind(parents, int(rep_l[0]), float(raw_l[0]))
        keep_ok = np.flatnonzero(ok)
        x, y, yaw, v, steer, idx, lat, herr = (a[keep_ok] for a in (x2, y2, yaw2, v2, st2, near, lat, herr))
        cell = F._cell_key(lat, herr, steer, idx, step_deg)
        order = np.lexsort((np.abs(lat), -idx))
        _, first = np.unique(cell[order], return_index=True)
        keep = order[np.sort(first)][:max_states]
        parents.append((rep[keep_ok[keep]], raw[keep_ok[keep]]))
        x, y, yaw, v, steer, idx = x[keep], y[keep], yaw[keep], v[keep], steer[keep], idx[keep]
    return None


SURVIVE = opts.get("survive") == "1"


TRIES = [0]
"""plan_path calls left in this step's TurnPlanner.steer_deg: survival only on its last try (no margin, true body)."""
orig_steer = turns.TurnPlanner.steer_deg


def steer_deg(self, route_ahead, info, obstacles, threat, lag=0, *rest):
    TRIES[0] = (len(turns.MARGIN_SCALES) if len(obstacles) else 1) * len(self._bodies)
    if "eager" in opts and len(obstacles):
        veh = obstacles[obstacles[:, 7] == 1]
        threat = threat or bool(len(veh) and (np.hypot(veh[:, 0], veh[:, 1]) < float(opts["eager"])).any())
    return orig_steer(self, route_ahead, info, obstacles, threat, lag, *rest)


turns.TurnPlanner.steer_deg = steer_deg


def plan_path_survive(path, start, lim, on_road, lateral_m=3.5, obstacles=None, max_states=300):
    plan = plan_path(path, start, lim, on_road, lateral_m, obstacles, max_states)
    TRIES[0] -= 1
    if plan is not None or obstacles is None or not SURVIVE or TRIES[0] > 0:
        return plan
    p = feas.resample_polyline(np.asarray(path, dtype=np.float64), feas.STEP_M)
    body = BODY_CHECK(on_road, lim, obstacles)
    return _bfs_survive(p, start, float(opts.get("lateral", lateral_m)), lim, body, int(opts.get("states", max_states)))


turns.plan_path = plan_path_survive
FORESIGHT = opts.get("foresight") == "1"
FORESIGHT_STEPS = 40
CACHE = {}
STATS = {"forked": 0, "fallback": 0}
DISCS_NAME = "_discs" if hasattr(turns, "_discs") else "obstacle_discs"  # renamed in 0d08a0c
orig_discs = getattr(turns, DISCS_NAME)


def _fork_tracks():
    """World tracks (T + 1, N, 3: x, y, yaw) of the vehicles now in the network, from a fork driven ahead."""
    if "tracks" in CACHE:
        return CACHE["tracks"]
    e = ENV
    rows = [e.ep.bg[:, :3].copy()]
    info = CACHE["info"]
    seq = CACHE.get("ego_plan", [])
    with e.fork():
        for i in range(FORESIGHT_STEPS):
            path = np.asarray(info["route_ahead"], dtype=np.float64)
            deg = seq[i] if i < len(seq) else DRV._pure_pursuit(path, float(info["speed_kmh"]) / 3.6)
            a = steer_deg_to_action(deg, DRV.ego)
            _, _, term, trunc, info = e.step(a)
            rows.append(e.ep.bg[:, :3].copy())
            if term or trunc:
                break
    tracks = [rows[0]]
    for nxt in rows[1:]:  # follow each vehicle by its nearest position in the next step
        prev = tracks[-1]
        cur = prev.copy()
        if len(nxt) and len(prev):
            d = np.hypot(prev[:, None, 0] - nxt[None, :, 0], prev[:, None, 1] - nxt[None, :, 1])
            j = d.argmin(axis=1)
            ok = d[np.arange(len(prev)), j] < 3.0
            cur[ok] = nxt[j[ok]]
        tracks.append(cur)
    while len(tracks) < FORESIGHT_STEPS + 1:  # the fork ended early (a crash): hold
        tracks.append(tracks[-1])
    CACHE["tracks"] = np.stack(tracks)
    return CACHE["tracks"]


def discs(obstacles, route, pose, steps, dt, scale=1.0, tracks=None):
    if not FORESIGHT:
        return orig_discs(obstacles, route, pose, steps, dt, scale)
    veh = obstacles[(obstacles[:, 7] == 1) & ~((obstacles[:, 0] < -2.0) & (np.abs(obstacles[:, 1]) < 2.0))]
    other = orig_discs(obstacles[obstacles[:, 7] != 1], route, pose, steps, dt, scale)
    if not len(veh):
        return other
    tr = _fork_tracks()
    world = local_to_world(veh[:, :2], *pose)
    track, rad = [], []
    for o, w in zip(veh, world, strict=True):
        length, width = float(o[5]), float(o[6])
        d = np.hypot(tr[0, :, 0] - w[0], tr[0, :, 1] - w[1])
        k = int(d.argmin()) if len(d) else -1
        STATS["fallback" if k < 0 or d[k] > 1.0 else "forked"] += 1
        if k < 0 or d[k] > 1.0:  # not found in the fork: the planner's own prediction
            extra = orig_discs(o[None], route, pose, steps, dt, scale)
            if extra is not None:
                track.extend(np.moveaxis(extra.track, 1, 0))
                rad.extend(extra.radius)
            continue
        t = (
            tr[: steps + 1, k]
            if steps + 1 <= len(tr)
            else np.vstack([tr[:, k], np.repeat(tr[-1:, k], steps + 1 - len(tr), 0)])
        )
        part = length / 3
        r = math.hypot(part / 2, width / 2) + scale * turns.MARGIN_M[1]
        for i in range(3):
            along = -length / 2 + part * (i + 0.5)
            track.append(np.stack([t[:, 0] + along * np.cos(t[:, 2]), t[:, 1] + along * np.sin(t[:, 2])], axis=1))
            rad.append(r)
    if other is not None:
        track.extend(np.moveaxis(other.track, 1, 0))
        rad.extend(other.radius)
    return feas.MovingDiscs(np.stack(track, axis=1), np.array(rad))


setattr(turns, DISCS_NAME, discs)
BEAM_S = float(opts.get("beam", 0))
SEG, BEAM = 5, 24
if BEAM_S:
    FORESIGHT = True
    FORESIGHT_STEPS = max(FORESIGHT_STEPS, int(round(BEAM_S * 10)))
HOLD = {"left": 0, "deg": 0.0}


ITERS = int(opts.get("iters", 1))


def beam_deg(info):
    """The beam's first command (deg): planned against the traffic forked with the ego on pursuit, then (ITERS > 1)
    again against the traffic forked with the ego on the last plan, so the other cars react to that plan."""
    CACHE.pop("ego_plan", None)
    seq = None
    for _ in range(ITERS):
        CACHE.pop("tracks", None)
        got = _beam(info)
        if got is None:
            break
        seq = got
        CACHE["ego_plan"] = seq
    CACHE.pop("ego_plan", None)
    CACHE.pop("tracks", None)
    return None if seq is None else seq[0]


def _beam(info):
    """The best surviving plan's commands, one per step (deg), or None where every sequence crashes."""
    lim = DRV._turns.limits
    dt = lim.dt_s
    steps = int(round(BEAM_S / dt))
    step_deg = 2 * lim.max_steer_deg / (lim.n_actions - 1)
    angles = np.radians(-lim.max_steer_deg + step_deg * np.arange(0, lim.n_actions, 4))
    obstacles = S._seen_obstacles(info)
    route_ahead = np.asarray(info["route_ahead"], dtype=np.float64)
    pose = tuple(float(v) for v in info["ego_pose"])
    ob = discs(obstacles, route_ahead, pose, steps, dt, 0.5)
    old_h = feas.OBSTACLE_HORIZON_S
    feas.OBSTACLE_HORIZON_S = BEAM_S + 0.01
    try:
        body = BODY_CHECK(ENV.on_road, lim, ob)
        i0 = ENV.ep.route_index
        wp = ENV.ep.route.waypoints[max(0, i0 - 40) : i0 + 480]
        x, y, yaw = (np.array([v]) for v in pose)
        v, st = np.array([float(info["speed_kmh"]) / 3.6]), np.array([math.radians(float(info["steer_deg"]))])
        seqs = np.zeros((1, 0), dtype=np.int64)
        for seg in range(steps // SEG):
            rep = np.repeat(np.arange(len(x)), len(angles))
            cmd = np.tile(angles, len(x))
            fa = np.column_stack([seqs[rep], np.tile(np.arange(len(angles)), len(x))])
            xs, ys, yws, vs, sts = x[rep], y[rep], yaw[rep], v[rep], st[rep]
            alive = np.ones(len(rep), bool)
            for k in range(SEG):
                xs, ys, yws, vs, sts = feas.step_many(xs, ys, yws, vs, sts, cmd, lim)
                alive &= body(xs, ys, yws, seg * SEG + k + 1)
            if not alive.any():
                return None
            xs, ys, yws, vs, sts, fa = (a[alive] for a in (xs, ys, yws, vs, sts, fa))
            d = np.hypot(xs[:, None] - wp[None, :, 0], ys[:, None] - wp[None, :, 1])
            j = d.argmin(axis=1)
            dist = d[np.arange(len(j)), j]
            score = j * 0.25 - 2.0 * dist
            ok = dist < 6.0
            if not ok.any():
                return None
            xs, ys, yws, vs, sts, fa, score = (a[ok] for a in (xs, ys, yws, vs, sts, fa, score))
            key = np.round(xs / 0.5) * 1e6 + np.round(ys / 0.5) * 1e2 + np.round(np.degrees(yws) / 5.0) % 72
            order = np.argsort(-score, kind="stable")
            _, firsts = np.unique(key[order], return_index=True)
            keep = order[np.sort(firsts)][:BEAM]
            x, y, yaw, v, st, seqs = xs[keep], ys[keep], yws[keep], vs[keep], sts[keep], fa[keep]
        return [math.degrees(float(angles[a])) for a in seqs[0] for _ in range(SEG)]
    finally:
        feas.OBSTACLE_HORIZON_S = old_h


orig_drv_steer = S.ScriptedDriver.steer_deg
DEBUG = opts.get("debug") == "1"


TRACE = []


def drv_steer(self, obs, info):
    deg = _drv_steer(self, obs, info)
    if DEBUG:
        near = S._seen_obstacles(info)
        near = near[near[:, 7] == 1] if len(near) else near
        n = f"{np.hypot(near[0, 0], near[0, 1]):.1f}m@({near[0, 0]:.1f},{near[0, 1]:.1f})" if len(near) else "-"
        TRACE.append(f"t={ENV.ep.steps} {STATS.get('src', '?')} deg={deg:+.1f} v={info['speed_kmh']:.1f} near={n}")
    return deg


def _drv_steer(self, obs, info):
    STATS["src"] = "orig"
    if BEAM_S:
        ob = S._seen_obstacles(info)
        veh = ob[ob[:, 7] == 1] if len(ob) else ob
        if HOLD["left"] > 0:
            HOLD["left"] -= 1
            STATS["src"] = "hold"
            STATS["beam_steps"] = STATS.get("beam_steps", 0) + 1
            return HOLD["deg"]
        if len(veh) and (np.hypot(veh[:, 0], veh[:, 1]) < 30.0).any():
            deg = beam_deg(info)
            if deg is not None:
                HOLD["left"], HOLD["deg"] = SEG - 1, deg
                STATS["src"] = "beam"
                self._turns.reset()  # a plan of the planner is stale once the beam steered
                STATS["beam_steps"] = STATS.get("beam_steps", 0) + 1
                return deg
            STATS["beam_none"] = STATS.get("beam_none", 0) + 1
            if DEBUG:
                print("  beam: none at step", ENV.ep.steps, flush=True)
    return orig_drv_steer(self, obs, info)


S.ScriptedDriver.steer_deg = drv_steer
env = ENV = DrivingEnv(net, preset="fast")
drv = DRV = ScriptedDriver.for_env(DriverConfig(control="plan"), env)
res = []
t0 = time.time()
for seed in seeds:
    obs, info = env.reset(seed=seed)
    drv.reset(seed=seed)
    HOLD["left"] = 0
    while True:
        CACHE.clear()
        CACHE["info"] = info
        obs, r, term, trunc, info = env.step(drv.act(obs, info))
        if term or trunc:
            break
    out = "success" if info["success"] else (info["crash_kind"] or info["truncation_reason"])
    if DEBUG and out != "success":
        print("\n".join(TRACE[-45:]))
    TRACE.clear()
    res.append((seed, out))
    print(seed, out, f"{time.time() - t0:.0f}s", STATS if FORESIGHT else "", flush=True)
summary = dict(variant=variant, n=len(res), success=sum(o == "success" for _, o in res),
               fails=[r for r in res if r[1] != "success"])  # fmt: skip
print(json.dumps(summary))
env.close()
