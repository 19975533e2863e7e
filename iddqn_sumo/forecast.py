"""What the simulation says the traffic will do: a forked look ahead for a driver with foresight (issue 16).

A human driver in a roundabout predicts the other cars by their lanes, their turn signals and how traffic goes;
a scripted driver's constant-velocity guess does not (docs/scenarios.md, section 7). :class:`EnvForecast` asks the
simulation itself: it forks the running env (:meth:`~iddqn_sumo.env.DrivingEnv.fork`: SUMO's state and every
Python-side piece, restored bit-identically afterwards), drives the ego ahead with commands the caller chooses, and
records where every background vehicle went, so the other cars react to that ego as they would. It only reads the
env's public state and steps it; it never talks to SUMO itself.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .scenario import WAYPOINT_SPACING_M

Steer = Callable[[dict[str, Any], int], int]
"""The ego's action at step ``i`` of a forecast, from the info the fork returned before it."""


class EnvForecast:
    """Forecasts of one running :class:`~iddqn_sumo.env.DrivingEnv` (``DrivingEnv`` is not imported: any env with
    ``fork``, ``step``, ``traffic`` and ``route`` will do)."""

    def __init__(self, env: Any) -> None:
        self.env = env

    def vehicles(self, info: dict[str, Any], steer: Steer, steps: int) -> np.ndarray:
        """World boxes (steps + 1, N, 5: centre x, y (m), yaw (rad), length, width (m)) of the N background vehicles
        on the network now, at each of the next ``steps`` env steps of a fork in which the ego takes
        ``steer(info, i)`` at its ``i``-th step (``info``: the one given for ``i = 0``, then the fork's). A vehicle
        that leaves the network holds its last box, and all hold theirs once the fork ends (a crash, the route's
        end). The env is where it was afterwards."""
        env = self.env
        ids, boxes, _ = env.traffic()
        col = {vid: k for k, vid in enumerate(ids)}
        out = np.empty((steps + 1, len(ids), 5))
        out[0] = boxes
        with env.fork():
            for i in range(steps):
                _, _, term, trunc, info = env.step(steer(info, i))
                out[i + 1] = out[i]
                now, boxes, _ = env.traffic()
                for k, vid in enumerate(now):
                    c = col.get(vid)
                    if c is not None:
                        out[i + 1, c] = boxes[k]
                if term or trunc:
                    out[i + 2 :] = out[i + 1]
                    break
        return out

    def route(self, back_m: float, ahead_m: float) -> np.ndarray:
        """World points (N, 2) of the ego's route from ``back_m`` behind its nearest waypoint to ``ahead_m`` ahead,
        every ``WAYPOINT_SPACING_M``."""
        i = self.env.traffic()[2]
        back, ahead = int(round(back_m / WAYPOINT_SPACING_M)), int(round(ahead_m / WAYPOINT_SPACING_M))
        return np.asarray(self.env.route.waypoints[max(0, i - back) : i + ahead], dtype=np.float64)
