"""An ego its scene placed off every lane is still seen by the other egos (sim/scene.py,
``Scene._off_lane_egos``), against real SUMO: SUMO's context subscription gathers vehicles by their
lanes, and a vehicle ``moveToXY`` put off the road is on none."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import Scene

HEADON = Path(__file__).resolve().parent / "data" / "fleet" / "headon.sumocfg"


@pytest.mark.sumo
def test_an_ego_off_every_lane_is_seen_by_the_other():
    """headon.sumocfg's two vehicles, each driven by a Scene: ``west`` placed 4.5 m beside the
    street (off every lane: SUMO gives it no lane and leaves it out of ``east``'s context results),
    ``east`` 8 m from it. ``east``'s moving obstacles hold ``west`` where it stands, heading west,
    at constant velocity (no lane path); once ``west`` is back on its lane the subscription has it."""
    b = be.start(["-c", str(HEADON), *be.SUMO_DEFAULTS])
    try:
        c = b.conn
        while not {"east", "west"} <= set(c.vehicle.getIDList()):
            be.step(b)
        area = DrivableArea.box(0.0, -10.0, 200.0, 10.0)
        east, west = Scene(b, "east", area, 60.0), Scene(b, "west", area, 60.0)
        east.place(92.0, -1.75, 0.0, 0.0)
        west.place(100.0, 6.25, math.pi, 1.0)
        be.step(b)
        assert c.vehicle.getLaneID("west") == ""
        assert "west" not in (c.vehicle.getContextSubscriptionResults("east") or {})
        seen = east.moving()
        assert "west" in seen.ids
        k = seen.ids.index("west")
        assert seen.centre[k].tolist() == pytest.approx([100.0, 6.25], abs=0.01)
        assert seen.vel[k].tolist() == pytest.approx([-1.0, 0.0], abs=0.01)
        assert seen.paths is None or not seen.paths.has[k]
        west.place(100.0, 1.75, math.pi, 1.0)
        be.step(b)
        assert c.vehicle.getLaneID("west") == "BA_0"
        assert "west" in (c.vehicle.getContextSubscriptionResults("east") or {}) and "west" in east.moving().ids
    finally:
        b.close()
