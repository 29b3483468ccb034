"""Two automated vehicles crossing at a junction (issue 29), against real SUMO: the one with right of way goes
first without slowing, cruising every step; the other holds short of the junction at its yield line
(sim/fleet_junction.py) and cruises too; both reach their goals, their bodies metres apart."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from berlin_autos import drive_pair, start_berlin
from sumo_bodies import body, body_gap

from sumo_acodwa import Fleet
from sumo_acodwa.geometry import Rect
from sumo_acodwa.planning.cruise import CRUISE
from sumo_acodwa.sim import backend as be

JUNCTION = Path(__file__).resolve().parent / "data" / "fleet" / "junction.sumocfg"
#: the minor road's lanes x in [3.5, 7.0] (S2C_0, C2N_0), the main road's y in [-7.0, -3.5] (W2C_0, C2E_0)
MINOR_LANE_X = (3.5, 7.0)
MAIN_LANE_Y = (-7.0, -3.5)


def _corners(r: Rect) -> np.ndarray:
    c, s = math.cos(r.yaw), math.sin(r.yaw)
    return np.array([(r.cx + a * c - b * s, r.cy + a * s + b * c)
                     for a in (-0.5 * r.length, 0.5 * r.length) for b in (-0.5 * r.width, 0.5 * r.width)])


@pytest.mark.sumo
def test_the_car_with_right_of_way_goes_first_and_both_cruise():
    """junction.sumocfg: ``major`` on the main road and ``minor`` on the minor road would reach the crossing at
    t = 7.4 s at their start speeds. ``major`` (links "M") goes: it reaches the top speed and keeps it through
    the junction, every step it asks the cruise for cruised (on main's code the cruise declined 13 steps for
    ``minor``, whom it predicted crossing its way at its speed, and the DWA slowed it to 13.3 m/s), and it has
    left the minor road's lanes before ``minor``'s body enters the main road's. ``minor`` yields: it holds short
    at its yield line (the pair decided once) and then crosses, no step declined for a vehicle (main: 26). The
    least exact gap between the two bodies is several metres; both reach their goals."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(JUNCTION), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c)
        rows: dict[str, list[dict]] = {"major": [], "minor": []}
        gaps, major_out_s, minor_in_s, yielded = [], math.inf, math.inf, set()
        while not fleet.done and c.simulation.getTime() < 40.0:
            fleet.step()
            crossings = getattr(fleet, "crossings", None)
            yielded.update((vid, y.to) for vid, y in (crossings.lines.items() if crossings is not None else ()))
            for vid, a in fleet.active.items():
                if a.last_row is not None:
                    rows[vid].append(dict(a.last_row))
            c.simulationStep()
            ids, t = c.vehicle.getIDList(), float(c.simulation.getTime())
            if "major" in ids and "minor" in ids:
                ma, mi = body(c, "major"), body(c, "minor")
                gaps.append(body_gap(c, "major", "minor"))
                if math.isinf(major_out_s) and _corners(ma)[:, 0].min() > MINOR_LANE_X[1]:
                    major_out_s = t
                if math.isinf(minor_in_s) and _corners(mi)[:, 1].max() > MAIN_LANE_Y[0]:
                    minor_in_s = t
        agents = {a.ego_id: a for a in fleet.agents}
        decided = getattr(getattr(fleet, "crossings", None), "decided", 0)
        fleet.close()
    finally:
        c.close()
    assert {a.end_reason for a in agents.values()} == {"goal"}
    assert not any(r["collision"] for rs in rows.values() for r in rs)
    assert min(gaps) >= 4.0, min(gaps)
    assert major_out_s < minor_in_s, (major_out_s, minor_in_s)
    major, minor = agents["major"].ctrl.cruise, agents["minor"].ctrl.cruise
    assert major is not None and minor is not None
    assert major.declined["vehicle"] == 0 and minor.declined["vehicle"] == 0, (major.declined, minor.declined)
    # major: at the top speed from when it reaches it until its goal comes in reach, every step cruised
    top = next(i for i, r in enumerate(rows["major"]) if float(r["speed_mps"]) >= 13.8)
    through = [r for r in rows["major"][top:] if float(r["dist_to_goal_m"]) > 70.0]
    assert len(through) > 40 and all(r["recovery"] == CRUISE for r in through)
    assert min(float(r["speed_mps"]) for r in through) >= 13.8
    # minor held short: slow before the junction while major crossed, its front never past its yield line then
    held = [r for r in rows["minor"] if float(r["time_s"]) < major_out_s - 0.1]
    assert min(float(r["speed_mps"]) for r in held) < 6.0
    assert max(float(r["y_m"]) for r in held) + 2.25 < -11.0
    assert yielded == {("minor", "major")} and decided == 1


#: two routes of the fleet benchmark's seed 1 (``auto_3``, ``auto_7``): right turns at node 1560592828 from
#: opposite approaches (links "m", not foes), the one into the street the other comes out of
RIGHT_TURNS = {"auto_3": ["24733698#0", "71028777#0", "71028777#2", "142575692#3", "142575692#5", "142575692#6"],
               "auto_7": ["-71028777#0", "24733698#1", "143308546#6", "143308546#7"]}


@pytest.mark.sumo
def test_agents_passing_at_a_junction_on_links_that_are_not_foes():
    """real_berlin with two agents of the fleet benchmark (seed 1) that turn right at node 1560592828 from
    opposite approaches and pass each other there: each is among the other's passing peers
    (``Crossings.passing``: links that are not foes, from different roads into different roads), neither
    yields, and the cruise leaves the other to its safety check. The steps its corridor check declined for a
    vehicle in the first 20 s: at most 10 each (8 and 5; main's code, which found each one's predicted body
    within ``dwa.dist_threshold_m + cruise.moving_margin_m`` of the other's corridor: 29 and 19, though their
    bodies never came within 9 m); the two keep ``dwa.dist_threshold_m`` from each other by exact geometry, no
    contact."""
    from sumo_acodwa.config import Config
    c = start_berlin({vid: RIGHT_TURNS[vid] for vid in ("auto_3", "auto_7")}, {"auto_3": 0.6, "auto_7": 1.4}.__getitem__)
    passed: set[tuple[str, str]] = set()
    yielded: set = set()

    def crossings_seen(fleet) -> None:
        crossings = getattr(fleet, "crossings", None)
        if crossings is not None:
            passed.update((k, p) for k, v in crossings.passing.items() for p in v)
            yielded.update(crossings.lines)
    try:
        gaps, hits, declined = drive_pair(c, ("auto_3", "auto_7"), 20.0, crossings_seen)
    finally:
        c.close()
    assert hits == 0 and min(gaps) >= Config().dwa.dist_threshold_m, min(gaps)
    assert all(d["vehicle"] <= 10 for d in declined.values()) and len(declined) == 2, declined
    assert passed == {("auto_3", "auto_7"), ("auto_7", "auto_3")} and not yielded
