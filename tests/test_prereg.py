"""The main study's pre-registration: the seed rule on hand-made power tables, and the CLI's refusals."""

from __future__ import annotations

import math
import re
import subprocess
from pathlib import Path

import pytest

from analysis import power
from analysis.__main__ import main
from analysis.prereg import MIN_SEEDS, choose_seeds, git_state, read_study, render
from analysis.runs import load_runs
from tests.synthetic_study import make_study

ROOT = Path(__file__).resolve().parents[1]


def _row(metric: str, delta: float, sigma_seed: float, better: str = "a", worse: str = "b") -> dict:
    sigma = math.sqrt(sigma_seed**2 + 100.0**2 / 50)
    return {"id": "C1", "better": better, "worse": worse, "metric": metric, "sigma_seed": sigma_seed,
            "sigma_episode": 100.0, "episodes_per_seed": 50, "sigma_seed_mean": sigma, "paper_delta": delta,
            "seeds_for_paper_delta": power.seeds_needed(delta, sigma), "pilot_delta": 0.0}  # fmt: skip


def test_the_largest_ask_within_floor_and_cap() -> None:
    # sigma = sqrt(s^2 + 200); d = delta / sigma: a big effect asks for 2-3 seeds -> the floor of 5
    big = [_row("residential", 300.0, 10.0), _row("coastal", 300.0, 10.0)]
    assert choose_seeds(big, max_seeds=20).seeds == MIN_SEEDS and not choose_seeds(big, 20).capped
    # d = 0.8 asks for 26 (Cohen): chosen when the cap allows, capped at 10 otherwise, with the row's power listed
    sigma_seed = math.sqrt(100.0**2 - 200.0)
    mid = [_row("residential", 80.0, sigma_seed), _row("coastal", 300.0, 10.0), _row("training", 1.0, 10.0)]
    assert choose_seeds(mid, max_seeds=40).seeds == 26 and not choose_seeds(mid, 40).underpowered
    capped = choose_seeds(mid, max_seeds=10)
    assert capped.seeds == 10 and capped.capped and capped.asked == 26
    (under,) = capped.underpowered  # the training-curve row never counts (the paper gives no difference for it)
    assert under["metric"] == "residential" and under["power_at_choice"] == pytest.approx(power.power(80.0, 100.0, 10))
    with pytest.raises(ValueError, match="at least 5"):
        choose_seeds(mid, max_seeds=4)
    with pytest.raises(ValueError, match="no row with a paper difference"):
        choose_seeds([_row("training", 1.0, 10.0)], max_seeds=10)


def test_an_effect_beyond_the_search_limit_takes_the_cap() -> None:
    tiny = [_row("residential", 0.01, 100.0)]
    c = choose_seeds(tiny, max_seeds=12)
    assert c.asked is None and c.seeds == 12 and c.capped and len(c.underpowered) == 1


def _repo(tmp: Path) -> Path:
    def git(*a: str) -> None:
        subprocess.run(["git", *a], cwd=tmp, check=True, capture_output=True)

    git("init", "-q")
    (tmp / "code.py").write_text("x = 1\n")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "init")
    return tmp


def test_the_repository_main_study_states_what_is_registered(tmp_path: Path) -> None:
    facts = read_study(ROOT / "studies" / "main.toml")
    assert facts.steps == 100_000 and facts.eval_episodes >= 50 and "iddqn-decay" in facts.variants
    bare = tmp_path / "bare.toml"
    bare.write_text('[study]\nname = "x"\n[[variants]]\nname = "a"\nmethod = "iddqn"\n')
    with pytest.raises(ValueError, match="leaves preset, steps, seeds"):
        read_study(bare)


def test_git_state_names_head_and_refuses_uncommitted_code(tmp_path: Path) -> None:
    repo = _repo(tmp_path)
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=repo, capture_output=True, text=True).stdout.strip()
    assert git_state(repo, [repo / "code.py"]) == head
    (repo / "code.py").write_text("x = 2\n")
    with pytest.raises(ValueError, match="uncommitted changes in code.py"):
        git_state(repo, [repo / "code.py"])


def test_the_file_names_the_count_the_commit_and_every_claim(tmp_path: Path) -> None:
    study_dir = make_study(tmp_path / "pilot")
    rows = power.power_table(load_runs(study_dir), episodes=50)
    choice = choose_seeds(rows, max_seeds=7)
    cfg = read_study(ROOT / "studies" / "main.toml")
    text = render(cfg, ROOT / "studies" / "main.toml", rows, choice, pilot=study_dir, commit="abc123", date="today",
                  max_seeds=7)  # fmt: skip
    assert "commit `abc123`" in text and f"Seeds per method: **{choice.seeds}**" in text
    assert text.count("\n| C") == len(rows) + len(choice.underpowered)  # one line per power row (+ the short list)
    assert "## Amendments" in text and "abl-delta-0.1 (3)" in text  # the ablations' own seed counts


def test_cli_refuses_a_seed_mismatch_and_never_overwrites(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    pilot = make_study(tmp_path / "pilot")
    two = tmp_path / "two_seeds.toml"  # the main study's file with 2 seeds: below the rule's floor of 5
    main_toml = (ROOT / "studies" / "main.toml").read_text()
    two.write_text(re.sub(r"^seeds = \[[^\]]*\]", "seeds = [0, 1]", main_toml, count=1, flags=re.M))  # [study]'s
    assert two.read_text() != main_toml
    out = tmp_path / "prereg.md"
    args = ["prereg", str(pilot), "--study", str(two), "--max-seeds", "8", "--out", str(out)]
    assert main(args) != 0
    assert not out.exists() and "has 2 seeds and the rule chooses" in capsys.readouterr().err
    out.write_text("the original\n")
    assert main(args) != 0
    assert out.read_text() == "the original\n" and "never overwritten" in capsys.readouterr().err
