"""The EPM report: the paper's EPM table, the agreement rates, the comparison with the truth, and the
disagreement gallery (actual trajectory on top, the EPM's prediction below, the true counterfactual at the bottom
where one was recorded, with the returns), written atomically into ``RUN/epm/``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from ..config import atomic_write_bytes, atomic_write_text

PAPER = {"accuracy": (93, 83), "f1": (92, 80), "ssim_loss": (0.26, 0.389), "reward_mae": (0.06, 0.12)}


def colour(frame: np.ndarray, scale: int) -> np.ndarray:
    """A clean (3, H, W) raster as an RGB picture: road grey, markings and route light, obstacles red."""
    _, h, w = frame.shape
    img = np.full((h, w, 3), (40, 70, 40), np.uint8)
    img[frame[0] > 127] = (90, 90, 95)
    m = frame[1] > 40
    img[m] = np.stack([frame[1][m]] * 3, 1)
    img[frame[2] > 127] = (230, 60, 60)
    return cv2.resize(img, (w * scale, h * scale), interpolation=cv2.INTER_NEAREST)


def strip(rows: list[tuple[str, list[np.ndarray]]], scale: int) -> np.ndarray:
    """Rows of frames with a label above each row."""
    pics = []
    for label, frames in rows:
        tiles = [colour(f, scale) for f in frames]
        width = max(1, len(tiles)) * (tiles[0].shape[1] + 4 if tiles else 64)
        bar = np.full((18, max(width, 8 * len(label)), 3), 255, np.uint8)
        cv2.putText(bar, label, (3, 13), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
        row = np.full((tiles[0].shape[0] if tiles else 8, bar.shape[1], 3), 255, np.uint8)
        x = 0
        for t in tiles:
            row[:, x : x + t.shape[1]] = t
            x += t.shape[1] + 4
        pics += [bar, row]
    w = max(p.shape[1] for p in pics)
    return np.concatenate([np.pad(p, ((0, 0), (0, w - p.shape[1]), (0, 0)), constant_values=255) for p in pics])


def write_png(path: Path, rgb: np.ndarray) -> None:
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - cv2 failure
        raise RuntimeError(f"could not encode {path}")
    atomic_write_bytes(path, buf.tobytes())


def _pm(v: Any, pct: bool = False) -> str:
    if not isinstance(v, tuple | list):
        return "-"
    m, s = v
    return f"{100 * m:.1f} ± {100 * s:.1f}" if pct else f"{m:.3f} ± {s:.3f}"


def markdown(summary: dict[str, Any]) -> str:
    cols = summary["table"]
    names = list(cols)
    lines = [
        "# Evaluation Prediction Module", "",
        f"Run: `{summary['run']}`; horizon N = {summary['horizon']}; models `{summary['models']}`.", "",
        "## EPM components (held-out episodes; ± = std over bootstrap resamples of episodes)", "",
        "| model | metric | " + " | ".join(names) + " | paper (train / test) |",
        "|---|---|" + "---|" * len(names) + "---|",
    ]  # fmt: skip
    for model, metric, key, pct in (
        ("C(s, s')", "Accuracy (%)", "accuracy", True), ("C(s, s')", "F1 score (%)", "f1", True),
        ("O(s, a)", "SSIM loss", "ssim_loss", False), ("O(s, a)", "Reward MAE", "reward_mae", False),
        ("O(s, a)", "Frame MAE", "frame_mae", False), ("copy baseline", "Frame MAE", "copy_frame_mae", False),
        ("copy baseline", "SSIM loss", "copy_ssim_loss", False),
    ):  # fmt: skip
        paper = PAPER.get(key)
        ref = f"{paper[0]} / {paper[1]}" if paper else "-"
        lines.append(f"| {model} | {metric} | " + " | ".join(_pm(cols[c].get(key), pct) for c in names) + f" | {ref} |")
    lines += ["", "| set | transitions | episodes | crashes |", "|---|---|---|---|"]
    lines += [f"| {c} | {cols[c]['transitions']} | {cols[c]['episodes']} | {cols[c]['crashes']} |" for c in names]
    a = summary["algorithm2"]
    lines += [
        "", "## Algorithm 2: EPM against the human's interventions", "",
        f"- intervention steps evaluated: {a['n']}",
        f"- agreement (sum_r_human >= predicted sum_r_agent): **{100 * a['agreement']:.1f} %** "
        f"(paper: 94.2 %); disagreement {100 * (1 - a['agreement']):.1f} % (paper: 5.8 %); ties {a['ties']}",
        f"- predicted agent crashes within the horizon: {100 * a['pred_crash_rate']:.1f} %; "
        f"mean sum_r_human {a['mean_human']:.3f}, mean predicted sum_r_agent {a['mean_agent']:.3f}",
    ]  # fmt: skip
    t = summary.get("truth")
    if t and t.get("matched"):
        lines += [
            "", "## Against the true counterfactuals (forked simulation during training)", "",
            f"- matched intervention steps: {t['matched']}",
            "- true agreement of the interventions (sum_r_human >= true sum_r_agent): "
            f"{100 * t['true_human_agreement']:.1f} %",
            f"- EPM verdict = true verdict: {100 * t['verdict_agreement_open']:.1f} % "
            "(models rolled with the true actions), "
            f"{100 * t['verdict_agreement_closed']:.1f} % (Algorithm 2 with the checkpoint's Q)",
            f"- MAE of predicted sum_r_agent against the true one: {t['ret_mae']:.3f}",
            f"- crash prediction on counterfactual rollouts: accuracy {100 * t['crash_accuracy']:.1f} %, "
            f"F1 {100 * t['crash_f1']:.1f} % (true crash rate {100 * t['true_crash_rate']:.1f} %, "
            f"predicted {100 * t['pred_crash_rate']:.1f} %)",
        ]  # fmt: skip
    else:
        lines += ["", "No true counterfactuals in this run (`counterfactual/` is empty or absent)."]
    if summary["gallery"]:
        lines += ["", "## Disagreement gallery", ""]
        lines += [f"![{Path(g).stem}]({g})" for g in summary["gallery"]]
    return "\n".join(lines) + "\n"


def write_report(out_dir: Path, summary: dict[str, Any]) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / "report.json", json.dumps(summary, indent=2, default=float))
    atomic_write_text(out_dir / "report.md", markdown(summary))
