"""The main study's pre-registration, written from its study file and a pilot's power table.

``python -m analysis prereg PILOT --study studies/main.toml --max-seeds N --out docs/results/main/preregistration.md``

The seed count follows the rule fixed in ``docs/results/pilot/README.md`` before the pilot ran: the largest seed
count the power table asks for over the claims' evaluation metrics on the paper's own Table III differences, at
least :data:`MIN_SEEDS` and at most ``--max-seeds`` (what the machines can run). Where the cap binds, every claim
row still under-powered is listed with its power at the chosen count. The pilot's own differences are reported and
never used to choose. The file records the analysis code's commit; it refuses to write while ``analysis/`` or the
study file have uncommitted changes, and never overwrites an existing pre-registration (amendments are appended by
hand, dated, below the original text).
"""

from __future__ import annotations

import hashlib
import math
import subprocess
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .claims import CLAIMS
from .power import ALPHA, POWER, power

MIN_SEEDS = 5
"""Fewest seeds per method of a main study (issue 21) (seeds)."""
EVAL_METRICS = ("residential", "coastal")
"""The metrics whose paper differences set the seed count (the paper's Table III envs)."""


STUDY_FIELDS = ("name", "preset", "steps", "seeds", "train_scenario", "eval_scenarios", "eval_episodes")
"""What a pre-registered study file states explicitly in ``[study]`` (no defaults taken on trust)."""


@dataclass(frozen=True)
class StudyFacts:
    """What the pre-registration states of the study file (read from the TOML: analysis reads files only)."""

    name: str
    """Study name."""
    preset: str
    """TrainConfig preset of every cell."""
    steps: int
    """Env steps per cell (steps)."""
    seeds: tuple[int, ...]
    """Seeds of every variant without its own."""
    train_scenario: str
    """Scenario trained on."""
    eval_scenarios: tuple[str, ...]
    """Scenarios evaluated on."""
    eval_episodes: int
    """Greedy evaluation episodes per seed and scenario (1)."""
    variants: tuple[str, ...]
    """Variant names, in the file's order."""
    own_seeds: tuple[tuple[str, int], ...] = ()
    """(variant, seed count) of the variants with seeds of their own (the ablations) (seeds)."""


def read_study(path: Path) -> StudyFacts:
    """The study file's facts; a ValueError names a field the file leaves to a default."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise ValueError(f"cannot read study file {path}: {e}") from None
    head = data.get("study", {})
    missing = [f for f in STUDY_FIELDS if f not in head]
    if missing:
        raise ValueError(f"{path}: [study] leaves {', '.join(missing)} to defaults; a pre-registered study states "
                         "every one of them")  # fmt: skip
    names = tuple(str(v.get("name", "")) for v in data.get("variants", []))
    if not names:
        raise ValueError(f"{path} has no [[variants]]")
    own = tuple((str(v["name"]), len(v["seeds"])) for v in data["variants"] if v.get("seeds"))
    return StudyFacts(str(head["name"]), str(head["preset"]), int(head["steps"]), tuple(head["seeds"]),
                      str(head["train_scenario"]), tuple(head["eval_scenarios"]), int(head["eval_episodes"]),
                      names, own)  # fmt: skip


@dataclass(frozen=True)
class SeedChoice:
    """The seed count and why."""

    seeds: int
    """Seeds per method chosen (seeds)."""
    asked: int | None
    """Largest count the power table asked for on the paper's differences (None: some row needs more than the
    search limit, or no row had a paper difference) (seeds)."""
    capped: bool
    """Whether ``max_seeds`` bound the choice."""
    underpowered: tuple[dict[str, Any], ...]
    """Rows of the power table with less than the target power at ``seeds``, each with its ``power_at_choice``."""


def choose_seeds(rows: list[dict[str, Any]], max_seeds: int, alpha: float = ALPHA, target: float = POWER) -> SeedChoice:
    """Apply the pre-registered rule to a power table (``analysis.power.power_table`` rows)."""
    if max_seeds < MIN_SEEDS:
        raise ValueError(f"--max-seeds {max_seeds}: a main study needs at least {MIN_SEEDS} seeds per method")
    rated = [r for r in rows if r["metric"] in EVAL_METRICS and math.isfinite(r["paper_delta"]) and r["paper_delta"]]
    if not rated:
        raise ValueError("the power table has no row with a paper difference: is the pilot evaluated on "
                         f"{' and '.join(EVAL_METRICS)}?")  # fmt: skip
    asks = [r["seeds_for_paper_delta"] for r in rated]
    asked = None if any(a is None for a in asks) else max(asks)
    seeds = max_seeds if asked is None else min(max(asked, MIN_SEEDS), max_seeds)
    under = []
    for r in rated:
        sigma = r["sigma_seed_mean"]  # the standard deviation of one seed's mean, as power_table planned with
        p = power(r["paper_delta"], sigma, seeds, alpha) if math.isfinite(sigma) else math.nan
        if not p >= target:
            under.append(r | {"power_at_choice": p})
    return SeedChoice(seeds, asked, asked is None or asked > max_seeds, tuple(under))


def git_state(root: Path, paths: list[Path]) -> str:
    """HEAD's commit; a ValueError when any of ``paths`` has uncommitted changes (the registration names code)."""

    def git(*args: str) -> str:
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, check=True).stdout.strip()

    try:
        head = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain", "--", *map(str, paths))
    except (OSError, subprocess.CalledProcessError) as e:
        raise ValueError(f"cannot read the git commit of {root} ({e}): run from a git checkout") from e
    if dirty:
        raise ValueError(f"uncommitted changes in {dirty.split()[-1]} (and maybe more): commit them first, so the "
                         "pre-registration names the code it will be analysed with")  # fmt: skip
    return head


def _num(x: Any, digits: int = 1) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}f}"


def render(study: StudyFacts, study_file: Path, rows: list[dict[str, Any]], choice: SeedChoice, *,
           pilot: Path, commit: str, date: str, max_seeds: int) -> str:  # fmt: skip
    """The pre-registration's Markdown."""
    digest = hashlib.sha256(study_file.read_bytes()).hexdigest()[:16]
    methods = ", ".join(study.variants)
    lines = [
        f"# Pre-registration: study `{study.name}`", "",
        f"Written {date}, before the first cell of this study ran. Analysis code: commit `{commit}`.", "",
        "## What runs",
        f"- Study file: `{study_file}` (sha256 `{digest}`); preset `{study.preset}`, {study.steps:,} env steps per "
        f"cell, trained on `{study.train_scenario}`.",
        f"- Variants: {methods}.",
        f"- Seeds per method: **{choice.seeds}** (`{list(study.seeds)}` in the study file must match; see below).",
        *([f"- Variants with seeds of their own: {', '.join(f'{n} ({k})' for n, k in study.own_seeds)}."]
          if study.own_seeds else []),
        f"- Evaluation: {study.eval_episodes} greedy episodes per seed on each of {', '.join(study.eval_scenarios)}.",
        "", "## The test of every claim",
        "- Each claim of `analysis/claims.py` (below) is checked on every evaluation env: the difference better - "
        "worse of mean episodic return and its run-level 95 % interval (`analysis.claims.difference_ci`: resample "
        "seeds, then episodes within seeds). Verdict: supported if the interval lies above 0, contradicted if "
        "below, not resolved otherwise. No other test decides a verdict; no claim is added or dropped after this.",
        f"- The seed count is planned for a two-sided two-sample t-test on seed means at alpha {ALPHA} and "
        f"{POWER:.0%} power (`analysis/power.py`), with the variances of the pilot `{pilot}`.",
        "", "## The seed count (rule fixed before the pilot ran: docs/results/pilot/README.md)",
        f"- Largest count asked on the paper's Table III differences: "
        f"{'more than the search limit' if choice.asked is None else choice.asked}; floor {MIN_SEEDS}, cap "
        f"{max_seeds} (what the machines can run). Chosen: **{choice.seeds}**"
        f"{' (the cap binds)' if choice.capped else ''}.",
    ]  # fmt: skip
    if choice.underpowered:
        lines += ["", f"Claim rows under {POWER:.0%} power at {choice.seeds} seeds (their verdict may well be "
                  "'not resolved' for lack of seeds, which the results will say):", "",
                  "| claim | better | worse | env | paper difference | power at the chosen seeds |",
                  "|---|---|---|---|---|---|"]  # fmt: skip
        lines += [f"| {r['id']} | {r['better']} | {r['worse']} | {r['metric']} | {_num(r['paper_delta'])} | "
                  f"{_num(r['power_at_choice'], 2)} |" for r in choice.underpowered]  # fmt: skip
    lines += ["", "## The claims and the pilot's power table", "",
              "| claim | text | better | worse | env | sigma seed | sigma episode | paper difference | seeds asked | "
              "pilot difference (reported, not used) |", "|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    text = {(c.better, c.worse): c.text for c in CLAIMS}
    for r in rows:
        lines.append(f"| {r['id']} | {text.get((r['better'], r['worse']), '')} | {r['better']} | {r['worse']} | "
                     f"{r['metric']} | {_num(r['sigma_seed'])} | {_num(r['sigma_episode'])} | "
                     f"{_num(r['paper_delta'])} | "
                     f"{'-' if r['seeds_for_paper_delta'] is None else r['seeds_for_paper_delta']} | "
                     f"{_num(r['pilot_delta'])} |")  # fmt: skip
    lines += ["", "## Amendments", "", "(none; any change after this file's commit is appended here, dated, with why)",
              ""]  # fmt: skip
    return "\n".join(lines)
