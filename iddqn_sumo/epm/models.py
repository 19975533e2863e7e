"""The EPM's two networks, the SSIM loss, the augmentations and the classifier metrics.

* :class:`PredictiveModel` O(s, a) -> (s', r): an encoder-decoder with skip connections over the clean 4-frame
  stack, conditioned on the action (a learned embedding added at the bottleneck) and the sensors. It predicts the
  next clean frame as the current newest frame plus a learned change (the last layer starts at zero, so an untrained
  model is the "next frame = current frame" baseline), the reward, and the next sensors (needed to feed the
  predicted state to the agent's Q-network). Predicted frames stack into the next state of a rollout.
* :class:`CrashClassifier` C(s, s') -> logit of P(crash) from both stacks and both sensor vectors.

Both use Mish, dropout and a Gaussian noise layer on the input (training only), as in the paper's Table.
The SSIM is pytorch-msssim's (Wang et al. 2004, Gaussian window), not ours.
"""

from __future__ import annotations

import math

import numpy as np
import torch
import torch.nn.functional as F
from pytorch_msssim import ssim
from torch import Tensor, nn

from ..networks import SENSOR_SCALE
from .config import AugmentConfig


class GaussianNoise(nn.Module):
    """Adds N(0, std^2) noise in training mode (Keras' GaussianNoise layer)."""

    def __init__(self, std: float) -> None:
        super().__init__()
        self.std = std

    def forward(self, x: Tensor) -> Tensor:
        return x + torch.randn_like(x) * self.std if self.training and self.std > 0 else x


def ssim_loss(pred: Tensor, target: Tensor, window: int = 11, per_sample: bool = False) -> Tensor:
    """1 - SSIM of images in [0, 1] (B, C, H, W): 0 for identical images, growing as they differ."""
    value = ssim(pred, target, data_range=1.0, size_average=not per_sample, win_size=window)
    return 1.0 - value


def binary_metrics(y_true: np.ndarray, y_pred: np.ndarray) -> dict[str, float]:
    """Accuracy, precision, recall and F1 of boolean predictions (F1 = 0 when there are no positives at all)."""
    t, p = np.asarray(y_true, bool), np.asarray(y_pred, bool)
    tp, fp, fn = int((t & p).sum()), int((~t & p).sum()), int((t & ~p).sum())
    acc = float((t == p).mean()) if len(t) else float("nan")
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else 0.0
    return {"accuracy": acc, "precision": precision, "recall": recall, "f1": f1}


def augment(images: list[Tensor], cfg: AugmentConfig, gen: torch.Generator) -> list[Tensor]:
    """The same random rotation and zoom for every image of a sample (inputs and targets alike); pixel noise is
    added to the inputs only, by :func:`pixel_noise`."""
    if not cfg.enabled or (cfg.rotation_deg == 0 and cfg.zoom == 0):
        return images
    b = images[0].shape[0]
    ang = (torch.rand(b, generator=gen) * 2 - 1) * math.radians(cfg.rotation_deg)
    scale = 1.0 + (torch.rand(b, generator=gen) * 2 - 1) * cfg.zoom
    cos, sin = torch.cos(ang) / scale, torch.sin(ang) / scale
    theta = torch.stack([torch.stack([cos, -sin, torch.zeros(b)], 1), torch.stack([sin, cos, torch.zeros(b)], 1)], 1)
    out = []
    for img in images:
        grid = F.affine_grid(theta.to(img.dtype), list(img.shape), align_corners=False)
        out.append(F.grid_sample(img, grid, mode="bilinear", padding_mode="zeros", align_corners=False))
    return out


def pixel_noise(x: Tensor, cfg: AugmentConfig, gen: torch.Generator) -> Tensor:
    """Gaussian pixel noise augmentation of an input image in [0, 1]."""
    if not cfg.enabled or cfg.pixel_noise <= 0:
        return x
    return (x + torch.randn(x.shape, generator=gen) * cfg.pixel_noise).clamp(0, 1)


def _block(c_in: int, c_out: int, stride: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, 3, stride, 1), nn.GroupNorm(1, c_out), nn.Mish())


class PredictiveModel(nn.Module):
    """O(s, a): next clean frame, reward and next sensors from the clean stack s (in [0, 1]), sensors and action."""

    def __init__(
        self, image_shape: tuple[int, int, int], n_actions: int, channels: tuple[int, int, int], dropout: float,
        input_noise: float,
    ) -> None:  # fmt: skip
        super().__init__()
        c_in = image_shape[0]
        c1, c2, c3 = channels
        self.n_actions = n_actions
        self.noise = GaussianNoise(input_noise)
        self.stem = _block(c_in, c1, 1)
        self.down1, self.down2, self.down3 = _block(c1, c1, 2), _block(c1, c2, 2), _block(c2, c3, 2)
        self.action = nn.Embedding(n_actions, c3)
        self.sensor_in = nn.Linear(6, c3)
        self.drop = nn.Dropout(dropout)
        self.up3, self.up2, self.up1 = _block(c3 + c2, c2, 1), _block(c2 + c1, c1, 1), _block(c1 + c1, c1, 1)
        self.out = nn.Conv2d(c1, 3, 3, 1, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)
        self.head = nn.Sequential(nn.Linear(2 * c3, 64), nn.Mish(), nn.Dropout(dropout), nn.Linear(64, 7))
        self.register_buffer("sensor_scale", torch.tensor(SENSOR_SCALE, dtype=torch.float32))

    def forward(self, stack: Tensor, sensors: Tensor, action: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """stack (B, 12, H, W) in [0, 1] -> frame (B, 3, H, W) in [0, 1], reward (B,), sensors (B, 6)."""
        x0 = self.stem(self.noise(stack))
        x1 = self.down1(x0)
        x2 = self.down2(x1)
        x3 = self.down3(x2)
        cond = self.action(action) + self.sensor_in(sensors / self.sensor_scale)
        z = self.drop(x3 + cond[:, :, None, None])

        def up(a: Tensor, skip: Tensor, block: nn.Module) -> Tensor:
            a = F.interpolate(a, size=skip.shape[-2:], mode="nearest")
            return block(torch.cat([a, skip], 1))

        y = up(up(up(z, x2, self.up3), x1, self.up2), x0, self.up1)
        frame = (stack[:, -3:] + self.out(y)).clamp(0.0, 1.0)
        pooled = torch.cat([z.mean(dim=(2, 3)), cond], 1)
        h = self.head(pooled)
        reward = h[:, 0]
        next_sensors = sensors + h[:, 1:] * self.sensor_scale
        return frame, reward, next_sensors


class CrashClassifier(nn.Module):
    """C(s, s'): logit of P(crash) of the transition s -> s' (clean stacks in [0, 1], both sensor vectors)."""

    def __init__(
        self, image_shape: tuple[int, int, int], channels: tuple[int, ...], dropout: float, input_noise: float
    ) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        c_in = 2 * image_shape[0]
        for c in channels:
            layers.append(_block(c_in, c, 2))
            c_in = c
        self.noise = GaussianNoise(input_noise)
        self.convs = nn.Sequential(*layers)
        self.drop = nn.Dropout(dropout)
        self.dense = nn.Sequential(nn.Linear(2 * c_in + 12, 64), nn.Mish(), nn.Dropout(dropout), nn.Linear(64, 1))
        self.register_buffer("sensor_scale", torch.tensor(SENSOR_SCALE * 2, dtype=torch.float32))

    def forward(self, s: Tensor, s_next: Tensor, sensors: Tensor, next_sensors: Tensor) -> Tensor:
        x = self.convs(self.noise(torch.cat([s, s_next], 1)))
        feats = torch.cat([x.mean(dim=(2, 3)), x.amax(dim=(2, 3))], 1)
        sens = torch.cat([sensors, next_sensors], 1) / self.sensor_scale
        return self.dense(torch.cat([self.drop(feats), sens], 1)).squeeze(1)
