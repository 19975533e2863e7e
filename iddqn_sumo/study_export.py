"""A study's small results, exported into a folder that is committed, so a study can span sittings and machines.

``python -m iddqn_sumo.study run STUDY.toml --out DIR --export EXPORT`` copies every cell that completes (and every
cell of ``DIR`` that was already complete) into ``EXPORT/cells/{cell}/``, with the same layout as the study's output
folder but only its small files::

    EXPORT/study.toml                          the study definition (an export holds one study, like an --out)
    EXPORT/cells/{cell}/cell.json, train.toml, epm.toml, complete.json, stages/*.json
    EXPORT/cells/{cell}/run/{run}/config.toml, meta.json, metrics/**/*.csv (greedy_eval/ included),
                                  eval/**/*.csv|json (no videos), epm/report.json, epm/report.md

Checkpoints, stores, TensorBoard events, logs, videos and EPM galleries stay in ``DIR``. Because the layout is the
study folder's, ``python -m analysis report EXPORT`` works on the export alone, and ``study run`` counts a cell
with ``EXPORT/cells/{cell}/complete.json`` as complete (it does not train it again, even with an empty ``DIR``).

A cell is copied into ``EXPORT/.partial/{cell}/`` first and renamed into ``cells/`` when whole, so a kill never
leaves half a cell that looks exported. Reads only files, so it runs on the driver of a Ray or SLURM study.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from .errors import ConfigError
from .runfiles import atomic_write_bytes, atomic_write_text

CELL_FILES = ("cell.json", "train.toml", "epm.toml", "complete.json")
"""Files of ``cells/{cell}/`` that an export keeps (with ``stages/*.json``)."""
RUN_FILES = ("config.toml", "meta.json", "epm/report.json", "epm/report.md")
"""Files of the run folder that an export keeps (with ``metrics/**/*.csv`` and ``eval/**``'s tables)."""
EVAL_SUFFIXES = (".csv", ".json")
"""What of ``eval/`` an export keeps: the per-episode tables and summaries (videos stay behind)."""


def exported(export: Path, cell_id: str) -> bool:
    """Whether ``cell_id`` is in the export as a complete cell."""
    return (export / "cells" / cell_id / "complete.json").is_file()


def prepare(export: Path, study_text: str, study_path: Path) -> None:
    """Create ``export`` for this study, or check that it holds this study (the same rule as ``--out``)."""
    copy = export / "study.toml"
    if copy.is_file() and copy.read_text(encoding="utf-8") != study_text:
        raise ConfigError(f"--export {export} holds another study ({copy} differs from {study_path}); "
                          "use another --export folder")  # fmt: skip
    export.mkdir(parents=True, exist_ok=True)
    if not copy.is_file():
        atomic_write_text(copy, study_text)


def small_files(cell_dir: Path) -> list[Path]:
    """The files of a complete cell that an export keeps, relative to ``cell_dir``."""
    keep = [Path(n) for n in CELL_FILES if (cell_dir / n).is_file()]
    keep += sorted(p.relative_to(cell_dir) for p in (cell_dir / "stages").glob("*.json"))
    runs = sorted(p for p in (cell_dir / "run").iterdir() if p.is_dir()) if (cell_dir / "run").is_dir() else []
    for run in runs:
        rel = run.relative_to(cell_dir)
        keep += [rel / n for n in RUN_FILES if (run / n).is_file()]
        keep += sorted(p.relative_to(cell_dir) for p in (run / "metrics").rglob("*.csv"))  # greedy_eval/ too
        evals = (run / "eval").rglob("*") if (run / "eval").is_dir() else []
        keep += sorted(p.relative_to(cell_dir) for p in evals
                       if p.is_file() and p.suffix in EVAL_SUFFIXES and "video" not in p.parts)  # fmt: skip
    return [p for p in keep if not p.name.startswith(".")]  # no temp files of an interrupted atomic write


def export_cell(out: Path, export: Path, cell_id: str) -> Path:
    """Copy the small results of a complete cell of ``out`` into ``export/cells/{cell_id}/``; returns that folder.

    An already exported cell is never rewritten (a complete cell does not change); small files it lacks (an export
    written by an older version that kept fewer, e.g. without ``metrics/greedy_eval/``) are added when ``out``
    still has the cell."""
    src = out / "cells" / cell_id
    dst = export / "cells" / cell_id
    if exported(export, cell_id):
        if (src / "complete.json").is_file():
            for rel in small_files(src):
                if not (dst / rel).exists():
                    (dst / rel).parent.mkdir(parents=True, exist_ok=True)
                    atomic_write_bytes(dst / rel, (src / rel).read_bytes())
        return dst
    if not (src / "complete.json").is_file():
        raise ConfigError(f"cell {cell_id} is not complete in {out}; only complete cells are exported")
    tmp = export / ".partial" / cell_id
    if tmp.exists():
        shutil.rmtree(tmp)  # left by an export that was killed
    for rel in small_files(src):
        (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src / rel, tmp / rel)
    dst.parent.mkdir(parents=True, exist_ok=True)
    if dst.exists():  # an incomplete copy (no complete.json) from another tool: replace it
        shutil.rmtree(dst)
    tmp.rename(dst)
    if not any((export / ".partial").iterdir()):
        (export / ".partial").rmdir()
    return dst
