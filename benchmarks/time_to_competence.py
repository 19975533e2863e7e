"""Wall time for a ``fast`` iDDQN run to reach a mean training-episode return of 500 on residential.

    python benchmarks/time_to_competence.py [--steps 100000] [--max-minutes 25] [--window 10] [--out runs-bench/]
    python benchmarks/time_to_competence.py --from-run RUN      # the same analysis of an existing run folder

Trains iDDQN (lambda_h decay, scripted interventions, defaults of the fast preset) and reports the first env step
and wall time at which the mean return of the last ``--window`` training episodes without a human-driven step (as
the learning curves count them) reaches 500, or, honestly, the
best rolling mean it got to within the step and time budget, and the run's whole wall time and env steps/s (the
issue 13 target: 100k fast steps in <= 12 minutes). The run folder is kept for inspection. ``--from-run`` reads
the ``episodes.csv`` and ``timing.csv`` of a finished run (or of an exported study cell) instead of training: its
wall time is that run's, on whatever machine and load it had, which the printout cannot know.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from iddqn_sumo.runs import RunDir, TrainConfig, Trainer  # noqa: E402

THRESHOLD = 500.0


def metrics_dir(run: Path) -> Path | None:
    """Where a run folder (``RUN/metrics/``) or an exported cell (its CSVs side by side) keeps its CSVs."""
    for d in (run / "metrics", run):
        if (d / "episodes.csv").is_file() and (d / "timing.csv").is_file():
            return d
    return None


def report(run: Path, window: int) -> str:
    """The time-to-competence lines for a run folder (rolling mean of ``window`` training episodes)."""
    d = metrics_dir(run)
    assert d is not None, run
    with (d / "episodes.csv").open() as fh:
        episodes = list(csv.DictReader(fh))
    with (d / "timing.csv").open() as fh:
        wall = {int(r["episode"]): float(r["wall_s"]) for r in csv.DictReader(fh)}
    if not episodes:
        return f"no finished episode yet ({run})"
    last = episodes[-1]
    total_s = wall[int(last["episode"])]
    steps = int(last["env_step"])
    lines = [f"{steps} env steps in {total_s / 60:.1f} min wall ({steps / max(total_s, 1e-9):.1f} env steps/s), "
             f"to the end of the last finished episode ({run})"]  # fmt: skip
    # as the learning curves do (analysis/curves.py): an episode in which the human drove any step is the human's
    driven = [r for r in episodes if float(r.get("human_steps") or 0) > 0]
    episodes = [r for r in episodes if float(r.get("human_steps") or 0) <= 0]
    if driven:
        lines.append(f"{len(driven)} episodes with human-driven steps left out of the rolling mean")
    returns = np.array([float(r["return"]) for r in episodes])
    if len(returns) < window:
        return "\n".join([*lines, f"only {len(returns)} episodes: no rolling mean of {window} yet"])
    rolling = np.convolve(returns, np.ones(window) / window, mode="valid")
    hit = np.nonzero(rolling >= THRESHOLD)[0]
    if len(hit):
        ep = episodes[int(hit[0]) + window - 1]
        lines.append(f"reached a mean return of {THRESHOLD:.0f} (last {window} episodes) at env step "
                     f"{ep['env_step']}, after {wall[int(ep['episode'])] / 60:.1f} min")  # fmt: skip
    else:
        ep = episodes[int(np.argmax(rolling)) + window - 1]
        lines.append(f"did not reach {THRESHOLD:.0f}: best rolling mean {rolling.max():.1f} at env step "
                     f"{ep['env_step']}")  # fmt: skip
    return "\n".join(lines)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=100_000)
    p.add_argument("--max-minutes", type=float, default=25.0)
    p.add_argument("--window", type=int, default=10)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=Path("runs-bench"))
    p.add_argument("--from-run", type=Path, default=None, help="analyse this run folder instead of training")
    args = p.parse_args()
    if args.from_run is not None:
        if metrics_dir(args.from_run) is None:
            print(f"error: {args.from_run} has no episodes.csv and timing.csv (in metrics/ or beside each other): "
                  "give a run folder or an exported study cell")  # fmt: skip
            return 2
        print(report(args.from_run, args.window))
        return 0
    cfg = replace(TrainConfig.preset("fast"), total_steps=args.steps, seed=args.seed)
    run = RunDir.new_name(args.out, cfg.scenario, cfg.method, cfg.seed).root
    run.mkdir(parents=True)
    trainer = Trainer(cfg, run)
    trainer.run(progress=True, max_wall_s=args.max_minutes * 60)
    print(report(run, args.window))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
