"""The live window, headless (SDL dummy video driver): injected keys -> steering, takeover flag, pacing, HUD PNG.

Steering by hand: rate 60 deg/s and recentring 90 deg/s at 0.1 s per step move the angle 6 deg per step while a key
is held and 9 deg per step back to straight; the action is round((angle + 32) / 2).
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
pygame = pytest.importorskip("pygame")

from human_oracle.live import LiveConfig, LiveHuman  # noqa: E402
from human_oracle.recording import read_recording  # noqa: E402
from human_oracle.takeover import Takeover, TakeoverConfig  # noqa: E402
from iddqn_sumo.config import EnvConfig  # noqa: E402
from iddqn_sumo.schedules import InterventionConfig  # noqa: E402

pytestmark = pytest.mark.sumo


class FakeClock:
    """A clock that only moves when the code sleeps (or the test advances it)."""

    def __init__(self) -> None:
        self.t = 100.0
        self.sleeps: list[float] = []

    def __call__(self) -> float:
        return self.t

    def sleep(self, s: float) -> None:
        self.sleeps.append(s)
        self.t += s


def key(kind: int, k: int) -> None:
    pygame.event.post(pygame.event.Event(kind, key=k, mod=0, unicode="", scancode=0))


@pytest.fixture(scope="module")
def env():
    from iddqn_sumo.env import DrivingEnv

    e = DrivingEnv("residential", config=replace(EnvConfig.tiny(), max_episode_steps=400))
    yield e
    e.close()


def test_keys_steer_smoothly_take_over_and_the_hud_is_saved(env, tmp_path: Path) -> None:
    clock = FakeClock()
    quits: list[int] = []
    human = LiveHuman(env, LiveConfig(view_px=256, panel_px=300), device="keyboard", free=True, clock=clock,
                      sleep=clock.sleep, on_quit=lambda: quits.append(1))  # fmt: skip
    t = Takeover(TakeoverConfig(human="keyboard", mode="free"), InterventionConfig(h_freq=1000, h_steps=100),
                 run_dir=tmp_path, meta={"scenario": "residential", "seed": 0})  # fmt: skip
    obs, info = env.reset(seed=3)
    # per step: the events posted before it
    script = {2: [(pygame.KEYDOWN, pygame.K_SPACE)], 4: [(pygame.KEYDOWN, pygame.K_LEFT)],
              7: [(pygame.KEYUP, pygame.K_LEFT)], 10: [(pygame.KEYDOWN, pygame.K_d)], 11: [(pygame.KEYUP, pygame.K_d)],
              14: [(pygame.KEYDOWN, pygame.K_t)]}  # fmt: skip
    executed, flags = [], []
    for step in range(16):
        for kind, k in script.get(step, []):
            key(kind, k)
        a_human, control = t.act(step, 0, obs, info, human, lambda_h=0.75)
        flags.append(control)
        action = a_human if control else 16
        executed.append(action)
        if step == 5:
            human.screenshot(tmp_path / "hud.png")
        obs, _, term, trunc, info = env.step(action)
        assert not (term or trunc)
    # takeover at step 2 (Space), hand back at step 14 (T)
    assert flags == [False, False] + [True] * 12 + [False, False]
    # angles: 0 0 | held left 6 12 18 | released 9 0 0 | held right -6 | released 0 0 0 ...
    angles = [0, 0, 0, 0, 6, 12, 18, 9, 0, 0, -6, 0, 0, 0]
    assert executed[:14] == [16, 16] + [round((a + 32) / 2) for a in angles[2:]]
    assert executed[14:] == [16, 16]
    assert t.takeovers == 1 and t.human_steps == 12 and quits == []
    # real-time pacing: the 11 steps after the first driven one each waited for the next 0.1 s tick
    assert len(clock.sleeps) == 11 and np.allclose(clock.sleeps, 0.1)
    # the HUD screenshot: view + panel, the red "HUMAN DRIVING" banner, the view not blank
    img = pygame.image.load(str(tmp_path / "hud.png"))
    assert img.get_size() == (256 + 300, 256)
    assert tuple(img.get_at((256 + 5, 5)))[:3] == (190, 40, 40)
    view = pygame.surfarray.array3d(img)[:256]
    assert view.std() > 10
    # the session was recorded at every step (a live person: also when they were only watching)
    t.flush()
    meta, data = read_recording(tmp_path)
    assert meta["device"] == "keyboard" and meta["mode"] == "free"
    assert data["intervened"].tolist() == flags and data["action"][2:14].tolist() == executed[2:14]
    human.close()


def test_pause_waits_and_quit_asks_to_stop(env) -> None:
    clock = FakeClock()
    quits: list[int] = []

    def sleep(s: float) -> None:
        clock.sleep(s)
        if len(clock.sleeps) == 3:
            key(pygame.KEYDOWN, pygame.K_p)  # unpause after three waits

    human = LiveHuman(env, LiveConfig(view_px=128, panel_px=200), clock=clock, sleep=sleep,
                      on_quit=lambda: quits.append(1))  # fmt: skip
    obs, info = env.reset(seed=1)
    key(pygame.KEYDOWN, pygame.K_p)
    human.poll(info, {"in_control": False})
    assert not human.paused and len(clock.sleeps) == 3
    key(pygame.KEYDOWN, pygame.K_ESCAPE)
    human.poll(info, {})
    assert quits == [1] and human.quit_requested
    human.close()


def test_gamepad_axis_and_buttons(env) -> None:
    human = LiveHuman(env, LiveConfig(view_px=128, panel_px=200, realtime=False), device="gamepad",
                      require_gamepad=False)  # fmt: skip
    obs, info = env.reset(seed=2)
    pygame.event.post(pygame.event.Event(pygame.JOYAXISMOTION, axis=0, value=-0.5, joy=0, instance_id=0))
    pygame.event.post(pygame.event.Event(pygame.JOYBUTTONDOWN, button=0, joy=0, instance_id=0))
    angles = []
    for _ in range(4):
        human.poll(info, {})
        angles.append(human.steer_deg)
    # axis -0.5 (half left) -> target +16 deg, reached at 6 deg per step
    assert angles == pytest.approx([6, 12, 16, 16])
    assert human.wants_control(info) and human.act(obs, info) == 24
    pygame.event.post(pygame.event.Event(pygame.JOYAXISMOTION, axis=0, value=0.03, joy=0, instance_id=0))
    human.poll(info, {})
    assert human.steer_deg == pytest.approx(10)  # inside the dead zone: back toward straight
    human.close()


def test_no_gamepad_is_a_clear_error(env) -> None:
    from iddqn_sumo.errors import ConfigError

    if pygame.joystick.get_count() if pygame.joystick.get_init() else 0:
        pytest.skip("a gamepad is connected")
    with pytest.raises(ConfigError, match="no gamepad"):
        LiveHuman(env, device="gamepad")
