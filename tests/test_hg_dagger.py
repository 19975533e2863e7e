"""HG-DAgger's iteration and aggregation on hand-made inputs (pure, no SUMO)."""

from __future__ import annotations

from typing import Any

import numpy as np

from human_oracle.gate import GateConfig, RiskGate
from iddqn_sumo.agents.hg_dagger import HGDAggerConfig, run_iteration, takeover_indices


class Novice:
    def greedy(self, obs: dict[str, Any]) -> int:
        return 20  # always steers left: drifts off the centre line


class Expert:
    def __init__(self) -> None:
        self.calls = 0

    def act(self, obs: dict[str, Any], info: dict[str, Any]) -> int:
        self.calls += 1
        return 10  # steers right, back to the centre

    def reset(self) -> None:
        pass


def test_expert_takes_full_control_when_unsafe_and_only_its_steps_count() -> None:
    """A 1-D toy road: action 20 moves the car 0.4 m left, action 10 0.4 m right; episodes of 40 steps."""
    gate_cfg = GateConfig(min_takeover_steps=2, max_lateral_error_m=1.0, hand_back_lateral_m=0.3, offroad_lateral_m=1.5)
    cfg = HGDAggerConfig(samples_per_iteration=25, max_steps_per_iteration=1_000, gate=gate_cfg)
    log: list[tuple[int, int, int, bool]] = []
    state = {"lat": 0.0, "t": 0}

    def info() -> dict[str, Any]:
        return {"lateral_error_m": state["lat"], "heading_error_rad": 0.0, "speed_kmh": 0.0,
                "obstacles": np.zeros((16, 8), np.float32)}  # fmt: skip

    def step(action: int, a_novice: int, a_expert: int, expert: bool) -> tuple[dict, dict, bool]:
        log.append((action, a_novice, a_expert, expert))
        state["lat"] += 0.4 if action == 20 else -0.4
        state["t"] += 1
        over = state["t"] % 40 == 0
        if over:
            state["lat"] = 0.0
        return {}, info(), over

    gate = RiskGate(cfg.gate)
    stats, _, _ = run_iteration(1, Novice(), Expert(), gate, cfg, {}, info(), step, env_step=100)
    assert stats.expert_steps == 25  # stops exactly at the samples to aggregate
    assert stats.expert_steps + stats.novice_steps == len(log)
    # full control: every expert step executed the expert's action, every novice step the novice's
    assert all(a == (10 if e else 20) for a, _, _, e in log)
    assert all(ae == (10 if e else -1) for _, _, ae, e in log)
    # novice drives 3 steps (0.4, 0.8, 1.2 m), the gate fires at 1.2 m > 1.0 m, the expert steers back for
    # 3 steps (0.8, 0.4, 0.0 m) and hands back once calm (< 0.3 m) after at least 2 steps: cycles of 3 + 3
    assert [e for *_, e in log[:12]] == [False] * 3 + [True] * 3 + [False] * 3 + [True] * 3
    assert stats.takeovers == gate.takeovers == 9
    assert stats.first_env_step == 101 and stats.last_env_step == 100 + len(log)


def test_only_expert_labelled_rows_of_the_iteration_are_aggregated() -> None:
    store = {
        "env_step": np.arange(1, 11),
        "intervened": np.array([1, 1, 0, 0, 1, 0, 1, 1, 0, 1], bool),
    }
    assert takeover_indices(store, 1, 10).tolist() == [0, 1, 4, 6, 7, 9]
    assert takeover_indices(store, 3, 8).tolist() == [4, 6, 7]
