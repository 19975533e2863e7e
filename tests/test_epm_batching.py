"""``epm evaluate`` in bounded memory gives the same numbers: the rollout in batches of rows against the one-batch
rollout it replaced (kept here verbatim as the reference), with noisy light and closed-loop Q actions, open loop,
and without kept frames."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import torch
from epm_synth import EGO_ROW, build_store

from iddqn_sumo.config import LightConfig
from iddqn_sumo.epm.config import EPMConfig
from iddqn_sumo.epm.counterfactual import _img, _observed, epm_rollout, human_sums
from iddqn_sumo.epm.data import Transitions, load_transitions
from iddqn_sumo.epm.models import make_classifier, make_predictor
from iddqn_sumo.observation import NOISE_BANK

HORIZON = 6


pytestmark = pytest.mark.usefixtures("one_torch_thread")


@torch.no_grad()
def one_batch_rollout(pred: Any, clf: Any, q: Any, tr: Transitions, idx: np.ndarray, first_action: np.ndarray,
                      steps: np.ndarray, horizon: int, light_cfg: LightConfig, threshold: float, seed: int,
                      actions: np.ndarray | None = None) -> dict[str, np.ndarray]:  # fmt: skip
    """``counterfactual.epm_rollout`` of commit 873f5c9: every row through the networks at once."""
    dev = next(pred.parameters()).device
    rng = np.random.default_rng(seed)
    b_n = len(idx)
    frames = tr.frames[tr.s_ids[idx]].copy()
    noise = tr.frame_noise[tr.s_ids[idx]].copy()
    light = tr.light[idx]
    sensors = tr.sensors[idx].astype(np.float32).copy()
    a = np.asarray(first_action, np.int64).copy()
    total, crashed = np.zeros(b_n, np.float64), np.zeros(b_n, bool)
    alive, length = np.ones(b_n, bool), np.zeros(b_n, np.int64)
    out_frames = np.zeros((b_n, horizon, *frames.shape[2:]), np.uint8)
    out_actions = np.full((b_n, horizon), -1, np.int64)
    noisy = np.array([light_cfg.noise_std[k] > 0 for k in range(3)])
    for j in range(horizon):
        act = np.nonzero(alive & (j < steps))[0]
        if not len(act):
            break
        s = frames[act]
        s_t, sens_t = _img(s.reshape(len(act), -1, *s.shape[-2:]), dev), torch.from_numpy(sensors[act]).to(dev)
        f, r, sn = pred(s_t, sens_t, torch.from_numpy(a[act]).to(dev))
        f8 = (f * 255.0).round().clamp(0, 255).to(torch.uint8).cpu().numpy()
        s_next = np.concatenate([s[:, 1:], f8[:, None]], axis=1)
        logit = clf(s_t, _img(s_next.reshape(len(act), -1, *s.shape[-2:]), dev), sens_t, sn)
        crash = (torch.sigmoid(logit) > threshold).cpu().numpy()
        r, sn = r.cpu(), sn.cpu()
        out_frames[act, j], out_actions[act, j], length[act] = f8, a[act], j + 1
        total[act[crash]], crashed[act[crash]], alive[act[crash]] = -1.0, True, False
        ok = act[~crash]
        total[ok] += r.numpy()[~crash]
        frames[act], sensors[act] = s_next, sn.numpy()
        new_noise = np.where(noisy[light[act]], rng.integers(NOISE_BANK, size=len(act)), -1)
        noise[act] = np.concatenate([noise[act][:, 1:], new_noise[:, None]], axis=1)
        if j + 1 >= horizon or not len(ok):
            continue
        if actions is not None:
            a[ok] = np.maximum(actions[ok, j + 1], 0)
        elif q is not None:
            obs = _observed(frames[ok], noise[ok], light[ok], light_cfg)
            a[ok] = q(torch.from_numpy(obs), torch.from_numpy(sensors[ok])).argmax(dim=1).numpy()
    return {"ret": total, "crashed": crashed, "length": length, "frames": out_frames, "actions": out_actions}


class PixelQ(torch.nn.Module):
    """Q-values linear in a grid of pixels (an untrained conv Q takes one argmax everywhere; this one's changes
    with the frames, their light and their noise)."""

    def __init__(self) -> None:
        super().__init__()
        self.lin = torch.nn.Linear(12 * 4 * 8, 33)
        torch.nn.init.normal_(self.lin.weight)

    def forward(self, image: torch.Tensor, sensors: torch.Tensor) -> torch.Tensor:
        return self.lin(image[:, :, ::8, ::8].float().flatten(1))


@pytest.fixture(scope="module")
def rollout_case(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """Untrained tiny models on a synthetic store whose episodes get random light (day, dusk, night: noisy)."""
    d = tmp_path_factory.mktemp("store")
    build_store(d, episodes=12, seed=5, p_intervene=0.5)
    tr = load_transitions([d])
    tr.light = np.random.default_rng(0).integers(0, 3, len(tr))
    cfg = EPMConfig.tiny()
    torch.manual_seed(0)
    pred = make_predictor(cfg.predictive, (12, 32, 64), 33, EGO_ROW).eval()
    clf = make_classifier(cfg.classifier, (12, 32, 64), EGO_ROW).eval()
    q = PixelQ().eval()
    idx = np.nonzero(tr.intervened)[0]
    h = human_sums(tr, idx, HORIZON)
    s_t = _img(tr.stack(tr.s_ids[idx]), torch.device("cpu"))
    s_n = _img(tr.stack(tr.n_ids[idx]), torch.device("cpu"))
    with torch.no_grad():  # a threshold inside the untrained C's range, so that some rollouts crash and some not
        p = torch.sigmoid(clf(s_t, s_n, torch.from_numpy(tr.sensors[idx]), torch.from_numpy(tr.next_sensors[idx])))
    return {"tr": tr, "pred": pred, "clf": clf, "q": q, "idx": idx, "steps": h["steps"],
            "threshold": float(np.quantile(p.numpy(), 0.8))}  # fmt: skip


def _same(a: dict[str, np.ndarray], b: dict[str, np.ndarray], atol: float = 0.0) -> None:
    """Equal keys and arrays; the float sums to ``atol`` (a small batch of rows may take other float kernels than a
    large one, which changes the rounding of the rewards)."""
    assert set(a) == set(b)
    for k in a:
        assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, k
        assert np.allclose(a[k], b[k], rtol=0, atol=atol) if k == "ret" else np.array_equal(a[k], b[k]), k


@pytest.mark.parametrize("batch", [1, 7, 40, 10_000])
def test_batched_closed_loop_rollout_equals_the_one_batch_rollout(rollout_case: dict[str, Any], batch: int) -> None:
    c = rollout_case
    args = (c["pred"], c["clf"], c["q"], c["tr"], c["idx"], c["tr"].a_agent[c["idx"]], c["steps"], HORIZON,
            LightConfig(), c["threshold"], 3)  # fmt: skip
    ref = one_batch_rollout(*args)
    assert len(c["idx"]) > 3 * 7 and 0 < ref["crashed"].sum() < len(c["idx"])  # crashes, survivors, many batches
    assert len(np.unique(ref["actions"][:, 1:][ref["actions"][:, 1:] >= 0])) > 1  # Q chose, on noisy frames
    atol = 0.0 if batch >= len(c["idx"]) else 1e-6  # one part: the very computation of the one-batch rollout
    _same(epm_rollout(*args, batch=batch), ref, atol)
    without = epm_rollout(*args, batch=batch, keep_frames=False)
    ref.pop("frames")
    _same(without, ref, atol)


def test_batched_open_loop_rollout_equals_the_one_batch_rollout(rollout_case: dict[str, Any]) -> None:
    c = rollout_case
    acts = np.random.default_rng(1).integers(0, 33, (len(c["idx"]), HORIZON))
    args = (c["pred"], c["clf"], None, c["tr"], c["idx"], acts[:, 0], c["steps"], HORIZON, LightConfig(),
            c["threshold"], 3, acts)  # fmt: skip
    _same(epm_rollout(*args, batch=5), one_batch_rollout(*args), 1e-6)
    _same(epm_rollout(*args), one_batch_rollout(*args))


def test_the_module_runs_with_one_torch_thread() -> None:
    """The shared ``one_torch_thread`` fixture (tests/conftest.py) is applied to every test here."""
    assert torch.get_num_threads() == 1
