"""Lanes side by side in junctions: two connections of one junction that run beside each other (the lanes of one
internal edge with different start and end lanes, e.g. the two lanes of a roundabout's ring) should stay a lane
width apart. Where netconvert's internal lane shapes bring them closer than two cars' width, SUMO's cars drive
through each other and the env's crash test counts a crash (``docs/networks.md``). Used by
``python -m sumo_scenarios stats``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SIDE_BY_SIDE_MIN_M = 2.3
"""Centre-line distance below which two cars side by side in a junction are too close: a 1.8 m wide car on each,
0.5 m between them (m)."""


def _vertex_gap(p: np.ndarray, q: np.ndarray) -> float:
    """Smallest distance from the vertices of ``p`` (N, 2) to the polyline ``q`` (M, 2) (m)."""
    if len(q) == 1:
        return float(np.hypot(*(p - q[0]).T).min())
    a0, ab = q[:-1], np.diff(q, axis=0)
    len2 = np.maximum((ab**2).sum(axis=1), 1e-12)
    rel = p[:, None, :] - a0[None]
    u = np.clip((rel * ab[None]).sum(axis=2) / len2[None], 0.0, 1.0)
    return float(np.hypot(*(rel - u[..., None] * ab[None]).transpose(2, 0, 1)).min())


def _cross(p: np.ndarray, q: np.ndarray) -> bool:
    """Whether a segment of polyline ``p`` crosses a segment of polyline ``q``."""
    if len(p) < 2 or len(q) < 2:
        return False
    a, b = p[:-1, None], p[1:, None]
    c, d = q[None, :-1], q[None, 1:]

    def side(o: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return (x[..., 0] - o[..., 0]) * (y[..., 1] - o[..., 1]) - (x[..., 1] - o[..., 1]) * (y[..., 0] - o[..., 0])

    return bool(((side(a, b, c) * side(a, b, d) < 0) & (side(c, d, a) * side(c, d, b) < 0)).any())


def polyline_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two polylines (N, 2) and (M, 2) (m): 0 where they cross, else the nearest vertex
    of either to the other (two segments that do not cross are nearest at an end of one)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return 0.0 if _cross(a, b) else min(_vertex_gap(a, b), _vertex_gap(b, a))


@dataclass(frozen=True)
class SideBySide:
    """Two lanes of one junction's internal edge that carry cars beside each other."""

    lane_a: str
    lane_b: str
    gap_m: float
    """Smallest distance between their centre lines (m)."""


def side_by_side(net_file: str) -> list[SideBySide]:
    """Every pair of neighbouring lanes of a multi-lane internal edge whose connections start on different lanes
    and end on different lanes (a merge or a split is not side by side), narrowest first."""
    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=True)
    via = {}
    for node in net.getNodes():
        for c in node.getConnections():
            if c.getViaLaneID():
                via[c.getViaLaneID()] = (c.getFromLane().getID(), c.getToLane().getID())
    pairs = []
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() != "internal" or len(edge.getLanes()) < 2:
            continue
        for a, b in zip(edge.getLanes(), edge.getLanes()[1:], strict=False):
            (fa, ta), (fb, tb) = via.get(a.getID(), (a, a)), via.get(b.getID(), (b, b))
            if fa == fb or ta == tb or not (a.allows("passenger") and b.allows("passenger")):
                continue
            shape_a, shape_b = (np.asarray(ln.getShape(), dtype=np.float64)[:, :2] for ln in (a, b))
            pairs.append(SideBySide(a.getID(), b.getID(), round(polyline_gap(shape_a, shape_b), 3)))
    return sorted(pairs, key=lambda p: p.gap_m)
