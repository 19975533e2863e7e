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


SCENARIOS: dict[str, ScenarioSpec] = {
    "residential": ScenarioSpec(
        name="residential",
        net_file=ROOT / "residential" / "residential.net.xml",
        split="train",
        description="neighbourhood: junctions, bends of varying radius, two-way streets, parking lanes",
        animal_rate_per_min=2.0,
        light_probabilities=(0.5, 0.3, 0.2),
    ),
    "coastal": ScenarioSpec(
        name="coastal",
        net_file=ROOT / "coastal" / "coastal.net.xml",
        split="test",
        description="long winding two-lane coastal road with oncoming traffic (test only)",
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
    name = net_file.name.removesuffix(".xml").removesuffix(".net")
    return ScenarioSpec(
        name=name,
        net_file=net_file,
        split="custom",
        description=f"user network {net_file}",
        animal_rate_per_min=CUSTOM_ANIMAL_RATE_PER_MIN,
        light_probabilities=CUSTOM_LIGHT_PROBABILITIES,
    )
