"""Peak memory of ``python -m iddqn_sumo.epm evaluate`` against the size of the run's store (no SUMO).

Builds synthetic run folders of the fast preset (frames 3 x 64 x 128, the fast network) with ``N`` transitions
each, 5 % of them intervention steps (five interventions of ``N / 100`` steps, as the study's five of 1000 steps
in 100k), a true counterfactual of 15 steps at each intervention step, a small
collected store (structured states) and a small testing-env store; trains the EPM on them for a few batches
(``epm train``: the models' quality does not matter here, their sizes do), then runs ``epm evaluate`` in a child
process and reads its peak resident set size (``ru_maxrss``). Prints one row per N and the least-squares slope
(MB per transition) and intercept::

    python benchmarks/epm_memory.py --sizes 2000 8000 20000 [--out /tmp/epm-mem] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from iddqn_sumo.config import save_toml
from iddqn_sumo.runs import TrainConfig

STEPS = 15
"""Horizon of the true counterfactuals (the main study's ``counterfactual.horizon``) (steps)."""
EPISODE = 200
"""Steps of each synthetic episode (steps)."""


def frame(h: int, w: int, phase: int, ox: int, oy: int) -> np.ndarray:
    """A road, scrolling markings on channel 1 (route at 255 in the middle) and one obstacle on channel 2."""
    f = np.zeros((3, h, w), np.uint8)
    f[0, :, w // 4 : 3 * w // 4] = 255
    rows = (np.arange(h) + phase) % 8 < 4
    f[1, rows, w // 2 - 1 : w // 2 + 1] = 128
    f[1, :, w // 2] = 255
    if 0 <= oy < h:
        f[2, max(oy - 2, 0) : oy + 2, max(ox - 3, 0) : ox + 3] = 255
    return f


def write_store(directory: Path, n: int, shape: tuple[int, int, int], seed: int, block: int = 0, every: int = 0,
                states: bool = False) -> list[tuple[int, int, int]]:  # fmt: skip
    """``n`` transitions in episodes of ``EPISODE`` steps; intervention steps in blocks of ``block`` every
    ``every`` env steps; returns (env_step, episode, step) of each
    intervention step."""
    from iddqn_sumo.epm.structured import STATE_DIM, StateWriter
    from iddqn_sumo.store import StoreWriter

    _, h, w = shape
    rng = np.random.default_rng(seed)
    writer = StoreWriter(directory, shape, chunk_size=1000)
    sw = StateWriter(directory / "state", 1000) if states else None
    out: list[tuple[int, int, int]] = []
    env_step, ep = 0, 0
    sensors = np.zeros(6, np.float32)
    while env_step < n:
        phase, ox, oy = 0, int(rng.integers(w // 4, 3 * w // 4)), int(rng.integers(-40, 4))
        writer.start_episode(ep, frame(h, w, phase, ox, oy), -1, sensors, 0)
        if sw is not None:
            sw.start_episode(ep, np.zeros(STATE_DIM, np.float32))
        for step in range(1, EPISODE + 1):
            env_step += 1
            a = int(rng.integers(0, 33))
            inter = every > 0 and (env_step - 1) % every < block
            phase, oy = (phase + 2) % 8, oy + 1
            ox = int(np.clip(ox + (a - 16) // 4, 3, w - 4))
            crashed = bool(oy >= h - 10 and abs(ox - w // 2) < 6)
            done = crashed or step == EPISODE or env_step == n
            r = -1.0 if crashed else 1.0 - abs(ox - w // 2) / w
            writer.add(frame(h, w, phase, ox, oy), sensors, episode=ep, step=step, env_step=env_step,
                       a_agent=int(rng.integers(0, 33)) if inter else a, a_human=a if inter else -1, intervened=inter,
                       reward=r, r_pos=r, r_sm=0.0, r_cr=-1.0 if crashed else 0.0, crashed=crashed,
                       terminated=crashed, truncated=done and not crashed, light=0, noise_index=-1)  # fmt: skip
            if sw is not None:
                sw.add(env_step, np.full(STATE_DIM, ox - w // 2, np.float32))
            if inter:
                out.append((env_step, ep, step))
            if done:
                break
        ep += 1
    writer.close()
    if sw is not None:
        sw.close()
    return out


def write_truth(directory: Path, steps: list[tuple[int, int, int]], shape: tuple[int, int, int], seed: int) -> None:
    """A true counterfactual record of ``STEPS`` steps at each intervention step (the layout of ``truth.py``)."""
    from iddqn_sumo.epm.truth import SCALAR_FIELDS, _log

    rng = np.random.default_rng(seed)
    log = _log(directory)
    directory.mkdir(parents=True, exist_ok=True)
    _, h, w = shape
    for k in range(0, len(steps), 250):
        part = steps[k : k + 250]
        b = len(part)
        length = rng.integers(1, STEPS + 1, b)
        crashed = length < STEPS
        rewards = rng.random((b, STEPS)).astype(np.float32)
        rewards[np.arange(STEPS)[None] >= length[:, None]] = 0
        arrays = {
            "episode": [e for _, e, _ in part], "env_step": [s for s, _, _ in part],
            "step": [t + 1 for _, _, t in part],
            "length": length, "crashed": crashed, "ret": np.where(crashed, -1.0, rewards.sum(1)), "light": np.zeros(b),
        }  # fmt: skip
        arrays = {key: np.asarray(v, SCALAR_FIELDS[key]) for key, v in arrays.items()}
        arrays["actions"] = rng.integers(0, 33, (b, STEPS)).astype(np.int16)
        arrays["rewards"] = rewards
        arrays["frames"] = np.stack([np.stack([frame(h, w, j, w // 2, 10 + j) for j in range(STEPS)])] * b)
        log.write(k // 250, arrays)


def build_run(run: Path, n: int, seed: int = 0) -> Path:
    """A run folder of the fast preset with a store of ``n`` transitions (5 % intervened), its truth, a
    checkpoint of an untrained agent, a collected store of 2000 transitions and a testing-env store of 1000."""
    import torch

    from iddqn_sumo.epm.truth import CounterfactualConfig
    from iddqn_sumo.networks import DuelingQNetwork
    from iddqn_sumo.rundir import RunDir, save_checkpoint

    cfg = replace(TrainConfig.preset("fast"), total_steps=n, counterfactual=CounterfactualConfig(horizon=STEPS))
    paths = RunDir(run)
    run.mkdir(parents=True, exist_ok=True)
    save_toml(cfg, paths.config)
    shape = (3, cfg.env.obs.height_px, cfg.env.obs.width_px)
    every = max(n // 5, 40)
    inter = write_store(paths.store, n, shape, seed, block=every // 20, every=every)
    write_truth(paths.counterfactual, inter, shape, seed)
    write_store(paths.epm_explore, 2000, shape, seed + 1, states=True)
    (paths.epm_explore / "collect.json").write_text(json.dumps({"scenario": cfg.scenario}))
    write_store(paths.epm_test("coastal"), 1000, shape, seed + 2, states=True)
    (paths.epm_test("coastal") / "collect.json").write_text(json.dumps({"scenario": "coastal"}))
    torch.manual_seed(seed)
    q = DuelingQNetwork(cfg.env.obs.shape, 6, cfg.env.ego.n_actions, cfg.learner.network)
    paths.checkpoints.mkdir(parents=True, exist_ok=True)
    save_checkpoint(paths.latest, {"agent": {"q1": q.state_dict()}})
    return run


def epm_config(out: Path) -> Path:
    """The fast EPM preset with a few batches per epoch (sizes as in the study, minutes of training)."""
    from iddqn_sumo.config import to_dict
    from iddqn_sumo.epm.config import EPMConfig

    d = to_dict(EPMConfig.fast())
    d["predictive"].update(epochs=1, batches_per_epoch=4)
    d["classifier"].update(epochs=1, batches_per_epoch=4)
    d["structured"].update(epochs=1)
    d.update(truth_horizons=[2, 4, 8, 15], bootstrap=20, device="cpu")
    from iddqn_sumo.config import from_dict

    path = out / "epm.toml"
    save_toml(from_dict(EPMConfig, d), path)
    return path


def peak_rss_mb(argv: list[str]) -> tuple[float, float]:
    """Peak RSS (MB) and wall time (s) of ``python -m iddqn_sumo.epm`` with ``argv`` in a child process (its own
    ``ru_maxrss`` from ``wait4``, not the maximum over every child so far)."""
    t0 = time.perf_counter()
    child = subprocess.Popen([sys.executable, "-m", "iddqn_sumo.epm", *argv])
    _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode:
        raise SystemExit(f"epm {argv[0]} failed with exit status {child.returncode}")
    return usage.ru_maxrss / 1024.0, time.perf_counter() - t0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[2000, 8000, 20000], help="store sizes (transitions)")
    p.add_argument("--out", type=Path, default=Path("/tmp/epm-mem"), help="where the runs are built")
    p.add_argument("--build-only", action="store_true", help="build the runs and train the EPM, do not evaluate")
    p.add_argument("--json", type=Path, default=None, help="append the rows to this JSON-lines file")
    args = p.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    conf = epm_config(args.out)
    rows = []
    for n in args.sizes:
        run = args.out / f"run_{n}"
        if not (run / "epm" / "models.pt").is_file():
            build_run(run, n)
            subprocess.run([sys.executable, "-m", "iddqn_sumo.epm", "train", str(run), "--config", str(conf),
                            "--no-progress"], check=True)  # fmt: skip
        if args.build_only:
            continue
        tests = [str(run / "epm" / "test_coastal"), str(run / "epm" / "explore")]
        argv = ["evaluate", str(run), "--no-progress", *(a for t in tests for a in ("--test-store", t))]
        mb, s = peak_rss_mb(argv)
        rows.append({"transitions": n, "peak_rss_mb": mb, "seconds": s})
        print(json.dumps(rows[-1]), flush=True)
        if args.json is not None:
            with args.json.open("a") as f:
                f.write(json.dumps(rows[-1]) + "\n")
    if len(rows) >= 2:
        x, y = np.array([r["transitions"] for r in rows], float), np.array([r["peak_rss_mb"] for r in rows])
        slope, icpt = np.polyfit(x, y, 1)
        print(f"slope {slope * 1024:.1f} KB per transition, intercept {icpt:.0f} MB; "
              f"at 100k: {icpt + slope * 100_000:.0f} MB")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
