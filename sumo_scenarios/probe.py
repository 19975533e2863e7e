"""Learner-free probes of a scenario's difficulty: fixed drivers, seeded episodes, success and crash rates.

python -m sumo_scenarios probe [NAME|NET ...] [--episodes 20] [--preset fast] [--out probe.json]

The probes are the scripted driver of :mod:`human_oracle.scripted` at skill 1, 0.75 and 0.5 (reaction delay and
steering noise grow as the skill falls; its steering is ``--control``, default the driver's default 'plan'), and a
lane keeper: pure pursuit on the route with no obstacle handling and no planned turns (``avoid = False``,
``control = 'pursuit'``, skill 1). Episode ``i`` of every probe uses env seed ``seed_base + i`` and the
driver's noise is seeded with the same number, so each probe sees the same traffic, animals and light on a
scenario and a rerun gives the same table.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

PROBE_SEED_BASE = 0
"""Seeds of the probe episodes start here (the driver acceptance tests use 0-19 as well)."""


DEFAULT_CONTROL = "plan"
"""The scripted driver's default steering (``DriverConfig().control``, tested equal)."""


@dataclass(frozen=True)
class Probe:
    name: str
    skill: float
    avoid: bool = True
    control: str | None = None
    """Steering this probe always uses; ``None``: the one the probe run asks for."""


PROBES: tuple[Probe, ...] = (
    Probe("skill1", 1.0),
    Probe("skill0.75", 0.75),
    Probe("skill0.5", 0.5),
    Probe("lanekeep", 1.0, avoid=False, control="pursuit"),  # a lane keeper: no obstacles and no planned turns
)


def run_probe(
    env: Any, probe: Probe, seeds: Sequence[int], control: str = DEFAULT_CONTROL, foresight: bool = False
) -> dict[str, Any]:
    """Drive ``probe`` on an open env for the given seeds; its success and crash rates and outcomes. ``control``
    is the driver's steering (``DriverConfig.control``: 'plan', 'pursuit' or 'search'), unless the probe fixes its
    own (the lane keeper); ``foresight``: ``DriverConfig.foresight``."""
    from human_oracle.scripted import DriverConfig, ScriptedDriver

    cfg = DriverConfig(skill=probe.skill, avoid=probe.avoid, control=probe.control or control, foresight=foresight)
    driver = ScriptedDriver.for_env(cfg, env)
    outcomes: list[str] = []
    returns: list[float] = []
    for seed in seeds:
        obs, info = env.reset(seed=seed)
        driver.reset(seed=seed)
        while True:
            obs, _, term, trunc, info = env.step(driver.act(obs, info))
            if term or trunc:
                break
        returns.append(float(info["episode_return"]))
        outcomes.append("success" if info["success"] else (info["crash_kind"] or info["truncation_reason"]))
    n = len(seeds)
    counts = Counter(outcomes)
    crashes = sum(v for k, v in counts.items() if k in ("vehicle", "parked_car", "animal", "offroad"))
    return {
        "probe": probe.name,
        "episodes": n,
        "success_rate": counts["success"] / n,
        "crash_rate": crashes / n,
        "return_mean": sum(returns) / n,
        "outcomes": dict(sorted(counts.items())),
        "control": probe.control or control,
        **({"foresight": True} if foresight else {}),
        "per_episode": [
            {"seed": int(s), "outcome": o, "return": r} for s, o, r in zip(seeds, outcomes, returns, strict=True)
        ],
    }


def probe_scenario(
    scenario: str,
    episodes: int,
    preset: str = "fast",
    probes: Sequence[Probe] = PROBES,
    seed_base: int = 0,
    control: str = DEFAULT_CONTROL,
    foresight: bool = False,
) -> list[dict[str, Any]]:
    """Every probe on one scenario (one env, closed afterwards)."""
    from iddqn_sumo.env import DrivingEnv

    env = DrivingEnv(scenario, preset=preset)
    seeds = [seed_base + i for i in range(episodes)]
    try:
        return [{"scenario": env.scenario.spec.name, **run_probe(env, p, seeds, control, foresight)} for p in probes]
    finally:
        env.close()


def markdown_table(rows: Sequence[dict[str, Any]]) -> str:
    """Success / crash rates per scenario (rows) and probe (columns)."""
    names = [p.name for p in PROBES if any(r["probe"] == p.name for r in rows)]
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    by = {(r["scenario"], r["probe"]): r for r in rows}
    head = "| scenario | " + " | ".join(f"{n} success / crash" for n in names) + " |"
    lines = [head, "|---" * (len(names) + 1) + "|"]
    for s in scenarios:
        cells = []
        for n in names:
            r = by.get((s, n))
            cells.append(f"{r['success_rate']:.0%} / {r['crash_rate']:.0%}" if r else "-")
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    eps = sorted({r["episodes"] for r in rows})
    lines.append("")
    lines.append(f"Episodes per cell: {', '.join(map(str, eps))}. Outcomes:")
    for r in rows:
        lines.append(f"- {r['scenario']} {r['probe']}: {r['outcomes']}")
    return "\n".join(lines)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenarios", nargs="*", metavar="NAME|NET", help="scenario names or .net.xml paths (default: all)")
    p.add_argument("--episodes", type=int, default=20, help="seeded episodes per probe (default 20)")
    p.add_argument("--preset", default="fast", help="env preset (default fast)")
    p.add_argument("--probes", default=",".join(p.name for p in PROBES), help="comma-separated probe names")
    p.add_argument("--seed-base", type=int, default=PROBE_SEED_BASE, help="seed of the first episode (default 0)")
    p.add_argument("--out", type=Path, help="also write the rows as JSON to this file")
    p.add_argument(
        "--control",
        choices=("plan", "pursuit", "search"),
        default=DEFAULT_CONTROL,
        help=f"the driver's steering (default {DEFAULT_CONTROL}; the lane keeper always steers 'pursuit')",
    )
    p.add_argument(
        "--foresight",
        action="store_true",
        help="the driver plans among vehicles with the simulation's forecast of them (driver.foresight; 'plan' only)",
    )


def run(args: argparse.Namespace) -> int:
    import sumo_scenarios
    from iddqn_sumo.config import atomic_write_text

    if args.episodes < 1:
        print("error: --episodes must be >= 1", file=sys.stderr)
        return 2
    known = {p.name: p for p in PROBES}
    wanted = [s.strip() for s in args.probes.split(",") if s.strip()]
    bad = [w for w in wanted if w not in known]
    if bad:
        print(f"error: unknown probe(s) {', '.join(bad)}; known: {', '.join(known)}", file=sys.stderr)
        return 2
    names = list(dict.fromkeys(args.scenarios)) or list(sumo_scenarios.SCENARIOS)
    rows: list[dict[str, Any]] = []
    for name in names:
        probes = [known[w] for w in wanted]
        rows += probe_scenario(name, args.episodes, args.preset, probes, args.seed_base, args.control, args.foresight)
        if args.out:
            atomic_write_text(args.out, json.dumps(rows, indent=1) + "\n")
        print(f"probed {name}", file=sys.stderr, flush=True)
    print(markdown_table(rows))
    return 0
