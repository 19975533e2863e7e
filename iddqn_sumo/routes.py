"""The rules an ego route obeys on top of the network's connections: only turns the car can take (issue 16), and
the scenario's held-out split of junction movements (issue 15; :mod:`.route_split`).

:class:`EgoRoutes` is built per scenario and :class:`~.feasibility.TurnLimits` (``Scenario.ego_routes``) and
filters the random walk of :meth:`~.scenario.Scenario.sample_route`:

* a lane is *usable* when the car can follow its own centreline (:func:`~.feasibility.path_feasible`); the walk
  starts only on usable lanes;
* a connection (lane, internal junction lanes, next lane) is *usable* when the car can follow the last
  :data:`APPROACH_M` of the lane, the junction lanes and the first :data:`APPROACH_M` of the next lane, in the
  corridor of the narrowest of them, and the next lane is usable; the walk takes only usable connections.

Where every lane and connection is usable (every built-in network) the walk draws exactly what it drew before the
rules existed. The route policy then drops held-out movements (``'train'``) or keeps only them where offered
(``'held_out'``, whose walks also start only where a held-out movement is the next junction's choice). Background
traffic has brakes, uses every movement and ignores these rules. :meth:`EgoRoutes.usage` says how much of a
network the ego can use (``python -m sumo_scenarios stats``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from .errors import ScenarioError
from .feasibility import TurnLimits, path_feasible
from .geometry import FloatArray, polyline_length
from .route_split import POLICIES, held_out_movements

APPROACH_M = 15.0
"""Length of the lanes before and after a junction that a connection's check includes (m)."""

Option = tuple[list[str], str, float]
"""A way on from a lane: (internal lanes passed, next normal lane, length added in m)."""


@dataclass(frozen=True)
class Usage:
    """How much of a network the ego can use under its turn limits."""

    lane_m: float
    """Length of the driving lanes (non-internal, passenger cars) (m)."""
    usable_lane_m: float
    """Length of the driving lanes the car can follow and reach or leave by a usable connection (m)."""
    turns: int
    """Connections between driving lanes (U-turns excluded) (1)."""
    usable_turns: int
    """Of them, the ones the car can take (1)."""

    @property
    def lane_share(self) -> float:
        return self.usable_lane_m / self.lane_m if self.lane_m > 0 else 0.0

    @property
    def turn_share(self) -> float:
        return self.usable_turns / self.turns if self.turns else 1.0


class Network(Protocol):
    """What :class:`EgoRoutes` reads of a :class:`~.scenario.Scenario`."""

    spec: Any
    net: Any
    lanes: dict[str, Any]
    start_lanes: list[str]

    def next_lanes(self, lane_id: str) -> list[Option]: ...


class EgoRoutes:
    """Feasibility of lanes and connections for one scenario and one car, decided lazily and cached."""

    def __init__(self, scenario: Network, limits: TurnLimits) -> None:
        self.sc = scenario
        self.limits = limits
        self._lane_ok: dict[str, bool] = {}
        self._conn_ok: dict[tuple[str, str], bool] = {}
        self.policy = scenario.spec.route_policy
        if self.policy not in POLICIES:
            raise ScenarioError(f"route_policy {self.policy!r} is not one of {', '.join(POLICIES)}")
        self.held_out = held_out_movements(scenario.net) if self.policy != "uniform" else {}
        starts = [lid for lid in scenario.start_lanes if self.lane_ok(lid)]
        if self.policy == "held_out":
            starts = [lid for lid in starts if self._held_out_options(lid, scenario.next_lanes(lid))]
        self.start_lanes = starts

    def movement(self, lane_id: str, option: Option) -> tuple[str, str]:
        """(edge of ``lane_id``, edge of the option's next lane): the junction movement the option makes."""
        net = self.sc.net
        return net.getLane(lane_id).getEdge().getID(), net.getLane(option[1]).getEdge().getID()

    def _held_out_options(self, lane_id: str, options: list[Option]) -> list[Option]:
        """The usable options of ``lane_id`` that make a held-out movement."""
        return [o for o in options if self.movement(lane_id, o) in self.held_out and self.connection_ok(lane_id, o)]

    def shape(self, lane_id: str) -> FloatArray:
        lanes = self.sc.lanes
        if lane_id in lanes:
            return lanes[lane_id].shape
        return np.asarray(self.sc.net.getLane(lane_id).getShape(), dtype=np.float64)[:, :2]

    def width(self, lane_id: str) -> float:
        return float(self.sc.net.getLane(lane_id).getWidth())

    def lane_ok(self, lane_id: str) -> bool:
        """Can the car follow this lane's own centreline?"""
        ok = self._lane_ok.get(lane_id)
        if ok is None:
            ok = self._lane_ok[lane_id] = path_feasible(
                self.shape(lane_id), self.limits.corridor_m(self.width(lane_id)), self.limits
            )
        return ok

    def connection_ok(self, lane_id: str, option: Option) -> bool:
        """Can the car go from ``lane_id`` through ``option``'s junction lanes onto its next lane?"""
        vias, nxt, _ = option
        key = (lane_id, nxt)
        ok = self._conn_ok.get(key)
        if ok is None:
            path = np.concatenate([_tail(self.shape(lane_id), APPROACH_M), *(self.shape(v) for v in vias),
                                   _head(self.shape(nxt), APPROACH_M)])  # fmt: skip
            width = min(self.width(lid) for lid in [lane_id, *vias, nxt])
            ok = self.lane_ok(nxt) and path_feasible(path, self.limits.corridor_m(width), self.limits)
            self._conn_ok[key] = ok
        return ok

    def options(self, lane_id: str, options: list[Option], first: bool = False) -> list[Option]:
        """The usable ones of ``options`` (the same list object where all are usable, so the draw is unchanged)."""
        usable = [o for o in options if self.connection_ok(lane_id, o)]
        usable = options if len(usable) == len(options) else usable
        if self.policy == "train":
            kept = [o for o in usable if self.movement(lane_id, o) not in self.held_out]
            return usable if len(kept) == len(usable) else kept
        if self.policy == "held_out":
            return self._held_out_choice(lane_id, usable, first)
        return usable

    def _held_out_choice(self, lane_id: str, usable: list[Option], first: bool) -> list[Option]:
        """A held-out walk's ways on: the held-out movement at its first junction; later the held-out turns where
        offered, and not a held-out straight (that would make the route straighter than training's)."""
        held = self._held_out_options(lane_id, usable)
        if first or not held:
            return held or usable
        turns = [o for o in held if self.held_out[self.movement(lane_id, o)] != "s"]
        return turns or [o for o in usable if o not in held] or usable

    def accept(self, lanes: list[str]) -> bool:
        """Is a finished walk a route of this policy? (A held-out route makes at least one held-out movement; one
        that ends before its first junction does not.)"""
        if self.policy != "held_out":
            return True
        normal = [lid for lid in lanes if not lid.startswith(":")]
        return any(self.movement(a, ([], b, 0.0)) in self.held_out for a, b in zip(normal, normal[1:], strict=False))

    def rejected(self) -> bool:
        """Has a lane or connection checked so far been too tight for the car?"""
        return not all(self._lane_ok.values()) or not all(self._conn_ok.values())

    def usage(self) -> Usage:
        """Share of lane length and of turns the car can use (every lane and connection is checked)."""
        sc = self.sc
        driving = [lid for lid, g in sc.lanes.items() if g.passenger and not g.internal]
        turns = usable_turns = 0
        linked: set[str] = set()
        for lid in driving:
            for opt in sc.next_lanes(lid):
                turns += 1
                if self.lane_ok(lid) and self.connection_ok(lid, opt):
                    usable_turns += 1
                    linked.update((lid, opt[1]))
        length = {lid: polyline_length(self.shape(lid)) for lid in driving}
        usable = sum(m for lid, m in length.items() if lid in linked or (self.lane_ok(lid) and lid in self.start_lanes))
        return Usage(float(sum(length.values())), float(usable), turns, usable_turns)

    def raise_no_route(self, longest_m: float, min_m: float) -> None:
        """Raise the one-line error of a walk that found no route of at least ``min_m`` because of these rules
        (too tight turns, or no held-out route); return where the rules removed nothing (the caller's own error)."""
        if self.rejected():
            raise self.no_route_error(longest_m, min_m)
        if self.policy == "held_out" and longest_m < min_m:
            raise ScenarioError(
                f"network {self.sc.spec.net_file} has no held-out route of at least {min_m:.0f} m "
                f"({len(self.held_out)} held-out junction movements, {len(self.start_lanes)} lanes leading to one); "
                "use route_policy 'uniform' for a network without junctions of three or more roads"
            )

    def no_route_error(self, longest_m: float, min_m: float) -> ScenarioError:
        """The one-line error of a network on which the car finds no route long enough."""
        u = self.usage()
        lim = self.limits
        return ScenarioError(
            f"network {self.sc.spec.net_file} has no route the ego car can drive: the longest route of feasible "
            f"turns is {longest_m:.0f} m, need at least {min_m:.0f} m ({u.turns - u.usable_turns} of {u.turns} "
            f"turns and {1 - u.lane_share:.0%} of the lane length are tighter than the car can take at "
            f"{lim.speed_min_kmh:g} km/h with {lim.max_steer_deg:g} deg of steering, turning radius "
            f"{lim.min_radius_m:.1f} m); round the junctions (netconvert --junctions.corner-detail, larger radii)"
        )


def _tail(shape: FloatArray, length_m: float) -> FloatArray:
    """The last ``length_m`` of a polyline."""
    return _head(shape[::-1], length_m)[::-1]


def _head(shape: FloatArray, length_m: float) -> FloatArray:
    """The first ``length_m`` of a polyline."""
    seg = np.hypot(*np.diff(shape, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= length_m:
        return shape
    k = int(np.searchsorted(s, length_m))
    t = (length_m - s[k - 1]) / max(seg[k - 1], 1e-12)
    return np.vstack([shape[:k], shape[k - 1] + t * (shape[k] - shape[k - 1])])
