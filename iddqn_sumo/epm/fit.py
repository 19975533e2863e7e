"""Training the predictive model and the crash classifier (image and structured), and their held-out scores.

All models train with Nadam on the training episodes' transitions (seeded torch generator), the image ones with the
joint geometric augmentation and pixel noise of :mod:`.models`. **Model selection**: a share of the training
groups (``select_fraction``, whole episodes with their branches) is held out, and the epoch with the best validation
score is kept (lowest loss for O, highest F1 on a balanced validation subset for C). The classifier draws **balanced
batches** (half crashes, drawn with replacement) unless told to weight the loss instead. The predictor's reward head
is **debiased** after training: its mean error on the validation split's non-crash transitions is subtracted
(in a rollout a crash step's reward is never the head's: the classifier's crash sets the sum to -1).
"""

from __future__ import annotations

import copy
import sys
from collections.abc import Callable
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor, nn

from .config import ClassifierConfig, PredictiveConfig, StructuredConfig
from .data import Transitions, crash_within, split_indices
from .metrics import balanced_subset, binary_metrics
from .models import (
    CrashClassifier,
    RouteRewardPredictor,
    augment,
    make_classifier,
    make_predictor,
    pixel_noise,
    ssim_loss,  # fmt: skip
)
from .route_reward import RouteReward, fit_route_reward
from .structured import StructuredClassifier, StructuredPredictor

CPU = torch.device("cpu")


def _img(a: np.ndarray, dev: torch.device) -> Tensor:
    return torch.from_numpy(a).to(dev).float().div_(255.0)


def batch_tensors(tr: Transitions, idx: np.ndarray, dev: torch.device = CPU) -> dict[str, Tensor]:
    """Clean stacks of s and s' in [0, 1], the true next frame, sensors, action, reward and crash label."""
    out = {
        "s": _img(tr.stack(tr.s_ids[idx]), dev),
        "s_next": _img(tr.stack(tr.n_ids[idx]), dev),
        "frame": _img(tr.frames[tr.n_ids[idx, -1]], dev),
        "sensors": torch.from_numpy(tr.sensors[idx]).float().to(dev),
        "next_sensors": torch.from_numpy(tr.next_sensors[idx]).float().to(dev),
        "action": torch.from_numpy(tr.action[idx]).to(dev),
        "reward": torch.from_numpy(tr.reward[idx]).float().to(dev),
        "crashed": torch.from_numpy(tr.crashed[idx].astype(np.float32)).to(dev),
    }
    if tr.state is not None and tr.next_state is not None:
        out["x"] = torch.from_numpy(tr.state[idx]).float().to(dev)
        out["x_next"] = torch.from_numpy(tr.next_state[idx]).float().to(dev)
    return out


def labels(tr: Transitions, cfg: ClassifierConfig) -> np.ndarray:
    """The classifier's target of every transition: s' is a crash, or a crash within ``target_k`` steps."""
    return crash_within(tr, cfg.target_k) if cfg.target == "within" else tr.crashed.copy()


def _batches(n: int, size: int, gen: torch.Generator) -> list[np.ndarray]:
    perm = torch.randperm(n, generator=gen).numpy()
    return [perm[i : i + size] for i in range(0, n, size)]


def balanced_batches(y: np.ndarray, size: int, n_batches: int, gen: torch.Generator) -> list[np.ndarray]:
    """Positions into ``y``: ``n_batches`` batches, each half positives and half negatives (with replacement)."""
    pos, neg = np.nonzero(y)[0], np.nonzero(~y)[0]
    if not len(pos) or not len(neg):
        return _batches(len(y), size, gen)[:n_batches]
    half = max(1, size // 2)
    p = torch.randint(len(pos), (n_batches, half), generator=gen).numpy()
    q = torch.randint(len(neg), (n_batches, size - half), generator=gen).numpy()
    return [np.concatenate([pos[p[k]], neg[q[k]]]) for k in range(n_batches)]


def _fit(model: nn.Module, lr: float, epochs: int, batches: Callable[[], list[np.ndarray]],
         loss_fn: Callable[[np.ndarray], Tensor], score: Callable[[], float] | None, desc: str, progress: bool
         ) -> tuple[nn.Module, list[float]]:  # fmt: skip
    """Epochs of Nadam; keeps the state of the epoch with the best ``score`` (higher is better) when given."""
    from tqdm import tqdm

    opt = torch.optim.NAdam(model.parameters(), lr=lr)
    best, best_state, history = -np.inf, None, []
    bar = tqdm(range(epochs), desc=desc, disable=not progress, file=sys.stderr)
    for _ in bar:
        model.train()
        losses = []
        for bi in batches():
            loss = loss_fn(bi)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            losses.append(loss.item())
        s = score() if score is not None else -float(np.mean(losses))
        history.append(float(s))
        if s > best or best_state is None:
            best, best_state = s, copy.deepcopy(model.state_dict())
        bar.set_postfix(loss=f"{np.mean(losses):.4f}", val=f"{s:.4f}")
    if best_state is not None:
        model.load_state_dict(best_state)
    return model.eval(), history


def predictive_loss(model: nn.Module, b: dict[str, Tensor], cfg: PredictiveConfig) -> Tensor:
    frame, reward, sens = model(b["s"], b["sensors"], b["action"])
    scale = model.sensor_scale
    return (
        cfg.ssim_weight * ssim_loss(frame, b["frame"], cfg.ssim_window)
        + cfg.mae_weight * F.l1_loss(frame, b["frame"])
        + cfg.reward_weight * F.l1_loss(reward, b["reward"])
        + cfg.sensor_weight * F.l1_loss(sens / scale, b["next_sensors"] / scale)
    )


@torch.no_grad()
def _mean_loss(fn: Callable[[np.ndarray], Tensor], idx: np.ndarray, size: int = 256) -> float:
    vals = [(fn(idx[i : i + size]).item(), len(idx[i : i + size])) for i in range(0, len(idx), size)]
    return sum(v * n for v, n in vals) / max(1, sum(n for _, n in vals))


def train_predictive(
    tr: Transitions, idx: np.ndarray, cfg: PredictiveConfig, n_actions: int, seed: int, progress: bool = True,
    ego_row: int | None = None, device: torch.device = CPU,
) -> nn.Module:  # fmt: skip
    """A predictive model trained on the transitions ``idx`` (best epoch on a validation split, reward debiased)."""
    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    h, w = tr.frames.shape[-2:]
    row = ego_row if ego_row is not None else h - 1
    model = make_predictor(cfg, (tr.s_ids.shape[1] * 3, h, w), n_actions, row).to(device)
    fit_idx, val_idx = split_indices(tr, idx, cfg.select_fraction, seed) if cfg.select_fraction else (idx, idx[:0])

    def loss_fn(bi: np.ndarray) -> Tensor:
        b = batch_tensors(tr, bi, device)
        if model.training:
            b["s"], b["frame"] = augment([b["s"], b["frame"]], cfg.augment, gen, (row, (w - 1) / 2))
            b["s"] = pixel_noise(b["s"].cpu(), cfg.augment, gen).to(device)
        return predictive_loss(model, b, cfg)

    def score() -> float:
        model.eval()
        return -_mean_loss(loss_fn, val_idx)

    def batches() -> list[np.ndarray]:
        out = [fit_idx[b] for b in _batches(len(fit_idx), cfg.batch_size, gen)]
        return out[: cfg.batches_per_epoch] if cfg.batches_per_epoch else out

    model, _ = _fit(model, cfg.lr, cfg.epochs, batches, loss_fn, score if len(val_idx) else None, "predictive",
                    progress)  # fmt: skip
    if cfg.reward_debias:
        ref = val_idx if len(val_idx) else fit_idx
        ref = ref[~tr.crashed[ref]] if (~tr.crashed[ref]).any() else ref
        err = predictive_errors(model, tr, ref, cfg.ssim_window, device)["reward_err"]
        model.reward_bias -= float(err.mean())
    return model


def train_classifier(
    tr: Transitions, idx: np.ndarray, cfg: ClassifierConfig, seed: int, progress: bool = True,
    ego_row: int | None = None, device: torch.device = CPU,
) -> tuple[CrashClassifier, float]:  # fmt: skip
    """A crash classifier trained on ``idx`` (best epoch by F1 on a balanced validation subset), and the
    crash-class loss weight it used (1 with balanced batches)."""
    torch.manual_seed(seed + 1)
    gen = torch.Generator().manual_seed(seed + 1)
    h, w = tr.frames.shape[-2:]
    row = ego_row if ego_row is not None else h - 1
    model = make_classifier(cfg, (tr.s_ids.shape[1] * 3, h, w), row).to(device)
    y_all = labels(tr, cfg)
    fit_idx, val_idx = split_indices(tr, idx, cfg.select_fraction, seed) if cfg.select_fraction else (idx, idx[:0])
    y = y_all[fit_idx]
    n_pos = int(y.sum())
    by_batch = cfg.balance and cfg.balanced_batches
    pos_weight = (len(y) - n_pos) / n_pos if cfg.balance and not by_batch and n_pos else 1.0
    n_batches = cfg.batches_per_epoch or max(1, -(-len(fit_idx) // cfg.batch_size))

    def batches() -> list[np.ndarray]:
        if by_batch:
            return [fit_idx[b] for b in balanced_batches(y, cfg.batch_size, n_batches, gen)]
        return [fit_idx[b] for b in _batches(len(fit_idx), cfg.batch_size, gen)]

    def loss_fn(bi: np.ndarray) -> Tensor:
        b = batch_tensors(tr, bi, device)
        b["s"], b["s_next"] = augment([b["s"], b["s_next"]], cfg.augment, gen, (row, (w - 1) / 2))
        b["s"] = pixel_noise(b["s"].cpu(), cfg.augment, gen).to(device)
        b["s_next"] = pixel_noise(b["s_next"].cpu(), cfg.augment, gen).to(device)
        logit = model(b["s"], b["s_next"], b["sensors"], b["next_sensors"])
        target = torch.from_numpy(y_all[bi].astype(np.float32)).to(device)
        return F.binary_cross_entropy_with_logits(logit, target, pos_weight=torch.tensor(pos_weight, device=device))

    sel = val_idx[balanced_subset(y_all[val_idx], seed)] if len(val_idx) else val_idx

    def score() -> float:
        p = crash_probabilities(model, tr, sel, device)
        return binary_metrics(y_all[sel], p > cfg.threshold)["f1"]

    model, _ = _fit(model, cfg.lr, cfg.epochs, batches, loss_fn, score if len(sel) else None, "classifier", progress)
    return model, float(pos_weight)


def train_structured(
    tr: Transitions, idx: np.ndarray, cfg: StructuredConfig, ccfg: ClassifierConfig, n_actions: int, seed: int,
    progress: bool = True, device: torch.device = CPU,
) -> tuple[StructuredPredictor, StructuredClassifier]:  # fmt: skip
    """The structured-state predictor and classifier (same target and balancing as the image classifier)."""
    assert tr.state is not None and tr.next_state is not None
    torch.manual_seed(seed + 2)
    gen = torch.Generator().manual_seed(seed + 2)
    fit_idx, val_idx = split_indices(tr, idx, 0.15, seed)
    mean, std = tr.state[fit_idx].mean(0), tr.state[fit_idx].std(0)
    pred = StructuredPredictor(mean, std, n_actions, cfg.hidden, cfg.dropout).to(device)
    clf = StructuredClassifier(mean, std, cfg.hidden, cfg.dropout).to(device)
    n_b = max(1, -(-len(fit_idx) // cfg.batch_size))

    def p_loss(bi: np.ndarray) -> Tensor:
        b = batch_tensors_state(tr, bi, device)
        x_hat, r_hat = pred(b["x"], b["action"])
        return F.l1_loss((x_hat - b["x_next"]) / pred.norm.std, torch.zeros_like(x_hat)) + F.l1_loss(r_hat, b["reward"])

    def p_batches() -> list[np.ndarray]:
        return [fit_idx[b] for b in _batches(len(fit_idx), cfg.batch_size, gen)]

    score_p = (lambda: -_mean_loss(p_loss, val_idx)) if len(val_idx) else None
    pred, _ = _fit(pred, cfg.lr, cfg.epochs, p_batches, p_loss, score_p, "structured O", progress)
    y_all = labels(tr, ccfg)

    def c_loss(bi: np.ndarray) -> Tensor:
        b = batch_tensors_state(tr, bi, device)
        t = torch.from_numpy(y_all[bi].astype(np.float32)).to(device)
        return F.binary_cross_entropy_with_logits(clf(b["x"], b["x_next"]), t)

    sel = val_idx[balanced_subset(y_all[val_idx], seed)] if len(val_idx) else val_idx

    def score_c() -> float:
        return binary_metrics(y_all[sel], structured_probabilities(clf, tr, sel, device) > ccfg.threshold)["f1"]

    def c_batches() -> list[np.ndarray]:
        return [fit_idx[b] for b in balanced_batches(y_all[fit_idx], cfg.batch_size, n_b, gen)]

    clf, _ = _fit(clf, cfg.lr, cfg.epochs, c_batches, c_loss, score_c if len(sel) else None, "structured C", progress)
    safe = val_idx[~tr.crashed[val_idx]]
    if len(safe):
        with torch.no_grad():
            b = batch_tensors_state(tr, safe, device)
            pred.reward_bias -= float((pred(b["x"], b["action"])[1] - b["reward"]).mean())
    return pred, clf


def batch_tensors_state(tr: Transitions, idx: np.ndarray, dev: torch.device = CPU) -> dict[str, Tensor]:
    """Structured states, action and reward of transitions ``idx``."""
    assert tr.state is not None and tr.next_state is not None
    return {"x": torch.from_numpy(tr.state[idx]).float().to(dev),
            "x_next": torch.from_numpy(tr.next_state[idx]).float().to(dev),
            "action": torch.from_numpy(tr.action[idx]).to(dev),
            "reward": torch.from_numpy(tr.reward[idx]).float().to(dev)}  # fmt: skip


@torch.no_grad()
def predictive_errors(model: nn.Module, tr: Transitions, idx: np.ndarray, window: int, dev: torch.device = CPU
                      ) -> dict[str, np.ndarray]:  # fmt: skip
    """Per transition: SSIM loss, frame MAE, reward error (predicted - true) and its absolute value, and the copy
    baseline's frame MAE and SSIM loss. For a :class:`~.models.RouteRewardPredictor` the reward is the route
    reward and the head's error is given beside it (``head_reward_err``)."""
    keys = ("ssim_loss", "frame_mae", "reward_err", "head_reward_err", "copy_mae", "copy_ssim")
    out: dict[str, list[np.ndarray]] = {k: [] for k in keys}
    route = isinstance(model, RouteRewardPredictor)
    model.eval()
    for i in range(0, len(idx), 256):
        b = batch_tensors(tr, idx[i : i + 256], dev)
        frame, reward, _ = (model.inner if route else model)(b["s"], b["sensors"], b["action"])
        cur = b["s"][:, -3:]
        out["ssim_loss"].append(ssim_loss(frame, b["frame"], window, per_sample=True).cpu().numpy())
        out["frame_mae"].append((frame - b["frame"]).abs().mean(dim=(1, 2, 3)).cpu().numpy())
        out["head_reward_err"].append((reward - b["reward"]).cpu().numpy())
        r = model.route_reward(frame) if route else reward  # type: ignore[operator]
        out["reward_err"].append((r - b["reward"]).cpu().numpy())
        out["copy_mae"].append((cur - b["frame"]).abs().mean(dim=(1, 2, 3)).cpu().numpy())
        out["copy_ssim"].append(ssim_loss(cur, b["frame"], window, per_sample=True).cpu().numpy())
    res = {k: np.concatenate(v) if v else np.zeros(0, np.float32) for k, v in out.items()}
    res["reward_ae"] = np.abs(res["reward_err"])
    return res


@torch.no_grad()
def predicted_route_channel(model: nn.Module, tr: Transitions, idx: np.ndarray, dev: torch.device = CPU
                            ) -> np.ndarray:  # fmt: skip
    """(B, H, W) uint8 channel 1 (markings and route) of the model's predicted next frames of ``idx``."""
    model.eval()
    out = []
    for i in range(0, len(idx), 256):
        b = batch_tensors(tr, idx[i : i + 256], dev)
        frame = model(b["s"], b["sensors"], b["action"])[0][:, 1]
        out.append((frame * 255.0).round().clamp(0, 255).to(torch.uint8).cpu().numpy())
    return np.concatenate(out) if out else np.zeros((0, *tr.frames.shape[-2:]), np.uint8)


def fit_route_for(model: nn.Module, tr: Transitions, idx: np.ndarray, geometry: RouteReward,
                  thresholds: tuple[int, ...], dev: torch.device = CPU) -> dict[str, Any]:  # fmt: skip
    """The route reward's threshold and offset fitted on the model's predicted frames of ``idx`` (the selection
    split of the training env; :func:`~.route_reward.fit_route_reward`), as the dict stored with the models."""
    rr, table = fit_route_reward(predicted_route_channel(model, tr, idx, dev), tr.reward[idx], tr.crashed[idx],
                                 geometry, thresholds)  # fmt: skip
    return {**rr.to_dict(), "fit_mae": table, "fit_transitions": int((~tr.crashed[idx]).sum())}


@torch.no_grad()
def crash_probabilities(model: CrashClassifier, tr: Transitions, idx: np.ndarray, dev: torch.device = CPU
                        ) -> np.ndarray:  # fmt: skip
    model.eval()
    probs = []
    for i in range(0, len(idx), 256):
        b = batch_tensors(tr, idx[i : i + 256], dev)
        probs.append(torch.sigmoid(model(b["s"], b["s_next"], b["sensors"], b["next_sensors"])).cpu().numpy())
    return np.concatenate(probs) if probs else np.zeros(0, np.float32)


@torch.no_grad()
def structured_probabilities(model: StructuredClassifier, tr: Transitions, idx: np.ndarray,
                             dev: torch.device = CPU) -> np.ndarray:  # fmt: skip
    model.eval()
    out = [torch.sigmoid(model(b["x"], b["x_next"])).cpu().numpy()
           for b in (batch_tensors_state(tr, idx[i : i + 1024], dev) for i in range(0, len(idx), 1024))]  # fmt: skip
    return np.concatenate(out) if out else np.zeros(0, np.float32)


@torch.no_grad()
def structured_errors(model: StructuredPredictor, tr: Transitions, idx: np.ndarray, dev: torch.device = CPU
                      ) -> dict[str, np.ndarray]:  # fmt: skip
    """Per transition: standardised state MAE of the prediction and of copying the state, reward error."""
    model.eval()
    parts: dict[str, list[np.ndarray]] = {"state_mae": [], "copy_state_mae": [], "reward_err": []}
    for i in range(0, len(idx), 1024):
        b = batch_tensors_state(tr, idx[i : i + 1024], dev)
        x_hat, r_hat = model(b["x"], b["action"])
        std = model.norm.std
        parts["state_mae"].append(((x_hat - b["x_next"]).abs() / std).mean(1).cpu().numpy())
        parts["copy_state_mae"].append(((b["x"] - b["x_next"]).abs() / std).mean(1).cpu().numpy())
        parts["reward_err"].append((r_hat - b["reward"]).cpu().numpy())
    return {k: np.concatenate(v) if v else np.zeros(0, np.float32) for k, v in parts.items()}


def bootstrap(episodes: np.ndarray, fn: Any, n: int, seed: int) -> tuple[float, float]:
    """``fn(mask)`` on all transitions, and its standard deviation over ``n`` resamples of whole episodes."""
    if not len(episodes):
        return float("nan"), 0.0
    value = float(fn(np.arange(len(episodes))))
    uniq, inv = np.unique(episodes, return_inverse=True)
    groups = [np.nonzero(inv == k)[0] for k in range(len(uniq))]
    rng = np.random.default_rng(seed)
    vals = []
    for _ in range(n):
        pick = rng.integers(len(groups), size=len(groups))
        vals.append(float(fn(np.concatenate([groups[k] for k in pick]))))
    return value, float(np.nanstd(vals)) if vals else 0.0
