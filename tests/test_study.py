"""The study runner: definitions, cells, and a tiny study that survives a SIGKILL mid-way."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from iddqn_sumo import study as st
from iddqn_sumo.errors import ConfigError

ROOT = Path(__file__).resolve().parent.parent

TINY = """
[study]
name = "tiny"
preset = "tiny"
steps = 250
seeds = [0]
eval_scenarios = ["residential"]
eval_episodes = 1
epm = false
[study.config]
learning_starts = 100
checkpoint_every = 1000
[[variants]]
name = "ddqn"
method = "ddqn"
groups = ["methods"]
[[variants]]
name = "iddqn-1.0"
method = "iddqn"
lambda_h = "1.0"
groups = ["lambda"]
steps = 400
config = { interventions = { h_freq = 200, h_steps = 50 }, checkpoint_every = 100 }
"""


def _write(tmp: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp / name
    p.write_text(text)
    return p


def test_repository_studies_load() -> None:
    paper = st.load_study(ROOT / "studies" / "paper.toml")
    names = [v.name for v in paper.variants]
    for v in ("iddqn-decay", "iddqn-1.0", "iddqn-0.5", "iddqn-adaptive", "ddqn", "dqfd", "hg-dagger", "bc"):
        assert v in names
    assert len(st.cells(paper)) == len(names) * 5 and paper.eval_episodes == 100
    by = {c.id: c for c in st.cells(paper)}
    assert st.train_config(paper, by["abl-delta-0.1__s3"]).env.reward.delta == 0.1
    assert st.train_config(paper, by["abl-xi-1.0__s0"]).env.reward.xi == 1.0
    hf = st.train_config(paper, by["abl-hfreq-x2__s0"]).interventions
    assert (hf.h_freq, hf.h_limit) == (10_000, 10)  # twice as often, twice the budget
    assert st.train_config(paper, by["ddqn__s4"]).seed == 4
    smoke = st.load_study(ROOT / "studies" / "smoke.toml")
    assert {v.method for v in smoke.variants} == {"iddqn", "ddqn", "dqfd", "bc", "hg-dagger"}
    assert len(smoke.seeds) >= 2


def test_pilot_and_main_studies_are_what_their_design_says() -> None:
    pilot = st.load_study(ROOT / "studies" / "pilot.toml")  # docs/results/pilot/README.md
    assert {v.method for v in pilot.variants} == {"iddqn", "ddqn"} and len(pilot.seeds) >= 4
    assert pilot.steps == 100_000 and pilot.eval_episodes >= 50 and "coastal" in pilot.eval_scenarios
    main = st.load_study(ROOT / "studies" / "main.toml")  # issue 21 item 5
    methods = {v.method for v in main.variants}
    assert methods == {"iddqn", "ddqn", "dqfd", "bc", "hg-dagger", "pvp", "rlif"}
    assert not set(pilot.seeds) & set(main.seeds)  # pilot runs never enter the main analysis
    assert main.steps == 100_000 and main.eval_episodes >= 50 and len(main.seeds) >= 5
    assert {"residential", "coastal"} <= set(main.eval_scenarios)
    abl = [c for c in st.cells(main) if c.variant.name.startswith("abl-")]
    assert abl and all(len(c.variant.seeds) >= 3 for c in abl)


def test_stages() -> None:
    s = st.load_study(ROOT / "studies" / "paper.toml")
    by = {c.id: c for c in st.cells(s)}
    assert st.stage_names(s, by["iddqn-decay__s0"]) == ["train", "eval-residential", "eval-coastal", "epm-train",
                                                          "epm-evaluate"]  # fmt: skip
    assert st.stage_names(s, by["bc__s0"]) == ["train", "eval-residential", "eval-coastal"]


@pytest.mark.parametrize(
    "text,match",
    [
        ("[study]\nsteps = 10\n", "at least one"),
        ("[study]\n[[variants]]\nname = 'a'\nmethod = 'nope'\n", "cell a__s0.*unknown method"),
        ("[study]\n[[variants]]\nname = 'a'\nconfig = { env = { reward = { delt = 1 } } }\n", "unknown config key"),
        ("[study]\n[[variants]]\nname = 'a'\n[[variants]]\nname = 'a'\n", "unique"),
        ("[study]\n[[variants]]\nname = 'a/b'\n", "variant name"),
        ("[study]\nbogus = 1\n[[variants]]\nname = 'a'\n", "unknown config key"),
        ("[study\n", "not valid TOML"),
    ],
)
def test_bad_studies(tmp_path: Path, text: str, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        st.load_study(_write(tmp_path, text))


def test_cli_bad_study_one_line(tmp_path: Path) -> None:
    p = _write(tmp_path, "[study]\n[[variants]]\nname = 'a'\nmethod = 'nope'\n")
    r = subprocess.run([sys.executable, "-m", "iddqn_sumo.study", "run", str(p), "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, cwd=ROOT)  # fmt: skip
    assert r.returncode == 2 and r.stderr.startswith("error:") and r.stderr.count("\n") == 1
    assert not (tmp_path / "o").exists()


def test_epm_stage_skipped_when_not_installed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    s = st.load_study(_write(tmp_path, TINY.replace("epm = false", "epm = true")))
    cell = [c for c in st.cells(s) if c.variant.method == "iddqn"][0]
    cdir = tmp_path / "out" / "cells" / cell.id
    (cdir / "run" / "residential__iddqn__0__x").mkdir(parents=True)
    runner = st.Runner(s, tmp_path / "out", log=lambda line: None)
    monkeypatch.setattr(st, "epm_available", lambda: False)
    assert runner._commands(cell, "epm-train", cdir) is None
    monkeypatch.setattr(st, "epm_available", lambda: True)
    assert runner._commands(cell, "epm-evaluate", cdir)[0][-3:] == [
        "evaluate",
        str(cdir / "run" / "residential__iddqn__0__x"),
        "--no-progress",
    ]


def test_epm_variants_and_config(tmp_path: Path) -> None:
    from iddqn_sumo.config import load_toml
    from iddqn_sumo.epm.config import EPMConfig

    text = TINY.replace("epm = false", 'epm = true\nepm_variants = ["iddqn-1.0"]\n'
                        "[study.epm_config]\nmax_transitions = 800\npredictive = { epochs = 1 }")  # fmt: skip
    text += '[[variants]]\nname = "iddqn-0.5"\nmethod = "iddqn"\nlambda_h = "0.5"\n'
    s = st.load_study(_write(tmp_path, text))
    by = {c.id: c for c in st.cells(s)}
    assert st.stage_names(s, by["iddqn-1.0__s0"])[-2:] == ["epm-train", "epm-evaluate"]
    assert st.stage_names(s, by["iddqn-0.5__s0"]) == ["train", "eval-residential"]  # not among epm_variants
    cdir = tmp_path / "out" / "cells" / "iddqn-1.0__s0"
    (cdir / "run" / "residential__iddqn__0__x").mkdir(parents=True)
    argv = st.Runner(s, tmp_path / "out", log=lambda line: None)._commands(by["iddqn-1.0__s0"], "epm-train", cdir)[0]
    assert argv[argv.index("--config") + 1] == str(cdir / "epm.toml")
    cfg = load_toml(EPMConfig, cdir / "epm.toml")  # the fast preset with the study's overrides on top
    fast = EPMConfig.fast()
    assert cfg.max_transitions == 800 and cfg.predictive.epochs == 1
    assert cfg.classifier == fast.classifier and cfg.predictive.channels == fast.predictive.channels
    argv = st.Runner(s, tmp_path / "out", log=lambda line: None)._commands(by["iddqn-1.0__s0"], "epm-evaluate", cdir)[0]
    assert "--test-store" not in argv
    for bad, match in ((TINY.replace("epm = false", 'epm_variants = ["ddqn"]'), "not an iddqn variant"),
                       (TINY.replace("epm = false", "epm_test_episodes = -1"), "epm_test_episodes"),
                       (TINY.replace("epm = false", "[study.epm_config]\nhorizon = 0"), "horizon")):  # fmt: skip
        with pytest.raises(ConfigError, match=match):
            st.load_study(_write(tmp_path, bad, "bad.toml"))


def test_another_study_in_the_same_out_is_refused(tmp_path: Path) -> None:
    a = _write(tmp_path, TINY, "a.toml")
    b = _write(tmp_path, TINY.replace('name = "tiny"', 'name = "other"'), "b.toml")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "study.toml").write_text(b.read_text())
    with pytest.raises(ConfigError, match="another study"):
        st.run_study(st.load_study(a), a, tmp_path / "out")


def _mtimes(cell_dir: Path) -> dict[str, int]:
    return {str(p.relative_to(cell_dir)): p.stat().st_mtime_ns for p in sorted(cell_dir.rglob("*")) if p.is_file()
            and "logs" not in p.parts and p.name != "cell.json"}  # fmt: skip


@pytest.mark.sumo
def test_killed_study_completes_only_the_missing_cell(tmp_path: Path) -> None:
    spec = _write(tmp_path, TINY)
    out = tmp_path / "out"
    argv = [sys.executable, "-m", "iddqn_sumo.study", "run", str(spec), "--out", str(out), "--jobs", "1"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    log = (tmp_path / "first.log").open("wb")
    proc = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    first, second = out / "cells" / "ddqn__s0", out / "cells" / "iddqn-1.0__s0"
    deadline = time.monotonic() + 240
    try:
        # kill the whole process group (runner and its train child) once the second cell's training has written
        # its first periodic checkpoint (step 100 of 400; latest.pt exists from step 0 on)
        while not list((second / "run").glob("*/checkpoints/step_00000100.pt")):
            assert proc.poll() is None, (tmp_path / "first.log").read_text()
            assert time.monotonic() < deadline, "the study did not reach its second cell"
            time.sleep(0.05)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert (first / "complete.json").is_file() and not (second / "complete.json").exists()
    before = _mtimes(first)

    r = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (second / "complete.json").is_file()
    assert _mtimes(first) == before  # the complete cell was not touched again
    assert "ddqn__s0" not in r.stdout  # and not even started
    assert "iddqn-1.0__s0 train start" in r.stdout and "iddqn-1.0__s0 eval-residential done in" in r.stdout
    run = st.find_run(second)
    from iddqn_sumo.runs import load_checkpoint

    assert int(load_checkpoint(run / "checkpoints" / "latest.pt")["step"]) == 400
    assert "--resume" in (second / "logs" / "train.log").read_text()  # continued, not restarted
    assert not (second / "discarded").exists()
    summary = json.loads((run / "eval" / "residential" / "summary.json").read_text())
    assert summary["episodes"] == 1
    # a third run has nothing to do
    r = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "start" not in r.stdout.replace("study tiny", "") and "2 complete" in r.stdout


def test_epm_testing_env_stages(tmp_path: Path) -> None:
    text = TINY.replace("epm = false", "epm = true\nepm_test_episodes = 3").replace(
        'eval_scenarios = ["residential"]', 'eval_scenarios = ["residential", "coastal"]'
    )
    s = st.load_study(_write(tmp_path, text))
    cell = [c for c in st.cells(s) if c.variant.method == "iddqn"][0]
    assert st.stage_names(s, cell)[-3:] == ["epm-train", "epm-collect-coastal", "epm-evaluate"]
    cdir = tmp_path / "out" / "cells" / cell.id
    run = cdir / "run" / "residential__iddqn__0__x"
    (run / "epm" / "test_coastal").mkdir(parents=True)  # left by a collection that was killed
    runner = st.Runner(s, tmp_path / "out", log=lambda line: None)
    argv = runner._commands(cell, "epm-collect-coastal", cdir)[0]
    assert argv[3:] == ["collect", str(run), "--scenario", "coastal", "--episodes", "3", "--out",
                        str(run / "epm" / "test_coastal"), "--no-progress"]  # fmt: skip
    assert not (run / "epm" / "test_coastal").exists()
    argv = runner._commands(cell, "epm-evaluate", cdir)[0]
    assert argv[argv.index("--test-store") + 1] == str(run / "epm" / "test_coastal")


STAGE = """
import sys, time
from pathlib import Path
flags, stage, role = Path(sys.argv[1]), sys.argv[2], sys.argv[3]
flags.mkdir(exist_ok=True)
if role == "train":
    sys.exit(3 if list(flags.glob("start_*")) else 0)  # nothing after train may have started yet
if role == "last":  # epm-evaluate: every other stage has ended
    sys.exit(0 if len(list(flags.glob("done_*"))) == int(sys.argv[4]) else 4)
(flags / f"start_{stage}").touch()
deadline = time.monotonic() + 120
while len(list(flags.glob("start_*"))) < 2:  # meet a second stage of this cell running at the same time
    if time.monotonic() > deadline:
        sys.exit(5)
    time.sleep(0.02)
(flags / f"done_{stage}").touch()
sys.exit(int(sys.argv[4]) if len(sys.argv) > 4 else 0)
"""


@pytest.mark.parametrize("fail", [False, True])
def test_stage_jobs_run_a_trained_cells_stages_side_by_side(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, fail: bool
) -> None:
    """--stage-jobs 2: train first, then evaluations, EPM training and collections two at a time (each stage below
    waits for a second one to start), epm-evaluate after all of them; a failing stage fails the cell and
    epm-evaluate never starts."""
    text = TINY.replace("epm = false", "epm = true\nepm_test_episodes = 3").replace(
        'eval_scenarios = ["residential"]', 'eval_scenarios = ["residential", "coastal"]'
    )
    s = st.load_study(_write(tmp_path, text))
    cell = [c for c in st.cells(s) if c.variant.method == "iddqn"][0]
    names = st.stage_names(s, cell)
    middle = names[1:-1]
    assert names[0] == "train" and names[-1] == "epm-evaluate" and len(middle) == 4
    flags, script = tmp_path / "flags", tmp_path / "stage.py"
    script.write_text(STAGE)

    def commands(self: st.Runner, c: st.Cell, stage: str, cell_dir: Path) -> list[list[str]]:
        role = "train" if stage == "train" else "last" if stage == "epm-evaluate" else "middle"
        extra = [str(len(middle))] if role == "last" else ["1"] if fail and stage == "epm-train" else []
        return [[sys.executable, str(script), str(flags), stage, role, *extra]]

    monkeypatch.setattr(st.Runner, "_commands", commands)
    monkeypatch.setattr(st.Runner, "_check_trained", lambda self, c, d: None)
    lines: list[str] = []
    res = st.Runner(s, tmp_path / "out", log=lines.append, stage_jobs=2).run_cell(cell)
    stages = tmp_path / "out" / "cells" / cell.id / "stages"
    if not fail:
        assert res["status"] == "complete", lines
        assert sorted(p.stem for p in stages.glob("*.json")) == sorted(names)
    else:
        assert res["status"] == "failed" and res["stage"] == "epm-train", lines
        assert not (stages / "epm-evaluate.json").exists() and not (stages / "epm-train.json").exists()
        assert not any("epm-evaluate start" in line for line in lines)
    with pytest.raises(ConfigError, match="--stage-jobs must be >= 1"):
        st.run_study(s, tmp_path / "s.toml", tmp_path / "out2", stage_jobs=0)
