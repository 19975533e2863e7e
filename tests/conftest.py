"""Shared fixtures. Tiers: pure unit tests need neither SUMO nor networks; tests marked ``sumo`` start libsumo."""

from __future__ import annotations

import os

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
