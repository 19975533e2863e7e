"""``python -m human_oracle.demonstrate SCENARIO --steps 15000 --out demos/``: record expert demonstrations.

The human source (the scripted driver for now) drives every step; each transition goes to ``OUT/store/`` in the
same chunk format as a training run's D_store (:mod:`iddqn_sumo.store`), with ``a_agent = a_human`` = the expert's
action and ``intervened`` true, so BC, HG-DAgger and DQfD read demonstrations and training data alike.
``OUT/config.toml`` holds the env config, ``OUT/driver.toml`` the driver's.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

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


def record_demonstrations(
    env: Any,
    human: Any,
    store_dir: Path,
    steps: int,
    seed: int,
    store_chunk: int = 1_000,
    progress: bool = True,
    stop: Any = None,
) -> tuple[int, int]:
    """Let ``human`` drive ``env`` for ``steps`` transitions into a store at ``store_dir``; (episodes, successes).

    Every transition has ``a_agent = a_human`` = the expert's action and ``intervened`` true. The last episode may
    stop unfinished at ``steps``. ``stop()``, checked every step, ends the recording early.
    """
    from tqdm import tqdm

    from iddqn_sumo.config import ObsConfig
    from iddqn_sumo.store import StoreWriter

    obs_cfg = env.cfg.obs
    store = StoreWriter(store_dir, (ObsConfig.channels_per_frame, obs_cfg.height_px, obs_cfg.width_px), store_chunk)
    bar = tqdm(total=steps, unit="step", disable=not progress, file=sys.stderr, mininterval=1.0, desc="demonstrations")
    episode, successes = 0, 0
    try:
        obs, info = env.reset(seed=seed)
        store.record_reset(episode, env, obs)
        human.reset()
        for n in range(1, steps + 1):
            if stop is not None and stop():
                break
            a = int(human.act(obs, info))
            obs, r, term, trunc, info = env.step(a)
            store.record_step(env, obs, r, term, trunc, info, episode=episode, env_step=n, a_agent=a, a_human=a,
                              intervened=True)  # fmt: skip
            bar.update(1)
            if term or trunc:
                successes += int(info["success"])
                if n < steps:
                    episode += 1
                    obs, info = env.reset()
                    store.record_reset(episode, env, obs)
                    human.reset()
                    bar.set_postfix(episodes=episode, successes=successes)
    finally:
        bar.close()
        store.close()
    return episode + 1, successes


def record(args: argparse.Namespace) -> int:
    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.config import EnvConfig, save_toml
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.errors import ConfigError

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
    human = ScriptedDriver(driver_cfg, ego=cfg.ego, obs=cfg.obs, step_length_s=cfg.sim.step_length_s)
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
