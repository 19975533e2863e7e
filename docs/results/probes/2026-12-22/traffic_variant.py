"""District dev seeds with a traffic variant (debug only): A = the ego's SUMO type says it cannot brake;
B = background cars keep a 3 s gap to foes when they enter a priority road."""

import json
import sys
import time
from pathlib import Path

import iddqn_sumo.sim as sim
from human_oracle.scripted import DriverConfig, ScriptedDriver
from iddqn_sumo.env import DrivingEnv

variant, net, seeds = (
    sys.argv[1],
    sys.argv[2],
    [int(s) for s in sys.argv[3].split(",")] if "," in sys.argv[3] else range(*map(int, sys.argv[3].split(":"))),
)
orig_types, orig_add = sim.SumoSim._define_types, sim.SumoSim.add_background


def types(self):
    orig_types(self)
    if "A" in variant:
        s = self._sumo
        s.vehicletype.setEmergencyDecel(sim.EGO_TYPE, 0.2)
        s.vehicletype.setDecel(sim.EGO_TYPE, 0.1)
        s.vehicletype.setApparentDecel(sim.EGO_TYPE, 0.1)
    if "B" in variant:
        s = self._sumo
        s.vehicletype.setLength("bgj_t", sim.BG_LENGTH_M)
        s.vehicletype.setWidth("bgj_t", sim.BG_WIDTH_M)
        s.vehicletype.setMinGap("bgj_t", 2.5)
        s.vehicletype.setSpeedDeviation("bgj_t", 0.0)
        s.vehicletype.setImperfection("bgj_t", 0.0)


GAP = sys.argv[4] if len(sys.argv) > 4 else "3"
Path("/tmp/bgj.add.xml").write_text(f'<additional><vType id="bgj_t" jmTimegapMinor="{GAP}"/></additional>')
orig_args = sim.SumoSim._args


def args(self, seed):
    return orig_args(self, seed) + (["-a", "/tmp/bgj.add.xml"] if "B" in variant else [])


sim.SumoSim._args = args


def add(self, *a, **k):
    vid = orig_add(self, *a, **k)
    if "B" in variant:
        self._sumo.vehicle.setType(vid, "bgj_t")
        self._sumo.vehicle.setSpeedFactor(vid, a[3] if len(a) > 3 else k["speed_factor"])
    return vid


sim.SumoSim._define_types = types
sim.SumoSim.add_background = add
env = DrivingEnv(net, preset="fast")
drv = ScriptedDriver.for_env(DriverConfig(control="plan"), env)
res = []
t0 = time.time()
for seed in seeds:
    obs, info = env.reset(seed=seed)
    drv.reset(seed=seed)
    while True:
        obs, r, term, trunc, info = env.step(drv.act(obs, info))
        if term or trunc:
            break
    out = "success" if info["success"] else (info["crash_kind"] or info["truncation_reason"])
    res.append((seed, out))
    print(seed, out, f"{time.time() - t0:.0f}s", flush=True)
print(
    json.dumps(
        dict(
            variant=variant,
            n=len(res),
            success=sum(o == "success" for _, o in res),
            fails=[r for r in res if r[1] != "success"],
        )
    )
)
env.close()
