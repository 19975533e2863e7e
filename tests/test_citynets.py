"""The realistic city nets of issue 16 (sumo_scenarios/citynets.py): their OSM sources stay what they are, and
netconvert builds them into networks with what real imports have (parking strips, many lanes, a big sparse box)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_scenarios import citynets
from tests.helpers import built_citynets

# Changing a generator changes these on purpose: the driver acceptance numbers in docs/scenarios.md belong to them.
CHECKSUMS = {
    "grid_quarter": "642c1dfbdb2d02d2e905d3f804da407457cd4d79014b37cae8cef0a08e3c1b6c",
    "district": "a5bd7dde4233e3d445d5ee14152bbe2beb2bd475ff06ef83a62c2addaa0aef64",
    "large_town": "977e8fa8d906f7416cb796c2eccd0573068d14c60fa880462df01609eb9e0a63",
}


def test_sources_match_their_checksums() -> None:
    assert {n: citynets.source_checksum(n) for n in citynets.CITYNETS} == CHECKSUMS


def test_unknown_name_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="unknown city net 'paris'; known: grid_quarter"):
        citynets.osm_text("paris")


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return built_citynets(tmp_path_factory)


def test_built_networks_have_what_real_imports_have(built: dict[str, Path]) -> None:
    import sumolib

    for name, path in built.items():
        net = sumolib.net.readNet(str(path))
        lanes = [ln for e in net.getEdges() for ln in e.getLanes()]
        parking = [ln for ln in lanes if ln.getPermissions() == {"custom1"}]
        car_km = sum(ln.getLength() for ln in lanes if ln.allows("passenger")) / 1000
        (x0, y0), (x1, y1) = net.getBBoxXY()
        assert parking and all(abs(ln.getWidth() - citynets.PARKING_STRIP_WIDTH_M) < 1e-6 for ln in parking), name
        assert max(sum(ln.allows("passenger") for ln in e.getLanes()) for e in net.getEdges()) >= 2, name
        if name == "large_town":  # ~10 x 6 km box, a road length far below what a dense city that size has
            assert x1 - x0 > 9000 and y1 - y0 > 5500 and 50 < car_km < 150
        else:
            assert x1 - x0 < 1500 and car_km > 5


def test_the_cache_reuses_a_built_network(built: dict[str, Path]) -> None:
    path = built["grid_quarter"]
    mtime = path.stat().st_mtime_ns
    assert citynets.citynet("grid_quarter", path.parent.parent) == path and path.stat().st_mtime_ns == mtime


def test_no_two_lanes_side_by_side_in_a_junction_are_narrower_than_two_cars(built: dict[str, Path]) -> None:
    from sumo_scenarios.side_by_side import SIDE_BY_SIDE_MIN_M, side_by_side

    for name, path in built.items():
        pairs = side_by_side(str(path))
        assert pairs and pairs[0].gap_m >= SIDE_BY_SIDE_MIN_M, (name, pairs[:3])
    ring = [p for p in side_by_side(str(built["district"])) if p.lane_a.rsplit("_", 1)[0] in RING_JUNCTION_EDGES]
    assert len(ring) == 4  # the roundabout's ring through its four junctions is among the pairs checked


RING_JUNCTION_EDGES = {":1_4", ":5_4", ":9_2", ":13_4"}
"""The district's internal edges that carry its roundabout's two ring lanes through its four junctions."""


def test_without_the_junction_option_the_roundabout_lanes_converge(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """What the recipe's --junctions.small-radius is for (sumo 1.28): without it the district's two ring lanes come
    within 1.6 m of each other in every junction of the roundabout, and the side-by-side check finds it."""
    from sumo_scenarios.build import find_netconvert
    from sumo_scenarios.side_by_side import SIDE_BY_SIDE_MIN_M, side_by_side

    try:
        find_netconvert()
    except RuntimeError:
        pytest.skip("netconvert not available")
    n = len(citynets.JUNCTION_SHAPE)
    assert citynets.OSM_RECIPE[-n:] == citynets.JUNCTION_SHAPE
    monkeypatch.setattr(citynets, "OSM_RECIPE", citynets.OSM_RECIPE[:-n])
    monkeypatch.setattr(citynets, "JUNCTION_SHAPE", ())
    pairs = side_by_side(str(citynets.build_citynet("district", tmp_path)))
    assert {p.lane_a.rsplit("_", 1)[0] for p in pairs if p.gap_m < 1.8} == RING_JUNCTION_EDGES
    assert all(p.gap_m < SIDE_BY_SIDE_MIN_M for p in pairs[:4])
