"""Training the predictive model and the crash classifier, and the metrics of the paper's EPM table.

Both train with Nadam on batches drawn without replacement from the training episodes (seeded torch generator),
with the joint geometric augmentation and pixel noise of :mod:`.models`. The classifier's binary cross-entropy
weighs the crash class by n_no_crash / n_crash (``balance``). Metrics are over held-out episodes: accuracy and F1 of
C; SSIM loss (1 - SSIM), frame MAE and reward MAE of O, and the MAE of the "next frame = current frame" baseline.
The +- of the table is the standard deviation over bootstrap resamples of the evaluation episodes.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor

from .config import ClassifierConfig, PredictiveConfig
from .data import Transitions
from .models import CrashClassifier, PredictiveModel, augment, binary_metrics, pixel_noise, ssim_loss


def _img(a: np.ndarray) -> Tensor:
    return torch.from_numpy(a).float().div_(255.0)


def batch_tensors(tr: Transitions, idx: np.ndarray) -> dict[str, Tensor]:
    """Clean stacks of s and s' in [0, 1], the true next frame, sensors, action, reward and crash label."""
    return {
        "s": _img(tr.stack(tr.s_ids[idx])),
        "s_next": _img(tr.stack(tr.n_ids[idx])),
        "frame": _img(tr.frames[tr.n_ids[idx, -1]]),
        "sensors": torch.from_numpy(tr.sensors[idx]).float(),
        "next_sensors": torch.from_numpy(tr.next_sensors[idx]).float(),
        "action": torch.from_numpy(tr.action[idx]),
        "reward": torch.from_numpy(tr.reward[idx]).float(),
        "crashed": torch.from_numpy(tr.crashed[idx].astype(np.float32)),
    }


def _batches(n: int, size: int, gen: torch.Generator) -> list[np.ndarray]:
    perm = torch.randperm(n, generator=gen).numpy()
    return [perm[i : i + size] for i in range(0, n, size)]


def predictive_loss(model: PredictiveModel, b: dict[str, Tensor], cfg: PredictiveConfig) -> Tensor:
    frame, reward, sens = model(b["s"], b["sensors"], b["action"])
    scale = model.sensor_scale
    return (
        cfg.ssim_weight * ssim_loss(frame, b["frame"], cfg.ssim_window)
        + cfg.mae_weight * F.l1_loss(frame, b["frame"])
        + cfg.reward_weight * F.l1_loss(reward, b["reward"])
        + cfg.sensor_weight * F.l1_loss(sens / scale, b["next_sensors"] / scale)
    )


def train_predictive(
    tr: Transitions, idx: np.ndarray, cfg: PredictiveConfig, n_actions: int, seed: int, progress: bool = True
) -> PredictiveModel:
    """A predictive model trained on the transitions ``idx``."""
    from tqdm import tqdm

    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    shape = (tr.s_ids.shape[1] * 3, *tr.frames.shape[-2:])
    model = PredictiveModel(shape, n_actions, cfg.channels, cfg.dropout, cfg.input_noise)
    opt = torch.optim.NAdam(model.parameters(), lr=cfg.lr)
    model.train()
    bar = tqdm(range(cfg.epochs), desc="predictive", disable=not progress, file=sys.stderr)
    for _ in bar:
        losses = []
        for bi in _batches(len(idx), cfg.batch_size, gen):
            b = batch_tensors(tr, idx[bi])
            b["s"], b["frame"] = augment([b["s"], b["frame"]], cfg.augment, gen)
            b["s"] = pixel_noise(b["s"], cfg.augment, gen)
            loss = predictive_loss(model, b, cfg)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(loss.item())
        bar.set_postfix(loss=f"{np.mean(losses):.4f}")
    return model.eval()


def train_classifier(
    tr: Transitions, idx: np.ndarray, cfg: ClassifierConfig, seed: int, progress: bool = True
) -> tuple[CrashClassifier, float]:
    """A crash classifier trained on ``idx``, and the crash-class weight it used."""
    from tqdm import tqdm

    torch.manual_seed(seed + 1)
    gen = torch.Generator().manual_seed(seed + 1)
    shape = (tr.s_ids.shape[1] * 3, *tr.frames.shape[-2:])
    model = CrashClassifier(shape, cfg.channels, cfg.dropout, cfg.input_noise)
    opt = torch.optim.NAdam(model.parameters(), lr=cfg.lr)
    n_pos = int(tr.crashed[idx].sum())
    pos_weight = (len(idx) - n_pos) / n_pos if cfg.balance and n_pos else 1.0
    model.train()
    bar = tqdm(range(cfg.epochs), desc="classifier", disable=not progress, file=sys.stderr)
    for _ in bar:
        losses = []
        for bi in _batches(len(idx), cfg.batch_size, gen):
            b = batch_tensors(tr, idx[bi])
            b["s"], b["s_next"] = augment([b["s"], b["s_next"]], cfg.augment, gen)
            b["s"], b["s_next"] = pixel_noise(b["s"], cfg.augment, gen), pixel_noise(b["s_next"], cfg.augment, gen)
            logit = model(b["s"], b["s_next"], b["sensors"], b["next_sensors"])
            loss = F.binary_cross_entropy_with_logits(logit, b["crashed"], pos_weight=torch.tensor(pos_weight))
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(loss.item())
        bar.set_postfix(loss=f"{np.mean(losses):.4f}")
    return model.eval(), float(pos_weight)


@torch.no_grad()
def predictive_errors(model: PredictiveModel, tr: Transitions, idx: np.ndarray, window: int) -> dict[str, np.ndarray]:
    """Per transition: SSIM loss, frame MAE, reward absolute error, and the copy baseline's frame MAE and SSIM loss."""
    out: dict[str, list[np.ndarray]] = {k: [] for k in ("ssim_loss", "frame_mae", "reward_ae", "copy_mae", "copy_ssim")}
    model.eval()
    for i in range(0, len(idx), 256):
        b = batch_tensors(tr, idx[i : i + 256])
        frame, reward, _ = model(b["s"], b["sensors"], b["action"])
        cur = b["s"][:, -3:]
        out["ssim_loss"].append(ssim_loss(frame, b["frame"], window, per_sample=True).numpy())
        out["frame_mae"].append((frame - b["frame"]).abs().mean(dim=(1, 2, 3)).numpy())
        out["reward_ae"].append((reward - b["reward"]).abs().numpy())
        out["copy_mae"].append((cur - b["frame"]).abs().mean(dim=(1, 2, 3)).numpy())
        out["copy_ssim"].append(ssim_loss(cur, b["frame"], window, per_sample=True).numpy())
    return {k: np.concatenate(v) for k, v in out.items()}


@torch.no_grad()
def crash_probabilities(model: CrashClassifier, tr: Transitions, idx: np.ndarray) -> np.ndarray:
    model.eval()
    probs = []
    for i in range(0, len(idx), 256):
        b = batch_tensors(tr, idx[i : i + 256])
        probs.append(torch.sigmoid(model(b["s"], b["s_next"], b["sensors"], b["next_sensors"])).numpy())
    return np.concatenate(probs) if probs else np.zeros(0, np.float32)


def bootstrap(episodes: np.ndarray, fn: Any, n: int, seed: int) -> tuple[float, float]:
    """``fn(mask)`` on all transitions, and its standard deviation over ``n`` resamples of whole episodes."""
    value = float(fn(np.arange(len(episodes))))
    uniq, inv = np.unique(episodes, return_inverse=True)
    groups = [np.nonzero(inv == k)[0] for k in range(len(uniq))]
    rng = np.random.default_rng(seed)
    vals = []
    for _ in range(n):
        pick = rng.integers(len(groups), size=len(groups))
        vals.append(float(fn(np.concatenate([groups[k] for k in pick]))))
    return value, float(np.nanstd(vals)) if vals else 0.0


def epm_table_column(
    pred: PredictiveModel, clf: CrashClassifier, tr: Transitions, idx: np.ndarray, threshold: float, window: int,
    n_boot: int, seed: int,
) -> dict[str, Any]:  # fmt: skip
    """One column of the paper's EPM table (value and +- for each metric) on transitions ``idx``."""
    err = predictive_errors(pred, tr, idx, window)
    prob = crash_probabilities(clf, tr, idx)
    y = tr.crashed[idx]
    eps = tr.episode[idx]
    col: dict[str, Any] = {"transitions": int(len(idx)), "episodes": int(len(np.unique(eps))), "crashes": int(y.sum())}
    for name, fn in (
        ("accuracy", lambda m: binary_metrics(y[m], prob[m] > threshold)["accuracy"]),
        ("f1", lambda m: binary_metrics(y[m], prob[m] > threshold)["f1"]),
        ("ssim_loss", lambda m: err["ssim_loss"][m].mean()),
        ("reward_mae", lambda m: err["reward_ae"][m].mean()),
        ("frame_mae", lambda m: err["frame_mae"][m].mean()),
        ("copy_frame_mae", lambda m: err["copy_mae"][m].mean()),
        ("copy_ssim_loss", lambda m: err["copy_ssim"][m].mean()),
    ):
        col[name] = bootstrap(eps, fn, n_boot, seed)
    col.update({k: v for k, v in binary_metrics(y, prob > threshold).items() if k in ("precision", "recall")})
    return col
