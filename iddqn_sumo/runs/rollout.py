"""Greedy episodes of a trained policy: the core that ``python -m iddqn_sumo.evaluate`` and the periodic greedy
evaluation during training (:mod:`iddqn_sumo.runs.greedy_eval`) share.

Episode i of an evaluation is seeded with ``seed_base + i`` (:data:`EVAL_SEED_BASE` by default, apart from the
training seeds), so a result does not depend on how episodes are split over processes. libsumo holds one
simulation per process, so a worker that needs its own env runs in its own (spawned) process.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

EVAL_SEED_BASE = 1_000_000
"""Evaluation episodes use seeds from here on, apart from the training seeds."""
FIELDS = ("episode", "seed", "return", "length", "success", "crashed", "crash_kind", "truncation_reason")
"""Columns of an evaluation's ``episodes.csv``."""


def action_scores(agent: Any, obs: dict[str, np.ndarray]) -> tuple[np.ndarray | None, str]:
    """The greedy policy's score of every action, for the video overlay: Q1 (iDDQN / DDQN), Q (DQfD) or the
    policy's probabilities (BC / HG-DAgger), from the agent's own ``action_scores``; (None, '') for an agent
    without one."""
    scores = getattr(agent, "action_scores", None)
    return scores(obs) if scores is not None else (None, "")


def run_episode(env: Any, agent: Any, seed: int, writers: list[Any] | None = None) -> dict[str, Any]:
    """One greedy episode; with ``writers``, every step's colour view with the overlay goes to each of them."""
    from ..dynamics import action_to_steer_deg
    from ..video import with_overlay

    obs, info = env.reset(seed=seed)
    ret, length = 0.0, 0
    while True:
        action = agent.greedy(obs)
        if writers:
            scores, name = action_scores(agent, obs)
            frame = with_overlay(env.render(), action, action_to_steer_deg(action, env.cfg.ego), ret, scores, name)
            for w in writers:
                w.write(frame)
        obs, r, term, trunc, info = env.step(action)
        ret += r
        length += 1
        if term or trunc:
            break
    return {"seed": seed, "return": ret, "length": length, "success": int(info["success"]),
            "crashed": int(info["crashed"]), "crash_kind": info["crash_kind"],
            "truncation_reason": info["truncation_reason"]}  # fmt: skip


def load_run_agent(run_dir: str | Path, checkpoint: str) -> tuple[Any, Any]:
    """``(TrainConfig, agent)`` of a run folder, the agent's weights from ``checkpoints/{checkpoint}``; one torch
    thread (a worker process beside others)."""
    import torch

    from ..agents import build_agent
    from ..config import load_saved
    from ..rundir import RunDir
    from .config import TrainConfig

    torch.set_num_threads(1)
    paths = RunDir(Path(run_dir))
    cfg = load_saved(TrainConfig, paths.config)
    agent = build_agent(cfg)
    paths.load_into(agent, checkpoint, f"checkpoint {checkpoint} of {run_dir} does not fit the run config",
                    "evaluate a checkpoint written by this run")  # fmt: skip
    return cfg, agent


def checkpoint_episodes(run_dir: str, checkpoint: str, scenario: str, seeds: list[int]) -> list[dict[str, Any]]:
    """Worker (its own process: its own SUMO): greedy episodes of ``checkpoints/{checkpoint}`` of ``run_dir`` on
    ``scenario``, one per seed, with the run's own config."""
    from ..env import DrivingEnv

    cfg, agent = load_run_agent(run_dir, checkpoint)
    env = DrivingEnv(scenario, config=cfg.env)
    try:
        return [run_episode(env, agent, s) for s in seeds]
    finally:
        env.close()


def summarise(returns: np.ndarray, success: np.ndarray, crashed: np.ndarray) -> dict[str, float]:
    """Mean and (population) standard deviation of the returns, success and crash rates."""
    return {
        "episodes": int(len(returns)),
        "return_mean": float(np.mean(returns)),
        "return_std": float(np.std(returns)),
        "success_rate": float(np.mean(success)),
        "crash_rate": float(np.mean(crashed)),
    }
