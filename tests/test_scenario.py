"""Scenarios: drivable area, routes, parked cars, bring-your-own network and bad networks (sumolib, no libsumo)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from helpers import city_net, netconvert

from iddqn_sumo.errors import ScenarioError
from iddqn_sumo.geometry import resample_polyline
from iddqn_sumo.scenario import WAYPOINT_SPACING_M, load_scenario, resolve


def test_unknown_scenario_lists_the_known_ones() -> None:
    with pytest.raises(ScenarioError) as e:
        resolve("highway")
    assert "coastal" in str(e.value) and "residential" in str(e.value) and ".net.xml" in str(e.value)


def test_missing_network_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="does not exist"):
        load_scenario(tmp_path / "missing.net.xml")


def test_malformed_network_file(tmp_path: Path) -> None:
    p = tmp_path / "broken.net.xml"
    p.write_text("<net><edge id='x'><lane id='x_0' shape='0,0 1")
    with pytest.raises(ScenarioError, match="not a valid SUMO network"):
        load_scenario(p)


def test_network_without_a_drivable_route(tmp_path: Path) -> None:
    # a single 40 m footpath: nothing for cars
    net = netconvert(
        tmp_path,
        '<node id="a" x="0" y="0"/><node id="b" x="40" y="0"/>',
        '<edge id="ab" from="a" to="b" allow="pedestrian" width="2"/>',
        "foot",
    )
    with pytest.raises(ScenarioError, match="no drivable route"):
        load_scenario(net)
    # a 60 m dead-end road: too short for any route
    net = netconvert(
        tmp_path,
        '<node id="a" x="0" y="0"/><node id="b" x="60" y="0"/>',
        '<edge id="ab" from="a" to="b"/>',
        "stub",
    )
    with pytest.raises(ScenarioError, match="no drivable route"):
        load_scenario(net).sample_route(np.random.default_rng(0), 500)


def test_bring_your_own_network_with_sidewalks_bike_lanes_and_multilane_roads(tmp_path: Path) -> None:
    sc = load_scenario(city_net(tmp_path))
    rng = np.random.default_rng(0)
    for _ in range(5):
        r = sc.sample_route(rng, 800)
        assert r.length_m >= 800
        # routes use only lanes that allow passenger cars, and waypoints are continuous through junctions
        assert all(sc.net.getLane(lid).allows("passenger") for lid in r.lanes)
        gaps = np.hypot(*np.diff(r.waypoints, axis=0).T)
        assert gaps.max() < 3 * WAYPOINT_SPACING_M
        # every waypoint lies on the drivable area
        assert sc.is_drivable(r.waypoints, 0.25).all()
    # sidewalks and bike lanes are not drivable
    normal = [e for e in sc.net.getEdges() if e.getFunction() == ""]
    side = [lane for e in normal for lane in e.getLanes() if lane.getPermissions() == {"pedestrian"}]
    bike = [lane for e in normal for lane in e.getLanes() if lane.getPermissions() == {"bicycle"}]
    assert side and bike
    for lane in (side[0], bike[0]):
        mid = np.asarray(lane.getShape())[:, :2].mean(axis=0)
        assert not sc.is_drivable(mid[None], 0.25)[0], lane.getID()


def test_off_road_at_a_junction() -> None:
    sc = load_scenario("residential")
    node = max(sc.net.getNodes(), key=lambda n: len(n.getIncoming()))
    x, y = node.getCoord()
    # the junction's centre is road; a point 25 m diagonally off it (between two legs) is not
    assert sc.is_drivable(np.array([[x, y]]), 0.25)[0]
    corners = np.array([[x + 25, y + 25], [x - 25, y + 25], [x + 25, y - 25], [x - 25, y - 25]])
    assert not sc.is_drivable(corners, 0.25).any()


def test_parked_cars_stand_on_parking_lanes_only() -> None:
    sc = load_scenario("residential")
    boxes = sc.sample_parked_cars(np.random.default_rng(1), 3.0)
    assert len(boxes) > 5
    parking = [g for g in sc.lanes.values() if g.parking]
    assert parking
    for b in boxes:
        d = min(np.hypot(*(resample_polyline(g.shape, 0.5) - b[:2]).T).min() for g in parking)
        assert d < 2.0
