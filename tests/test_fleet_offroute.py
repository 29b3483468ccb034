"""An ego whose goal lies behind it, reached by driving on round its SUMO route, where the Hybrid A* finds
no way: it follows its route's lanes from its pose, as a car does (planning/planners.py, ``lane_route``)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from berlin_autos import start_berlin

from sumo_acodwa.planning.planners import lane_route
from sumo_acodwa.planning.route import Route

#: the fleet benchmark's ``auto_4`` (seed 1): north-west on a dual carriageway, a U-turn through the
#: turnaround of cluster_1789928382_... at its end, back south-east on the other carriageway; its goal (the
#: route's end) 95 m behind the car and 9 m to the side
UTURN = ["142575692#6", "142575693#0", "142575693#1", "142575693#2"]


def _grid_route(pts: np.ndarray) -> Route:
    return Route(pts, np.zeros((0, 2), np.int64), 10.0, "aco")


def test_lane_route_starts_along_the_car_and_ends_at_the_goal():
    """A U-shaped centre line (north 40 m, across 10 m, south 40 m): a car on the south-bound leg projects on
    it (its heading's), not on the north-bound one 10 m beside; the route starts at the car's centre, runs
    along the line and ends at the goal; a car or a goal beyond the reach gives None."""
    path = np.array([[0.0, 0.0], [0.0, 40.0], [10.0, 40.0], [10.0, 0.0]])
    grid = _grid_route(np.array([[0.0, 5.0], [10.0, 5.0]]))
    r = lane_route(path, (0.5, 5.0, math.pi / 2), (10.0, 3.0), grid)
    assert r is not None and r.planner == "aco+lanes"
    np.testing.assert_allclose(r.waypoints, [[0.5, 5.0], [0.0, 40.0], [10.0, 40.0], [10.0, 3.0]])
    assert math.isclose(r.length_m, math.hypot(0.5, 35.0) + 10.0 + 37.0)
    # on the south-bound leg heading south: from there on, the north-bound leg beside it is behind
    r = lane_route(path, (10.0, 30.0, -math.pi / 2), (10.0, 3.0), grid)
    assert r is not None
    np.testing.assert_allclose(r.waypoints, [[10.0, 30.0], [10.0, 3.0]])
    assert lane_route(path, (20.0, 5.0, math.pi / 2), (10.0, 3.0), grid) is None   # the car 20 m off the line
    assert lane_route(path, (0.5, 5.0, math.pi / 2), (30.0, 3.0), grid) is None    # the goal off it


def test_unrefined_grid_route_starting_behind_the_car_gives_way_to_the_lanes():
    """Where the Hybrid A* finds no way: a grid route that starts behind the car (its first 5 m more than 90 deg
    off the car's heading) is replaced by the route's lanes; one that starts ahead of it is followed (it keeps
    round the obstacles the lanes' centres run through), as is one behind the car without a centre line."""
    from dataclasses import replace

    from sumo_acodwa.drivable import DrivableArea
    from sumo_acodwa.errors import NoPathError
    from sumo_acodwa.geometry import ShapeSet
    from sumo_acodwa.planning.planners import GridPlanner, PlanRequest, start_turn
    from sumo_acodwa.planning.world import EgoState, Snapshot
    path = np.array([[0.0, 0.0], [0.0, 40.0], [10.0, 40.0], [10.0, 0.0]])
    snap = Snapshot(0.0, EgoState(0.0, 5.0, math.pi / 2), ShapeSet.empty(), ShapeSet.empty(),
                    DrivableArea.box(-5.0, -5.0, 15.0, 45.0), (10.0, 3.0), route_path=path)
    req = PlanRequest(snap, None, None, None, None)   # type: ignore[arg-type]
    exc = NoPathError((0.0, 5.0), (10.0, 3.0), "hybrid A* (search space exhausted)")
    back = _grid_route(np.array([[0.0, 5.0], [0.0, 2.0], [10.0, 2.0], [10.0, 3.0]]))
    ahead = _grid_route(np.array([[0.0, 5.0], [1.0, 20.0], [10.0, 38.0], [10.0, 3.0]]))
    assert start_turn(back, math.pi / 2) > 2.5 and start_turn(ahead, math.pi / 2) < 0.1
    assert GridPlanner._unrefined(req, back, exc).planner == "aco+lanes"
    assert GridPlanner._unrefined(req, ahead, exc) is ahead
    bare = replace(req, snap=replace(snap, route_path=None))
    assert GridPlanner._unrefined(bare, back, exc) is back


@pytest.mark.sumo
def test_goal_behind_the_car_is_reached_along_the_route_not_backwards():
    """real_berlin with the fleet benchmark's ``auto_4`` alone: the Hybrid A* (reverse off) finds no way to
    the goal (the turnaround at the carriageway's end is tighter than the car's turning circle), and the
    first route follows the route's lanes from the car's pose (planner ``aco+lanes``; its first leg within
    0.1 rad of the car's heading; the colony's waypoints start at -1.10 rad, straight back through the car,
    and a car following them drove away from them: up to 13.0 m off in its first 10 s, 9.0 m at their end, 28 m
    from its start, no step cruised). In the first 10 s of driving the car stays within 0.5 m of the route
    (``cruise.max_deviation_m``; 0.05 m), drives more than 80 m along it towards the turnaround (91 m) and
    cruises most steps (76 of 100); no contact."""
    from sumo_acodwa import Fleet
    c = start_berlin({"auto_4": UTURN}, lambda vid: 0.8)
    try:
        fleet = Fleet(c, automate={"auto": 1.0}, seed=1)
        rows: list[dict] = []
        devs: list[float] = []
        t_drive = None
        while c.simulation.getTime() < 40.0:
            fleet.step()
            ags = fleet.agents
            if ags and ags[0]._phase == "driving":
                a = ags[0]
                t_drive = c.simulation.getTime() if t_drive is None else t_drive
                if a.last_row is not None and (not rows or rows[-1] is not a.last_row):
                    rows.append(a.last_row)
                    devs.append(float(a._cmd.trace.route_dev_m))
            c.simulationStep()
            if t_drive is not None and c.simulation.getTime() > t_drive + 10.0:
                break
        agent = fleet.agents[0]
        first = agent.ctrl.first_route
        start = agent.start
        fleet.close()
    finally:
        c.close()
    wp = first.waypoints
    lead = math.atan2(wp[1, 1] - wp[0, 1], wp[1, 0] - wp[0, 0])
    assert abs(math.remainder(lead - start[2], math.tau)) < 0.1, (first.planner, lead)
    assert len(rows) >= 95 and max(devs) < 0.5, max(devs)
    assert first.planner.endswith("+lanes"), first.planner
    travelled = math.hypot(rows[-1]["x_m"] - start[0], rows[-1]["y_m"] - start[1])
    heading = math.atan2(rows[-1]["y_m"] - start[1], rows[-1]["x_m"] - start[0])
    assert travelled > 80.0 and abs(math.remainder(heading - start[2], math.tau)) < 0.1, (travelled, heading)
    assert sum(r["recovery"] == "cruise" for r in rows) > len(rows) // 2
    assert not any(r["collision"] for r in rows)
