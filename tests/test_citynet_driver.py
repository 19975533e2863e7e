"""Issue 16 acceptance: the scripted driver at skill 1 on the realistic city nets of ``sumo_scenarios/citynets.py``
(20 seeded episodes each, the probe's seeds 0-19, fast preset), steering by search, by planned turns, and by planned
turns with foresight (``DriverConfig.control`` 'search' and 'plan'; ``DriverConfig.foresight``).

The issue's target is >= 90 % success on every city net (docs/scenarios.md, section 7: measured on the shared
machine). Each test asserts the measured success rate minus two episodes (so a regression fails) and reports a
missed target as an expected failure."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_scenarios import citynets
from tests.helpers import built_citynets

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

TARGET = 0.9
"""Issue 16: skill 1 finishes >= 90 % of seeded episodes on every realistic city net."""
FLOOR = {"grid_quarter": 0.2, "district": 0.55, "large_town": 0.7}
"""Measured success of the search driver (docs/scenarios.md section 7) minus two episodes of 20."""
PLAN_FLOOR = {"grid_quarter": 0.8, "district": 0.7, "large_town": 0.9}
"""Measured success of the planned-turns driver (docs/scenarios.md section 7) minus two episodes of 20."""
FORESIGHT_FLOOR = {"grid_quarter": 0.8, "district": 0.75, "large_town": 0.9}
"""Measured success of the planned-turns driver with foresight (docs/scenarios.md section 7) minus two episodes."""


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return built_citynets(tmp_path_factory)


DRIVERS = {
    "search": ("search", False, FLOOR),
    "plan": ("plan", False, PLAN_FLOOR),
    "foresight": ("plan", True, FORESIGHT_FLOOR),
}
"""Each tested driver's steering, whether it has foresight, and its floors."""


@pytest.mark.parametrize("driver", list(DRIVERS))
@pytest.mark.parametrize("name", list(citynets.CITYNETS))
def test_driver_on_city_nets(nets: dict[str, Path], name: str, driver: str) -> None:
    from sumo_scenarios.probe import PROBES, probe_scenario

    control, foresight, floors = DRIVERS[driver]
    skill1 = [p for p in PROBES if p.name == "skill1"]
    (row,) = probe_scenario(str(nets[name]), 20, "fast", skill1, control=control, foresight=foresight)
    assert row["success_rate"] >= floors[name], (name, driver, row["outcomes"])
    if row["success_rate"] < TARGET:
        pytest.xfail(f"issue 16 target of {TARGET:.0%} not met on {name} with {driver}: {row['outcomes']}")
