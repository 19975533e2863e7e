"""The analysis notebooks execute headless (nbclient) on a tiny synthetic study."""

from __future__ import annotations

from pathlib import Path

import pytest
from synthetic_study import make_study

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "analysis" / "notebooks").glob("*.ipynb"))


def test_the_three_notebooks_exist() -> None:
    assert {p.stem for p in NOTEBOOKS} == {"learning_curves", "generalisation", "epm"}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_executes(path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    study = make_study(tmp_path / "study")
    monkeypatch.setenv("IDDQN_STUDY", str(study))
    monkeypatch.setenv("PYTHONPATH", str(ROOT))
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}
    ).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    assert "10 runs" in "".join(o.get("text", "") for o in outputs)
    data = [o.get("data", {}) for o in outputs if o.get("output_type") == "execute_result"]
    if path.stem == "learning_curves":
        assert sum("image/png" in d for d in data) == 2  # lambda, methods; the ablation list holds the third
    else:
        assert all("text/markdown" in d and "|---|" in d["text/markdown"] for d in data) and data
