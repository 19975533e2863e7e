"""iddqn-sumo: Interactive Double DQN with human interventions, on SUMO through libsumo.

Importing the package registers the gymnasium ids ``iddqn_sumo/Residential-v0``, ``iddqn_sumo/Coastal-v0`` and
``iddqn_sumo/Custom-v0`` (which takes ``net_file=PATH``).
"""

from __future__ import annotations

import gymnasium as gym

__version__ = "0.1.0"

_ENTRY = "iddqn_sumo.env:DrivingEnv"
ENV_IDS = ("iddqn_sumo/Residential-v0", "iddqn_sumo/Coastal-v0", "iddqn_sumo/Custom-v0")


def _register() -> None:
    specs = {
        "iddqn_sumo/Residential-v0": {"scenario": "residential"},
        "iddqn_sumo/Coastal-v0": {"scenario": "coastal"},
        "iddqn_sumo/Custom-v0": {"scenario": None},
    }
    for env_id, kwargs in specs.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=_ENTRY, kwargs=kwargs, disable_env_checker=False)


_register()
