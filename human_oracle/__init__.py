"""Human sources for interventions and demonstrations.

Every source is a policy ``act(obs, info) -> int`` over the env's discrete steering actions; the scripted driver
(:class:`~human_oracle.scripted.ScriptedDriver`) stands in for a person in automated runs.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np

from .scripted import DriverConfig, ScriptedDriver


@runtime_checkable
class HumanPolicy(Protocol):
    """What every human source implements."""

    def act(self, obs: dict[str, np.ndarray], info: dict[str, Any]) -> int:
        """The discrete steering action this human takes now."""
        ...

    def reset(self, seed: int | None = None) -> None:
        """Forget the past at an episode start."""
        ...


__all__ = ["DriverConfig", "HumanPolicy", "ScriptedDriver"]
