"""Issue 15 item 4(b): held-out routes that training never samples (a partition of junction movements; sumolib only).

The design is docs/scenarios.md section 4a; :mod:`iddqn_sumo.route_split` implements it.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import sumo_scenarios
from iddqn_sumo.route_split import approach_movements, held_out_movements, junction_roads
from iddqn_sumo.scenario import load_scenario
from sumo_scenarios import stats

RESIDENTIAL = sumo_scenarios.SCENARIOS["residential"]
HELD_OUT = sumo_scenarios.SCENARIOS["residential_routes"]
EXPECTED = {
    ("c1_n1", "n1_n2"): "r", ("c1_s1", "s1_w"): "r", ("c1_w", "w_s1"): "l", ("c2_c3", "c3_e"): "s",
    ("c2_n2", "n2_n1"): "l", ("c2_s2", "s2_s1"): "r", ("c3_e", "e_n3"): "l", ("c3_n3", "n3_e"): "r",
    ("c3_s3", "s3_s2"): "r", ("s1_c1", "c1_n1"): "s", ("s2_c2", "c2_n2"): "s",
}  # fmt: skip
"""Residential's held-out movements (docs/scenarios.md section 4a): one turn of each T's stem, one straight through
each crossroads."""


def _movements(sc, lanes: list[str]) -> list[tuple[str, str]]:  # noqa: ANN001
    edges = [sc.net.getLane(lid).getEdge().getID() for lid in lanes if not lid.startswith(":")]
    return list(zip(edges, edges[1:], strict=False))


def test_one_movement_held_out_per_junction_and_no_approach_loses_its_turns() -> None:
    net = load_scenario("residential").net
    held = held_out_movements(net)
    assert held == EXPECTED
    junctions = [n for n in net.getNodes() if junction_roads(n) >= 3]
    assert len(junctions) == len(held) == 11
    assert {net.getEdge(a).getToNode().getID() for a, _ in held} == {n.getID() for n in junctions}
    for (approach, _), direction in held.items():
        moves = approach_movements(net.getEdge(approach))
        kept = [d for x, d in moves.items() if (approach, x) not in held]
        assert kept, approach  # no dead end
        share_before = sum(d != "s" for d in moves.values()) / len(moves)
        assert sum(d != "s" for d in kept) / len(kept) >= share_before  # the approach turns as often or more
        assert (direction == "s") == ("s" in moves.values())  # a crossroads arm loses its straight, a stem a turn


def test_every_lane_stays_reachable_in_training() -> None:
    sc = load_scenario("residential")
    ego = sc.ego_routes()
    starts = list(ego.start_lanes)
    seen, todo = {starts[0]}, [starts[0]]
    while todo:
        lane = todo.pop()
        for opt in ego.options(lane, sc.next_lanes(lane)):
            if opt[1] not in seen:
                seen.add(opt[1])
                todo.append(opt[1])
    assert set(starts) <= seen


def test_training_never_samples_a_held_out_route_and_the_held_out_scenario_only_those() -> None:
    train, test = load_scenario("residential"), load_scenario("residential_routes")
    rng = np.random.default_rng(0)
    for _ in range(150):
        assert not set(_movements(train, train.sample_route(rng, 2500).lanes)) & EXPECTED.keys()
    for _ in range(150):
        moves = _movements(test, test.sample_route(rng, 2500).lanes)
        assert moves[0] in EXPECTED  # the first junction of every held-out route is a held-out movement
    # a short held-out route still gets one (walks that end before their first junction are redrawn)
    assert all(_movements(test, test.sample_route(rng, 120).lanes)[0] in EXPECTED for _ in range(20))


def test_the_split_does_not_make_residential_easier() -> None:
    """Same network, so every network measure is equal; training routes ask at least as much as the uniform
    routes residential drew before the split on every route measure (200 routes, seed 0)."""
    before = stats.route_stats(replace(RESIDENTIAL, route_policy="uniform"))
    after = stats.route_stats(RESIDENTIAL)
    for key in before:
        assert after[key] >= before[key], (key, before[key], after[key])  # type: ignore[operator]
    rows = {n: stats.scenario_stats(n) for n in ("residential", "residential_routes")}
    assert stats.harder_or_equal(rows["residential_routes"], rows["residential"]) == []
    assert stats.harder_or_equal(rows["residential"], rows["residential_routes"]) == []


def test_background_traffic_is_not_split() -> None:
    uniform = load_scenario(replace(RESIDENTIAL, route_policy="uniform")).traffic_pool(1500.0, size=32)
    assert load_scenario(RESIDENTIAL).traffic_pool(1500.0, size=32) == uniform
    assert load_scenario(HELD_OUT).traffic_pool(1500.0, size=32) == uniform


def test_unknown_route_policy_is_one_line(tmp_path) -> None:  # noqa: ANN001
    from iddqn_sumo.errors import ScenarioError

    with pytest.raises(ScenarioError, match="route_policy 'turns' is not one of uniform, train, held_out"):
        load_scenario(replace(RESIDENTIAL, route_policy="turns")).sample_route(np.random.default_rng(0), 500)
