"""Who drives this step: the takeover controller, its human-budget accounting, and the human source of a run.

The training loop asks one question per env step - ``Takeover.act(step, episode, obs, info, human, lambda_h)`` -
and gets ``(a_human, intervened)``: the human's action (-1 when the human does not drive) and I(s). Three modes:

* ``schedule`` (the paper): the k-th intervention window covers env steps [k h_freq, k h_freq + h_steps) for
  k < H_limit (:func:`iddqn_sumo.schedules.intervention_index`); the human drives inside the windows. A live human
  is offered control when a window opens and may hand back (and take over again) inside it with the takeover key.
* ``risk``: the risk gate (:class:`human_oracle.gate.RiskGate`, the one HG-DAgger uses) takes over when the state
  looks unsafe and hands back when it is calm again, under the same budget of H_limit x h_steps human steps; a
  takeover in progress ends when the budget is spent, and a new episode starts with the agent in control.
* ``free``: the human decides (a live person's takeover key, or a recorded person's I(s)), at any time, under the
  same budget. It needs a human that decides (keyboard, gamepad, or a recording of a person).

Budget accounting (every mode): ``human_steps`` (steps the human drove), ``takeovers`` (handovers from the agent
to the human: a window, a gate takeover or a key press), ``windows`` (schedule mode: windows opened, the run's
``interventions_used``), ``budget`` = H_limit x h_steps and ``budget_left``. The schedule mode never exceeds the
budget by construction (each window lasts at most h_steps); risk and free stop the human at ``budget_left = 0``.
The controller's state (counters, window, gate, whether the human is in control) is saved in checkpoints
(``state_dict``, plain ints/bools/strings), so a resumed run counts a window or a takeover once.

Departures from the paper (also in ``docs/paper-fidelity.md``): the paper has only the schedule; ``risk`` and
``free`` are ours, and so is a live person's option to hand back inside a window. The budget is the paper's
H_limit x h_steps in every mode, so the modes use the same human effort at most.

Every human session is recorded (:mod:`human_oracle.recording`) to ``RUN/human/`` unless ``record`` is false.

Human sources (``human``): ``scripted`` (:class:`~human_oracle.scripted.ScriptedDriver`), ``keyboard`` and
``gamepad`` (:mod:`human_oracle.live`, a window), ``recorded:PATH`` (:class:`~human_oracle.recorded.RecordedHuman`).
Optional methods a human may have, used here when present: ``poll(info, status)`` (called every step before the
decision: a live window reads its keys and draws), ``wants_control(info) -> bool | None`` (None: no opinion),
``offer_control()`` (a schedule window opened), ``current_action()`` (what it would steer now, for the recording
when it is not in control), ``device`` (a name for the recording), ``close()``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from iddqn_sumo.config import check
from iddqn_sumo.rundir import RunDir
from iddqn_sumo.schedules import InterventionConfig, intervention_index

from .gate import GateConfig, RiskGate
from .live import LiveConfig
from .policy import HumanPolicy, as_human

if TYPE_CHECKING:
    from iddqn_sumo.env import DrivingEnv

    from .scripted import DriverConfig
from .recording import RecordingWriter, truncate_recording

TAKEOVER_MODES = ("schedule", "risk", "free")
LIVE_HUMANS = ("keyboard", "gamepad")


@dataclass(frozen=True)
class TakeoverConfig:
    """Which human drives, and when it takes over."""

    human: str = "scripted"
    """'scripted', 'keyboard', 'gamepad' or 'recorded:PATH' (a recording folder or a run folder)."""
    mode: str = "schedule"
    """'schedule' (the paper's windows), 'risk' (the risk gate decides) or 'free' (the human decides)."""
    record: bool = True
    """Save every human session to RUN/human/ (see human_oracle.recording)."""
    record_chunk: int = 1000
    """Recorded steps per chunk file (steps)."""
    gate: GateConfig = field(default_factory=GateConfig)
    """Thresholds of the risk gate (mode 'risk')."""
    live: LiveConfig = field(default_factory=LiveConfig)
    """The live window (keyboard / gamepad)."""
    late_steps: int = field(default=0, metadata={"omit_default": True})
    """Late human (mode 'risk'): takes over only after the gate has wanted it for this many steps (steps; 0 =
    at once). If the state is calm again before (and the gate's minimum has passed), the human never drives."""

    def __post_init__(self) -> None:
        check(
            self.human in ("scripted", *LIVE_HUMANS) or (self.human.startswith("recorded:") and len(self.human) > 9),
            f"human {self.human!r} is unknown; use scripted, keyboard, gamepad or recorded:PATH",
        )
        check(self.mode in TAKEOVER_MODES, f"takeover mode {self.mode!r} is unknown; use schedule, risk or free")
        check(
            not (self.mode == "free" and self.human == "scripted"),
            "takeover mode 'free' needs a human who decides when to take over; use --human keyboard, gamepad or "
            "recorded:PATH, or --takeover schedule / risk",
        )
        check(self.record_chunk >= 1, "takeover.record_chunk must be >= 1")
        check(self.late_steps >= 0, "takeover.late_steps must be >= 0")


def check_human_source(cfg: TakeoverConfig) -> None:
    """Fail before a new run starts if its human cannot be had: a recording that is missing, truncated or corrupted
    (read whole), or no pygame for a live window. Not part of ``__post_init__``: evaluating a finished run must not
    need its human."""
    if cfg.human.startswith("recorded:"):
        from .recording import read_recording

        read_recording(cfg.human.split(":", 1)[1])
    if cfg.human in LIVE_HUMANS:
        import importlib.util

        check(
            importlib.util.find_spec("pygame") is not None,
            "the live window needs pygame; install it with pip install 'iddqn-sumo[human]'",
        )


def make_human(cfg: TakeoverConfig, driver: DriverConfig, env: DrivingEnv) -> HumanPolicy:
    """The human source ``cfg.human`` for ``env`` (a DrivingEnv); ``driver`` is the scripted driver's config."""
    if cfg.human == "scripted":
        from .scripted import ScriptedDriver

        return ScriptedDriver.for_env(driver, env)
    if cfg.human in LIVE_HUMANS:
        from .live import LiveHuman

        return LiveHuman(env, cfg.live, device=cfg.human, free=cfg.mode == "free")
    from .recorded import RecordedHuman

    return RecordedHuman(cfg.human.split(":", 1)[1])


class Takeover:
    """Decides each step whether the human drives, counts the human budget, and records the human session."""

    def __init__(
        self,
        cfg: TakeoverConfig,
        schedule: InterventionConfig,
        enabled: bool = True,
        run_dir: Path | None = None,
        meta: dict[str, Any] | None = None,
    ) -> None:
        """``enabled`` False (e.g. method ddqn): the human never drives. ``run_dir``: where ``human/`` is recorded."""
        self.cfg = cfg
        self.schedule = schedule
        self.enabled = enabled
        self.gate = RiskGate(cfg.gate)
        self.human_steps = 0
        self.takeovers = 0
        self.windows = 0
        self.in_control = False
        self._window = -1
        self._episode = -1
        self._meta = meta or {}
        self.recorder: RecordingWriter | None = None
        self._record_dir = RunDir(run_dir).human if (run_dir is not None and cfg.record and enabled) else None

    # accounting ---------------------------------------------------------------------------------------------------

    @property
    def budget(self) -> int:
        """Most human steps in a run: H_limit x h_steps (steps)."""
        return self.schedule.h_limit * self.schedule.h_steps

    @property
    def budget_left(self) -> int:
        return max(0, self.budget - self.human_steps)

    @property
    def interventions_used(self) -> int:
        """Schedule mode: windows opened (the paper's count); otherwise takeovers."""
        return self.windows if self.cfg.mode == "schedule" else self.takeovers

    def takeover_rate(self, env_steps: int) -> float:
        """Takeovers per 1,000 env steps."""
        return 1000.0 * self.takeovers / env_steps if env_steps > 0 else 0.0

    def metrics(self, env_steps: int) -> dict[str, Any]:
        """The budget columns of one metrics row."""
        return {
            "human_steps_total": self.human_steps,
            "takeovers": self.takeovers,
            "takeover_rate": f"{self.takeover_rate(env_steps):.6f}",
            "human_share": f"{self.human_steps / env_steps if env_steps else 0.0:.6f}",
            "budget_left": self.budget_left,
        }

    def status(self, step: int, lambda_h: float) -> dict[str, Any]:
        """What a live window shows: mode, window, budget, who drives."""
        k = intervention_index(step, self.schedule) if self.cfg.mode == "schedule" else -1
        left_in_window = 0
        if k >= 0:
            start = self.schedule.first_step + k * self.schedule.h_freq
            left_in_window = start + self.schedule.h_steps - step
        return {
            "mode": self.cfg.mode, "step": step, "lambda_h": lambda_h, "window": k,
            "window_steps_left": left_in_window, "windows": self.windows, "h_limit": self.schedule.h_limit,
            "budget_left": self.budget_left, "budget": self.budget, "human_steps": self.human_steps,
            "takeovers": self.takeovers, "in_control": self.in_control, "enabled": self.enabled,
        }  # fmt: skip

    # the decision -------------------------------------------------------------------------------------------------

    def _decide(self, step: int, info: dict[str, Any], human: HumanPolicy) -> bool:
        mode = self.cfg.mode
        if mode == "schedule":
            k = intervention_index(step, self.schedule)
            if k >= 0 and k != self._window:
                self.windows += 1
                human.offer_control()
            self._window = k
            if k < 0:
                return False
            wants = human.wants_control(info)
            return wants is None or bool(wants)
        if mode == "risk":
            control = self.gate.update(info, allowed=self.budget_left > 0)
            if control and self.budget_left <= 0:
                self.gate.active, self.gate.steps_in_control = False, 0
                control = False
            # a late human: the gate has fired, but the human reacts only late_steps later
            return control and (self.in_control or self.gate.steps_in_control >= self.cfg.late_steps)
        return bool(human.wants_control(info)) and self.budget_left > 0

    def act(
        self, step: int, episode: int, obs: dict[str, np.ndarray], info: dict[str, Any], human: Any,
        lambda_h: float = 0.0,
    ) -> tuple[int, bool]:  # fmt: skip
        """``(a_human, intervened)`` for env step ``step`` (the run's counter before the action) of ``episode``;
        ``human``: a :class:`~human_oracle.HumanPolicy` (a plain object is adapted by
        :func:`~human_oracle.as_human`)."""
        human = as_human(human)
        if episode != self._episode:
            if self._episode >= 0 and self.cfg.mode == "risk":
                self.gate.reset()
                self.in_control = False
            self._episode = episode
        human.poll(info, self.status(step, lambda_h))
        if not self.enabled:
            return -1, False
        control = self._decide(step, info, human)
        if control and not self.in_control:
            self.takeovers += 1
            human.reset()
        self.in_control = control
        if control:
            self.human_steps += 1
            a_human = int(human.act(obs, info))
        else:
            a_human = -1
        self._record(step, episode, info, human, a_human, control)
        return a_human, control

    # recording ----------------------------------------------------------------------------------------------------

    def _record(
        self, step: int, episode: int, info: dict[str, Any], human: HumanPolicy, a_human: int, control: bool
    ) -> None:
        if self._record_dir is None:
            return
        current = None if control else human.current_action()
        if not control and current is None:
            return  # a scripted or recorded human is consulted only while it drives
        if self.recorder is None:
            meta = {
                "scenario": "", "seed": 0, "human": self.cfg.human, "mode": self.cfg.mode, "control_hz": 10.0,
                "run": self._record_dir.parent.name, **self._meta,
                "device": str(human.device),
            }  # fmt: skip
            self.recorder = RecordingWriter(self._record_dir, meta, self.cfg.record_chunk)
        action = a_human if control else int(current)  # type: ignore[arg-type]
        self.recorder.add(episode=episode, step=int(info.get("step", 0)), env_step=step, action=action,
                          intervened=control, info=info)  # fmt: skip

    def flush(self) -> None:
        """Write the pending recorded steps (call before a checkpoint)."""
        if self.recorder is not None:
            self.recorder.flush()

    def close(self, human: Any | None = None) -> None:
        self.flush()
        if human is not None:
            as_human(human).close()

    # checkpoints --------------------------------------------------------------------------------------------------

    def state_dict(self) -> dict[str, Any]:
        return {
            "human_steps": int(self.human_steps), "takeovers": int(self.takeovers), "windows": int(self.windows),
            "in_control": bool(self.in_control), "window": int(self._window), "episode": int(self._episode),
            "gate_active": bool(self.gate.active), "gate_steps": int(self.gate.steps_in_control),
            "gate_takeovers": int(self.gate.takeovers), "gate_reason": str(self.gate.last_reason),
        }  # fmt: skip

    def legacy_state(self, trainer_state: dict[str, Any]) -> dict[str, Any]:
        """The state of a checkpoint written before this controller existed (schedule mode, scripted human)."""
        step = int(trainer_state["step"])
        window = intervention_index(step - 1, self.schedule) if step > 0 and self.enabled else -1
        used = int(trainer_state["interventions_used"])
        return {"human_steps": int(trainer_state["human_steps_total"]), "takeovers": used, "windows": used,
                "in_control": window >= 0, "window": window, "episode": -1, "gate_active": False, "gate_steps": 0,
                "gate_takeovers": 0, "gate_reason": ""}  # fmt: skip

    def load_state_dict(self, state: dict[str, Any], step: int) -> None:
        """Restore the counters of a checkpoint taken at env step ``step``; drop recorded steps decided after it."""
        self.human_steps = int(state["human_steps"])
        self.takeovers = int(state["takeovers"])
        self.windows = int(state["windows"])
        self.in_control = bool(state["in_control"])
        self._window = int(state["window"])
        self._episode = int(state["episode"])
        self.gate.active = bool(state["gate_active"])
        self.gate.steps_in_control = int(state["gate_steps"])
        self.gate.takeovers = int(state["gate_takeovers"])
        self.gate.last_reason = str(state["gate_reason"])
        if self._record_dir is not None and self._record_dir.is_dir():
            truncate_recording(self._record_dir, step)


def recording_meta(scenario: str, seed: int, step_length_s: float) -> dict[str, Any]:
    """The run-level metadata of a recording: scenario, seed, control rate (Hz)."""
    return {"scenario": scenario, "seed": int(seed), "control_hz": 1.0 / step_length_s}
