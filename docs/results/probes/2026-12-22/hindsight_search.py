"""Could any driver have avoided the crash? A beam search over the ego's actions in the real simulation (debug only).

For each seed: the scripted driver (skill 1, ``plan``) drives the episode; where it crashes at step T, the episode
is replayed to T - BACK steps and a beam search takes over there, in SUMO itself (``env.snapshot`` / ``restore``,
so the other cars react to the ego as they would): every beam state is continued by each of ACTIONS, held for SEG
steps, the states that crash or are truncated are dropped, and the BEAM best by route progress (minus 2x the
distance to the route centre; one state per 0.5 m x 0.5 m x 5 degree cell) are kept, until T + AFTER. It knows the
future (it tries the real traffic), so it is an upper bound on what a driver without brakes could do: "avoidable"
means some action sequence is still alive AFTER steps after the scripted crash, "unavoidable" that none is.

    [BEAM=24 EVERY=4 DUMP=1] python hindsight_search.py NET.net.xml 1005,1010 [BACK AFTER]
"""

import json
import math
import os
import sys
import time

from human_oracle.scripted import DriverConfig, ScriptedDriver
from iddqn_sumo.env import DrivingEnv

SEG = 5
BEAM = int(os.environ.get("BEAM", "24"))
ACTIONS = list(range(0, 33, int(os.environ.get("EVERY", "4"))))  # 9 of the 33 angles by default, 0 and 32 in

net = sys.argv[1]
seeds = [int(s) for s in sys.argv[2].split(",")]
back = int(sys.argv[3]) if len(sys.argv) > 3 else 80
after = int(sys.argv[4]) if len(sys.argv) > 4 else 30
env = DrivingEnv(net, preset="fast")
drv = ScriptedDriver.for_env(DriverConfig(control="plan"), env)


def scripted(seed):
    obs, info = env.reset(seed=seed)
    drv.reset(seed=seed)
    acts = []
    while True:
        a = drv.act(obs, info)
        acts.append(a)
        obs, _, term, trunc, info = env.step(a)
        if term or trunc:
            return acts, info


def replay_to(seed, acts, start):
    """The episode of ``seed`` again, with the scripted actions up to step ``start``; the info there."""
    _, info = env.reset(seed=seed)
    for a in acts[:start]:
        _, _, _, _, info = env.step(a)
    return info


def score(info):
    return info["route_progress_m"] - 2.0 * info["distance_to_route"]


def cell(info):
    x, y, yaw = info["ego_pose"]
    return (round(x / 0.5), round(y / 0.5), round(math.degrees(yaw) / 5.0))


for seed in seeds:
    t0 = time.time()
    acts, info = scripted(seed)
    outcome = "success" if info["success"] else (info["crash_kind"] or info["truncation_reason"])
    row = {"seed": seed, "scripted": outcome, "steps": len(acts)}
    if not info["crashed"]:
        print(json.dumps(row), flush=True)
        continue
    start = max(0, len(acts) - back)
    info = replay_to(seed, acts, start)  # before the snapshot: a tuple's items are evaluated in order
    beam = [(env.snapshot(), info, [])]
    end = len(acts) + after
    t, rollouts, alive_end = start, 0, False
    while beam and t < end:
        children = {}
        for snap, _, seq in beam:
            for a in ACTIONS:
                env.restore(snap)
                dead = done_ok = False
                for _ in range(SEG):
                    _, _, term, trunc, inf = env.step(a)
                    if inf["success"]:
                        done_ok = True
                        break
                    if term or trunc:
                        dead = True
                        break
                rollouts += 1
                if dead:
                    continue
                if done_ok:
                    alive_end = True
                    break
                key = cell(inf)
                if key not in children or score(inf) > score(children[key][1]):
                    if key in children:
                        env.discard(children[key][0])
                    children[key] = (env.snapshot(), inf, [*seq, a])
            if alive_end:
                break
        for snap, _, _ in beam:
            env.discard(snap)
        if alive_end:
            break
        ranked = sorted(children.values(), key=lambda c: -score(c[1]))
        for snap, _, _ in ranked[BEAM:]:
            env.discard(snap)
        beam = ranked[:BEAM]
        t += SEG
    alive_end = alive_end or bool(beam)
    row.update(
        crash_step=len(acts), search_from=start, search_to=end, rollouts=rollouts,
        verdict="avoidable" if alive_end else "unavoidable", died_at=None if alive_end else t,
        best_dist_m=round(beam[0][1]["distance_to_route"], 2) if beam else None, seconds=round(time.time() - t0),
    )  # fmt: skip
    best_seq = beam[0][2] if beam else []
    for snap, _, _ in beam:
        env.discard(snap)
    print(json.dumps(row), flush=True)
    if best_seq and os.environ.get("DUMP"):  # the surviving sequence against the scripted one, a line per 0.5 s
        import libsumo as ls

        for name, seq in (("scripted", acts[start:]), ("search", [a for a in best_seq for _ in range(SEG)])):
            replay_to(seed, acts, start)
            for k, a in enumerate(seq):
                _, _, term, trunc, inf = env.step(a)
                if k % SEG == 0 or term or trunc:
                    print(f"  {name} t={start + k} a={a} lane={ls.vehicle.getLaneID('ego')} "
                          f"v={inf['speed_kmh']:.0f} d={inf['distance_to_route']:.1f} {inf['crash_kind']}")  # fmt: skip
                if term or trunc:
                    break
env.close()
