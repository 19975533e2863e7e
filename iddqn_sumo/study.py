"""``python -m iddqn_sumo.study run STUDY.toml --out DIR [--jobs N | --ray ADDRESS | --slurm] [--export DIR]``.

A study (``studies/*.toml``) lists *variants* (a method, a lambda_h schedule, TrainConfig overrides such as the
reward's delta / beta / xi or the intervention schedule, the figure groups it belongs to) and seeds; every
(variant, seed) pair is a *cell*. A cell has stages, each a separate process of the ordinary commands:

1. ``train``: ``python -m iddqn_sumo.train`` with the cell's own config TOML (``DIR/cells/{cell}/train.toml``) into
   ``DIR/cells/{cell}/run/`` (one run folder inside); a run folder left by a killed study is continued with
   ``--resume``;
2. ``eval-{scenario}`` for every evaluation scenario: ``python -m iddqn_sumo.evaluate``;
3. ``epm-train`` and ``epm-evaluate`` for iDDQN cells: ``python -m iddqn_sumo.epm`` (reported as skipped when
   the module is not installed, or when the study sets ``epm = false``).

Each finished stage writes ``DIR/cells/{cell}/stages/{stage}.json`` atomically, and a cell whose stages all
finished writes ``DIR/cells/{cell}/complete.json``; a rerun skips finished stages and complete cells, so a killed
study continues where it stopped. Stage output goes to ``DIR/cells/{cell}/logs/{stage}.log``; one progress line per
stage start and finish goes to stdout. Locally, ``--jobs`` cells run at a time (a thread pool, one subprocess per
stage); with ``--ray ADDRESS`` (``local`` starts Ray here with ``--jobs`` cells at a time) every cell is a Ray task,
with ``--slurm`` a task of a SLURM array job (:mod:`iddqn_sumo.study_cluster`), running the same stages on a
cluster node (the repository and ``DIR`` must be at the same paths there, e.g. on shared storage; checked).
A cell that fails is recorded as failed and the others go on. Ctrl-C, SIGTERM or SIGHUP stops the running stages
(training writes its checkpoint; on a cluster through ``DIR/.stop``) and marks nothing finished that was
interrupted. ``--export EXPORT`` copies every complete cell's small results into a committed folder
(:mod:`iddqn_sumo.study_export`) and counts the cells found there as complete.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import contextlib
import fnmatch
import functools
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .cli import run_cli
from .config import check, save_toml
from .errors import ConfigError, IddqnSumoError
from .provenance import git_commit
from .rundir import RunDir, load_checkpoint
from .runfiles import atomic_write_text
from .study_cluster import SlurmOptions, check_backend, parse_params, run_ray, run_slurm, stop_on_signals
from .study_config import (
    CELL_NAME,
    PRESETS,
    Cell,
    StudyConfig,
    VariantConfig,
    cells,
    epm_available,
    epm_config,
    epm_test_scenarios,
    load_study,
    stage_names,
    train_config,
)
from .study_export import export_cell, exported, prepare

__all__ = [
    "CELL_NAME", "PRESETS", "Cell", "Runner", "SlurmOptions", "StudyConfig", "VariantConfig", "cells", "epm_available",
    "epm_config", "epm_test_scenarios", "find_run", "git_commit", "load_study", "main", "run_study", "stage_names",
    "train_config",
]  # fmt: skip

STOP_FILE = ".stop"
"""Written into ``--out`` by a driver that stops; every runner (on any node) stops its stages when it sees it."""
POLL_S = 0.5
"""Seconds between two looks at the stop flag while a stage runs (s)."""
STAGE_GRACE_S = 120.0
"""Seconds a stage gets after SIGINT before it is killed, when the runner itself is torn down (s)."""

# --------------------------------------------------------------------------------------------------------------
# one cell


def find_run(cell_dir: Path) -> Path | None:
    """The run folder train made inside ``cell_dir/run`` (None before the first start)."""
    root = cell_dir / "run"
    runs = sorted(p for p in root.iterdir() if p.is_dir()) if root.is_dir() else []
    if not runs:
        return None
    if len(runs) > 1:
        raise ConfigError(f"{root} holds {len(runs)} run folders; a cell has one, remove the extra ones")
    return runs[0]


class Runner:
    """Runs cells' stages as subprocesses and keeps the markers; shared by the local pool and the Ray tasks."""

    def __init__(
        self, study: StudyConfig, out: Path, log: Callable[[str], None] | None = None, stage_jobs: int = 1
    ) -> None:
        self.study = study
        self.out = out
        self.stage_jobs = stage_jobs
        """Stages of one cell at a time once it is trained (its evaluations, EPM training and collections do not
        depend on each other; ``epm-evaluate`` waits for them all); 1 = every stage after the one before."""
        self.stop = threading.Event()
        self.stop_file = out / STOP_FILE
        self._procs: set[subprocess.Popen[bytes]] = set()
        self._lock = threading.RLock()  # re-entrant: a signal handler may log while this thread logs
        self._log = log or (lambda line: print(line, flush=True))

    def say(self, line: str) -> None:
        with self._lock:
            self._log(f"[{time.strftime('%H:%M:%S')}] {line}")

    def interrupt(self) -> None:
        """Stop: running stages get SIGINT within :data:`POLL_S` (training checkpoints), nothing new starts."""
        self.stop.set()

    def stopping(self) -> bool:
        """Whether to stop: :meth:`interrupt` was called here, or a driver elsewhere wrote ``--out/.stop``."""
        if not self.stop.is_set() and self.stop_file.exists():
            self.stop.set()
        return self.stop.is_set()

    def _wait(self, proc: subprocess.Popen[bytes]) -> int:
        """Wait for a stage; once stopping, send it SIGINT (once) and wait for it to finish its checkpoint."""
        signalled = False
        try:
            while True:
                try:
                    return proc.wait(timeout=POLL_S)
                except subprocess.TimeoutExpired:
                    if not signalled and self.stopping():
                        proc.send_signal(signal.SIGINT)
                        signalled = True
        except BaseException:  # KeyboardInterrupt / SystemExit in this thread: do not orphan the stage
            self.stop.set()
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                try:
                    proc.wait(timeout=STAGE_GRACE_S)
                except subprocess.TimeoutExpired:
                    proc.kill()
            raise

    def _env(self) -> dict[str, str]:
        env = dict(os.environ)
        if self.study.threads_per_job > 0:
            for k in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
                env[k] = str(self.study.threads_per_job)
        root = str(Path(__file__).resolve().parent.parent)
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        return env

    def _call(self, argv: list[str], log: Path) -> int:
        log.parent.mkdir(parents=True, exist_ok=True)
        with log.open("ab") as fh:
            fh.write(f"$ {' '.join(argv)}\n".encode())
            fh.flush()
            proc = subprocess.Popen(argv, stdout=fh, stderr=subprocess.STDOUT, env=self._env())
            with self._lock:
                self._procs.add(proc)
            try:
                rc = self._wait(proc)
            finally:
                with self._lock:
                    self._procs.discard(proc)
        return rc

    def _commands(self, cell: Cell, stage: str, cell_dir: Path) -> list[list[str]] | None:
        py = sys.executable
        if stage == "train":
            run = find_run(cell_dir)
            if run is not None and not RunDir(run).is_run():
                if any(run.iterdir()):
                    raise ConfigError(f"{run} has files but no config.toml; remove it to restart this cell")
                run.rmdir()  # killed between train's mkdir and its config write: nothing in it
                run = None
            if run is not None and not RunDir(run).latest.is_file():
                # killed before the first checkpoint: train cannot resume it (and would drop every record after
                # the missing checkpoint anyway); keep it aside and start the cell's training afresh
                aside = cell_dir / "discarded" / f"{run.name}.{time.strftime('%Y%m%d-%H%M%S')}"
                aside.parent.mkdir(parents=True, exist_ok=True)
                run.rename(aside)
                self.say(f"{cell.id} train: {run.name} had no checkpoint yet; moved to {aside}, starting afresh")
                run = None
            if run is not None:
                return [[py, "-m", "iddqn_sumo.train", "--resume", str(run), "--no-progress"]]
            argv = [py, "-m", "iddqn_sumo.train", self.study.train_scenario, "--config", str(cell_dir / "train.toml"),
                    "--out", str(cell_dir / "run"), "--no-progress"]  # fmt: skip
            if cell.variant.lambda_h:
                argv += ["--lambda-h", cell.variant.lambda_h]
            return [argv]
        run = find_run(cell_dir)
        if run is None:
            raise ConfigError(f"cell {cell.id}: no run folder in {cell_dir / 'run'}")
        if stage.startswith("eval-"):
            scen = stage.removeprefix("eval-")
            return [[py, "-m", "iddqn_sumo.evaluate", scen, "--run", str(run), "--episodes",
                     str(self.study.eval_episodes), "--workers", str(self.study.eval_workers)]]  # fmt: skip
        if not epm_available():
            return None
        if stage == "epm-train":
            path = self.out / "cells" / cell.id / "epm.toml"
            if not path.is_file():
                save_toml(epm_config(self.study), path)
            return [[py, "-m", "iddqn_sumo.epm", "train", str(run), "--config", str(path), "--no-progress"]]
        if stage.startswith("epm-collect-"):
            scen = stage.removeprefix("epm-collect-")
            out = RunDir(run).epm_test(scen)
            if out.exists():  # a collection that did not finish (its stage has no marker): start it again
                shutil.rmtree(out)
            return [[py, "-m", "iddqn_sumo.epm", "collect", str(run), "--scenario", scen, "--episodes",
                     str(self.study.epm_test_episodes), "--out", str(out), "--no-progress"]]  # fmt: skip
        tests = [a for s in epm_test_scenarios(self.study) for a in ("--test-store", str(RunDir(run).epm_test(s)))]
        return [[py, "-m", "iddqn_sumo.epm", "evaluate", str(run), *tests, "--no-progress"]]

    def _check_trained(self, cell: Cell, cell_dir: Path) -> None:
        """An RL run that exited 0 must have reached its total steps (train also exits 0 after a Ctrl-C)."""
        from .runs import RL_METHODS

        run = find_run(cell_dir)
        if run is None or cell.variant.method not in RL_METHODS:
            return
        step = int(load_checkpoint(RunDir(run).latest)["step"])
        if step < cell.steps:
            raise ConfigError(f"cell {cell.id}: training stopped at step {step} of {cell.steps}; rerun the study")

    def run_cell(self, cell: Cell) -> dict[str, Any]:
        """All stages of one cell that have not finished yet; returns the cell's status (a failure does not raise)."""
        try:
            return self._run_cell(cell)
        except IddqnSumoError as e:
            self.say(f"{cell.id} FAILED: {e}")
            return {"cell": cell.id, "status": "failed", "error": str(e)}
        except Exception as e:  # a bug or an OS error of the runner itself: this cell fails, the others go on
            log = self.out / "cells" / cell.id / "logs" / "runner.log"
            with contextlib.suppress(OSError):
                log.parent.mkdir(parents=True, exist_ok=True)
                with log.open("a") as fh:
                    traceback.print_exc(file=fh)
            self.say(f"{cell.id} FAILED: {type(e).__name__}: {e} (traceback in {log})")
            return {"cell": cell.id, "status": "failed", "error": f"{type(e).__name__}: {e}"}

    def _run_stage(
        self, cell: Cell, stage: str, cell_dir: Path, halt: threading.Event
    ) -> tuple[str, dict[str, Any] | None]:
        """One stage of a cell unless its marker says it finished: its status, and the cell's status where the
        stage ends the cell (failed, interrupted) or did not start because another stage did."""
        marker = cell_dir / "stages" / f"{stage}.json"
        if marker.is_file():
            return json.loads(marker.read_text())["status"], None
        if self.stopping() or halt.is_set():
            return "interrupted", {"cell": cell.id, "status": "interrupted"}
        cmds = self._commands(cell, stage, cell_dir)
        t0 = time.perf_counter()
        if cmds is None:
            self.say(f"{cell.id} {stage} skipped (iddqn_sumo.epm is not installed)")
            return "skipped", None  # no marker: a later rerun with the EPM installed runs it
        self.say(f"{cell.id} {stage} start")
        for argv in cmds:
            rc = self._call(argv, cell_dir / "logs" / f"{stage}.log")
            if self.stopping():
                halt.set()
                self.say(f"{cell.id} {stage} interrupted after {time.perf_counter() - t0:.1f} s")
                return "interrupted", {"cell": cell.id, "status": "interrupted"}
            if rc != 0:
                halt.set()
                self.say(f"{cell.id} {stage} FAILED (exit {rc}) after {time.perf_counter() - t0:.1f} s; "
                         f"see {cell_dir / 'logs' / f'{stage}.log'}")  # fmt: skip
                return "failed", {"cell": cell.id, "status": "failed", "stage": stage, "rc": rc}
        if stage == "train":
            self._check_trained(cell, cell_dir)
        elapsed = time.perf_counter() - t0
        atomic_write_text(marker, json.dumps({"status": "done", "elapsed_s": round(elapsed, 3)}) + "\n")
        self.say(f"{cell.id} {stage} done in {elapsed:.1f} s")
        return "done", None

    def _run_cell(self, cell: Cell) -> dict[str, Any]:
        cell_dir = self.out / "cells" / cell.id
        done_path = cell_dir / "complete.json"
        if done_path.is_file():
            return {"cell": cell.id, "status": "complete", "skipped": True}
        if self.stopping():
            return {"cell": cell.id, "status": "interrupted"}
        (cell_dir / "stages").mkdir(parents=True, exist_ok=True)
        cfg = train_config(self.study, cell)
        if not (cell_dir / "train.toml").is_file():
            save_toml(cfg, cell_dir / "train.toml")
        meta = {"cell": cell.id, "variant": cell.variant.name, "label": cell.variant.label or cell.variant.name,
                "method": cell.variant.method, "lambda_h": cell.variant.lambda_h, "seed": cell.seed,
                "steps": cell.steps, "groups": list(cell.variant.groups), "config": cell.variant.config}  # fmt: skip
        old = json.loads((cell_dir / "cell.json").read_text()) if (cell_dir / "cell.json").is_file() else {}
        commits = list(old.get("commits", []))  # every commit that ran a stage of this cell, oldest first
        meta["commits"] = commits + [c for c in [git_commit()] if c and c not in commits]
        atomic_write_text(cell_dir / "cell.json", json.dumps(meta, indent=2) + "\n")
        names = stage_names(self.study, cell)
        if self.stage_jobs > 1:  # train; then every stage but epm-evaluate side by side; then epm-evaluate
            last = [n for n in names[1:] if n == "epm-evaluate"]
            groups = [names[:1], [n for n in names[1:] if n not in last], last]
        else:
            groups = [[n] for n in names]
        stages: dict[str, str] = {}
        halt = threading.Event()  # a stage of this cell failed or was interrupted: start no other
        for group in (g for g in groups if g):
            with cf.ThreadPoolExecutor(max_workers=min(self.stage_jobs, len(group))) as pool:
                outcomes = list(pool.map(lambda stage: self._run_stage(cell, stage, cell_dir, halt), group))
            stages.update((stage, status) for stage, (status, _) in zip(group, outcomes, strict=True))
            ended = sorted((res for _, res in outcomes if res is not None), key=lambda r: r["status"] != "failed")
            if ended:  # a failure before the stages it halted
                return ended[0]
        if "skipped" in stages.values():
            return {"cell": cell.id, "status": "epm-skipped", "stages": stages}
        atomic_write_text(done_path, json.dumps({"cell": cell.id, "stages": stages}, indent=2) + "\n")
        return {"cell": cell.id, "status": "complete", "stages": stages}


def _task_runner(study: StudyConfig, out: str) -> Runner:
    """The runner of a Ray or SLURM task; this node must see the driver's ``--out``."""
    if not (Path(out) / "study.toml").is_file():
        raise ConfigError(f"node {socket.gethostname()} does not see --out {out} (no study.toml there); put the "
                          "repository and --out on storage every node mounts at the same path")  # fmt: skip
    return Runner(study, Path(out))


def cell_task(study: StudyConfig, out: str, cell: Cell) -> dict[str, Any]:
    """Body of a Ray task: the same stages as locally, on the node Ray chose.

    A Ray worker blocks SIGINT, and a child inherits the mask: unblocked while the stages run, so they can be
    stopped (training checkpoints on SIGINT)."""
    previous = signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT, signal.SIGTERM])
    try:
        return _task_runner(study, out).run_cell(cell)
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def slurm_cell_task(study: StudyConfig, out: str, cell: Cell) -> dict[str, Any]:
    """Body of a SLURM array task: :func:`cell_task`, with SIGTERM (scancel, preemption), SIGINT and SIGUSR2 (the
    time limit's warning) stopping the stages cleanly (training checkpoints; a rerun continues)."""
    runner = _task_runner(study, out)
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGUSR2):
        signal.signal(sig, lambda s, f: runner.interrupt())
    return runner.run_cell(cell)


def _export_finished(runner: Runner, export: Path | None, res: dict[str, Any]) -> None:
    """On the driver, as a cell comes back complete: copy its small results into ``export``."""
    if export is None or res["status"] != "complete":
        return
    try:
        dst = export_cell(runner.out, export, res["cell"])
    except (OSError, IddqnSumoError) as e:
        runner.say(f"{res['cell']} export FAILED: {e}")
        res.update(status="failed", error=f"export to {export}: {e}")
        return
    runner.say(f"{res['cell']} exported to {dst}")


def _run_local(runner: Runner, todo: list[Cell], jobs: int, finished: Callable[[dict[str, Any]], None]) -> list[Any]:
    results = []
    with cf.ThreadPoolExecutor(max_workers=jobs) as pool:
        for fut in cf.as_completed([pool.submit(runner.run_cell, c) for c in todo]):
            res = fut.result()
            finished(res)
            results.append(res)
    return results


def _claim(out: Path, text: str, study_path: Path, export: Path | None) -> None:
    """``out`` (and ``export``) hold this study, or nothing yet: both are checked before either is written."""
    copy = out / "study.toml"
    if copy.is_file() and copy.read_text(encoding="utf-8") != text:
        raise ConfigError(f"{out} holds another study ({copy} differs from {study_path}); use another --out")
    if export is not None:
        prepare(export, text, study_path)
    out.mkdir(parents=True, exist_ok=True)
    if not copy.is_file():
        atomic_write_text(copy, text)


def run_study(
    study: StudyConfig, study_path: Path, out: Path, jobs: int = 1, ray_address: str | None = None,
    log: Callable[[str], None] | None = None, *, export: Path | None = None, slurm: SlurmOptions | None = None,
    only: tuple[str, ...] = (), stage_jobs: int = 1,
) -> list[dict[str, Any]]:  # fmt: skip
    """Run every cell not yet complete (in ``out`` or in ``export``), only those matching a glob of ``only`` if
    given; returns one status per cell."""
    check(jobs >= 1 and stage_jobs >= 1, f"--jobs and --stage-jobs must be >= 1 (got {jobs}, {stage_jobs})")
    check(ray_address is None or slurm is None, "--ray and --slurm: choose one")
    every = [c for c in cells(study) if not only or any(fnmatch.fnmatchcase(c.id, g) for g in only)]
    check(bool(every), f"--cells {' '.join(only)} matches no cell of the study (study list shows them)")
    check_backend(ray_address, slurm)
    _claim(out, study_path.read_text(encoding="utf-8"), study_path, export)
    runner = Runner(study, out, log, stage_jobs)
    runner.stop_file.unlink(missing_ok=True)  # left by a study that was stopped
    done = [c for c in every if export is not None and exported(export, c.id)]
    complete = [c for c in every if c not in done and (out / "cells" / c.id / "complete.json").is_file()]
    todo = [c for c in every if c not in done and c not in complete]
    where = f"Ray {ray_address}" if ray_address else f"submitit {slurm.cluster}" if slurm else f"{jobs} at a time"
    runner.say(f"study {study.name}: {len(every)} cells ({len(done)} exported, {len(complete)} complete here), "
               f"{where} -> {out}")  # fmt: skip
    finished = functools.partial(_export_finished, runner, export)
    results = [{"cell": c.id, "status": "complete", "skipped": True} for c in complete]
    for res in results:  # complete before --export was given: export them now
        finished(res)
    with stop_on_signals(runner):
        if ray_address is not None:
            results += run_ray(runner, todo, ray_address, jobs, cell_task, finished)
        elif slurm is not None:
            results += run_slurm(runner, todo, slurm, slurm_cell_task, finished)
        else:
            results += _run_local(runner, todo, jobs, finished)
    results += [{"cell": c.id, "status": "complete", "skipped": True, "exported": True} for c in done]
    order = {c.id: i for i, c in enumerate(every)}
    return sorted(results, key=lambda r: order[r["cell"]])


# --------------------------------------------------------------------------------------------------------------
# command line


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m iddqn_sumo.study", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run every cell that is not complete")
    r.add_argument("study", type=Path, help="a study TOML (studies/paper.toml, studies/smoke.toml)")
    r.add_argument("--out", type=Path, required=True, help="study output folder (cells/, study.toml)")
    r.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                   help="cells at a time on this machine (default 2, or 1 on one core: with threads_per_job = 1 the "
                   "fastest measured on 2 cores, docs/study.md)")  # fmt: skip
    r.add_argument("--stage-jobs", type=int, default=1, help="stages of one cell at a time once it is trained (its "
                   "evaluations, EPM training and collections side by side; local runs; default 1)")  # fmt: skip
    r.add_argument("--ray", default=None, metavar="ADDRESS",
                   help="run cells as Ray tasks ('local': start Ray here with --jobs cells at a time)")  # fmt: skip
    r.add_argument("--slurm", action="store_true", help="submit the cells as a SLURM array job (submitit)")
    r.add_argument("--slurm-param", action="append", default=[], metavar="KEY=VALUE",
                   help="a submitit parameter, e.g. slurm_partition=cpu or timeout_min=600 (repeatable)")  # fmt: skip
    r.add_argument("--slurm-executor", choices=("slurm", "local"), default="slurm",
                   help="'local': submitit's local executor runs the array job on this machine (tests)")  # fmt: skip
    r.add_argument("--export", type=Path, default=None, metavar="DIR",
                   help="copy each complete cell's small results into DIR/cells/ (commit it); cells there count "
                        "as complete")  # fmt: skip
    r.add_argument("--debug", action="store_true", help="show tracebacks")
    r.add_argument("--cells", nargs="+", default=[], metavar="GLOB",
                   help="run only the cells whose id matches one of these globs, e.g. 'ddqn__*' '*__s0'")  # fmt: skip
    ls = sub.add_parser("list", help="the cells and their state")
    ls.add_argument("study", type=Path)
    ls.add_argument("--out", type=Path, required=True)
    ls.add_argument("--export", type=Path, default=None, metavar="DIR", help="an export folder (cells there: exported)")
    ls.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def main_command(args: argparse.Namespace) -> int:
    study = load_study(args.study)
    if args.command == "list":
        for c in cells(study):
            d = args.out / "cells" / c.id
            state = "complete" if (d / "complete.json").is_file() else "started" if d.is_dir() else "todo"
            if args.export is not None and exported(args.export, c.id):
                state = "exported"
            print(f"{c.id}\t{state}")
        return 0
    t0 = time.perf_counter()
    check(args.slurm or not args.slurm_param, "--slurm-param needs --slurm")
    slurm = SlurmOptions(args.slurm_executor, parse_params(args.slurm_param)) if args.slurm else None
    results = run_study(study, args.study, args.out, args.jobs, args.ray, export=args.export, slurm=slurm,
                        only=tuple(args.cells), stage_jobs=args.stage_jobs)  # fmt: skip
    counts: dict[str, int] = {}
    for r in results:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    print(f"study {study.name}: " + ", ".join(f"{n} {k}" for k, n in sorted(counts.items()))
          + f" in {time.perf_counter() - t0:.1f} s")  # fmt: skip
    failed = [r["cell"] for r in results if r["status"] == "failed"]
    if failed:
        print(f"failed cells: {', '.join(failed)} (logs in {args.out / 'cells'}/CELL/logs/)", file=sys.stderr)
        return 1
    return 130 if any(r["status"] == "interrupted" for r in results) else 0


def main(argv: list[str] | None = None) -> int:
    return run_cli(make_parser(), main_command, argv)


if __name__ == "__main__":
    raise SystemExit(main())
