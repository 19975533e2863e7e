"""Transitions of one or more stores as clean 4-frame stacks, split by episode (never by transition).

The EPM models work on the clean semantic raster that the store keeps (light and sensor noise are a per-episode
constant and unpredictable noise; the agent's Q-network gets them back through
:func:`~iddqn_sumo.observation.apply_light` in a rollout). A :class:`Transitions` holds one frame table for all
stores and, per transition, the frame ids of the stacks of s and s' (the rule of
:class:`~iddqn_sumo.dataset.StoreDataset`: the first frame repeats at an episode start), so a batch is plain
fancy indexing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..dataset import StoreDataset
from ..observation import stack_frame_ids
from ..rundir import RunDir
from ..store import StoreError, chunk_paths
from .structured import STATE_DIM, read_states, states_for

EPISODE_KEY = 1 << 40
"""Episode keys are ``store_index * EPISODE_KEY + episode``, unique across stores."""

GROUP_STRIDE = 1024
"""Episode ids of ``epm collect`` are ``group * GROUP_STRIDE + branch`` (branch 0 = the root episode)."""


@dataclass
class Transitions:
    """Arrays over transitions (length n) and over frames (length F)."""

    frames: np.ndarray
    """(F, 3, H, W) uint8 clean frames."""
    frame_light: np.ndarray
    """(F,) light index of each frame."""
    frame_noise: np.ndarray
    """(F,) noise-bank entry of each frame (-1 = none)."""
    s_ids: np.ndarray
    """(n, stack) frame ids of s, oldest first."""
    n_ids: np.ndarray
    """(n, stack) frame ids of s'."""
    sensors: np.ndarray
    next_sensors: np.ndarray
    action: np.ndarray
    """The executed action (a_human where intervened, else a_agent)."""
    a_agent: np.ndarray
    a_human: np.ndarray
    intervened: np.ndarray
    reward: np.ndarray
    crashed: np.ndarray
    done: np.ndarray
    """Terminated or truncated."""
    episode: np.ndarray
    """Episode key (unique across stores)."""
    env_step: np.ndarray
    step: np.ndarray
    pos: np.ndarray
    """Position of the transition in its episode's stored run (0 = first)."""
    light: np.ndarray
    group: np.ndarray | None = None
    """Split group of each transition (a collected root episode and its branches share one); None = episode."""
    state: np.ndarray | None = None
    """(n, STATE_DIM) structured state of s, where the stores have a ``state/`` sidecar (all or none)."""
    next_state: np.ndarray | None = None
    """(n, STATE_DIM) structured state of s'."""
    has_state: np.ndarray | None = None
    """(n,) whether the transition's store had structured states (zeros stand in where not)."""

    def __len__(self) -> int:
        return len(self.reward)

    def stack(self, ids: np.ndarray) -> np.ndarray:
        """(B, stack*3, H, W) uint8 stacks of the given (B, stack) frame ids."""
        f = self.frames[ids]
        return f.reshape(len(ids), -1, *f.shape[-2:])


def _ids(ds: StoreDataset, offset: int) -> np.ndarray:
    """(n, stack) frame ids of stacks whose newest frame is ``offset`` transitions from s' (0 = s', -1 = s), by the
    one frame-stack rule (:func:`~iddqn_sumo.observation.stack_frame_ids`, as the store dataset uses it)."""
    n = len(ds)
    pos = ds.pos_in_episode
    k = stack_frame_ids(pos + offset, np.full(n, -1), ds.stack)  # -1 = the reset frame (never before it)
    start = (np.arange(n) - pos)[:, None]
    return np.where(k < 0, ds.start_frame[:, None], ds.next_frame[np.clip(start + k, 0, n - 1)])


def _join(arrays: list[np.ndarray]) -> np.ndarray:
    """The stores' arrays as one; the array itself for one store (no second copy of its frame table)."""
    return arrays[0] if len(arrays) == 1 else np.concatenate(arrays)


def load_transitions(stores: list[Path], max_transitions: int | None = None, stack: int = 4) -> Transitions:
    """The transitions of the given store folders (the newest ``max_transitions`` of each)."""
    parts: list[dict[str, np.ndarray]] = []
    frame_base = 0
    for k, store in enumerate(stores):
        if not chunk_paths(store):
            raise StoreError(f"{store} holds no store chunks; give a run folder's store/ or a collect output")
        ds = StoreDataset(store, stack=stack)
        d = ds.data
        keep = np.arange(len(ds))
        if max_transitions is not None and len(ds) > max_transitions:
            keep = keep[-max_transitions:]
        inter = d["intervened"]
        side = read_states(Path(store) / "state")
        collected = (Path(store) / "collect.json").is_file()
        group = (d["episode"] // GROUP_STRIDE if collected else d["episode"]) + k * EPISODE_KEY
        if side is not None:
            st, st_next = states_for(d["env_step"], d["episode"], ds.pos_in_episode, side)
        else:
            st = st_next = np.zeros((len(ds), STATE_DIM), np.float32)
        extra = {"state": st[keep], "next_state": st_next[keep], "has_state": np.full(len(keep), side is not None)}
        parts.append({**extra, "group": group[keep],
            "frames": ds.frames, "frame_light": ds.frame_light, "frame_noise": ds.frame_noise,
            "s_ids": _ids(ds, -1)[keep] + frame_base, "n_ids": _ids(ds, 0)[keep] + frame_base,
            "sensors": ds.sensors[keep], "next_sensors": ds.sensors_next[keep],
            "action": np.where(inter, d["a_human"], d["a_agent"]).astype(np.int64)[keep],
            "a_agent": d["a_agent"].astype(np.int64)[keep], "a_human": d["a_human"].astype(np.int64)[keep],
            "intervened": inter[keep], "reward": d["reward"][keep], "crashed": d["crashed"][keep],
            "done": (d["terminated"] | d["truncated"])[keep], "episode": d["episode"][keep] + k * EPISODE_KEY,
            "env_step": d["env_step"][keep], "step": d["step"][keep], "pos": ds.pos_in_episode[keep],
            "light": d["light"].astype(np.int64)[keep],
        })  # fmt: skip
        frame_base += len(ds.frames)
        del ds, d  # the store's raw frame array (the dataset keeps it beside its frame table) goes now
    out = Transitions(**{key: _join([p[key] for p in parts]) for key in parts[0]})
    if out.has_state is not None and not out.has_state.any():
        out.state = out.next_state = out.has_state = None
    return out


def crash_within(tr: Transitions, k: int) -> np.ndarray:
    """True where a crash happens at this transition or within the next ``k - 1`` of the same episode (k = 1:
    "s' is a crash")."""
    y = tr.crashed.copy()
    n = len(tr)
    for j in range(1, k):
        ok = np.zeros(n, bool)
        ok[: n - j] = (tr.episode[j:] == tr.episode[: n - j]) & (tr.pos[j:] == tr.pos[: n - j] + j)
        y[: n - j] |= ok[: n - j] & tr.crashed[j:]
    return y


def split_by_episode(tr: Transitions, val_fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Indices of training and held-out transitions; whole episodes (whole groups: a collected episode with its
    branches) go to one side (seeded)."""
    key = tr.group if tr.group is not None else tr.episode
    episodes = np.unique(key)
    if len(episodes) < 2:
        raise StoreError(f"the stores hold {len(episodes)} episode(s); an episode split needs at least 2")
    rng = np.random.default_rng(seed)
    n_val = min(len(episodes) - 1, max(1, round(val_fraction * len(episodes))))
    val_eps = rng.choice(episodes, size=n_val, replace=False)
    is_val = np.isin(key, val_eps)
    return np.nonzero(~is_val)[0], np.nonzero(is_val)[0]


def split_indices(tr: Transitions, idx: np.ndarray, fraction: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``idx`` split into two parts by group (model selection on a validation split of the training episodes)."""
    key = (tr.group if tr.group is not None else tr.episode)[idx]
    groups = np.unique(key)
    if len(groups) < 2:
        return idx, idx[:0]
    n_val = min(len(groups) - 1, max(1, round(fraction * len(groups))))
    val = np.random.default_rng(seed + 7).choice(groups, size=n_val, replace=False)
    is_val = np.isin(key, val)
    return idx[~is_val], idx[is_val]


def run_stores(run: Path) -> list[Path]:
    """A run folder's store and, when ``collect`` wrote one, its exploratory store."""
    out = [p for p in (RunDir(run).store, RunDir(run).epm_explore) if chunk_paths(p)]
    if not out and chunk_paths(run):
        out = [run]  # a store folder given directly
    if not out:
        raise StoreError(f"{run} has no store chunks (store/ or epm/explore/); is it a run folder?")
    return out
