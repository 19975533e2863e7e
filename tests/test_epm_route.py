"""The route reward (``reward_from = "route"``, issue 17): r_pos read off a predicted frame, its fit on the
selection split, and that Algorithm 2's rollouts use it. Synthetic frames and stores, no SUMO."""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from epm_synth import EGO_ROW, W, build_store

from iddqn_sumo import reward
from iddqn_sumo.config import LightConfig
from iddqn_sumo.epm import route_reward as rrm
from iddqn_sumo.epm.__main__ import _reward_source, route_reward_of, selection_split
from iddqn_sumo.epm.config import EPMConfig, PredictiveConfig
from iddqn_sumo.epm.counterfactual import algorithm2
from iddqn_sumo.epm.data import load_transitions
from iddqn_sumo.epm.fit import predictive_errors
from iddqn_sumo.epm.models import RouteRewardPredictor, make_classifier, make_predictor, with_reward_from
from iddqn_sumo.epm.route_reward import RouteReward, fit_route_reward, route_distance_px, route_rewards
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.networks import DuelingQNetwork, NetworkConfig

GEO = RouteReward(ego_row=15.0, ego_col=20.0, m_per_px=0.2, delta=0.2, beta=0.2)


def test_route_reward_by_hand() -> None:
    assert rrm.positional_reward is reward.positional_reward  # the env's r_pos itself, not a copy
    f = np.zeros((3, 20, 40), np.uint8)
    f[1, 12, 24] = 255  # the route: 3 rows ahead, 4 columns right of the ego = 5 px = 1.0 m
    f[1, 15, 21] = 128  # a lane marking 1 px away: not route at threshold 132
    empty = np.zeros((20, 40), np.uint8)
    ch = np.stack([f[1], empty])
    assert route_distance_px(ch, 15.0, 20.0, 132).tolist() == [5.0, math.inf]
    assert route_distance_px(ch, 15.0, 20.0, 100)[0] == 1.0
    rr = RouteReward(**{**GEO.to_dict(), "threshold": 132.0, "offset": -0.05})
    r = route_rewards(ch, rr)
    assert r[0] == pytest.approx(math.exp(-0.2 * (1.0 - 0.2)) - 0.05)  # exp(-0.16) = 0.8521
    assert r[1] == pytest.approx(-0.05)  # the route out of sight: d = inf, r_pos = 0
    low = RouteReward(**{**rr.to_dict(), "threshold": 100.0})
    assert route_rewards(ch[:1], low)[0] == pytest.approx(1.0 - 0.05)  # d = 0.2 m: exp(+0.032) capped at 1
    assert RouteReward.from_dict(rr.to_dict()) == rr


def test_fit_picks_the_planted_threshold_and_offset() -> None:
    rng = np.random.default_rng(0)
    n = 300
    ch = np.zeros((n, 20, 40), np.uint8)
    true_d = rng.integers(1, 12, n)
    for k in range(n):
        ch[k, 15 - true_d[k], 20] = 200  # the route, straight ahead
        if k % 2:
            ch[k, 15, 20 + rng.integers(1, 3)] = 150  # a blurred decoy beside the ego: route only at threshold < 150
    g = np.array([reward.positional_reward(float(d) * 0.2, 0.2, 0.2) for d in true_d])
    r = g - 0.05 + rng.normal(0, 0.002, n)
    crashed = np.zeros(n, bool)
    crashed[::10] = True
    r[crashed] = -1.0  # crash steps: C's business, not the fit's
    best, table = fit_route_reward(ch, r, crashed, GEO, (132, 160, 240))
    assert best.threshold == 160.0 and best.offset == pytest.approx(-0.05, abs=1e-3)
    assert table["160"]["mae"] < 0.005 < table["132"]["mae"] and table["240"]["mae"] > 0.1
    with pytest.raises(ValueError, match="non-crash"):
        fit_route_reward(ch[:3], r[:3], np.ones(3, bool), GEO, (132,))


@pytest.fixture(scope="module")
def synth(tmp_path_factory: pytest.TempPathFactory) -> dict:
    torch.manual_seed(0)
    d = tmp_path_factory.mktemp("route")
    build_store(d, episodes=12, seed=1, p_intervene=0.3)
    tr = load_transitions([d])
    cfg = EPMConfig.tiny()
    pred = make_predictor(cfg.predictive, (12, 32, 64), 33, EGO_ROW).eval()  # untrained: frame = current frame
    with torch.no_grad():
        pred.head[-1].weight.zero_()
        pred.head[-1].bias.zero_()
        pred.reward_bias.fill_(5.0)  # the head says 5 per step, whatever it sees
    clf = make_classifier(cfg.classifier, (12, 32, 64), EGO_ROW)
    with torch.no_grad():
        clf.dense[-1].weight.zero_()
        clf.dense[-1].bias.fill_(-50.0)  # C never says crash
    q = DuelingQNetwork((12, 32, 64), 6, 33, NetworkConfig(channels=(8, 16), dense=32, stream=16)).eval()
    # the synthetic markings (64) stand in for the route: threshold 32
    rr = RouteReward(float(EGO_ROW), W / 2, 0.5, 0.2, 0.2, threshold=32.0, offset=-0.1)
    return {"tr": tr, "pred": pred, "clf": clf.eval(), "q": q, "rr": rr, "cfg": cfg}


def test_route_reward_reaches_algorithm2s_rollouts(synth: dict) -> None:
    tr, rr = synth["tr"], synth["rr"]
    args = (synth["clf"], synth["q"], tr, 4, LightConfig(), 0.5, 0)
    head = algorithm2(synth["pred"], *args)
    route = algorithm2(with_reward_from(synth["pred"], "route", rr), *args)
    steps = route["human"]["steps"]
    assert len(steps) > 20 and steps.max() == 4 and not route["epm"]["crashed"].any()
    assert head["epm"]["ret"] == pytest.approx(5.0 * steps)  # the head, as before
    # the copying O keeps s_i's newest frame for all N steps: N x its route reward, never the head's 5
    newest = tr.frames[tr.s_ids[route["idx"], -1]][:, 1]
    per_step = route_rewards(newest, rr)
    assert route["epm"]["ret"] == pytest.approx(steps * per_step, abs=1e-5)
    assert np.all(per_step < 1.0) and not np.allclose(per_step, per_step[0])  # the frames' distances differ
    err = predictive_errors(with_reward_from(synth["pred"], "route", rr), tr, route["idx"], 7)
    assert err["reward_err"] + tr.reward[route["idx"]] == pytest.approx(per_step, abs=1e-5)  # the scores too
    assert err["head_reward_err"] + tr.reward[route["idx"]] == pytest.approx(5.0)


def test_evaluate_picks_the_reward_source_and_fits_old_models_files(synth: dict, capsys: pytest.CaptureFixture
                                                                    ) -> None:  # fmt: skip
    tr, pred = synth["tr"], synth["pred"]
    cfg = replace(synth["cfg"], predictive=replace(synth["cfg"].predictive, reward_from="head"))
    tcfg = SimpleNamespace(env=SimpleNamespace(obs=SimpleNamespace(width_px=W, m_per_px=0.5),
                                               reward=SimpleNamespace(delta=0.2, beta=0.2)))  # fmt: skip
    val_eps = np.unique(tr.episode)[:3]
    state = {"val_episodes": torch.from_numpy(val_eps), "ego_row": EGO_ROW, "torch_device": torch.device("cpu")}
    no_flag = argparse.Namespace(reward_from=None)
    c, p, route = _reward_source(no_flag, cfg, state, tcfg, pred, tr)  # the head: nothing fitted
    assert p is pred and route is None and c.predictive.reward_from == "head"
    # an old models file (no stored route reward) evaluated with the route: fitted now on the selection split
    c, p, route = _reward_source(argparse.Namespace(reward_from="route"), cfg, state, tcfg, pred, tr)
    assert isinstance(p, RouteRewardPredictor) and c.predictive.reward_from == "route"
    assert route is not None and route["fitted_by"] == "evaluate" and "fitted now" in capsys.readouterr().out
    sel = selection_split(tr, val_eps, cfg)
    assert len(sel) and not np.isin(tr.episode[sel], val_eps).any()  # never the held-out episodes
    assert route["fit_transitions"] == int((~tr.crashed[sel]).sum())
    assert str(int(route["threshold"])) in route["fit_mae"] and route["ego_col"] == W / 2
    # a models file that stores one: used as stored, nothing refitted
    stored = {**state, "route_reward": {**synth["rr"].to_dict(), "fit_mae": {}, "fit_transitions": 1}}
    again = route_reward_of(EPMConfig(predictive=PredictiveConfig(reward_from="route")), stored, tcfg, pred, tr)
    assert again is not None and again["fitted_by"] == "train" and again["threshold"] == 32.0
    with pytest.raises(ConfigError, match="reward_from 'pixels': choose head or route"):
        PredictiveConfig(reward_from="pixels")
    with pytest.raises(ConfigError, match="route_thresholds"):
        PredictiveConfig(route_thresholds=(300,))
