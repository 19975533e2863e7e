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
    if isinstance(v, int | float) and not isinstance(v, bool):
        return "-" if v != v else (f"{100 * v:.1f}" if pct else f"{v:.3f}")
    if not isinstance(v, tuple | list):
        return "-"
    m, s = v
    if m != m:
        return "-"
    return f"{100 * m:.1f} ± {100 * s:.1f}" if pct else f"{m:.3f} ± {s:.3f}"


PAPER_ROWS = (
    ("C(s, s')", "Accuracy (%)", "accuracy", "bal_accuracy", True),
    ("C(s, s')", "F1 score (%)", "f1", "bal_f1", True),
    ("O(s, a)", "SSIM loss", "ssim_loss", None, False),
    ("O(s, a)", "Reward MAE", "reward_mae", None, False),
)


def paper_table(summary: dict[str, Any]) -> list[str]:
    """The paper's EPM table (its rows and columns) with ours beside it: C on the balanced held-out set (the kind
    of set the paper's figures need) and on the set as it is, O on the set as it is."""
    cols = summary["table"]
    names = [n for n in ("training env", "testing env") if n in cols]
    head = " | ".join(f"ours: {n}" + (f" ({cols[n]['scenario']})" if "scenario" in cols[n] else "") for n in names)
    lines = ["| model | metric | paper: training env | paper: testing env | " + head + " |",
             "|---|---|---|---|" + "---|" * len(names)]  # fmt: skip
    for model, metric, key, bal_key, pct in PAPER_ROWS:
        ref = PAPER[key]
        cells = []
        for n in names:
            c = cols[n]
            cells.append(f"{_pm(c.get(bal_key or ''), pct)} (balanced); {_pm(c.get(key), pct)} (as is)" if bal_key
                         else _pm(c.get(key), pct))  # fmt: skip
        lines.append(f"| {model} | {metric} | {ref[0]} | {ref[1]} | " + " | ".join(cells) + " |")
    return lines


DETAIL_ROWS = (
    ("C", "base rate of positives (%)", "base_rate", True), ("C", "accuracy (%)", "accuracy", True),
    ("C", "precision (%)", "precision", True), ("C", "recall (%)", "recall", True), ("C", "F1 (%)", "f1", True),
    ("C", "balanced accuracy (%)", "balanced_accuracy", True),
    ("C, balanced set", "transitions", "bal_n", False), ("C, balanced set", "accuracy (%)", "bal_accuracy", True),
    ("C, balanced set", "precision (%)", "bal_precision", True), ("C, balanced set", "recall (%)", "bal_recall", True),
    ("C, balanced set", "F1 (%)", "bal_f1", True),
    ("O", "SSIM loss", "ssim_loss", False), ("copy baseline", "SSIM loss", "copy_ssim_loss", False),
    ("O", "frame MAE", "frame_mae", False), ("copy baseline", "frame MAE", "copy_frame_mae", False),
    ("O", "frame MAE / copy", "frame_mae_ratio", False), ("O", "reward MAE", "reward_mae", False),
    ("O", "reward bias (mean predicted - true)", "reward_bias", False),
    ("O", "reward bias, non-crash steps", "reward_bias_no_crash", False),
    ("O", "bias of sum_r over N steps (Algorithm 2's rule)", "sum_reward_bias", False),
    ("data", "mean true sum_r over N steps", "mean_sum_reward", False),
    ("O, reward head (not used)", "reward MAE", "head_reward_mae", False),
    ("O, reward head (not used)", "reward bias, non-crash steps", "head_reward_bias_no_crash", False),
    ("O, reward head (not used)", "bias of sum_r over N steps", "head_sum_reward_bias", False),
)  # fmt: skip
STRUCTURED_ROWS = (
    ("C_struct", "F1 (%)", "f1", True), ("C_struct", "balanced accuracy (%)", "balanced_accuracy", True),
    ("C_struct, balanced set", "accuracy (%)", "bal_accuracy", True),
    ("C_struct, balanced set", "F1 (%)", "bal_f1", True),
    ("O_struct", "state MAE (standardised)", "state_mae", False),
    ("copy baseline", "state MAE (standardised)", "copy_state_mae", False),
    ("O_struct", "state MAE / copy", "state_mae_ratio", False), ("O_struct", "reward MAE", "reward_mae", False),
    ("O_struct", "reward bias", "reward_bias", False), ("O_struct", "reward bias, non-crash steps",
     "reward_bias_no_crash", False), ("O_struct", "bias of sum_r over N steps", "sum_reward_bias", False),
)  # fmt: skip


def _rows(cols: dict[str, Any], rows: tuple[tuple[str, str, str, bool], ...]) -> list[str]:
    names = list(cols)
    out = ["| model | metric | " + " | ".join(names) + " |", "|---|---|" + "---|" * len(names)]
    for model, metric, key, pct in rows:
        if key.startswith("head_") and not any(key in cols[c] for c in names):
            continue  # the head's figures beside the route reward's: only when the route reward is used
        cells = [str(cols[c].get(key, "-")) if key == "bal_n" else _pm(cols[c].get(key), pct) for c in names]
        out.append(f"| {model} | {metric} | " + " | ".join(cells) + " |")
    return out


def _alg2_lines(a: dict[str, Any], horizon: int) -> list[str]:
    n_steps = a.get("horizon", horizon)
    secs = a.get("horizon_s", 0.1 * n_steps)
    return [
        f"- N = {n_steps} steps = {secs:.1f} s: {a['n']} intervention steps; the EPM sides with the "
        f"human (sum_r_human >= predicted sum_r_agent) in **{100 * a['agreement']:.1f} %** (paper: 94.2 %), ties "
        f"{a['ties']}; Cohen's kappa against the human's own verdict: {_pm(a.get('kappa_human'))} (the human always "
        "says 'my action was better', and kappa against a constant rater is 0 or undefined: this agreement is only "
        "the EPM's rate of siding with the human, and the truth below is what can judge it)",
        f"  - predicted agent crashes within the horizon: {100 * a['pred_crash_rate']:.1f} %; mean sum_r_human "
        f"{a['mean_human']:.3f}, mean predicted sum_r_agent {a['mean_agent']:.3f}",
    ]  # fmt: skip


def _truth_lines(t: dict[str, Any]) -> list[str]:
    return [
        "", f"## Against the true counterfactuals (forked simulation during training, N = {t.get('horizon', 4)})", "",
        f"- matched intervention steps: {t['matched']}",
        f"- base rate: the interventions were truly better (sum_r_human >= true sum_r_agent) in "
        f"{100 * t['true_human_agreement']:.1f} % of them; a verdict that always says 'human better' matches the "
        "truth that often with kappa 0",
        f"- EPM verdict = true verdict: {100 * t['verdict_agreement_open']:.1f} %, kappa {_pm(t.get('kappa_open'))} "
        f"(models rolled with the true actions; EPM says 'human better' in {100 * t.get('epm_open_rate', 0):.1f} %); "
        f"{100 * t['verdict_agreement_closed']:.1f} %, kappa {_pm(t.get('kappa_closed'))} (Algorithm 2 with the "
        "checkpoint's Q)",
        f"- MAE of predicted sum_r_agent against the true one: {t['ret_mae']:.3f}",
        f"- crash prediction on the counterfactual rollouts: accuracy {100 * t['crash_accuracy']:.1f} %, F1 "
        f"{100 * t['crash_f1']:.1f} %, balanced accuracy {_pm(t.get('crash_balanced_accuracy'), True)} %, kappa "
        f"{_pm(t.get('crash_kappa'))} (true crash rate {100 * t['true_crash_rate']:.1f} %, predicted "
        f"{100 * t['pred_crash_rate']:.1f} %)",
    ]  # fmt: skip


def _head_line(h: dict[str, Any]) -> list[str]:
    """The same at N with the reward head instead of the route reward (not used for the verdicts)."""
    return [
        f"- with the reward head instead (not used): the EPM sides with the human in {100 * h['agreement']:.1f} % "
        f"(mean predicted sum_r_agent {h['mean_agent']:.3f}); EPM verdict = true verdict "
        f"{100 * h['verdict_agreement_open']:.1f} %, kappa {_pm(h.get('kappa_open'))} (open loop), "
        f"{100 * h['verdict_agreement_closed']:.1f} %, kappa {_pm(h.get('kappa_closed'))} (Algorithm 2); MAE of "
        f"predicted sum_r_agent {h['ret_mae']:.3f}",
    ]


def _horizon_lines(rows: list[dict[str, Any]]) -> list[str]:
    """The truth comparison at every horizon N (the recorded rollouts cut to N)."""
    out = ["### Against the truth by horizon N (open loop = models rolled with the true actions)", "",
           "| N (steps) | N (s) | matched | truly human better (%) | verdict = truth, open (%) | kappa open | "
           "verdict = truth, Algorithm 2 (%) | kappa Algorithm 2 | MAE of sum_r_agent |",
           "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for r in rows:
        head = f"| {r['horizon']} | {r['horizon_s']:.1f} |"
        if not r.get("available") or not r.get("matched"):
            out.append(head + f" not available: {r.get('why', 'no matched steps')} |" + " |" * 6)
            continue
        out.append(head + f" {r['matched']} | {100 * r['true_human_agreement']:.1f} | "
                   f"{100 * r['verdict_agreement_open']:.1f} | {_pm(r.get('kappa_open'))} | "
                   f"{100 * r['verdict_agreement_closed']:.1f} | {_pm(r.get('kappa_closed'))} | "
                   f"{r['ret_mae']:.3f} |")  # fmt: skip
    return out


def _reward_line(summary: dict[str, Any]) -> str:
    """Where the predicted rewards come from (``reward_from``) and, for the route, its fitted values."""
    rr = summary.get("route_reward")
    if summary.get("reward_from", "head") != "route" or not rr:
        return "Predicted rewards: the predictor's reward head (reward_from = head, the paper's)."
    by = "`train`" if rr.get("fitted_by") == "train" else "`evaluate` (the models file predates it)"
    return (
        "Predicted rewards: r_pos of the distance from the ego's pixel to the nearest route pixel of the predicted "
        f"frame (channel 1 above {rr['threshold']:.0f}, {rr['m_per_px']} m/px, delta {rr['delta']}, beta "
        f"{rr['beta']}) plus an offset of {rr['offset']:+.4f} (reward_from = route); threshold and offset "
        f"fitted by {by} on the training env's selection split ({rr.get('fit_transitions', '?')} non-crash "
        "transitions; lowest reward MAE). The reward head's figures are listed beside the route reward's."
    )


def markdown(summary: dict[str, Any]) -> str:
    cols = summary["table"]
    secs = summary.get("seconds", {})
    cost = ", ".join(f"{k} {v / 60:.1f} min" for k, v in secs.items()) or "not recorded"
    lines = [
        "# Evaluation Prediction Module", "",
        f"Run: `{summary['run']}`; horizon N = {summary['horizon']} steps = {summary.get('horizon_s', 0.4):.1f} s; "
        f"models `{summary['models']}` (predictor `{summary.get('predictor', 'paper')}`, classifier target: "
        f"{summary.get('classifier_target', 'crash')}; training cost {cost} on {summary.get('device', 'cpu')}, "
        f"{summary.get('train_transitions', '?')} training transitions; verdicts by the "
        f"{summary.get('verdict_model', 'image')} EPM).", "", _reward_line(summary), "",
        "## The paper's EPM table, ours beside it", "", *paper_table(summary), "",
        "## Every score (held-out episodes; ± = std over bootstrap resamples of episodes)", "",
        *_rows(cols, DETAIL_ROWS), "",
        "| set | transitions | episodes | crashes | positives of the target |", "|---|---|---|---|---|",
        *[f"| {c} | {v['transitions']} | {v['episodes']} | {v['crashes']} | {v.get('positives', '-')} |"
          for c, v in cols.items()],
    ]  # fmt: skip
    if summary.get("structured"):
        lines += ["", "## Structured-state baseline (same interfaces on the env's low-dimensional state)", "",
                  *_rows(summary["structured"], STRUCTURED_ROWS)]  # fmt: skip
    lines += [
        "",
        "## Algorithm 2: EPM against the human's interventions",
        "",
        *_alg2_lines(summary["algorithm2"], summary["horizon"]),
    ]
    if summary.get("algorithm2_long"):
        lines += _alg2_lines(summary["algorithm2_long"], summary["horizon"])
    t = summary.get("truth")
    if t and t.get("matched"):
        lines += _truth_lines(t)
        if summary.get("truth_head"):
            lines += _head_line(summary["truth_head"])
    else:
        lines += ["", "No true counterfactuals in this run (`counterfactual/` is empty or absent)."]
    if summary.get("truth_horizons"):
        lines += ["", *_horizon_lines(summary["truth_horizons"])]
    if summary["gallery"]:
        lines += ["", "## Disagreement gallery", ""]
        lines += [f"![{Path(g).stem}]({g})" for g in summary["gallery"]]
    return "\n".join(lines) + "\n"


def write_report(out_dir: Path, summary: dict[str, Any]) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out_dir / "report.json", json.dumps(summary, indent=2, default=float))
    atomic_write_text(out_dir / "report.md", markdown(summary))
