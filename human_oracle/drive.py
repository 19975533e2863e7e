"""``python -m human_oracle.drive SCENARIO --episodes 3 --out drive.mp4``: watch the scripted driver drive.

Writes an MP4 of the colour bird's-eye view (OpenCV's mp4v writer), or, when no video writer is available or the
output ends in ``.png``, a PNG strip with one frame every ``--strip-every`` steps. Prints one line per episode.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from iddqn_sumo.cli import run_cli


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m human_oracle.drive", description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="residential, coastal, or the path of a SUMO .net.xml")
    p.add_argument("--episodes", type=int, default=3, help="episodes to drive (default 3)")
    p.add_argument("--out", type=Path, default=Path("drive.mp4"), help="video (.mp4) or strip (.png) to write")
    p.add_argument("--preset", default="fast", choices=("paper", "fast", "tiny"), help="env preset")
    p.add_argument("--config", type=Path, default=None, help="env config TOML (overrides --preset)")
    p.add_argument("--seed", type=int, default=0, help="seed of the first episode")
    p.add_argument("--skill", type=float, default=1.0, help="driver skill in [0, 1] (1 = best)")
    p.add_argument("--max-steps", type=int, default=None, help="truncate episodes after this many steps")
    p.add_argument("--strip-every", type=int, default=40, help="steps between frames of a PNG strip")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def _writer(out: Path, size: int, fps: int):  # noqa: ANN202 - cv2 type
    import cv2

    if out.suffix.lower() != ".mp4":
        return None
    w = cv2.VideoWriter(str(out), cv2.VideoWriter_fourcc(*"mp4v"), fps, (size, size))
    return w if w.isOpened() else None


def drive(args: argparse.Namespace) -> int:
    from dataclasses import replace

    import cv2
    from tqdm import tqdm

    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.config import EnvConfig, load_toml
    from iddqn_sumo.env import DrivingEnv

    if args.episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {args.episodes}")
    cfg = load_toml(EnvConfig, args.config) if args.config is not None else EnvConfig.preset(args.preset)
    if args.max_steps is not None:
        cfg = replace(cfg, max_episode_steps=args.max_steps)
    env = DrivingEnv(args.scenario, config=cfg, render_mode="rgb_array")
    driver = ScriptedDriver(DriverConfig(skill=args.skill, seed=args.seed), ego=cfg.ego, obs=cfg.obs)
    out: Path = args.out
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.stem}.partial{out.suffix}")
    writer = _writer(tmp, cfg.obs.render_px, env.metadata["render_fps"])
    strip: list[np.ndarray] = []
    try:
        for ep in range(args.episodes):
            obs, info = env.reset(seed=args.seed + ep)
            driver.reset()
            bar = tqdm(
                desc=f"episode {ep + 1}/{args.episodes}",
                unit="step",
                leave=False,
                file=sys.stderr,
                mininterval=1.0,
            )
            while True:
                obs, _, term, trunc, info = env.step(driver.act(obs, info))
                frame = env.render()
                assert frame is not None
                if writer is not None:
                    writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
                elif info["step"] % args.strip_every == 0 or term or trunc:
                    strip.append(frame[::2, ::2])
                bar.update(1)
                bar.set_postfix(ret=f"{info['episode_return']:.0f}")
                if term or trunc:
                    break
            bar.close()
            outcome = "success" if info["success"] else (info["crash_kind"] or info["truncation_reason"])
            print(
                f"episode {ep + 1}: {outcome} after {info['step']} steps, return {info['episode_return']:.1f}, "
                f"light {info['light']}"
            )
    finally:
        env.close()
        if writer is not None:
            writer.release()
    if writer is None:
        if out.suffix.lower() == ".mp4":
            out = out.with_suffix(".png")
            print("no MP4 writer available: writing a PNG strip instead", file=sys.stderr)
        rows = [np.concatenate(strip[i : i + 8] + [np.zeros_like(strip[0])] * (8 - len(strip[i : i + 8])), axis=1)
                for i in range(0, len(strip), 8)]  # fmt: skip
        cv2.imwrite(str(tmp.with_suffix(".png")), cv2.cvtColor(np.concatenate(rows, axis=0), cv2.COLOR_RGB2BGR))
        tmp = tmp.with_suffix(".png")
    tmp.replace(out)
    print(f"wrote {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = make_parser()
    return run_cli(parser, drive, argv)


if __name__ == "__main__":
    raise SystemExit(main())
