"""Prioritised experience replay (Schaul et al. 2016) that stores each raster frame once.

The env's image is a stack of the last 4 frames (3 channels each). Storing s and s' as stacks would cost 30.7 GB
for 50,000 transitions at the paper raster; this buffer keeps every frame once, in a ring of
``capacity + reset_frame_reserve`` frames, and rebuilds both stacks by index (3.84 GB for the frames at 50k).

Layout: one frame is written at each episode start (the reset frame) and one per transition (the newest frame of
s'). A transition stores the absolute id of its s' frame and of its episode's reset frame; the stack of s ends one
frame before s' and, like the env, repeats the reset frame where the episode is younger than the stack. Frames are
written in the order the (single) env produces them: one buffer per env.

A transition whose oldest frame has been overwritten in the ring (only possible when episodes are on average
shorter than ``capacity / reset_frame_reserve`` steps) is never returned: its priority is set to 0 when sampled
and it is replaced by another draw.

Priorities: p = (|TD| + eps)^alpha in a sum tree (sampling) and a min tree (the largest importance weight); new
transitions get the largest priority seen so far. Importance weights w = (N P(i))^-beta / max_j w_j.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import _check


@dataclass(frozen=True)
class ReplayConfig:
    """Prioritised replay."""

    capacity: int = 50_000
    """Transitions kept (1)."""
    alpha: float = 0.9
    """Priority exponent; 0 = uniform sampling (1)."""
    beta: float = 0.4
    """Importance-sampling exponent (1)."""
    priority_eps: float = 1e-3
    """Added to |TD| so that no transition has zero priority (1)."""
    reset_frame_reserve: int = 4096
    """Extra frame slots for the reset frames of the episodes in the buffer (1)."""

    def __post_init__(self) -> None:
        _check(self.capacity >= 2, "replay.capacity must be >= 2")
        _check(0.0 <= self.alpha <= 1.0, "replay.alpha must lie in [0, 1]")
        _check(0.0 <= self.beta <= 1.0, "replay.beta must lie in [0, 1]")
        _check(self.priority_eps > 0, "replay.priority_eps must be > 0")
        _check(self.reset_frame_reserve >= 8, "replay.reset_frame_reserve must be >= 8")


class SumMinTree:
    """Sum and min segment trees over ``capacity`` leaves (numpy, vectorised over batches)."""

    def __init__(self, capacity: int) -> None:
        size = 1
        while size < capacity:
            size *= 2
        self.size = size
        self.sum = np.zeros(2 * size)
        self.min = np.full(2 * size, np.inf)

    def update(self, idx: np.ndarray, values: np.ndarray) -> None:
        idx = np.asarray(idx, dtype=np.int64)
        values = np.asarray(values, dtype=np.float64)
        # last write wins for duplicate indices, as with sequential updates
        order = np.argsort(idx, kind="stable")
        idx, values = idx[order], values[order]
        last = np.r_[idx[1:] != idx[:-1], True]
        idx, values = idx[last], values[last]
        pos = idx + self.size
        self.sum[pos] = values
        self.min[pos] = np.where(values > 0, values, np.inf)
        pos = np.unique(pos // 2)
        while len(pos) and pos[0] >= 1:
            self.sum[pos] = self.sum[2 * pos] + self.sum[2 * pos + 1]
            self.min[pos] = np.minimum(self.min[2 * pos], self.min[2 * pos + 1])
            if pos[0] == 1:
                break
            pos = np.unique(pos // 2)

    @property
    def total(self) -> float:
        return float(self.sum[1])

    @property
    def min_positive(self) -> float:
        return float(self.min[1])

    def find(self, prefix: np.ndarray) -> np.ndarray:
        """Leaf index for each prefix sum in [0, total)."""
        node = np.ones(len(prefix), dtype=np.int64)
        p = np.asarray(prefix, dtype=np.float64).copy()
        while node[0] < self.size:
            left = 2 * node
            go_right = p >= self.sum[left]
            p = np.where(go_right, p - self.sum[left], p)
            node = np.where(go_right, left + 1, left)
        return node - self.size


class PrioritizedReplay:
    """Prioritised replay of (s, a_agent, a_human, I(s), r, s', terminated, truncated) with frames stored once."""

    def __init__(
        self, cfg: ReplayConfig, frame_shape: tuple[int, int, int], n_sensors: int = 6, stack: int = 4
    ) -> None:
        self.cfg = cfg
        self.stack = stack
        self.frame_shape = frame_shape
        n, f = cfg.capacity, cfg.capacity + cfg.reset_frame_reserve
        self.n_frames = f
        self.frames = np.zeros((f, *frame_shape), np.uint8)
        self.next_frame = np.zeros(n, np.int64)
        self.episode_start = np.zeros(n, np.int64)
        self.sensors = np.zeros((n, n_sensors), np.float32)
        self.next_sensors = np.zeros((n, n_sensors), np.float32)
        self.a_agent = np.zeros(n, np.int16)
        self.a_human = np.zeros(n, np.int16)
        self.intervened = np.zeros(n, np.bool_)
        self.reward = np.zeros(n, np.float32)
        self.terminated = np.zeros(n, np.bool_)
        self.truncated = np.zeros(n, np.bool_)
        self.tree = SumMinTree(n)
        self.max_priority = 1.0
        self.frames_written = 0
        self.added = 0
        self._ep_start = -1
        self._sensors = np.zeros(n_sensors, np.float32)

    # ----------------------------------------------------------------------------------------------------------

    @staticmethod
    def estimate_nbytes(cfg: ReplayConfig, frame_shape: tuple[int, int, int], n_sensors: int = 6) -> int:
        """Bytes the arrays of a buffer with this config take (trees included)."""
        frame = int(np.prod(frame_shape))
        per_transition = 8 + 8 + 2 * 4 * n_sensors + 2 + 2 + 1 + 4 + 1 + 1
        size = 1
        while size < cfg.capacity:
            size *= 2
        return (cfg.capacity + cfg.reset_frame_reserve) * frame + cfg.capacity * per_transition + 2 * 2 * size * 8

    @property
    def nbytes(self) -> int:
        """Bytes held by the frame ring, the per-transition arrays and the trees."""
        arrays = (
            self.frames, self.next_frame, self.episode_start, self.sensors, self.next_sensors, self.a_agent,
            self.a_human, self.intervened, self.reward, self.terminated, self.truncated, self.tree.sum, self.tree.min,
        )  # fmt: skip
        return sum(a.nbytes for a in arrays)

    def __len__(self) -> int:
        return min(self.added, self.cfg.capacity)

    def _write_frame(self, obs_image: np.ndarray) -> int:
        fid = self.frames_written
        self.frames[fid % self.n_frames] = obs_image[-self.frame_shape[0] :]
        self.frames_written += 1
        return fid

    def start_episode(self, obs: dict[str, np.ndarray]) -> None:
        """Record the first observation of an episode (call after every env reset)."""
        self._ep_start = self._write_frame(obs["image"])
        self._sensors = np.asarray(obs["sensors"], np.float32)

    def add(
        self,
        a_agent: int,
        a_human: int,
        intervened: bool,
        reward: float,
        next_obs: dict[str, np.ndarray],
        terminated: bool,
        truncated: bool,
    ) -> int:
        """Store one transition from the last observation to ``next_obs``; returns its slot."""
        if self._ep_start < 0:
            raise RuntimeError("call start_episode(obs) after each reset before add()")
        i = self.added % self.cfg.capacity
        self.next_frame[i] = self._write_frame(next_obs["image"])
        self.episode_start[i] = self._ep_start
        self.sensors[i] = self._sensors
        self.next_sensors[i] = next_obs["sensors"]
        self.a_agent[i] = a_agent
        self.a_human[i] = a_human
        self.intervened[i] = intervened
        self.reward[i] = reward
        self.terminated[i] = terminated
        self.truncated[i] = truncated
        self._sensors = np.asarray(next_obs["sensors"], np.float32)
        self.tree.update(np.array([i]), np.array([self.max_priority**self.cfg.alpha]))
        self.added += 1
        if terminated or truncated:
            self._ep_start = -1
        return i

    # ----------------------------------------------------------------------------------------------------------

    def _stack_ids(self, newest: np.ndarray, start: np.ndarray) -> np.ndarray:
        """Absolute frame ids (B, stack), oldest first, clamped at the episode's reset frame."""
        offsets = np.arange(-self.stack + 1, 1)
        return np.maximum(newest[:, None] + offsets[None, :], start[:, None])

    def _alive(self, idx: np.ndarray) -> np.ndarray:
        oldest = np.maximum(self.next_frame[idx] - self.stack, self.episode_start[idx])
        return oldest > self.frames_written - self.n_frames - 1

    def stacks(self, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Images (B, stack*C, H, W) of s and s' for transition slots ``idx``."""
        idx = np.asarray(idx, dtype=np.int64)
        nxt = self.next_frame[idx]
        start = self.episode_start[idx]
        c, h, w = self.frame_shape
        out = []
        for newest in (nxt - 1, nxt):
            ids = self._stack_ids(newest, start) % self.n_frames
            out.append(self.frames[ids].reshape(len(idx), self.stack * c, h, w))
        return out[0], out[1]

    def sample(self, batch: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
        """A prioritised batch: arrays of the transitions plus ``index`` and importance ``weight``."""
        n = len(self)
        if n == 0:
            raise RuntimeError("cannot sample from an empty replay buffer")
        for _ in range(16):
            total = self.tree.total
            bounds = np.linspace(0.0, total, batch + 1)
            prefix = rng.uniform(bounds[:-1], bounds[1:])
            idx = np.minimum(self.tree.find(np.minimum(prefix, np.nextafter(total, 0))), n - 1)
            dead = ~self._alive(idx)
            if not dead.any():
                break
            self.tree.update(idx[dead], np.zeros(int(dead.sum())))
        else:
            raise RuntimeError("replay: could not draw live transitions; raise replay.reset_frame_reserve")
        p = self.tree.sum[idx + self.tree.size] / total
        min_p = self.tree.min_positive / total
        weight = (n * p) ** (-self.cfg.beta) / (n * min_p) ** (-self.cfg.beta)
        s_img, s2_img = self.stacks(idx)
        return {
            "index": idx,
            "weight": weight.astype(np.float32),
            "image": s_img,
            "sensors": self.sensors[idx],
            "next_image": s2_img,
            "next_sensors": self.next_sensors[idx],
            "a_agent": self.a_agent[idx].astype(np.int64),
            "a_human": self.a_human[idx].astype(np.int64),
            "intervened": self.intervened[idx],
            "reward": self.reward[idx],
            "terminated": self.terminated[idx],
            "truncated": self.truncated[idx],
        }

    def update_priorities(self, idx: np.ndarray, td_abs: np.ndarray) -> None:
        """Set priorities from |TD| of the sampled transitions."""
        p = np.asarray(td_abs, dtype=np.float64) + self.cfg.priority_eps
        self.max_priority = max(self.max_priority, float(p.max()))
        self.tree.update(np.asarray(idx), p**self.cfg.alpha)
