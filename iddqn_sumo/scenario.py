"""Scenarios: a SUMO network turned into what the env needs - drivable area, map rasters and ego routes.

A scenario is named (``residential``, ``coastal``; see :mod:`sumo_scenarios`) or given as a path to any SUMO
``.net.xml`` (for example an OpenStreetMap import with internal lanes, sidewalks, bike lanes and multi-lane roads).

*Drivable area* = every lane that allows passenger cars (or vClass ``custom1``, which marks the parking lanes of our
own networks), internal junction lanes included, plus junction polygons minus walking areas. Sidewalks, bike lanes,
crossings' own lanes and rail are not drivable.

*Ego routes* are random walks over lane-to-lane connections that allow passenger cars, starting on a random
non-internal passenger lane and going on until the requested length; the walk passes through the internal
(junction) lanes, so the route's waypoints are continuous. A network on which no route of at least
:data:`MIN_ROUTE_M` can be found raises :class:`~iddqn_sumo.errors.ScenarioError`.

This module reads networks with sumolib only; it never talks to a running simulation (that is :mod:`.sim`).
"""

from __future__ import annotations

import math
import xml.sax
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from sumo_scenarios import ScenarioSpec

from .errors import ScenarioError
from .feasibility import TurnLimits
from .geometry import FloatArray, MapFrame, polyline_length, resample_polyline
from .maplayers import get_layer
from .routes import EgoRoutes
from .scenario_spec import resolve as resolve
from .scenario_spec import spec_with as spec_with
from .tiles import TiledLayer

MIN_ROUTE_M = 100.0
"""Shortest ego route a network must offer (m)."""
WAYPOINT_SPACING_M = 0.25
"""Spacing of the route's pre-recorded waypoints (m)."""
DRIVABLE_CLASSES = ("passenger", "custom1")
"""vClasses whose lanes count as drivable area; custom1 marks parking lanes."""
PARKED_CAR_LENGTH_M = 4.3
PARKED_CAR_WIDTH_M = 1.8
TRAFFIC_POOL_SIZE = 256
"""Number of distinct background-vehicle routes per scenario."""
TRAFFIC_POOL_SEED = 7919
PARKING_SLOT_M = 6.5
"""Length of one parking slot along a parking lane (m)."""


@dataclass
class LaneGeom:
    """A lane's geometry as the env uses it."""

    id: str
    shape: FloatArray
    width: float
    internal: bool
    passenger: bool
    parking: bool


@dataclass
class Route:
    """An ego route: lane ids and pre-recorded waypoints every :data:`WAYPOINT_SPACING_M` metres."""

    lanes: list[str]
    edges: list[str]
    waypoints: FloatArray
    junctions: list[tuple[str, float, float, str]] = field(default_factory=list)
    """Junctions the route crosses: (node id, or '' where no other traffic can cross, arc length where it enters and
    where it leaves (m), the edge it comes from)."""
    tangents: FloatArray = field(init=False)
    """Unit direction of travel at each waypoint."""

    def __post_init__(self) -> None:
        w = self.waypoints
        t = np.empty_like(w)
        if len(w) >= 3:
            t[1:-1] = w[2:] - w[:-2]
        if len(w) >= 2:
            t[0] = w[1] - w[0]
            t[-1] = w[-1] - w[-2]
        else:
            t[:] = (1.0, 0.0)
        n = np.hypot(t[:, 0], t[:, 1])
        self.tangents = t / np.maximum(n, 1e-12)[:, None]

    @property
    def length_m(self) -> float:
        return (len(self.waypoints) - 1) * WAYPOINT_SPACING_M

    def heading(self, index: int) -> float:
        t = self.tangents[index]
        return math.atan2(t[1], t[0])


def _read_net(path: Path, name: str) -> sumolib.net.Net:
    """The SUMO network of a scenario, internal lanes included; a missing or broken file is one line."""
    if not path.is_file():
        raise ScenarioError(
            f"network file {path} of scenario {name!r} is missing; rebuild it with 'python -m sumo_scenarios build'"
        )
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except (xml.sax.SAXException, ValueError, KeyError, IndexError, AttributeError, TypeError) as e:
        raise ScenarioError(
            f"network file {path} is not a valid SUMO network ({type(e).__name__}: {e}); regenerate it with netconvert"
        ) from None
    if not net.getEdges():  # valid XML of another kind (routes, additionals) reads as an empty network
        raise ScenarioError(f"network file {path} is not a SUMO network (no <edge>; a routes file?); give a .net.xml")
    return net


def _car_lanes(net: sumolib.net.Net) -> dict[str, LaneGeom]:
    """Every lane a car may drive or park on (sidewalks, walking areas and crossings left out), by id."""
    lanes: dict[str, LaneGeom] = {}
    for edge in net.getEdges(withInternal=True):
        func = edge.getFunction()
        if func in ("walkingarea", "crossing"):
            continue
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=np.float64)
            passenger = lane.allows("passenger")
            parking = lane.allows("custom1") and not passenger
            if len(shape) < 2 or not (passenger or parking):
                continue
            lid = lane.getID()
            lanes[lid] = LaneGeom(id=lid, shape=shape[:, :2], width=float(lane.getWidth()), internal=func == "internal",
                                  passenger=passenger, parking=parking)  # fmt: skip
    return lanes


class Scenario:
    """A loaded road network with its rasters and route sampler. Build with :func:`load_scenario`."""

    def __init__(self, spec: ScenarioSpec) -> None:
        self.spec = spec
        path = spec.net_file
        self.net = net = _read_net(path, spec.name)
        self.lanes = _car_lanes(net)
        self.walkingareas = [
            np.asarray(lane.getShape(), dtype=np.float64)[:, :2]
            for edge in net.getEdges(withInternal=True)
            if edge.getFunction() == "walkingarea"
            for lane in edge.getLanes()
            if len(lane.getShape()) >= 3
        ]
        self.junctions = [
            np.asarray(node.getShape(), dtype=np.float64)[:, :2]
            for node in net.getNodes()
            if len(node.getShape()) >= 3 and any(e.allows("passenger") for e in node.getIncoming())
        ]
        self.start_lanes = [
            lid for lid, g in self.lanes.items() if g.passenger and not g.internal and polyline_length(g.shape) >= 20
        ]
        if not self.start_lanes:
            raise ScenarioError(
                f"network {path} has no drivable route: no lane of at least 20 m allows passenger cars; "
                "use a network with roads for cars"
            )
        pts = np.concatenate([g.shape for g in self.lanes.values()])
        pad = 60.0
        self.bounds = (
            float(pts[:, 0].min() - pad),
            float(pts[:, 1].min() - pad),
            float(pts[:, 0].max() + pad),
            float(pts[:, 1].max() + pad),
        )
        self.rasters: dict[str, TiledLayer] = {}
        """Map layers built or mapped so far, by :func:`.tiles.layer_name`."""
        self._offroad: dict[tuple[float, float], TiledLayer] = {}
        self._appearance: dict[float, tuple[np.ndarray | None, np.ndarray | None]] = {}
        self._graph: dict[str, list[tuple[list[str], str, float]]] = {}
        self._lengths: dict[str, float] = {}
        self._lane_edge: dict[str, str] = {}
        self._edge_end: dict[str, tuple[str, float]] = {}
        self._slots: FloatArray | None = None
        self._pools: dict[tuple[float, int], list[tuple[list[str], str, float]]] = {}
        self._lane_s: dict[str, np.ndarray] = {}
        self._ego_routes: dict[TurnLimits, EgoRoutes] = {}

    # ----------------------------------------------------------------------------------------------------------
    # rasters

    def frame(self, res: float) -> MapFrame:
        x0, y0, x1, y1 = self.bounds
        return MapFrame(x0, y1, res, int(math.ceil((x1 - x0) / res)), int(math.ceil((y1 - y0) / res)))

    def layers(self, res: float) -> tuple[MapFrame, np.ndarray, np.ndarray]:
        """(frame, drivable mask, lane-marking mask) of the whole map at ``res`` m/px, uint8 0/255 (new arrays of
        the map's area: for drawing whole maps; the env reads :meth:`layer` tiles)."""
        return self.frame(res), self.layer("drivable", res).full(), self.layer("markings", res).full()

    def layer(self, kind: str, res: float, tolerance_m: float = 0.0) -> TiledLayer:
        """One map layer as tiles around the roads, built on first use (or mapped from the raster cache); see
        :func:`.maplayers.get_layer` for the kinds."""
        return get_layer(self, kind, res, tolerance_m)

    def appearance_layers(self, res: float) -> tuple[np.ndarray | None, np.ndarray | None]:
        """(roadside clutter for the drivable channel, posts for the obstacle channel) at ``res`` m/px, or None
        where the scenario's appearance has none (see :func:`.appearance.appearance_layers`), cached."""
        if res not in self._appearance:
            from .appearance import appearance_layers

            self._appearance[res] = appearance_layers(self, res)
        return self._appearance[res]

    def offroad_mask(self, res: float, tolerance_m: float) -> tuple[MapFrame, TiledLayer]:
        """Drivable mask at ``res`` m/px grown by ``tolerance_m`` (what the off-road test reads), as tiles."""
        return self.frame(res), self.layer("offroad", res, tolerance_m)

    def is_drivable(self, points: FloatArray, res: float, tolerance_m: float = 0.0) -> np.ndarray:
        """For each world point (N, 2): does it lie on the drivable area?"""
        mask = self._offroad.get((res, tolerance_m))
        if mask is None:
            mask = self._offroad[(res, tolerance_m)] = self.offroad_mask(res, tolerance_m)[1]
        return mask.contains(points)

    # ----------------------------------------------------------------------------------------------------------
    # routes

    def next_lanes(self, lane_id: str) -> list[tuple[list[str], str, float]]:
        """Ways on from a lane: (internal lanes passed, next normal lane, length added) per passenger connection."""
        cached = self._graph.get(lane_id)
        if cached is not None:
            return cached
        lane = self.net.getLane(lane_id)
        out = []
        for c in lane.getOutgoing():
            to = c.getToLane()
            if not to.allows("passenger") or c.getDirection() in ("t", "T"):
                continue
            vias: list[str] = []
            via = c.getViaLaneID()
            guard = 0
            while via and guard < 8:
                vias.append(via)
                nxt = [cc for cc in self.net.getLane(via).getOutgoing() if cc.getToLane().getID() == to.getID()]
                via = nxt[0].getViaLaneID() if nxt else ""
                guard += 1
            added = sum(self._lane_length(v) for v in [*vias, to.getID()])
            out.append((vias, to.getID(), added))
        self._graph[lane_id] = out
        return out

    def _lane_length(self, lane_id: str) -> float:
        if lane_id not in self._lengths:
            g = self.lanes.get(lane_id)
            shape = g.shape if g is not None else np.asarray(self.net.getLane(lane_id).getShape())[:, :2]
            self._lengths[lane_id] = polyline_length(shape)
        return self._lengths[lane_id]

    def _walk(
        self, rng: np.random.Generator, length_m: float, attempts: int, ego: EgoRoutes | None = None
    ) -> tuple[float, list[str]]:
        """The longest of up to ``attempts`` random walks (the first that reaches ``length_m``); an ego walk obeys
        the :class:`~.routes.EgoRoutes` rules (only turns the car can take)."""
        best: tuple[float, list[str]] | None = None
        starts = self.start_lanes if ego is None else ego.start_lanes
        for _ in range(attempts if starts else 0):
            lane_id = starts[int(rng.integers(len(starts)))]
            lanes = [lane_id]
            total = self._lane_length(lane_id)
            while total < length_m:
                options = self.next_lanes(lanes[-1])
                if ego is not None:
                    options = ego.options(lanes[-1], options, first=len(lanes) == 1)
                if not options:
                    break
                vias, nxt, added = options[int(rng.integers(len(options)))]
                lanes.extend(vias)
                lanes.append(nxt)
                total += added
            if ego is not None and not ego.accept(lanes):
                continue
            if best is None or total > best[0]:
                best = (total, lanes)
            if total >= length_m:
                break
        if ego is not None and (best is None or best[0] < MIN_ROUTE_M):
            ego.raise_no_route(0.0 if best is None else best[0], MIN_ROUTE_M)
        assert best is not None
        if best[0] < MIN_ROUTE_M:
            raise ScenarioError(
                f"network {self.spec.net_file} has no drivable route: the longest passenger-car route found is "
                f"{best[0]:.0f} m, need at least {MIN_ROUTE_M:.0f} m; use a network with connected roads for cars"
            )
        return best

    def sample_route(
        self, rng: np.random.Generator, length_m: float, attempts: int = 40, limits: TurnLimits | None = None
    ) -> Route:
        """A random ego route of about ``length_m`` metres (the longest of ``attempts`` if none is that long) made
        only of turns a car with ``limits`` can take (the default env config's car where None)."""
        return self._make_route(self._walk(rng, length_m, attempts, self.ego_routes(limits))[1])

    def ego_routes(self, limits: TurnLimits | None = None) -> EgoRoutes:
        """The route rules of this network for a car with ``limits`` (default: the default env config's), cached."""
        limits = limits if limits is not None else TurnLimits.from_config()
        if limits not in self._ego_routes:
            self._ego_routes[limits] = EgoRoutes(self, limits)
        return self._ego_routes[limits]

    def _make_route(self, lanes: list[str]) -> Route:
        pieces = []
        junctions: list[tuple[str, float, float, str]] = []
        s = 0.0
        for k, lid in enumerate(lanes):
            shape = (
                self.lanes[lid].shape
                if lid in self.lanes
                else np.asarray(self.net.getLane(lid).getShape(), dtype=np.float64)[:, :2]
            )
            pieces.append(shape)
            length = self._lane_length(lid)
            internal = self._lane_edge_id(lid) == ""
            before = self._lane_edge_id(lanes[k - 1]) if k > 0 else ""
            if internal and before:
                node = self.net.getLane(lanes[k - 1]).getEdge().getToNode()
                # a node with only two ways in (a bend of a two-way road) has no crossing traffic
                crossing = len(node.getIncoming()) > 2
                junctions.append((node.getID() if crossing else "", s, s + length, before))
            elif internal and junctions and junctions[-1][2] == s:
                node, s_in, _, before_edge = junctions[-1]
                junctions[-1] = (node, s_in, s + length, before_edge)
            s += length
        pts = np.concatenate(pieces)
        wps = resample_polyline(pts, WAYPOINT_SPACING_M)
        return Route(lanes=lanes, edges=self._edges_of(lanes), waypoints=wps, junctions=junctions)

    def _lane_edge_id(self, lane_id: str) -> str:
        """The normal edge of a lane, or '' for an internal (junction) lane."""
        e = self._lane_edge.get(lane_id)
        if e is None:
            edge = self.net.getLane(lane_id).getEdge()
            e = self._lane_edge[lane_id] = "" if edge.getFunction() == "internal" else edge.getID()
        return e

    def edge_end(self, edge_id: str) -> tuple[str, float]:
        """(id of the node an edge ends at, length of its lanes in m), cached."""
        v = self._edge_end.get(edge_id)
        if v is None:
            e = self.net.getEdge(edge_id)
            v = self._edge_end[edge_id] = (e.getToNode().getID(), float(e.getLanes()[0].getLength()))
        return v

    def sample_traffic_route(self, rng: np.random.Generator, length_m: float) -> tuple[list[str], str, float]:
        """A random route for a background vehicle: (edge ids, first lane id, length of the first lane in m)."""
        lanes = self._walk(rng, length_m, attempts=3)[1]
        return self._edges_of(lanes), lanes[0], self._lane_length(lanes[0])

    def _edges_of(self, lanes: list[str]) -> list[str]:
        """The normal edges a lane sequence passes, in order."""
        edges: list[str] = []
        for lid in lanes:
            e = self._lane_edge_id(lid)
            if e and (not edges or edges[-1] != e):
                edges.append(e)
        return edges

    def traffic_pool(self, length_m: float, size: int = TRAFFIC_POOL_SIZE) -> list[tuple[list[str], str, float]]:
        """A fixed pool of background routes (edge ids, first lane, its length), drawn once from TRAFFIC_POOL_SEED.

        Episodes pick routes from the pool with their own generator, so a reset costs no route search; the pool is
        the same in every process, which keeps episodes reproducible.
        """
        key = (length_m, size)
        if key not in self._pools:
            rng = np.random.default_rng(TRAFFIC_POOL_SEED)
            self._pools[key] = [self.sample_traffic_route(rng, length_m) for _ in range(size)]
        return self._pools[key]

    def lane_point(self, lane_id: str, pos_m: float) -> tuple[float, float]:
        """World position ``pos_m`` metres along a lane."""
        shape = self.lanes[lane_id].shape
        s = self._lane_s.get(lane_id)
        if s is None:
            s = self._lane_s[lane_id] = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
        return float(np.interp(pos_m, s, shape[:, 0])), float(np.interp(pos_m, s, shape[:, 1]))

    # ----------------------------------------------------------------------------------------------------------
    # parked cars

    def _parking_slots(self) -> FloatArray:
        """All places a parked car can stand, (N, 3) = x, y, yaw (computed once)."""
        if self._slots is None:
            slots: list[list[float]] = []
            for g in self.lanes.values():
                if not g.parking or g.internal:
                    continue
                length = polyline_length(g.shape)
                n = int((length - 16.0) // PARKING_SLOT_M)
                if n < 1:
                    continue
                wps = resample_polyline(g.shape, 0.5)
                for j in range(n):
                    s = 8.0 + PARKING_SLOT_M * j + PARKING_SLOT_M / 2
                    i = min(int(s / 0.5), len(wps) - 2)
                    d = wps[i + 1] - wps[i]
                    slots.append([wps[i][0], wps[i][1], math.atan2(d[1], d[0])])
            self._slots = np.asarray(slots, dtype=np.float64).reshape(-1, 3)
        return self._slots

    def sample_parked_cars(self, rng: np.random.Generator, density_per_100m: float) -> FloatArray:
        """Boxes (N, 5) = (x, y, yaw, length, width) of parked cars on parking lanes (one slot every 6.5 m)."""
        slots = self._parking_slots()
        if not len(slots):
            return np.zeros((0, 5))
        p = min(1.0, density_per_100m * PARKING_SLOT_M / 100.0)
        taken = rng.random(len(slots)) < p
        s = slots[taken]
        return np.column_stack([s, np.full(len(s), PARKED_CAR_LENGTH_M), np.full(len(s), PARKED_CAR_WIDTH_M)])


@lru_cache(maxsize=4)
def _load_cached(spec: ScenarioSpec, mtime_ns: int) -> Scenario:
    return Scenario(spec)


def load_scenario(scenario: str | Path | ScenarioSpec) -> Scenario:
    """Load (and cache per process) a scenario by name, path or spec."""
    spec = scenario if isinstance(scenario, ScenarioSpec) else resolve(scenario)
    try:
        mtime = spec.net_file.stat().st_mtime_ns
    except FileNotFoundError:
        raise ScenarioError(
            f"network file {spec.net_file} of scenario {spec.name!r} is missing; "
            "rebuild it with 'python -m sumo_scenarios build'"
        ) from None
    return _load_cached(spec, mtime)
