"""The driving environment (gymnasium): an ego car steering through a SUMO network.

``step`` follows one template: **act** (action -> steering command) -> **simulate** (bicycle model, place the ego
in SUMO, one SUMO step, animals) -> **crash test** -> **observe** (raster + sensors) -> **reward** (named parts) ->
**terminated / truncated** -> **info**.

Spaces
    action: ``Discrete(33)`` - steering -32 ... +32 deg in 2 deg steps (action 16 = straight; positive angles turn
    left, counter-clockwise), i.e. the simulator range [-0.8, 0.8].

    observation: ``Dict(image=Box(uint8, (4*3, H, W)), sensors=Box(float32, (6,)))``; the image stacks 4 frames,
    oldest first, each with the 3 channels of :mod:`.observation`. The sensors on a flat SUMO map are:

    0. ``yaw``  - heading relative to the route direction at the nearest waypoint (rad, in [-pi, pi)); an absolute
       map yaw would be meaningless on another network;
    1. ``pitch`` - road pitch (rad); always 0, SUMO networks here are flat;
    2. ``vx`` - velocity along the car's body axis (m/s);
    3. ``vy`` - lateral velocity of the centre of gravity, to the left (m/s), from the bicycle model's slip angle;
    4. ``speed`` - |v| (m/s);
    5. ``steering`` - current road-wheel angle in simulator units [-0.8, 0.8].

Episodes end as *terminated* on a crash (failure: off-road, a vehicle, a parked car or an animal) or once the
return exceeds ``reward.success_return`` (success), and as *truncated* at ``max_episode_steps`` or at the end of the
route, or when SUMO fails mid-step (``truncation_reason = 'sumo_error'``, the reason in ``info['sumo_error']``;
the simulation is closed and started again, so the next ``reset`` works; a fault during ``reset`` restarts SUMO
and sets the same episode up again). ``info`` holds ``crashed``, ``crash_kind``, ``success``, ``reward_parts``,
``distance_to_route``, ``route_progress_m``, ``intervened`` and ``human_action`` (always False / -1 here:
interventions are the training loop's business), and, for scripted humans, the route ahead and nearby obstacles in
the ego frame (and ``on_road`` is their road map).

Determinism: the same seed and the same actions give identical observations, rewards and infos (SUMO is seeded
from the episode seed, and every random choice of the env comes from a generator seeded the same way).
"""

from __future__ import annotations

import contextlib
import math
import os
import shutil
import tempfile
import weakref
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import dynamics, obstacles, traffic
from .animals import Animals
from .config import EnvConfig, ObsConfig
from .episode import EnvSnapshot, EpisodeState
from .errors import ConfigError, SumoFault
from .feasibility import TurnLimits
from .geometry import world_to_local, wrap_angle
from .observation import LIGHTS, FrameRecord, Rasterizer
from .reward import step_reward
from .scenario import WAYPOINT_SPACING_M, Route, Scenario, load_scenario, spec_with
from .sim import SumoSim

ROUTE_AHEAD_POINTS = 20
"""Number of route points in ``info['route_ahead']``, every ``ROUTE_AHEAD_SPACING_M`` metres."""
ROUTE_AHEAD_SPACING_M = 2.0
START_OFFSET_M = 5.0
GUI_PARKED_RGBA = (150, 90, 200, 255)
GUI_ANIMAL_RGBA = (250, 160, 40, 255)


class DrivingEnv(gym.Env[dict[str, np.ndarray], np.int64]):
    """Steer an ego car along a route through a SUMO network.

    Args:
        scenario: ``"residential"``, ``"coastal"`` or the path of any SUMO ``.net.xml``.
        preset: ``"paper"``, ``"fast"`` or ``"tiny"``; ignored when ``config`` is given.
        config: a full :class:`~iddqn_sumo.config.EnvConfig`.
        render_mode: ``"rgb_array"`` (``render()`` returns the colour view), ``"human"`` (the colour view in a
            pygame window, drawn at every reset and step, paced to ``metadata["render_fps"]``) or None.
        net_file: same as giving a path as ``scenario`` (for the custom gymnasium id).
        n_vehicles: shortcut to override ``config.traffic.n_vehicles``.
        gui: shortcut to run with sumo-gui (needs a display); parked cars and animals are drawn there as polygons.
        animal_rate_per_min: animal crossings started ahead of the ego per minute of driving, instead of the
            scenario's (custom networks get ``sumo_scenarios.CUSTOM_ANIMAL_RATE_PER_MIN``); 0 = none (1/min).
        light_probabilities: probabilities of day, dusk and night per episode, instead of the scenario's
            (normalised; ``(1, 0, 0)`` = always day).
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 10}

    def __init__(
        self,
        scenario: str | Path | None = "residential",
        preset: str = "fast",
        config: EnvConfig | None = None,
        render_mode: str | None = None,
        net_file: str | Path | None = None,
        n_vehicles: int | None = None,
        gui: bool | None = None,
        animal_rate_per_min: float | None = None,
        light_probabilities: tuple[float, float, float] | list[float] | None = None,
    ) -> None:
        super().__init__()
        cfg = config if config is not None else EnvConfig.preset(preset)
        if n_vehicles is not None:
            cfg = replace(cfg, traffic=replace(cfg.traffic, n_vehicles=int(n_vehicles)))
        if gui is not None:
            cfg = replace(cfg, sim=replace(cfg.sim, gui=bool(gui)))
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ConfigError(f"render_mode {render_mode!r} is not supported; use 'human', 'rgb_array' or None")
        self.cfg = cfg
        self.render_mode = render_mode
        self.metadata = {**type(self).metadata, "render_fps": round(1.0 / cfg.sim.step_length_s)}
        self._window: Any = None
        if net_file is None and scenario is None:
            raise ConfigError("iddqn_sumo/Custom-v0 needs net_file=PATH (the path of a SUMO .net.xml)")
        where = Path(net_file) if net_file is not None else scenario
        self.scenario: Scenario = load_scenario(spec_with(where, animal_rate_per_min, light_probabilities))  # type: ignore[arg-type]
        self.rasterizer = Rasterizer(self.scenario, cfg.obs, cfg.light)
        self.sim = SumoSim(self.scenario.spec.net_file, cfg.sim, cfg.ego)
        self.animals = Animals(cfg.animals, self.scenario.spec.animal_rate_per_min)

        self.action_space = spaces.Discrete(cfg.ego.n_actions)
        vmax, smax = cfg.ego.speed_max_kmh / 3.6 + 1.0, cfg.ego.sim_steer_max
        low = np.array([-math.pi, -math.pi / 2, -vmax, -vmax, 0.0, -smax], np.float32)
        high = np.array([math.pi, math.pi / 2, vmax, vmax, vmax, smax], np.float32)
        self.observation_space = spaces.Dict({"image": spaces.Box(0, 255, cfg.obs.shape, np.uint8),
                                              "sensors": spaces.Box(low, high, dtype=np.float32)})  # fmt: skip
        self.ep = EpisodeState.initial(cfg)
        self._fork_dir: Path | None = None
        self._fork_count = 0

    # ----------------------------------------------------------------------------------------------------------
    # gymnasium API

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        super().reset(seed=seed)
        self.ep.episode_seed = int(self.np_random.integers(0, 2**31 - 1))
        try:
            obs, info = self._start_episode()
        except SumoFault as e:  # restart SUMO and set the same episode up again (nothing drawn from SUMO)
            self.sim.restart(self.ep.episode_seed)
            obs, info = self._start_episode()
            info["sumo_error"] = str(e)
        if self.render_mode == "human":
            self.render()
        return obs, info

    def _start_episode(self) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """Set up the episode of ``self.ep.episode_seed`` (all of reset after drawing the seed)."""
        rng = np.random.default_rng(self.ep.episode_seed)
        self.ep.rng = rng
        cfg = self.cfg
        self.sim.reset(self.ep.episode_seed)
        self.ep.route = self.scenario.sample_route(rng, cfg.route_length_m, limits=TurnLimits.from_config(cfg))
        self.ep.route_index = int(START_OFFSET_M / WAYPOINT_SPACING_M)
        i = min(self.ep.route_index, len(self.ep.route.waypoints) - 1)
        x, y = self.ep.route.waypoints[i]
        speed = (cfg.ego.speed_min_kmh + cfg.ego.speed_max_kmh) / 2 / 3.6
        self.ep.ego = dynamics.EgoState(x=float(x), y=float(y), yaw=self.ep.route.heading(i), speed=speed)
        first_lane = self.ep.route.lanes[0]
        self.sim.add_ego(self.ep.route.edges, int(first_lane.rsplit("_", 1)[1]), START_OFFSET_M)
        self._place_ego()
        self.ep.parked = (
            self.scenario.sample_parked_cars(rng, cfg.traffic.parked_car_density_per_100m)
            if cfg.traffic.parked_cars
            else np.zeros((0, 5))
        )
        self._spawn_background(rng, initial=True)
        self.sim.step()
        self.ep.bg = self.sim.background_states()
        self.animals.reset()
        self._gather_obstacles()
        probs = np.asarray(self.scenario.spec.light_probabilities, dtype=np.float64)
        self.ep.light_index = int(rng.choice(3, p=probs / probs.sum())) if cfg.light.enabled else 0
        self.rasterizer.set_light(self.ep.light_index, rng)
        self.ep.steer_buffer.clear()
        self.ep.ret = 0.0
        self.ep.steps = 0
        self.ep.done = False
        frame = self._render_frame()
        self.ep.frames.clear()
        for _ in range(cfg.obs.frames):
            self.ep.frames.append(frame)
        dist = self._update_route_index()
        info = self._info(
            crashed=False,
            crash_kind="",
            success=False,
            parts={"r_pos": 0.0, "r_sm": 0.0, "r_cr": 0.0},
            dist=dist,
        )
        return self._obs(), info

    def step(self, action: Any) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        if self.ep.done or self.ep.ego is None or self.ep.route is None:
            raise RuntimeError("step() called before reset() or after the episode ended; call reset() first")
        cfg = self.cfg
        a = int(action)
        if not self.action_space.contains(a):
            raise ValueError(f"action {action!r} is outside Discrete({cfg.ego.n_actions})")
        # act
        steer_deg = dynamics.action_to_steer_deg(a, cfg.ego)
        self.ep.steer_buffer.append(dynamics.action_to_sim_steer(a, cfg.ego))
        # simulate
        dt = cfg.sim.step_length_s
        self.ep.ego = dynamics.step(self.ep.ego, math.radians(steer_deg), dt, cfg.ego)
        try:
            self._place_ego()
            self.sim.step()
            self.ep.bg = self.sim.background_states()
            self._yield_to_ego()
            self._spawn_background(self.ep.rng, initial=False)
        except SumoFault as e:
            return self._after_fault(e)
        self.animals.step(dt, self.ep.rng, self.ep.route, self.ep.route_index, WAYPOINT_SPACING_M)
        self._gather_obstacles()
        self.ep.steps += 1
        # crash test
        dist = self._update_route_index()
        crash_kind = self._crash_kind()
        crashed = bool(crash_kind)
        # observe
        self.ep.frames.append(self._render_frame())
        # reward
        reward, parts = step_reward(dist, list(self.ep.steer_buffer), crashed, cfg.reward)
        self.ep.ret += reward
        # terminated / truncated
        success = (not crashed) and self.ep.ret > cfg.reward.success_return
        terminated = crashed or success
        reason = ""
        if not terminated:
            if self.ep.steps >= cfg.max_episode_steps:
                reason = "time_limit"
            elif self.ep.route_index >= len(self.ep.route.waypoints) - int(10 / WAYPOINT_SPACING_M):
                reason = "route_end"
        truncated = bool(reason)
        self.ep.done = terminated or truncated
        info = self._info(crashed=crashed, crash_kind=crash_kind, success=success, parts=parts, dist=dist)
        info["truncation_reason"] = reason
        if self.render_mode == "human":
            self.render()
        return self._obs(), float(reward), terminated, truncated, info

    def _after_fault(self, error: SumoFault) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """End the episode as truncated after SUMO failed mid-step, with SUMO restarted for the next reset.

        The observation is a valid one: the ego at its new pose (the bicycle model already moved it), the obstacles
        as last seen, a newly rendered frame; reward 0. ``info['truncation_reason']`` is ``'sumo_error'`` and
        ``info['sumo_error']`` the reason."""
        self.sim.restart(self.ep.episode_seed)
        self.ep.steps += 1
        dist = self._update_route_index()
        self.ep.frames.append(self._render_frame())
        self.ep.done = True
        parts = {"r_pos": 0.0, "r_sm": 0.0, "r_cr": 0.0}
        info = self._info(crashed=False, crash_kind="", success=False, parts=parts, dist=dist)
        info["truncation_reason"] = "sumo_error"
        info["sumo_error"] = str(error)
        return self._obs(), 0.0, False, True, info

    def render(self) -> np.ndarray | None:  # type: ignore[override]
        """``rgb_array``: the colour view (S, S, 3) uint8; ``human``: the same in a pygame window (returns None)."""
        if self.render_mode not in ("rgb_array", "human") or self.ep.ego is None or self.ep.route is None:
            return None
        frame = self._colour_view()
        if self.render_mode == "rgb_array":
            return frame
        if self._window is None:
            from .window import Window

            self._window = Window(f"iddqn-sumo: {self.scenario.spec.name}", self.metadata["render_fps"])
        self._window.show(frame)
        return None

    def _colour_view(self) -> np.ndarray:
        """The heading-up colour view around the ego, with the status text (for render)."""
        assert self.ep.ego is not None
        e = self.ep.ego
        text = (
            f"{self.scenario.spec.name}  {LIGHTS[self.ep.light_index]}  step {self.ep.steps}\n"
            f"speed {e.speed * 3.6:4.1f} km/h  steer {math.degrees(e.steer):+5.1f} deg  return {self.ep.ret:7.1f}"
        )
        radius = self.cfg.obs.render_px * self.cfg.obs.render_m_per_px

        def near(boxes: np.ndarray) -> np.ndarray:
            return boxes[np.hypot(boxes[:, 0] - e.x, boxes[:, 1] - e.y) < radius] if len(boxes) else boxes

        vehicles = self.ep.bg[:, [0, 1, 2, 4, 5]] if len(self.ep.bg) else np.zeros((0, 5))
        boxes = [near(b) for b in (vehicles, self.ep.parked, self.animals.boxes())]
        return self.rasterizer.colour_view(e.x, e.y, e.yaw, self._route_window(-radius, radius), *boxes,
                                           self._ego_box(), text)  # fmt: skip

    def close(self) -> None:
        if self._window is not None:
            self._window.close()
            self._window = None
        self.sim.close()
        if self._fork_dir is not None:
            shutil.rmtree(self._fork_dir, ignore_errors=True)
            self._fork_dir = None
        super().close()

    @property
    def ego(self) -> dynamics.EgoState | None:
        """The ego's dynamic state (None before the first reset)."""
        return self.ep.ego

    @property
    def route(self) -> Route | None:
        """The route of the running episode (None before the first reset)."""
        return self.ep.route

    def traffic(self) -> tuple[list[str], np.ndarray, int]:
        """Ids and world boxes (N, 5: centre x, y, yaw, length, width) of the vehicles on the network now, and the
        route waypoint nearest the ego (what :class:`~iddqn_sumo.forecast.EnvForecast` records)."""
        return list(self.sim.bg_on_net), self.ep.bg[:, [0, 1, 2, 4, 5]], self.ep.route_index

    @property
    def last_frame(self) -> FrameRecord:
        """The clean frame, light, noise index and episode step of the newest observation."""
        ras = self.rasterizer
        return FrameRecord(ras.last_clean, ras.light_index, ras.last_noise_index, self.ep.steps)

    @property
    def frame_shape(self) -> tuple[int, int, int]:
        """Shape of one frame of the observation stack, (channels, height, width)."""
        return (ObsConfig.channels_per_frame, self.cfg.obs.height_px, self.cfg.obs.width_px)

    # ----------------------------------------------------------------------------------------------------------
    # forking (true counterfactual rollouts)

    def snapshot(self) -> EnvSnapshot:
        """Save the whole state of the running episode: SUMO's (``saveState``) and every Python-side piece.

        After :meth:`restore` the env continues bit-identically to one that never forked (same observations,
        rewards and infos for the same actions; tested), whatever was stepped in between.
        """
        if self.ep.ego is None or self.ep.route is None:
            raise RuntimeError("snapshot() needs a running episode; call reset() first")
        if self._fork_dir is None:
            base = "/dev/shm" if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK) else None
            self._fork_dir = Path(tempfile.mkdtemp(prefix="iddqn_fork_", dir=base))
            weakref.finalize(self, shutil.rmtree, self._fork_dir, True)
        self._fork_count += 1
        path = self._fork_dir / f"state_{self._fork_count}.xml"
        sim_state = self.sim.save_state(path)
        ras = self.rasterizer
        others = {"np_random": self.np_random.bit_generator.state, "animals": self.animals.state(),
                  "last_clean": ras.last_clean.copy(), "last_noise_index": ras.last_noise_index,
                  "ras_light": ras.light_index}  # fmt: skip
        return EnvSnapshot(path, sim_state, self.ep.copy(), others)

    def restore(self, snap: EnvSnapshot) -> None:
        """Go back to ``snap`` (from :meth:`snapshot` in this episode); may be called more than once."""
        self.sim.load_state(snap.sumo_state, snap.sim)
        self.ep = snap.episode.copy()
        o = snap.others
        self.np_random.bit_generator.state = o["np_random"]
        self.animals.set_state(o["animals"])
        ras = self.rasterizer
        ras.set_light(o["ras_light"])
        ras.last_clean, ras.last_noise_index = o["last_clean"].copy(), o["last_noise_index"]

    def discard(self, snap: EnvSnapshot) -> None:
        """Delete the state file of a snapshot that will not be restored again."""
        snap.sumo_state.unlink(missing_ok=True)

    @contextlib.contextmanager
    def fork(self) -> Iterator[EnvSnapshot]:
        """``with env.fork(): env.step(...)`` - step freely inside, the env is back where it was afterwards."""
        snap = self.snapshot()
        try:
            yield snap
        finally:
            self.restore(snap)
            self.discard(snap)

    # ----------------------------------------------------------------------------------------------------------
    # pieces of the template

    def _place_ego(self) -> None:
        assert self.ep.ego is not None
        xf, yf = dynamics.front_bumper(self.ep.ego, self.cfg.ego)
        self.sim.move_ego(xf, yf, (90.0 - math.degrees(self.ep.ego.yaw)) % 360.0, self.ep.ego.speed)

    def _spawn_background(self, rng: np.random.Generator, initial: bool) -> None:
        assert self.ep.ego is not None
        traffic.spawn_background(self.sim, self.scenario, self.cfg.traffic, self.ep.ego, rng, initial)

    def _yield_to_ego(self) -> None:
        assert self.ep.ego is not None and self.ep.route is not None
        traffic.yield_to_ego(self.sim, self.scenario, self.ep.route, self.ep.route_index, self.ep.ego)

    def _update_route_index(self) -> float:
        """Move the route index to the nearest waypoint near the previous one; returns the distance to it (m)."""
        assert self.ep.ego is not None and self.ep.route is not None
        wps = self.ep.route.waypoints
        lo = max(0, self.ep.route_index - int(10 / WAYPOINT_SPACING_M))
        hi = min(len(wps), self.ep.route_index + int(40 / WAYPOINT_SPACING_M))
        d2 = (wps[lo:hi, 0] - self.ep.ego.x) ** 2 + (wps[lo:hi, 1] - self.ep.ego.y) ** 2
        k = int(np.argmin(d2))
        self.ep.route_index = lo + k
        return float(math.sqrt(d2[k]))

    def _ego_box(self) -> np.ndarray:
        assert self.ep.ego is not None
        c = self.cfg.ego
        return np.array([self.ep.ego.x, self.ep.ego.y, self.ep.ego.yaw, c.length_m, c.width_m])

    def _gather_obstacles(self) -> None:
        """Collect this step's vehicles, parked cars and animals into one table (used by crash test, raster, info)."""
        st, an = self.ep, self.animals
        assert st.ego is not None
        ab, av = (an.boxes(), an.velocities()) if an.items else (np.zeros((0, 5)), np.zeros((0, 2)))
        st.obstacles = obstacles.gather(st.bg, st.parked, ab, av, st.ego.x, st.ego.y)
        if self.cfg.sim.gui:
            self._draw_in_gui()

    def _draw_in_gui(self) -> None:
        """sumo-gui: the parked cars and animals (Python-side obstacles) as polygons, in the colour view's colours."""
        animals = self.animals.boxes() if self.animals.items else np.zeros((0, 5))
        with contextlib.suppress(SumoFault):  # a broken SUMO is noticed (and restarted) by the next step
            self.sim.draw_objects({"parked": (self.ep.parked, GUI_PARKED_RGBA), "animal": (animals, GUI_ANIMAL_RGBA)})

    def on_road(self, points: np.ndarray) -> np.ndarray:
        """World points (N, 2) on the drivable area the crash test reads? (the road map of human_oracle.turns)"""
        return self.scenario.is_drivable(points, self.cfg.crash.mask_m_per_px, self.cfg.crash.offroad_tolerance_m)

    def _crash_kind(self) -> str:
        """'' if no crash, else 'vehicle', 'parked_car', 'animal' or 'offroad' (in that order of precedence)."""
        return obstacles.crash_kind(self._ego_box(), self.ep.obstacles, self.scenario, self.cfg.crash)

    def _route_window(self, behind_m: float, ahead_m: float) -> np.ndarray:
        assert self.ep.route is not None
        i = self.ep.route_index
        lo = max(0, i + int(behind_m / WAYPOINT_SPACING_M))
        hi = min(len(self.ep.route.waypoints), i + int(ahead_m / WAYPOINT_SPACING_M))
        return self.ep.route.waypoints[lo:hi:4]

    def _render_frame(self) -> np.ndarray:
        assert self.ep.ego is not None
        e = self.ep.ego
        r = self.rasterizer.view_radius_m
        boxes = self.ep.obstacles.boxes[self.ep.obstacles.d2 < r * r]
        return self.rasterizer.frame(e.x, e.y, e.yaw, self._route_window(-r, r), boxes, self.ep.rng)

    def _sensors(self) -> np.ndarray:
        assert self.ep.ego is not None and self.ep.route is not None
        e = self.ep.ego
        c = self.cfg.ego
        heading_err = wrap_angle(e.yaw - self.ep.route.heading(self.ep.route_index))
        steer = math.degrees(e.steer) / c.max_steer_deg * c.sim_steer_max
        return np.array(
            [heading_err, 0.0, e.speed * math.cos(e.slip), e.speed * math.sin(e.slip), e.speed, steer],
            dtype=np.float32,
        )

    def _obs(self) -> dict[str, np.ndarray]:
        return {"image": np.concatenate(list(self.ep.frames), axis=0), "sensors": self._sensors()}

    def _info(
        self, crashed: bool, crash_kind: str, success: bool, parts: dict[str, float], dist: float
    ) -> dict[str, Any]:
        assert self.ep.ego is not None and self.ep.route is not None
        e = self.ep.ego
        step = int(ROUTE_AHEAD_SPACING_M / WAYPOINT_SPACING_M)
        last = len(self.ep.route.waypoints) - 1
        idx = np.minimum(self.ep.route_index + step * np.arange(1, ROUTE_AHEAD_POINTS + 1), last)
        ahead = world_to_local(self.ep.route.waypoints[idx], e.x, e.y, e.yaw).astype(np.float32)
        t = self.ep.route.tangents[self.ep.route_index]
        w = self.ep.route.waypoints[self.ep.route_index]
        lateral = float((e.x - w[0]) * -t[1] + (e.y - w[1]) * t[0])
        return {
            "crashed": crashed,
            "crash_kind": crash_kind,
            "success": success,
            "reward_parts": dict(parts),
            "distance_to_route": dist,
            "route_progress_m": (self.ep.route_index - int(START_OFFSET_M / WAYPOINT_SPACING_M)) * WAYPOINT_SPACING_M,
            "episode_return": self.ep.ret,
            "intervened": False,
            "human_action": -1,
            "truncation_reason": "",
            "step": self.ep.steps,
            "light": LIGHTS[self.ep.light_index],
            "speed_kmh": e.speed * 3.6,
            "steer_deg": math.degrees(e.steer),
            "lateral_error_m": lateral,
            "heading_error_rad": float(wrap_angle(e.yaw - self.ep.route.heading(self.ep.route_index))),
            "ego_pose": np.array([e.x, e.y, e.yaw], np.float64),
            "route_ahead": ahead,
            "obstacles": obstacles.ego_table(self.ep.obstacles, e.x, e.y, e.yaw),
            "episode_seed": self.ep.episode_seed,
        }
