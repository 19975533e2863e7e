"""The EPM's two networks, the SSIM loss, the augmentations and the classifier metrics.

* :class:`PredictiveModel` O(s, a) -> (s', r): an encoder-decoder with skip connections over the clean 4-frame
  stack, conditioned on the action (a learned embedding added at the bottleneck) and the sensors. It predicts the
  next clean frame as the current newest frame plus a learned change (the last layer starts at zero, so an untrained
  model is the "next frame = current frame" baseline), the reward, and the next sensors (needed to feed the
  predicted state to the agent's Q-network). Predicted frames stack into the next state of a rollout.
* :class:`CrashClassifier` C(s, s') -> logit of P(crash) from both stacks and both sensor vectors.

Both use Mish, dropout and a Gaussian noise layer on the input (training only), as in the paper's Table.
The SSIM is Wang et al. (2004) with a Gaussian window, equal to pytorch-msssim's (tested), computed faster.
"""

from __future__ import annotations

import math
from typing import Any

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from ..networks import SENSOR_SCALE
from .config import AugmentConfig
from .metrics import binary_metrics
from .route_reward import RouteReward, route_rewards

__all__ = ["binary_metrics"]  # re-exported: older callers import it from here


class GaussianNoise(nn.Module):
    """Adds N(0, std^2) noise in training mode (Keras' GaussianNoise layer)."""

    def __init__(self, std: float) -> None:
        super().__init__()
        self.std = std

    def forward(self, x: Tensor) -> Tensor:
        return x + torch.randn_like(x) * self.std if self.training and self.std > 0 else x


def _gaussian_band(n: int, window: int, sigma: float, like: Tensor) -> Tensor:
    """(n - window + 1, n) matrix whose rows are a normalised Gaussian window ('valid' blurring as a matmul)."""
    c = torch.arange(window, dtype=torch.float32) - window // 2
    g = torch.exp(-(c**2) / (2 * sigma**2))
    g = g / g.sum()
    m = torch.zeros(n - window + 1, n)
    for i in range(n - window + 1):
        m[i, i : i + window] = g
    return m.to(like)


def ssim_loss(pred: Tensor, target: Tensor, window: int = 11, per_sample: bool = False, sigma: float = 1.5) -> Tensor:
    """1 - SSIM of images in [0, 1] (B, C, H, W): 0 for identical images, growing as they differ.

    The SSIM of Wang et al. (2004) with a Gaussian window (sigma 1.5), 'valid' borders, K1 = 0.01, K2 = 0.03,
    averaged over pixels and channels - pytorch-msssim's ``ssim`` (tested equal), but with the separable blur
    done as two banded matrix products: ~4x cheaper on a CPU than its grouped convolutions.
    """
    _, _, h, w = pred.shape
    bh, bw = _gaussian_band(h, window, sigma, pred), _gaussian_band(w, window, sigma, pred)
    z = bh @ torch.stack([pred, target, pred * pred, target * target, pred * target], 1) @ bw.T
    mu1, mu2, xx, yy, xy = z.unbind(1)
    s1, s2, s12 = xx - mu1 * mu1, yy - mu2 * mu2, xy - mu1 * mu2
    c1, c2 = 0.01**2, 0.03**2
    ssim_map = (2 * mu1 * mu2 + c1) / (mu1 * mu1 + mu2 * mu2 + c1) * (2 * s12 + c2) / (s1 + s2 + c2)
    value = ssim_map.flatten(2).mean(-1).mean(1)
    return 1.0 - (value if per_sample else value.mean())


def pixel_affine(rot: Tensor, scale: Tensor, shift: Tensor, shape: tuple[int, int], centre: tuple[float, float]
                 ) -> Tensor:  # fmt: skip
    """(B, 2, 3) affine_grid matrices of a rotation by ``rot`` (rad) and zoom ``scale`` about the pixel ``centre``
    (row, col), then a shift (B, 2) of (col, row) pixels: the output pixel p samples the input at
    R(p - c) / scale + c + shift. Built in pixel units, so a rotation stays a rotation on a non-square image."""
    h, w = shape
    d = torch.tensor([w / 2, h / 2], dtype=rot.dtype)
    o = d - 0.5
    e = torch.tensor([centre[1], centre[0]], dtype=rot.dtype)
    cos, sin = torch.cos(rot) / scale, torch.sin(rot) / scale
    r = torch.stack([torch.stack([cos, -sin], 1), torch.stack([sin, cos], 1)], 1)  # (B, 2, 2)
    a = r * d[None, None, :] / d[None, :, None]  # D^-1 R D
    b = (torch.einsum("bij,j->bi", r, o - e) + e + shift - o) / d
    return torch.cat([a, b[:, :, None]], 2)


def augment(images: list[Tensor], cfg: AugmentConfig, gen: torch.Generator,
            centre: tuple[float, float] | None = None) -> list[Tensor]:  # fmt: skip
    """The same random rotation and zoom (about ``centre``, default the image centre) for every image of a sample
    (inputs and targets alike); pixel noise is added to the inputs only, by :func:`pixel_noise`."""
    if not cfg.enabled or (cfg.rotation_deg == 0 and cfg.zoom == 0):
        return images
    b = images[0].shape[0]
    h, w = images[0].shape[-2:]
    ang = (torch.rand(b, generator=gen) * 2 - 1) * math.radians(cfg.rotation_deg)
    scale = 1.0 + (torch.rand(b, generator=gen) * 2 - 1) * cfg.zoom
    c = centre if centre is not None else ((h - 1) / 2, (w - 1) / 2)
    theta = pixel_affine(ang, scale, torch.zeros(b, 2), (h, w), c)
    out = []
    for img in images:
        grid = F.affine_grid(theta.to(img), list(img.shape), align_corners=False)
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
        self.register_buffer("reward_bias", torch.zeros(()))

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
        reward = h[:, 0] + self.reward_bias
        next_sensors = sensors + h[:, 1:] * self.sensor_scale
        return frame, reward, next_sensors


class CrashClassifier(nn.Module):
    """C(s, s'): logit of P(crash) of the transition s -> s' (clean stacks in [0, 1], both sensor vectors)."""

    def __init__(
        self, image_shape: tuple[int, int, int], channels: tuple[int, ...], dropout: float, input_noise: float,
        crop: tuple[int, int, int] = (0, 0, 0), ego_row: int = 0, scale: int = 1,
    ) -> None:  # fmt: skip
        super().__init__()
        self.crop, self.ego_row, self.scale = tuple(crop), ego_row, scale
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

    def window(self, x: Tensor) -> Tensor:
        """The input window: the crop around the ego (when set), down-sampled by ``scale``."""
        ahead, behind, half = self.crop
        if ahead or behind or half:
            h, w = x.shape[-2:]
            r0, r1 = max(0, self.ego_row - ahead), min(h, self.ego_row + behind + 1)
            c0, c1 = max(0, w // 2 - half), min(w, w // 2 + half)
            x = x[..., r0:r1, c0:c1]
        return F.avg_pool2d(x, self.scale) if self.scale > 1 else x

    def forward(self, s: Tensor, s_next: Tensor, sensors: Tensor, next_sensors: Tensor) -> Tensor:
        x = self.convs(self.noise(self.window(torch.cat([s, s_next], 1))))
        feats = torch.cat([x.mean(dim=(2, 3)), x.amax(dim=(2, 3))], 1)
        sens = torch.cat([sensors, next_sensors], 1) / self.sensor_scale
        return self.dense(torch.cat([self.drop(feats), sens], 1)).squeeze(1)


class WarpPredictor(nn.Module):
    """O(s, a) at CPU cost: the newest frame warped by a learned ego motion plus a residual at 1/``scale`` size.

    The warp (a shift of (col, row) pixels and a rotation about the ego's pixel) comes from the sensors and the
    action; its last layer starts at zero, as does the residual's, so an untrained model is the copy baseline. The
    encoder-decoder (two stride-2 stages with skips) sees the stack and the warped frame, average-pooled by
    ``scale``; the residual is upsampled bilinearly. Same interface as :class:`PredictiveModel`.
    """

    def __init__(
        self, image_shape: tuple[int, int, int], n_actions: int, channels: tuple[int, int, int], dropout: float,
        input_noise: float, scale: int = 2, ego_row: int | None = None,
    ) -> None:  # fmt: skip
        super().__init__()
        c_in = image_shape[0] + 3
        c1, c2, c3 = channels
        self.n_actions, self.scale = n_actions, scale
        self.ego_row = ego_row
        self.noise = GaussianNoise(input_noise)
        self.stem, self.down1, self.down2 = _block(c_in, c1, 1), _block(c1, c2, 2), _block(c2, c3, 2)
        self.action = nn.Embedding(n_actions, c3)
        self.sensor_in = nn.Linear(6, c3)
        self.drop = nn.Dropout(dropout)
        self.up2, self.up1 = _block(c3 + c2, c2, 1), _block(c2 + c1, c1, 1)
        self.out = nn.Conv2d(c1, 3, 3, 1, 1)
        self.warp = nn.Sequential(nn.Linear(n_actions + 6, 64), nn.Mish(), nn.Linear(64, 3))
        for layer in (self.out, self.warp[-1]):
            nn.init.zeros_(layer.weight)
            nn.init.zeros_(layer.bias)
        self.head = nn.Sequential(nn.Linear(2 * c3, 64), nn.Mish(), nn.Dropout(dropout), nn.Linear(64, 7))
        self.register_buffer("sensor_scale", torch.tensor(SENSOR_SCALE, dtype=torch.float32))
        self.register_buffer("reward_bias", torch.zeros(()))

    def warped(self, cur: Tensor, sensors: Tensor, action: Tensor) -> Tensor:
        """The newest frame moved by the predicted ego motion."""
        h, w = cur.shape[-2:]
        a = F.one_hot(action, self.n_actions).float()
        p = self.warp(torch.cat([a, sensors / self.sensor_scale], 1))
        shift, rot = p[:, :2] * 4.0, p[:, 2] * 0.1  # up to a few px and ~0.1 rad per step
        ego = (float(self.ego_row if self.ego_row is not None else h - 1), (w - 1) / 2)
        theta = pixel_affine(rot, torch.ones_like(rot), shift, (h, w), ego)
        grid = F.affine_grid(theta, list(cur.shape), align_corners=False)
        return F.grid_sample(cur, grid, mode="bilinear", padding_mode="border", align_corners=False)

    def forward(self, stack: Tensor, sensors: Tensor, action: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """stack (B, 12, H, W) in [0, 1] -> frame (B, 3, H, W) in [0, 1], reward (B,), sensors (B, 6)."""
        cur = stack[:, -3:]
        warped = self.warped(cur, sensors, action)
        x = torch.cat([stack, warped], 1)
        x = self.noise(F.avg_pool2d(x, self.scale) if self.scale > 1 else x)
        x0 = self.stem(x)
        x1 = self.down1(x0)
        x2 = self.down2(x1)
        cond = self.action(action) + self.sensor_in(sensors / self.sensor_scale)
        z = self.drop(x2 + cond[:, :, None, None])

        def up(a: Tensor, skip: Tensor, block: nn.Module) -> Tensor:
            return block(torch.cat([F.interpolate(a, size=skip.shape[-2:], mode="nearest"), skip], 1))

        res = self.out(up(up(z, x1, self.up2), x0, self.up1))
        if self.scale > 1:
            res = F.interpolate(res, size=cur.shape[-2:], mode="bilinear", align_corners=False)
        frame = (warped + res).clamp(0.0, 1.0)
        h = self.head(torch.cat([z.mean(dim=(2, 3)), cond], 1))
        return frame, h[:, 0] + self.reward_bias, sensors + h[:, 1:] * self.sensor_scale


def make_predictor(cfg: Any, image_shape: tuple[int, int, int], n_actions: int, ego_row: int) -> nn.Module:
    """The predictive model of ``cfg.kind`` (a :class:`~.config.PredictiveConfig`)."""
    if cfg.kind == "warp":
        return WarpPredictor(image_shape, n_actions, cfg.channels, cfg.dropout, cfg.input_noise, cfg.scale, ego_row)
    return PredictiveModel(image_shape, n_actions, cfg.channels, cfg.dropout, cfg.input_noise)


def make_classifier(cfg: Any, image_shape: tuple[int, int, int], ego_row: int) -> CrashClassifier:
    """The crash classifier of a :class:`~.config.ClassifierConfig`."""
    return CrashClassifier(image_shape, cfg.channels, cfg.dropout, cfg.input_noise, cfg.crop, ego_row, cfg.scale)


class RouteRewardPredictor(nn.Module):
    """A predictive model whose reward is read off its own predicted frame (``reward_from = "route"``):
    :func:`~.route_reward.route_rewards` of the frame rounded to uint8 (as a rollout stacks it) instead of the
    reward head. Frame and sensors are the inner model's; ``inner`` still gives the head's reward."""

    def __init__(self, inner: nn.Module, route: RouteReward) -> None:
        super().__init__()
        self.inner, self.route = inner, route

    @property
    def sensor_scale(self) -> Tensor:
        return self.inner.sensor_scale

    def route_reward(self, frame: Tensor) -> Tensor:
        """(B,) the route reward of predicted frames (B, 3, H, W) in [0, 1]."""
        ch = (frame[:, 1] * 255.0).round().clamp(0, 255).to(torch.uint8).cpu().numpy()
        return torch.from_numpy(route_rewards(ch, self.route)).to(frame)

    def forward(self, stack: Tensor, sensors: Tensor, action: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        frame, _, next_sensors = self.inner(stack, sensors, action)
        return frame, self.route_reward(frame), next_sensors


def with_reward_from(pred: nn.Module, reward_from: str, route: RouteReward | None) -> nn.Module:
    """The predictor whose rewards every consumer uses: the model itself (``head``) or its route-reward wrapper."""
    if reward_from == "head":
        return pred
    if route is None:
        raise ValueError("reward_from = 'route' needs a fitted RouteReward")
    return RouteRewardPredictor(pred, route).eval()
