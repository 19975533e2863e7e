"""Replay with the driver's decisions: planner vs pursuit, offsets' clearances (debug only)."""

import json
import math
import sys

import libsumo as ls

from human_oracle.scripted import OFFSETS_M, DriverConfig, ScriptedDriver, _seen_obstacles
from iddqn_sumo.env import DrivingEnv

net = sys.argv[1]
seeds = [int(s) for s in sys.argv[2].split(",")]
back = int(sys.argv[3]) if len(sys.argv) > 3 else 30
env = DrivingEnv(net, preset="fast")
drv = ScriptedDriver.for_env(DriverConfig(control="plan"), env)
rec = {}
orig_choose = ScriptedDriver._choose_offset


def choose(self, obs, info, path, speed):
    ob = _seen_obstacles(info)
    rec["clr"] = {off: round(self._clearance(off, ob, path, speed), 1) for off in OFFSETS_M}
    rec["road"] = {off: self._on_road(obs, path, off) for off in OFFSETS_M}
    return orig_choose(self, obs, info, path, speed)


ScriptedDriver._choose_offset = choose
orig_ts = drv._turns.steer_deg


def ts(*a, **k):
    r = orig_ts(*a, **k)
    rec["planner"] = None if r is None else round(r, 1)
    rec["threat"] = a[3]
    return r


drv._turns.steer_deg = ts
for seed in seeds:
    obs, info = env.reset(seed=seed)
    drv.reset(seed=seed)
    hist = []
    t = 0
    while True:
        rec.clear()
        a = drv.act(obs, info)
        e = env.ego
        best = None
        for v in ls.vehicle.getIDList():
            if v == "ego":
                continue
            x, y = ls.vehicle.getPosition(v)
            d = math.hypot(x - e.x, y - e.y)
            if best is None or d < best[0]:
                best = (d, v, ls.vehicle.getLaneID(v), ls.vehicle.getSpeed(v) * 3.6)
        hist.append(
            f"t={t} a={a} lane={ls.vehicle.getLaneID('ego')} off={drv._offset:+.1f} aim={drv._aim:+.1f} "
            f"plan={rec.get('planner')} thr={rec.get('threat')} near={best[0]:.1f} {best[1]} {best[2]} {best[3]:.0f} "
            f"clr={rec.get('clr')} noroad={[o for o, v in rec.get('road', {}).items() if not v]}"
        )
        obs, r, term, trunc, info = env.step(a)
        t += 1
        if term or trunc:
            break
    print(
        json.dumps(
            dict(
                seed=seed,
                outcome="success" if info["success"] else (info["crash_kind"] or info["truncation_reason"]),
                steps=t,
            )
        )
    )
    if not info["success"]:
        for h in hist[-back:]:
            print("  ", h)
env.close()
