"""benchmarks/time_to_competence.py's analysis on a hand-made run folder (no training, no timing asserted)."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "time_to_competence.py"


def _module():
    spec = importlib.util.spec_from_file_location("time_to_competence", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(mod)
    return mod


def _write_run(d: Path, returns: list[float], step: int = 1000, s_per_step: float = 0.01, human: int = -1) -> None:
    d.mkdir(parents=True)
    rows = ["episode,env_step,return,human_steps"]
    rows += [f"{i},{(i + 1) * step},{r},{step if i == human else 0}" for i, r in enumerate(returns)]
    (d / "episodes.csv").write_text("\n".join(rows) + "\n")
    wall = ["episode,env_step,wall_s"] + [
        f"{i},{(i + 1) * step},{(i + 1) * step * s_per_step}" for i in range(len(returns))
    ]
    (d / "timing.csv").write_text("\n".join(wall) + "\n")


def test_report_finds_the_first_window_at_500_and_the_whole_wall(tmp_path: Path) -> None:
    # windows of 2: (100+300)/2, (300+700)/2 = 500 -> reached at episode 2 = env step 3,000 = 30 s = 0.5 min
    _write_run(tmp_path / "run" / "metrics", [100.0, 300.0, 700.0, 900.0])
    text = _module().report(tmp_path / "run", window=2)
    assert "4000 env steps in 0.7 min wall (100.0 env steps/s)" in text
    assert "reached a mean return of 500 (last 2 episodes) at env step 3000, after 0.5 min" in text


def test_report_says_honestly_when_500_is_not_reached(tmp_path: Path) -> None:
    # windows of 2: 275, 325 (episodes 1-2, ending at env step 3,000); an exported cell: CSVs side by side
    _write_run(tmp_path / "cell", [100.0, 450.0, 200.0])
    text = _module().report(tmp_path / "cell", window=2)
    assert "did not reach 500: best rolling mean 325.0 at env step 3000" in text


def test_human_driven_episodes_do_not_count(tmp_path: Path) -> None:
    # episode 1 (1000, the human driving) would make the first window (100 + 1000) / 2 = 550; without it: 200, 500
    _write_run(tmp_path / "run", [100.0, 1000.0, 300.0, 700.0], human=1)
    text = _module().report(tmp_path / "run", window=2)
    assert "1 episodes with human-driven steps left out" in text
    assert "reached a mean return of 500 (last 2 episodes) at env step 4000, after 0.7 min" in text


def test_from_run_without_csvs_is_one_line_and_exit_2(tmp_path: Path) -> None:
    out = subprocess.run([sys.executable, str(SCRIPT), "--from-run", str(tmp_path)], capture_output=True, text=True)
    assert out.returncode == 2
    assert out.stdout.strip().count("\n") == 0 and "has no episodes.csv and timing.csv" in out.stdout
