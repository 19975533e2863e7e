"""Shared fixtures. Tiers: pure unit tests need neither SUMO nor networks; tests marked ``sumo`` start libsumo."""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")


@pytest.fixture
def one_torch_thread() -> Iterator[None]:
    """One torch thread for the test (then the old count): on a shared 2-core machine two threads run small models
    ~10x slower. A module that wants it for every test says
    ``pytestmark = pytest.mark.usefixtures("one_torch_thread")``."""
    import torch

    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)
