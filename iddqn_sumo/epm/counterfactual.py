"""Algorithm 2 of the paper inside the learned models, and its comparison with the true counterfactuals.

For every intervention transition i of a store (I(s_i) = 1), starting from s_i and the agent's recorded action
a_agent_i, the predictive model O gives (s'_sim, r_sim); if the crash classifier C(s_sim, s'_sim) says crash,
sum_r_agent = -1 and the rollout stops, else r_sim is added, s_sim becomes s'_sim (the paper's pseudo-code leaves
this assignment out) and the next action is the agent's greedy argmax Q1(s'_sim). The rollout runs for N steps
(``horizon``) or fewer when the human's actual horizon is shorter (see below).

sum_r_human, which the paper's Algorithm 2 leaves loose, is accumulated here as: the actual rewards r_i, r_{i+1},
..., r_{i+N-1} of the transitions that followed in the same episode (the human's actions inside the intervention
window, and the agent's if the window closed within the horizon), stopping at the end of the episode; a crash among
them sets it to -1, the same rule as for the agent. The agent's rollout gets the same number of steps. The EPM
agrees with the intervention when sum_r_human >= sum_r_agent (ties count as agreement: the intervention did no
harm; ``ties_agree``).

The Q-network saw lit and noisy frames, the models see clean ones: frames of a rollout are fed to Q through
:func:`~iddqn_sumo.observation.apply_light` with the episode's light, real frames with their recorded noise-bank
entries and predicted frames with entries drawn from a seeded generator. Against the truth (``truth.py``) the
models are rolled open-loop with the true rollout's actions, so the comparison measures the models, not a policy
that changed since.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from ..config import LightConfig
from ..observation import NOISE_BANK, apply_light
from .data import EPISODE_KEY, Transitions
from .metrics import agreement, binary_metrics, cohen_kappa
from .models import CrashClassifier, PredictiveModel
from .structured import StructuredClassifier, StructuredPredictor


def human_sums(tr: Transitions, idx: np.ndarray, horizon: int) -> dict[str, np.ndarray]:
    """sum_r_human of each transition in ``idx``: its next ``horizon`` actual rewards in the same episode."""
    n = len(tr)
    ret = np.zeros(len(idx), np.float64)
    steps = np.zeros(len(idx), np.int64)
    crashed = np.zeros(len(idx), bool)
    follow = np.full((len(idx), horizon), -1, np.int64)
    for row, i in enumerate(idx):
        for j in range(horizon):
            t = i + j
            if t >= n or tr.episode[t] != tr.episode[i] or tr.pos[t] != tr.pos[i] + j:
                break
            follow[row, j] = t
            steps[row] = j + 1
            if tr.crashed[t]:
                ret[row], crashed[row] = -1.0, True
                break
            ret[row] += tr.reward[t]
            if tr.done[t]:
                break
    return {"ret": ret, "steps": steps, "crashed": crashed, "follow": follow}


def _observed(frames: np.ndarray, noise: np.ndarray, light: np.ndarray, cfg: LightConfig) -> np.ndarray:
    """(B, stack*3, H, W) observations the agent would see of clean (B, stack, 3, H, W) frames."""
    out = np.empty_like(frames)
    for b in range(len(frames)):
        for k in range(frames.shape[1]):
            out[b, k] = apply_light(frames[b, k], int(light[b]), int(noise[b, k]), cfg)
    return out.reshape(len(frames), -1, *frames.shape[-2:])


def _img(a: np.ndarray, dev: torch.device) -> torch.Tensor:
    return torch.from_numpy(a).to(dev).float().div_(255.0)


ROLLOUT_BATCH = 256
"""Most rollout rows that go through the networks at once (rows); every step's working set (float stacks, the
networks' activations) is bounded by it, not by the number of rows rolled."""


def _chunks(rows: np.ndarray, size: int) -> list[np.ndarray]:
    """``rows`` in the fewest near-equal parts of at most ``size`` (one part when they fit: the networks then see the
    very batch they saw before batching; more parts hold at least ``size / 2`` rows each, which keeps the float
    kernels of a large batch instead of a ragged small remainder's)."""
    return np.array_split(rows, -(-len(rows) // size)) if len(rows) else []


def _model_step(pred: PredictiveModel, clf: CrashClassifier, s: np.ndarray, sensors: np.ndarray, a: np.ndarray,
                threshold: float, dev: torch.device) -> tuple[np.ndarray, ...]:  # fmt: skip
    """One step of O and C from the clean (B, stack, 3, H, W) uint8 stacks ``s``: the next stacks (the predicted
    frame, uint8, appended), the predicted reward (B,), next sensors (B, 6) and C's crash verdict (B,) bool."""
    b = len(s)
    s_t, sens_t = _img(s.reshape(b, -1, *s.shape[-2:]), dev), torch.from_numpy(sensors).to(dev)
    f, r, sn = pred(s_t, sens_t, torch.from_numpy(a).to(dev))
    f8 = (f * 255.0).round().clamp(0, 255).to(torch.uint8).cpu().numpy()
    s_next = np.concatenate([s[:, 1:], f8[:, None]], axis=1)
    logit = clf(s_t, _img(s_next.reshape(b, -1, *s.shape[-2:]), dev), sens_t, sn)
    return s_next, r.cpu().numpy(), sn.cpu().numpy(), (torch.sigmoid(logit) > threshold).cpu().numpy()


def _greedy(q: torch.nn.Module, frames: np.ndarray, noise: np.ndarray, light: np.ndarray, sensors: np.ndarray,
            light_cfg: LightConfig) -> np.ndarray:  # fmt: skip
    """argmax Q1 of clean (B, stack, 3, H, W) stacks as the agent would see them (light and noise applied)."""
    obs = _observed(frames, noise, light, light_cfg)
    qd = next(q.parameters()).device
    return q(torch.from_numpy(obs).to(qd), torch.from_numpy(sensors).to(qd)).argmax(dim=1).cpu().numpy()


@torch.no_grad()
def epm_rollout(
    pred: PredictiveModel, clf: CrashClassifier, q: torch.nn.Module | None, tr: Transitions, idx: np.ndarray,
    first_action: np.ndarray, steps: np.ndarray, horizon: int, light_cfg: LightConfig, threshold: float, seed: int,
    actions: np.ndarray | None = None, keep_frames: bool = True, batch: int = ROLLOUT_BATCH,
) -> dict[str, np.ndarray]:  # fmt: skip
    """Roll the agent inside the models from the states s of ``idx`` for ``steps`` (<= horizon) steps each.

    Actions after the first are argmax Q1 of the predicted state, or ``actions[:, j]`` when given (open loop).
    Returns the predicted sum_r_agent, crash flags, lengths, the actions taken and (``keep_frames``) the predicted
    clean frames, (B, horizon, 3, H, W) uint8. The rows go through the networks ``batch`` at a time, step by step
    (the noise entries of a step are drawn for all rows at once), so the result does not depend on ``batch``.
    """
    pred.eval()
    clf.eval()
    dev = next(pred.parameters()).device
    rng = np.random.default_rng(seed)
    b_n = len(idx)
    frames = tr.frames[tr.s_ids[idx]]
    noise = tr.frame_noise[tr.s_ids[idx]]
    light = tr.light[idx]
    sensors = tr.sensors[idx].astype(np.float32)
    a = np.asarray(first_action, np.int64).copy()
    total = np.zeros(b_n, np.float64)
    crashed = np.zeros(b_n, bool)
    alive = np.ones(b_n, bool)
    length = np.zeros(b_n, np.int64)
    out_frames = np.zeros((b_n, horizon, *frames.shape[2:]), np.uint8) if keep_frames else None
    out_actions = np.full((b_n, horizon), -1, np.int64)
    noisy = np.array([light_cfg.noise_std[k] > 0 for k in range(3)])
    for j in range(horizon):
        act = np.nonzero(alive & (j < steps))[0]
        if not len(act):
            break
        for rows in _chunks(act, batch):
            s_next, r, sn, crash = _model_step(pred, clf, frames[rows], sensors[rows], a[rows], threshold, dev)
            if out_frames is not None:
                out_frames[rows, j] = s_next[:, -1]
            out_actions[rows, j], length[rows] = a[rows], j + 1
            total[rows[crash]], crashed[rows[crash]], alive[rows[crash]] = -1.0, True, False
            total[rows[~crash]] += r[~crash]
            frames[rows], sensors[rows] = s_next, sn
        ok = act[alive[act]]
        new_noise = np.where(noisy[light[act]], rng.integers(NOISE_BANK, size=len(act)), -1)
        noise[act] = np.concatenate([noise[act][:, 1:], new_noise[:, None]], axis=1)
        if j + 1 >= horizon or not len(ok):
            continue
        if actions is not None:
            a[ok] = np.maximum(actions[ok, j + 1], 0)
        elif q is not None:
            for rows in _chunks(ok, batch):
                a[rows] = _greedy(q, frames[rows], noise[rows], light[rows], sensors[rows], light_cfg)
    out = {"ret": total, "crashed": crashed, "length": length, "actions": out_actions}
    return {**out, "frames": out_frames} if out_frames is not None else out


def verdict(human: np.ndarray, agent: np.ndarray, ties_agree: bool) -> np.ndarray:
    """True where the human's sum is better than the agent's (or equal, with ``ties_agree``)."""
    return human >= agent if ties_agree else human > agent


@torch.no_grad()
def structured_rollout(
    sp: StructuredPredictor, sc: StructuredClassifier, tr: Transitions, idx: np.ndarray, steps: np.ndarray,
    horizon: int, threshold: float, actions: np.ndarray,
) -> dict[str, np.ndarray]:  # fmt: skip
    """Roll the structured pair from the structured states of ``idx`` with the given (B, horizon) actions (open
    loop: the agent's Q reads images, which this model does not predict); the same rule and outputs as
    :func:`epm_rollout` without frames."""
    assert tr.state is not None
    dev = next(sp.parameters()).device
    b_n = len(idx)
    x = torch.from_numpy(tr.state[idx].astype(np.float32)).to(dev)
    total, crashed, length = np.zeros(b_n, np.float64), np.zeros(b_n, bool), np.zeros(b_n, np.int64)
    alive = np.ones(b_n, bool)
    for j in range(horizon):
        act = np.nonzero(alive & (j < steps))[0]
        if not len(act):
            break
        a = torch.from_numpy(np.maximum(actions[act, j], 0).astype(np.int64)).to(dev)
        xa = x[torch.from_numpy(act).to(dev)]
        x_next, r = sp(xa, a)
        crash = (torch.sigmoid(sc(xa, x_next)) > threshold).cpu().numpy()
        length[act] = j + 1
        total[act[crash]], crashed[act[crash]], alive[act[crash]] = -1.0, True, False
        total[act[~crash]] += r.cpu().numpy()[~crash]
        x[torch.from_numpy(act).to(dev)] = x_next
    return {"ret": total, "crashed": crashed, "length": length}


def structured_actions(tr: Transitions, idx: np.ndarray, follow: np.ndarray) -> np.ndarray:
    """(B, horizon) actions of a structured rollout: a_agent_i, then the agent's recorded choices a_agent at the
    transitions that actually followed (its choices on the actual states; the first action where none followed)."""
    acts = np.where(follow >= 0, tr.a_agent[np.maximum(follow, 0)], -1)
    acts[:, 0] = tr.a_agent[idx]
    return np.where(acts < 0, acts[:, :1], acts)


def algorithm2(
    pred: PredictiveModel, clf: CrashClassifier, q: torch.nn.Module, tr: Transitions, horizon: int,
    light_cfg: LightConfig, threshold: float, seed: int, ties_agree: bool = True, store_index: int = 0,
    structured: tuple[StructuredPredictor, StructuredClassifier] | None = None, keep_frames: bool = True,
) -> dict[str, Any]:  # fmt: skip
    """Algorithm 2 over every intervention transition of store ``store_index`` in ``tr``, judged by the image
    models, or by the ``structured`` pair when given (``verdict_model = "structured"``; open loop, see
    :func:`structured_actions`). ``keep_frames``: the image rollout's predicted frames are kept (for the gallery;
    (interventions, horizon) frames)."""
    idx = np.nonzero(tr.intervened & (tr.episode // EPISODE_KEY == store_index))[0]
    h = human_sums(tr, idx, horizon)
    if structured is not None:
        sp, sc = structured
        acts = structured_actions(tr, idx, h["follow"])
        e = structured_rollout(sp, sc, tr, idx, h["steps"], horizon, threshold, acts)
    else:
        e = epm_rollout(pred, clf, q, tr, idx, tr.a_agent[idx], h["steps"], horizon, light_cfg, threshold, seed,
                        keep_frames=keep_frames)  # fmt: skip
    agree = verdict(h["ret"], e["ret"], ties_agree)
    return {"idx": idx, "human": h, "epm": e, "agree": agree, "ties": h["ret"] == e["ret"],
            "judge": "structured" if structured is not None else "image"}  # fmt: skip


def truth_at(truth: dict[str, np.ndarray], n: int) -> dict[str, np.ndarray]:
    """The recorded rollouts cut to their first ``n`` steps: exact, as the agent's greedy actions do not depend on
    the horizon (the first n steps of an N-step rollout are the n-step rollout)."""
    length = np.minimum(truth["length"].astype(np.int64), n)
    crashed = truth["crashed"] & (truth["length"] <= n)
    keep = np.arange(truth["rewards"].shape[1])[None, :] < length[:, None]
    ret = np.where(crashed, -1.0, (truth["rewards"] * keep).sum(1))
    return {**truth, "length": length, "crashed": crashed, "ret": ret.astype(np.float32),
            "actions": truth["actions"][:, :n], "rewards": truth["rewards"][:, :n]}  # fmt: skip


def compare_truth(
    pred: PredictiveModel, clf: CrashClassifier, tr: Transitions, truth: dict[str, np.ndarray], alg2: dict[str, Any],
    horizon: int, light_cfg: LightConfig, threshold: float, seed: int, ties_agree: bool = True,
    structured: tuple[StructuredPredictor, StructuredClassifier] | None = None,
) -> dict[str, Any]:  # fmt: skip
    """The EPM (the image models, or the ``structured`` pair when given) against the true counterfactuals recorded
    during training (matched by env step), rolled open loop with the true actions (``epm_open`` holds no
    predicted frames: no consumer reads them)."""
    where = {int(tr.env_step[i]): k for k, i in enumerate(alg2["idx"])}
    rows = [(r, where[int(s)]) for r, s in enumerate(truth["env_step"]) if int(s) in where]
    if not rows:
        return {"matched": 0}
    t_rows, a_rows = np.array([r for r, _ in rows]), np.array([k for _, k in rows])
    idx = alg2["idx"][a_rows]
    acts = truth["actions"][t_rows].astype(np.int64)
    t_len = truth["length"][t_rows].astype(np.int64)
    t_ret = truth["ret"][t_rows].astype(np.float64)
    t_crash = truth["crashed"][t_rows]
    if structured is not None:
        e = structured_rollout(*structured, tr, idx, t_len, acts.shape[1], threshold, acts)
    else:
        e = epm_rollout(pred, clf, None, tr, idx, acts[:, 0], t_len, horizon, light_cfg, threshold, seed, acts,
                        keep_frames=False)  # fmt: skip
    h_ret = alg2["human"]["ret"][a_rows]
    true_v = verdict(h_ret, t_ret, ties_agree)
    open_v = verdict(h_ret, e["ret"], ties_agree)
    closed_v = alg2["agree"][a_rows]
    crash = binary_metrics(t_crash, e["crashed"])
    k_open, k_closed = agreement(open_v, true_v), agreement(closed_v, true_v)
    return {
        "kappa_open": k_open["kappa"], "kappa_closed": k_closed["kappa"], "epm_open_rate": k_open["rate_a"],
        "epm_closed_rate": k_closed["rate_a"], "true_rate": k_open["rate_b"],
        "crash_kappa": cohen_kappa(t_crash, e["crashed"]), "crash_balanced_accuracy": crash["balanced_accuracy"],
        "matched": len(rows), "t_rows": t_rows, "a_rows": a_rows, "epm_open": e, "true_ret": t_ret,
        "true_crashed": t_crash, "true_verdict": true_v, "open_verdict": open_v,
        "verdict_agreement_open": float((true_v == open_v).mean()),
        "verdict_agreement_closed": float((true_v == closed_v).mean()),
        "true_human_agreement": float(true_v.mean()),
        "ret_mae": float(np.abs(e["ret"] - t_ret).mean()),
        "crash_accuracy": crash["accuracy"], "crash_f1": crash["f1"], "true_crash_rate": float(t_crash.mean()),
        "pred_crash_rate": float(e["crashed"].mean()),
    }  # fmt: skip


TRUTH_KEYS = ("matched", "true_human_agreement", "verdict_agreement_open", "kappa_open", "verdict_agreement_closed",
              "kappa_closed", "ret_mae", "crash_f1", "true_crash_rate", "pred_crash_rate")  # fmt: skip


def truth_by_horizon(truth: dict[str, np.ndarray], horizons: tuple[int, ...], step_s: float, alg2: dict[str, Any],
                     alg2_at: Any, cmp_at: Any) -> list[dict[str, Any]]:  # fmt: skip
    """The comparison with the truth at each horizon N of ``horizons``: the recorded rollouts cut to N
    (:func:`truth_at`), Algorithm 2 at N (``alg2_at(N)``; ``alg2`` is reused at its own horizon) and
    ``cmp_at(truth, alg2, N)``. A horizon longer than the recorded rollouts is listed as not available."""
    recorded = int(truth["actions"].shape[1])
    out: list[dict[str, Any]] = []
    for n in sorted(set(horizons)):
        row: dict[str, Any] = {"horizon": n, "horizon_s": n * step_s, "recorded": recorded}
        if n > recorded:
            row["available"] = False
            row["why"] = (f"the true rollouts were recorded for {recorded} steps (counterfactual.horizon of the run); "
                          f"train with counterfactual.horizon >= {n} to compare at N = {n}")  # fmt: skip
        else:
            a2 = alg2 if alg2["human"]["follow"].shape[1] == n else alg2_at(n)
            c = cmp_at(truth_at(truth, n), a2, n)
            row.update(available=True, **{k: c[k] for k in TRUTH_KEYS if k in c})
        out.append(row)
    return out
