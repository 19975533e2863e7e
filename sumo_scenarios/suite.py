"""Graded test suites: "generalises" as a curve over held-out scenarios of growing distance from training.

A suite is an ordered tuple of :class:`SuiteItem`; ``python -m iddqn_sumo.evaluate --suite NAME --run RUN``
evaluates a run on each item with the item's own seeds and writes one table, and
``python -m analysis generalisation STUDY_OUT`` draws return against the items' levels per method.

The ``generalisation`` suite (issue 15), from the training env outwards; each item's difficulty row comes from
``python -m sumo_scenarios stats`` and its probe row from ``python -m sumo_scenarios probe`` (docs/scenarios.md):

0. residential with held-out seeds: the training network and settings, episode seeds from 2,000,000 on (training
   resets with the run seed once, then continues its own generator; the evaluator's default seeds start at
   1,000,000), so the traffic, animals and light are new draws;
1. residential with held-out routes: every ego route goes through a junction movement that training routes never
   take (one movement per junction of three or more roads is held out; ``iddqn_sumo.route_split``,
   docs/scenarios.md section 4a);
2. mountain: a new network (hairpins of R 16 m, 3.4 m lanes, denser traffic, more animals and night) drawn like
   the training env;
3. coastal: a new network (tight S-bends, 3.2 m lanes, more traffic, night and noise) that also looks different
   (dashed centre line only, sand and posts beside the road, noisy, dimmer days).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SuiteItem:
    level: int
    """Position on the suite's difficulty axis (0 = closest to training)."""
    label: str
    """Short description for tables and plots."""
    scenario: str
    """Scenario name."""
    seed_base: int
    """Seed of the item's first episode (episode i uses seed_base + i)."""


SUITES: dict[str, tuple[SuiteItem, ...]] = {
    "generalisation": (
        SuiteItem(0, "residential, held-out seeds", "residential", 2_000_000),
        SuiteItem(1, "residential, held-out routes", "residential_routes", 3_000_000),
        SuiteItem(2, "mountain: new network", "mountain", 4_000_000),
        SuiteItem(3, "coastal: new network and look", "coastal", 5_000_000),
    ),
}


def suite(name: str) -> tuple[SuiteItem, ...]:
    """The items of a suite; an unknown name is a ValueError that lists the known ones."""
    if name not in SUITES:
        raise ValueError(f"unknown suite {name!r}; known suites: {', '.join(SUITES)}")
    return SUITES[name]
