"""No unpickling anywhere in the toolkit: checkpoints load with weights_only=True, arrays with allow_pickle=False.

Scans every Python file of the packages, the command-line tools, the benchmarks and the tests (the test files too:
a test that unpickles would teach the habit). The patterns are checked against examples first, so the scan cannot
pass by matching nothing.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("iddqn_sumo", "human_oracle", "sumo_scenarios", "analysis", "benchmarks", "tests")
FORBIDDEN = re.compile(
    r"\bimport (c?pickle|dill|cloudpickle|joblib)\b|\bfrom (c?pickle|dill|cloudpickle|joblib) import\b"
    r"|\b(c?pickle|dill|cloudpickle|joblib)\.loads?\b|read_pickle|weights_only\s*=\s*False|allow_pickle\s*=\s*True"
)
SELF = Path(__file__).resolve()


def _python_files() -> list[Path]:
    files = [p for folder in FOLDERS for p in (ROOT / folder).rglob("*.py") if p.resolve() != SELF]
    assert len(files) > 50 and any(p.parts[-2] == "human_oracle" for p in files), "the scan found too few files"
    return files


@pytest.mark.parametrize(
    ("line", "bad"),
    [
        ("import pickle", True),
        ("from pickle import load", True),
        ("data = pickle.loads(blob)", True),
        ("import cloudpickle", True),
        ("joblib.load(path)", True),
        ("df = pd.read_pickle(p)", True),
        ("torch.load(p, weights_only = False)", True),
        ("np.load(p, allow_pickle=True)", True),
        ("np.load(p, allow_pickle=False)", False),
        ("torch.load(p, weights_only=True)", False),
        ("# pickles are not used", False),
    ],
)
def test_the_patterns(line: str, bad: bool) -> None:
    assert bool(FORBIDDEN.search(line)) is bad


def test_no_unpickling_in_the_code() -> None:
    hits = []
    for path in _python_files():
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if FORBIDDEN.search(line):
                hits.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not hits, hits


def test_every_torch_load_is_weights_only_and_every_np_load_refuses_pickles() -> None:
    for path in _python_files():
        text = path.read_text(encoding="utf-8")
        for m in re.finditer(r"\btorch\.load\(([^()]|\([^()]*\))*\)", text):
            assert "weights_only=True" in m.group(0), f"{path}: {m.group(0)}"
        for m in re.finditer(r"\bnp\.load\(([^()]|\([^()]*\))*\)", text):
            assert "allow_pickle=False" in m.group(0), f"{path}: {m.group(0)}"
