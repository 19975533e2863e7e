"""``python -m human_oracle.demonstrate SCENARIO --steps 15000 --out demos/``: record expert demonstrations.

The human source (the scripted driver for now) drives every step; each transition goes to ``OUT/store/`` in the
same chunk format as a training run's D_store (:mod:`iddqn_sumo.store`), with ``a_agent = a_human`` = the expert's
action and ``intervened`` true, so BC, HG-DAgger and DQfD read demonstrations and training data alike.
``OUT/config.toml`` holds the env config, ``OUT/driver.toml`` the driver's. The recording itself is the run
layer's :func:`~iddqn_sumo.runs.record_demonstrations` (runs that record their own demonstrations use it too).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from iddqn_sumo.cli import run_cli


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m human_oracle.demonstrate", description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="residential, coastal or the path of a SUMO .net.xml")
    p.add_argument("--steps", type=int, default=15_000, help="transitions to record (default 15000)")
    p.add_argument("--out", type=Path, required=True, help="output folder (must not exist or be empty)")
    p.add_argument("--preset", default="fast", choices=("paper", "fast", "tiny"), help="env preset")
    p.add_argument("--seed", type=int, default=0, help="seed of the first episode")
    p.add_argument("--skill", type=float, default=1.0, help="driver skill in [0, 1]")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def record(args: argparse.Namespace) -> int:
    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.config import EnvConfig, save_toml
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.errors import ConfigError
    from iddqn_sumo.runs import record_demonstrations

    if args.steps < 1:
        raise ValueError(f"--steps must be >= 1, got {args.steps}")
    out: Path = args.out
    if out.exists() and any(out.iterdir()):
        raise ConfigError(f"output folder {out} exists and is not empty; choose a new --out")
    cfg = EnvConfig.preset(args.preset)
    driver_cfg = DriverConfig(skill=args.skill, seed=args.seed)
    env = DrivingEnv(args.scenario, config=cfg)
    out.mkdir(parents=True, exist_ok=True)
    save_toml(cfg, out / "config.toml")
    save_toml(driver_cfg, out / "driver.toml")
    human = ScriptedDriver.for_env(driver_cfg, env)
    try:
        episodes, successes = record_demonstrations(env, human, out / "store", args.steps, args.seed,
                                                    progress=not args.no_progress)  # fmt: skip
    finally:
        env.close()
    print(f"recorded {args.steps} transitions in {episodes} episodes ({successes} successes) -> {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    return run_cli(make_parser(), record, argv)


if __name__ == "__main__":
    raise SystemExit(main())
