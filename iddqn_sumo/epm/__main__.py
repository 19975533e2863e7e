"""``python -m iddqn_sumo.epm collect | train | evaluate``: the Evaluation Prediction Module's commands.

* ``collect RUN_DIR [--scenario S] [--episodes N] [--out DIR]`` - exploratory rollouts (the scripted driver with
  random steering bursts, so that crashes are not too rare) in the store format; by default into
  ``RUN_DIR/epm/explore/``, which ``train`` picks up; with ``--scenario coastal --out DIR`` a test-env store.
* ``train RUN_DIR [RUN_DIR ...]`` - the predictive model and the crash classifier on the runs' stores (episode
  split), saved to ``RUN_DIR/epm/models.pt`` of the first run (``torch.load(weights_only=True)``).
* ``evaluate RUN_DIR [--test-store DIR]`` - the paper's EPM table (training env = held-out episodes of the
  training stores, testing env = the test store), Algorithm 2 over the run's intervention steps with the agent from
  ``checkpoints/latest.pt``, the comparison with the true counterfactuals in ``RUN_DIR/counterfactual/`` and the
  disagreement gallery, into ``RUN_DIR/epm/report.md``, ``report.json`` and ``gallery/``.
"""

from __future__ import annotations

import argparse
import io
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ..cli import run_cli
from ..config import atomic_write_bytes, from_dict, load_saved, load_toml, save_toml, to_dict
from ..device import resolve_device
from ..errors import ConfigError
from ..rundir import RunDir
from .config import EPMConfig
from .data import EPISODE_KEY, Transitions, load_transitions, run_stores, split_by_episode

MODELS = "models.pt"


def _train_config(run: Path) -> Any:
    from ..runs import TrainConfig

    if not RunDir(run).is_run():
        raise ConfigError(f"{run} is not a run folder (no config.toml); give the folder a training run wrote")
    return load_saved(TrainConfig, RunDir(run).config)


# ---------------------------------------------------------------------------------------------------------------


def _agent(run: Path, tcfg: Any, seed: int) -> Any:
    """The run's agent (greedy on Q1 of ``checkpoints/latest.pt``), or an untrained one when it has none."""
    from ..networks import DuelingQNetwork
    from ..runs import load_checkpoint

    torch.manual_seed(seed)
    q = DuelingQNetwork(tcfg.env.obs.shape, 6, tcfg.env.ego.n_actions, tcfg.learner.network)
    ckpt = RunDir(run).latest
    if ckpt.is_file():
        q.load_state_dict(load_checkpoint(ckpt)["agent"]["q1"])
    q.eval()

    @torch.no_grad()
    def act(obs: dict[str, np.ndarray]) -> int:
        img = torch.as_tensor(obs["image"]).unsqueeze(0)
        return int(q(img, torch.as_tensor(obs["sensors"]).unsqueeze(0)).argmax(dim=1).item())

    return act


def default_test_store(run: Path, scenario: str) -> Path:
    """Where ``collect --test`` writes the testing env's store and ``evaluate`` looks for it: RUN/epm/test_<name>."""
    return RunDir(run).epm_test(Path(scenario).name.removesuffix(".net.xml"))


def _test_stores(args: argparse.Namespace, run: Path, cfg: EPMConfig) -> list[Path]:
    """The ``--test-store`` folders, else the store of ``cfg.test_scenario`` when ``collect --test`` wrote one."""
    if args.test_store:
        return list(args.test_store)
    default = default_test_store(run, cfg.test_scenario)
    if default.is_dir():
        return [default]
    print(f"no testing-env store at {default} (run `collect RUN --test`): the table has the training env only")
    return []


def _store_scenario(store: Path) -> str | None:
    """The scenario a ``collect`` output was driven on (None for a store that does not record it)."""
    import json

    meta = Path(store) / "collect.json"
    return json.loads(meta.read_text()).get("scenario") if meta.is_file() else None


def collect(args: argparse.Namespace) -> int:
    from human_oracle.scripted import ScriptedDriver

    from ..env import DrivingEnv
    from ..store import StoreWriter, chunk_paths
    from .collect import CollectConfig, run_collect

    tcfg = _train_config(args.run)
    scenario = args.scenario or (EPMConfig().test_scenario if args.test else tcfg.scenario)
    out = args.out or (default_test_store(args.run, scenario) if args.test else RunDir(args.run).epm_explore)
    if chunk_paths(out):
        raise ConfigError(f"{out} already holds a store; give another --out (nothing was written)")
    if not 0 <= args.explore <= 1:
        raise ConfigError(f"--explore {args.explore}: give a probability in [0, 1]")
    ccfg = CollectConfig(crashes=args.crashes, max_episodes=args.episodes or 0, max_steps=args.max_steps,
                         explore=args.explore, branches=args.branches, seed=args.seed,
                         max_transitions=args.max_transitions)  # fmt: skip
    env = DrivingEnv(scenario, config=tcfg.env)
    c, h, w = 3, tcfg.env.obs.height_px, tcfg.env.obs.width_px
    writer = StoreWriter(out, (c, h, w), tcfg.store_chunk)
    driver = ScriptedDriver.for_env(tcfg.driver, env)
    try:
        rates = run_collect(env, driver, _agent(args.run, tcfg, args.seed), tcfg.env.ego.n_actions, writer, out, ccfg,
                            progress=not args.no_progress, scenario=scenario)  # fmt: skip
    finally:
        env.close()
    within = 100 * rates[f"crash_within_{ccfg.crash_within}_rate"]
    print(
        f"store: {out} ({rates['transitions']} transitions, {rates['episodes']} episodes, {rates['crashes']} "
        f"crashes: {100 * rates['crash_rate']:.2f} %, a crash within {ccfg.crash_within} steps {within:.2f} %)"
    )
    return 0


# ---------------------------------------------------------------------------------------------------------------


def _epm_config(args: argparse.Namespace) -> EPMConfig:
    cfg = load_toml(EPMConfig, args.config) if args.config is not None else EPMConfig.preset(args.preset)
    if args.epochs is not None:
        if args.epochs < 1:
            raise ConfigError(f"--epochs {args.epochs}: give at least 1")
        d = to_dict(cfg)
        d["predictive"]["epochs"] = d["classifier"]["epochs"] = args.epochs
        cfg = from_dict(EPMConfig, d)
    return cfg


def _timed(fn: Any, *a: Any, **k: Any) -> tuple[Any, float]:
    t0 = time.perf_counter()
    out = fn(*a, **k)
    return out, time.perf_counter() - t0


def route_geometry(tcfg: Any, ego_row: int) -> Any:
    """The raster geometry and r_pos parameters of a run (the route reward's unfitted part)."""
    from .route_reward import RouteReward

    obs, rew = tcfg.env.obs, tcfg.env.reward
    return RouteReward(float(ego_row), obs.width_px / 2.0, obs.m_per_px, rew.delta, rew.beta)


def selection_split(tr: Transitions, val_episodes: np.ndarray, cfg: EPMConfig) -> np.ndarray:
    """The predictor's selection split of the training episodes (``train_predictive``'s, reproduced)."""
    from .data import split_indices

    train_idx = np.nonzero(~np.isin(tr.episode, val_episodes))[0]
    pc = cfg.predictive
    return split_indices(tr, train_idx, pc.select_fraction, cfg.seed)[1] if pc.select_fraction else train_idx


def train(args: argparse.Namespace) -> int:
    from .fit import fit_route_for, train_classifier, train_predictive, train_structured

    cfg = _epm_config(args)
    dev = resolve_device(cfg.device)
    tcfg = _train_config(args.runs[0])
    stores = [s for run in args.runs for s in run_stores(run)]
    tr = load_transitions(stores, cfg.max_transitions)
    train_idx, val_idx = split_by_episode(tr, cfg.val_fraction, cfg.seed)
    n_actions, row = tcfg.env.ego.n_actions, tcfg.env.obs.ego_row
    progress = not args.no_progress
    pred, t_pred = _timed(train_predictive, tr, train_idx, cfg.predictive, n_actions, cfg.seed, progress, row, dev)
    (clf, pos_weight), t_clf = _timed(train_classifier, tr, train_idx, cfg.classifier, cfg.seed, progress, row, dev)
    state: dict[str, Any] = {
        "predictive": pred.state_dict(), "classifier": clf.state_dict(), "config": to_dict(cfg),
        "stores": [str(s.resolve()) for s in stores], "val_episodes": torch.from_numpy(np.unique(tr.episode[val_idx])),
        "n_actions": n_actions, "pos_weight": pos_weight, "train_transitions": int(len(train_idx)),
        "image_shape": [tr.s_ids.shape[1] * 3, *tr.frames.shape[-2:]], "ego_row": row,
        "seconds": {"predictive": t_pred, "classifier": t_clf}, "device": str(dev),
    }  # fmt: skip
    sel = selection_split(tr, np.unique(tr.episode[val_idx]), cfg)
    state["route_reward"] = fit_route_for(pred, tr, sel, route_geometry(tcfg, row), cfg.predictive.route_thresholds,
                                          dev)  # fmt: skip
    if cfg.structured.enabled and tr.has_state is not None:
        s_idx = train_idx[tr.has_state[train_idx]]
        (spred, sclf), t_s = _timed(train_structured, tr, s_idx, cfg.structured, cfg.classifier, n_actions,
                                    cfg.seed, progress, dev)  # fmt: skip
        state.update(structured_predictive=spred.state_dict(), structured_classifier=sclf.state_dict())
        state["seconds"]["structured"] = t_s
    out = RunDir(args.runs[0]).epm
    out.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    torch.save(state, buf)
    atomic_write_bytes(out / MODELS, buf.getvalue())
    save_toml(cfg, out / "config.toml")
    cost = ", ".join(f"{k} {v / 60:.1f} min" for k, v in state["seconds"].items())
    print(f"models: {out / MODELS} ({len(train_idx)} training, {len(val_idx)} held-out transitions; {cost} on {dev})")
    return 0


def load_models(path: Path, device: str | None = None) -> tuple[Any, Any, EPMConfig, dict[str, Any]]:
    """The image predictor and classifier of a models file (and the structured pair in ``state['structured']``
    when it has one), on the config's device (or ``device``)."""
    from .models import make_classifier, make_predictor
    from .structured import STATE_DIM, StructuredClassifier, StructuredPredictor

    if not path.is_file():
        raise ConfigError(f"no trained EPM at {path}; run `python -m iddqn_sumo.epm train RUN_DIR` first")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
        cfg = from_dict(EPMConfig, state["config"])
        shape = tuple(int(v) for v in state["image_shape"])
        row = int(state["ego_row"])
    except ConfigError:
        raise
    except Exception as e:  # torch raises several kinds for a truncated or foreign file
        raise ConfigError(f"{path} cannot be loaded ({type(e).__name__}); it is truncated, not an EPM file or from "
                          "an older version: train again") from None  # fmt: skip
    dev = resolve_device(device or cfg.device)
    pred = make_predictor(cfg.predictive, shape, int(state["n_actions"]), row)  # type: ignore[arg-type]
    clf = make_classifier(cfg.classifier, shape, row)  # type: ignore[arg-type]
    pred.load_state_dict(state["predictive"])
    clf.load_state_dict(state["classifier"])
    if "structured_predictive" in state:
        z, sc = np.zeros(STATE_DIM), cfg.structured
        sp = StructuredPredictor(z, z + 1, int(state["n_actions"]), sc.hidden, sc.dropout)
        scl = StructuredClassifier(z, z + 1, sc.hidden, sc.dropout)
        sp.load_state_dict(state["structured_predictive"])
        scl.load_state_dict(state["structured_classifier"])
        state["structured"] = (sp.to(dev).eval(), scl.to(dev).eval())
    state["torch_device"] = dev
    return pred.to(dev).eval(), clf.to(dev).eval(), cfg, state


def _gallery(out: Path, tr: Transitions, alg2: dict[str, Any], truth_cmp: dict[str, Any] | None, k: int) -> list[str]:
    from .report import strip, write_png

    gdir = out / "gallery"
    gdir.mkdir(parents=True, exist_ok=True)
    scale = max(1, 160 // tr.frames.shape[-1])
    names: list[str] = []
    h, e = alg2["human"], alg2["epm"]
    true_row = (
        {int(a): int(t) for a, t in zip(truth_cmp["a_rows"], truth_cmp["t_rows"], strict=True)} if truth_cmp else {}
    )
    truth = truth_cmp.get("truth_data") if truth_cmp else None

    def rows_for(r: int) -> list[tuple[str, list[np.ndarray]]]:
        i = alg2["idx"][r]
        start = [tr.frames[tr.s_ids[i, -1]]]
        actual = [tr.frames[tr.n_ids[t, -1]] for t in h["follow"][r] if t >= 0]
        rows = [(f"actual (human), sum_r = {h['ret'][r]:.2f}", start + actual)]
        if "frames" in e:  # the structured judge predicts no frames
            pred = [e["frames"][r, j] for j in range(int(e["length"][r]))]
            rows.append((f"EPM: agent, predicted sum_r = {e['ret'][r]:.2f}", start + pred))
        if r in true_row and truth is not None:
            t = true_row[r]
            frames = [truth["frames"][t, j] for j in range(int(truth["length"][t]))]
            rows.append((f"true counterfactual: agent, sum_r = {truth['ret'][t]:.2f}", start + frames))
        return rows

    picks: list[tuple[str, int]] = [("human", int(r)) for r in np.nonzero(~alg2["agree"])[0][:k]]
    if truth_cmp and truth_cmp.get("matched"):
        wrong = np.nonzero(truth_cmp["true_verdict"] != truth_cmp["open_verdict"])[0][:k]
        picks += [("truth", int(truth_cmp["a_rows"][w])) for w in wrong]
    for kind, r in picks:
        i = alg2["idx"][r]
        name = f"gallery/{kind}_ep{int(tr.episode[i] % EPISODE_KEY)}_step{int(tr.env_step[i])}.png"
        write_png(out / name, strip(rows_for(r), scale))
        names.append(name)
    return names


def _columns(pred: Any, clf: Any, cfg: EPMConfig, state: dict[str, Any], tr: Transitions, idx: np.ndarray,
             name: str, table: dict[str, Any], structured: dict[str, Any]) -> None:  # fmt: skip
    from .score import image_column, structured_column

    dev = state["torch_device"]
    pc, cc = cfg.predictive, cfg.classifier
    table[name] = image_column(pred, clf, tr, idx, cc, pc.ssim_window, cfg.horizon, cfg.bootstrap, cfg.seed, dev)
    if "structured" in state and tr.has_state is not None:
        sp, sc = state["structured"]
        s_idx = idx[tr.has_state[idx]]
        if not len(s_idx):
            return
        structured[name] = structured_column(sp, sc, tr, s_idx, cc, cfg.horizon, cfg.bootstrap, cfg.seed, dev)
        structured[name]["transitions"] = int(len(s_idx))


def _judge(cfg: EPMConfig, state: dict[str, Any], own: Transitions, store: Path) -> Any:
    """The structured pair when ``verdict_model = "structured"`` (None: the image models judge)."""
    if cfg.verdict_model == "image":
        return None
    if "structured" not in state:
        raise ConfigError("verdict_model = 'structured' but the models file has no structured pair: train on a "
                          "store with structured states (collect output), or use 'image'")  # fmt: skip
    if own.has_state is None:
        raise ConfigError(f"verdict_model = 'structured' needs structured states of {store} (only `collect` writes "
                          "them, a training run's store has none); use verdict_model = 'image'")  # fmt: skip
    return state["structured"]


def _algorithm2_summary(alg2: dict[str, Any], horizon: int, step_s: float) -> dict[str, Any]:
    from .metrics import agreement

    n = len(alg2["idx"])
    nan = float("nan")
    human = np.ones(n, bool)  # the human's own verdict: every intervention was worth it
    return {
        "n": n, "horizon": horizon, "horizon_s": horizon * step_s,
        "agreement": float(alg2["agree"].mean()) if n else nan, "ties": int(alg2["ties"].sum()),
        "kappa_human": agreement(alg2["agree"], human)["kappa"],
        "pred_crash_rate": float(alg2["epm"]["crashed"].mean()) if n else nan,
        "mean_human": float(alg2["human"]["ret"].mean()) if n else nan,
        "mean_agent": float(alg2["epm"]["ret"].mean()) if n else nan,
    }  # fmt: skip


def _tables(args: argparse.Namespace, pred: Any, clf: Any, cfg: EPMConfig, state: dict[str, Any], tr: Transitions
            ) -> tuple[dict[str, Any], dict[str, Any]]:  # fmt: skip
    """The EPM table's columns (image and structured models): the training stores' held-out episodes (of ``tr``,
    their transitions), then every testing-env store (each labelled with the scenario its ``collect.json``
    records)."""
    val_idx = np.nonzero(np.isin(tr.episode, state["val_episodes"].numpy()))[0]
    table: dict[str, Any] = {}
    structured: dict[str, Any] = {}
    _columns(pred, clf, cfg, state, tr, val_idx, "training env", table, structured)
    for k, test in enumerate(_test_stores(args, args.run, cfg)):
        te = load_transitions(run_stores(test), cfg.max_transitions)
        name = "testing env" if k == 0 else f"testing env {k + 1}"
        _columns(pred, clf, cfg, state, te, np.arange(len(te)), name, table, structured)
        table[name]["scenario"] = _store_scenario(test) or "not recorded"
    return table, structured


def route_reward_of(cfg: EPMConfig, state: dict[str, Any], tcfg: Any, pred: Any, tr: Transitions
                    ) -> dict[str, Any] | None:  # fmt: skip
    """The route reward stored with the models, or (``reward_from = "route"`` and a models file from before it)
    fitted now on the selection split of the training env ``tr``, as ``train`` would have; None for ``head``
    without a stored one."""
    from .fit import fit_route_for

    if "route_reward" in state:
        return {**state["route_reward"], "fitted_by": "train"}
    if cfg.predictive.reward_from != "route":
        return None
    sel = selection_split(tr, state["val_episodes"].numpy(), cfg)
    geometry = route_geometry(tcfg, int(state["ego_row"]))
    fit = fit_route_for(pred, tr, sel, geometry, cfg.predictive.route_thresholds, state["torch_device"])
    print(f"the models file has no route reward (trained before reward_from): fitted now on the training env's "
          f"selection split ({fit['fit_transitions']} non-crash transitions): threshold {fit['threshold']:.0f}, "
          f"offset {fit['offset']:+.4f}")  # fmt: skip
    return {**fit, "fitted_by": "evaluate"}


def _reward_source(args: argparse.Namespace, cfg: EPMConfig, state: dict[str, Any], tcfg: Any, pred: Any,
                   tr: Transitions) -> tuple[EPMConfig, Any, dict[str, Any] | None]:  # fmt: skip
    """The config with ``--reward-from`` applied, the predictor every consumer uses and the route reward's dict."""
    from .models import with_reward_from
    from .route_reward import RouteReward

    if args.reward_from is not None:
        d = to_dict(cfg)
        d["predictive"]["reward_from"] = args.reward_from
        cfg = from_dict(EPMConfig, d)
    route = route_reward_of(cfg, state, tcfg, pred, tr)
    rr = RouteReward.from_dict(route) if route is not None else None
    return cfg, with_reward_from(pred, cfg.predictive.reward_from, rr), route


def _head_reference(head_pred: Any, clf: Any, q: Any, own: Transitions, truth: dict[str, Any], cfg: EPMConfig,
                    light: Any) -> dict[str, Any]:  # fmt: skip
    """Algorithm 2 and the truth comparison at N with the reward head instead of the route reward (reported
    beside the route's, not used for the verdicts)."""
    from .counterfactual import TRUTH_KEYS, algorithm2, compare_truth

    thr = cfg.classifier.threshold
    a2 = algorithm2(head_pred, clf, q, own, cfg.horizon, light, thr, cfg.seed, cfg.ties_agree, keep_frames=False)
    c = compare_truth(head_pred, clf, own, truth, a2, cfg.horizon, light, thr, cfg.seed, cfg.ties_agree)
    out = {k: c[k] for k in TRUTH_KEYS if k in c}
    out.update(agreement=float(a2["agree"].mean()), mean_agent=float(a2["epm"]["ret"].mean()))
    return out


def evaluate(args: argparse.Namespace) -> int:
    from ..networks import DuelingQNetwork
    from ..runs import load_checkpoint
    from .counterfactual import algorithm2, compare_truth, truth_by_horizon
    from .report import write_report
    from .truth import read_truth

    run = args.run
    tcfg = _train_config(run)
    paths = RunDir(run)
    pred, clf, cfg, state = load_models(paths.epm / MODELS)
    tr = load_transitions([Path(s) for s in state["stores"]], cfg.max_transitions)
    cfg, pred, route = _reward_source(args, cfg, state, tcfg, pred, tr)
    dev = state["torch_device"]
    ckpt = load_checkpoint(paths.latest)
    q = DuelingQNetwork(tcfg.env.obs.shape, 6, tcfg.env.ego.n_actions, tcfg.learner.network)
    q.load_state_dict(ckpt["agent"]["q1"])
    q.to(dev).eval()
    table, structured = _tables(args, pred, clf, cfg, state, tr)
    del tr
    own = load_transitions([paths.store], cfg.max_transitions)
    judge = _judge(cfg, state, own, paths.store)
    light, thr, step_s = tcfg.env.light, cfg.classifier.threshold, tcfg.env.sim.step_length_s

    def alg2_at(n: int, keep_frames: bool = False) -> dict[str, Any]:
        return algorithm2(pred, clf, q, own, n, light, thr, cfg.seed, cfg.ties_agree, structured=judge,
                          keep_frames=keep_frames)  # fmt: skip

    alg2 = alg2_at(cfg.horizon, keep_frames=True)  # the gallery's predicted frames; other horizons keep none
    n = len(alg2["idx"])
    summary: dict[str, Any] = {
        "run": str(run), "horizon": cfg.horizon, "horizon_s": cfg.horizon * step_s, "models": str(paths.epm / MODELS),
        "table": table, "structured": structured, "algorithm2": _algorithm2_summary(alg2, cfg.horizon, step_s),
        "seconds": state.get("seconds", {}), "device": str(dev), "train_transitions": state.get("train_transitions"),
        "classifier_target": cfg.classifier.target if cfg.classifier.target == "crash"
        else f"crash within {cfg.classifier.target_k} steps", "predictor": cfg.predictive.kind,
        "verdict_model": cfg.verdict_model, "reward_from": cfg.predictive.reward_from, "route_reward": route,
    }  # fmt: skip
    if cfg.long_horizon and n:
        summary["algorithm2_long"] = _algorithm2_summary(alg2_at(cfg.long_horizon), cfg.long_horizon, step_s)
    truth = read_truth(paths.counterfactual)
    cmp = None
    if truth is not None and n:

        def cmp_at(t: dict[str, Any], a2: dict[str, Any], h: int) -> dict[str, Any]:
            return compare_truth(pred, clf, own, t, a2, h, light, thr, cfg.seed, cfg.ties_agree, structured=judge)

        cmp = cmp_at(truth, alg2, cfg.horizon)
        cmp["truth_data"] = truth
        summary["truth"] = {k: v for k, v in cmp.items() if isinstance(v, int | float)}
        summary["truth"]["horizon"] = int(truth["actions"].shape[1])
        summary["truth_horizons"] = truth_by_horizon(truth, cfg.truth_horizons, step_s, alg2, alg2_at, cmp_at)
        if hasattr(pred, "inner") and judge is None:  # the route reward: the head's verdicts beside it
            summary["truth_head"] = _head_reference(pred.inner, clf, q, own, truth, cfg, light)
    summary["gallery"] = _gallery(paths.epm, own, alg2, cmp, cfg.gallery) if n else []
    write_report(paths.epm, summary)
    print(f"report: {run / 'epm' / 'report.md'}")
    return 0


# ---------------------------------------------------------------------------------------------------------------


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m iddqn_sumo.epm", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect", help="exploratory rollouts into a store")
    c.add_argument("run", type=Path, help="run folder (its config gives the env)")
    c.add_argument("--scenario", default=None, help="scenario (default: the run's; with --test the testing env)")
    c.add_argument("--test", action="store_true", help="the testing env's store: --scenario defaults to "
                   f"{EPMConfig().test_scenario}, --out to RUN/epm/test_<scenario>")  # fmt: skip
    c.add_argument("--crashes", type=int, default=2000, help="stop at this many crash events (default 2000)")
    c.add_argument("--episodes", type=int, default=None, help="stop after this many root episodes as well")
    c.add_argument("--branches", type=int, default=4, help="branches from before each crash (default 4; 0 = none)")
    c.add_argument("--max-transitions", type=int, default=400_000, help="safety limit (default 400000)")
    c.add_argument("--max-steps", type=int, default=2000, help="most steps per episode (default 2000)")
    c.add_argument("--explore", type=float, default=0.05, help="chance per step of a steering burst")
    c.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    c.add_argument("--out", type=Path, default=None, help="store folder (default RUN/epm/explore)")
    t = sub.add_parser("train", help="train the predictive model and the crash classifier")
    t.add_argument("runs", type=Path, nargs="+", help="run folders whose stores to learn from")
    t.add_argument("--preset", choices=("paper", "fast", "tiny"), default="fast", help="EPM size preset")
    t.add_argument("--config", type=Path, default=None, help="an EPMConfig TOML (overrides --preset)")
    t.add_argument("--epochs", type=int, default=None, help="epochs of both models")
    e = sub.add_parser("evaluate", help="EPM table, Algorithm 2, truth comparison and gallery")
    e.add_argument("run", type=Path, help="run folder with epm/models.pt")
    e.add_argument("--test-store", type=Path, action="append", default=None, help="store of the testing env")
    e.add_argument("--reward-from", choices=("head", "route"), default=None, help="predicted rewards from the "
                   "reward head or the route on the predicted frame (default: the models file's config)")  # fmt: skip
    for s in (c, t, e):
        s.add_argument("--threads", type=int, default=None, help="torch threads (default: torch's own choice)")
        s.add_argument("--no-progress", action="store_true", help="no progress bars")
        s.add_argument("--debug", action="store_true", help="show tracebacks")
    return p


def main_command(args: argparse.Namespace) -> int:
    if args.threads is not None:
        if args.threads < 1:
            raise ConfigError(f"--threads {args.threads}: give at least 1")
        torch.set_num_threads(args.threads)
    return {"collect": collect, "train": train, "evaluate": evaluate}[args.command](args)


def main(argv: list[str] | None = None) -> int:
    return run_cli(make_parser(), main_command, argv)


if __name__ == "__main__":
    raise SystemExit(main())
