"""Two automated vehicles that wait for each other (issue 29), against real SUMO: the deterministic order of
planning/recovery.py lets one go, the other backs out of its way and stands, and both reach their goals
without touching (exact geometry)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.recovery import goes_first, yield_to_peer
from sumo_acodwa.planning.world import EgoState, Snapshot
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import front_to_centre

MERGE = Path(__file__).resolve().parent / "data" / "mutual" / "merge.sumocfg"


def _min_gap(c) -> float:
    """The smallest exact distance between any two vehicles in the simulation now (negative: none; 0 or
    less would be a contact: overlapping rectangles give 0)."""
    rs = []
    for vid in c.vehicle.getIDList():
        fx, fy = c.vehicle.getPosition(vid)
        L = float(c.vehicle.getLength(vid))
        cx, cy, yaw = front_to_centre(fx, fy, c.vehicle.getAngle(vid), L)
        rs.append(Rect(cx, cy, yaw, L, float(c.vehicle.getWidth(vid)), id=vid))
    ss = ShapeSet.from_rects(rs)
    gap = math.inf
    for r in rs:
        others = np.array([i != r.id for i in ss.ids], bool)
        if others.any():
            sub = ss.subset(others)
            pose = np.array([[r.cx, r.cy, r.yaw]])
            assert not sub.rect_overlaps(pose, r.length, r.width).any(), f"{r.id} touches another vehicle"
            gap = min(gap, float(sub.rect_distance(pose, r.length, r.width).min()))
    return gap


def test_goes_first_is_one_order_for_both():
    """goes_first(a, b) and goes_first(b, a) disagree, whichever rule decides: a car a static obstacle holds
    yields; else the one ahead along the pair's heading goes; level fronts, the smaller id."""
    van = ShapeSet.from_rects([Rect(97.0, -4.8, 0.0, 6.0, 2.2, id="van")])
    held = ("a", (91.3, -3.615, 0.3), 4.5, 1.8)       # 0.28 m behind the van
    free = ("b", (90.2, -1.3, 0.0), 4.5, 1.8)
    assert goes_first(free, held, van) and not goes_first(held, free, van)
    none = ShapeSet.empty()
    ahead = ("z", (95.0, -1.6, 0.0), 4.5, 1.8)
    behind = ("y", (93.0, -4.8, 0.0), 4.5, 1.8)
    assert goes_first(ahead, behind, none) and not goes_first(behind, ahead, none)     # ahead, not the id
    level = ("y", (95.2, -4.8, 0.0), 4.5, 1.8)
    assert goes_first(level, ahead, none) and not goes_first(ahead, level, none)       # level: the smaller id


def test_yield_to_peer_only_in_a_mutual_wait_and_only_the_one_that_does_not_go_first():
    """merge.sumocfg's poses, no SUMO: a (held by the van) yields to b, b yields to nobody; b as a vehicle
    SUMO drives (not in ``peers``), or b standing behind a rather than beside it (a queue: a is not in
    its way), is no mutual wait."""
    van = ShapeSet.from_rects([Rect(97.0, -4.8, 0.0, 6.0, 2.2, id="van")])
    area = DrivableArea.box(0.0, -6.4, 200.0, 0.0)
    a = EgoState(91.3, -3.615, 0.3)
    b = EgoState(90.2, -1.3, 0.0)

    def snap(me: str, ego: EgoState, other: str, o: EgoState, peers=frozenset({"a", "b"}), static=van) -> Snapshot:
        traffic = ShapeSet.from_rects([Rect(o.x, o.y, o.yaw, o.length, o.width, id=other)])
        return Snapshot(10.0, ego, static, traffic, area, (180.0, -1.6), peers=peers, ego_id=me)

    assert yield_to_peer(snap("a", a, "b", b), snap("a", a, "b", b).moving) == "b"
    assert yield_to_peer(snap("b", b, "a", a), snap("b", b, "a", a).moving) == ""
    human = snap("a", a, "b", b, peers=frozenset({"a"}))
    assert yield_to_peer(human, human.moving) == ""
    behind = EgoState(91.3 - 5.2 * math.cos(0.3), -3.615 - 5.2 * math.sin(0.3), 0.3)   # 0.7 m behind a
    q = snap("q", behind, "a", a, static=ShapeSet.empty())     # without the van a, ahead, would go first
    assert yield_to_peer(q, q.moving) == ""
    facing = EgoState(a.x, a.y, a.yaw + math.pi)                 # a turned to face q: each in the other's way
    q = snap("q", behind, "a", facing, static=ShapeSet.empty())
    assert yield_to_peer(q, q.moving) == "a"                      # head to head, level: the smaller id goes


@pytest.mark.sumo
def test_two_agents_waiting_for_each_other_at_a_merge_both_arrive(tmp_path):
    """merge.sumocfg (tests/data/mutual/README.md): a, behind a stopped van with its nose over the line,
    and b beside it in the through lane wait for each other. a (the van holds it) yields: it backs out of
    b's way and stands with wait "yield:b"; b passes, then a. Both reach their goals within the 60 s
    (without the rule a crept back into b's way, b squeezed past after 25 s and a was still behind the van
    at 60 s), and no two vehicles touch at any step (exact geometry)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(MERGE), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c, steps_csv=tmp_path / "steps.csv")
        gap = math.inf
        while not fleet.done and c.simulation.getTime() < 60.0:
            fleet.step()
            c.simulationStep()
            if c.simulation.getTime() > 0.5:      # after the agents are placed at their start poses
                gap = min(gap, _min_gap(c))
        fleet.close()
    finally:
        c.close()
    rows = {r["ego"]: r for r in fleet.summaries()}
    assert rows["a"]["end_reason"] == "goal" and rows["b"]["end_reason"] == "goal", rows
    assert float(rows["b"]["sim_time_s"]) < float(rows["a"]["sim_time_s"])
    assert gap > 0.05, gap
    steps = list(csv.DictReader((tmp_path / "steps.csv").open()))
    waits = {(r["ego_id"], r["wait"]) for r in steps if r["wait"].startswith("yield:")}
    assert waits == {("a", "yield:b")}, waits
    # a backed out of b's way before b went: its yield starts backing up
    first = next(r for r in steps if r["ego_id"] == "a" and r["wait"] == "yield:b")
    assert first["recovery"] == "backup" and float(first["speed_mps"]) < 0.0
