"""The EPM commands end to end on a tiny training run with true counterfactuals (libsumo)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
import torch

from iddqn_sumo.config import save_toml
from iddqn_sumo.epm.__main__ import main
from iddqn_sumo.epm.truth import CounterfactualConfig
from iddqn_sumo.runs import TrainConfig, Trainer
from iddqn_sumo.schedules import InterventionConfig

pytestmark = pytest.mark.sumo


def cfg_thresholds() -> tuple[int, ...]:
    from iddqn_sumo.epm.config import EPMConfig

    return EPMConfig.tiny().predictive.route_thresholds


def test_collect_train_evaluate_write_the_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # on a shared 2-core machine two threads make the tiny networks ~10x slower
    run = tmp_path / "run"
    cfg = replace(
        TrainConfig.preset("tiny"), total_steps=240, learning_starts=10_000,
        interventions=InterventionConfig(h_freq=120, h_steps=40), counterfactual=CounterfactualConfig(chunk=32),
    )  # fmt: skip
    run.mkdir()
    save_toml(cfg, run / "config.toml")
    Trainer(cfg, run).run(progress=False)
    try:
        assert main(["collect", str(run), "--crashes", "6", "--explore", "0.2", "--no-progress"]) == 0
        rates = json.loads((run / "epm" / "explore" / "collect.json").read_text())
        assert rates["crashes"] == 6 and rates["root_episodes"] < rates["episodes"]  # it stopped there, with branches
        assert 0 < rates["crash_rate"] < rates["crash_within_4_rate"] < 1
        test = run / "epm" / "test_coastal"  # --test: the testing env (the new coastal) into its default folder
        args = ["collect", str(run), "--test", "--episodes", "2", "--no-progress", "--branches", "1"]
        assert main(args) == 0
        assert main(args) == 2  # a second collect into the same store refuses and writes nothing
        assert "already holds a store" in capsys.readouterr().err
        assert main(["evaluate", str(run), "--no-progress"]) == 2  # no models yet: one line, exit 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "epm train" in err[0]
        assert main(["train", str(run), "--preset", "tiny", "--epochs", "1", "--threads", "1", "--no-progress"]) == 0
        assert json.loads((test / "collect.json").read_text())["scenario"] == "coastal"
        assert main(["evaluate", str(run), "--no-progress"]) == 0  # finds RUN/epm/test_coastal by itself
        models = torch.load(run / "epm" / "models.pt", weights_only=True)
        assert models["route_reward"]["threshold"] in cfg_thresholds()  # train fitted the route reward and stored it
        assert main(["evaluate", str(run), "--no-progress", "--reward-from", "route"]) == 0
        routed = json.loads((run / "epm" / "report.json").read_text())
        assert routed["reward_from"] == "route" and routed["route_reward"]["fitted_by"] == "train"
        assert {"head_reward_mae", "head_sum_reward_bias"} <= set(routed["table"]["testing env"])
        assert {"ret_mae", "kappa_open", "agreement"} <= set(routed["truth_head"])  # the head's verdicts beside
        assert "with the reward head instead" in (run / "epm" / "report.md").read_text()
        assert main(["evaluate", str(run), "--no-progress", "--reward-from", "head"]) == 0
    finally:
        torch.set_num_threads(threads)
    report = json.loads((run / "epm" / "report.json").read_text())
    assert report["reward_from"] == "head" and "head_reward_mae" not in report["table"]["training env"]
    assert "truth_head" not in report
    assert set(report["table"]) == {"training env", "testing env"}
    assert report["table"]["testing env"]["scenario"] == "coastal"
    for col in report["table"].values():
        assert {"accuracy", "f1", "ssim_loss", "reward_mae", "balanced_accuracy", "base_rate", "bal_f1"} <= set(col)
        assert {"reward_bias", "sum_reward_bias", "frame_mae_ratio"} <= set(col)
    assert "testing env" in report["structured"]  # a collected store: it has structured states
    assert {"bal_f1", "state_mae", "copy_state_mae", "reward_bias"} <= set(report["structured"]["testing env"])
    assert "kappa_open" in report["truth"] and report["algorithm2_long"]["horizon"] == 8
    assert report["algorithm2"]["n"] == 80 and 0 <= report["algorithm2"]["agreement"] <= 1
    assert report["truth"]["matched"] == 80 and 0 <= report["truth"]["verdict_agreement_open"] <= 1
    by_n = {r["horizon"]: r for r in report["truth_horizons"]}  # recorded at N = 4: cut to 2, none at 8
    assert by_n[2]["available"] and by_n[4]["available"] and not by_n[8]["available"]
    assert by_n[4]["verdict_agreement_open"] == report["truth"]["verdict_agreement_open"]
    md = (run / "epm" / "report.md").read_text()
    assert "ours: testing env (coastal)" in md and "Against the truth by horizon N" in md
    assert "| C(s, s') | Accuracy (%) | 93 | 83 |" in md and "true counterfactuals" in md and "kappa" in md
    for g in report["gallery"]:
        assert (run / "epm" / g).read_bytes()[:4] == b"\x89PNG"
