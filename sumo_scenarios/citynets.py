"""Realistic city networks for tests (issue 16), made here: OSM-like XML written by code, built with netconvert.

None of these is an OpenStreetMap extract; they are written the way OSM maps real places, so that they exercise what
a user's own import brings: sharp 90-degree street corners mapped as single nodes, one-way streets, multi-lane
arterials, a roundabout, signalised junctions, long country roads with many shape nodes, and streets with parking
strips.

* ``grid_quarter`` (about 0.6 x 0.4 km): a Berlin-like residential quarter, a slightly irregular grid of two-way
  and one-way streets with sharp corners, a 4-lane main street, parking strips on every other street.
* ``district`` (about 1.2 x 0.9 km): an Italian-like district, two 4-lane arterials meeting at a two-lane
  roundabout, signalised junctions, an old town of curved narrow streets and skewed (60 / 120 degree) junctions.
* ``large_town`` (about 10 x 6 km): a sparse town, a small centre grid, three villages, long winding country roads
  and a ring road; the network the memory work of issue 16 measures (road length << bounding box).

``build_citynet(name, out_dir)`` writes ``NAME.osm`` and builds ``NAME.net.xml`` with the recipe of
``docs/networks.md`` (:data:`OSM_RECIPE`); ways tagged ``parking:lane:both=parallel`` (which netconvert ignores) get
a 2.5 m parking strip (vClass ``custom1``, where the env puts parked cars) in a second netconvert pass over the plain
XML. ``citynet(name)`` does the same into a cache folder keyed by the source's checksum. Command line:
``python -m sumo_scenarios.citynets OUT_DIR [NAME ...]``.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

JUNCTION_SHAPE: tuple[str, ...] = ("--junctions.small-radius", "4")
"""netconvert gives junctions that "need no wide turns" (a roundabout's ring nodes among them) a 1.5 m radius, and
with it the two lanes of a two-lane ring come within 1.6 m of each other through every junction: narrower than two
cars side by side (``sumo_scenarios.side_by_side``). The 4 m of every other junction keeps them >= 2.8 m
apart (sumo 1.28; ``docs/networks.md``)."""
OSM_RECIPE: tuple[str, ...] = (
    "--geometry.remove", "--roundabouts.guess", "--junctions.join", "--tls.guess-signals", "--tls.discard-simple",
    "--tls.join", "--keep-edges.by-vclass", "passenger", "--remove-edges.isolated", "--no-turnarounds",
    *JUNCTION_SHAPE,
)  # fmt: skip
"""The netconvert options of the OSM recipe in docs/networks.md (what a user importing a city would run)."""
PARKING_STRIP_WIDTH_M = 2.5
"""Width of the parking strip added to each side of a way tagged ``parking:lane:both=parallel`` (m)."""
LAT0, LON0 = 52.5, 13.4
"""Where the local metres are placed on the globe (WGS84 degrees); only for the OSM file's lat/lon."""


class OsmWriter:
    """Nodes in local metres (x east, y north) and ways with tags, written as OSM XML."""

    def __init__(self) -> None:
        self.nodes: dict[str, tuple[int, float, float, dict[str, str]]] = {}
        self.ways: list[tuple[list[str], dict[str, str]]] = []

    def node(self, name: str, x: float, y: float, **tags: str) -> str:
        if name not in self.nodes:
            self.nodes[name] = (len(self.nodes) + 1, x, y, tags)
        return name

    def way(self, refs: Sequence[str], **tags: str) -> None:
        self.ways.append((list(refs), {k.replace("__", ":"): v for k, v in tags.items()}))

    def polyline(self, prefix: str, pts: np.ndarray) -> list[str]:
        """Shape nodes ``prefix0..prefixN`` at the given points; returns their names."""
        return [self.node(f"{prefix}{k}", float(x), float(y)) for k, (x, y) in enumerate(pts)]

    def xml(self, comment: str) -> str:
        m_lat = 1 / 111_200.0
        m_lon = 1 / (111_200.0 * math.cos(math.radians(LAT0)))
        out = [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f"<!-- {comment} -->",
            '<osm version="0.6" generator="iddqn-sumo">',
        ]
        for nid, x, y, tags in self.nodes.values():
            attrs = f'id="{nid}" lat="{LAT0 + y * m_lat:.7f}" lon="{LON0 + x * m_lon:.7f}" version="1"'
            if tags:
                out.append(f"  <node {attrs}>")
                out += [f'    <tag k="{k}" v="{v}"/>' for k, v in tags.items()]
                out.append("  </node>")
            else:
                out.append(f"  <node {attrs}/>")
        for k, (refs, tags) in enumerate(self.ways, start=1):
            out.append(f'  <way id="{k}" version="1">')
            out += [f'    <nd ref="{self.nodes[r][0]}"/>' for r in refs]
            out += [f'    <tag k="{a}" v="{b}"/>' for a, b in tags.items()]
            out.append("  </way>")
        out.append("</osm>")
        return "\n".join(out) + "\n"


RESIDENTIAL = {"highway": "residential", "maxspeed": "30"}
PARKED = {**RESIDENTIAL, "parking__lane__both": "parallel"}


def grid_quarter() -> str:
    """A Berlin-like quarter: 6 x 5 street nodes, blocks ~110 x 85 m, jittered a few metres (real grids are not
    exact), sharp corners, a 4-lane main street, one-way streets, parking strips on every other street."""
    w = OsmWriter()
    rng = np.random.default_rng(16)
    nx, ny = 6, 5
    xs = [k * 112.0 for k in range(nx)]
    ys = [k * 86.0 for k in range(ny)]
    for i in range(nx):
        for j in range(ny):
            dx, dy = rng.uniform(-4, 4, size=2)
            tags = {"highway": "traffic_signals"} if j == 2 and i in (1, 4) else {}
            w.node(f"g{i}_{j}", xs[i] + dx + 0.06 * ys[j], ys[j] + dy, **tags)
    for j in range(ny):  # east-west streets
        refs = [f"g{i}_{j}" for i in range(nx)]
        if j == 2:
            w.way(refs, highway="secondary", lanes="4", maxspeed="50", name="Hauptstrasse")
        elif j == 1:
            w.way(refs, **RESIDENTIAL, oneway="yes", name="Einbahnstrasse")
        else:
            w.way(refs, **(PARKED if j % 2 == 0 else RESIDENTIAL))
    for i in range(nx):  # north-south streets
        refs = [f"g{i}_{j}" for j in range(ny)]
        if i == 3:
            w.way(refs[::-1], **RESIDENTIAL, oneway="yes")
        else:
            w.way(refs, **(PARKED if i % 2 == 1 else RESIDENTIAL))
    return w.xml("grid_quarter: an OSM-like residential quarter written by sumo_scenarios/citynets.py (issue 16)")


def _arc(cx: float, cy: float, r: float, a0: float, a1: float, n: int) -> np.ndarray:
    a = np.linspace(a0, a1, n)
    return np.stack([cx + r * np.cos(a), cy + r * np.sin(a)], axis=1)


def district() -> str:
    """An Italian-like district: two 4-lane arterials into a two-lane roundabout (R 24 m), signalised junctions on
    them, a ring of tertiary streets, an old town of curved narrow streets with skewed junctions."""
    w = OsmWriter()
    arterial = {"highway": "primary", "lanes": "4", "maxspeed": "50"}
    ring = [w.node(f"rb{k}", *p) for k, p in enumerate(_arc(0, 0, 24.0, 0, 2 * math.pi, 17)[:-1])]
    w.way([*ring, ring[0]], highway="primary", junction="roundabout", lanes="2", maxspeed="30")
    # arterials: west-east and south-north through the roundabout (rb0 east, rb4 north, rb8 west, rb12 south)
    for name, end, mid_pts, entry in [
        ("w", (-620, 20), [(-400, 10), (-200, 0)], "rb8"),
        ("e", (620, -30), [(200, 0), (400, -20)], "rb0"),
        ("n", (30, 460), [(0, 200), (10, 330)], "rb4"),
        ("s", (-20, -430), [(0, -200), (-10, -320)], "rb12"),
    ]:
        refs = [w.node(f"{name}{k}", x, y, **({"highway": "traffic_signals"} if k == 0 else {}))
                for k, (x, y) in enumerate(mid_pts)]  # fmt: skip
        w.node(f"{name}_end", *end)
        w.way([entry, *refs, f"{name}_end"], **arterial)
    # tertiary ring road through the arterials' far ends and their signalised junctions
    tert = {"highway": "tertiary", "maxspeed": "50"}
    w.way(["w_end", w.node("nw", -560, 400), "n_end"], **tert)
    w.way(["n_end", w.node("ne", 580, 420), "e_end"], **tert)
    w.way(["e_end", w.node("se", 600, -400), "s_end"], **tert)
    w.way(["s_end", w.node("sw", -600, -380), "w_end"], **tert)
    # old town (north-west quadrant): curved streets, skewed junctions, a one-way loop
    arc1 = w.polyline("ot_a", _arc(-200, 200, 150.0, -math.pi / 2, 0.0, 12)[1:-1])
    w.way(["w1", *arc1, "n0"], **RESIDENTIAL)  # from the west arterial's inner signal to the north arterial's
    w.node("ot_c", -260, 260)
    w.way(["w0", "ot_c", "nw"], **RESIDENTIAL)  # a skewed street (about 60 degrees to the arterial)
    w.way([arc1[5], "ot_c"], **RESIDENTIAL)
    loop = w.polyline("ot_l", _arc(-380, 250, 45.0, 0.0, 2 * math.pi, 14)[:-1])
    w.way(["ot_c", loop[0]], **RESIDENTIAL)
    w.way([*loop, loop[0]], **RESIDENTIAL, oneway="yes")
    # south-east quadrant: a street with parking on both sides and a diagonal
    w.way(["e0", w.node("se1", 210, -200), "s0"], **PARKED)
    w.way(["se1", w.node("se2", 420, -260), "e1"], **RESIDENTIAL)
    w.way(["se2", "se"], **PARKED)
    # north-east and south-west: plain residential links
    w.way(["n1", w.node("ne1", 260, 300), "e1"], **RESIDENTIAL)
    w.way(["s1", w.node("sw1", -300, -250), "w0"], **RESIDENTIAL)
    return w.xml("district: an OSM-like city district written by sumo_scenarios/citynets.py (issue 16)")


def _country_road(rng: np.random.Generator, a: np.ndarray, b: np.ndarray, step_m: float = 80.0) -> np.ndarray:
    """Interior shape points of a winding road from a to b (gentle bends, amplitude up to ~60 m)."""
    d = b - a
    length = float(np.hypot(*d))
    n = max(int(length / step_m), 2)
    t = np.linspace(0.0, 1.0, n + 1)[1:-1]
    normal = np.array([-d[1], d[0]]) / length
    phase, waves = rng.uniform(0, 2 * math.pi), rng.integers(2, 5)
    amp = rng.uniform(20.0, 60.0)
    off = amp * np.sin(math.pi * waves * t + phase) * np.sin(math.pi * t)
    return a[None] + t[:, None] * d[None] + off[:, None] * normal[None]


def _village(w: OsmWriter, name: str, cx: float, cy: float, n: int, block: float, parked: bool) -> None:
    """A small n x n street grid centred at (cx, cy); its corner nodes are ``{name}{i}_{j}``."""
    for i in range(n):
        for j in range(n):
            w.node(f"{name}{i}_{j}", cx + (i - (n - 1) / 2) * block, cy + (j - (n - 1) / 2) * block)
    for j in range(n):
        w.way([f"{name}{i}_{j}" for i in range(n)], **(PARKED if parked and j % 2 else RESIDENTIAL))
    for i in range(n):
        w.way([f"{name}{i}_{j}" for j in range(n)], **RESIDENTIAL)


def large_town() -> str:
    """A sparse 10 x 6 km town: a 4 x 4 centre grid with parking streets, three 3 x 3 villages, a ring road round
    the centre and long winding country roads between them (about 50 km of road in 60 km^2)."""
    w = OsmWriter()
    rng = np.random.default_rng(1616)
    _village(w, "c", 5000, 3000, 4, 150.0, parked=True)
    villages = {"v1": (250, 250), "v2": (9750, 1100), "v3": (4700, 5800)}
    for name, (x, y) in villages.items():
        _village(w, name, x, y, 3, 120.0, parked=False)
    ring = _arc(5000, 3000, 600.0, 0, 2 * math.pi, 41)[:-1]
    ring_refs = w.polyline("ring", ring)
    w.way([*ring_refs, ring_refs[0]], highway="secondary", lanes="4", maxspeed="50")
    # centre grid corners to the ring: four radial streets
    for (i, j), k in [((3, 1), 0), ((1, 3), 10), ((0, 1), 20), ((1, 0), 30)]:
        w.way([f"c{i}_{j}", ring_refs[k]], **RESIDENTIAL)
    country = {"highway": "tertiary", "maxspeed": "100"}
    links = [
        ("ring25", "v12_2", "r1"), ("ring5", "v20_0", "r2"), ("ring15", "v31_0", "r3"),
        ("v12_0", "v20_1", "r4"), ("v30_1", "v10_2", "r5"), ("v32_1", "v22_2", "r6"),
    ]  # fmt: skip
    for u, v, name in links:
        a = np.array(w.nodes[u][1:3])
        b = np.array(w.nodes[v][1:3])
        w.way([u, *w.polyline(name, _country_road(rng, a, b)), v], **country)
    # two dead-end farm roads (the recipe keeps them; the route sampler must cope)
    w.way(["v21_0", *w.polyline("farm1", _country_road(rng, np.array([9750.0, 980.0]), np.array([9950.0, 0.0])))],
          highway="unclassified", maxspeed="70")  # fmt: skip
    return w.xml("large_town: an OSM-like sparse town written by sumo_scenarios/citynets.py (issue 16)")


CITYNETS: dict[str, Callable[[], str]] = {"grid_quarter": grid_quarter, "district": district, "large_town": large_town}
"""Name -> function returning the OSM XML text."""


def osm_text(name: str) -> str:
    if name not in CITYNETS:
        raise ValueError(f"unknown city net {name!r}; known: {', '.join(CITYNETS)}")
    return CITYNETS[name]()


def parking_way_ids(text: str) -> set[str]:
    """OSM ids of the ways tagged ``parking:lane:both=parallel``."""
    ids = set()
    for m in re.finditer(r'<way id="(\d+)"(.*?)</way>', text, re.DOTALL):
        if 'k="parking:lane:both" v="parallel"' in m.group(2):
            ids.add(m.group(1))
    return ids


def _add_parking_strips(edg_file: Path, way_ids: set[str]) -> int:
    """Give every plain-XML edge from a parking way a custom1 strip of PARKING_STRIP_WIDTH_M as its lane 0; returns
    the number of edges changed."""
    tree = ET.parse(edg_file)
    count = 0
    for edge in tree.getroot().iter("edge"):
        if edge.get("id", "").lstrip("-").split("#")[0] not in way_ids:
            continue
        count += 1
        edge.set("numLanes", str(int(edge.get("numLanes", "1")) + 1))
        for lane in edge.findall("lane"):
            lane.set("index", str(int(lane.get("index", "0")) + 1))
        strip = ET.Element("lane", {"index": "0", "allow": "custom1", "width": f"{PARKING_STRIP_WIDTH_M}"})
        edge.insert(0, strip)
    tree.write(edg_file, encoding="utf-8", xml_declaration=True)
    return count


def _netconvert(args: Sequence[str]) -> None:
    from sumo_scenarios.build import find_netconvert

    proc = subprocess.run([find_netconvert(), *args], capture_output=True, text=True)
    if proc.returncode != 0:
        detail = (proc.stderr or proc.stdout).strip().splitlines()[-5:]
        raise RuntimeError(f"netconvert failed (exit {proc.returncode}): " + " | ".join(detail))


def build_citynet(name: str, out_dir: Path) -> Path:
    """Write ``out_dir/NAME.osm`` and build ``out_dir/NAME.net.xml`` from it; returns the network's path."""
    text = osm_text(name)
    out_dir.mkdir(parents=True, exist_ok=True)
    osm = out_dir / f"{name}.osm"
    osm.write_text(text)
    out = out_dir / f"{name}.net.xml"
    ways = parking_way_ids(text)
    with tempfile.TemporaryDirectory() as tmp:
        plain = Path(tmp) / "plain"
        stage1 = Path(tmp) / "stage1.net.xml"
        _netconvert(["--osm-files", str(osm), *OSM_RECIPE, "--plain-output-prefix", str(plain), "-o", str(stage1)])
        if not ways:
            os.replace(stage1, out)
            return out
        edg = Path(f"{plain}.edg.xml")
        _add_parking_strips(edg, ways)
        # connections and lights are recomputed for the changed lanes (the recipe's joins are already in the plain XML)
        stage2 = (
            "--no-turnarounds", "true", "--offset.disable-normalization", "true", "--tls.discard-simple", "true",
            *JUNCTION_SHAPE,  # the plain XML keeps no junction radius: the shapes are computed again
        )  # fmt: skip
        _netconvert(["-n", f"{plain}.nod.xml", "-e", str(edg), "-t", f"{plain}.typ.xml", *stage2, "-o", str(out)])
    return out


def source_checksum(name: str) -> str:
    """sha256 of the OSM text and the build recipe (what a cached network is keyed by)."""
    blob = osm_text(name) + "\n" + " ".join(OSM_RECIPE) + f"\nstrip={PARKING_STRIP_WIDTH_M}"
    return hashlib.sha256(blob.encode()).hexdigest()


def cache_dir() -> Path:
    """``$IDDQN_CITYNET_CACHE``, else ``~/.cache/iddqn-sumo/citynets``."""
    env = os.environ.get("IDDQN_CITYNET_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "iddqn-sumo" / "citynets"


def citynet(name: str, folder: Path | None = None) -> Path:
    """The built network of city net ``name``, from the cache (built on first use, keyed by its checksum)."""
    target = (folder or cache_dir()) / f"{name}-{source_checksum(name)[:12]}"
    net = target / f"{name}.net.xml"
    if not net.exists():
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{name}-", dir=target.parent))
        try:
            build_citynet(name, tmp)
            if not net.exists():  # another process may have finished first
                os.replace(tmp, target)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    return net


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0].startswith("-"):
        print("usage: python -m sumo_scenarios.citynets OUT_DIR [NAME ...]", file=sys.stderr)
        return 2
    out_dir, names = Path(args[0]), args[1:] or list(CITYNETS)
    for name in names:
        print(build_citynet(name, out_dir))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
