"""No unpickling anywhere in the toolkit: checkpoints load with weights_only=True, arrays with allow_pickle=False."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("iddqn_sumo", "human_oracle", "sumo_scenarios", "analysis", "benchmarks")
FORBIDDEN = re.compile(r"\bimport pickle\b|\bpickle\.load|weights_only\s*=\s*False|allow_pickle\s*=\s*True|cloudpickle")


def test_no_unpickling_in_the_code() -> None:
    hits = []
    for pkg in PACKAGES:
        for path in (ROOT / pkg).rglob("*.py"):
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if FORBIDDEN.search(line):
                    hits.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not hits, hits


def test_every_torch_load_is_weights_only() -> None:
    for pkg in PACKAGES:
        for path in (ROOT / pkg).rglob("*.py"):
            for line in path.read_text(encoding="utf-8").splitlines():
                if "torch.load(" in line:
                    assert "weights_only=True" in line, f"{path}: {line.strip()}"
