"""Golden run: the same seed on the tiny preset gives value-identical episodes, store and checkpoints.

Recorded before the run-layer refactor (issue 14) from the code as it was, so a refactor that changes a number, an
order of operations or a file layout fails here. ``tests/golden/*.json`` holds, per run, the full ``episodes.csv``
and, for every array of every store chunk and every entry of every checkpoint, its dtype, shape and SHA-256 (npz
and torch files embed zip timestamps, so bytes are compared per array, not per file). Wall-clock files
(``timing.csv``; the provenance ``meta.json`` and ``train.log`` at the run folder's top, which hold times, the
machine and the command line) and TensorBoard events are not compared.

Machines. Float kernels pick their code by the CPU (ATen's AVX2/AVX-512 dispatch, MKL's GEMM, oneDNN's JIT,
numpy's SIMD loops), so the same run trains to different weights on a Xeon with AVX-512 and an AMD EPYC with AVX2
(measured: every hash of every agent entry differed, and iddqn's episodes with them). Each case therefore runs in a
subprocess with those choices pinned to their portable paths (:data:`PINNED_ENV`), and the golden file also holds a
digest of a small reference computation under the same pins (:func:`numerics_probe`). A run that differs fails; it
is skipped, with the reason, only where this machine's probe differs from the recording machine's, i.e. where the
pins did not make the kernels agree and no number here can be compared.

Regenerate (only when a change of numbers is intended and documented):
``PYTHONPATH=$PWD python -m tests.test_golden`` from the repository root (it pins the kernels itself).
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

pytestmark = pytest.mark.sumo

GOLDEN = Path(__file__).parent / "golden"
ROOT = Path(__file__).parent.parent
PINNED_ENV = {
    "ATEN_CPU_CAPABILITY": "default",  # ATen's unvectorised kernels, not its AVX2 / AVX-512 builds
    "MKL_CBWR": "COMPATIBLE",  # MKL's conditional numerical reproducibility: one code path on any x86 CPU
    "ONEDNN_MAX_CPU_ISA": "SSE41",  # oneDNN's convolutions JIT-compiled for one ISA
    "NPY_ENABLE_CPU_FEATURES": "X86_V2",  # numpy's baseline loops only (no AVX2 / AVX-512 dispatch)
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
}
"""Environment of every golden run: the portable code path of each float library, chosen before torch loads."""
RL_ARGS = ["residential", "--preset", "tiny", "--seed", "3", "--steps", "1500", "--h-freq", "500", "--h-steps", "120"]
"""iddqn through the command line: learning from step 100, three intervention windows, checkpoints at 1000/1500."""


def _digest(value: Any) -> Any:
    """A JSON-able fingerprint of a checkpoint entry: tensors and arrays by dtype, shape and hash."""
    if isinstance(value, torch.Tensor):
        t = value.detach().cpu().contiguous()
        return ["tensor", str(t.dtype), list(t.shape), hashlib.sha256(t.numpy().tobytes()).hexdigest()]
    if isinstance(value, np.ndarray):
        return ["array", str(value.dtype), list(value.shape), hashlib.sha256(value.tobytes()).hexdigest()]
    if isinstance(value, dict):
        return {str(k): _digest(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_digest(v) for v in value]
    if isinstance(value, float | int | bool | str) or value is None:
        return value
    raise TypeError(f"no digest for {type(value).__name__}")


VOLATILE_META = ("created", "run")
"""Keys of ``human/meta.json`` that name the date or the run folder's time stamp."""


def _file_digest(path: Path) -> Any:
    if path.suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            return {k: _digest(z[k]) for k in sorted(z.files)}
    if path.suffix == ".pt":
        return _digest(torch.load(path, map_location="cpu", weights_only=True))
    if path.name == "meta.json":
        return {k: v for k, v in json.loads(path.read_text()).items() if k not in VOLATILE_META}
    return path.read_text().splitlines()


def fingerprint(run: Path) -> dict[str, Any]:
    """Every file of a run folder but the wall-clock ones: texts line by line, npz/pt entries by hash."""
    files = sorted(p for p in run.rglob("*") if p.is_file() and "tb" not in p.relative_to(run).parts)
    provenance = {run / "meta.json", run / "train.log"}
    return {str(p.relative_to(run)): _file_digest(p) for p in files if p.name != "timing.csv" and p not in provenance}


def _only_run(out: Path) -> Path:
    runs = [p for p in out.iterdir() if p.is_dir()]
    assert len(runs) == 1, runs
    return runs[0]


def run_iddqn(out: Path) -> Path:
    from iddqn_sumo.train import main

    torch.set_num_threads(1)
    assert main([*RL_ARGS, "--out", str(out), "--no-progress"]) == 0
    return _only_run(out)


def _small(method: str) -> Any:
    from iddqn_sumo.train import TrainConfig

    cfg = TrainConfig.preset("tiny")
    return replace(
        cfg, method=method, env=replace(cfg.env, max_episode_steps=120), seed=5, n_demos=300, total_steps=400,
        rollout_episodes=1,
        bc=replace(cfg.bc, epochs=2), dqfd=replace(cfg.dqfd, pretrain_updates=30),
        hg_dagger=replace(cfg.hg_dagger, iterations=1, samples_per_iteration=250, max_steps_per_iteration=900),
    )  # fmt: skip


def run_api(method: str, out: Path) -> Path:
    """A demonstration method through the Python API (records its own 300 demonstrations)."""
    from iddqn_sumo.train import new_run

    torch.set_num_threads(1)
    new_run(_small(method), out).run(progress=False)
    return _only_run(out)


CASES = {
    "iddqn": run_iddqn,
    "dqfd": lambda out: run_api("dqfd", out),
    "hg-dagger": lambda out: run_api("hg-dagger", out),
}


def numerics_probe() -> str:
    """SHA-256 of a reference computation: the tiny preset's Q-network, ten Adam steps on seeded data, and the
    numpy operations of prioritised replay. Two machines that give the same probe run the same kernels' numbers."""
    from iddqn_sumo.networks import DuelingQNetwork, NetworkConfig

    torch.manual_seed(0)
    net = DuelingQNetwork((4, 32, 32), 6, 33, NetworkConfig(channels=(8, 16, 32), dense=64, stream=32))
    opt = torch.optim.Adam(net.parameters(), lr=2.5e-4)
    image = torch.randint(0, 256, (32, 4, 32, 32), dtype=torch.uint8)
    sensors, target = torch.rand(32, 6), torch.randn(32, 33)
    for _ in range(10):
        loss = torch.nn.functional.smooth_l1_loss(net(image, sensors), target)
        opt.zero_grad()
        loss.backward()
        opt.step()
    prio = (np.abs(np.random.default_rng(0).normal(size=4096)) + 1e-6) ** 0.9
    h = hashlib.sha256(net(image, sensors).detach().numpy().tobytes())
    h.update(np.cumsum(prio).tobytes() + np.exp(-prio).tobytes())
    return h.hexdigest()


def _machine() -> str:
    """The CPU's model name and architecture, for the skip message."""
    cpuinfo = Path("/proc/cpuinfo")
    lines = cpuinfo.read_text().splitlines() if cpuinfo.exists() else []
    names = [ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("model name")]
    name = names[0] if names else platform.processor() or platform.machine()
    return f"{name}, {platform.machine()}"


def run_pinned(name: str) -> dict[str, Any]:
    """One case's fingerprint and probe, run in a subprocess under :data:`PINNED_ENV`."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "fingerprint.json"
        env = {**os.environ, **PINNED_ENV, "PYTHONPATH": str(ROOT)}
        cmd = [sys.executable, "-m", "tests.test_golden", "--fingerprint", name, str(out)]
        done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
        assert done.returncode == 0, f"{name}: the pinned run failed:\n{done.stderr[-4000:]}"
        return json.loads(out.read_text())


def _fingerprint_here(name: str, out: Path) -> None:
    """The subprocess's side of :func:`run_pinned` (run under the pinned environment)."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        fp = fingerprint(CASES[name](Path(tmp)))
    out.write_text(json.dumps({"probe": numerics_probe(), "machine": _machine(), "run": fp}))


def _compare(name: str, got: dict[str, Any]) -> None:
    want = json.loads((GOLDEN / f"{name}.json").read_text())
    assert sorted(got) == sorted(want), f"{name}: the run folder's files differ"
    for file, w in want.items():
        g = got[file]
        if isinstance(w, dict):
            diff = sorted(k for k in set(g) | set(w) if g.get(k) != w.get(k))
            assert not diff, f"{name}: {file} differs in {diff}"
        else:
            assert g == w, f"{name}: {file} differs"


@pytest.mark.parametrize("name", sorted(CASES))
def test_golden_run(name: str) -> None:
    got = run_pinned(name)
    want = json.loads((GOLDEN / "machine.json").read_text())
    try:
        _compare(name, got["run"])
    except AssertionError:
        if got["probe"] != want["probe"]:
            pytest.skip(
                f"{name}: not comparable here: this machine ({got['machine']}) computes the reference kernels "
                f"differently from the recording one ({want['machine']}) even with PINNED_ENV"
            )
        raise


def record(names: list[str]) -> None:
    GOLDEN.mkdir(exist_ok=True)
    for name in names:
        got = run_pinned(name)
        fp = got["run"]
        (GOLDEN / f"{name}.json").write_text(json.dumps(fp, indent=1, sort_keys=True) + "\n")
        machine = {"probe": got["probe"], "machine": got["machine"]}
        (GOLDEN / "machine.json").write_text(json.dumps(machine, indent=1) + "\n")
        print(f"recorded {name}: {len(fp['metrics/episodes.csv']) - 1} episodes, {len(fp)} files")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--fingerprint"]:
        _fingerprint_here(sys.argv[2], Path(sys.argv[3]))
    else:
        record(sys.argv[1:] or sorted(CASES))
