"""The moving vehicles' rows the agents of one simulation share (sim/rows.py ``VehicleRows``, issue 29
scale), against real SUMO: a vehicle's row (rectangle, velocity, path prediction) is made once for the
scenes of a step that see it with the same inputs, and every moving set a scene hands its agent is,
array for array, the one its rows make unshared."""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.rows import RowInput, VehicleRows

pytestmark = pytest.mark.sumo

FLEET = Path(__file__).resolve().parent / "data" / "fleet" / "fleet.sumocfg"

#: the path prediction's arrays of one row a point (padded by the last point beyond its own)
PADDED = ("pts", "s", "head")


def assert_same_set(got: ShapeSet, want: ShapeSet) -> None:
    """Equal, field for field (the paths' points up to each row's own number of them)."""
    assert got.ids == want.ids and got.kinds == want.kinds
    for f in fields(ShapeSet):
        if f.name in ("ids", "kinds", "paths"):
            continue
        a, b = getattr(got, f.name), getattr(want, f.name)
        assert a.shape == b.shape and np.array_equal(a, b), f.name
    assert (got.paths is None) == (want.paths is None)
    if got.paths is None or want.paths is None:
        return
    for f in fields(got.paths):
        a, b = getattr(got.paths, f.name), getattr(want.paths, f.name)
        if f.name in PADDED:
            for r, m in enumerate(want.paths.npts):
                assert np.array_equal(a[r, :m], b[r, :m]), (f.name, r)
        else:
            assert a.shape == b.shape and np.array_equal(a, b), f.name


def test_rows_made_once_for_scenes_that_see_them_alike():
    """fleet.sumocfg: three automated vehicles east, three cars SUMO drives west on one street, 12 s.
    Every scene reads the fleet's one :class:`VehicleRows`; each moving set it gives equals the set a
    fresh :class:`VehicleRows` makes of the same rows (every row made anew); the three agents see one
    another and the cars, so rows are taken from the step's sets (the cars' for every agent, an
    agent's own until it publishes its way in the step) and fewer made than asked for."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(FLEET), *be.SUMO_DEFAULTS, "--seed", "42"])
    compared = 0
    shared: VehicleRows | None = None
    try:
        fleet = Fleet(c)
        while not fleet.done and c.simulation.getTime() < 12.0:
            fleet.step()
            scenes = [a.scene for a in fleet.active.values() if a.scene is not None]
            if shared is None and scenes:
                shared = scenes[0].rows
                made, before = shared.shapes, shared.made + shared.taken

                def checked(rows: list[RowInput], _made=made) -> ShapeSet:
                    nonlocal compared
                    out = _made(rows)
                    assert_same_set(out, VehicleRows().shapes(rows))
                    compared += len(rows)
                    return out

                shared.shapes = checked      # type: ignore[method-assign]
            assert all(s.rows is shared for s in scenes)
            c.simulationStep()
        fleet.close()
        if fleet.pending_move:
            c.simulationStep()
    finally:
        c.close()
    assert shared is not None and compared >= 200, compared
    assert shared.made + shared.taken - before == compared
    assert shared.taken > 0.3 * compared, (shared.made, shared.taken)
