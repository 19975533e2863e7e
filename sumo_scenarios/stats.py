"""Difficulty of a scenario measured from the scenario alone (its network and its settings), with no learner.

``python -m sumo_scenarios stats [NAME|NET ...]`` prints one row per scenario; :func:`net_stats` is the pure
computation. It reads :class:`LaneData` / :class:`NodeData` records (built from a SUMO network by
:func:`read_net`) and the scenario's settings (:class:`Settings`), so a test can feed it hand-made geometry.

What is measured (driving lanes = non-internal lanes that allow passenger cars):

* ``lane_km`` - total length of driving lanes; ``road_km`` - the same counted once per road (both directions of a
  two-way road are one road);
* curvature along every driving lane, resampled every :data:`STEP_M` m, the radius at a point being
  ``WINDOW_M / |heading change over WINDOW_M|``: the share of lane length with radius below 50 m and 30 m, the
  radius distribution (:data:`RADIUS_BINS`), the 1st percentile of the radius, and the heading change per km;
* junctions by number of roads that meet there (a two-way road counts once); junctions with >= 3 roads per
  road km;
* lane width (length-weighted mean and minimum);
* traffic: background vehicles per driving-lane km (the env keeps ``n_vehicles * traffic_scale`` in the network);
  oncoming and same-direction vehicles per km driven: that density times the mean number of opposite and
  same-direction driving lanes beside the ego's;
* parked cars per driving-lane km (slots every 6.5 m on parking lanes, each taken with the env's probability);
* animals per minute and per km driven (at the mean ego speed);
* side by side in junctions (:mod:`sumo_scenarios.side_by_side`): ``side_by_side_min_m``, the smallest distance
  between the centre lines of two connections of one junction that run beside each other, and
  ``side_by_side_narrow``, how many such pairs come closer than two cars side by side need. Not a difficulty
  measure: a network fault to fix (``docs/networks.md``);
* light: day / dusk / night probabilities, mean raster intensity, mean sensor-noise standard deviation (the
  scenario's extra noise included), and the appearance shift fields.

:data:`MEASURES` lists the difficulty measures and which direction is harder; :func:`harder_or_equal` compares
two rows on them.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

STEP_M = 1.0
"""Resampling step of lane shapes for the curvature (m)."""
WINDOW_M = 6.0
"""Arc length over which the heading change gives the local radius (m)."""
RADIUS_BINS = (15.0, 20.0, 30.0, 50.0, 100.0, 200.0)
"""Upper edges of the radius histogram's bins (m); the last bin is everything straighter."""
MEAN_EGO_SPEED_MPS = 36.0 / 3.6
"""The ego's mean speed (36 km/h, the middle of its 32-40 km/h band), for per-km rates (m/s)."""


@dataclass(frozen=True)
class LaneData:
    """One lane of a network, as the statistics need it."""

    id: str
    edge: str
    """Id of the lane's edge."""
    shape: np.ndarray
    """(N, 2) centreline (m)."""
    width: float
    """Lane width (m)."""
    driving: bool
    """Allows passenger cars and is not internal."""
    parking: bool = False
    """A parking lane (allows only vClass custom1)."""
    same_dir: int = 1
    """Driving lanes of its edge (its own included)."""
    opposite: int = 0
    """Driving lanes of the edge running the other way between the same nodes."""
    parking_slots: int = 0
    """Parking slots on this lane (0 for a driving lane)."""


@dataclass(frozen=True)
class NodeData:
    id: str
    roads: int
    """Roads for cars that meet at it (both directions of a two-way road are one road)."""


@dataclass(frozen=True)
class Settings:
    """What a scenario sets besides its network, with the env defaults the statistics assume."""

    animal_rate_per_min: float
    light_probabilities: tuple[float, float, float]
    n_vehicles: int = 20
    """Background vehicles of the default (paper/fast) config."""
    traffic_scale: float = 1.0
    parked_slot_probability: float = 3.0 * 6.5 / 100.0
    """Probability that a parking slot is taken (the default 3 cars per 100 m, 6.5 m slots)."""
    intensity: tuple[float, float, float] = (1.0, 0.7, 0.45)
    noise_std: tuple[float, float, float] = (0.0, 6.0, 14.0)
    appearance: dict[str, object] = field(default_factory=dict)
    """The scenario's appearance fields that differ from the training default (for the table)."""


def resample(shape: np.ndarray, step: float = STEP_M) -> np.ndarray:
    """Points every ``step`` metres along a polyline (the end point included)."""
    pts = np.asarray(shape, dtype=np.float64)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-9])
    pts = pts[keep]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    if s[-1] <= 0:
        return pts[:1]
    n = max(1, int(math.ceil(s[-1] / step)))
    t = np.linspace(0.0, s[-1], n + 1)
    return np.column_stack([np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])])


def lane_curvature(shape: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(segment lengths, |curvature| per segment in 1/m, total |heading change| in rad) of a lane."""
    p = resample(shape)
    if len(p) < 2:
        return np.zeros(0), np.zeros(0), 0.0
    d = np.diff(p, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    turn = float(np.abs(np.diff(heading)).sum()) if len(heading) > 1 else 0.0
    w = max(1, int(round(WINDOW_M / STEP_M / 2)))
    n = len(heading)
    lo = np.clip(np.arange(n) - w, 0, n - 1)
    hi = np.clip(np.arange(n) + w, 0, n - 1)
    span = np.maximum((hi - lo) * STEP_M, STEP_M)
    kappa = np.abs(heading[hi] - heading[lo]) / span
    kappa[hi == lo] = 0.0
    return seg, kappa, turn


def _radius_distribution(seg: np.ndarray, kappa: np.ndarray) -> tuple[dict[float, float], dict[str, float], float]:
    """Share of length below each of RADIUS_BINS, the histogram of those bins, the 1st percentile radius."""
    radius = np.where(kappa > 1e-9, 1.0 / np.maximum(kappa, 1e-12), np.inf)
    total = float(seg.sum())
    share = {b: float(seg[radius < b].sum() / total) for b in RADIUS_BINS}
    hist, prev = {}, 0.0
    for b in RADIUS_BINS:
        hist[f"<{b:g}"] = round(share[b] - prev, 4)
        prev = share[b]
    hist[f">={RADIUS_BINS[-1]:g}"] = round(1.0 - prev, 4)
    order = np.argsort(radius)
    cum = np.cumsum(seg[order])
    p1 = float(radius[order][min(int(np.searchsorted(cum, 0.01 * total)), len(order) - 1)])
    return share, hist, p1


def net_stats(lanes: Sequence[LaneData], nodes: Sequence[NodeData], settings: Settings) -> dict[str, object]:
    """The difficulty row of one scenario (see the module docstring for the definitions)."""
    driving = [ln for ln in lanes if ln.driving]
    if not driving:
        raise ValueError("the network has no driving lane (no non-internal lane allows passenger cars)")
    segs, kappas, turn, widths, lengths, same, opp = [], [], 0.0, [], [], [], []
    for ln in driving:
        seg, kappa, t = lane_curvature(ln.shape)
        segs.append(seg)
        kappas.append(kappa)
        turn += t
        length = float(seg.sum())
        lengths.append(length)
        widths.append(ln.width)
        same.append(ln.same_dir)
        opp.append(ln.opposite)
    seg = np.concatenate(segs)
    lane_m = float(seg.sum())
    lengths_a = np.asarray(lengths)
    road_m = float(np.sum(lengths_a / (np.asarray(same) + np.asarray(opp))))
    share, hist, p1 = _radius_distribution(seg, np.concatenate(kappas))
    roads = [n.roads for n in nodes]
    by_roads = {k: roads.count(k) for k in sorted(set(roads))}
    j3 = sum(1 for r in roads if r >= 3)
    w = np.asarray(widths)
    density = settings.n_vehicles * settings.traffic_scale / (lane_m / 1000.0)
    slots = sum(ln.parking_slots for ln in lanes if ln.parking)
    probs = np.asarray(settings.light_probabilities, dtype=np.float64)
    probs = probs / probs.sum()
    return {
        "lane_km": round(lane_m / 1000.0, 3),
        "road_km": round(road_m / 1000.0, 3),
        "share_r50": round(share[50.0], 4),
        "share_r30": round(share[30.0], 4),
        "radius_p1_m": round(p1, 1),
        "heading_deg_per_km": round(math.degrees(turn) / (lane_m / 1000.0), 1),
        "radius_hist": hist,
        "junctions_by_roads": by_roads,
        "junctions3": j3,
        "junctions3_per_road_km": round(j3 / (road_m / 1000.0), 3),
        "lane_width_mean_m": round(float((w * lengths_a).sum() / lengths_a.sum()), 3),
        "lane_width_min_m": round(float(w.min()), 3),
        "vehicles_per_lane_km": round(density, 3),
        "oncoming_per_km": round(density * float((np.asarray(opp) * lengths_a).sum() / lengths_a.sum()), 3),
        "same_dir_per_km": round(density * float((np.asarray(same) * lengths_a).sum() / lengths_a.sum()), 3),
        "parked_per_lane_km": round(slots * settings.parked_slot_probability / (lane_m / 1000.0), 3),
        "animals_per_min": round(settings.animal_rate_per_min, 3),
        "animals_per_km": round(settings.animal_rate_per_min / 60.0 / MEAN_EGO_SPEED_MPS * 1000.0, 3),
        "p_day": round(float(probs[0]), 3),
        "p_dusk": round(float(probs[1]), 3),
        "p_night": round(float(probs[2]), 3),
        "mean_intensity": round(float(probs @ np.asarray(settings.intensity)), 3),
        "mean_noise_std": round(float(probs @ np.asarray(settings.noise_std)), 3),
        "appearance": dict(settings.appearance),
    }


MEASURES: dict[str, int] = {
    "share_r50": +1,
    "share_r30": +1,
    "radius_p1_m": -1,
    "heading_deg_per_km": +1,
    "junctions3_per_road_km": +1,
    "lane_width_mean_m": -1,
    "lane_width_min_m": -1,
    "vehicles_per_lane_km": +1,
    "oncoming_per_km": +1,
    "same_dir_per_km": +1,
    "parked_per_lane_km": +1,
    "animals_per_min": +1,
    "p_night": +1,
    "mean_noise_std": +1,
    "mean_intensity": -1,
}
"""The difficulty measures: +1 = a larger value is harder, -1 = a smaller value is harder."""


def harder_or_equal(row: dict[str, object], base: dict[str, object]) -> list[str]:
    """The measures on which ``row`` is easier than ``base`` (empty = at least as hard on every measure)."""
    easier = []
    for key, sign in MEASURES.items():
        a, b = float(row[key]), float(base[key])  # type: ignore[arg-type]
        if sign * (a - b) < -1e-9:
            easier.append(f"{key}: {a:g} vs {b:g}")
    return easier


def outside_range(row: dict[str, object], base: dict[str, object]) -> list[str]:
    """The measures on which ``row`` lies strictly beyond ``base`` in the harder direction."""
    return [k for k, s in MEASURES.items() if s * (float(row[k]) - float(base[k])) > 1e-9]  # type: ignore[arg-type]


# --------------------------------------------------------------------------------------------- from SUMO


def read_net(net_file: str) -> tuple[list[LaneData], list[NodeData]]:
    """Lanes and nodes of a SUMO network (sumolib), in the form :func:`net_stats` reads."""
    import sumolib

    from iddqn_sumo.scenario import PARKING_SLOT_M

    net = sumolib.net.readNet(str(net_file), withInternal=False)
    lanes: list[LaneData] = []
    neighbours: dict[str, set[int]] = {}
    road_of: dict[str, int] = {}
    for edge in net.getEdges(withInternal=False):
        if edge.getFunction() in ("walkingarea", "crossing", "internal"):
            continue
        frm, to = edge.getFromNode(), edge.getToNode()
        drive = [ln for ln in edge.getLanes() if ln.allows("passenger")]
        if drive:
            road = _road_id(edge, road_of)
            neighbours.setdefault(frm.getID(), set()).add(road)
            neighbours.setdefault(to.getID(), set()).add(road)
        back = [e for e in to.getOutgoing() if e.getToNode() == frm and e.getFunction() == ""]
        n_opp = max((sum(1 for ln in e.getLanes() if ln.allows("passenger")) for e in back), default=0)
        for ln in edge.getLanes():
            shape = np.asarray(ln.getShape(), dtype=np.float64)[:, :2]
            parking = ln.allows("custom1") and not ln.allows("passenger")
            slots = int((float(ln.getLength()) - 16.0) // PARKING_SLOT_M) if parking else 0
            lanes.append(
                LaneData(
                    id=ln.getID(), edge=edge.getID(), shape=shape, width=float(ln.getWidth()),
                    driving=ln.allows("passenger"), parking=parking, same_dir=len(drive), opposite=n_opp,
                    parking_slots=max(0, slots),
                )
            )  # fmt: skip
    nodes = [NodeData(nid, len(nb)) for nid, nb in sorted(neighbours.items())]
    return lanes, nodes


def _road_id(edge: object, road_of: dict[str, int]) -> int:
    """The road an edge belongs to: the road of its reverse edge (same end nodes swapped, the same centreline
    backwards, within 1 m) when that one has been seen, else a new road."""
    raw = np.asarray(edge.getRawShape(), dtype=np.float64)[:, :2]  # type: ignore[attr-defined]
    frm, to = edge.getFromNode(), edge.getToNode()  # type: ignore[attr-defined]
    for other in to.getOutgoing():
        if other.getToNode() != frm or other.getID() not in road_of:
            continue
        back = np.asarray(other.getRawShape(), dtype=np.float64)[::-1, :2]
        if len(back) == len(raw) and float(np.abs(back - raw).max()) < 1.0:
            road_of[edge.getID()] = road_of[other.getID()]  # type: ignore[attr-defined]
            return road_of[other.getID()]
    road_of[edge.getID()] = len(set(road_of.values()))  # type: ignore[attr-defined]
    return road_of[edge.getID()]  # type: ignore[attr-defined]


def scenario_settings(spec: object) -> Settings:
    """The settings of a :class:`~sumo_scenarios.ScenarioSpec` with the env's default config."""
    from iddqn_sumo.config import EnvConfig

    cfg = EnvConfig.fast()
    light = getattr(spec, "light_noise_extra", (0.0, 0.0, 0.0))
    noise = tuple(a + b for a, b in zip(cfg.light.noise_std, light, strict=True))
    dim = getattr(spec, "light_intensity_scale", 1.0)
    appearance = getattr(spec, "appearance", None)
    shown = {}
    if appearance is not None:
        from dataclasses import fields

        default = type(appearance)()
        shown = {f.name: getattr(appearance, f.name) for f in fields(appearance)}
        shown = {k: v for k, v in shown.items() if v != getattr(default, k)}
    return Settings(
        animal_rate_per_min=float(spec.animal_rate_per_min),  # type: ignore[attr-defined]
        light_probabilities=tuple(spec.light_probabilities),  # type: ignore[attr-defined]
        n_vehicles=cfg.traffic.n_vehicles,
        traffic_scale=float(getattr(spec, "traffic_scale", 1.0)),
        parked_slot_probability=min(1.0, cfg.traffic.parked_car_density_per_100m * 6.5 / 100.0),
        intensity=tuple(v * dim for v in cfg.light.intensity),  # type: ignore[arg-type]
        noise_std=noise,  # type: ignore[arg-type]
        appearance=shown,
    )


def scenario_stats(scenario: str) -> dict[str, object]:
    """The difficulty row of a scenario name or network path."""
    from iddqn_sumo.scenario import resolve

    spec = resolve(scenario)
    lanes, nodes = read_net(str(spec.net_file))
    row = net_stats(lanes, nodes, scenario_settings(spec))
    from .side_by_side import SIDE_BY_SIDE_MIN_M, side_by_side

    pairs = side_by_side(str(spec.net_file))
    beside = {
        "side_by_side_min_m": pairs[0].gap_m if pairs else None,
        "side_by_side_narrow": sum(p.gap_m < SIDE_BY_SIDE_MIN_M for p in pairs),
    }
    return {"scenario": spec.name, **row, **beside, **usage_stats(spec), **route_stats(spec)}


ROUTE_SAMPLES = 200
"""Ego routes :func:`route_stats` samples (seed 0, the env's default route length)."""


def route_stats(spec: object, n: int = ROUTE_SAMPLES) -> dict[str, object]:
    """What the ego's sampled routes ask of it (the scenario's own route policy; the network measures above
    cannot see a route policy): share of route length with radius below 50 / 30 m, heading change per km, and
    per km passages through junctions where 3+ roads meet and turns (left or right) there."""
    from iddqn_sumo.config import EnvConfig
    from iddqn_sumo.route_split import junction_roads
    from iddqn_sumo.scenario import load_scenario

    sc = load_scenario(spec)  # type: ignore[arg-type]
    rng = np.random.default_rng(0)
    segs, kappas, turn, passages, turns = [], [], 0.0, 0, 0
    for _ in range(n):
        route = sc.sample_route(rng, EnvConfig().route_length_m)
        seg, kappa, t = lane_curvature(route.waypoints)
        segs.append(seg)
        kappas.append(kappa)
        turn += t
        normal = [lid for lid in route.lanes if not lid.startswith(":")]
        for a, b in zip(normal, normal[1:], strict=False):
            lane = sc.net.getLane(a)
            if junction_roads(lane.getEdge().getToNode()) < 3:
                continue
            passages += 1
            turns += next(c.getDirection() for c in lane.getOutgoing() if c.getToLane().getID() == b) in "lrLR"
    seg = np.concatenate(segs)
    km = float(seg.sum()) / 1000.0
    share, _, _ = _radius_distribution(seg, np.concatenate(kappas))
    return {
        "route_share_r50": round(share[50.0], 4),
        "route_share_r30": round(share[30.0], 4),
        "route_heading_deg_per_km": round(math.degrees(turn) / km, 1),
        "route_junctions_per_km": round(passages / km, 3),
        "route_turns_per_km": round(turns / km, 3),
    }


def usage_stats(spec: object) -> dict[str, object]:
    """How much of the network the ego's routes can use: lanes and turns a car without brakes can take at its
    minimum speed with its steering limits (default env config; :mod:`iddqn_sumo.routes`)."""
    from iddqn_sumo.scenario import load_scenario

    u = load_scenario(spec).ego_routes().usage()  # type: ignore[arg-type]
    return {
        "usable_lane_share": round(u.lane_share, 4),
        "usable_turn_share": round(u.turn_share, 4),
        "usable_turns": f"{u.usable_turns}/{u.turns}",
    }


# --------------------------------------------------------------------------------------------- table and CLI

COLUMNS = (
    ("lane_km", "lane km"), ("share_r50", "R<50"), ("share_r30", "R<30"), ("radius_p1_m", "R p1 m"),
    ("heading_deg_per_km", "deg/km"), ("junctions3_per_road_km", "J3+/km"), ("lane_width_mean_m", "width"),
    ("vehicles_per_lane_km", "veh/lkm"), ("oncoming_per_km", "onc/km"), ("same_dir_per_km", "same/km"),
    ("parked_per_lane_km", "park/lkm"), ("animals_per_min", "anim/min"), ("p_night", "P night"),
    ("mean_noise_std", "noise"), ("mean_intensity", "intens."),
)  # fmt: skip


def _side_by_side_text(r: dict[str, object]) -> str:
    from .side_by_side import SIDE_BY_SIDE_MIN_M

    if r["side_by_side_min_m"] is None:
        return "none"
    return f"narrowest {r['side_by_side_min_m']} m, {r['side_by_side_narrow']} pairs under {SIDE_BY_SIDE_MIN_M} m"


def markdown_table(rows: Sequence[dict[str, object]]) -> str:
    """The main measures of several rows as a Markdown table."""
    head = "| scenario | " + " | ".join(label for _, label in COLUMNS) + " |"
    sep = "|---" * (len(COLUMNS) + 1) + "|"
    body = []
    for r in rows:
        cells = []
        for key, _ in COLUMNS:
            v = float(r[key])  # type: ignore[arg-type]
            cells.append(f"{v:.0%}" if key.startswith("share") else f"{v:g}")
        body.append(f"| {r['scenario']} | " + " | ".join(cells) + " |")
    extra = []
    for r in rows:
        extra.append(
            f"- {r['scenario']}: junctions by roads {r['junctions_by_roads']}; radius distribution {r['radius_hist']}; "
            f"light day/dusk/night {r['p_day']}/{r['p_dusk']}/{r['p_night']}; road km {r['road_km']}; "
            f"narrowest lane {r['lane_width_min_m']} m; animals/km {r['animals_per_km']}; "
            f"usable by the ego {r['usable_lane_share']:.0%} of lane length, {r['usable_turns']} turns; "
            f"ego routes: R<50 {r['route_share_r50']:.1%}, R<30 {r['route_share_r30']:.1%}, "
            f"{r['route_heading_deg_per_km']} deg/km, {r['route_junctions_per_km']} J3+ passages/km, "
            f"{r['route_turns_per_km']} turns/km; lanes side by side in junctions: "
            + _side_by_side_text(r)
            + (f"; appearance {r['appearance']}" if r["appearance"] else "")
        )
    return "\n".join([head, sep, *body, "", *extra])


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenarios", nargs="*", metavar="NAME|NET", help="scenario names or .net.xml paths (default: all)")
    p.add_argument("--json", action="store_true", help="print JSON lines instead of the Markdown table")


def run(args: argparse.Namespace) -> int:
    import json

    import sumo_scenarios

    names = list(dict.fromkeys(args.scenarios)) or list(sumo_scenarios.SCENARIOS)
    rows = [scenario_stats(n) for n in names]
    if args.json:
        for r in rows:
            print(json.dumps(r))
    else:
        print(markdown_table(rows))
    return 0
