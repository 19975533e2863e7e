"""The paper's reward, as pure functions (section "Reward Function").

    r_total = r_cr                   if the car crashed
            = r_pos + r_sm           otherwise
    r_pos   = min(exp(-delta * (d^2 - beta)), 1)      d: distance (m) to the nearest waypoint of the route
    r_sm    = 0 if the buffer B is empty, else -xi * std(B)
    r_cr    = -1

B holds the last ``smooth_window`` (4) *executed* steering values in the simulator range [-0.8, 0.8], the current
step's included; ``std`` is the population standard deviation (ddof = 0), so a single value gives 0.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .config import RewardConfig


def positional_reward(distance_m: float, delta: float, beta: float) -> float:
    """r_pos = min(exp(-delta (d^2 - beta)), 1)."""
    return min(math.exp(-delta * (distance_m * distance_m - beta)), 1.0)


def smoothness_penalty(steering_buffer: Sequence[float], xi: float) -> float:
    """r_sm = -xi * std(B) (population std), and 0 for an empty buffer."""
    n = len(steering_buffer)
    if n == 0:
        return 0.0
    mean = sum(steering_buffer) / n
    var = sum((v - mean) ** 2 for v in steering_buffer) / n
    return -xi * math.sqrt(var)


def step_reward(
    distance_m: float, steering_buffer: Sequence[float], crashed: bool, cfg: RewardConfig
) -> tuple[float, dict[str, float]]:
    """The total reward of one step and its named parts ``{"r_pos", "r_sm", "r_cr"}``, which sum to the total.

    On a crash only r_cr counts (the paper's case split), so the other two parts are reported as 0.
    """
    if crashed:
        return cfg.crash, {"r_pos": 0.0, "r_sm": 0.0, "r_cr": cfg.crash}
    r_pos = positional_reward(distance_m, cfg.delta, cfg.beta)
    r_sm = smoothness_penalty(steering_buffer, cfg.xi)
    return r_pos + r_sm, {"r_pos": r_pos, "r_sm": r_sm, "r_cr": 0.0}
