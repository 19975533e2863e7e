"""Prototype: the plan driver passes a slower car in its lane on the lane beside it (debug only)."""

import os
import runpy
import sys

import numpy as np

import human_oracle.scripted as S
from human_oracle.avoid import frenet, with_origin

LANE_M = float(sys.argv[1])
LOOK_M = 40.0
SLOWER_MPS = 0.3
PASS_H_S = float(sys.argv[2])
NO_AVOID = os.environ.get("NO_AVOID") == "1"
orig = S.ScriptedDriver.steer_deg
orig_reset = S.ScriptedDriver.reset


def slow_leader(ob, path, speed, reach_extra):
    if not len(ob):
        return False
    pts = with_origin(path)
    seg = np.diff(pts, axis=0)
    s_nodes = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
    veh = ob[ob[:, 7] == 1]
    if not len(veh):
        return False
    s, d, _ = frenet(veh[:, 0:2], pts, s_nodes)
    for i, o in enumerate(veh):
        k = min(int(np.searchsorted(s_nodes, s[i])), len(seg) - 1)
        t = seg[k] / max(float(np.hypot(*seg[k])), 1e-9)
        v_s = float(o[3] * t[0] + o[4] * t[1])
        if abs(d[i]) < 1.6 and -reach_extra < s[i] < LOOK_M and v_s < speed - SLOWER_MPS:
            return True
    return False


def reset(self, seed=None):
    orig_reset(self, seed)
    self._pass = 0.0


def steer_deg(self, obs, info):
    path = np.asarray(info["route_ahead"], dtype=np.float64)
    speed = float(info.get("speed_kmh", 36.0)) / 3.6
    ob = S._seen_obstacles(info)
    reach = self.ego.length_m + 1.0
    lead = slow_leader(ob, path, speed, reach)
    p = getattr(self, "_pass", 0.0)
    if p == 0.0 and lead:
        best = None
        for side in (LANE_M, -LANE_M):
            if not self._on_road(obs, path, side):
                continue
            c = self._clearance(side, ob, path, speed, PASS_H_S)
            if c >= 0 and (best is None or c > best[0]):
                best = (c, side)
        if best is not None:
            p = best[1]
    elif p != 0.0 and not lead and self._clearance(0.0, ob, path, speed) >= S.RETURN_MARGIN_M:
        p = 0.0
    if p != getattr(self, "_pass", 0.0):
        print("pass", p, "step", info.get("step"), flush=True)
    self._pass = p
    if p:
        info = dict(info, route_ahead=S._offset_path(path, p))
        if NO_AVOID:  # the planner alone keeps clear of obstacles along the shifted path
            self._choose_offset = lambda *a: 0.0
            try:
                return orig(self, obs, info)
            finally:
                del self._choose_offset
    return orig(self, obs, info)


S.ScriptedDriver.steer_deg = steer_deg
S.ScriptedDriver.reset = reset

if os.environ.get("REPLAY"):
    sys.argv = ["r"] + sys.argv[3:]
    runpy.run_path("docs/results/probes/2026-12-22/replay_decisions.py", run_name="__main__")
    sys.exit()
sys.argv = ["variant.py", "none"] + sys.argv[3:]
runpy.run_path("docs/results/probes/2026-12-22/traffic_variant.py", run_name="__main__")
