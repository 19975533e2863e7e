"""Studies on Ray and SLURM (submitit's local executor), stopping them, and the committed per-cell export.

The three end-to-end tests run real tiny studies (the tiny preset, a few hundred env steps, one evaluation
episode); Ray and submitit come with the test extra (``.[cluster]``), so CI runs them.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from iddqn_sumo import study as st
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.study_cluster import parse_params
from iddqn_sumo.study_export import export_cell, exported, prepare, small_files

ROOT = Path(__file__).resolve().parent.parent

TWO_CELLS = """
[study]
name = "tiny2"
preset = "tiny"
steps = 200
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
groups = ["methods"]
config = { interventions = { h_freq = 100, h_steps = 20 } }
"""


def _spec(tmp: Path, text: str = TWO_CELLS) -> Path:
    p = tmp / "study.toml"
    p.write_text(text)
    return p


def _study(tmp: Path, *args: str, timeout: int = 600) -> subprocess.CompletedProcess[str]:
    argv = [sys.executable, "-m", "iddqn_sumo.study", "run", str(tmp / "study.toml"), *args]
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)


# --------------------------------------------------------------------------------------------------------------
# unit tests: no SUMO, no cluster


def _fake_complete_cell(out: Path, cell: str) -> Path:
    c = out / "cells" / cell
    run = c / "run" / "residential__ddqn__0__x"
    files = {
        "cell.json": json.dumps({"cell": cell, "variant": "ddqn", "method": "ddqn", "seed": 0}),
        "train.toml": "seed = 0\n", "complete.json": "{}", "stages/train.json": "{}", "logs/train.log": "log",
        "run/residential__ddqn__0__x/config.toml": "seed = 0\n", "run/residential__ddqn__0__x/meta.json": "{}",
        "run/residential__ddqn__0__x/metrics/episodes.csv": "episode\n0\n",
        "run/residential__ddqn__0__x/metrics/greedy_eval/step_00000100.csv": "return\n1\n",
        "run/residential__ddqn__0__x/metrics/.episodes.csv.abc.tmp": "half",
        "run/residential__ddqn__0__x/checkpoints/latest.pt": "big", "run/residential__ddqn__0__x/store/c0.npz": "big",
        "run/residential__ddqn__0__x/tb/events": "big",
        "run/residential__ddqn__0__x/eval/residential/episodes.csv": "return\n1\n",
        "run/residential__ddqn__0__x/eval/residential/summary.json": "{}",
        "run/residential__ddqn__0__x/eval/residential/video/episode_000.mp4": "big",
        "run/residential__ddqn__0__x/eval/suite-g/suite.csv": "level\n0\n",
        "run/residential__ddqn__0__x/epm/report.json": "{}", "run/residential__ddqn__0__x/epm/models.pt": "big",
        "run/residential__ddqn__0__x/epm/gallery/a.png": "big",
    }  # fmt: skip
    for rel, text in files.items():
        (c / rel).parent.mkdir(parents=True, exist_ok=True)
        (c / rel).write_text(text)
    return run


def test_export_keeps_only_the_small_files(tmp_path: Path) -> None:
    out, export = tmp_path / "out", tmp_path / "export"
    _fake_complete_cell(out, "ddqn__s0")
    prepare(export, "[study]\n", tmp_path / "s.toml")
    dst = export_cell(out, export, "ddqn__s0")
    got = sorted(str(p.relative_to(dst)) for p in dst.rglob("*") if p.is_file())
    run = "run/residential__ddqn__0__x"
    assert got == sorted(["cell.json", "train.toml", "complete.json", "stages/train.json", f"{run}/config.toml",
                          f"{run}/meta.json", f"{run}/metrics/episodes.csv",
                          f"{run}/metrics/greedy_eval/step_00000100.csv", f"{run}/eval/residential/episodes.csv",
                          f"{run}/eval/residential/summary.json", f"{run}/eval/suite-g/suite.csv",
                          f"{run}/epm/report.json"])  # fmt: skip
    assert exported(export, "ddqn__s0") and not (export / ".partial").exists()
    assert len(small_files(out / "cells" / "ddqn__s0")) == len(got)
    (dst / "cell.json").write_text("kept")  # an exported cell is never rewritten
    (dst / run / "metrics" / "greedy_eval" / "step_00000100.csv").unlink()  # as an older export kept no curve
    export_cell(out, export, "ddqn__s0")
    assert (dst / "cell.json").read_text() == "kept"
    assert (dst / run / "metrics" / "greedy_eval" / "step_00000100.csv").read_text() == "return\n1\n"  # topped up


def test_export_refuses_incomplete_cells_and_other_studies(tmp_path: Path) -> None:
    out, export = tmp_path / "out", tmp_path / "export"
    _fake_complete_cell(out, "ddqn__s0")
    (out / "cells" / "ddqn__s0" / "complete.json").unlink()
    with pytest.raises(ConfigError, match="not complete"):
        export_cell(out, export, "ddqn__s0")
    prepare(export, "[study]\nname = 'a'\n", tmp_path / "a.toml")
    with pytest.raises(ConfigError, match="holds another study"):
        prepare(export, "[study]\nname = 'b'\n", tmp_path / "b.toml")
    spec = _spec(tmp_path, TWO_CELLS)
    with pytest.raises(ConfigError, match="--export .* holds another study"):  # checked before --out is created
        st.run_study(st.load_study(spec), spec, tmp_path / "new-out", export=export)
    assert not (tmp_path / "new-out").exists()


def test_runner_failures_stay_in_their_cell(tmp_path: Path) -> None:
    s = st.load_study(_spec(tmp_path))
    cell = st.cells(s)[0]
    (tmp_path / "out" / "cells" / cell.id / "cell.json").mkdir(parents=True)  # a directory: the runner's write fails
    res = st.Runner(s, tmp_path / "out", log=lambda line: None).run_cell(cell)
    assert res["status"] == "failed" and "IsADirectoryError" in res["error"]
    assert "Traceback" in (tmp_path / "out" / "cells" / cell.id / "logs" / "runner.log").read_text()


def test_a_stop_file_interrupts_a_running_stage(tmp_path: Path) -> None:
    s = st.load_study(_spec(tmp_path))
    runner = st.Runner(s, tmp_path, log=lambda line: None)
    script = f"import pathlib, time\npathlib.Path({str(runner.stop_file)!r}).write_text('x')\ntime.sleep(600)"
    rc = runner._call([sys.executable, "-c", script], tmp_path / "stage.log")
    assert rc != 0 and runner.stopping()  # SIGINT reached the stage: KeyboardInterrupt in its sleep
    assert "KeyboardInterrupt" in (tmp_path / "stage.log").read_text()


def test_slurm_params() -> None:
    assert parse_params(["slurm_partition=cpu", "timeout_min=600", "mem_gb=7.5"]) == {
        "slurm_partition": "cpu", "timeout_min": 600, "mem_gb": 7.5}  # fmt: skip
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        parse_params(["partition"])


def test_ray_checks_the_shared_filesystem(tmp_path: Path) -> None:
    """ray.init(num_cpus=2) here, one probe per node; in a subprocess, since ray.init leaves C-level signal
    handlers in the process that calls it."""
    pytest.importorskip("ray")
    script = f"""
import ray
from pathlib import Path
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.study_cluster import check_shared
ray.init(num_cpus=2, include_dashboard=False)
check_shared(ray, Path({str(tmp_path)!r}))  # one node, the same disk: it sees both
try:
    check_shared(ray, Path({str(tmp_path)!r}), root=Path({str(tmp_path / "elsewhere")!r}))
except ConfigError as e:
    print("refused:", e)
ray.shutdown()
"""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "refused: Ray node" in r.stdout and "does not see the repository" in r.stdout, r.stdout
    assert not list(tmp_path.glob(".ray-probe-*"))


# --------------------------------------------------------------------------------------------------------------
# tiny studies end to end


@pytest.mark.sumo
def test_ray_study_records_a_failed_cell_goes_on_and_stops_cleanly(tmp_path: Path) -> None:
    """Ray with ray.init(num_cpus=2): one cell fails at once, the other is stopped by SIGTERM to the driver after
    its first checkpoint (the stage checkpoints, nothing is marked done), and a rerun finishes it from there."""
    pytest.importorskip("ray")
    _spec(tmp_path, TWO_CELLS.replace("steps = 200", "steps = 1000").replace("checkpoint_every = 1000",
                                                                              "checkpoint_every = 100"))  # fmt: skip
    out = tmp_path / "out"
    bad, good = out / "cells" / "iddqn-1.0__s0", out / "cells" / "ddqn__s0"
    bad.mkdir(parents=True)
    (bad / "train.toml").write_text("total_steps = [\n")  # its train stage exits 2 at once
    argv = [sys.executable, "-m", "iddqn_sumo.study", "run", str(tmp_path / "study.toml"), "--out", str(out),
            "--ray", "local", "--jobs", "2"]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT), "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    with (tmp_path / "first.log").open("w") as log:
        proc = subprocess.Popen(argv, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            while not list((good / "run").glob("*/checkpoints/step_00000100.pt")):  # its first periodic one
                assert proc.poll() is None, (tmp_path / "first.log").read_text()
                time.sleep(0.1)
            proc.send_signal(signal.SIGTERM)
            rc = proc.wait(timeout=300)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
    first = (tmp_path / "first.log").read_text()
    assert rc in (1, 130) and "ddqn__s0 interrupted" in first, first
    assert ": writing a checkpoint, then exiting" in (good / "logs" / "train.log").read_text()  # SIGINT reached it
    assert not (good / "complete.json").exists() and not (good / "stages" / "train.json").exists()

    r = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 1 and "failed cells: iddqn-1.0__s0" in r.stderr, r.stdout + r.stderr
    assert (good / "complete.json").is_file() and "--resume" in (good / "logs" / "train.log").read_text()
    from iddqn_sumo.rundir import load_checkpoint

    assert int(load_checkpoint(st.find_run(good) / "checkpoints" / "latest.pt")["step"]) == 1000
    assert (st.find_run(good) / "eval" / "residential" / "episodes.csv").is_file()
    assert not (bad / "complete.json").exists() and not (bad / "stages" / "train.json").exists()
    assert "not valid TOML" in (bad / "logs" / "train.log").read_text()
    assert not list(out.glob(".ray-probe-*")) and not (out / ".stop").exists()


@pytest.mark.sumo
def test_slurm_local_executor_runs_a_two_cell_study(tmp_path: Path) -> None:
    pytest.importorskip("submitit")
    _spec(tmp_path)
    out = tmp_path / "out"
    args = ["--out", str(out), "--slurm", "--slurm-executor", "local", "--slurm-param", "timeout_min=30"]
    r = _study(tmp_path, *args)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "submitted 2 cells as array job" in r.stdout and "2 complete" in r.stdout
    for cell in ("ddqn__s0", "iddqn-1.0__s0"):
        d = out / "cells" / cell
        assert (d / "complete.json").is_file() and (d / "stages" / "eval-residential.json").is_file()
        assert "iddqn_sumo.train" in (d / "logs" / "train.log").read_text()
    assert list((out / "slurm").rglob("*_result.pkl"))  # the tasks really went through submitit
    r = _study(tmp_path, *args)  # the same resume rules: nothing left to submit
    assert r.returncode == 0 and "submitted" not in r.stdout and "2 complete" in r.stdout, r.stdout + r.stderr


@pytest.mark.sumo
def test_exported_study_spans_two_machines_and_reports_from_the_export_alone(tmp_path: Path) -> None:
    """Machine A runs one cell, machine B (an empty --out, the export pulled from git) the other; with both run
    folders deleted the report is built from the export alone, and a third run has nothing to do."""
    _spec(tmp_path)
    export = tmp_path / "docs-results" / "tiny2"
    r = _study(tmp_path, "--out", str(tmp_path / "a"), "--export", str(export), "--cells", "ddqn__*")
    assert r.returncode == 0 and "ddqn__s0 exported to" in r.stdout, r.stdout + r.stderr
    assert not (tmp_path / "a" / "cells" / "iddqn-1.0__s0").exists()
    shutil.rmtree(tmp_path / "a")
    r = _study(tmp_path, "--out", str(tmp_path / "b"), "--export", str(export))
    assert r.returncode == 0 and "iddqn-1.0__s0 exported to" in r.stdout, r.stdout + r.stderr
    assert "ddqn__s0" not in r.stdout.replace("iddqn", "")  # exported on A: not run again on B
    shutil.rmtree(tmp_path / "b")
    assert not list(export.rglob("*.pt")) and not list(export.rglob("store"))  # no checkpoints, no stores
    assert all((export / "cells" / c / "complete.json").is_file() for c in ("ddqn__s0", "iddqn-1.0__s0"))

    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    rep = subprocess.run([sys.executable, "-m", "analysis", "report", str(export), "--out", str(tmp_path / "report")],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)  # fmt: skip
    assert rep.returncode == 0, rep.stdout + rep.stderr
    md = (tmp_path / "report" / "report.md").read_text()
    assert "ddqn__s0" in md and "iddqn-1.0__s0" in md and list((tmp_path / "report" / "figures").glob("*.png"))
    assert (tmp_path / "report" / "configs" / "ddqn__s0.toml").is_file()
    r = _study(tmp_path, "--out", str(tmp_path / "c"), "--export", str(export))
    assert r.returncode == 0 and "2 complete" in r.stdout and " start" not in r.stdout, r.stdout + r.stderr
    assert not (tmp_path / "c" / "cells").exists()  # nothing trained again


def test_cells_filter_that_matches_nothing(tmp_path: Path) -> None:
    spec = _spec(tmp_path)
    with pytest.raises(ConfigError, match="matches no cell"):
        st.run_study(st.load_study(spec), spec, tmp_path / "out", only=("pvp__*",))
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    "flags,match",
    [
        (["--slurm", "--slurm-param", "partition"], "--slurm-param 'partition': write KEY=VALUE"),
        (["--slurm-param", "timeout_min=5"], "--slurm-param needs --slurm"),
        (["--ray", "local", "--slurm"], "--ray and --slurm: choose one"),
        (["--cells", "pvp__*"], "matches no cell"),
    ],
)
def test_bad_cluster_flags_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], flags: list[str], match: str
) -> None:
    spec = _spec(tmp_path)
    assert st.main(["run", str(spec), "--out", str(tmp_path / "out"), *flags]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and match in err
    assert not (tmp_path / "out").exists()  # nothing written


def test_slurm_without_sbatch_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                       monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    pytest.importorskip("submitit")
    monkeypatch.setenv("PATH", str(tmp_path))  # no sbatch here
    assert st.main(["run", str(_spec(tmp_path)), "--out", str(tmp_path / "out"), "--slurm"]) == 2
    assert "no sbatch on this machine" in capsys.readouterr().err and not (tmp_path / "out").exists()
