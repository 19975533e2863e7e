"""Provenance, stop signals and the small file fixes of issue 20, without SUMO: ``meta.json`` sessions, SIGTERM and
SIGHUP handled as Ctrl-C (and an ignored SIGHUP left ignored), folders checked writable before work, the folder
fsync after an atomic rename, a full disk named, analysis reading torn CSVs, and no empty report folder."""

from __future__ import annotations

import argparse
import errno
import json
import os
import signal
import time
from pathlib import Path

import pytest

from iddqn_sumo import runfiles
from iddqn_sumo.cli import run_cli
from iddqn_sumo.provenance import PACKAGES, RunMeta, git_commit, git_state
from iddqn_sumo.runfiles import RunFileError, atomic_write_text, check_writable
from iddqn_sumo.stopsignals import on_stop


def test_meta_json_has_one_entry_per_session(tmp_path: Path) -> None:
    meta = RunMeta(tmp_path / "meta.json")
    meta.start(["python", "-m", "iddqn_sumo.train", "residential"], 0)
    first = json.loads((tmp_path / "meta.json").read_text())["sessions"]
    assert len(first) == 1 and first[0]["outcome"] == "running" and first[0]["stopped"] is None
    meta.stop(300, "stopped (SIGTERM)")
    meta = RunMeta(tmp_path / "meta.json")  # the resume: a new process
    meta.start(["python", "-m", "iddqn_sumo.train", "--resume", "RUN"], 300)
    meta.stop(600, "finished")
    sessions = json.loads((tmp_path / "meta.json").read_text())["sessions"]
    assert [s["outcome"] for s in sessions] == ["stopped (SIGTERM)", "finished"]
    assert [(s["step_start"], s["step_end"]) for s in sessions] == [(0, 300), (300, 600)]
    s = sessions[1]
    assert s["argv"][-2:] == ["--resume", "RUN"] and s["pid"] == os.getpid() and s["cwd"] == os.getcwd()
    assert s["started"] <= s["stopped"] and s["python"] and {"host", "platform", "cpus"} <= set(s["machine"])
    assert set(s["packages"]) <= set(PACKAGES) and "numpy" in s["packages"]
    commit, dirty = git_state()
    assert (s["commit"], s["dirty"]) == (commit, dirty)
    assert git_commit() == (commit + ("-dirty" if dirty else "") if commit else "")


def test_an_unreadable_meta_json_never_stops_a_run(tmp_path: Path) -> None:
    (tmp_path / "meta.json").write_text("{not json")
    meta = RunMeta(tmp_path / "meta.json")
    meta.start(["x"], 0)
    assert len(json.loads((tmp_path / "meta.json").read_text())["sessions"]) == 1


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_interrupt_a_command_like_ctrl_c(
    sig: signal.Signals, capsys: pytest.CaptureFixture[str]
) -> None:
    def command(args: argparse.Namespace) -> int:
        os.kill(os.getpid(), sig)
        time.sleep(5)  # the handler raises KeyboardInterrupt here
        return 0

    # from the default disposition: under nohup (SIGHUP ignored) the command rightly keeps running (next test)
    old = signal.signal(sig, signal.SIG_DFL)
    try:
        assert run_cli(argparse.ArgumentParser(prog="cmd"), command, []) == 130
        assert capsys.readouterr().err.strip() == f"interrupted ({sig.name})"
        assert signal.getsignal(sig) == signal.SIG_DFL  # restored afterwards
    finally:
        signal.signal(sig, old)


def test_an_ignored_sighup_stays_ignored() -> None:
    """``nohup``: the command keeps running when the terminal goes away."""
    seen: list[int] = []
    old = signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:
        with on_stop(lambda s, f: seen.append(s)):
            assert signal.getsignal(signal.SIGHUP) == signal.SIG_IGN
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(0.1)
        assert seen == [signal.SIGTERM] and signal.getsignal(signal.SIGHUP) == signal.SIG_IGN
    finally:
        signal.signal(signal.SIGHUP, old)


def test_the_study_runner_stops_on_sigterm(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """SIGTERM reaches the runner's interrupt (which SIGINTs every running stage), as Ctrl-C does."""
    from iddqn_sumo import study as st

    spec = tmp_path / "s.toml"
    spec.write_text('[study]\nname = "t"\npreset = "tiny"\nsteps = 10\nseeds = [0]\nepm = false\n'
                    '[[variants]]\nname = "ddqn"\nmethod = "ddqn"\n')  # fmt: skip

    def cell(self: st.Runner, c: st.Cell) -> dict[str, str]:
        os.kill(os.getpid(), signal.SIGTERM)
        return {"cell": c.id, "status": "interrupted" if self.stop.wait(10) else "ran on"}

    monkeypatch.setattr(st.Runner, "run_cell", cell)
    results = st.run_study(st.load_study(spec), spec, tmp_path / "out", log=lambda line: None)
    assert [r["status"] for r in results] == ["interrupted"]
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL


def test_check_writable_creates_nothing(tmp_path: Path) -> None:
    check_writable(tmp_path / "new" / "deeper", "--out")
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "file").write_text("x")
    with pytest.raises(RunFileError, match=r"--out .*file/x: .*file is a file, not a folder; give a writable --out"):
        check_writable(tmp_path / "file" / "x", "--out")


def test_atomic_writes_fsync_the_folder_after_the_rename(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    synced: list[str] = []
    real = os.fsync

    def fsync(fd: int) -> None:
        synced.append(os.readlink(f"/proc/self/fd/{fd}"))
        real(fd)

    monkeypatch.setattr(runfiles.os, "fsync", fsync)
    atomic_write_text(tmp_path / "a.txt", "hello")
    assert synced[-1] == str(tmp_path) and synced[0].startswith(str(tmp_path / ".a.txt."))


def test_a_full_disk_names_the_file_and_leaves_no_temp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def full(fd: int) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(runfiles.os, "fsync", full)
    with pytest.raises(RunFileError, match=r"^no space left on the device of .*a\.txt; free some space"):
        atomic_write_text(tmp_path / "a.txt", "hello")
    assert list(tmp_path.iterdir()) == []


def test_analysis_reads_csvs_through_the_torn_tail_rule(tmp_path: Path) -> None:
    from analysis.runs import read_csv

    (tmp_path / "episodes.csv").write_text("episode,return\r\n0,1.5\r\n1,2.5\r\n2,3")  # a run still writing row 2
    cols = read_csv(tmp_path / "episodes.csv")
    assert cols["episode"].tolist() == [0.0, 1.0] and cols["return"].tolist() == [1.5, 2.5]


def test_a_failed_report_leaves_no_report_folder(tmp_path: Path) -> None:
    from analysis.report import write_report
    from iddqn_sumo.errors import ConfigError

    (tmp_path / "not-a-study").mkdir()
    with pytest.raises(ConfigError, match="not a study output folder"):
        write_report(tmp_path / "not-a-study", tmp_path / "report")
    assert not (tmp_path / "report").exists()
    (tmp_path / "kept").mkdir()  # a folder that existed before stays
    with pytest.raises(ConfigError):
        write_report(tmp_path / "not-a-study", tmp_path / "kept")
    assert (tmp_path / "kept").is_dir()
