"""The toolkit's SUMO road networks and the registry that names them.

Each scenario lives in a folder of its own with plain SUMO XML sources (``NAME.nod.xml``, ``NAME.edg.xml``,
``NAME.typ.xml``) and the network built from them (``NAME.net.xml``); ``python -m sumo_scenarios build`` rebuilds
the networks with netconvert, ``python -m sumo_scenarios show NAME --out NAME.png`` draws one with sample ego
routes. Any other SUMO ``.net.xml`` can be used by path ("bring your own network"): it gets :data:`CUSTOM`'s
animal rate and light distribution.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent


MARKING_STYLES = ("solid", "dashed", "none")


@dataclass(frozen=True)
class Appearance:
    """How a scenario's roads look in the observation raster. The defaults are the training env's look (every lane
    side a solid line, nothing beside the road); a test scenario may change it so the agent sees something the
    training env never shows. None of it changes what is drivable or what crashes."""

    centre_line: str = "solid"
    """Line between the two directions of a two-way road: 'solid', 'dashed' or 'none'."""
    edge_line: str = "solid"
    """Line at the outer edge of the road (and of parking lanes): 'solid', 'dashed' or 'none'."""
    lane_line: str = "solid"
    """Line between lanes of one direction (a parking lane's inner side included): 'solid', 'dashed' or 'none'."""
    dash_m: tuple[float, float] = (3.0, 6.0)
    """Length of a dash and of the gap after it, for dashed lines (m)."""
    shoulder_m: float = 0.0
    """Width of the band of roadside clutter (sand, gravel) drawn in the drivable channel just outside the drivable
    area; 0 = none (m)."""
    shoulder_level: int = 36
    """Grey level of the clutter in the drivable channel (road is 255); below the scripted driver's road threshold
    of 40, so it reads clutter as not road (grey levels)."""
    shoulder_cover: float = 0.5
    """Share of the band covered by clutter patches (1)."""
    posts_every_m: float = 0.0
    """Roadside posts (delineators, rocks) drawn in the obstacle channel every so many metres along the road edge,
    outside the drivable area; 0 = none (m)."""
    posts_offset_m: float = 1.0
    """How far outside the outer lane edge the posts stand (m)."""

    def __post_init__(self) -> None:
        for name in ("centre_line", "edge_line", "lane_line"):
            if getattr(self, name) not in MARKING_STYLES:
                raise ValueError(f"appearance.{name} must be one of {', '.join(MARKING_STYLES)}")
        if min(self.dash_m) <= 0 or self.shoulder_m < 0 or self.posts_every_m < 0 or self.posts_offset_m < 0:
            raise ValueError("appearance: dash_m must be > 0 and shoulder_m, posts_every_m, posts_offset_m >= 0")
        if not (0 <= self.shoulder_level < 256 and 0 < self.shoulder_cover <= 1):
            raise ValueError("appearance: shoulder_level must lie in [0, 255] and shoulder_cover in (0, 1]")

    @property
    def is_default(self) -> bool:
        return self == Appearance()


@dataclass(frozen=True)
class ScenarioSpec:
    """What a scenario is besides its road network: its purpose, animals and light."""

    name: str
    """Short name (the folder name for built-in scenarios)."""
    net_file: Path
    """The SUMO network (.net.xml)."""
    split: str
    """'train' or 'test': coastal is never used for training."""
    description: str
    """One line for listings."""
    animal_rate_per_min: float
    """Expected animal crossings started ahead of the ego per minute of driving (1/min)."""
    light_probabilities: tuple[float, float, float]
    """Probabilities of day, dusk and night for an episode."""
    traffic_scale: float = 1.0
    """Multiplier on ``traffic.n_vehicles``: the env keeps round(n_vehicles * traffic_scale) vehicles in this
    network (1)."""
    light_noise_extra: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Added to ``light.noise_std`` for day, dusk and night on this scenario (grey levels)."""
    light_intensity_scale: float = 1.0
    """Multiplier on ``light.intensity`` on this scenario, in (0, 1] (1)."""
    appearance: Appearance = Appearance()
    """How the roads look in the raster."""
    route_policy: str = "uniform"
    """Ego routes: 'uniform' (a uniform choice at every junction), 'train' (never a held-out junction movement) or
    'held_out' (only routes through a held-out movement); the split is ``iddqn_sumo.route_split``."""


SCENARIOS: dict[str, ScenarioSpec] = {
    "residential": ScenarioSpec(
        name="residential",
        net_file=ROOT / "residential" / "residential.net.xml",
        split="train",
        description="neighbourhood: junctions, bends of varying radius, two-way streets, parking lanes",
        animal_rate_per_min=2.0,
        light_probabilities=(0.5, 0.3, 0.2),
        route_policy="train",
    ),
    "residential_routes": ScenarioSpec(
        name="residential_routes",
        net_file=ROOT / "residential" / "residential.net.xml",
        split="test",
        description="residential with held-out routes: each goes through a junction movement training never takes",
        animal_rate_per_min=2.0,
        light_probabilities=(0.5, 0.3, 0.2),
        route_policy="held_out",
    ),
    "mountain": ScenarioSpec(
        name="mountain",
        net_file=ROOT / "mountain" / "mountain.net.xml",
        split="test",
        description="mountain village: terraces joined by hairpin switchbacks (R 16 m), 3.4 m lanes (test only)",
        animal_rate_per_min=2.5,
        light_probabilities=(0.4, 0.3, 0.3),
        traffic_scale=1.25,
    ),
    "coastal": ScenarioSpec(
        name="coastal",
        net_file=ROOT / "coastal" / "coastal.net.xml",
        split="test",
        description="cliff-side coastal village: winding 3.2 m lanes, steep lanes, lay-bys, sand and posts by the "
        "road, dashed centre line only (test only)",
        animal_rate_per_min=2.3,
        light_probabilities=(0.25, 0.35, 0.4),
        traffic_scale=1.2,
        light_noise_extra=(5.0, 4.0, 4.0),
        light_intensity_scale=0.9,
        appearance=Appearance(
            centre_line="dashed", edge_line="none", lane_line="none", shoulder_m=2.0, posts_every_m=12.0
        ),
    ),
    "coastal_v0": ScenarioSpec(
        name="coastal_v0",
        net_file=ROOT / "coastal_v0" / "coastal_v0.net.xml",
        split="test",
        description="the first coastal road (the smoke study's test env; easier than residential, issue 15)",
        animal_rate_per_min=1.5,
        light_probabilities=(0.3, 0.45, 0.25),
    ),
}

CUSTOM_ANIMAL_RATE_PER_MIN = 2.0
"""Animal rate of a network given by path (1/min)."""
CUSTOM_LIGHT_PROBABILITIES = (0.5, 0.3, 0.2)
"""Light distribution of a network given by path (day, dusk, night)."""


def custom_spec(net_file: Path) -> ScenarioSpec:
    """The spec of a user's own network."""
    name = net_file.name.removesuffix(".gz").removesuffix(".xml").removesuffix(".net")
    return ScenarioSpec(
        name=name,
        net_file=net_file,
        split="custom",
        description=f"user network {net_file}",
        animal_rate_per_min=CUSTOM_ANIMAL_RATE_PER_MIN,
        light_probabilities=CUSTOM_LIGHT_PROBABILITIES,
    )
