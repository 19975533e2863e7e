"""The per-step reward of a (predicted) frame from the reward's own definition, as pure functions (numpy only).

The env's reward on a non-crash step is r_pos + r_sm with r_pos = min(exp(-delta (d^2 - beta)), 1) and d the
distance (m) from the ego to the route (``reward.positional_reward``, called here, not copied). Channel 1 of the
raster draws the route (255) over the lane markings (128), the ego sits at pixel (``ego_row``, ``ego_col``), so d
can be read off a frame: the distance from the ego's pixel to the nearest pixel of channel 1 above a threshold,
times the metres per pixel. A frame without such a pixel has the route out of sight: d = inf, r_pos = 0. What the
raster does not show (r_sm, the quantisation of the route to pixels) is one constant ``offset``.

:func:`fit_route_reward` picks the threshold from a small grid (the lowest reward MAE on the given non-crash
steps, with the offset that makes their mean error 0); ``fit.fit_route_for`` runs it on a predictor's frames of
the selection split in ``train``. The crash case is not here: in Algorithm 2 a crash is C's verdict (-1).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np

from ..reward import positional_reward


@dataclass(frozen=True)
class RouteReward:
    """The frame geometry, the reward's parameters and the fitted threshold and offset."""

    ego_row: float
    """Row of the ego's centre in the raster (px)."""
    ego_col: float
    """Column of the ego's centre (the observation's ``width_px / 2``) (px)."""
    m_per_px: float
    """Metres per pixel of the raster (m/px)."""
    delta: float
    """delta of r_pos (1/m^2)."""
    beta: float
    """beta of r_pos (m^2)."""
    threshold: float = 132.0
    """Channel-1 value above which a pixel is route (pixel value)."""
    offset: float = 0.0
    """Added to r_pos on every step: r_sm and what the raster does not show (reward units)."""

    def to_dict(self) -> dict[str, float]:
        return {k: float(v) for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RouteReward:
        return cls(**{k: float(d[k]) for k in ("ego_row", "ego_col", "m_per_px", "delta", "beta", "threshold",
                                              "offset")})  # fmt: skip


def _sq_dist(h: int, w: int, ego_row: float, ego_col: float) -> np.ndarray:
    rows, cols = np.arange(h, dtype=np.float64) - ego_row, np.arange(w, dtype=np.float64) - ego_col
    return rows[:, None] ** 2 + cols[None, :] ** 2


def route_distance_px(route_channel: np.ndarray, ego_row: float, ego_col: float, threshold: float) -> np.ndarray:
    """(B,) distance (px) from the ego's pixel to the nearest pixel of ``route_channel`` (B, H, W) above
    ``threshold``; inf where there is none."""
    ch = np.asarray(route_channel)
    d2 = _sq_dist(ch.shape[-2], ch.shape[-1], ego_row, ego_col)
    out = [np.where(ch[i : i + 256] > threshold, d2[None], np.inf).min(axis=(1, 2)) for i in range(0, len(ch), 256)]
    return np.sqrt(np.concatenate(out)) if out else np.zeros(0)


def r_pos_of_distance(distance_px: np.ndarray, rr: RouteReward) -> np.ndarray:
    """The env's r_pos (``reward.positional_reward``) of pixel distances; 0 where the distance is inf."""
    d_m = np.asarray(distance_px, np.float64) * rr.m_per_px
    return np.array([0.0 if not np.isfinite(d) else positional_reward(float(d), rr.delta, rr.beta) for d in d_m])


def route_rewards(route_channel: np.ndarray, rr: RouteReward) -> np.ndarray:
    """(B,) predicted per-step reward of frames' route channel (B, H, W): r_pos + offset."""
    return r_pos_of_distance(route_distance_px(route_channel, rr.ego_row, rr.ego_col, rr.threshold), rr) + rr.offset


def fit_route_reward(
    route_channel: np.ndarray, reward: np.ndarray, crashed: np.ndarray, geometry: RouteReward,
    thresholds: tuple[int | float, ...],
) -> tuple[RouteReward, dict[str, dict[str, float]]]:  # fmt: skip
    """The threshold of ``thresholds`` with the lowest reward MAE on the non-crash steps (the first on a tie) and
    its offset (the mean of true - r_pos there, so their mean error is 0); and, per threshold, its offset and MAE."""
    safe = ~np.asarray(crashed, bool)
    if not safe.any():
        raise ValueError("fitting the route reward needs non-crash transitions; the selection split has none")
    ch, r = np.asarray(route_channel)[safe], np.asarray(reward, np.float64)[safe]
    table: dict[str, dict[str, float]] = {}
    best: RouteReward | None = None
    best_mae = np.inf
    for thr in thresholds:
        g = r_pos_of_distance(route_distance_px(ch, geometry.ego_row, geometry.ego_col, thr), geometry)
        c = float((r - g).mean())
        mae = float(np.abs(g + c - r).mean())
        table[str(thr)] = {"offset": c, "mae": mae}
        if mae < best_mae:
            best, best_mae = replace(geometry, threshold=float(thr), offset=c), mae
    assert best is not None
    return best, table
