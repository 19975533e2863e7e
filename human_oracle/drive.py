"""``python -m human_oracle.drive SCENARIO --episodes 3 --out drive.mp4``: watch the scripted driver drive.

Writes the colour bird's-eye view as ``.mp4`` (H.264, with a GIF beside it: the same formats as
``python -m iddqn_sumo.evaluate --video``, through :mod:`iddqn_sumo.video`), as ``.gif`` only, or, for an output
ending in ``.png``, a PNG strip with one frame every ``--strip-every`` steps. Prints one line per episode.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import numpy as np

from iddqn_sumo.cli import run_cli


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m human_oracle.drive", description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="residential, coastal, or the path of a SUMO .net.xml")
    p.add_argument("--episodes", type=int, default=3, help="episodes to drive (default 3)")
    p.add_argument(
        "--out", type=Path, default=Path("drive.mp4"),
        help="video to write: .mp4 (H.264, plus a .gif beside it), .gif, or .png (a strip of frames)",
    )  # fmt: skip
    p.add_argument("--preset", default="fast", choices=("paper", "fast", "tiny"), help="env preset")
    p.add_argument("--config", type=Path, default=None, help="env config TOML (overrides --preset)")
    p.add_argument("--seed", type=int, default=0, help="seed of the first episode")
    p.add_argument("--skill", type=float, default=1.0, help="driver skill in [0, 1] (1 = best)")
    p.add_argument("--control", choices=("plan", "pursuit", "search"), default="plan",
                   help="the driver's steering (DriverConfig.control; default plan)")  # fmt: skip
    p.add_argument("--max-steps", type=int, default=None, help="truncate episodes after this many steps")
    p.add_argument("--strip-every", type=int, default=40, help="steps between frames of a PNG strip")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def _writers(out: Path, size: int, fps: float) -> list:
    """H.264 MP4 plus a GIF beside it for ``.mp4``, a GIF for ``.gif``, none for a ``.png`` strip."""
    from iddqn_sumo.errors import ConfigError
    from iddqn_sumo.video import VideoWriter

    suffix = out.suffix.lower()
    gif_scale = min(1.0, 256 / size)
    if suffix == ".mp4":
        return [VideoWriter(out, fps), VideoWriter(out.with_suffix(".gif"), fps, 2, gif_scale)]
    if suffix == ".gif":
        return [VideoWriter(out, fps, 2, gif_scale)]
    if suffix == ".png":
        return []
    raise ConfigError(f"--out {out}: unknown format {out.suffix!r}; use .mp4, .gif or .png")


def _write_strip(out: Path, strip: list[np.ndarray]) -> None:
    """The frames as a PNG, 8 to a row (atomically)."""
    import cv2

    from iddqn_sumo.config import atomic_write_bytes

    rows = [np.concatenate(strip[i : i + 8] + [np.zeros_like(strip[0])] * (8 - len(strip[i : i + 8])), axis=1)
            for i in range(0, len(strip), 8)]  # fmt: skip
    _, png = cv2.imencode(".png", cv2.cvtColor(np.concatenate(rows, axis=0), cv2.COLOR_RGB2BGR))
    atomic_write_bytes(out, png.tobytes())


def _episode(env: Any, driver: Any, seed: int, label: str, on_frame: Any) -> dict[str, Any]:
    """One scripted episode; every rendered frame goes to ``on_frame(frame, info, ended)``; the last info."""
    from tqdm import tqdm

    obs, info = env.reset(seed=seed)
    driver.reset()
    # no progress bar off a terminal: no flood of \r updates in logs
    bar = tqdm(desc=label, unit="step", leave=False, file=sys.stderr, mininterval=1.0, disable=not sys.stderr.isatty())
    while True:
        obs, _, term, trunc, info = env.step(driver.act(obs, info))
        frame = env.render()
        assert frame is not None
        on_frame(frame, info, term or trunc)
        bar.update(1)
        bar.set_postfix(ret=f"{info['episode_return']:.0f}", refresh=False)
        if term or trunc:
            bar.close()
            return info


def drive(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from human_oracle.scripted import DriverConfig, ScriptedDriver
    from iddqn_sumo.config import EnvConfig, load_toml
    from iddqn_sumo.env import DrivingEnv
    from iddqn_sumo.runfiles import check_writable

    if args.episodes < 1:
        raise ValueError(f"--episodes must be >= 1, got {args.episodes}")
    check_writable(args.out.parent, "--out")  # before any episode is driven
    cfg = load_toml(EnvConfig, args.config) if args.config is not None else EnvConfig.preset(args.preset)
    if args.max_steps is not None:
        cfg = replace(cfg, max_episode_steps=args.max_steps)
    env = DrivingEnv(args.scenario, config=cfg, render_mode="rgb_array")
    driver = ScriptedDriver.for_env(DriverConfig(skill=args.skill, seed=args.seed, control=args.control), env)
    out: Path = args.out
    out.parent.mkdir(parents=True, exist_ok=True)
    writers = _writers(out, cfg.obs.render_px, env.metadata["render_fps"])
    strip: list[np.ndarray] = []

    def on_frame(frame: np.ndarray, info: dict[str, Any], ended: bool) -> None:
        for w in writers:
            w.write(frame)
        if not writers and (info["step"] % args.strip_every == 0 or ended):
            strip.append(frame[::2, ::2])

    try:
        for ep in range(args.episodes):
            info = _episode(env, driver, args.seed + ep, f"episode {ep + 1}/{args.episodes}", on_frame)
            outcome = "success" if info["success"] else (info["crash_kind"] or info["truncation_reason"])
            print(
                f"episode {ep + 1}: {outcome} after {info['step']} steps, return {info['episode_return']:.1f}, "
                f"light {info['light']}"
            )
    except BaseException:
        for w in writers:
            w.abort()
        raise
    finally:
        env.close()
    for w in writers:
        print(f"wrote {w.close()}")
    if not writers:
        _write_strip(out, strip)
        print(f"wrote {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = make_parser()
    return run_cli(parser, drive, argv)


if __name__ == "__main__":
    raise SystemExit(main())
