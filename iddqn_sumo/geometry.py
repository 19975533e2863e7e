"""Plane geometry used by the env: oriented boxes, their overlap test, polylines and frame changes.

Angles are mathematical (radians, counter-clockwise from +x) unless a name says ``sumo_angle`` (degrees,
clockwise from north, as SUMO reports them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


def sumo_angle_to_yaw(angle_deg: float | FloatArray) -> float | FloatArray:
    """SUMO's navigational angle (deg, 0 = north, clockwise) to a mathematical yaw (rad)."""
    return (
        np.deg2rad(90.0 - np.asarray(angle_deg))
        if isinstance(angle_deg, np.ndarray)
        else math.radians(90.0 - angle_deg)
    )


def yaw_to_sumo_angle(yaw: float) -> float:
    """Mathematical yaw (rad) to SUMO's navigational angle (deg in [0, 360))."""
    return (90.0 - math.degrees(yaw)) % 360.0


def wrap_angle(a: float | FloatArray) -> float | FloatArray:
    """Wrap an angle to [-pi, pi)."""
    return (
        (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi
        if isinstance(a, np.ndarray)
        else ((a + math.pi) % (2 * math.pi) - math.pi)
    )


def box_corners(x: float, y: float, yaw: float, length: float, width: float) -> FloatArray:
    """Corners (4, 2) of a box centred at (x, y), heading ``yaw``: front-left, front-right, rear-right, rear-left."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = length / 2, width / 2
    local = np.array([[hl, hw], [hl, -hw], [-hl, -hw], [-hl, hw]])
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.array([x, y])


def boxes_overlap(ego: FloatArray, others: FloatArray) -> NDArray[np.bool_]:
    """Which of ``others`` overlap the box ``ego`` (separating-axis test for rectangles).

    ``ego`` is (5,) = (x, y, yaw, length, width); ``others`` is (N, 5) in the same layout. Touching edges count
    as overlapping. Vectorised over the N other boxes.
    """
    others = np.asarray(others, dtype=np.float64).reshape(-1, 5)
    result = np.zeros(len(others), dtype=bool)
    if len(others) == 0:
        return result
    ex, ey, eyaw, el, ew = (float(v) for v in ego)
    # broad phase: boxes farther apart than their half-diagonals cannot touch
    d_all = others[:, :2] - np.array([ex, ey])
    reach = 0.5 * (math.hypot(el, ew) + np.hypot(others[:, 3], others[:, 4]))
    near = (d_all**2).sum(axis=1) <= reach**2
    if not near.any():
        return result
    others = others[near]
    d = d_all[near]
    # axes: ego's two, then each other's two
    ea = np.array([[math.cos(eyaw), math.sin(eyaw)], [-math.sin(eyaw), math.cos(eyaw)]])  # (2, 2)
    oyaw = others[:, 2]
    oa = np.stack(
        [np.stack([np.cos(oyaw), np.sin(oyaw)], -1), np.stack([-np.sin(oyaw), np.cos(oyaw)], -1)], 1
    )  # (N, 2, 2)
    ohalf = others[:, 3:5] / 2  # (N, 2)
    ehalf = np.array([el / 2, ew / 2])
    separated = np.zeros(len(others), dtype=bool)
    # ego axes
    for k in range(2):
        ax = ea[k]
        dist = np.abs(d @ ax)
        r_e = ehalf[k]
        r_o = ohalf[:, 0] * np.abs(oa[:, 0] @ ax) + ohalf[:, 1] * np.abs(oa[:, 1] @ ax)
        separated |= dist > r_e + r_o
    # other boxes' axes
    for k in range(2):
        ax = oa[:, k]  # (N, 2)
        dist = np.abs(np.einsum("ij,ij->i", d, ax))
        r_o = ohalf[:, k]
        r_e = ehalf[0] * np.abs(ax @ ea[0]) + ehalf[1] * np.abs(ax @ ea[1])
        separated |= dist > r_e + r_o
    result[near] = ~separated
    return result


def boxes_corners(boxes: FloatArray) -> FloatArray:
    """Corners (N, 4, 2) of boxes (N, 5) = (x, y, yaw, length, width), in :func:`box_corners` order."""
    b = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    c, s = np.cos(b[:, 2]), np.sin(b[:, 2])
    hl, hw = b[:, 3:4] / 2, b[:, 4:5] / 2
    lx = np.concatenate([hl, hl, -hl, -hl], axis=1)  # (N, 4)
    ly = np.concatenate([hw, -hw, -hw, hw], axis=1)
    x = b[:, 0:1] + lx * c[:, None] - ly * s[:, None]
    y = b[:, 1:2] + lx * s[:, None] + ly * c[:, None]
    return np.stack([x, y], axis=-1)


def polyline_length(points: FloatArray) -> float:
    """Total length of a polyline (N, 2)."""
    p = np.asarray(points, dtype=np.float64)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def resample_polyline(points: FloatArray, spacing: float) -> FloatArray:
    """Points every ``spacing`` metres along a polyline (first and last point kept), duplicates dropped."""
    p = np.asarray(points, dtype=np.float64)
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    p = p[keep]
    if len(p) < 2:
        return p.copy()
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    n = max(2, int(math.floor(s[-1] / spacing)) + 1)
    t = np.linspace(0.0, (n - 1) * spacing, n)
    t = t[t <= s[-1] + 1e-9]
    if s[-1] - t[-1] > 1e-6:
        t = np.append(t, s[-1])
    return np.stack([np.interp(t, s, p[:, 0]), np.interp(t, s, p[:, 1])], axis=1)


def offset_polyline(points: FloatArray, offset: float) -> FloatArray:
    """The polyline shifted sideways by ``offset`` metres (positive = to the left of the driving direction)."""
    p = np.asarray(points, dtype=np.float64)
    if len(p) < 2:
        return p.copy()
    t = np.gradient(p, axis=0)
    n = np.linalg.norm(t, axis=1, keepdims=True)
    t = t / np.maximum(n, 1e-12)
    normal = np.stack([-t[:, 1], t[:, 0]], axis=1)
    return p + offset * normal


def world_to_local(points: FloatArray, x: float, y: float, yaw: float) -> FloatArray:
    """World points (N, 2) in the frame of a pose: +x forward, +y to the left."""
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.asarray(points, dtype=np.float64) - np.array([x, y])
    return np.stack([d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c], axis=1)


def local_to_world(points: FloatArray, x: float, y: float, yaw: float) -> FloatArray:
    """Points (..., 2) in the frame of a pose (+x forward, +y to the left) in the world frame: the inverse of
    :func:`world_to_local`."""
    c, s = math.cos(yaw), math.sin(yaw)
    p = np.asarray(points, dtype=np.float64)
    return np.stack([x + p[..., 0] * c - p[..., 1] * s, y + p[..., 0] * s + p[..., 1] * c], axis=-1)


@dataclass(frozen=True)
class MapFrame:
    """Pixel grid of a map raster: pixel (col, row) covers x0 + col*res, y1 - row*res."""

    x0: float
    y1: float
    res: float
    width: int
    height: int

    def to_px(self, pts: FloatArray) -> FloatArray:
        p = np.asarray(pts, dtype=np.float64)
        return np.stack([(p[..., 0] - self.x0) / self.res, (self.y1 - p[..., 1]) / self.res], axis=-1)
