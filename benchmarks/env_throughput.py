"""Environment throughput: steps/s of one environment in one process under uniformly random actions.

Compares our SUMO-backed ``DrivingEnv`` against highway-env (the ``bench`` extra) at a comparable setting
and prints one table row per environment plus the ratios ours/highway-env measured in the same run::

    python benchmarks/env_throughput.py [--steps 5000] [--preset paper] [--vehicles 20]
        [--scenarios residential coastal] [--repeats 3] [--seed 0] [--json out.json]

Every single measurement runs in a fresh ``spawn`` subprocess: libsumo allows only one simulation per
process, and highway-env gets the same treatment so that both sides pay the same (untimed) start-up and
neither inherits state from a previous measurement. Repeats are interleaved (repeat 1 of every env, then
repeat 2, ...) so that slow drifts of a noisy machine hit all envs alike; the table reports the median over
repeats and the min-max range. Passing ``--scenarios`` with no value skips our env.

Each measurement: ``reset(seed=seed)``, 200 warm-up steps (not timed), then ``steps`` timed steps with
actions drawn uniformly from ``Discrete(n)``; an episode that terminates or is truncated is reset inside
the timed loop, so resets count against the throughput, and the number of such episode ends is reported.
"""

import argparse
import json
import multiprocessing as mp
import os
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

# Benchmark the checkout this file lives in, installed or not (spawned children inherit sys.path).
_REPO_ROOT = str(Path(__file__).resolve().parents[1])
if _REPO_ROOT not in sys.path:
    sys.path.insert(0, _REPO_ROOT)

WARMUP_STEPS = 200
"""Steps run after the first reset and before the clock starts (JIT-free code, but caches, allocators and
SUMO's route/lane lookups warm up)."""

HIGHWAY_ENV_ID = "highway-v0"
HIGHWAY_POLICY_HZ = 10
HIGHWAY_SIMULATION_HZ = 10
HIGHWAY_DURATION_S = 100
"""Episode time limit [s] = 1000 policy steps at 10 Hz: truncation resets are rare, and even at the
ego's 25 m/s the episode ends (2.5 km) well before the 10 km straight road does."""
HIGHWAY_OBS_SHAPE = (256, 100)
"""``observation_shape`` (screen width, screen height) [px] of highway-env's GrayscaleObservation: a
256 x 100 px landscape view along the road. highway-env stores frames as C x W x H, so the stack it returns
is 4 x 256 x 100: the same pixels (and the same rendering cost) as a 4 x 100 x 256 C x H x W stack."""
HIGHWAY_STEERING_ACTIONS = 33
HIGHWAY_STEERING_RANGE = (-np.pi / 4, np.pi / 4)
"""highway-env's default ``ContinuousAction.STEERING_RANGE`` [rad], discretised into 33 evenly spaced
angles (index 16 = straight ahead)."""
GRAYSCALE_WEIGHTS = [0.2989, 0.5870, 0.1140]

R = TypeVar("R")


# --------------------------------------------------------------------------------------------------------
# Shared measurement loop (runs inside the child process)
# --------------------------------------------------------------------------------------------------------


def _shape_of(obs: Any) -> tuple[int, ...] | dict[str, tuple[int, ...]]:
    """The observation's array shape, or one shape per key for a dict observation."""
    if isinstance(obs, dict):
        return {str(k): tuple(np.shape(v)) for k, v in obs.items()}
    return tuple(np.shape(obs))


def _random_rollout(env: Any, steps: int, seed: int, warmup: int = WARMUP_STEPS) -> dict[str, Any]:
    """Time ``steps`` env steps with uniformly random discrete actions after ``warmup`` untimed steps.

    Episodes that end (terminated or truncated) are reset in place; resets inside the timed loop are timed
    and counted in ``episodes``.
    """
    n_actions = int(env.action_space.n)
    rng = np.random.default_rng(seed)
    obs, _ = env.reset(seed=seed)
    obs_shape = _shape_of(obs)
    obs_dtype = str(obs.dtype) if hasattr(obs, "dtype") else type(obs).__name__

    for _ in range(warmup):
        _, _, terminated, truncated, _ = env.step(int(rng.integers(n_actions)))
        if terminated or truncated:
            env.reset()

    # Draw the actions up front so the timed loop measures the env, not the RNG.
    actions = rng.integers(n_actions, size=steps).tolist()
    episodes = 0
    t0 = time.perf_counter_ns()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            episodes += 1
            env.reset()
    elapsed_s = (time.perf_counter_ns() - t0) * 1e-9

    return {
        "steps": steps,
        "seconds": elapsed_s,
        "steps_per_s": steps / elapsed_s,
        "us_per_step": elapsed_s / steps * 1e6,
        "episodes": episodes,
        "obs_shape": obs_shape,
        "obs_dtype": obs_dtype,
        "n_actions": n_actions,
    }


def _in_fresh_process(fn: Callable[..., R], /, *args: Any, **kwargs: Any) -> R:
    """Run ``fn(*args, **kwargs)`` in a new ``spawn`` subprocess and return its (picklable) result.

    An exception raised in the child is re-raised here (its remote traceback chained as ``__cause__``); a
    child that dies (e.g. a segfault in libsumo) raises ``BrokenProcessPool``.
    """
    with ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context("spawn")) as pool:
        return pool.submit(fn, *args, **kwargs).result()


# --------------------------------------------------------------------------------------------------------
# Our env
# --------------------------------------------------------------------------------------------------------


def _bench_ours_here(scenario: str, preset: str, steps: int, n_vehicles: int, seed: int) -> dict[str, Any]:
    from iddqn_sumo.env import DrivingEnv

    env = DrivingEnv(scenario=scenario, preset=preset, n_vehicles=n_vehicles)
    try:
        result = _random_rollout(env, steps, seed)
    finally:
        env.close()
    result.update(env="ours", scenario=scenario, preset=preset, vehicles=n_vehicles, seed=seed)
    return result


def bench_ours(scenario: str, preset: str, steps: int, n_vehicles: int, seed: int) -> dict[str, Any]:
    """Steps/s of ``DrivingEnv(scenario, preset, n_vehicles)`` (animals on, the default).

    Runs in a fresh subprocess (libsumo: one simulation per process). Returns ``steps_per_s``,
    ``us_per_step``, ``episodes`` (episode ends within the timed loop), ``obs_shape`` and the settings.
    Raises whatever the child raised (e.g. ``ImportError`` while the env does not exist yet).
    """
    return _in_fresh_process(_bench_ours_here, scenario, preset, steps, n_vehicles, seed)


# --------------------------------------------------------------------------------------------------------
# highway-env
# --------------------------------------------------------------------------------------------------------


def highway_config(n_vehicles: int = 20, offroad_terminal: bool = False) -> dict[str, Any]:
    """The highway-env configuration we compare against (see :func:`bench_highway`)."""
    return {
        "observation": {
            "type": "GrayscaleObservation",
            "observation_shape": HIGHWAY_OBS_SHAPE,
            "stack_size": 4,
            "weights": GRAYSCALE_WEIGHTS,
        },
        "action": {
            "type": "DiscreteAction",
            "longitudinal": False,
            "lateral": True,
            "actions_per_axis": HIGHWAY_STEERING_ACTIONS,
            "steering_range": HIGHWAY_STEERING_RANGE,
        },
        "policy_frequency": HIGHWAY_POLICY_HZ,
        "simulation_frequency": HIGHWAY_SIMULATION_HZ,
        "vehicles_count": n_vehicles,
        "duration": HIGHWAY_DURATION_S,
        "offscreen_rendering": True,
        "offroad_terminal": offroad_terminal,
    }


def _bench_highway_here(steps: int, seed: int, n_vehicles: int, offroad_terminal: bool) -> dict[str, Any] | None:
    os.environ["SDL_VIDEODRIVER"] = "dummy"
    os.environ["SDL_AUDIODRIVER"] = "dummy"
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    try:
        import gymnasium as gym
        import highway_env  # noqa: F401  (registers the highway-env ids with gymnasium)
    except ImportError:
        return None

    config = highway_config(n_vehicles, offroad_terminal)
    env = gym.make(HIGHWAY_ENV_ID, config=config)
    try:
        applied = env.unwrapped.config
        for key in ("policy_frequency", "simulation_frequency", "vehicles_count", "duration"):
            if applied[key] != config[key]:
                raise RuntimeError(f"highway-env ignored {key}={config[key]!r} (has {applied[key]!r})")
        result = _random_rollout(env, steps, seed)
    finally:
        env.close()
    result.update(
        env=HIGHWAY_ENV_ID,
        scenario=HIGHWAY_ENV_ID,
        preset="-",
        vehicles=n_vehicles,
        seed=seed,
        highway_env_version=getattr(highway_env, "__version__", "?"),
        config=config,
    )
    return result


def bench_highway(
    steps: int, seed: int, *, n_vehicles: int = 20, offroad_terminal: bool = False
) -> dict[str, Any] | None:
    """Steps/s of highway-env at a setting comparable to ours; ``None`` if highway-env is not installed.

    Setting (:func:`highway_config`):

    * ``highway-v0``, not ``highway-fast-v0``: the "fast" variant's speed-ups are a 5 Hz simulation, 20
      vehicles, 3 lanes and *no collision checks between non-ego vehicles*. Frequency and vehicle count are
      set explicitly below anyway, and SUMO fully simulates (and resolves conflicts between) every vehicle,
      so the full-fidelity ``highway-v0`` (4 lanes, all vehicles collision-checked) is the closer match.
    * 10 Hz policy and 10 Hz simulation (one kinematic update per step), ``vehicles_count=20`` (IDM/MOBIL
      traffic), episode limit 100 s = 1000 steps.
    * Action ``DiscreteAction`` with lateral control only and ``actions_per_axis=33``: exactly
      ``Discrete(33)`` evenly spaced steering angles over highway-env's default +-pi/4 rad, speed held
      constant. This matches our 33 steering angles; ``DiscreteMetaAction`` (5 lane-change/speed
      meta-actions through a lane-following controller) would not.
    * ``GrayscaleObservation`` 256 x 100 px (a 4 x 256 x 100 C x W x H uint8 stack, i.e. the pixels of a
      4 x 100 x 256 C x H x W stack), stack of 4, RGB weights (0.2989, 0.5870, 0.1140), pygame offscreen
      rendering with ``SDL_VIDEODRIVER=dummy``.
    * ``offroad_terminal`` is highway-env's default ``False``: random steering leaves the road within about
      a second and then keeps driving beside it, so episodes end only on a crash or the time limit. With
      ``True`` an episode lasts ~10 steps and the figure is dominated by resets.

    Runs in a fresh subprocess, like :func:`bench_ours`.
    """
    return _in_fresh_process(_bench_highway_here, steps, seed, n_vehicles, offroad_terminal)


# --------------------------------------------------------------------------------------------------------
# CLI
# --------------------------------------------------------------------------------------------------------


def _fmt_shape(shape: Any) -> str:
    if isinstance(shape, dict):
        return ",".join(f"{k}:{_fmt_shape(v)}" for k, v in shape.items())
    if isinstance(shape, list | tuple):
        return "x".join(str(d) for d in shape)
    return str(shape)


def _summarise(runs: Sequence[dict[str, Any]]) -> dict[str, float]:
    sps = [r["steps_per_s"] for r in runs]
    return {
        "steps_per_s_median": statistics.median(sps),
        "steps_per_s_min": min(sps),
        "steps_per_s_max": max(sps),
        "us_per_step_median": statistics.median(r["us_per_step"] for r in runs),
        "episodes_median": statistics.median(r["episodes"] for r in runs),
    }


def _print_failure(label: str, exc: BaseException) -> None:
    """One line on stdout (ends the progress line); the child's traceback, if useful, on stderr."""
    print(f"failed: {type(exc).__name__}: {exc}", flush=True)
    remote = exc.__cause__
    if remote is not None and not isinstance(exc, ImportError):
        print(f"{label}: child traceback:{str(remote).rstrip()}", file=sys.stderr, flush=True)


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0] if __doc__ else None)
    p.add_argument("--steps", type=int, default=5000, help="timed steps per measurement (default 5000)")
    p.add_argument("--preset", default="paper", help="our env's preset (default paper)")
    p.add_argument("--vehicles", type=int, default=20, help="vehicles, ours and highway-env (default 20)")
    p.add_argument(
        "--scenarios",
        nargs="*",
        default=["residential", "coastal"],
        help="our scenarios (default residential coastal); give no value to skip our env",
    )
    p.add_argument("--repeats", type=int, default=3, help="measurements per env; median reported (default 3)")
    p.add_argument("--seed", type=int, default=0, help="seed of repeat 0; repeat r uses seed+r (default 0)")
    p.add_argument("--no-highway", action="store_true", help="skip highway-env")
    p.add_argument(
        "--highway-offroad-terminal",
        action="store_true",
        help="end highway-env episodes when the ego leaves the road (default: highway-env's False)",
    )
    p.add_argument("--json", type=str, default=None, metavar="PATH", help="write raw runs + summary here")
    args = p.parse_args(argv)
    if args.steps < 1 or args.repeats < 1:
        p.error("--steps and --repeats must be >= 1")
    return args


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)

    # label -> entry; insertion order is the table order
    entries: dict[str, dict[str, Any]] = {}
    for scenario in args.scenarios:
        entries[f"ours/{scenario}"] = {"kind": "ours", "scenario": scenario, "runs": [], "error": None}
    if not args.no_highway:
        entries[HIGHWAY_ENV_ID] = {"kind": "highway", "runs": [], "error": None}

    for rep in range(args.repeats):
        seed = args.seed + rep
        for label, entry in entries.items():
            if entry["error"] is not None:
                continue
            print(f"[{rep + 1}/{args.repeats}] {label} ...", end=" ", flush=True)
            try:
                if entry["kind"] == "ours":
                    run = bench_ours(entry["scenario"], args.preset, args.steps, args.vehicles, seed)
                else:
                    res = bench_highway(
                        args.steps,
                        seed,
                        n_vehicles=args.vehicles,
                        offroad_terminal=args.highway_offroad_terminal,
                    )
                    if res is None:
                        print("highway-env not installed: skipped")
                        entry["error"] = "highway-env not installed"
                        continue
                    run = res
            except Exception as exc:  # report and carry on with the other envs
                _print_failure(label, exc)
                entry["error"] = f"{type(exc).__name__}: {exc}"
                continue
            entry["runs"].append(run)
            print(f"{run['steps_per_s']:.1f} steps/s ({run['episodes']} episode ends)")

    # table
    header = (
        f"{'env':<20} {'preset':<8} {'veh':>4} {'obs shape':<14} {'steps/s':>9} {'min-max':>17} "
        f"{'us/step':>9} {'eps':>6}"
    )
    print()
    print(f"{args.steps} timed steps after {WARMUP_STEPS} warm-up, {args.repeats} repeat(s), random actions")
    print(header)
    print("-" * len(header))
    for label, entry in entries.items():
        runs = entry["runs"]
        if not runs:
            print(f"{label:<20} n/a: {entry['error']}")
            continue
        s = entry["summary"] = _summarise(runs)
        preset = args.preset if entry["kind"] == "ours" else "-"
        print(
            f"{label:<20} {preset:<8} {args.vehicles:>4} {_fmt_shape(runs[0]['obs_shape']):<14} "
            f"{s['steps_per_s_median']:>9.1f} {s['steps_per_s_min']:>8.1f}-{s['steps_per_s_max']:<8.1f} "
            f"{s['us_per_step_median']:>9.1f} {s['episodes_median']:>6g}"
        )
    if HIGHWAY_ENV_ID in entries and entries[HIGHWAY_ENV_ID]["runs"]:
        print(f"({HIGHWAY_ENV_ID} obs is C x W x H; eps = episode ends in the timed loop, median)")

    # ratios ours / highway-env (medians of this run)
    ratios: dict[str, float] = {}
    hw = entries.get(HIGHWAY_ENV_ID)
    if hw is not None and hw["runs"]:
        hw_median = hw["summary"]["steps_per_s_median"]
        for label, entry in entries.items():
            if entry["kind"] == "ours" and entry["runs"]:
                ratios[label] = entry["summary"]["steps_per_s_median"] / hw_median
        if ratios:
            print()
            for label, ratio in ratios.items():
                print(f"{label} / {HIGHWAY_ENV_ID}: {ratio:.2f}x")

    if args.json:
        payload = {
            "args": vars(args),
            "warmup_steps": WARMUP_STEPS,
            "entries": {
                label: {k: v for k, v in e.items() if k != "kind"} | {"kind": e["kind"]} for label, e in entries.items()
            },
            "ratios_vs_highway": ratios,
        }
        with open(args.json, "w") as f:
            json.dump(payload, f, indent=2, default=str)
        print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
