"""The cruise step at corners and tight spots of the road edge (planning/cruise.py, docs/algorithm.md
"Cruising"), against real SUMO on real_berlin with three agents of the fleet benchmark's routes (seed 1):

- at a right turn pure pursuit of the look-ahead point (round the bend) cuts the inside edge, its arc fails
  the safety check, and the cruise pursues a nearer route point instead, which passes it;
- a spot where the route's body comes near the road edge farther ahead than the car can get to before it could
  stop is no reason to decline; where it lies within that reach, the cruise still declines;
- every step keeps ``map.min_clearance_m`` from the road edge, every cruised step the safety check's bound."""

from __future__ import annotations

import math

import numpy as np
import pytest
from berlin_autos import LENGTH, WIDTH, drive_pair, start_berlin

from sumo_acodwa import Fleet
from sumo_acodwa.config import Config
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.cruise import CRUISE
from sumo_acodwa.planning.footprint_clearance import exact_static_clearance

#: the fleet benchmark's routes (seed 1) ``auto_2`` (a right turn at about (1213, 578)), ``auto_6`` (the route's
#: body 0.31-0.39 m from the road edge at (1169, 670), 25-51 m ahead while the car drives up to a red light short
#: of it) and ``auto_8`` (its body at the road edge at about (1460, 706), at its goal's approach)
ROUTES = {"auto_2": ["142575693#5", "143308546#13", "143308546#14", "143308546#15", "670062902#2", "670062902#3",
                     "143308542#0"],
          "auto_6": ["71028777#2", "142575693#3", "142575693#4", "142575693#5", "143308546#13", "143308546#14",
                     "143308546#15", "143308542#3", "143308542#4", "143308542#6", "143308542#7", "143308542#8",
                     "-142575674#5"],
          "auto_8": ["143308542#8", "-142575674#5"]}


@pytest.mark.sumo
def test_the_cruise_takes_corners_and_far_tight_spots_and_declines_near_ones():
    """25 simulated seconds. ``auto_2``'s right turn: the cruise declines at most 2 steps for the safety check
    (main's code, which pursued the look-ahead point alone: 26) and pursues a nearer point on at least 10;
    ``auto_6``: no step declined for the road edge (main: 43, for the spot 25-51 m ahead); ``auto_8``: its tight
    spot within the stop reach still declined (at least 3 steps for the road edge). No contact; every step's body
    keeps ``map.min_clearance_m`` from the road edge, every cruised step 0.45 m (the corner's edges on the
    DWA's steps of main's code: 0.20 m)."""
    cfg = Config()
    c = start_berlin(ROUTES, lambda vid: 0.0)
    try:
        fleet = Fleet(c, automate={"auto": 1.0}, seed=1)
        edge: dict[str, list[tuple[float, bool]]] = {vid: [] for vid in ROUTES}
        hits = 0
        while c.simulation.getTime() < 25.0:
            fleet.step()
            for vid, a in fleet.active.items():
                r = a.last_row
                if r is None or a.ctrl is None or a.ctrl.field is None:
                    continue
                hits += bool(r["collision"])
                pose = np.array([[float(r["x_m"]), float(r["y_m"]), float(r["yaw_rad"])]])
                clear = float(exact_static_clearance(a.ctrl.field, ShapeSet.empty(), pose, LENGTH, WIDTH)[0])
                edge[vid].append((clear, r["recovery"] == CRUISE))
            c.simulationStep()
        cruise = {a.ego_id: a.ctrl.cruise for a in fleet.agents if a.ctrl is not None}
        fleet.close()
    finally:
        c.close()
    assert hits == 0
    assert set(cruise) == set(ROUTES) and all(cr is not None for cr in cruise.values())
    turn, far, near = cruise["auto_2"], cruise["auto_6"], cruise["auto_8"]
    assert turn is not None and far is not None and near is not None
    assert turn.declined["unsafe"] <= 2 and turn.nearer >= 10, (turn.declined, getattr(turn, "nearer", None))
    assert far.declined["edge"] == 0, far.declined
    assert near.declined["edge"] >= 3, near.declined
    for vid, seen in edge.items():
        assert len(seen) > 150, (vid, len(seen))
        assert min(cl for cl, _ in seen) >= cfg.map.min_clearance_m, (vid, min(cl for cl, _ in seen))
        assert min((cl for cl, cr in seen if cr), default=math.inf) >= 0.45, vid


#: the fleet benchmark's ``auto_1`` and ``auto_7`` (seed 1) meet oncoming on ``71028777#0`` (a narrow two-way
#: street: their centres 2.3-3.1 m apart across it) at t = 2-6 s; ``auto_5`` starts beside SUMO's car ``ego``,
#: which pulls out of its spot towards ``auto_5``'s lane at t = 3-4 s
ONCOMING = {"auto_1": ["71028777#0", "71028777#2", "142575693#3", "142575693#4", "-142575690#8", "-142575690#7"],
            "auto_5": ["143308590#0", "143308542#0", "143308542#3", "143308542#4", "143308542#6", "143308542#7",
                       "143308542#8", "143308546#3", "143308546#5", "-24733698#1", "71028777#0"],
            "auto_7": ["-71028777#0", "24733698#1", "143308546#6", "143308546#7"]}


@pytest.mark.sumo
def test_an_oncoming_car_keeping_its_lane_passes_beside_and_one_closing_in_does_not(monkeypatch):
    """15 simulated seconds. ``auto_1`` and ``auto_7`` pass each other oncoming, their bodies 0.5-1.0 m from each
    other's corridor (under ``dwa.dist_threshold_m + cruise.side_margin_m``): each keeps its lane, so it is beside
    the other's corridor; the two declined at most 35 steps for a vehicle (25; main's code, which wanted the side
    margin: 63) and keep ``dwa.dist_threshold_m`` from each other by exact geometry. SUMO's ``ego`` closing in on
    ``auto_5``'s lane from beside it is still none: at least 3 of ``auto_5``'s steps are declined for it alone
    (the same vehicles without it pass). No contact."""
    from sumo_acodwa.planning.cruise import Cruise

    orig = Cruise.leaders
    closing = []

    def spy(self, inp, idx, d, t, reach, motion=None, d_env=None):
        out = orig(self, inp, idx, d, t, reach, motion, d_env)
        ids = [inp.moving.ids[i] for i in idx]
        if out is None and "ego" in ids:
            keep = np.array([k for k, v in enumerate(ids) if v != "ego"], int)
            if not len(keep) or orig(self, inp, idx[keep], d[keep], t, reach, None if motion is None else motion[keep],
                                     None if d_env is None else d_env[keep]) is not None:
                closing.append(float(inp.snap.time_s))
        return out

    monkeypatch.setattr(Cruise, "leaders", spy)
    cfg = Config()
    c = start_berlin(ONCOMING, lambda vid: 0.2 * int(vid[-1]))
    try:
        gaps, hits, declined = drive_pair(c, ("auto_1", "auto_7"), 15.0)
    finally:
        c.close()
    assert hits == 0 and len(gaps) > 100
    assert min(gaps) >= cfg.dwa.dist_threshold_m, min(gaps)
    assert declined["auto_1"]["vehicle"] + declined["auto_7"]["vehicle"] <= 35, declined
    assert len(closing) >= 3, closing
