"""Held-out ego routes: a deterministic partition of a network's junction movements (issue 15 item 4b).

A *movement* is a way through a junction where three or more roads meet: (approach edge id, exit edge id). At every
such junction :func:`held_out_movements` holds exactly one out, chosen from the network alone: among the movements
whose removal leaves their approach at least as turn-heavy as before (one of the two turns of an approach with no
straight - a T's stem -, or the straight of an approach that also has two or more turns - a crossroads arm), the
one with the smallest SHA-256 of ``heldout-v1|node|approach|exit``. Every approach keeps at least one way on.

Route policies (``ScenarioSpec.route_policy``), applied by :class:`~.routes.EgoRoutes` to ego routes only:

* ``'train'``: the walk never takes a held-out movement;
* ``'held_out'``: the walk starts on an approach lane of a held-out movement and takes every held-out movement it is
  offered, so every route contains one (at its first junction) and no ``'train'`` route does;
* ``'uniform'``: every movement (a network given by path).

The design and its check against residential's difficulty measures are in ``docs/scenarios.md`` (section 4a).
"""

from __future__ import annotations

import hashlib

import sumolib

SALT = "heldout-v1"
"""Fixed salt of the movement hash (changing it picks other movements)."""
POLICIES = ("uniform", "train", "held_out")

Movement = tuple[str, str]
"""(approach edge id, exit edge id) through one junction."""


def junction_roads(node: sumolib.net.node.Node) -> int:
    """Roads for cars that meet at a node: its neighbour nodes over normal passenger edges."""
    ends = [(e, e.getFromNode()) for e in node.getIncoming()] + [(e, e.getToNode()) for e in node.getOutgoing()]
    return len({n.getID() for e, n in ends if e.getFunction() == "" and e.allows("passenger") and n is not node})


def approach_movements(edge: sumolib.net.edge.Edge) -> dict[str, str]:
    """Exit edge id -> SUMO direction ('s', 'l', 'r', ...) of every passenger movement from an approach edge
    (U-turns left out)."""
    moves: dict[str, str] = {}
    for lane in edge.getLanes():
        if not lane.allows("passenger"):
            continue
        for c in lane.getOutgoing():
            to = c.getToLane()
            if to.allows("passenger") and c.getDirection() not in ("t", "T"):
                moves.setdefault(to.getEdge().getID(), c.getDirection())
    return moves


def _digest(node_id: str, move: Movement) -> str:
    return hashlib.sha256(f"{SALT}|{node_id}|{move[0]}|{move[1]}".encode()).hexdigest()


def held_out_movements(net: sumolib.net.Net) -> dict[Movement, str]:
    """The held-out movement of every junction with three or more roads (module docstring), with its SUMO
    direction ('s' straight, 'l' / 'r' left / right, ...)."""
    out: dict[Movement, str] = {}
    for node in net.getNodes():
        if junction_roads(node) < 3:
            continue
        candidates: list[tuple[Movement, str]] = []
        for edge in node.getIncoming():
            if edge.getFunction() != "" or not edge.allows("passenger"):
                continue
            moves = approach_movements(edge)
            turns = [x for x, d in moves.items() if d != "s"]
            straights = [x for x, d in moves.items() if d == "s"]
            if len(turns) >= 2:
                candidates += [((edge.getID(), x), moves[x]) for x in (straights or turns)]
        if candidates:
            move, direction = min(candidates, key=lambda c: _digest(node.getID(), c[0]))
            out[move] = direction
    return out
