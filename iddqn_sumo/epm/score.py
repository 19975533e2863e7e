"""The EPM's held-out scores: one column of the report's table per test set, for the image models and the
structured-state baseline.

Classifier: accuracy, precision, recall, F1, balanced accuracy and the positive base rate, on the test set as it
is (crashes rare) and on a **balanced** subset of it (keys ``bal_*``: all positives and as many random
negatives, the kind of test set on which the paper's 93 % accuracy with 92 % F1 is possible). Predictor: SSIM
loss and frame MAE against the copy-last-frame baseline, reward MAE and **bias** (mean predicted - true, also over
non-crash steps only), and the bias of the reward summed over windows of N consecutive transitions
(teacher-forced; Algorithm 2's rule: a window with a crash is -1 for both) beside the mean true sum. The +- is the
standard deviation over bootstrap resamples of whole episodes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from torch import nn

from .config import ClassifierConfig
from .data import Transitions
from .fit import (
    bootstrap,
    crash_probabilities,
    labels,
    predictive_errors,
    structured_errors,
    structured_probabilities,  # fmt: skip
)
from .metrics import balanced_subset, binary_metrics
from .models import RouteRewardPredictor

CLASSIFIER_KEYS = ("accuracy", "precision", "recall", "f1", "balanced_accuracy")


def window_sums(values: np.ndarray, tr: Transitions, idx: np.ndarray, n: int) -> np.ndarray:
    """Sums of ``values`` (aligned with ``idx``) over every run of ``n`` consecutive transitions of one episode
    inside ``idx`` (ordered as in ``tr``)."""
    pos = {int(i): k for k, i in enumerate(idx)}
    out = []
    for i in idx:
        ks = [pos.get(int(i) + j) for j in range(n)]
        if any(x is None for x in ks):
            continue
        last = int(i) + n - 1
        if tr.episode[last] != tr.episode[i] or tr.pos[last] != tr.pos[i] + n - 1:
            continue
        out.append(float(values[ks].sum()))  # type: ignore[index]
    return np.array(out)


def classifier_scores(y: np.ndarray, prob: np.ndarray, eps: np.ndarray, thr: float, n_boot: int, seed: int
                      ) -> dict[str, Any]:  # fmt: skip
    """Metrics on the set as it is and on its balanced subset (value +- bootstrap std for each)."""
    out: dict[str, Any] = {}
    bal = balanced_subset(y, seed)
    for name, sel in (("", np.arange(len(y))), ("bal_", bal)):
        ys, ps, es = y[sel], prob[sel] > thr, eps[sel]
        m = binary_metrics(ys, ps)
        out[f"{name}n"], out[f"{name}base_rate"] = int(m["n"]), m["base_rate"]
        out[f"{name}predicted_rate"] = m["predicted_rate"]
        for key in CLASSIFIER_KEYS:
            out[f"{name}{key}"] = _boot_metric(ys, ps, es, key, n_boot, seed)
    return out


def _boot_metric(y: np.ndarray, p: np.ndarray, eps: np.ndarray, key: str, n_boot: int, seed: int
                 ) -> tuple[float, float]:  # fmt: skip
    if not len(y):
        return float("nan"), 0.0
    return bootstrap(eps, lambda s: binary_metrics(y[s], p[s])[key], n_boot, seed)


def image_column(
    pred: nn.Module, clf: nn.Module, tr: Transitions, idx: np.ndarray, ccfg: ClassifierConfig, window: int,
    horizon: int, n_boot: int, seed: int, dev: torch.device,
) -> dict[str, Any]:  # fmt: skip
    """One column of the EPM table for the image models on transitions ``idx``."""
    err = predictive_errors(pred, tr, idx, window, dev)
    y = labels(tr, ccfg)[idx]
    eps = tr.episode[idx]
    col: dict[str, Any] = {"transitions": int(len(idx)), "episodes": int(len(np.unique(eps))), "crashes": int(
        tr.crashed[idx].sum()), "positives": int(y.sum())}  # fmt: skip
    col.update(classifier_scores(y, crash_probabilities(clf, tr, idx, dev), eps, ccfg.threshold, n_boot, seed))
    for name, key in (
        ("ssim_loss", "ssim_loss"),
        ("reward_mae", "reward_ae"),
        ("reward_bias", "reward_err"),
        ("frame_mae", "frame_mae"),
        ("copy_frame_mae", "copy_mae"),
        ("copy_ssim_loss", "copy_ssim"),
    ):
        col[name] = bootstrap(eps, lambda m, k=key: err[k][m].mean(), n_boot, seed)  # fmt: skip
    col["frame_mae_ratio"] = col["frame_mae"][0] / max(col["copy_frame_mae"][0], 1e-12)
    col.update(sum_bias(err["reward_err"], tr, idx, horizon))
    col["reward_from"] = "route" if isinstance(pred, RouteRewardPredictor) else "head"
    if col["reward_from"] == "route":  # the head's figures beside the route reward's, on the same transitions
        col["head_reward_mae"] = bootstrap(eps, lambda m: np.abs(err["head_reward_err"][m]).mean(), n_boot, seed)
        head = sum_bias(err["head_reward_err"], tr, idx, horizon)
        col.update({f"head_{k}": head[k] for k in ("sum_reward_bias", "reward_bias_no_crash")})
    return col


def sum_bias(err: np.ndarray, tr: Transitions, idx: np.ndarray, horizon: int) -> dict[str, float]:
    """The reward head's bias where Algorithm 2 uses it: the mean error of the reward summed over N-step windows
    with Algorithm 2's rule (a window with a true crash sums to -1 for both, so it adds no error), beside the mean
    true N-step sum; and the per-step bias over non-crash transitions."""
    crashed = tr.crashed[idx]
    hit = window_sums(crashed.astype(np.float64), tr, idx, horizon) > 0
    e = np.where(hit, 0.0, window_sums(np.where(crashed, 0.0, err), tr, idx, horizon))
    r = np.where(hit, -1.0, window_sums(tr.reward[idx].astype(np.float64), tr, idx, horizon))
    nan = float("nan")
    safe = err[~crashed]
    return {
        "sum_reward_bias": float(e.mean()) if len(e) else nan,
        "mean_sum_reward": float(r.mean()) if len(r) else nan,
        "sum_windows": int(len(e)),
        "reward_bias_no_crash": float(safe.mean()) if len(safe) else nan,
    }


def structured_column(
    pred: nn.Module, clf: nn.Module, tr: Transitions, idx: np.ndarray, ccfg: ClassifierConfig, horizon: int,
    n_boot: int, seed: int, dev: torch.device,
) -> dict[str, Any]:  # fmt: skip
    """One column for the structured-state models (where ``tr`` has structured states)."""
    err = structured_errors(pred, tr, idx, dev)
    y = labels(tr, ccfg)[idx]
    eps = tr.episode[idx]
    col = classifier_scores(y, structured_probabilities(clf, tr, idx, dev), eps, ccfg.threshold, n_boot, seed)
    col["state_mae"] = bootstrap(eps, lambda m: err["state_mae"][m].mean(), n_boot, seed)
    col["copy_state_mae"] = bootstrap(eps, lambda m: err["copy_state_mae"][m].mean(), n_boot, seed)
    col["state_mae_ratio"] = col["state_mae"][0] / max(col["copy_state_mae"][0], 1e-12)
    col["reward_mae"] = bootstrap(eps, lambda m: np.abs(err["reward_err"][m]).mean(), n_boot, seed)
    col["reward_bias"] = bootstrap(eps, lambda m: err["reward_err"][m].mean(), n_boot, seed)
    col.update(sum_bias(err["reward_err"], tr, idx, horizon))
    return col
