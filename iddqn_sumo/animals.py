"""Animals crossing the road: Python-side obstacles (cheaper than SUMO pedestrians, see the SUMO findings note).

Crossings start at random times (a Poisson process whose rate is the scenario's ``animal_rate_per_min`` times
``AnimalConfig.rate_scale``, thinned to at most ``max_active`` animals on the road at once) at a random point of
the ego's route between ``ahead_min_m`` and ``ahead_max_m`` ahead of it, from a random side, ``CROSS_HALF_WIDTH_M``
beside the route centreline, and walk straight across to the other side at a random speed. Background traffic does
not react to animals; the ego must.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import AnimalConfig
from .geometry import FloatArray
from .scenario import Route

CROSS_HALF_WIDTH_M = 7.0
"""A crossing starts and ends this far to each side of the route centreline (m)."""


@dataclass
class Animal:
    x: float
    y: float
    vx: float
    vy: float
    remaining_m: float

    @property
    def yaw(self) -> float:
        return math.atan2(self.vy, self.vx)


class Animals:
    """The animals of one episode."""

    def __init__(self, cfg: AnimalConfig, rate_per_min: float) -> None:
        self.cfg = cfg
        self.rate_per_s = rate_per_min * cfg.rate_scale / 60.0
        self.items: list[Animal] = []

    def reset(self) -> None:
        self.items = []

    def step(self, dt: float, rng: np.random.Generator, route: Route, ego_index: int, wp_spacing: float) -> None:
        """Move the animals, drop those that have crossed, and maybe start a new crossing."""
        for a in self.items:
            a.x += a.vx * dt
            a.y += a.vy * dt
            a.remaining_m -= math.hypot(a.vx, a.vy) * dt
        self.items = [a for a in self.items if a.remaining_m > 0]
        if self.rate_per_s <= 0 or rng.random() >= self.rate_per_s * dt or len(self.items) >= self.cfg.max_active:
            return
        ahead = rng.uniform(self.cfg.ahead_min_m, self.cfg.ahead_max_m)
        i = ego_index + int(ahead / wp_spacing)
        if i >= len(route.waypoints):
            return
        px, py = route.waypoints[i]
        tx, ty = route.tangents[i]
        nx, ny = -ty, tx  # left normal
        side = 1.0 if rng.random() < 0.5 else -1.0
        speed = rng.uniform(self.cfg.speed_min_mps, self.cfg.speed_max_mps)
        # a little slant so crossings are not all square to the road
        ang = rng.uniform(-0.35, 0.35)
        dx, dy = -side * nx, -side * ny
        ca, sa = math.cos(ang), math.sin(ang)
        dx, dy = dx * ca - dy * sa, dx * sa + dy * ca
        self.items.append(
            Animal(
                x=px + side * CROSS_HALF_WIDTH_M * nx,
                y=py + side * CROSS_HALF_WIDTH_M * ny,
                vx=dx * speed,
                vy=dy * speed,
                remaining_m=2 * CROSS_HALF_WIDTH_M / max(math.cos(ang), 0.5),
            )
        )

    def boxes(self) -> FloatArray:
        """(N, 5) boxes x, y, yaw, length, width."""
        if not self.items:
            return np.zeros((0, 5))
        return np.array([[a.x, a.y, a.yaw, self.cfg.length_m, self.cfg.width_m] for a in self.items])

    def velocities(self) -> FloatArray:
        if not self.items:
            return np.zeros((0, 2))
        return np.array([[a.vx, a.vy] for a in self.items])

    def state(self) -> list[tuple[float, float, float, float, float]]:
        """Plain-Python state, for forking a simulation."""
        return [(a.x, a.y, a.vx, a.vy, a.remaining_m) for a in self.items]

    def set_state(self, state: list[tuple[float, float, float, float, float]]) -> None:
        self.items = [Animal(*s) for s in state]
