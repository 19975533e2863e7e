"""Learning agents, one module per algorithm whose update reads top to bottom."""

from .iddqn import IDDQNAgent, IDDQNConfig

__all__ = ["IDDQNAgent", "IDDQNConfig"]
