"""A stuck agent's vehicle (issue 29, ``run.on_stuck``), against real SUMO: taken off the network (the
default, as SUMO's time-to-teleport takes a stuck car out of the way) or handed back to SUMO's driver,
it does not hold the automated vehicles queued behind it; held ("hold") it stands where it stopped."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.config import Config
from sumo_acodwa.sim import backend as be

QUEUE = Path(__file__).resolve().parent / "data" / "fleet" / "queue.sumocfg"


def _run(on_stuck: str, until_s: float = 55.0) -> tuple[Fleet, dict[str, tuple[float, float]], list[str]]:
    """queue.sumocfg: the first automated vehicle ``auto.0``, standing in the queue behind the car that
    stops, ends "stuck" (as the run's stuck rule ends it); the fleet drives on to ``until_s``. The fleet,
    where ``auto.0`` was at the last step it was in the simulation, and the steps it was seen after."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(QUEUE), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c, Config().with_overrides({"run.on_stuck": on_stuck}))
        ended = False
        seen_after: list[str] = []
        last: dict[str, tuple[float, float]] = {}
        while c.simulation.getTime() < until_s and not fleet.done:
            fleet.step()
            a = fleet.active.get("auto.0")
            if not ended and a is not None and a.snap is not None and a.snap.time_s > 3.0 and abs(a.snap.ego.v) < 0.05:
                a._finish("stuck")      # what Termination's stuck rule makes of it
                ended = True
            if "auto.0" in c.vehicle.getIDList():
                last["auto.0"] = c.vehicle.getPosition("auto.0")
                if ended:
                    seen_after.append(f"{c.simulation.getTime():.1f}")
            c.simulationStep()
        assert ended, "auto.0 never stood in the queue"
        fleet.close()
        return fleet, last, seen_after
    finally:
        c.close()


@pytest.mark.sumo
def test_a_stuck_agent_removed_lets_the_queue_behind_it_on():
    """run.on_stuck = "remove" (the default): auto.0 leaves the network in the step after it ends stuck,
    its summary says "stuck" and "removed", and the two automated vehicles queued behind it reach their
    goals without a contact."""
    assert Config().run.on_stuck == "remove"
    fleet, _, seen_after = _run("remove")
    rows = {r["ego"]: r for r in fleet.summaries()}
    assert rows["auto.0"]["end_reason"] == "stuck" and rows["auto.0"]["end_detail"] == "removed"
    assert len(seen_after) <= 1, seen_after      # the removal is applied by the next simulation step
    for vid in ("auto.1", "auto.2"):
        assert rows[vid]["end_reason"] == "goal", rows[vid]
        assert rows[vid]["collision"] in (False, 0, "0", "False")


@pytest.mark.sumo
def test_a_stuck_agent_released_is_driven_on_by_sumo_and_hold_keeps_it_standing():
    """"release": SUMO's driver takes auto.0 on (it moves on from where it stood; end_detail "released")
    and the agents behind it reach their goals; "hold": auto.0 stands where it stopped to the end."""
    fleet, last, seen_after = _run("release")
    rows = {r["ego"]: r for r in fleet.summaries()}
    assert rows["auto.0"]["end_reason"] == "stuck" and rows["auto.0"]["end_detail"] == "released"
    assert all(rows[v]["end_reason"] == "goal" for v in ("auto.1", "auto.2")), rows
    held, held_last, held_seen = _run("hold", until_s=20.0)
    hrows = {r["ego"]: r for r in held.summaries()}
    assert hrows["auto.0"]["end_reason"] == "stuck" and hrows["auto.0"]["end_detail"] == ""
    assert held_seen and float(held_seen[-1]) >= 19.8           # still there at the end
    stood = held_last["auto.0"]
    assert stood[0] < 112.0 - 4.0                              # behind the car that stopped at 112 m
    # released, SUMO drove it on well past the place it stood held
    assert not seen_after or last["auto.0"][0] > stood[0] + 20.0, (last, stood)
