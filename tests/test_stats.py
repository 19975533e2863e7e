"""Scenario difficulty (``python -m sumo_scenarios stats``) against numbers computed by hand."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumo_scenarios import stats
from sumo_scenarios.side_by_side import polyline_gap
from sumo_scenarios.stats import LaneData, NodeData, Settings
from tests.helpers import netconvert


def _circle_then_straight(radius: float, straight: float) -> np.ndarray:
    """A full circle of ``radius`` (centre (0, R), counter-clockwise from the origin heading east), then a
    straight of ``straight`` metres east, tangent to it."""
    a = np.linspace(-math.pi / 2, 1.5 * math.pi, 721)
    circle = np.column_stack([radius * np.cos(a), radius + radius * np.sin(a)])
    line = np.column_stack([np.linspace(0, straight, 101), np.zeros(101)])
    return np.vstack([circle, line[1:]])


def test_hand_made_geometry_gives_hand_computed_numbers() -> None:
    r, straight = 25.0, 100.0
    lanes = [
        LaneData("a_0", "a", _circle_then_straight(r, straight), 3.0, driving=True, same_dir=1, opposite=1),
        LaneData("p_0", "p", np.array([[0.0, -5.0], [80.0, -5.0]]), 2.5, driving=False, parking=True,
                 parking_slots=10),
    ]  # fmt: skip
    nodes = [NodeData("j", 3), NodeData("k", 4), NodeData("d", 1), NodeData("b", 2)]
    settings = Settings(animal_rate_per_min=3.0, light_probabilities=(0.5, 0.25, 0.25), n_vehicles=10,
                        parked_slot_probability=0.2)  # fmt: skip
    row = stats.net_stats(lanes, nodes, settings)
    circle = 2 * math.pi * r
    lane_km = (circle + straight) / 1000
    assert row["lane_km"] == pytest.approx(lane_km, abs=1e-3)
    assert row["road_km"] == pytest.approx(lane_km / 2, abs=1e-3)  # one lane each way: two lanes per road
    # everything on the circle has R = 25 m (< 30 and < 50), nothing on the straight; the 6 m window blurs the
    # tangent point by up to half the window (3 m of 257 m) when the threshold is near the true radius
    assert row["share_r50"] == pytest.approx(circle / (circle + straight), abs=0.006)
    assert row["share_r30"] == pytest.approx(circle / (circle + straight), abs=0.012)
    assert row["radius_p1_m"] == pytest.approx(r, rel=0.01)
    assert row["radius_hist"]["<30"] == pytest.approx(row["share_r30"], abs=1e-3)
    assert row["heading_deg_per_km"] == pytest.approx(360.0 / lane_km, rel=0.005)
    assert row["junctions_by_roads"] == {1: 1, 2: 1, 3: 1, 4: 1}
    assert row["junctions3"] == 2
    assert row["junctions3_per_road_km"] == pytest.approx(2 / (lane_km / 2), rel=0.01)
    assert row["lane_width_mean_m"] == 3.0
    assert row["vehicles_per_lane_km"] == pytest.approx(10 / lane_km, rel=0.005)
    assert row["oncoming_per_km"] == pytest.approx(10 / lane_km, rel=0.005)
    assert row["parked_per_lane_km"] == pytest.approx(10 * 0.2 / lane_km, rel=0.005)
    assert row["animals_per_min"] == 3.0
    assert row["animals_per_km"] == pytest.approx(3.0 / 60 / 10 * 1000)  # at 36 km/h
    assert row["p_night"] == 0.25
    assert row["mean_noise_std"] == pytest.approx(0.25 * 6 + 0.25 * 14)
    assert row["mean_intensity"] == pytest.approx(0.5 + 0.25 * 0.7 + 0.25 * 0.45, abs=1e-3)


def test_harder_or_equal_names_the_easier_measures() -> None:
    base = {k: 1.0 for k in stats.MEASURES}
    row = dict(base, share_r50=2.0, lane_width_mean_m=0.5)
    assert stats.harder_or_equal(row, base) == []
    assert sorted(stats.outside_range(row, base)) == ["lane_width_mean_m", "share_r50"]
    easy = dict(base, animals_per_min=0.5, lane_width_min_m=2.0)
    assert len(stats.harder_or_equal(easy, base)) == 2


@pytest.mark.sumo
def test_a_netconvert_lollipop(tmp_path: Path) -> None:
    """A 200 m stem into a circle of radius 40 m made of two half-circle roads: the junction where they meet has
    three roads, the far side of the circle two, the stem's end one."""
    r = 40.0
    upper = " ".join(f"{r - r * math.cos(a):.3f},{r * math.sin(a):.3f}" for a in np.linspace(0, math.pi, 91))
    lower = " ".join(f"{r - r * math.cos(a):.3f},{-r * math.sin(a):.3f}" for a in np.linspace(0, math.pi, 91))
    nodes = '<node id="s" x="-200" y="0"/><node id="j" x="0" y="0"/><node id="m" x="80" y="0"/>'
    rev = lambda shape: " ".join(shape.split()[::-1])  # noqa: E731
    edges = (
        '<edge id="sj" from="s" to="j" numLanes="1"/><edge id="js" from="j" to="s" numLanes="1"/>'
        f'<edge id="jmu" from="j" to="m" shape="{upper}"/><edge id="mju" from="m" to="j" shape="{rev(upper)}"/>'
        f'<edge id="jml" from="j" to="m" shape="{lower}"/><edge id="mjl" from="m" to="j" shape="{rev(lower)}"/>'
    )
    net = netconvert(tmp_path, nodes, edges, "lollipop", ("--geometry.remove", "false"))
    lanes, node_data = stats.read_net(str(net))
    row = stats.net_stats(lanes, node_data, Settings(2.0, (1.0, 0.0, 0.0)))
    assert row["junctions_by_roads"] == {1: 1, 2: 1, 3: 1}
    # lanes run 1.6 m either side of the centreline (3.2 m default width): radii 38.4 and 41.6 m
    assert row["lane_width_mean_m"] == pytest.approx(3.2)
    # the 1st percentile sits a little below 38.4 m: netconvert bends the lanes into the junction's corners
    assert 34.0 <= row["radius_p1_m"] <= 38.5
    circle, stem = 2 * math.pi * r, 200.0
    # netconvert cuts each lane back at its junctions (a few metres): the hand numbers hold within 5 %
    assert row["share_r50"] == pytest.approx(circle / (circle + stem), rel=0.05)
    assert row["share_r30"] == 0.0
    assert row["lane_km"] == pytest.approx(2 * (circle + stem) / 1000, rel=0.05)
    # each direction turns a full 360 deg around the circle, less what its internal lanes at the two junctions
    # take over (the normal lanes stop short of them: measured ~8 %)
    assert row["heading_deg_per_km"] == pytest.approx(720 / row["lane_km"], rel=0.12)
    assert row["heading_deg_per_km"] < 720 / row["lane_km"]


def test_polyline_gap_against_hand_numbers() -> None:
    a = np.array([[0.0, 0.0], [10.0, 0.0]])
    assert polyline_gap(a, a + [0.0, 3.2]) == pytest.approx(3.2)
    # a lane that bulges towards its neighbour: 1.6 m at the bulge's tip, wherever the points of either lie
    bulge = np.array([[0.0, 3.2], [5.0, 1.6], [10.0, 3.2]])
    assert polyline_gap(a, bulge) == pytest.approx(1.6)
    assert polyline_gap(bulge, a) == pytest.approx(1.6)
    assert polyline_gap(a, np.array([[3.0, -2.0], [3.0, 2.0]])) == pytest.approx(0.0)  # crossing
