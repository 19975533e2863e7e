"""``python -m analysis report STUDY_OUT --out report/``: the study report (Markdown, HTML, figures, configs).

``python -m analysis curves RUN [RUN ...] --out fig.png``: learning curves of single run folders (no study needed).

``python -m analysis power PILOT_OUT [--episodes 50]``: seeds per method each claim needs, from a pilot's variances.

``python -m analysis prereg PILOT_OUT --study STUDY.toml --max-seeds N --out PREREG.md``: the main study's
pre-registration (claims, test, seed count by the pilot's power table, the analysis code's commit).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from iddqn_sumo.cli import run_cli


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m analysis", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("report", help="write report.md, report.html, figures/ and configs/")
    r.add_argument("study_out", type=Path, help="the --out folder of python -m iddqn_sumo.study run")
    r.add_argument("--out", type=Path, default=Path("report"), help="report folder (default report/)")
    r.add_argument("--debug", action="store_true", help="show tracebacks")
    c = sub.add_parser("curves", help="learning curves of one or more run folders (reads metrics/episodes.csv)")
    c.add_argument("runs", type=Path, nargs="+", help="run folders written by python -m iddqn_sumo.train")
    c.add_argument("--out", type=Path, default=Path("curves.png"), help="PNG to write (default curves.png)")
    c.add_argument("--smooth", type=int, default=10, help="episodes averaged into each point (default 10)")
    c.add_argument("--labels", nargs="+", default=None, help="legend names, one per run (default: folder names)")
    c.add_argument("--mean", action="store_true", help="draw the runs as seeds: their mean and a 95 %% band")
    c.add_argument("--title", default="", help="figure title")
    c.add_argument("--debug", action="store_true", help="show tracebacks")
    g = sub.add_parser("generalisation", help="draw return against difficulty level per method (evaluate --suite)")
    g.add_argument("study_out", type=Path, help="the --out folder of python -m iddqn_sumo.study run")
    g.add_argument("--suite", default="generalisation", help="suite name (default generalisation)")
    g.add_argument("--out", type=Path, default=Path("generalisation.png"), help="PNG to write")
    g.add_argument("--debug", action="store_true", help="show tracebacks")
    w = sub.add_parser("power", help="seeds per method each claim needs at 80 %% power, from a pilot study")
    w.add_argument("study_out", type=Path, help="the pilot's --out folder (python -m iddqn_sumo.study run)")
    w.add_argument("--episodes", type=int, default=50, help="evaluation episodes per seed planned (default 50)")
    w.add_argument("--alpha", type=float, default=0.05, help="two-sided significance level (default 0.05)")
    w.add_argument("--power", type=float, default=0.8, help="target power (default 0.8)")
    w.add_argument("--out", type=Path, default=Path("power.csv"), help="CSV to write (default power.csv)")
    w.add_argument("--debug", action="store_true", help="show tracebacks")
    q = sub.add_parser("prereg", help="write the main study's pre-registration from a pilot's power table")
    q.add_argument("pilot", type=Path, help="the pilot's --out folder or its committed export")
    q.add_argument("--study", type=Path, required=True, help="the main study's TOML (its seeds must match the rule)")
    q.add_argument("--max-seeds", type=int, required=True, help="most seeds per method the machines can run")
    q.add_argument("--out", type=Path, required=True, help="Markdown to write (never overwritten)")
    q.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def prereg_command(args: argparse.Namespace) -> int:
    import datetime

    from iddqn_sumo.config import atomic_write_bytes

    from .power import power_table
    from .prereg import choose_seeds, git_state, read_study, render
    from .runs import load_runs

    if args.out.exists():
        raise ValueError(f"{args.out} exists: a pre-registration is never overwritten; append a dated amendment")
    study = read_study(args.study)
    rows = power_table(load_runs(args.pilot), study.eval_episodes)
    choice = choose_seeds(rows, args.max_seeds)
    if len(study.seeds) != choice.seeds:
        raise ValueError(f"{args.study} has {len(study.seeds)} seeds and the rule chooses {choice.seeds}: set its "
                         f"seeds to {choice.seeds} values and commit it")  # fmt: skip
    commit = git_state(Path(__file__).resolve().parents[1], [Path(__file__).resolve().parent, args.study.resolve()])
    date = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    text = render(study, args.study, rows, choice, pilot=args.pilot, commit=commit, date=date, max_seeds=args.max_seeds)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(args.out, text.encode())
    print(f"pre-registration: {args.out} ({choice.seeds} seeds per method; commit it before the first cell runs)")
    return 0


def power_command(args: argparse.Namespace) -> int:
    import csv
    import io

    from iddqn_sumo.config import atomic_write_bytes

    from .power import power_table
    from .runs import load_runs
    from .tables import fmt

    if args.episodes < 1 or not 0 < args.alpha < 1 or not 0 < args.power < 1:
        raise ValueError("--episodes must be >= 1, --alpha and --power strictly between 0 and 1")
    rows = power_table(load_runs(args.study_out), args.episodes, alpha=args.alpha, target=args.power)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
    atomic_write_bytes(args.out, buf.getvalue().encode())
    cols = ("id", "better", "worse", "metric", "sigma_seed", "sigma_episode", "paper_delta", "seeds_for_paper_delta",
            "pilot_delta", "seeds_for_pilot_delta")  # fmt: skip
    print("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols))
    for r in rows:
        print("| " + " | ".join("-" if r[c] is None else fmt(r[c]) for c in cols) + " |")
    print(
        f"seeds per method for {args.power:.0%} power at alpha {args.alpha} ({args.episodes} evaluation episodes "
        f"per seed; '-' = more than the search limit or no effect to detect); written to {args.out}"
    )
    return 0


def curves_command(args: argparse.Namespace) -> int:
    from .figures import save_figure
    from .single import run_curves_figure

    if args.out.suffix.lower() != ".png":
        raise ValueError(f"--out {args.out}: write a .png")
    fig = run_curves_figure(args.runs, args.labels, args.smooth, args.mean, args.title)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    print(f"curves of {len(args.runs)} run{'s' if len(args.runs) != 1 else ''}: {save_figure(fig, args.out)}")
    return 0


def main_command(args: argparse.Namespace) -> int:
    if args.command == "curves":
        return curves_command(args)
    if args.command == "power":
        return power_command(args)
    if args.command == "prereg":
        return prereg_command(args)
    if args.command == "generalisation":
        from .generalisation import run

        return run(args.study_out, args.suite, args.out)
    from .report import write_report

    md, page = write_report(args.study_out, args.out)
    print(f"report: {md} and {page}")
    return 0


def main(argv: list[str] | None = None) -> int:
    return run_cli(make_parser(), main_command, argv)


if __name__ == "__main__":
    sys.exit(main())
