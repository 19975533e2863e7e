"""The Evaluation Prediction Module without SUMO: SSIM loss, classifier metrics against scikit-learn, stacks against
StoreDataset, sum_r_human by hand, a predictive model that beats copying (can fail) and Algorithm 2 end to end."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from epm_synth import build_store
from sklearn.metrics import accuracy_score, f1_score

from iddqn_sumo.config import LightConfig
from iddqn_sumo.dataset import StoreDataset
from iddqn_sumo.epm.config import AugmentConfig, EPMConfig
from iddqn_sumo.epm.counterfactual import algorithm2, human_sums
from iddqn_sumo.epm.data import Transitions, load_transitions, split_by_episode
from iddqn_sumo.epm.fit import (
    balanced_batches,
    crash_probabilities,
    predictive_errors,
    train_classifier,
    train_predictive,  # fmt: skip
)
from iddqn_sumo.epm.metrics import balanced_subset
from iddqn_sumo.epm.models import binary_metrics, ssim_loss
from iddqn_sumo.networks import DuelingQNetwork, NetworkConfig

pytestmark = pytest.mark.usefixtures("one_torch_thread")


def test_ssim_loss_is_zero_for_identical_images_and_grows_with_noise() -> None:
    g = torch.Generator().manual_seed(0)
    img = torch.rand(2, 3, 32, 64, generator=g)
    assert float(ssim_loss(img, img.clone(), 7)) == pytest.approx(0.0, abs=1e-6)
    losses = [float(ssim_loss((img + s * torch.randn(img.shape, generator=g)).clamp(0, 1), img, 7))
              for s in (0.02, 0.1, 0.3)]  # fmt: skip
    assert 0 < losses[0] < losses[1] < losses[2] <= 2


@pytest.mark.parametrize("window", [7, 11])
def test_ssim_equals_pytorch_msssim(window: int) -> None:
    from pytorch_msssim import ssim

    g = torch.Generator().manual_seed(window)
    x = torch.rand(3, 3, 32, 64, generator=g)
    y = (x + 0.2 * torch.randn(x.shape, generator=g)).clamp(0, 1)
    ref = 1 - ssim(x, y, data_range=1.0, size_average=False, win_size=window)
    assert torch.allclose(ssim_loss(x, y, window, per_sample=True), ref, atol=1e-5)
    assert float(ssim_loss(x, y, window)) == pytest.approx(float(ref.mean()), abs=1e-5)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_classifier_metrics_match_scikit_learn(seed: int) -> None:
    rng = np.random.default_rng(seed)
    y = rng.random(200) < 0.1  # rare crashes
    p = np.where(rng.random(200) < 0.8, y, ~y)
    m = binary_metrics(y, p)
    assert m["accuracy"] == pytest.approx(accuracy_score(y, p))
    assert m["f1"] == pytest.approx(f1_score(y, p, zero_division=0))
    none = np.zeros(10, bool)
    assert binary_metrics(none, none)["f1"] == f1_score(none, none, zero_division=0) == 0.0


def test_stacks_equal_store_dataset(tmp_path: Path) -> None:
    build_store(tmp_path, episodes=5, seed=0)
    tr = load_transitions([tmp_path])
    ds = StoreDataset(tmp_path)
    b = ds.batch(np.arange(len(ds)))  # day light and no noise: the observation is the clean frame
    assert np.array_equal(tr.stack(tr.s_ids), b["image"]) and np.array_equal(tr.stack(tr.n_ids), b["next_image"])
    train, val = split_by_episode(tr, 0.4, 0)
    assert not set(tr.episode[train]) & set(tr.episode[val]) and len(train) + len(val) == len(tr)


def _tiny_transitions(rewards: list[float], crashed: list[bool], done: list[bool], episode: list[int]) -> Transitions:
    n = len(rewards)
    pos = np.zeros(n, np.int64)
    for i in range(1, n):
        pos[i] = pos[i - 1] + 1 if episode[i] == episode[i - 1] else 0
    z = np.zeros(n, np.int64)
    return Transitions(
        frames=np.zeros((1, 3, 2, 2), np.uint8), frame_light=z[:1], frame_noise=z[:1], s_ids=np.zeros((n, 4), int),
        n_ids=np.zeros((n, 4), int), sensors=np.zeros((n, 6)), next_sensors=np.zeros((n, 6)), action=z, a_agent=z,
        a_human=z, intervened=np.ones(n, bool), reward=np.array(rewards), crashed=np.array(crashed),
        done=np.array(done), episode=np.array(episode), env_step=np.arange(1, n + 1), step=pos + 1, pos=pos, light=z,
    )  # fmt: skip


def test_human_sums_by_hand() -> None:
    tr = _tiny_transitions(
        [0.5, 0.6, 0.7, 0.8, 0.9, -1.0, 0.3, 0.4],
        [False, False, False, False, False, True, False, False],
        [False, False, False, False, False, True, False, True],
        [0, 0, 0, 0, 0, 0, 1, 1],
    )
    h = human_sums(tr, np.array([0, 2, 3, 6, 7]), 4)
    # 0: 0.5+0.6+0.7+0.8; 2: crash at the 4th step -> -1; 3: crash at the 3rd -> -1; 6: episode ends after 2 steps
    assert h["ret"] == pytest.approx([2.6, -1.0, -1.0, 0.7, 0.4])
    assert h["steps"].tolist() == [4, 4, 3, 2, 1] and h["crashed"].tolist() == [False, True, True, False, False]


def test_trained_predictive_model_beats_copying_and_algorithm2_runs(tmp_path: Path) -> None:
    """Held-out episodes of the synthetic store: frame MAE of the trained model below the "next frame = current
    frame" baseline (this fails for an untrained or broken model: the untrained one *is* the baseline)."""
    build_store(tmp_path, episodes=24, seed=1, p_intervene=0.3)
    tr = load_transitions([tmp_path])
    train, val = split_by_episode(tr, 0.25, 0)
    cfg = EPMConfig.tiny()
    pc = replace(cfg.predictive, epochs=10, augment=AugmentConfig(enabled=False))
    pred = train_predictive(tr, train, pc, 33, seed=0, progress=False)
    err = predictive_errors(pred, tr, val, pc.ssim_window)
    assert err["frame_mae"].mean() < 0.95 * err["copy_mae"].mean(), (err["frame_mae"].mean(), err["copy_mae"].mean())
    clf, pos_weight = train_classifier(tr, train, replace(cfg.classifier, epochs=2), seed=0, progress=False)
    assert pos_weight == 1.0  # balanced batches instead of a loss weight
    _, weight = train_classifier(tr, train, replace(cfg.classifier, epochs=1, balanced_batches=False), 0, False)
    assert weight > 1  # crashes are the rare class
    torch.manual_seed(0)
    q = DuelingQNetwork((12, 32, 64), 6, 33, NetworkConfig(channels=(8, 16), dense=32, stream=16)).eval()
    res = algorithm2(pred, clf, q, tr, 4, LightConfig(), 0.5, seed=0)
    n = int(tr.intervened.sum())
    assert len(res["idx"]) == n > 20 and res["agree"].shape == (n,)
    e = res["epm"]
    assert ((e["length"] >= 1) & (e["length"] <= res["human"]["steps"])).all()
    assert np.allclose(e["ret"][e["crashed"]], -1.0)
    again = algorithm2(pred, clf, q, tr, 4, LightConfig(), 0.5, seed=0)
    assert np.array_equal(again["epm"]["ret"], e["ret"])  # same seed, same result


@pytest.fixture(scope="module")
def planted(tmp_path_factory: pytest.TempPathFactory) -> tuple[Transitions, np.ndarray, np.ndarray]:
    """A synthetic store where half the episodes drive straight into the obstacle (planted crashes)."""
    d = tmp_path_factory.mktemp("planted")
    build_store(d, episodes=60, seed=3, p_aim=0.5)
    tr = load_transitions([d])
    train, val = split_by_episode(tr, 0.3, 0)
    return tr, train, val


def test_balanced_batches_are_half_positives() -> None:
    y = np.zeros(100, bool)
    y[[5, 50]] = True
    for b in balanced_batches(y, 16, 4, torch.Generator().manual_seed(0)):
        assert len(b) == 16 and y[b].sum() == 8


def test_classifier_reaches_a_high_f1_that_a_constant_cannot(
    planted: tuple[Transitions, np.ndarray, np.ndarray],
) -> None:
    """F1 on a balanced held-out set: the trained classifier >= 0.8; "always crash" gets 2/3 there, "never" 0."""
    tr, train, val = planted
    cfg = EPMConfig.tiny().classifier
    clf, _ = train_classifier(tr, train, replace(cfg, epochs=6), seed=0, progress=False, ego_row=27)
    y = tr.crashed[val]
    sel = balanced_subset(y, 0)
    assert y[sel].sum() >= 8
    m = binary_metrics(y[sel], crash_probabilities(clf, tr, val[sel]) > cfg.threshold)
    always = binary_metrics(y[sel], np.ones(len(sel), bool))
    assert always["f1"] == pytest.approx(2 / 3) and always["balanced_accuracy"] == 0.5
    assert m["f1"] >= 0.8 and m["balanced_accuracy"] >= 0.8, m


def test_crop_and_k_step_target(planted: tuple[Transitions, np.ndarray, np.ndarray]) -> None:
    """A crop around the ego and the "crash within K steps" target train and score too (and the crop is that
    window of the input)."""
    from iddqn_sumo.epm.fit import labels
    from iddqn_sumo.epm.models import make_classifier

    tr, train, val = planted
    cfg = replace(EPMConfig.tiny().classifier, epochs=6, crop=(16, 4, 12), target="within", target_k=2)
    net = make_classifier(cfg, (12, 32, 64), 27)
    assert net.window(torch.zeros(1, 24, 32, 64)).shape == (1, 24, 21, 24)
    y = labels(tr, cfg)
    assert y.sum() > tr.crashed.sum()  # the step before a crash is positive too
    clf, _ = train_classifier(tr, train, cfg, seed=0, progress=False, ego_row=27)
    sel = balanced_subset(y[val], 0)
    m = binary_metrics(y[val][sel], crash_probabilities(clf, tr, val[sel]) > cfg.threshold)
    assert m["balanced_accuracy"] >= 0.7, m


def test_warp_predictor_beats_copying_and_its_reward_is_unbiased(
    planted: tuple[Transitions, np.ndarray, np.ndarray],
) -> None:
    """The CPU predictor (ego-motion warp + half-resolution residual): frame MAE well below copying where things
    move, and a reward bias near 0 on the non-crash steps after debiasing."""
    tr, train, val = planted
    pc = replace(EPMConfig.tiny().predictive, kind="warp", scale=2, epochs=10, augment=AugmentConfig(enabled=False))
    pred = train_predictive(tr, train, pc, 33, seed=0, progress=False, ego_row=27)
    err = predictive_errors(pred, tr, val, pc.ssim_window)
    assert err["frame_mae"].mean() < 0.8 * err["copy_mae"].mean(), (err["frame_mae"].mean(), err["copy_mae"].mean())
    safe = ~tr.crashed[val]  # the head is debiased where Algorithm 2 uses it: crash steps count -1 via C
    assert abs(err["reward_err"][safe].mean()) < 0.1, err["reward_err"][safe].mean()


def test_structured_epm_learns_the_planted_crashes(tmp_path: Path) -> None:
    """The structured baseline reads the sidecar (matched by env step) and learns what the image models learn."""
    from iddqn_sumo.epm.fit import structured_errors, structured_probabilities, train_structured

    build_store(tmp_path, episodes=60, seed=3, p_aim=0.5, states=True)
    tr = load_transitions([tmp_path])
    assert tr.state is not None and tr.next_state is not None and tr.has_state is not None and tr.has_state.all()
    assert np.array_equal(tr.state[1:][tr.pos[1:] > 0], tr.next_state[:-1][tr.pos[1:] > 0])  # s of t = s' of t-1
    train, val = split_by_episode(tr, 0.3, 0)
    cfg = EPMConfig.tiny()
    pred, clf = train_structured(tr, train, replace(cfg.structured, epochs=30), cfg.classifier, 33, 0, False)
    y = tr.crashed[val]
    sel = balanced_subset(y, 0)
    m = binary_metrics(y[sel], structured_probabilities(clf, tr, val[sel]) > 0.5)
    assert m["f1"] >= 0.8, m
    err = structured_errors(pred, tr, val)
    assert err["state_mae"].mean() < 0.8 * err["copy_state_mae"].mean()
