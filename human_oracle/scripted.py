"""A scripted "human" driver: a planned path along the route, obstacle avoidance, and human-like imperfection.

Every human source of the toolkit (this scripted driver, a recording, a person at the keyboard) is a policy with
the same interface, ``act(obs, info) -> int``, returning one of the env's discrete steering actions.

The driver reads what a human sees of the road: the route ahead (``info['route_ahead']``, ego frame), nearby
obstacles (``info['obstacles']``) and the drivable-area channel of the newest raster frame (``obs['image']``).

* **Pure pursuit** (``control = 'pursuit'``; Coulter 1992; the default until 15 Dec 2026): aim at the route point
  ``lookahead_s * speed`` metres ahead of the rear axle, steer ``delta = atan(2 L sin(alpha) / l_d)``. It cuts the
  inside of tight (80-90 degree) junction corners at 32-40 km/h.
* **Search** (``control = 'search'``; issue 16): a short search over the env's actions with the env's bicycle model
  that keeps the car's outline on the drivable area it sees while following the aim path
  (:mod:`human_oracle.search`). Measured better on city nets and worse on mountain (docs/scenarios.md, section 6).
* **Planned turns and avoidance** (``control = 'plan'``, the default; issue 16): pure pursuit, except where a bend
  ahead is tighter than the route sampler's quick check accepts or an obstacle comes near the route: there the driver
  runs the route sampler's own feasibility search from the car's real state on the road map (``road``, e.g.
  ``DrivingEnv.on_road``), with its body and the predicted obstacles checked, and steers the plan
  (:mod:`human_oracle.turns`). Without a road map it steers as 'pursuit'; :meth:`ScriptedDriver.for_env` passes
  the env's own.
* **Avoidance**: the driver predicts every obstacle at constant velocity over ``horizon_s`` and, if one would come
  within the car's corridor, shifts its aim sideways to the smallest lateral offset (from a fixed list) whose
  corridor stays clear and on drivable ground; it returns to the route once clear (``avoid_model = 'offsets'``, the
  default). ``avoid_model = 'closed_loop'`` instead predicts each plan with the driver's own pursuit and the env's
  bicycle model (:mod:`human_oracle.avoid`); measured no better where it counts, so opt-in (docs/scenarios.md, 7).
* **Imperfection**: ``reaction_delay_s`` (acts on what it saw that long ago), Gaussian ``steer_noise_deg`` on the
  angle, both scaled by ``1 - skill``; ``skill = 1`` is the best driver (no delay, no noise). Two more kinds of
  imperfect human (both off by default): ``bias_m`` (biased: it drives a constant lateral offset from the route,
  positive = left) and ``wrong_fraction`` (wrong: that fraction of its actions, drawn from its own generator, is
  deliberately poor - full lock to the side opposite to the one it meant). A *late* human is a takeover option
  (``TakeoverConfig.late_steps``).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from iddqn_sumo.config import EgoConfig, ObsConfig, check
from iddqn_sumo.dynamics import action_to_steer_deg, steer_deg_to_action
from iddqn_sumo.feasibility import OnRoad
from iddqn_sumo.forecast import EnvForecast

from .avoid import Pursuit, choose_target, frenet, half_extent_across, with_origin
from .foresight import Forecast, ForesightPlanner
from .policy import HumanPolicy
from .search import search_steer
from .turns import TurnPlanner

OFFSETS_M = (0.0, 1.2, -1.2, 2.4, -2.4, 3.4, -3.4)
SHIFT_TIME_S = 1.2
RETURN_MARGIN_M = 1.0
"""Extra predicted clearance needed before the driver steers back from an avoidance offset to the route (m)."""
AIM_RATE_MPS = 3.0
"""Fastest sideways motion of the pure-pursuit aim point when the chosen offset changes (m/s)."""
QUICK_CLEAR_M = 1.0
"""Clearance of the route under the linear prediction above which the closed-loop avoidance does not plan (m)."""
PLAN_THREAT_M = 0.5
"""With ``control = 'plan'``: predicted clearance of the route below which the driver plans around obstacles (m)."""
ROAD_MARGIN_M = 0.5
"""Road the avoidance wants beyond each side of the car when it shifts (m)."""
"""Time the car needs to move to a new lateral offset, in the avoidance's prediction (s)."""
"""Lateral aim offsets tried by the avoidance, in order of preference (m, positive = left)."""


NOISE_BODY_MARGIN_M_PER_DEG = 0.1
"""With ``control = 'plan'``, a noisy driver plans with its body grown by this much per degree of steering noise (m)."""


@dataclass(frozen=True)
class DriverConfig:
    """The scripted driver's behaviour."""

    skill: float = 1.0
    """1 = best driver (no delay, no noise); 0 = the full ``reaction_delay_s`` and ``steer_noise_deg`` (1)."""
    reaction_delay_s: float = 0.3
    """Reaction delay at skill 0 (s)."""
    steer_noise_deg: float = 6.0
    """Standard deviation of the steering noise at skill 0 (deg)."""
    control: str = field(default="plan", metadata={"saved_default": "pursuit"})
    """How it steers along its aim path: 'plan' (pure pursuit, with tight turns and obstacles planned by the
    feasibility search on the road map, :mod:`human_oracle.turns`; needs the driver's ``road``, without one it
    steers as 'pursuit'), 'pursuit' (pure pursuit alone; cuts tight junction corners; the default until 15 Dec 2026,
    so a saved config without this key means it) or 'search' (a short search over the actions with the env's
    bicycle model, :mod:`human_oracle.search`). Issue 16, docs/scenarios.md section 7."""
    search_horizon_s: float = field(default=2.4, metadata={"omit_default": True})
    """How far ahead the search predicts each plan (s)."""
    lookahead_s: float = 0.7
    """Pure-pursuit look-ahead as time at the current speed (s)."""
    lookahead_min_m: float = 4.0
    """Shortest look-ahead distance (m)."""
    avoid: bool = True
    """Steer around obstacles predicted to enter the car's corridor."""
    avoid_model: str = field(default="offsets", metadata={"omit_default": True})
    """How it picks its avoidance offset: 'offsets' (a fixed list, each predicted as a linear shift over
    ``SHIFT_TIME_S``) or 'closed_loop' (plans predicted with its own pure pursuit and the env's bicycle model,
    :mod:`human_oracle.avoid`)."""
    horizon_s: float = 3.0
    """How far ahead in time obstacles are predicted by the 'offsets' avoidance and its quick check (s)."""
    plan_horizon_s: float = field(default=3.0, metadata={"omit_default": True})
    """How far ahead the 'closed_loop' avoidance predicts its plans and its quick check looks (s)."""
    margin_m: float = 0.6
    """Clearance kept to obstacles, on top of half the widths (m)."""
    seed: int = 0
    """Seed of the driver's own noise generator (separate from the env's)."""
    bias_m: float = field(default=0.0, metadata={"omit_default": True})
    """Biased human: constant lateral offset of its aim from the route (m, positive = left; 0 = none)."""
    wrong_fraction: float = field(default=0.0, metadata={"omit_default": True})
    """Wrong human: fraction of its actions replaced by full lock to the wrong side (1; 0 = none)."""
    foresight: bool = field(default=False, metadata={"omit_default": True})
    """With ``control = 'plan'``: know how the traffic will move. Where a vehicle is near, a 6 s beam search
    against the simulation's forecast of the vehicles steers (:mod:`human_oracle.foresight`), and the turn planner
    predicts vehicles by that forecast. Needs the driver's ``forecast`` (:meth:`ScriptedDriver.for_env` passes the
    env's); a driver with a reaction delay plans without it. Slower (a fork of the simulation per decision near
    vehicles). Issue 16, docs/scenarios.md section 7."""

    def __post_init__(self) -> None:
        check(0.0 <= self.skill <= 1.0, "driver.skill must lie in [0, 1]")
        check(self.reaction_delay_s >= 0 and self.steer_noise_deg >= 0, "driver delay and noise must be >= 0")
        check(
            self.control in ("search", "pursuit", "plan"),
            f"driver.control={self.control!r}: use 'pursuit', 'plan' or 'search'",
        )
        check(1.2 <= self.search_horizon_s <= 4, "driver.search_horizon_s must lie in [1.2, 4] s")
        check(
            self.avoid_model in ("offsets", "closed_loop"),
            f"driver.avoid_model={self.avoid_model!r}: use 'offsets' or 'closed_loop'",
        )
        check(self.lookahead_s > 0 and self.lookahead_min_m > 0, "driver look-ahead must be > 0")
        check(self.horizon_s > 0 and self.margin_m >= 0, "driver horizon must be > 0 and margin >= 0")
        check(1.0 <= self.plan_horizon_s <= 6.0, "driver.plan_horizon_s must lie in [1, 6] s")
        check(abs(self.bias_m) <= 3.0, "driver.bias_m must lie in [-3, 3] m (a lane is about 3.5 m wide)")
        check(0.0 <= self.wrong_fraction <= 1.0, "driver.wrong_fraction must lie in [0, 1]")
        check(not self.foresight or self.control == "plan", "driver.foresight needs driver.control = 'plan'")


class ScriptedDriver(HumanPolicy):
    """``act(obs, info) -> action``: the scripted human."""

    def __init__(
        self,
        config: DriverConfig | None = None,
        ego: EgoConfig | None = None,
        obs: ObsConfig | None = None,
        step_length_s: float = 0.1,
        road: OnRoad | None = None,
        forecast: Forecast | None = None,
    ) -> None:
        self.cfg = config or DriverConfig()
        self.ego = ego or EgoConfig()
        # road: the map 'plan' plans on (world points -> on the road?, e.g. DrivingEnv.on_road); none: as 'pursuit'
        delay_steps = int(round(self.cfg.reaction_delay_s * (1.0 - self.cfg.skill) / step_length_s))
        margin = NOISE_BODY_MARGIN_M_PER_DEG * self.cfg.steer_noise_deg * (1.0 - self.cfg.skill)
        self._turns = TurnPlanner(self.ego, step_length_s, road, delay_steps, margin) if road is not None else None
        self._foresight = None
        if self.cfg.foresight and self._turns is not None and forecast is not None and delay_steps == 0:
            ego = self.ego
            self._foresight = ForesightPlanner(
                self._turns.limits, self._turns.road, forecast, lambda deg: steer_deg_to_action(deg, ego)
            )
        self.obs_cfg = obs
        self.dt = step_length_s
        self._seen: deque[tuple[dict[str, Any], dict[str, Any]]] = deque(maxlen=delay_steps + 1)
        self._rng = np.random.default_rng(self.cfg.seed)
        self._offset = 0.0
        self._aim = 0.0
        self._pending: tuple[float, float] | None = None
        self._lag = 0
        """How many steps old what the driver acts on now is (its reaction delay; fewer at an episode's start)."""

    @classmethod
    def for_env(cls, config: DriverConfig | None, env: Any) -> ScriptedDriver:
        """The driver for an open :class:`~iddqn_sumo.env.DrivingEnv`: its car, raster, step length, road map
        (what 'plan' plans on) and forecast (what ``foresight`` asks)."""
        c = env.cfg
        return cls(config, ego=c.ego, obs=c.obs, step_length_s=c.sim.step_length_s, road=env.on_road,
                   forecast=EnvForecast(env))  # fmt: skip

    @property
    def foresight_active(self) -> bool:
        """Whether this driver plans with foresight: ``foresight`` asked for, with ``control = 'plan'``, a road map,
        a forecast and no reaction delay."""
        return self._foresight is not None

    def reset(self, seed: int | None = None) -> None:
        """Forget the past (call at every episode start); ``seed`` reseeds the noise."""
        self._seen.clear()
        self._offset = 0.0
        self._aim = 0.0
        self._pending: tuple[float, float] | None = None
        if self._turns is not None:
            self._turns.reset()
        if self._foresight is not None:
            self._foresight.reset()
        if seed is not None:
            self._rng = np.random.default_rng(seed)

    # ----------------------------------------------------------------------------------------------------------

    def act(self, obs: dict[str, np.ndarray], info: dict[str, Any]) -> int:
        """The action this driver takes now."""
        self._seen.append((obs, info))
        obs_d, info_d = self._seen[0]  # what it saw reaction_delay ago
        self._lag = len(self._seen) - 1
        steer = self.steer_deg(obs_d, info_d)
        noise = self.cfg.steer_noise_deg * (1.0 - self.cfg.skill)
        if noise > 0:
            steer += float(self._rng.normal(0.0, noise))
        if self.cfg.wrong_fraction > 0 and self._rng.random() < self.cfg.wrong_fraction:
            steer = -math.copysign(self.ego.max_steer_deg, steer)  # a deliberately poor action: the wrong way
        action = steer_deg_to_action(steer, self.ego)
        if self._turns is not None:
            self._turns.issued(action_to_steer_deg(action, self.ego))
        return action

    def steer_deg(self, obs: dict[str, np.ndarray], info: dict[str, Any]) -> float:
        """The noise-free steering angle for what is seen in (obs, info) (deg)."""
        path = np.asarray(info["route_ahead"], dtype=np.float64)
        speed = float(info.get("speed_kmh", 36.0)) / 3.6
        fs = self._foresight
        if fs is not None and self._turns is not None:
            fs.new_step()
            seen = _seen_obstacles(info) if self.cfg.avoid else np.zeros((0, 8))
            deg = fs.steer_deg(info, seen, self._pursuit_of)
            if deg is not None:
                self._turns.reset()  # a running plan of the turn planner is stale once the beam steered
                return deg
        if self.cfg.avoid and self.cfg.avoid_model == "closed_loop":
            self._offset = self._plan_offset(obs, info, path, speed)
        elif self.cfg.avoid:
            self._offset = self._choose_offset(obs, info, path, speed)
        # move the aim toward the chosen offset at a bounded lateral rate: no bang-bang swerves
        step = AIM_RATE_MPS * self.dt
        self._aim += float(np.clip(self._offset - self._aim, -step, step))
        aim = self._aim + self.cfg.bias_m
        aim_path = _offset_path(path, aim) if aim else path
        if self.cfg.control == "plan" and self._turns is not None:
            obstacles = _seen_obstacles(info)
            if not self.cfg.avoid:
                obstacles = obstacles[:0]
            threat = bool(len(obstacles)) and self._clearance(0.0, obstacles, path, speed) < PLAN_THREAT_M
            tracks = (lambda: fs.pursuit_tracks(info, self._pursuit_of)) if fs is not None else None
            planned = self._turns.steer_deg(path, info, obstacles, threat, self._lag, tracks)
            if planned is not None:
                return planned
        if self.cfg.control in ("pursuit", "plan"):
            return self._pure_pursuit(aim_path, speed)
        drivable = obs["image"][-3] if self.obs_cfg is not None else None
        steer_now = math.radians(float(info.get("steer_deg", 0.0)))
        horizon = self.cfg.search_horizon_s
        pts = with_origin(aim_path)
        return search_steer(pts, speed, steer_now, self.ego, self.dt, horizon, drivable, self.obs_cfg)

    def _pursuit_of(self, info: dict[str, Any]) -> float:
        """Pure pursuit of the route itself (no avoidance) from ``info`` (deg): the ego of a traffic forecast."""
        return self._pure_pursuit(np.asarray(info["route_ahead"], dtype=np.float64), float(info["speed_kmh"]) / 3.6)

    def _pure_pursuit(self, path: np.ndarray, speed: float) -> float:
        lr = self.ego.rear_axle_to_cg_m
        wb = self.ego.wheelbase_m
        ld = max(self.cfg.lookahead_min_m, self.cfg.lookahead_s * speed)
        rel = path - np.array([-lr, 0.0])
        dist = np.hypot(rel[:, 0], rel[:, 1])
        idx = np.nonzero((dist >= ld) & (rel[:, 0] > 0))[0]
        target = rel[idx[0]] if len(idx) else rel[-1]
        alpha = math.atan2(target[1], target[0])
        ld_eff = max(float(np.hypot(*target)), 1e-3)
        return math.degrees(math.atan(2.0 * wb * math.sin(alpha) / ld_eff))

    # ----------------------------------------------------------------------------------------------------------
    # avoidance

    def _choose_offset(self, obs: dict[str, np.ndarray], info: dict[str, Any], path: np.ndarray, speed: float) -> float:
        """The lateral aim offset: the route itself when it is clear; otherwise, among the offsets with road under
        them, a clear one nearest the current offset (commit to a chosen side), else the one with most clearance."""
        obstacles = _seen_obstacles(info)
        # hysteresis: back to the route only with room to spare, so the car does not cut back in front of an obstacle
        need = 0.0 if self._offset == 0.0 else RETURN_MARGIN_M
        if not len(obstacles) or self._clearance(0.0, obstacles, path, speed) >= need:
            return 0.0
        best, best_key = self._offset, None
        for off in OFFSETS_M:
            if off != 0.0 and not self._on_road(obs, path, off):
                continue
            c = self._clearance(off, obstacles, path, speed)
            key = (c >= 0.0, -abs(off - self._offset) if c >= 0.0 else c)
            if best_key is None or key > best_key:
                best, best_key = off, key
        return best

    def _plan_offset(self, obs: dict[str, np.ndarray], info: dict[str, Any], path: np.ndarray, speed: float) -> float:
        """The aim offset of the closed-loop avoidance (:func:`human_oracle.avoid.choose_target`)."""
        obstacles = _seen_obstacles(info)
        c = self.cfg
        idle = self._offset == 0.0 and self._pending is None
        if idle and self._clearance(0.0, obstacles, path, speed, c.plan_horizon_s) >= QUICK_CLEAR_M:
            return 0.0  # nothing comes near the route: no need to plan (most steps)
        p = Pursuit(c.lookahead_s, c.lookahead_min_m, AIM_RATE_MPS, self.dt, c.plan_horizon_s, c.margin_m)
        drivable = obs["image"][-3] if self.obs_cfg is not None else None
        steer = math.radians(float(info.get("steer_deg", 0.0)))
        biased = _offset_path(path, c.bias_m) if c.bias_m else path
        args = (drivable, self.obs_cfg, self.ego, p, RETURN_MARGIN_M, self._pending)
        target, self._pending = choose_target(biased, obstacles, speed, steer, self._aim, self._offset, *args)
        return target

    def _clear(self, offset: float, obstacles: np.ndarray, path: np.ndarray, speed: float) -> bool:
        return self._clearance(offset, obstacles, path, speed) >= 0.0

    def _clearance(
        self, offset: float, obstacles: np.ndarray, path: np.ndarray, speed: float, horizon: float | None = None
    ) -> float:
        """Smallest predicted clearance (m; negative = a collision) when aiming ``offset`` beside the route.

        Would the car, aiming ``offset`` metres beside the route, stay clear of every obstacle?

        Everything is predicted in route coordinates (s along the route, d to its left): the car moves along s
        at its speed while d eases to ``offset`` over ``SHIFT_TIME_S``; vehicles keep their d and move along the
        route at their speed projected on it (they follow their lanes, also through curves); parked cars stand
        still; animals walk straight at constant velocity.
        """
        if not len(obstacles):
            return math.inf
        worst = math.inf
        pts = with_origin(path)
        seg = np.diff(pts, axis=0)
        s_nodes = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
        times = np.arange(0.0, (horizon or self.cfg.horizon_s) + 1e-9, 0.2)
        s0, d0, _ = frenet(np.zeros((1, 2)), pts, s_nodes)
        s_e = s0[0] + speed * times
        d_e = d0[0] + (offset - d0[0]) * np.minimum(1.0, times / SHIFT_TIME_S)
        for ob in obstacles:
            kind = int(ob[7])
            if kind == 3:  # animal: straight line at constant velocity
                xy = ob[None, 0:2] + times[:, None] * ob[None, 3:5]
                s_o, d_o, _ = frenet(xy, pts, s_nodes)
            else:
                s_c, d_c, _ = frenet(ob[None, 0:2], pts, s_nodes)
                k = min(int(np.searchsorted(s_nodes, s_c[0])), len(seg) - 1)
                t = seg[k] / max(float(np.hypot(*seg[k])), 1e-9)
                v_s = float(ob[3] * t[0] + ob[4] * t[1]) if kind == 1 else 0.0
                s_o = s_c[0] + v_s * times
                d_o = np.full_like(times, d_c[0])
                if s_c[0] < s0[0] - 1.0 and abs(d_c[0] - d0[0]) < 2.0:
                    continue  # a vehicle behind us in our lane brakes for us
            reach = (self.ego.length_m + max(ob[5], ob[6])) / 2 + self.cfg.margin_m
            across = (self.ego.width_m + 2 * half_extent_across(ob)) / 2 + self.cfg.margin_m
            gap = np.maximum(np.abs(s_o - s_e) - reach, np.abs(d_o - d_e) - across)
            worst = min(worst, float(gap.min()))
        return worst

    def _on_road(self, obs: dict[str, np.ndarray], path: np.ndarray, offset: float) -> bool:
        """Does the drivable channel of the newest frame show road under both sides of the shifted car?"""
        if offset == 0.0 or self.obs_cfg is None:
            return True
        cfg = self.obs_cfg
        drivable = obs["image"][-3]  # newest frame, channel 0
        p = _offset_path(path, offset)[:12]
        res = cfg.m_per_px
        edge = self.ego.width_m / 2 + ROAD_MARGIN_M
        for lat in (-edge, edge):
            n = np.stack([-np.gradient(p[:, 1]), np.gradient(p[:, 0])], axis=1)
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
            q = p + lat * n
            cols = np.rint(cfg.width_px / 2 - q[:, 1] / res).astype(int)
            rows = np.rint(cfg.ego_row - q[:, 0] / res).astype(int)
            ok = (cols >= 0) & (cols < cfg.width_px) & (rows >= 0) & (rows < cfg.height_px)
            if (drivable[rows[ok], cols[ok]] < 40).any():
                return False
        return True


def _seen_obstacles(info: dict[str, Any]) -> np.ndarray:
    """The occupied rows of ``info['obstacles']`` (ego frame, see :func:`iddqn_sumo.obstacles.ego_table`)."""
    obstacles = np.asarray(info.get("obstacles", np.zeros((0, 8))), dtype=np.float64)
    return obstacles[obstacles[:, 7] > 0] if len(obstacles) else obstacles


def _offset_path(path: np.ndarray, offset: float) -> np.ndarray:
    pts = np.vstack([[0.0, 0.0], path])
    t = np.gradient(pts, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)
    n = np.stack([-t[:, 1], t[:, 0]], axis=1)
    return (pts + offset * n)[1:]
