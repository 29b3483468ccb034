"""The moving vehicles' lane paths the agents of one simulation share (sim/scene.py ``LanePaths``, issue 29
scale), against real SUMO: each vehicle's path is made once per simulation step for all agents, and every
path an agent's prediction is given is the one unshared paths, read afresh, give."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import LanePaths

pytestmark = pytest.mark.sumo

FLEET = Path(__file__).resolve().parent / "data" / "fleet" / "fleet.sumocfg"


def test_paths_made_once_a_step_equal_unshared_ones():
    """fleet.sumocfg: three automated vehicles east, three cars SUMO drives west on one street, 12 s.
    Every agent's scene reads the fleet's one :class:`LanePaths`; in each step, every path it handed an
    agent equals, point for point, the one a new :class:`LanePaths` reads from SUMO for the same vehicle,
    lane, position and reach in that step (still in the simulation); and it made each path once a step, however many
    agents see the vehicle (the agents' scenes ask for a vehicle's path only when its row's inputs are new in the
    step: ``VehicleRows.row_of``, so they ask for fewer paths than they see vehicles)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(FLEET), *be.SUMO_DEFAULTS, "--seed", "42"])
    asked = made = compared = seen = 0
    keyed: set[tuple] = set()
    try:
        fleet = Fleet(c)
        shared: LanePaths | None = None
        calls: list[tuple[tuple, np.ndarray | None]] = []
        while not fleet.done and c.simulation.getTime() < 12.0:
            calls.clear()
            fleet.step()
            scenes = [a.scene for a in fleet.active.values() if a.scene is not None]
            if shared is None and scenes:
                shared = scenes[0].paths
                make, path = shared._path, shared.path

                def counted_make(*args, _make=make):
                    nonlocal made
                    made += 1
                    return _make(*args)

                def counted_path(*args, _path=path, _paths=shared):
                    nonlocal asked
                    asked += 1
                    out = _path(*args)
                    calls.append((args, out))
                    keyed.add((_paths._key, args))   # (a vehicle removed within the step: a new step key)
                    return out

                shared._path, shared.path = counted_make, counted_path
            assert all(s.paths is shared for s in scenes)
            seen += sum(len(s.context()) for s in scenes)
            fresh = LanePaths(c, fleet.b.error)
            present = set(c.vehicle.getIDList())      # (an agent at its goal has removed its vehicle)
            for args, out in calls:
                if args[0] not in present:
                    continue
                own = fresh.path(*args)
                assert (own is None) == (out is None), args
                if out is not None:
                    assert np.array_equal(own, out), args
                    compared += 1
            c.simulationStep()
        fleet.close()
        if fleet.pending_move:
            c.simulationStep()
    finally:
        c.close()
    assert compared >= 200 and shared is not None
    assert 0 < made == len(keyed) <= asked < seen, (made, len(keyed), asked, seen)
