"""Starting and resuming runs: the config from preset, TOML and overrides, a new run folder, the method's trainer."""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from human_oracle import HumanPolicy
from human_oracle.takeover import check_human_source

from ..config import load_saved, merge, read_toml, save_toml
from ..errors import ConfigError
from ..feasibility import TurnLimits
from ..rundir import RunDir, load_checkpoint
from ..scenario import resolve
from .config import RL_METHODS, TrainConfig
from .demos import check_demos
from .imitation import ImitationTrainer
from .rl import Trainer


def resolve_config(
    preset: str = "fast", toml: Path | None = None, overrides: dict[str, Any] | None = None
) -> TrainConfig:
    """The preset, then the keys the TOML file sets over it, then ``overrides`` (the flags) over both."""
    cfg = TrainConfig.preset(preset)
    if toml is not None:
        tables = read_toml(toml)  # its own one line: missing, a folder, not TOML
        try:
            cfg = merge(cfg, tables)
        except ConfigError as e:
            raise ConfigError(f"config file {toml}: {e}") from None
    if overrides:
        cfg = merge(cfg, overrides)
    return cfg


def describe(cfg: TrainConfig, preset: str) -> str:
    """The one line a run prints before it starts: what it is about to do."""
    obs = cfg.env.obs
    return (
        f"training {cfg.method} on {cfg.scenario} for {cfg.total_steps} env steps, seed {cfg.seed}, preset {preset} "
        f"({obs.height_px} x {obs.width_px} px raster)"
    )


def make_trainer(
    cfg: TrainConfig, run_dir: Path, resume: bool = False, human: HumanPolicy | None = None
) -> Trainer | ImitationTrainer:
    """The trainer of the config's method: the env loop of Algorithm 1, or the imitation loop for bc/hg-dagger."""
    if cfg.method in RL_METHODS:
        return Trainer(cfg, run_dir, resume=resume, human=human)
    return ImitationTrainer(cfg, run_dir, resume=resume, human=human)


def new_run(cfg: TrainConfig, out: Path) -> Trainer | ImitationTrainer:
    """A Trainer in a new run folder under ``out``; if setting it up fails, the folders it created are removed."""
    if RunDir(out).is_run():
        raise ConfigError(f"--out {out} is a run folder; continue it with --resume {out}, or give the folder of runs")
    run = RunDir.new_name(out, cfg.scenario, cfg.method, cfg.seed).root
    created = next((p for p in (*reversed(run.parents), run) if not p.exists()), run)  # the top folder made here
    try:
        run.mkdir(parents=True)
    except OSError as e:
        raise ConfigError(f"cannot create a run folder in {out} ({e.strerror}); give a writable --out") from None
    try:
        save_toml(cfg, RunDir(run).config)
        trainer = make_trainer(cfg, run)
        try:  # a network whose roads are all too short fails here, not at the first reset inside run()
            limits = TurnLimits.from_config(cfg.env)
            trainer.env.scenario.sample_route(np.random.default_rng(cfg.seed), cfg.env.route_length_m, limits=limits)
        except BaseException:
            trainer.env.close()
            raise
        return trainer
    except BaseException:
        shutil.rmtree(created, ignore_errors=True)
        raise


def start(cfg: TrainConfig, out: Path) -> Trainer | ImitationTrainer:
    """Check what can be checked before creating anything, then :func:`new_run`."""
    check_human_source(cfg.takeover)  # a bad recording or no pygame: fail before a run folder is created
    resolve(cfg.scenario)  # unknown scenario: fail before creating anything
    if cfg.demos:
        check_demos(cfg.demos)
    return new_run(cfg, out)


def resume(run_dir: Path, steps: int | None = None, device: str | None = None) -> Trainer | ImitationTrainer:
    """The trainer of an existing run folder, continued from ``latest.pt`` (``steps``: a new total, not below the
    run's current step; ``device``: where to run now, which is not part of the experiment: a run started on a GPU
    continues on a CPU)."""
    paths = RunDir(run_dir)
    if not paths.is_run():
        raise ConfigError(f"{run_dir} is not a run folder (no config.toml); give the folder a run wrote")
    cfg = load_saved(TrainConfig, paths.config)
    if steps is not None:
        at = int(load_checkpoint(paths.latest)["step"])  # a missing or damaged checkpoint: the resume's own line
        if steps < at:
            raise ConfigError(
                f"--steps {steps} is below the env step {at} that {run_dir} has reached; give --steps {at} or "
                f"more, or leave it out to keep total_steps = {cfg.total_steps}"
            )
        cfg = replace(cfg, total_steps=steps)
    if device is not None:
        cfg = replace(cfg, device=device)
    trainer = make_trainer(cfg, run_dir, resume=True)
    if steps is not None:  # only once the resume has worked: a failed one changes nothing
        save_toml(cfg, paths.config)
    return trainer
