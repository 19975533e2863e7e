"""``python -m iddqn_sumo.train SCENARIO``: train iDDQN (or plain clipped DDQN) with a human intervening on a schedule.

Algorithm 1 of the paper, environment side, one env step at a time:

1. epsilon-greedy agent action a_agent; if an intervention window is open, the human acts and its action a_human
   is executed (I(s) = 1), else a_agent is executed (a_human = -1);
2. step the env; store the transition in the prioritised replay D and in the evaluative store D_store;
3. every ``update_every`` env steps (after ``learning_starts``), one iDDQN update with the current lambda_h;
4. at an episode end: one row of ``metrics/episodes.csv``, reset.

Each run writes ``runs/{scenario}__{method}__{seed}__{stamp}/`` with ``config.toml`` (the resolved config),
``metrics/episodes.csv`` (deterministic: same seed and config, same file), ``metrics/timing.csv`` (wall clock),
``checkpoints/`` (``latest.pt`` and periodic ``step_XXXXXXXX.pt``, loaded with ``weights_only=True``),
``tb/`` (TensorBoard events: episode return, length, success, crashes, human steps, epsilon, lambda_h, loss) and
``store/`` (D_store). Ctrl-C writes a checkpoint and exits; ``--resume RUN_DIR`` continues from ``latest.pt``,
dropping store records newer than it and refilling the replay from the store, so no transition is lost or
duplicated.
"""

from __future__ import annotations

import argparse
import datetime as dt
import io
import math
import shutil
import signal
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from human_oracle.scripted import DriverConfig, ScriptedDriver

from .agents.iddqn import IDDQNAgent, IDDQNConfig
from .cli import run_cli
from .config import EnvConfig, ObsConfig, TrafficConfig, _check, atomic_write_bytes, load_toml, merge, save_toml
from .env import DrivingEnv
from .errors import ConfigError
from .networks import NetworkConfig
from .replay import PrioritizedReplay, ReplayConfig
from .runfiles import append_row as _csv_append
from .runfiles import remove_partial_files
from .runfiles import truncate_rows as _csv_truncate
from .schedules import EpsilonConfig, InterventionConfig, LambdaConfig, epsilon, intervention_index, lambda_h
from .store import StoreWriter, chunk_paths, read_store, truncate_after

METHODS = ("iddqn", "ddqn")
EPISODE_FIELDS = (
    "episode", "env_step", "return", "length", "success", "crashed", "crash_kind", "truncation_reason",
    "human_steps", "interventions_used", "epsilon", "lambda_h", "mean_loss", "light", "sumo_faults",
)  # fmt: skip
TIMING_FIELDS = ("episode", "env_step", "wall_s")
TB_LOSS_EVERY = 50
"""Updates between two loss points in TensorBoard."""


@dataclass(frozen=True)
class TrainConfig:
    """One training run."""

    scenario: str = "residential"
    """Scenario name or path of a .net.xml."""
    method: str = "iddqn"
    """'iddqn' or 'ddqn' (lambda_h = 0, no interventions)."""
    seed: int = 0
    """Seed of the env, the agent's exploration, the replay sampling and the network initialisation."""
    total_steps: int = 100_000
    """Env steps to train for (steps)."""
    learning_starts: int = 1_000
    """Env steps before the first update (steps)."""
    checkpoint_every: int = 10_000
    """Env steps between periodic checkpoints (steps)."""
    store_chunk: int = 1_000
    """Transitions per store chunk (1)."""
    env: EnvConfig = field(default_factory=EnvConfig.fast)
    """The environment."""
    learner: IDDQNConfig = field(default_factory=IDDQNConfig)
    """Learning hyperparameters."""
    replay: ReplayConfig = field(default_factory=ReplayConfig)
    """Prioritised replay."""
    epsilon: EpsilonConfig = field(default_factory=EpsilonConfig)
    """Exploration."""
    lambda_h: LambdaConfig = field(default_factory=LambdaConfig)
    """Human weight schedule."""
    interventions: InterventionConfig = field(default_factory=InterventionConfig)
    """When the human takes over."""
    driver: DriverConfig = field(default_factory=DriverConfig)
    """The scripted human."""

    def __post_init__(self) -> None:
        _check(self.method in METHODS, f"unknown method {self.method!r}; choose one of {', '.join(METHODS)}")
        _check(self.total_steps >= 1 and self.learning_starts >= 0, "total_steps must be >= 1, learning_starts >= 0")
        _check(self.checkpoint_every >= 1 and self.store_chunk >= 1, "checkpoint_every and store_chunk must be >= 1")

    @classmethod
    def preset(cls, name: str) -> TrainConfig:
        """paper / fast (the default) / tiny (tests: small raster, network and buffer)."""
        if name == "paper":
            return cls(env=EnvConfig.paper())
        if name == "fast":
            return cls(env=EnvConfig.fast())
        if name == "tiny":
            return cls(
                env=replace(EnvConfig.tiny(), traffic=TrafficConfig(n_vehicles=5)),
                learner=IDDQNConfig(network=NetworkConfig(channels=(8, 16, 32), dense=64, stream=32)),
                replay=ReplayConfig(capacity=5_000, reset_frame_reserve=1_024),
                learning_starts=100,
                checkpoint_every=1_000,
                store_chunk=250,
            )
        raise ConfigError(f"unknown preset {name!r}; choose one of paper, fast, tiny")


# --------------------------------------------------------------------------------------------------------------
# files


def save_checkpoint(path: Path, state: dict[str, Any]) -> None:
    """torch.save to a temp file, then rename (a kill never leaves half a checkpoint)."""
    buf = io.BytesIO()
    torch.save(state, buf)
    atomic_write_bytes(path, buf.getvalue())


def load_checkpoint(path: Path) -> dict[str, Any]:
    """A checkpoint, without unpickling; a truncated or foreign file gives a one-line error."""
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise ConfigError(f"checkpoint {path} does not exist; is this a run folder?") from None
    except Exception as e:  # torch raises RuntimeError / UnpicklingError / EOFError / zip errors
        raise ConfigError(
            f"checkpoint {path} cannot be loaded ({type(e).__name__}); it is truncated or corrupted: copy one of "
            "the run's checkpoints/step_*.pt over it to resume from there"
        ) from None


def state_dict_problem(error: Exception) -> str:
    """The telling line of a failed ``load_state_dict`` (the first size mismatch or missing key)."""
    lines = [ln.strip() for ln in str(error).splitlines() if ln.strip()]
    telling = [ln for ln in lines if ln.startswith(("size mismatch", "Missing key", "Unexpected key"))]
    return (telling or lines or [type(error).__name__])[0][:160]


def run_dir_name(cfg: TrainConfig, root: Path) -> Path:
    """``root/{scenario}__{method}__{seed}__{stamp}`` (a suffix -2, -3, ... if started in the same second)."""
    scen = Path(cfg.scenario).name.removesuffix(".xml").removesuffix(".net")
    stamp = dt.datetime.now().strftime("%Y%m%d-%H%M%S")
    run = root / f"{scen}__{cfg.method}__{cfg.seed}__{stamp}"
    k = 2
    while run.exists():
        run = root / f"{scen}__{cfg.method}__{cfg.seed}__{stamp}-{k}"
        k += 1
    return run


# --------------------------------------------------------------------------------------------------------------
# the loop


class Trainer:
    """Runs Algorithm 1 for one run folder."""

    def __init__(self, cfg: TrainConfig, run_dir: Path, resume: bool = False, human: Any | None = None) -> None:
        """``human``: any object with ``act(obs, info) -> int`` and ``reset()`` (default: the scripted driver)."""
        self.cfg = cfg
        self.dir = run_dir
        for sub in ("metrics", "checkpoints", "store"):
            (run_dir / sub).mkdir(parents=True, exist_ok=True)
        self.env = DrivingEnv(cfg.scenario, config=cfg.env)
        obs_cfg: ObsConfig = cfg.env.obs
        frame_shape = (ObsConfig.channels_per_frame, obs_cfg.height_px, obs_cfg.width_px)
        torch.manual_seed(cfg.seed)
        self.agent = IDDQNAgent(obs_cfg.shape, 6, cfg.env.ego.n_actions, cfg.learner)
        self.replay = PrioritizedReplay(cfg.replay, frame_shape, stack=obs_cfg.frames)
        self.human = human or ScriptedDriver(
            cfg.driver, ego=cfg.env.ego, obs=obs_cfg, step_length_s=cfg.env.sim.step_length_s
        )
        seeds = np.random.SeedSequence(cfg.seed).spawn(2)
        self.act_rng = np.random.default_rng(seeds[0])
        self.replay_rng = np.random.default_rng(seeds[1])
        self.step = 0
        self.episode = 0
        self.interventions_used = 0
        self.human_steps_total = 0
        self.sumo_faults = 0
        """SUMO failures survived so far (the env restarted SUMO and truncated the episode), resets included."""
        if resume:
            try:
                self._resume()
            except BaseException:
                self.env.close()  # libsumo holds one simulation per process: release it for the caller
                raise
        self.store = StoreWriter(run_dir / "store", frame_shape, cfg.store_chunk)
        self._stop = False

    # checkpoints ------------------------------------------------------------------------------------------------

    def state(self) -> dict[str, Any]:
        return {
            "agent": self.agent.state_dict(),
            "step": int(self.step),
            "episode": int(self.episode),
            "interventions_used": int(self.interventions_used),
            "human_steps_total": int(self.human_steps_total),
            "sumo_faults": int(self.sumo_faults),
            "act_rng": self.act_rng.bit_generator.state,
            "replay_rng": self.replay_rng.bit_generator.state,
            "env_rng": self.env.np_random.bit_generator.state,
            "torch_rng": torch.get_rng_state(),
            "max_priority": float(self.replay.max_priority),
        }

    def checkpoint(self) -> None:
        self.store.flush()
        state = self.state()
        save_checkpoint(self.dir / "checkpoints" / "latest.pt", state)
        if self.step % self.cfg.checkpoint_every == 0:
            save_checkpoint(self.dir / "checkpoints" / f"step_{self.step:08d}.pt", state)

    def _resume(self) -> None:
        state = load_checkpoint(self.dir / "checkpoints" / "latest.pt")
        try:
            self.agent.load_state_dict(state["agent"])
        except (RuntimeError, KeyError) as e:
            raise ConfigError(
                f"checkpoint of {self.dir} does not fit this config ({state_dict_problem(e)}); was it written "
                "with another preset? resume with the run's own config.toml and checkpoints"
            ) from None
        self.step = int(state["step"])
        self.episode = int(state["episode"])
        self.interventions_used = int(state["interventions_used"])
        self.human_steps_total = int(state["human_steps_total"])
        self.sumo_faults = int(state.get("sumo_faults", 0))
        self.act_rng.bit_generator.state = state["act_rng"]
        self.replay_rng.bit_generator.state = state["replay_rng"]
        self.env.np_random.bit_generator.state = state["env_rng"]
        torch.set_rng_state(state["torch_rng"])
        truncate_after(self.dir / "store", self.step)
        data = read_store(self.dir / "store") if chunk_paths(self.dir / "store") else None
        if data is not None:
            # the episode that was running at the checkpoint stays in the store, unfinished; go on with a new id
            self.episode = max(self.episode, int(data["episode"].max(initial=-1)) + 1)
            self._refill_replay(data)
        _csv_truncate(self.dir / "metrics" / "episodes.csv", EPISODE_FIELDS, self.step)
        _csv_truncate(self.dir / "metrics" / "timing.csv", TIMING_FIELDS, self.step)
        self.replay.max_priority = float(state["max_priority"])
        remove_partial_files(self.dir)  # temp files of atomic writes a kill interrupted

    def _refill_replay(self, data: dict[str, np.ndarray]) -> None:
        """Put the store's last ``capacity`` transitions back into the replay buffer (priorities restart at max)."""
        n = len(data["env_step"])
        first = max(0, n - self.cfg.replay.capacity)
        resets = {int(e): i for i, e in enumerate(data["reset_episode"])}
        current = -1
        c = ObsConfig.channels_per_frame
        for i in range(first, n):
            ep = int(data["episode"][i])
            if ep != current:
                if int(data["step"][i]) != 1 and i == first:
                    # the window starts inside an episode: use the frame before it as that episode's start
                    j = i - 1
                    img, sens = (
                        (data["frame"][j], data["sensors"][j]) if j >= 0 else (data["frame"][i], data["sensors"][i])
                    )
                else:
                    r = resets[ep]
                    img, sens = data["reset_frame"][r], data["reset_sensors"][r]
                self.replay.start_episode({"image": img.reshape(c, *img.shape[-2:]), "sensors": sens})
                current = ep
            self.replay.add(
                int(data["a_agent"][i]), int(data["a_human"][i]), bool(data["intervened"][i]), float(data["reward"][i]),
                {"image": data["frame"][i], "sensors": data["sensors"][i]},
                bool(data["terminated"][i]), bool(data["truncated"][i]),
            )  # fmt: skip
            if data["terminated"][i] or data["truncated"][i]:
                current = -1

    # loop ---------------------------------------------------------------------------------------------------------

    def _start_episode(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        obs, info = self.env.reset(seed=self.cfg.seed if self.step == 0 and self.episode == 0 else None)
        self.sumo_faults += "sumo_error" in info
        self.replay.start_episode(obs)
        self.store.record_reset(self.episode, self.env, obs)
        self.human.reset()
        return obs, info

    def run(self, progress: bool = True, max_wall_s: float | None = None) -> Path:
        """Train until ``total_steps`` (or Ctrl-C, or ``max_wall_s`` seconds); always ends with a checkpoint."""
        cfg = self.cfg
        from tqdm import tqdm

        bar = tqdm(
            total=cfg.total_steps, initial=self.step, unit="step", disable=not progress, file=sys.stderr,
            mininterval=1.0, dynamic_ncols=True,
        )  # fmt: skip
        previous = signal.signal(signal.SIGINT, self._on_sigint)
        from torch.utils.tensorboard import SummaryWriter

        tb = SummaryWriter(str(self.dir / "tb"), purge_step=self.step if self.step > 0 else None)
        t0 = time.perf_counter()
        try:
            obs, info = self._start_episode()
            ep_return, ep_len, ep_human, losses = 0.0, 0, 0, []
            # a run resumed inside an intervention window must not count that intervention twice
            in_window = (
                intervention_index(self.step - 1, cfg.interventions) if self.step > 0 and cfg.method == "iddqn" else -1
            )
            while self.step < cfg.total_steps and not self._stop:
                if max_wall_s is not None and self.step % 100 == 0 and time.perf_counter() - t0 > max_wall_s:
                    break
                eps = epsilon(self.step, cfg.epsilon)
                lam = lambda_h(self.step, cfg.lambda_h) if cfg.method == "iddqn" else 0.0
                k = intervention_index(self.step, cfg.interventions) if cfg.method == "iddqn" else -1
                if k >= 0 and k != in_window:
                    self.interventions_used += 1
                    self.human.reset()
                in_window = k
                a_agent = self.agent.act(obs, eps, self.act_rng)
                if k >= 0:
                    a_human = int(self.human.act(obs, info))
                    action, intervened = a_human, True
                else:
                    a_human, action, intervened = -1, a_agent, False
                next_obs, reward, terminated, truncated, info = self.env.step(action)
                info["intervened"], info["human_action"] = intervened, a_human
                self.step += 1
                self.sumo_faults += "sumo_error" in info
                self.replay.add(a_agent, a_human, intervened, reward, next_obs, terminated, truncated)
                self.store.record_step(
                    self.env, next_obs, reward, terminated, truncated, info, episode=self.episode,
                    env_step=self.step, a_agent=a_agent, a_human=a_human, intervened=intervened,
                )  # fmt: skip
                ep_return += reward
                ep_len += 1
                ep_human += int(intervened)
                self.human_steps_total += int(intervened)
                if self.step > cfg.learning_starts and self.step % cfg.learner.update_every == 0:
                    batch = self.replay.sample(cfg.learner.batch_size, self.replay_rng)
                    loss, prio = self.agent.update(batch, lam)
                    self.replay.update_priorities(batch["index"], prio)
                    losses.append(loss)
                    if self.agent.updates % TB_LOSS_EVERY == 0:
                        tb.add_scalar("train/loss", loss, self.step)
                obs = next_obs
                if terminated or truncated:
                    _csv_append(
                        self.dir / "metrics" / "episodes.csv", EPISODE_FIELDS,
                        {"episode": self.episode, "env_step": self.step, "return": f"{ep_return:.6f}",
                         "length": ep_len, "success": int(info["success"]), "crashed": int(info["crashed"]),
                         "crash_kind": info["crash_kind"], "truncation_reason": info["truncation_reason"],
                         "human_steps": ep_human, "interventions_used": self.interventions_used,
                         "epsilon": f"{eps:.6f}", "lambda_h": f"{lam:.6f}",
                         "mean_loss": f"{np.mean(losses):.6f}" if losses else "", "light": info["light"],
                         "sumo_faults": self.sumo_faults},
                    )  # fmt: skip
                    _csv_append(
                        self.dir / "metrics" / "timing.csv", TIMING_FIELDS,
                        {"episode": self.episode, "env_step": self.step, "wall_s": f"{time.perf_counter() - t0:.3f}"},
                    )  # fmt: skip
                    for key, value in (
                        ("episode/return", ep_return), ("episode/length", ep_len),
                        ("episode/success", int(info["success"])), ("episode/crashed", int(info["crashed"])),
                        ("episode/human_steps", ep_human), ("schedule/epsilon", eps), ("schedule/lambda_h", lam),
                        ("schedule/interventions_used", self.interventions_used),
                        ("run/sumo_faults", self.sumo_faults),
                    ):  # fmt: skip
                        tb.add_scalar(key, value, self.step)
                    bar.set_postfix(
                        ret=f"{ep_return:.0f}", eps=f"{eps:.2f}", lam=f"{lam:.2f}",
                        interventions=f"{self.interventions_used}/{cfg.interventions.h_limit}",
                    )  # fmt: skip
                    self.episode += 1
                    ep_return, ep_len, ep_human, losses = 0.0, 0, 0, []
                    obs, info = self._start_episode()
                if self.step % cfg.checkpoint_every == 0:
                    self.checkpoint()
                bar.update(1)
            self.checkpoint()
        finally:
            signal.signal(signal.SIGINT, previous)
            tb.close()
            bar.close()
            self.store.close()
            self.env.close()
        return self.dir

    def _on_sigint(self, signum: int, frame: Any) -> None:
        print("\ninterrupted: writing a checkpoint, then exiting", file=sys.stderr)
        self._stop = True


# --------------------------------------------------------------------------------------------------------------
# command line


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m iddqn_sumo.train", description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", default="residential", help="residential, coastal or a .net.xml path")
    p.add_argument("--method", choices=METHODS, default=None, help="iddqn (default) or ddqn")
    p.add_argument("--lambda-h", default=None, help="decay (default), or a constant in [0, 1]")
    p.add_argument("--seed", type=int, default=None, help="seed (default 0)")
    p.add_argument("--steps", type=int, default=None, help="total env steps (default 100000)")
    p.add_argument("--preset", choices=("paper", "fast", "tiny"), default="fast", help="env/network size preset")
    p.add_argument("--h-freq", type=int, default=None, help="env steps between interventions (default 20000)")
    p.add_argument("--h-steps", type=int, default=None, help="env steps per intervention (default 1000)")
    p.add_argument("--h-limit", type=int, default=None, help="most interventions (default 5)")
    p.add_argument("--config", type=Path, default=None, help="a TrainConfig TOML (flags override it)")
    p.add_argument("--out", type=Path, default=Path("runs"), help="folder for run folders (default runs/)")
    p.add_argument("--resume", type=Path, default=None, help="continue the run in this folder")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def config_from_args(args: argparse.Namespace) -> TrainConfig:
    cfg = load_toml(TrainConfig, args.config) if args.config is not None else TrainConfig.preset(args.preset)
    over: dict[str, Any] = {"scenario": args.scenario}
    for flag, key in (("method", "method"), ("seed", "seed"), ("steps", "total_steps")):
        if getattr(args, flag) is not None:
            over[key] = getattr(args, flag)
    inter = {k: getattr(args, f) for f, k in (("h_freq", "h_freq"), ("h_steps", "h_steps"), ("h_limit", "h_limit"))
             if getattr(args, f) is not None}  # fmt: skip
    if inter:
        over["interventions"] = inter
    if args.lambda_h is not None:
        if args.lambda_h == "decay":
            over["lambda_h"] = {"schedule": "decay"}
        else:
            try:
                value = float(args.lambda_h)
            except ValueError:
                raise ConfigError(f"--lambda-h {args.lambda_h!r}: give 'decay' or a number in [0, 1]") from None
            if not math.isfinite(value):
                raise ConfigError(f"--lambda-h {args.lambda_h!r}: give 'decay' or a number in [0, 1]")
            over["lambda_h"] = {"schedule": "constant", "value": value}
    return merge(cfg, over)


def new_run(cfg: TrainConfig, out: Path) -> Trainer:
    """A Trainer in a new run folder under ``out``; if setting it up fails, the folders it created are removed."""
    if (out / "config.toml").exists():
        raise ConfigError(f"--out {out} is a run folder; continue it with --resume {out}, or give the folder of runs")
    run = run_dir_name(cfg, out)
    created = next((p for p in (*reversed(run.parents), run) if not p.exists()), run)  # the top folder made here
    try:
        run.mkdir(parents=True)
    except OSError as e:
        raise ConfigError(f"cannot create a run folder in {out} ({e.strerror}); give a writable --out") from None
    try:
        save_toml(cfg, run / "config.toml")
        trainer = Trainer(cfg, run)
        try:  # a network whose roads are all too short fails here, not at the first reset inside run()
            trainer.env.scenario.sample_route(np.random.default_rng(cfg.seed), cfg.env.route_length_m)
        except BaseException:
            trainer.env.close()
            raise
        return trainer
    except BaseException:
        shutil.rmtree(created, ignore_errors=True)
        raise


def main_command(args: argparse.Namespace) -> int:
    if args.resume is not None:
        run = args.resume
        if not (run / "config.toml").is_file():
            raise ConfigError(f"{run} is not a run folder (no config.toml); give the folder a run wrote")
        cfg = load_toml(TrainConfig, run / "config.toml")
        if args.steps is not None:
            cfg = replace(cfg, total_steps=args.steps)
        trainer = Trainer(cfg, run, resume=True)
        if args.steps is not None:  # only once the resume has worked: a failed one changes nothing
            save_toml(cfg, run / "config.toml")
    else:
        cfg = config_from_args(args)
        from .scenario import resolve

        resolve(cfg.scenario)  # unknown scenario: fail before creating anything
        trainer = new_run(cfg, args.out)
    out = trainer.run(progress=not args.no_progress)
    print(f"run folder: {out} ({trainer.step} env steps, {trainer.episode} episodes)")
    return 0


def main(argv: list[str] | None = None) -> int:
    return run_cli(make_parser(), main_command, argv)


if __name__ == "__main__":
    raise SystemExit(main())
