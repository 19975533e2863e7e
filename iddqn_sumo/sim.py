"""The one module that talks to SUMO (libsumo, or traci for sumo-gui).

:class:`SumoSim` owns start, step, the seeded background traffic's insertion, the ego's placement and an
idempotent close. libsumo holds a single simulation per process and silently replaces a running one when started
again, so this module keeps a process-wide owner and refuses a second live :class:`SumoSim`; parallel envs must
live in subprocesses (``gymnasium.vector.AsyncVectorEnv``).

The ego is a SUMO vehicle placed each step with ``vehicle.moveToXY(..., keepRoute=2)`` at its front bumper, so
background traffic sees it and brakes for it; the ego's motion itself comes from :mod:`.dynamics`.

Faults: every call that reaches SUMO during an episode (step, placing the ego, inserting, reading and holding
vehicles) turns the backend's own ``TraCIException`` / ``FatalTraCIError`` into :class:`~iddqn_sumo.errors.SumoFault`,
after which the simulation is in an unknown state: the env closes it and starts it again (:meth:`SumoSim.restart`).
Programming errors (``TypeError``, ``KeyError``, ...) are not wrapped. :func:`inject_faults` is the test seam: it
makes chosen :meth:`SumoSim.step` calls raise the backend's ``TraCIException`` as libsumo would.
"""

from __future__ import annotations

import contextlib
import functools
import shutil
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from .config import EgoConfig, SimConfig
from .errors import SimulationError, SumoFault
from .geometry import FloatArray, box_corners, sumo_angle_to_yaw

SIGNAL_STREAM = 0x516E
"""Second word of the seed of the signals' start state (a stream apart from the env's draws)."""
EGO_ID = "ego"
EGO_TYPE = "ego_t"
BG_TYPE = "bg_t"
EGO_SPEED_RESOLUTION_MPS = 0.05
"""The ego's speed is passed on to SUMO (for followers' car-following) when it changed by more than this (m/s)."""
BG_LENGTH_M = 4.5
BG_WIDTH_M = 1.8

GUI_ARGS = ("--start", "--quit-on-end")
"""sumo-gui runs at once (no play button to press) and closes with the simulation; ``--delay`` paces it to real
time."""
SHAPE_LAYER = 10
"""Drawing layer of the polygons of :meth:`SumoSim.draw_objects` (above roads and vehicles)."""

_OWNER: SumoSim | None = None
F = TypeVar("F", bound=Callable[..., Any])


class _FaultPlan:
    """Which :meth:`SumoSim.step` calls of this process raise (the fault-injection seam; empty in normal use)."""

    def __init__(self) -> None:
        self.calls = 0
        self.pending: set[int] = set()

    def due(self) -> int:
        """Count one step call; the call's number if it is to fail, else 0."""
        self.calls += 1
        if self.calls in self.pending:
            self.pending.discard(self.calls)
            return self.calls
        return 0


_FAULTS = _FaultPlan()


def inject_faults(calls: Iterable[int]) -> None:
    """Make these :meth:`SumoSim.step` calls raise the backend's ``TraCIException``, as a crashing libsumo does.

    ``calls`` count from now, 1 being the next ``step()`` of any SumoSim in this process (``env.reset`` makes one
    step call, each ``env.step`` one). Replaces any plan still pending. For tests.
    """
    plan = sorted({int(c) for c in calls})
    if plan and plan[0] < 1:
        raise ValueError(f"fault calls count from 1 (the next step call), got {plan[0]}")
    _FAULTS.pending = {_FAULTS.calls + c for c in plan}


def pending_faults() -> int:
    """Injected faults that have not fired yet."""
    return len(_FAULTS.pending)


def _faults_to_sumo_fault(method: F) -> F:
    """Turn the backend's TraCI errors raised inside ``method`` into SumoFault (a one-line reason)."""

    @functools.wraps(method)
    def wrapper(self: SumoSim, *args: Any, **kwargs: Any) -> Any:
        try:
            return method(self, *args, **kwargs)
        except SumoFault:
            raise
        except Exception as e:
            s = self._sumo
            traci_errors = tuple(getattr(s, n) for n in ("TraCIException", "FatalTraCIError") if hasattr(s, n))
            if s is None or not isinstance(e, traci_errors):
                raise
            raise SumoFault(f"SUMO failed in {method.__name__}: {str(e) or type(e).__name__}") from e

    return wrapper  # type: ignore[return-value]


def _backend(gui: bool) -> Any:
    if gui:
        import traci

        return traci
    import libsumo

    return libsumo


class SumoSim:
    """One SUMO simulation of one network.

    ``reset(seed)`` (re)starts the simulation with that SUMO seed; the first call starts SUMO, later ones reload it
    in place (``simulation.load``, a few ms), which clears all vehicles.
    """

    def __init__(self, net_file: Path, cfg: SimConfig, ego: EgoConfig) -> None:
        self.net_file = Path(net_file)
        self.cfg = cfg
        self.ego_cfg = ego
        self._sumo: Any = None
        self._running = False
        self._bg_ids: list[str] = []
        self._routes: set[str] = set()
        self._ego_speed = -1.0
        self._held: set[str] = set()
        self.bg_on_net: list[str] = []
        self.bg_roads: list[str] = []
        self.bg_lane_pos: list[float] = []
        self._n_added = 0
        self._episode = 0
        self._seed = 0
        self._added: dict[str, tuple[str, float, float]] = {}
        """route id, depart position and speed factor of each background vehicle added this episode (for forks)"""

    # ----------------------------------------------------------------------------------------------------------
    # lifecycle

    def _args(self, seed: int) -> list[str]:
        return [
            "-n", str(self.net_file),
            "--step-length", f"{self.cfg.step_length_s}",
            "--time-to-teleport", "-1",
            "--collision.action", "warn",
            "--collision.mingap-factor", "0",
            "--collision.check-junctions", "true",
            "--ignore-route-errors", "true",
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
            "--seed", str(int(seed) % (2**31 - 1)),
            "--save-state.precision", "17",
            "--save-state.rng", "true",
            *(GUI_ARGS + ("--delay", f"{self.cfg.step_length_s * 1000:.0f}") if self.cfg.gui else ()),
            *self.cfg.extra_args,
        ]  # fmt: skip

    def reset(self, seed: int) -> None:
        """Start the simulation (first call) or clear it for a new episode (later calls).

        The first call starts SUMO with ``--seed seed``. Later calls remove every vehicle instead of reloading the
        network (~0.1 ms instead of ~8 ms; with random actions an episode is ~15 steps, so a reload would dominate).
        This keeps episodes reproducible because nothing in our SUMO set-up draws random numbers: background
        drivers have no dawdling (sigma = 0) and no speed deviation, and every departure is explicit; their
        variety comes from the env's seeded generator.
        """
        global _OWNER
        if _OWNER is not None and _OWNER is not self:
            raise SimulationError(
                "libsumo runs one simulation per process and another env already holds it; close() that env "
                "first, or run envs in subprocesses (gymnasium.vector.AsyncVectorEnv)"
            )
        if self._running:
            try:
                self._clear()
            except Exception as e:  # a fault in a running simulation: the caller may restart it
                self.close()
                raise SumoFault(f"SUMO failed while clearing the last episode: {str(e) or type(e).__name__}") from e
        else:
            try:
                self._sumo = _backend(self.cfg.gui)
                binary = "sumo-gui" if self.cfg.gui else "sumo"
                exe = shutil.which(binary) or binary
                self._sumo.start([exe, *self._args(seed)])
                self._seed = int(seed)
                self._running = True
                _OWNER = self
                self._routes = set()
                self._define_types()
            except Exception as e:  # libsumo raises its own TraCIException / FatalTraCIError
                self.close()
                raise SimulationError(f"SUMO failed on {self.net_file}: {e}") from None
        try:
            self._set_signals(seed)
        except Exception as e:
            self.close()
            raise SumoFault(f"SUMO failed while setting the signals: {str(e) or type(e).__name__}") from e
        self._bg_ids = []
        self._held = set()
        self._episode += 1
        self._n_added = 0
        self._added = {}

    def _set_signals(self, seed: int) -> None:
        """Put every traffic light at a point of its cycle drawn from ``seed`` alone (a phase, and how much of it is
        left), so that an episode does not depend on how long the episodes before it ran in this simulation."""
        s = self._sumo
        ids = s.trafficlight.getIDList()
        if not ids:
            return
        rng = np.random.default_rng((int(seed), SIGNAL_STREAM))
        for tl in sorted(ids):
            program = s.trafficlight.getProgram(tl)
            logic = next(g for g in s.trafficlight.getAllProgramLogics(tl) if g.programID == program)
            phases = logic.phases
            k = int(rng.integers(len(phases)))
            s.trafficlight.setPhase(tl, k)
            s.trafficlight.setPhaseDuration(tl, float(rng.uniform(0.0, phases[k].duration)))

    def restart(self, seed: int) -> None:
        """Close the simulation (whatever state a fault left it in) and start it afresh with ``--seed seed``."""
        self.close()
        self.reset(seed)

    def _define_types(self) -> None:
        s = self._sumo
        s.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        s.vehicletype.setLength(EGO_TYPE, self.ego_cfg.length_m)
        s.vehicletype.setWidth(EGO_TYPE, self.ego_cfg.width_m)
        s.vehicletype.setColor(EGO_TYPE, (220, 30, 30, 255))
        s.vehicletype.copy("DEFAULT_VEHTYPE", BG_TYPE)
        s.vehicletype.setLength(BG_TYPE, BG_LENGTH_M)
        s.vehicletype.setWidth(BG_TYPE, BG_WIDTH_M)
        s.vehicletype.setMinGap(BG_TYPE, 2.5)
        s.vehicletype.setSpeedDeviation(BG_TYPE, 0.0)
        s.vehicletype.setImperfection(BG_TYPE, 0.0)

    def _clear(self) -> None:
        s = self._sumo
        for vid in dict.fromkeys((*s.vehicle.getIDList(), *s.simulation.getPendingVehicles())):
            try:
                s.vehicle.unsubscribe(vid)  # a subscription of a removed vehicle makes the next step raise
                s.vehicle.remove(vid)
            except s.TraCIException:  # already gone (e.g. arrived this step)
                pass
        s.simulationStep()

    def close(self) -> None:
        """End the simulation; safe to call any number of times."""
        global _OWNER
        if self._running:
            with contextlib.suppress(Exception):  # already dead: nothing to release
                self._sumo.close()
            self._running = False
        if _OWNER is self:
            _OWNER = None

    @property
    def running(self) -> bool:
        return self._running

    def __del__(self) -> None:  # pragma: no cover - best effort at interpreter exit
        with contextlib.suppress(Exception):
            self.close()

    # ----------------------------------------------------------------------------------------------------------
    # stepping and vehicles

    @_faults_to_sumo_fault
    def step(self) -> None:
        """One SUMO step of ``step_length_s``."""
        n = _FAULTS.due()
        if n:
            raise self._sumo.TraCIException(f"injected fault (SumoSim.step call {n} of this process)")
        self._sumo.simulationStep()

    @_faults_to_sumo_fault
    def add_ego(self, edges: list[str], lane_index: int, pos_m: float) -> None:
        """Insert the ego on its route (it is placed by :meth:`move_ego` before each step)."""
        s = self._sumo
        rid = f"ego_r{self._episode}"
        s.route.add(rid, edges)  # its whole route: SUMO then registers its junction approaches and foes yield
        s.vehicle.add(
            EGO_ID, rid, typeID=EGO_TYPE, depart="now", departLane=str(lane_index),
            departPos=f"{max(pos_m, 0.0):.2f}", departSpeed="0",
        )  # fmt: skip
        s.vehicle.setSpeedMode(EGO_ID, 0)
        s.vehicle.setLaneChangeMode(EGO_ID, 0)
        self._ego_speed = -1.0

    @_faults_to_sumo_fault
    def move_ego(self, x_front: float, y_front: float, sumo_angle_deg: float, speed: float) -> None:
        """Place the ego's front bumper at (x, y) with SUMO heading ``sumo_angle_deg`` (takes effect next step)."""
        s = self._sumo
        s.vehicle.moveToXY(EGO_ID, "", -1, x_front, y_front, sumo_angle_deg, 2)
        if abs(speed - self._ego_speed) > EGO_SPEED_RESOLUTION_MPS:  # what followers see; changes slowly
            s.vehicle.setSpeed(EGO_ID, speed)
            self._ego_speed = speed

    @_faults_to_sumo_fault
    def add_background(self, route_key: str, edges: list[str], depart_pos_m: float, speed_factor: float) -> str:
        """Insert one background vehicle on route ``edges`` (registered once under ``route_key``); returns its id."""
        s = self._sumo
        vid = f"bg{self._episode}_{self._n_added}"
        self._n_added += 1
        rid = f"r_{route_key}"
        if rid not in self._routes:
            s.route.add(rid, edges)
            self._routes.add(rid)
        s.vehicle.add(
            vid, rid, typeID=BG_TYPE, depart="now", departLane="best",
            departPos=f"{depart_pos_m:.2f}", departSpeed="desired",
        )  # fmt: skip
        s.vehicle.setSpeedFactor(vid, speed_factor)
        c = s.constants
        s.vehicle.subscribe(vid, [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED, c.VAR_ROAD_ID, c.VAR_LANEPOSITION])
        self._bg_ids.append(vid)
        self._added[vid] = (rid, depart_pos_m, speed_factor)
        return vid

    def background_count(self) -> int:
        """Background vehicles that are in the network or waiting to be inserted."""
        return len(self._bg_ids)

    @_faults_to_sumo_fault
    def background_states(self) -> FloatArray:
        """(N, 6) = centre x, y, yaw (rad), speed (m/s), length, width of the background vehicles in the network.

        SUMO reports the front bumper; the centre is half a length behind it. Vehicles that have arrived are
        dropped from the list.
        """
        s = self._sumo
        res = s.vehicle.getAllSubscriptionResults()
        pos_k, ang_k, spd_k = s.constants.VAR_POSITION, s.constants.VAR_ANGLE, s.constants.VAR_SPEED
        road_k, lpos_k = s.constants.VAR_ROAD_ID, s.constants.VAR_LANEPOSITION
        alive = []
        rows = []
        self.bg_on_net = []
        self.bg_roads = []
        self.bg_lane_pos = []
        pending: set[str] | None = None
        for vid in self._bg_ids:
            r = res.get(vid)
            if r is None:
                # not inserted yet (keep) or arrived (drop)
                if pending is None:
                    pending = set(s.simulation.getPendingVehicles())
                if vid in pending:
                    alive.append(vid)
                continue
            alive.append(vid)
            x, y = r[pos_k]
            rows.append((x, y, sumo_angle_to_yaw(r[ang_k]), r[spd_k]))
            self.bg_on_net.append(vid)
            self.bg_roads.append(r[road_k])
            self.bg_lane_pos.append(r[lpos_k])
        self._bg_ids = alive
        self._held &= set(alive)
        if not rows:
            return np.zeros((0, 6))
        a = np.asarray(rows, dtype=np.float64)
        half = BG_LENGTH_M / 2
        a[:, 0] -= half * np.cos(a[:, 2])
        a[:, 1] -= half * np.sin(a[:, 2])
        return np.concatenate([a, np.tile([BG_LENGTH_M, BG_WIDTH_M], (len(a), 1))], axis=1)

    @_faults_to_sumo_fault
    def hold(self, vids: set[str]) -> None:
        """Make exactly ``vids`` wait (speed 0, braking within their limits); release the others held before."""
        s = self._sumo
        for vid in self._held - vids:
            with contextlib.suppress(s.TraCIException):
                s.vehicle.setSpeed(vid, -1.0)
        for vid in vids - self._held:
            s.vehicle.setSpeed(vid, 0.0)
        self._held = set(vids)

    @_faults_to_sumo_fault
    def draw_objects(self, groups: dict[str, tuple[FloatArray, tuple[int, int, int, int]]]) -> None:
        """Show Python-side obstacles (parked cars, animals) in SUMO as filled polygons, for sumo-gui.

        ``groups`` maps a kind (the polygon type and id prefix) to boxes (N, 5) (centre x, y, yaw, length, width)
        and an RGBA colour. Polygons of earlier calls that are no longer wanted are removed, the others moved;
        SUMO's own polygon list is the record, so this also holds after a restart or a loaded state. Vehicles do
        not see polygons: this only draws.
        """
        s = self._sumo
        existing = {p for p in s.polygon.getIDList() if p.startswith(tuple(f"{k}_" for k in groups))}
        wanted: dict[str, tuple[str, list[tuple[float, float]], tuple[int, int, int, int]]] = {}
        for kind, (boxes, colour) in groups.items():
            for i, b in enumerate(boxes):
                shape = [(float(x), float(y)) for x, y in box_corners(*b[:5])]
                wanted[f"{kind}_{i}"] = (kind, shape, colour)
        for pid in existing - set(wanted):
            s.polygon.remove(pid)
        for pid, (kind, shape, colour) in wanted.items():
            if pid in existing:
                s.polygon.setShape(pid, shape)
            else:
                s.polygon.add(pid, shape, colour, fill=True, polygonType=kind, layer=SHAPE_LAYER)

    # state forking (true counterfactual rollouts, :meth:`DrivingEnv.snapshot`)
    def save_state(self, path: Path) -> dict[str, Any]:
        """Write SUMO's state to ``path`` and return this object's Python-side state (for :meth:`load_state`).

        SUMO is started with ``--save-state.precision 17`` and ``--save-state.rng`` so that a loaded state continues
        bit-identically (the default of 2 decimals would round every position).
        """
        self._sumo.simulation.saveState(str(path))
        return {
            "pending": list(self._sumo.simulation.getPendingVehicles()),
            "bg_ids": list(self._bg_ids), "held": set(self._held), "bg_on_net": list(self.bg_on_net),
            "bg_roads": list(self.bg_roads), "bg_lane_pos": list(self.bg_lane_pos), "n_added": self._n_added,
            "ego_speed": self._ego_speed, "episode": self._episode,
        }  # fmt: skip

    def load_state(self, path: Path, state: dict[str, Any]) -> None:
        """Go back to a state written by :meth:`save_state`, including what SUMO's state file does not hold.

        ``loadState`` re-creates the vehicles but not their TraCI settings: variable subscriptions, the ego's speed
        and lane-change modes, its persistent ``setSpeed`` and the holds of :meth:`hold` are applied again here.
        Routes added after the save stay known to SUMO, so the route registry is re-read from SUMO. Vehicles that
        were waiting for insertion are not in SUMO's state file; they are added again, in their original order.
        """
        s = self._sumo
        # the state is loaded into the running network, which costs what the state holds, not what the network
        # holds (``simulation.load`` of the whole network cost 10 ms on residential, 1.7 s on a 13 x 7 km town).
        # ``loadState`` alone leaves the lanes it empties marked active, and a vehicle entering such a lane later
        # moves wrongly (measured on SUMO 1.28: it crawls on from the junction); removing every vehicle and running
        # one step first lets SUMO retire those lanes, and the loaded state then sets time, RNG, vehicles and
        # lights back (tests/test_fork.py: restores stay bit-identical, on residential and on a 10 x 6 km grid).
        self._clear()
        s.simulation.loadState(str(path))
        known = set(s.vehicle.getIDList()) | set(s.simulation.getPendingVehicles())
        for vid in state["pending"]:
            if vid not in known and vid in self._added:
                rid, pos, factor = self._added[vid]
                with contextlib.suppress(s.TraCIException):  # loaded but never queued for insertion again
                    s.vehicle.remove(vid)
                s.vehicle.add(
                    vid, rid, typeID=BG_TYPE, depart="now", departLane="best", departPos=f"{pos:.2f}",
                    departSpeed="desired",
                )  # fmt: skip
                s.vehicle.setSpeedFactor(vid, factor)
                known.add(vid)
        self._bg_ids = list(state["bg_ids"])
        self._held = set(state["held"])
        self.bg_on_net = list(state["bg_on_net"])
        self.bg_roads = list(state["bg_roads"])
        self.bg_lane_pos = list(state["bg_lane_pos"])
        self._n_added = int(state["n_added"])
        self._episode = int(state["episode"])
        self._routes = {r for r in s.route.getIDList() if r.startswith("r_")}
        c = s.constants
        for vid in self._bg_ids:
            if vid in known:
                s.vehicle.subscribe(vid, [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED, c.VAR_ROAD_ID, c.VAR_LANEPOSITION])
        if EGO_ID in known:
            s.vehicle.setSpeedMode(EGO_ID, 0)
            s.vehicle.setLaneChangeMode(EGO_ID, 0)
        self._ego_speed = float(state["ego_speed"])
        if EGO_ID in known and self._ego_speed >= 0:
            s.vehicle.setSpeed(EGO_ID, self._ego_speed)
        for vid in self._held:
            if vid in known:
                s.vehicle.setSpeed(vid, 0.0)
