"""True counterfactuals recorded during training: they change nothing in the run, cover every intervention step,
and stay consistent across a resume (libsumo)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from iddqn_sumo.epm.truth import CounterfactualConfig, read_truth
from iddqn_sumo.runs import TrainConfig, Trainer
from iddqn_sumo.schedules import InterventionConfig
from iddqn_sumo.store import read_store

pytestmark = [pytest.mark.sumo, pytest.mark.usefixtures("one_torch_thread")]


def _cfg(enabled: bool, steps: int, learning_starts: int = 10_000) -> TrainConfig:
    return replace(
        TrainConfig.preset("tiny"), total_steps=steps, checkpoint_every=100, learning_starts=learning_starts,
        interventions=InterventionConfig(h_freq=100, h_steps=30),
        counterfactual=CounterfactualConfig(enabled=enabled, chunk=16),
    )  # fmt: skip


def test_counterfactuals_change_nothing_and_cover_every_intervention(tmp_path: Path) -> None:
    on, off = tmp_path / "on", tmp_path / "off"
    Trainer(_cfg(True, 200, 170), on).run(progress=False)  # a few updates too: their generators must not move
    Trainer(_cfg(False, 200, 170), off).run(progress=False)
    assert (on / "metrics" / "episodes.csv").read_text() == (off / "metrics" / "episodes.csv").read_text()
    a, b = read_store(on / "store"), read_store(off / "store")
    for k in ("frame", "a_agent", "a_human", "reward", "noise_index", "sensors"):
        assert np.array_equal(a[k], b[k]), k
    assert read_truth(off / "counterfactual") is None
    t = read_truth(on / "counterfactual")
    assert t is not None
    assert t["env_step"].tolist() == a["env_step"][a["intervened"]].tolist()  # one record per intervention step
    # the first action of each rollout is the agent's recorded (overridden) choice
    pos = {int(s): i for i, s in enumerate(a["env_step"])}
    assert [int(a["a_agent"][pos[int(s)]]) for s in t["env_step"]] == t["actions"][:, 0].tolist()
    assert (t["length"] >= 1).all() and (t["length"] <= 4).all()
    crashed = t["crashed"]
    assert np.allclose(t["ret"][crashed], -1.0)
    full = ~crashed
    assert np.allclose(t["ret"][full], t["rewards"][full].sum(axis=1), atol=1e-5)


def test_resume_drops_counterfactuals_newer_than_the_checkpoint(tmp_path: Path) -> None:
    run = tmp_path / "run"
    Trainer(_cfg(True, 220), run).run(progress=False)
    before = read_truth(run / "counterfactual")
    assert before is not None and before["env_step"].max() > 200
    # pretend the run died after the checkpoint at 200: rewind the checkpoint, then resume to the end
    import shutil

    shutil.copy(run / "checkpoints" / "step_00000200.pt", run / "checkpoints" / "latest.pt")
    Trainer(_cfg(True, 230), run, resume=True).run(progress=False)
    after = read_truth(run / "counterfactual")
    store = read_store(run / "store")
    assert after is not None
    assert after["env_step"].tolist() == store["env_step"][store["intervened"]].tolist()
    assert len(set(after["env_step"].tolist())) == len(after["env_step"])
