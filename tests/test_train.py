"""End to end: train on the tiny preset, resume, evaluate; determinism; a learning check that can fail.

Bad input (unknown scenario, lambda_h, truncated or foreign checkpoints, ...) is tested in test_errors.py.
"""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from iddqn_sumo.runs import TrainConfig, Trainer, load_checkpoint
from iddqn_sumo.store import read_store
from iddqn_sumo.train import main

pytestmark = pytest.mark.sumo


def _train(tmp: Path, *extra: str) -> Path:
    assert main(["residential", "--preset", "tiny", "--out", str(tmp), "--no-progress", *extra]) == 0
    runs = sorted(tmp.iterdir())
    return runs[-1]


def _episodes(run: Path) -> list[dict[str, str]]:
    with (run / "metrics" / "episodes.csv").open() as fh:
        return list(csv.DictReader(fh))


def _summary_plugins(tb: Path) -> set[str]:
    """The plugin names of every summary value in a TensorBoard folder's event files."""
    from tensorboard.backend.event_processing.event_file_loader import EventFileLoader

    names = set()
    for f in tb.glob("events.out.tfevents.*"):
        for event in EventFileLoader(str(f)).Load():
            names |= {v.metadata.plugin_data.plugin_name for v in event.summary.value}
    return names


def test_train_resume_evaluate(tmp_path: Path) -> None:
    run = _train(tmp_path, "--steps", "420", "--h-freq", "200", "--h-steps", "50")  # stops inside a window
    assert run.name.startswith("residential__iddqn__0__")
    assert {p.name for p in run.iterdir()} >= {"config.toml", "metrics", "checkpoints", "store", "tb"}
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    events = EventAccumulator(str(run / "tb"))
    events.Reload()
    assert {"episode/return", "schedule/lambda_h", "train/loss", "charts/SPS"} <= set(events.Tags()["scalars"])
    assert "config/text_summary" in events.Tags()["tensors"]  # the resolved config, as text
    assert "train/mean_q" in events.Tags()["scalars"]
    assert "hparams" in _summary_plugins(run / "tb")  # and as hparams (the HPARAMS tab)
    state = load_checkpoint(run / "checkpoints" / "latest.pt")
    assert state["step"] == 420 and state["interventions_used"] == 3
    assert main(["--resume", str(run), "--steps", "700", "--no-progress"]) == 0
    state = load_checkpoint(run / "checkpoints" / "latest.pt")
    assert state["step"] == 700 and state["interventions_used"] == 4  # the window 400-449 counted once
    data = read_store(run / "store")
    assert data["intervened"].sum() == 4 * 50
    assert len(set(data["reset_episode"].tolist())) == len(data["reset_episode"])
    # exactly one record per env step, none lost or duplicated across the resume
    assert data["env_step"].tolist() == list(range(1, 701))
    assert (np.diff(data["episode"]) >= 0).all()
    assert data["intervened"][:50].all() and not data["intervened"][50:200].any()
    assert (data["a_human"][~data["intervened"]] == -1).all()
    rows = _episodes(run)
    assert all(int(r["env_step"]) <= 700 for r in rows)
    r = subprocess.run(
        [sys.executable, "-m", "iddqn_sumo.evaluate", "coastal", "--run", str(run), "--episodes", "2",
         "--workers", "2"], capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    with (run / "eval" / "coastal" / "episodes.csv").open() as fh:
        assert len(list(csv.DictReader(fh))) == 2
    assert "return_mean" in (run / "eval" / "coastal" / "summary.json").read_text()


def test_same_seed_same_metrics(tmp_path: Path) -> None:
    a = _train(tmp_path / "a", "--steps", "600", "--h-freq", "300", "--h-steps", "40")
    b = _train(tmp_path / "b", "--steps", "600", "--h-freq", "300", "--h-steps", "40")
    assert (a / "metrics" / "episodes.csv").read_text() == (b / "metrics" / "episodes.csv").read_text()
    assert len(_episodes(a)) > 3


def _greedy_return(cfg: TrainConfig, state: dict | None, seeds: range) -> float:
    from iddqn_sumo.agents.iddqn import IDDQNAgent
    from iddqn_sumo.env import DrivingEnv

    torch.manual_seed(123)
    agent = IDDQNAgent(cfg.env.obs.shape, 6, 33, cfg.learner)
    if state is not None:
        agent.load_state_dict(state["agent"])
    env = DrivingEnv(cfg.scenario, config=cfg.env)
    total = []
    try:
        for s in seeds:
            obs, _ = env.reset(seed=s)
            ret = 0.0
            while True:
                obs, r, term, trunc, _ = env.step(agent.greedy(obs))
                ret += r
                if term or trunc:
                    break
            total.append(ret)
    finally:
        env.close()
    return float(np.mean(total))


def test_learning_check_iddqn_beats_the_untrained_policy(tmp_path: Path) -> None:
    """Tiny preset, 4,000 steps with the scripted human driving 300 of every 1,000: the greedy policy must get a
    clearly higher mean return than the untrained network on held-out seeds. This can fail.

    Three training seeds, judged on their mean: one seed sits at the threshold by chance. Measured 15 Dec (greedy
    return on the six held-out seeds, untrained 9): seeds 0 / 1 / 2 gave 184 / 107 / 113 before the held-out route
    split and the 'plan' human, so seed 1 alone failed then, and 96 / 138 / 125 after them, so seed 0 alone fails
    now; the mean (135 before, 120 after) clears the unchanged threshold both times."""
    cfg = TrainConfig.preset("tiny")
    trained = []
    for seed in (0, 1, 2):
        run = _train(
            tmp_path / str(seed), "--steps", "4000", "--h-freq", "1000", "--h-steps", "300", "--seed", str(seed)
        )
        trained.append(_greedy_return(cfg, load_checkpoint(run / "checkpoints" / "latest.pt"), range(500, 506)))
    untrained = _greedy_return(cfg, None, range(500, 506))
    mean = sum(trained) / len(trained)
    assert mean > untrained + 100 and mean > 2 * untrained, (trained, untrained)


class _StraightHuman:
    """A human source that always steers straight (any object with act(obs, info) and reset() will do)."""

    def act(self, obs: dict, info: dict) -> int:
        return 16

    def reset(self, seed: int | None = None) -> None:
        pass


def test_any_human_policy_can_intervene(tmp_path: Path) -> None:
    from dataclasses import replace

    from iddqn_sumo.schedules import InterventionConfig

    cfg = replace(TrainConfig.preset("tiny"), total_steps=120, interventions=InterventionConfig(h_freq=60, h_steps=20))
    run = tmp_path / "run"
    Trainer(cfg, run, human=_StraightHuman()).run(progress=False)
    data = read_store(run / "store")
    assert data["intervened"].sum() == 40
    assert (data["a_human"][data["intervened"]] == 16).all()


def test_ctrl_c_checkpoints_and_exits_cleanly(tmp_path: Path) -> None:
    import signal
    import time

    proc = subprocess.Popen(
        [sys.executable, "-m", "iddqn_sumo.train", "residential", "--preset", "tiny", "--steps", "100000",
         "--out", str(tmp_path), "--no-progress", "--h-steps", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    deadline = time.time() + 900  # generous: on a busy shared machine 1,000 steps took over 120 s
    while time.time() < deadline and not list(tmp_path.glob("*/checkpoints/step_00001000.pt")):
        assert proc.poll() is None, proc.communicate()[1][-2000:]
        time.sleep(0.2)
    assert list(tmp_path.glob("*/checkpoints/step_00001000.pt")), "no checkpoint at step 1000 within 900 s"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    run = next(tmp_path.iterdir())
    state = load_checkpoint(run / "checkpoints" / "latest.pt")
    assert 1000 <= state["step"] < 100000
    assert len(read_store(run / "store")["env_step"]) == state["step"]
