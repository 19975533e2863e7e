"""Errors the toolkit raises for bad input.

Every error here carries a one-line message that says what is wrong and how to fix it. Command-line entry points
print ``str(error)`` on one line and exit non-zero (``--debug`` shows the traceback); library code lets them
propagate as ordinary exceptions.
"""

from __future__ import annotations


class IddqnSumoError(Exception):
    """Base class of the toolkit's own errors (bad input, not bugs)."""

    exit_code = 2


class ConfigError(IddqnSumoError, ValueError):
    """A configuration value, file or preset is invalid."""


class ScenarioError(IddqnSumoError, ValueError):
    """A scenario name or network file cannot be used."""


class SimulationError(IddqnSumoError, RuntimeError):
    """The SUMO simulation cannot be started or used as asked."""


class RecordingError(IddqnSumoError, ValueError):
    """A human recording is missing, truncated, corrupted or of another format."""


class SumoFault(SimulationError):
    """SUMO raised inside a running simulation (a crash, not bad input); the env restarts it and truncates."""
