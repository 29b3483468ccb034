"""Automated vehicles off the lanes, against real SUMO: a vehicle moveToXY puts off every lane (lane "")
is in no other vehicle's context subscription results, so a scene reads the vehicles other scenes of
the simulation command (sim/scene.py ``_COMMANDED``) that its subscription leaves out. Seen in the
penetration study (real_berlin_mixed, 100 %, seed 29000): an agent turning wide in the junction stood
0.45 m behind another, which backed into it, blind to it."""

from __future__ import annotations

import pytest

from sumo_acodwa.sim.scene import CMD_GET_VEHICLE_VARIABLE, front_to_centre


@pytest.mark.sumo
def test_a_commanded_vehicle_off_the_lanes_is_seen_by_the_other_scenes(queue_scenes):
    """queue.sumocfg at 3 s: auto.0 on the eastbound lane, auto.1 8 m behind it. auto.1's scene puts
    it 3 m right of the lane's centre (1.4 m beyond the kerb): SUMO's context results of auto.0 lose
    it, auto.0's scene still has it, where SUMO has it; a vehicle moved off the lanes by a plain
    moveToXY, no scene's, is not read (only the simulation's own agents are)."""
    b, sa, sb = queue_scenes
    c = b.conn
    ax, ay, _ = sa.ego_pose()
    for dy, lane_expected in ((0.0, "AB_0"), (-3.0, "")):
        sb.place(ax - 8.0, ay + dy, 0.0, 5.0)
        c.simulationStep()
        assert c.vehicle.getLaneID("auto.1") == lane_expected
        in_context = "auto.1" in (c.vehicle.getContextSubscriptionResults("auto.0") or {})
        assert in_context == (lane_expected != "")          # SUMO's own subscription loses it off the lanes
        mv = sa.moving()
        assert "auto.1" in mv.ids
        k = mv.ids.index("auto.1")
        fx, fy = c.vehicle.getPosition("auto.1")
        cx, cy, _ = front_to_centre(fx, fy, c.vehicle.getAngle("auto.1"), 4.5)
        assert (mv.centre[k, 0], mv.centre[k, 1]) == pytest.approx((cx, cy), abs=1e-6)
        assert cy == pytest.approx(ay + dy, abs=1e-6)
    # "lead" moved off the lanes by the user, not by a scene: SUMO's results lose it, and so does the scene
    c.vehicle.subscribeContext("auto.0", CMD_GET_VEHICLE_VARIABLE, 60.0, [0x42])
    lx, ly = c.vehicle.getPosition("lead")
    c.vehicle.moveToXY("lead", "", -1, lx, ly - 4.0, 90.0, keepRoute=2)
    c.simulationStep()
    assert c.vehicle.getLaneID("lead") == ""
    assert "lead" not in sa.moving().ids
