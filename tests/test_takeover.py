"""The takeover controller on hand-made infos: schedule windows, the risk gate, free takeover, budget, resume state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from human_oracle.gate import GateConfig
from human_oracle.recording import read_recording
from human_oracle.takeover import Takeover, TakeoverConfig
from iddqn_sumo.errors import ConfigError
from iddqn_sumo.schedules import InterventionConfig


def info(lat: float = 0.0, head_deg: float = 0.0, step: int = 0) -> dict:
    route = np.column_stack([np.arange(1, 21) * 2.0, np.zeros(20)]).astype(np.float32)
    return {
        "lateral_error_m": lat,
        "heading_error_rad": math.radians(head_deg),
        "speed_kmh": 36.0,
        "steer_deg": 0.0,
        "obstacles": np.zeros((16, 8), np.float32),
        "route_ahead": route,
        "step": step,
    }


class Human:
    """Steers straight (16) and counts resets; ``want`` (None / bool) is its free-takeover wish."""

    def __init__(self, want: bool | None = None) -> None:
        self.resets = 0
        self.acts = 0
        self.want = want

    def act(self, obs: dict, inf: dict) -> int:
        self.acts += 1
        return 16

    def reset(self, seed: int | None = None) -> None:
        self.resets += 1


class Deciding(Human):
    def wants_control(self, inf: dict) -> bool | None:
        return self.want


def test_schedule_mode_follows_the_windows() -> None:
    sched = InterventionConfig(h_freq=10, h_steps=3, h_limit=2)
    t = Takeover(TakeoverConfig(), sched)
    h = Human()
    got = [t.act(s, 0, {}, info(), h)[1] for s in range(30)]
    assert [s for s, c in enumerate(got) if c] == [0, 1, 2, 10, 11, 12]
    assert t.windows == t.takeovers == t.interventions_used == 2
    assert t.human_steps == 6 == t.budget and t.budget_left == 0
    assert h.resets == 2 and h.acts == 6  # a fresh human at each takeover, consulted only while it drives


def test_disabled_controller_never_lets_the_human_drive() -> None:
    t = Takeover(TakeoverConfig(), InterventionConfig(h_freq=10, h_steps=3), enabled=False)
    assert not any(t.act(s, 0, {}, info(), Human())[1] for s in range(30))
    assert t.human_steps == 0


def test_risk_gate_triggers_near_the_edge_not_in_the_centre() -> None:
    gate = GateConfig(min_takeover_steps=2)
    t = Takeover(TakeoverConfig(mode="risk", gate=gate), InterventionConfig(h_freq=100, h_steps=50, h_limit=1))
    h = Human()
    # centred: the agent drives
    assert not any(t.act(s, 0, {}, info(lat=0.1), h)[1] for s in range(5))
    # 1.3 m off the centre line (beyond max_lateral_error_m 1.0): the human takes over
    a, control = t.act(5, 0, {}, info(lat=1.3), h)
    assert control and a == 16 and t.takeovers == 1 and t.gate.last_reason == "lateral"
    # it keeps control for min_takeover_steps and until calm (|lat| < 0.5), then hands back
    assert t.act(6, 0, {}, info(lat=0.2), h)[1]
    assert not t.act(7, 0, {}, info(lat=0.2), h)[1]
    assert t.human_steps == 2


def test_risk_budget_is_never_exceeded() -> None:
    sched = InterventionConfig(h_freq=100, h_steps=7, h_limit=3)  # budget 21 human steps
    t = Takeover(TakeoverConfig(mode="risk", gate=GateConfig(min_takeover_steps=1)), sched)
    rng = np.random.default_rng(0)
    h = Human()
    used = 0
    for s in range(2000):
        _, c = t.act(s, s // 50, {}, info(lat=float(rng.uniform(-2, 2))), h)
        used += c
        assert t.human_steps == used <= 21
    assert used == 21 and t.budget_left == 0
    assert t.takeovers > 1


def test_a_new_episode_ends_a_gate_takeover() -> None:
    t = Takeover(TakeoverConfig(mode="risk", gate=GateConfig(min_takeover_steps=5)), InterventionConfig())
    assert t.act(0, 0, {}, info(lat=1.5), Human())[1]
    assert not t.act(1, 1, {}, info(lat=0.0), Human())[1]


def test_free_mode_needs_a_deciding_human_and_respects_the_budget() -> None:
    with pytest.raises(ConfigError, match="needs a human who decides"):
        TakeoverConfig(mode="free")
    with pytest.raises(ConfigError, match="unknown"):
        TakeoverConfig(human="joystick")
    with pytest.raises(ConfigError, match="unknown"):
        TakeoverConfig(mode="always")
    t = Takeover(TakeoverConfig(human="keyboard", mode="free"), InterventionConfig(h_freq=10, h_steps=2, h_limit=2))
    h = Deciding(want=False)
    wish = [False, True, True, False, True, True, True, False, True, True]
    got = []
    for s, w in enumerate(wish):
        h.want = w
        got.append(t.act(s, 0, {}, info(), h)[1])
    assert got == [False, True, True, False, True, True, False, False, False, False]  # 4 steps of budget
    assert t.takeovers == 2 and t.human_steps == 4


def test_resume_inside_a_window_counts_it_once() -> None:
    sched = InterventionConfig(h_freq=10, h_steps=5, h_limit=3)
    a = Takeover(TakeoverConfig(), sched)
    for s in range(12):
        a.act(s, 0, {}, info(), Human())
    b = Takeover(TakeoverConfig(), sched)
    b.load_state_dict(a.state_dict(), step=12)
    h = Human()
    for s in range(12, 30):
        b.act(s, 1, {}, info(), h)
    assert b.windows == 3 and b.takeovers == 3 and b.human_steps == 15
    assert h.resets == 1  # only the third window is a new takeover


def test_legacy_checkpoint_state() -> None:
    sched = InterventionConfig(h_freq=10, h_steps=5, h_limit=3)
    t = Takeover(TakeoverConfig(), sched)
    t.load_state_dict(t.legacy_state({"step": 12, "interventions_used": 2, "human_steps_total": 7}), step=12)
    for s in range(12, 30):
        t.act(s, 1, {}, info(), Human())
    assert t.windows == 3 and t.human_steps == 7 + 3 + 5


def test_sessions_are_recorded_and_resume_drops_later_rows(tmp_path) -> None:
    sched = InterventionConfig(h_freq=10, h_steps=4, h_limit=2)
    t = Takeover(TakeoverConfig(record_chunk=3), sched, run_dir=tmp_path, meta={"scenario": "x", "seed": 3})
    for s in range(20):
        t.act(s, s // 6, {}, info(lat=0.01 * s, step=s % 6), Human())
    t.flush()
    meta, data = read_recording(tmp_path)
    assert meta["scenario"] == "x" and meta["seed"] == 3 and meta["device"] == "scripted"
    assert data["env_step"].tolist() == [0, 1, 2, 3, 10, 11, 12, 13]
    assert data["episode"].tolist() == [0, 0, 0, 0, 1, 1, 2, 2]
    assert data["step"].tolist() == [0, 1, 2, 3, 4, 5, 0, 1]
    assert (data["action"] == 16).all() and data["intervened"].all()
    np.testing.assert_allclose(data["lateral_error_m"], 0.01 * data["env_step"], rtol=1e-6)
    t2 = Takeover(TakeoverConfig(record_chunk=3), sched, run_dir=tmp_path)
    t2.load_state_dict(t.state_dict(), step=12)  # as if the checkpoint had been at step 12
    assert read_recording(tmp_path)[1]["env_step"].tolist() == [0, 1, 2, 3, 10, 11]
