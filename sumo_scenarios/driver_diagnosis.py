"""Was an off-road crash of the scripted driver avoidable? (issue 16; docs/scenarios.md, section 7)

    python -m sumo_scenarios.driver_diagnosis NET [--control pursuit] [--episodes 10] [--seed-base 1000]

Drives seeded skill-1 episodes with the scripted driver and, for every off-road crash, asks the route sampler's
feasibility search (:func:`iddqn_sumo.feasibility.plan_path`, the car's body checked on the crash test's own mask)
whether a way along the next 45 m of route still existed from the car's real state 1, 2 and 3 s before the crash,
once with the centre of gravity kept within 3.5 m of the route (about a lane over) and once within the lane's own
0.7 m. "Yes" from 1 s before means the turn was drivable and the steering is at fault; "no" from 3 s before means the
car was doomed earlier or the turn is too tight. For every crash into a vehicle it describes the other car at the
crash: where it was (ego frame), its heading against the ego's, both speeds and how much it had turned in the last
second (a car circling a roundabout or turning out of a side street, against one that keeps its lane). One JSON
line per episode; use dev seeds, not the report seeds.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import deque
from typing import Any

import numpy as np

LOOK_BACK_S = (1.0, 2.0, 3.0)
"""Seconds before the crash from which the search starts."""
AHEAD_M = 45.0
"""Route searched ahead of the car's place at that time (m)."""
TURN_BACK_S = 1.0
"""How far back the other car's heading is compared at a vehicle crash (s)."""
MATCH_M = 2.0
MATCH_SHARE = 0.3
"""The other car then is the vehicle nearest to where it would have been at its crash velocity, within MATCH_M (m)
plus MATCH_SHARE of the distance it covers in that time (it may have turned, braked or pulled away meanwhile)."""


def diagnose(net: str, control: str, seeds: range, preset: str = "fast") -> list[dict[str, Any]]:
    """One row per episode: its outcome and, for off-road crashes, whether a way existed from each look-back."""
    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.feasibility import TurnLimits, plan_path
    from iddqn_sumo.scenario import WAYPOINT_SPACING_M

    env = DrivingEnv(net, preset=preset)
    lim = TurnLimits.from_config(env.cfg)
    dt = env.cfg.sim.step_length_s
    driver = ScriptedDriver.for_env(DriverConfig(control=control), env)
    rows = []
    try:
        for seed in seeds:
            obs, info = env.reset(seed=seed)
            driver.reset(seed=seed)
            past: deque[tuple[tuple[float, ...], int]] = deque(maxlen=int(round(max(LOOK_BACK_S) / dt)) + 1)
            turn_steps = int(round(TURN_BACK_S / dt))
            seen: deque[tuple[tuple[float, float, float], np.ndarray]] = deque(maxlen=turn_steps + 1)
            route = env.route
            assert route is not None
            waypoints = route.waypoints
            while True:
                e = env.ego
                assert e is not None
                index = int(np.argmin(np.hypot(waypoints[:, 0] - e.x, waypoints[:, 1] - e.y)))
                past.append(((e.x, e.y, e.yaw, e.speed, e.steer), index))
                obs, _, term, trunc, info = env.step(driver.act(obs, info))
                seen.append((tuple(float(v) for v in info["ego_pose"]), np.asarray(info["obstacles"], np.float64)))
                if term or trunc:
                    break
            row: dict[str, Any] = {"seed": seed, "outcome": "success" if info["success"] else
                                   (info["crash_kind"] or info["truncation_reason"])}  # fmt: skip
            if row["outcome"] == "offroad":
                for back in LOOK_BACK_S:
                    k = int(round(back / dt))
                    if len(past) < k:
                        continue
                    state, index = past[-k]
                    path = waypoints[max(index - 4, 0) : index + int(AHEAD_M / WAYPOINT_SPACING_M)]
                    row[f"way_{back:g}s_before"] = {
                        f"within_{lateral:g}m": plan_path(path, state, lim, env.on_road, lateral_m=lateral) is not None
                        for lateral in (3.5, lim.corridor_m(3.2))
                    }
                t = route.tangents
                i = past[-1][1]
                a, b = t[max(i - 60, 0)], t[min(i + 60, len(t) - 1)]
                turn = math.degrees(math.atan2(b[1], b[0]) - math.atan2(a[1], a[0]))
                row["route_turn_deg_around_crash"] = round(float((turn + 180) % 360 - 180))
            if row["outcome"] == "vehicle" and len(seen) > turn_steps:
                row["other_vehicle"] = _other_vehicle(seen[-1], seen[0], turn_steps * dt, float(info["speed_kmh"]))
            rows.append(row)
    finally:
        env.close()
    return rows


def _other_vehicle(
    now: tuple[tuple[float, float, float], np.ndarray],
    then: tuple[tuple[float, float, float], np.ndarray],
    back_s: float,
    ego_kmh: float,
) -> dict[str, Any]:
    """The nearest vehicle at a crash (``info['obstacles']`` rows with the ego's world pose, now and ``back_s``
    earlier): its ego-frame place (m), heading against the ego's (deg), speed (km/h) and turn over ``back_s`` (deg;
    None where it cannot be matched then); empty where no vehicle is in the table."""
    from iddqn_sumo.geometry import local_to_world

    (pose, table), (pose0, table0) = now, then
    veh = table[table[:, 7] == 1]
    if not len(veh):
        return {}
    o = veh[int(np.argmin(np.hypot(veh[:, 0], veh[:, 1])))]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    w = local_to_world(o[None, 0:2], *pose)[0]
    guess = w - back_s * np.array([o[3] * c - o[4] * s, o[3] * s + o[4] * c])  # carried back at its velocity
    veh0 = table0[table0[:, 7] == 1]
    turned = None
    if len(veh0):
        w0 = local_to_world(veh0[:, 0:2], *pose0)
        d = np.hypot(w0[:, 0] - guess[0], w0[:, 1] - guess[1])
        j = int(np.argmin(d))
        if d[j] <= MATCH_M + MATCH_SHARE * math.hypot(o[3], o[4]) * back_s:
            turned = round(math.degrees(math.remainder(o[2] + pose[2] - veh0[j, 2] - pose0[2], math.tau)))
    return {"x_m": round(float(o[0]), 1), "y_m": round(float(o[1]), 1),
            "heading_deg": round(math.degrees(float(o[2]))), "speed_kmh": round(math.hypot(o[3], o[4]) * 3.6),
            "ego_speed_kmh": round(ego_kmh), f"turned_deg_last_{back_s:g}s": turned}  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sumo_scenarios.driver_diagnosis", description=__doc__.split("\n")[0])
    p.add_argument("net", help="scenario name or .net.xml path")
    p.add_argument(
        "--control",
        choices=("pursuit", "plan", "search"),
        default="pursuit",
        help="the steering to diagnose (default pursuit, whose off-road crashes this tool was built for)",
    )
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seed-base", type=int, default=1000, help="first seed (default 1000: dev seeds)")
    args = p.parse_args(argv)
    if args.episodes < 1:
        print("error: --episodes must be >= 1", file=sys.stderr)
        return 2
    for row in diagnose(args.net, args.control, range(args.seed_base, args.seed_base + args.episodes)):
        print(json.dumps(row), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
