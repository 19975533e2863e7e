"""Transitions of a store (D_store or demonstrations) as the agent saw them: stacks rebuilt, light re-applied.

A store keeps one clean frame per transition (the newest of s') and one per episode start; :class:`StoreDataset`
rebuilds the 4-frame stacks of s and s' by index (repeating the first frame at an episode start, like the env) and
re-applies each frame's light and sensor noise (:func:`~iddqn_sumo.observation.apply_light`), so ``batch(i)`` is
exactly the observation pair of transition i. Used by the baselines (BC, DQfD) and the EPM.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .config import LightConfig
from .observation import apply_light
from .store import StoreError, read_store


class StoreDataset:
    """Indexable transitions of one store folder."""

    def __init__(self, store_dir: str | Path, light: LightConfig | None = None, stack: int = 4) -> None:
        d = read_store(store_dir)
        self.stack = stack
        self.light = light or LightConfig()
        n = len(d["env_step"])
        m = len(d["reset_episode"])
        # frame table: all reset frames, then all transition frames (the newest frame of each s')
        self.frames = np.concatenate([d["reset_frame"], d["frame"]])
        self.frame_light = np.concatenate([d["reset_light"], d["light"]]).astype(np.int64)
        self.frame_noise = np.concatenate([d["reset_noise_index"], d["noise_index"]]).astype(np.int64)
        start_of = {int(e): k for k, e in enumerate(d["reset_episode"])}
        episode = d["episode"]
        missing = sorted(set(np.unique(episode).tolist()) - set(start_of))
        if missing:
            raise StoreError(f"store {store_dir} lacks the first observation of episode(s) {missing[:5]}")
        # for transition i: frame id of its s' frame, and the ids of the frames before it in the same episode
        self.next_frame = m + np.arange(n)
        self.start_frame = np.array([start_of[int(e)] for e in episode], dtype=np.int64)
        first = np.r_[True, episode[1:] != episode[:-1]]
        # position of transition i within its episode's run in the store (0 for its first stored transition)
        run_start = np.maximum.accumulate(np.where(first, np.arange(n), 0))
        self.pos_in_episode = np.arange(n) - run_start
        if (d["step"][first] != 1).any():
            raise StoreError(f"store {store_dir} has an episode whose first stored transition is not its step 1")
        self.data = d
        self.sensors_next = d["sensors"]
        reset_sensors = {int(e): s for e, s in zip(d["reset_episode"], d["reset_sensors"], strict=True)}
        prev = np.empty_like(d["sensors"])
        prev[1:] = d["sensors"][:-1]
        for i in np.nonzero(first)[0]:
            prev[i] = reset_sensors[int(episode[i])]
        self.sensors = prev

    def __len__(self) -> int:
        return len(self.next_frame)

    def _stack(self, idx: np.ndarray, newest_offset: int) -> np.ndarray:
        """Stacks (B, stack*3, H, W) whose newest frame is ``newest_offset`` transitions from s' (0 = s', -1 = s)."""
        rows = []
        for i in idx:
            ids = []
            for back in range(self.stack - 1, -1, -1):
                k = self.pos_in_episode[i] + newest_offset - back  # steps into the stored episode; <0 = the reset
                ids.append(self.start_frame[i] if k < 0 else self.next_frame[i - self.pos_in_episode[i] + k])
            frames = [apply_light(self.frames[f], int(self.frame_light[f]), int(self.frame_noise[f]), self.light)
                      for f in ids]  # fmt: skip
            rows.append(np.concatenate(frames))
        return np.stack(rows)

    def batch(self, idx: np.ndarray | list[int]) -> dict[str, np.ndarray]:
        """Observations of s and s' and the transition fields for the given transition indices."""
        idx = np.asarray(idx, dtype=np.int64)
        d = self.data
        return {
            "image": self._stack(idx, -1),
            "sensors": self.sensors[idx],
            "next_image": self._stack(idx, 0),
            "next_sensors": self.sensors_next[idx],
            "a_agent": d["a_agent"][idx].astype(np.int64),
            "a_human": d["a_human"][idx].astype(np.int64),
            "intervened": d["intervened"][idx],
            "reward": d["reward"][idx],
            "terminated": d["terminated"][idx],
            "truncated": d["truncated"][idx],
            "episode": d["episode"][idx],
        }
