"""Training of the imitation baselines, behavioural cloning (``bc``) and HG-DAgger (``hg-dagger``).

Same run folder as the RL methods (``config.toml``, ``metrics/episodes.csv``, ``checkpoints/``, ``tb/``,
``store/``), plus ``metrics/iterations.csv`` (one row per fit: iteration, aggregate size, takeovers, expert and
novice steps, epochs, held-out loss and accuracy) and ``demos/`` (the demonstrations, unless ``--demos`` names a
folder recorded by ``python -m human_oracle.demonstrate``).

* ``bc``: fit on the demonstrations (:meth:`~iddqn_sumo.agents.bc.BCAgent.fit`), then drive
  ``rollout_episodes`` greedy episodes, which give its points on the learning curve;
* ``hg-dagger``: iteration 0 is that BC fit; iterations 1..K let the novice drive with the expert gated in
  (:func:`~iddqn_sumo.agents.hg_dagger.run_iteration`), aggregate the takeover segments from D_store and refit.

Every env step goes to D_store (``a_agent`` = the novice's action, ``a_human`` = the expert's where it drove,
``intervened`` = expert in control) and every finished episode to ``episodes.csv``; ``env_step`` counts the env
steps this run drove and ``data_steps`` the labelled transitions the policy was trained on (the paper's x-axis
for BC and HG-DAgger: 15k demonstrations, 21k after 4 iterations). A checkpoint follows every fit; ``--resume``
continues after the last completed fit, dropping the store records of an unfinished iteration.
"""

from __future__ import annotations

import csv
import signal
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from human_oracle.gate import RiskGate
from human_oracle.takeover import make_human

from .agents import build_agent
from .agents.bc import BCAgent
from .agents.hg_dagger import IterationStats, run_iteration, takeover_indices
from .config import ObsConfig
from .dataset import Aggregate, StoreDataset
from .env import DrivingEnv
from .runfiles import remove_partial_files
from .store import StoreWriter, chunk_paths, read_store, truncate_after
from .train import (
    EPISODE_FIELDS,
    TIMING_FIELDS,
    TrainConfig,
    _csv_append,
    _csv_truncate,
    ensure_demonstrations,
    load_resume_state,
    save_checkpoint,
)  # fmt: skip

ITERATION_FIELDS = (
    "iteration", "env_step", "data_steps", "aggregate_size", "takeovers", "expert_steps", "novice_steps",
    "episodes", "epochs", "best_epoch", "val_loss", "val_accuracy",
)  # fmt: skip


class ImitationTrainer:
    """Runs bc or hg-dagger for one run folder (same interface as :class:`~iddqn_sumo.train.Trainer`)."""

    def __init__(self, cfg: TrainConfig, run_dir: Path, resume: bool = False, human: Any | None = None) -> None:
        if cfg.method not in ("bc", "hg-dagger"):
            raise ValueError(f"ImitationTrainer trains bc and hg-dagger, not {cfg.method!r}")
        self.cfg = cfg
        self.dir = run_dir
        for sub in ("metrics", "checkpoints", "store"):
            (run_dir / sub).mkdir(parents=True, exist_ok=True)
        self.env = DrivingEnv(cfg.scenario, config=cfg.env)
        obs = cfg.env.obs
        self.frame_shape = (ObsConfig.channels_per_frame, obs.height_px, obs.width_px)
        torch.manual_seed(cfg.seed)
        self.agent: BCAgent = build_agent(cfg)
        self.human = human or make_human(cfg.takeover, cfg.driver, self.env)
        self.gate = RiskGate(cfg.hg_dagger.gate)
        self.rng = np.random.default_rng(np.random.SeedSequence(cfg.seed).spawn(3)[2])
        self.step = 0
        self.episode = 0
        self.iteration = -1  # the last completed fit (0 = BC on the demonstrations)
        self.human_steps_total = 0
        self.data_steps = 0
        self.demos: StoreDataset | None = None
        self.rollouts_done = False
        self.sumo_faults = 0
        """SUMO failures survived (the env restarted SUMO and truncated the episode)."""
        self._stop = False
        if resume:
            try:
                self._resume()
            except BaseException:
                self.env.close()  # libsumo holds one simulation per process: release it for the caller
                raise
        self.store = StoreWriter(run_dir / "store", self.frame_shape, cfg.store_chunk)

    # checkpoints ------------------------------------------------------------------------------------------------

    def state(self) -> dict[str, Any]:
        return {
            "agent": self.agent.state_dict(),
            "step": int(self.step),
            "episode": int(self.episode),
            "iteration": int(self.iteration),
            "human_steps_total": int(self.human_steps_total),
            "data_steps": int(self.data_steps),
            "takeovers": int(self.gate.takeovers),
            "rollouts_done": bool(self.rollouts_done),
            "sumo_faults": int(self.sumo_faults),
            "rng": self.rng.bit_generator.state,
            "env_rng": self.env.np_random.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
        }

    def checkpoint(self, per_iteration: bool = True) -> None:
        self.store.flush()
        save_checkpoint(self.dir / "checkpoints" / "latest.pt", self.state())
        if per_iteration:
            save_checkpoint(self.dir / "checkpoints" / f"iteration_{self.iteration:02d}.pt", self.state())

    def _resume(self) -> None:
        state = load_resume_state(self.dir, self.agent)
        self.step = int(state["step"])
        self.episode = int(state["episode"])
        self.iteration = int(state["iteration"])
        self.human_steps_total = int(state["human_steps_total"])
        self.data_steps = int(state["data_steps"])
        self.gate.takeovers = int(state["takeovers"])
        self.rng.bit_generator.state = state["rng"]
        self.env.np_random.bit_generator.state = state["env_rng"]
        torch.set_rng_state(state["torch_rng"])
        truncate_after(self.dir / "store", self.step)
        if chunk_paths(self.dir / "store"):
            data = read_store(self.dir / "store")
            self.episode = max(self.episode, int(data["episode"].max(initial=-1)) + 1)
        for name, fields in (("episodes", EPISODE_FIELDS), ("timing", TIMING_FIELDS)):
            _csv_truncate(self.dir / "metrics" / f"{name}.csv", fields, self.step)
        _csv_truncate(self.dir / "metrics" / "iterations.csv", ITERATION_FIELDS, self.step)
        self.rollouts_done = bool(state["rollouts_done"])
        self.sumo_faults = int(state.get("sumo_faults", 0))
        remove_partial_files(self.dir)

    # data ---------------------------------------------------------------------------------------------------------

    def _aggregate(self) -> Aggregate:
        """Demonstrations + the expert-labelled takeover segments of every completed iteration."""
        assert self.demos is not None
        agg = Aggregate()
        agg.add(self.demos, np.arange(len(self.demos)))
        self.store.flush()
        if chunk_paths(self.dir / "store"):
            own = StoreDataset(self.dir / "store", light=self.cfg.env.light, stack=self.cfg.env.obs.frames)
            idx = takeover_indices(own.data, 1, self.step)
            if len(idx):
                agg.add(own, idx)
        return agg

    def _fit(self, stats: IterationStats | None, tb: Any, progress: bool) -> None:
        """(Re)train the policy on the aggregate, log the fit, checkpoint."""
        cfg = self.cfg
        data = self._aggregate()
        if cfg.method == "hg-dagger" and cfg.hg_dagger.retrain == "scratch" and stats is not None:
            self.agent = build_agent(cfg)
        for part, _ in data.parts:
            part.lit_frames()

        def show(h: dict[str, float]) -> None:
            if progress:
                print(f"  fit {self.iteration + 1}: epoch {h['epoch']:.0f} train {h['train_loss']:.3f} "
                      f"held-out {h['val_loss']:.3f} ({h['val_accuracy']:.0%})", file=sys.stderr)  # fmt: skip

        result = self.agent.fit(data, self.rng, progress=show, stop=lambda: self._stop)
        if result["stopped"]:  # Ctrl-C: no checkpoint; --resume refits from the last completed one
            return
        self.iteration += 1
        self.data_steps = len(data)
        row = {
            "iteration": self.iteration, "env_step": self.step, "data_steps": self.data_steps,
            "aggregate_size": len(data), "epochs": result["epochs"], "best_epoch": result["best_epoch"],
            "val_loss": f"{result['val_loss']:.6f}", "val_accuracy": f"{result['val_accuracy']:.6f}",
            "takeovers": stats.takeovers if stats else 0, "expert_steps": stats.expert_steps if stats else 0,
            "novice_steps": stats.novice_steps if stats else 0, "episodes": stats.episodes if stats else 0,
        }  # fmt: skip
        _csv_append(self.dir / "metrics" / "iterations.csv", ITERATION_FIELDS, row)
        for key in ("aggregate_size", "takeovers", "expert_steps", "novice_steps"):
            tb.add_scalar(f"iteration/{key}", float(row[key]), self.iteration)
        tb.add_scalar("iteration/val_accuracy", result["val_accuracy"], self.iteration)
        self.checkpoint()

    # driving --------------------------------------------------------------------------------------------------------

    def _start_episode(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        obs, info = self.env.reset(seed=self.cfg.seed if self.step == 0 and self.episode == 0 else None)
        self.store.record_reset(self.episode, self.env, obs)
        self.human.reset()
        self.gate.reset()
        self._ep = {"return": 0.0, "length": 0, "human": 0}
        return obs, info

    def _env_step(
        self, action: int, a_novice: int, a_expert: int, expert: bool
    ) -> tuple[dict[str, np.ndarray], dict[str, Any], bool]:
        """Execute, record in D_store and (at an episode end) in episodes.csv, reset if over."""
        obs, reward, term, trunc, info = self.env.step(action)
        info["intervened"], info["human_action"] = expert, a_expert
        self.sumo_faults += int("sumo_error" in info)
        self.step += 1
        self.store.record_step(self.env, obs, reward, term, trunc, info, episode=self.episode, env_step=self.step,
                               a_agent=a_novice, a_human=a_expert, intervened=expert)  # fmt: skip
        self._ep["return"] += reward
        self._ep["length"] += 1
        self._ep["human"] += int(expert)
        self.human_steps_total += int(expert)
        over = term or trunc
        if over:
            ep = self._ep
            _csv_append(
                self.dir / "metrics" / "episodes.csv", EPISODE_FIELDS,
                {"episode": self.episode, "env_step": self.step, "return": f"{ep['return']:.6f}",
                 "length": ep["length"], "success": int(info["success"]), "crashed": int(info["crashed"]),
                 "crash_kind": info["crash_kind"], "truncation_reason": info["truncation_reason"],
                 "human_steps": ep["human"], "interventions_used": self.gate.takeovers, "epsilon": "0.000000",
                 "lambda_h": "0.000000", "mean_loss": "", "light": info["light"], "data_steps": self.data_steps,
                 "human_steps_total": self.human_steps_total, "takeovers": self.gate.takeovers,
                 "takeover_rate": f"{1000.0 * self.gate.takeovers / self.step:.6f}",
                 "human_share": f"{self.human_steps_total / self.step:.6f}", "budget_left": "",
                 "sumo_faults": self.sumo_faults},
            )  # fmt: skip
            _csv_append(self.dir / "metrics" / "timing.csv", TIMING_FIELDS,
                        {"episode": self.episode, "env_step": self.step,
                         "wall_s": f"{time.perf_counter() - self._t0:.3f}"})  # fmt: skip
            for key, value in (("episode/return", ep["return"]), ("episode/length", ep["length"]),
                               ("episode/success", int(info["success"])), ("episode/crashed", int(info["crashed"])),
                               ("episode/human_steps", ep["human"])):  # fmt: skip
                self._tb.add_scalar(key, value, self.step)
            if self._bar is not None:
                self._bar.set_postfix(ret=f"{ep['return']:.0f}", takeovers=self.gate.takeovers)
            self.episode += 1
            obs, info = self._start_episode()
        if self._bar is not None:
            self._bar.update(1)
        return obs, info, over

    def _rollouts(self, obs: dict[str, np.ndarray], info: dict[str, Any]) -> None:
        """BC's learning-curve points: greedy episodes without the expert."""
        done = 0
        while done < self.cfg.rollout_episodes and not self._stop:
            a = self.agent.greedy(obs)
            obs, info, over = self._env_step(a, a, -1, False)
            done += int(over)

    def run(self, progress: bool = True, max_wall_s: float | None = None) -> Path:
        """Fit, drive, aggregate and refit until done (or Ctrl-C); a checkpoint after every fit."""
        cfg = self.cfg
        from torch.utils.tensorboard import SummaryWriter
        from tqdm import tqdm

        previous = signal.signal(signal.SIGINT, self._on_sigint)
        self._tb = tb = SummaryWriter(str(self.dir / "tb"), purge_step=self.step if self.step > 0 else None)
        self._bar = None
        self._t0 = time.perf_counter()
        try:
            self.demos = ensure_demonstrations(cfg, self.dir, self.env, self.human, stop=lambda: self._stop)
            if self._stop:
                return self.dir
            if self.iteration < 0:
                self._fit(None, tb, progress)
            n_iter = cfg.hg_dagger.iterations if cfg.method == "hg-dagger" else 0
            self._bar = tqdm(initial=self.step, unit="step", disable=not progress, file=sys.stderr, mininterval=1.0,
                             dynamic_ncols=True, desc=cfg.method)  # fmt: skip
            obs, info = self._start_episode()
            if cfg.method == "bc" and not self.rollouts_done:
                self._rollouts(obs, info)
                if not self._stop:
                    self.rollouts_done = True
                    self.checkpoint(per_iteration=False)
            while self.iteration < n_iter and not self._stop:
                if max_wall_s is not None and time.perf_counter() - self._t0 > max_wall_s:
                    break
                stats, obs, info = run_iteration(
                    self.iteration + 1, self.agent, self.human, self.gate, cfg.hg_dagger, obs, info, self._env_step,
                    self.step, stop=lambda: self._stop,
                )  # fmt: skip
                if self._stop:
                    break
                self._fit(stats, tb, progress)
        finally:
            signal.signal(signal.SIGINT, previous)
            tb.close()
            if self._bar is not None:
                self._bar.close()
            self.store.close()
            self.env.close()
        return self.dir

    def _on_sigint(self, signum: int, frame: Any) -> None:
        print("\ninterrupted: stopping; --resume continues after the last completed fit", file=sys.stderr)
        self._stop = True


def read_iterations(run_dir: Path) -> list[dict[str, str]]:
    """Rows of ``metrics/iterations.csv``."""
    with (run_dir / "metrics" / "iterations.csv").open(newline="") as fh:
        return list(csv.DictReader(fh))
