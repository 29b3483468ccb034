"""The scene's context results read once a simulation step (sim/scene.py ``Scene.context``), against real
SUMO: the moving vehicles and the watch read what SUMO's subscription gives, and a step later what it
gives then."""

from __future__ import annotations

import pytest


@pytest.mark.sumo
def test_the_context_results_are_read_once_a_step_and_afresh_after_the_next(queue_scenes, monkeypatch):
    b, sa, _ = queue_scenes
    c = b.conn
    calls: list[str] = []
    read = c.vehicle.getContextSubscriptionResults

    def counted(vid):
        calls.append(vid)
        return read(vid)

    monkeypatch.setattr(c.vehicle, "getContextSubscriptionResults", counted)
    for _ in range(3):
        direct = read("auto.0")
        got = sa.context()
        assert got == direct and "auto.1" in got
        mv = sa.moving()                       # the moving vehicles read the same results
        assert sa.context() is got and calls == ["auto.0"]
        standing = sa.static_vehicles.keys() | sa.off_road_stopped
        assert set(mv.ids) == {v for v in direct if v != "auto.0" and v not in standing} and "block" in standing
        fx, fy = c.vehicle.getPosition("auto.1")
        assert got["auto.1"][0x42] == pytest.approx((fx, fy))   # VAR_POSITION: SUMO's at this step
        calls.clear()
        c.simulationStep()                     # SUMO moves on: the next read is its new results
