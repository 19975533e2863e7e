"""The foresight driver (``driver.foresight``, human_oracle/foresight.py) with its beam's limits changed (debug only;
docs/scenarios.md section 7, "A driver with foresight").

    python docs/results/probes/2026-12-22/foresight_variants.py VARIANT NET SEEDS

VARIANT is a comma-separated list of NAME=VALUE (or ``none``: the code as it is), each one of the module's constants:
  horizon=S   HORIZON_S (6.0)       how far ahead the traffic is forecast and the beam plans (s)
  trigger=M   TRIGGER_M (30.0)      the beam plans while a vehicle is this close (m)
  beam=N      BEAM (24)             states kept after each segment
  every=K     ANGLE_EVERY (4)       every K-th of the 33 actions is tried
  iters=N     ITERATIONS (2)        forecast-then-plan rounds per decision
  margin=F    MARGIN_SCALE (0.5)    share of the turn planner's clearance to obstacles
  dist=W      DIST_WEIGHT (2.0)     score = progress - W x distance to the route
  offroute=M  MAX_ROUTE_DIST_M (6)  states farther than this from the route are dropped (m)
NET: a scenario name or a .net.xml path. SEEDS: 1005,1010 or 1000:1060. Skill 1, fast preset, the probe's driver
(``sumo_scenarios.probe.run_probe`` with ``foresight=True``), one episode per line, then a JSON summary.
"""

import json
import sys
import time

import human_oracle.foresight as F
from iddqn_sumo.env import DrivingEnv
from sumo_scenarios.probe import PROBES, run_probe

NAMES = {
    "horizon": ("HORIZON_S", float),
    "trigger": ("TRIGGER_M", float),
    "beam": ("BEAM", int),
    "every": ("ANGLE_EVERY", int),
    "iters": ("ITERATIONS", int),
    "margin": ("MARGIN_SCALE", float),
    "dist": ("DIST_WEIGHT", float),
    "offroute": ("MAX_ROUTE_DIST_M", float),
}

variant, net, spec = sys.argv[1], sys.argv[2], sys.argv[3]
seeds = [int(s) for s in spec.split(",")] if ":" not in spec else list(range(*map(int, spec.split(":"))))
for kv in variant.split(","):
    if "=" in kv:
        k, v = kv.split("=")
        name, kind = NAMES[k]
        setattr(F, name, kind(v))
skill1 = next(p for p in PROBES if p.name == "skill1")
env = DrivingEnv(net, preset="fast")
t0 = time.time()
fails = []
try:
    for s in seeds:
        row = run_probe(env, skill1, [s], foresight=True)
        out = row["per_episode"][0]["outcome"]
        if out != "success":
            fails.append([s, out])
        print(s, out, f"{time.time() - t0:.0f}s", flush=True)
finally:
    env.close()
print(json.dumps({"variant": variant, "net": net, "n": len(seeds), "success": len(seeds) - len(fails), "fails": fails}))
