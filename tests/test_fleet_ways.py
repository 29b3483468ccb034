"""Agents predict each other along the ways they publish (sim/agent.py ``_publish``, sim/scene.py), not along the
lane SUMO maps a moveToXY'd car on, against real SUMO."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.sim import backend as be

MERGE = Path(__file__).resolve().parent / "data" / "mutual" / "merge.sumocfg"


def _off_polyline(p: np.ndarray, line: np.ndarray) -> float:
    """Distance [m] from the point ``p`` to the polyline ``line (N, 2)``."""
    a, b = line[:-1], line[1:]
    d = b - a
    u = np.clip(((p - a) * d).sum(1) / np.maximum((d * d).sum(1), 1e-12), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + u[:, None] * d - p).T)))


@pytest.mark.sumo
def test_an_agent_is_predicted_along_the_way_it_published():
    """merge.sumocfg: a few seconds in, agent b's scene holds a's published way (its route ahead),
    predicts a along it (the path prediction holds for a, and a's predicted centre 2 s on lies on that way)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(MERGE), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c)
        while c.simulation.getTime() < 4.0:
            fleet.step()
            c.simulationStep()
        agents = {a.ego_id: a for a in fleet.agents}
        world = agents["b"]._world
        way = world.ways["a"]
        assert way.shape[1] == 2 and len(way) > 50
        moving = agents["b"].scene.moving()
        k = list(moving.ids).index("a")
        assert moving.paths is not None and bool(moving.paths.has[k])
        ahead = moving.motion(np.array([2.0]))[k, 0, :2] + moving.centre[k]
        assert _off_polyline(ahead, way) < 0.3
        fleet.close()
    finally:
        c.close()
