"""Cruising (planning/cruise.py): the pure-pursuit step where nothing is near the route ahead, in
the kinematic closed loop; the full controller well before anything comes into the DWA's reach."""

import csv
import math

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet, rect_dims
from sumo_acodwa.kinematic import Field, run_closed_loop
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.cruise import CRUISE

ASTAR = {"planner.global_planner": "astar"}


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _drive(tmp_path, static=(), moving=(), **over):
    area = DrivableArea.box(0, -4, 260, 4)
    f = Field(area, ShapeSet.from_shapes(list(static)), (6.0, 0.0, 0.0), (250.0, 0.0), 0, len(static), tuple(moving))
    cfg = Config().with_overrides(ASTAR | over)
    out = tmp_path / "steps.csv"
    r = run_closed_loop(f, cfg, 0, steps_csv=out)
    return r, _rows(out), cfg


def test_open_road_cruises_to_the_goal_no_slower(tmp_path):
    r, rows, _ = _drive(tmp_path)
    off, rows_off, _ = _drive(tmp_path, **{"cruise.enabled": False})
    assert r.reached and r.collisions == 0 and off.reached
    cruised = [w for w in rows if w["recovery"] == CRUISE]
    assert len(cruised) > 0.5 * len(rows)
    # the last 50 m or so (the goal within the corridor's reach) are the DWA's
    assert 250.0 - max(float(w["x_m"]) for w in cruised) > Config().dwa.predict_time_s * Config().vehicle.v_max_mps
    assert all(int(w["n_candidates"]) == 1 for w in cruised)
    assert not any(w["recovery"] == CRUISE for w in rows_off)
    assert r.steps <= off.steps
    assert max(float(w["speed_mps"]) for w in cruised) == pytest.approx(Config().vehicle.v_max_mps, abs=0.05)


def test_static_obstacle_ahead_hands_over_before_reach(tmp_path):
    cone = Rect(80.0, 2.0, 0.0, 1.0, 1.0, id="cone")     # beside the route's lane, 1.5 m of the car's side
    r, rows, cfg = _drive(tmp_path, static=[cone])
    assert r.reached and r.collisions == 0
    T, margin = cfg.dwa.predict_time_s, cfg.cruise.margin_m
    before = [w for w in rows if float(w["x_m"]) < 80.0]
    assert any(w["recovery"] == CRUISE for w in before)        # cruised up to ...
    for w in before:
        if w["recovery"] == CRUISE:                             # ... well before the cone came into reach
            gap = 79.5 - (float(w["x_m"]) + 0.5 * cfg.vehicle.length_m)
            assert gap >= float(w["speed_mps"]) * T + margin - 1.0, w["time_s"]
    near = [w for w in rows if 70.0 < float(w["x_m"]) < 80.5 + 0.5 * cfg.vehicle.length_m]   # up to beside it
    assert near and not any(w["recovery"] == CRUISE for w in near)
    assert any(w["recovery"] == CRUISE for w in rows if float(w["x_m"]) > 100.0)   # and after it


def test_oncoming_car_in_the_lane_hands_over(tmp_path):
    car = Rect(150.0, 0.0, math.pi, 4.5, 1.8, vx=-6.0, id="oncoming", kind="vehicle")
    r, rows, cfg = _drive(tmp_path, moving=[car])
    assert r.collisions == 0
    ahead = 0
    for k, w in enumerate(rows):
        t = (k + 1) * 0.1
        gap = (150.0 - 6.0 * t) - float(w["x_m"]) - cfg.vehicle.length_m
        if w["recovery"] == CRUISE and gap > 0.0:             # while the car is still ahead
            ahead += 1
            # the car closes at both speeds: it is out of reach over the horizon and the margin
            assert gap >= (float(w["speed_mps"]) + 6.0) * cfg.dwa.predict_time_s, w["time_s"]
    assert ahead > 0 and any(w["recovery"] != CRUISE for w in rows)


def test_dense_field_never_cruises(tmp_path):
    cones = [Rect(30.0 + 6.0 * k, (-1.0) ** k * 2.2, 0.0, 0.8, 0.8, id=f"cone_{k}") for k in range(8)]
    r, rows, _ = _drive(tmp_path, static=cones)
    assert r.collisions == 0
    among = [w for w in rows if 25.0 < float(w["x_m"]) < 75.0]
    assert among and not any(w["recovery"] == CRUISE for w in among)


def test_config_key_turns_it_off():
    assert Controller(Config(), np.random.default_rng(0)).cruise is not None
    assert Controller(Config().with_overrides({"cruise.enabled": False}), np.random.default_rng(0)).cruise is None


def _input(moving=(), static=(), v=10.0):
    """One step's ControlInput: the ego at x = 20 m, ``v`` [m/s], on a straight 200 m route of an 8 m road."""
    from sumo_acodwa.planning.clearance_field import ClearanceField
    from sumo_acodwa.planning.control import ControlInput
    from sumo_acodwa.planning.route import Route
    from sumo_acodwa.planning.world import EgoState, Snapshot
    cfg = Config()
    area = DrivableArea.box(0, -4, 220, 4)
    st = ShapeSet.from_shapes(list(static))
    field = ClearanceField.build(area, st, cfg.map.field_cell_m, 4.0)
    route = Route(np.array([[0.0, 0.0], [200.0, 0.0]]), np.zeros((0, 2), int), 0.0, "test")
    mv = ShapeSet.from_shapes(list(moving))
    snap = Snapshot(0.0, EgoState(20.0, 0.0, 0.0, v, 0.0, 0.0, 4.5, 1.8), st, mv, area, (200.0, 0.0), 0.1)
    return ControlInput(snap, mv, rect_dims(mv), mv, st, field, route, 20.0, (32.0, 0.0), 13.89, False,
                        cfg.vehicle, np.random.default_rng(0)), cfg


@pytest.mark.parametrize("what, clear, leader", [
    (Rect(-20.0, 0.0, 0.0, 4.5, 1.8, vx=10.0, id="follower_same_speed", kind="vehicle"), True, False),
    (Rect(8.0, 0.0, 0.0, 4.5, 1.8, vx=10.0, id="follower_too_close_to_brake", kind="vehicle"), False, None),
    (Rect(-10.0, 0.0, 0.0, 4.5, 1.8, vx=20.0, id="catching_up", kind="vehicle"), False, False),
    (Rect(70.0, 0.0, 0.0, 4.5, 1.8, vx=0.0, id="standing_ahead", kind="vehicle"), False, True),
    (Rect(50.0, 0.0, 0.0, 4.5, 1.8, vx=8.0, id="slower_ahead", kind="vehicle"), False, True),
    (Rect(50.0, 1.2, 0.0, 4.5, 1.8, vx=8.0, id="slower_ahead_off_centre", kind="vehicle"), False, True),
    (Rect(50.0, 2.5, 0.0, 4.5, 1.8, vx=8.0, id="slower_in_the_next_lane", kind="vehicle"), False, None),
    (Rect(50.0, 2.75, 0.0, 4.5, 1.8, vx=8.0, vy=-0.05, id="closing_in_from_the_next_lane", kind="vehicle"), False,
     False),
    (Rect(50.0, 0.0, 0.6, 4.5, 1.8, vx=8.0 * np.cos(0.6), vy=8.0 * np.sin(0.6), id="turning_off",
          kind="vehicle"), False, None),
    (Rect(36.0, 0.0, 0.6, 4.5, 1.8, vx=3.0 * np.cos(0.6), vy=3.0 * np.sin(0.6), id="turning_off_slowly",
          kind="vehicle"), False, False),
    (Rect(120.0, 0.0, 0.0, 4.5, 1.8, vx=0.0, id="standing_beyond_reach", kind="vehicle"), True, False),
    (Rect(90.0, 3.2, np.pi, 4.5, 1.8, vx=-10.0, id="oncoming_next_lane", kind="vehicle"), False, None),
    (Rect(90.0, 2.6, np.pi, 4.5, 1.8, vx=-10.0, id="oncoming_next_lane_close", kind="vehicle"), False, None),
    (Rect(90.0, 2.6, np.pi, 4.5, 1.8, vx=-10.0, vy=-0.05, id="oncoming_closing_in", kind="vehicle"), False, False),
    (Rect(60.0, 0.0, np.pi, 4.5, 1.8, vx=-10.0, id="oncoming_in_the_lane", kind="vehicle"), False, False),
    (Rect(60.0, 2.5, -0.5 * np.pi, 4.5, 1.8, vy=-5.0, id="crossing_before", kind="vehicle"), False, None),
    (Rect(50.0, 10.0, -0.5 * np.pi, 4.5, 1.8, vy=-5.0, id="crossing_when_there", kind="vehicle"), False, True),
    (Rect(45.0, 4.0, -0.5 * np.pi, 4.5, 1.8, id="standing_at_the_lane", kind="vehicle"), False, False),
])
def test_corridor_check_against_moving(what, clear, leader):
    """The corridor reaches 50.9 m ahead at 10 m/s (1.56 s accelerating to 13.89 m/s, then 1.44 s at
    it, half the car, the 10 m margin). By prediction: a car following at the same speed 35 m back
    stays behind where full braking would stop the ego, one 7.5 m back does not; one at 20 m/s from
    30 m back reaches it; a car standing 50 m ahead is in reach, one 100 m ahead not; an oncoming car
    1.4 m beside the corridor is within the moving margin. Without ``cruise.follow`` every car in reach
    declines; with it, those ahead in the lane heading its way (standing, or slower and 1.2 m off the
    route's line) are leaders (``leader`` True) and the step cruises at the car-following speed, not
    faster than the window's; the oncoming car 1.4 m beside passes beside and the car 7.5 m back
    follows at the ego's speed, its distance its own to keep (``leader`` None: cruised, nothing
    followed), the one catching up still declines; one the same way 0.7 m beside the corridor and an oncoming one 0.8 m
    beside (both within ``dwa.dist_threshold_m + cruise.side_margin_m``) keep their lanes, so they pass beside with
    ``dwa.dist_threshold_m`` (the ego on its route); the same closing in on the lane by 0.2 m over the prediction
    (0.95 m and 0.8 m beside now) and one oncoming in the lane still decline.
    A car turning off the route ahead at 8 m/s (0.6 rad), or crossing the lane 40 m ahead within half a
    second, keeps 1.5 m from wherever the ego can be by then (clear of the car: cruised, nothing
    followed); one crossing 30 m ahead in 2 s, when the ego can be there, is followed as a leader
    standing in the lane (about 0 m/s along it); one turning off at 3 m/s 16 m ahead (its safe speed
    needs harder braking than ``cruise.follow_decel_mps2``) and one standing at the lane's edge 25 m
    ahead, never in the lane, decline."""
    from sumo_acodwa.planning.cruise import cruise
    inp, cfg = _input(moving=[what])
    c = cruise(cfg.with_overrides({"cruise.follow": False}))
    assert c is not None
    assert c.reach_m(10.0, inp) == pytest.approx(50.89, abs=0.01)
    assert c.corridor_clear(inp) is clear
    if clear:
        res = c.step(inp)
        assert res is not None and res.v == pytest.approx(10.25) and res.w == pytest.approx(0.0, abs=1e-9)
    f = cruise(cfg)
    cruises = clear or leader is not False
    assert f is not None and f.corridor_clear(inp) is cruises
    res = f.step(inp)
    assert (res is not None) is cruises
    if res is not None:
        assert 10.0 - cfg.cruise.follow_decel_mps2 * 0.1 - 1e-9 <= res.v <= 10.25 + 1e-9
    assert f.followed == int(leader is True)


def test_goal_in_reach_is_the_full_controllers():
    """With the goal within the corridor's reach (50.9 m at 10 m/s) the stop there is the DWA's."""
    from dataclasses import replace

    from sumo_acodwa.planning.cruise import cruise
    from sumo_acodwa.planning.route import Route
    inp, cfg = _input()
    c = cruise(cfg)
    assert c is not None and c.corridor_clear(inp)
    short = Route(np.array([[0.0, 0.0], [70.0, 0.0]]), np.zeros((0, 2), int), 0.0, "test")
    assert not c.corridor_clear(replace(inp, route=short))
    assert c.step(replace(inp, route=short)) is None


def test_declined_steps_are_counted_by_why():
    """A step the cruise declines is counted under its reason: a car in reach that is no leader (an
    oncoming one) is a vehicle, a rules' stop line (a virtual obstacle) too close to stop at before it
    braking at ``cruise.follow_decel_mps2`` a stop line, the goal in reach the goal; a cruised step
    (behind a stop line it can stop at, too) under none."""
    from dataclasses import replace

    from sumo_acodwa.planning.cruise import DECLINED, cruise
    from sumo_acodwa.planning.route import Route
    inp, cfg = _input()
    c = cruise(cfg)
    assert c is not None and set(c.declined) == set(DECLINED)
    assert c.step(inp) is not None and sum(c.declined.values()) == 0
    car, _ = _input(moving=[Rect(70.0, 0.0, np.pi, 4.5, 1.8, vx=-5.0, id="oncoming", kind="vehicle")])
    line, _ = _input(moving=[Rect(60.0, 0.0, 0.5 * np.pi, 8.0, 1.0, id="stop:red:J", kind="virtual")])
    close, _ = _input(moving=[Rect(30.0, 0.0, 0.5 * np.pi, 8.0, 1.0, id="stop:red:J", kind="virtual")])
    short = Route(np.array([[0.0, 0.0], [70.0, 0.0]]), np.zeros((0, 2), int), 0.0, "test")
    assert c.step(line) is not None and c.followed == 1
    for case in (car, close, close, replace(inp, route=short)):
        assert c.step(case) is None
    assert c.declined == dict.fromkeys(DECLINED, 0) | {"vehicle": 1, "stop line": 2, "goal": 1}


def test_corridor_ends_at_a_stop_line_it_follows():
    """A stop line across the lane 30 m ahead (its near face at x = 49.5): a car standing in the lane beyond it,
    facing the ego (front at x = 53.75), is none of the ego's, which stops before the line: the step cruises,
    following the line. The same car driving towards the ego at 8 m/s comes over the line into the corridor
    before it: declined (counted under the nearest obstacle, the line)."""
    from sumo_acodwa.planning.cruise import cruise
    line = Rect(50.0, 0.0, 0.5 * np.pi, 8.0, 1.0, id="stop:yield:J", kind="virtual")
    standing, cfg = _input(moving=[line, Rect(56.0, 0.0, np.pi, 4.5, 1.8, id="beyond", kind="vehicle")])
    c = cruise(cfg)
    assert c is not None and c.step(standing) is not None and c.followed == 1
    coming, _ = _input(moving=[line, Rect(56.0, 0.0, np.pi, 4.5, 1.8, vx=-8.0, id="beyond", kind="vehicle")])
    assert c.step(coming) is None and sum(c.declined.values()) == 1


def test_passing_peer_is_left_to_the_safety_check():
    """An oncoming car 0.8 m beside the corridor (within ``dwa.dist_threshold_m + cruise.side_margin_m``) closing in
    on the lane declines the step; the same car as a peer the ego passes at a junction on links the network lets both use
    (``Snapshot.passing``, sim/fleet_junction.py) is left to the safety check, which the command's arc keeps
    (0.8 m > ``dwa.dist_threshold_m``): cruised. One in the lane stays unsafe even when passing."""
    from dataclasses import replace

    from sumo_acodwa.planning.cruise import cruise
    beside = Rect(90.0, 2.6, np.pi, 4.5, 1.8, vx=-10.0, vy=-0.05, id="peer", kind="vehicle")
    inp, cfg = _input(moving=[beside])
    c = cruise(cfg)
    assert c is not None and c.step(inp) is None and c.declined["vehicle"] == 1
    passing = replace(inp, snap=replace(inp.snap, passing=frozenset({"peer"})))
    assert c.step(passing) is not None
    ahead, _ = _input(moving=[Rect(36.0, 0.0, np.pi, 4.5, 1.8, vx=-10.0, id="peer", kind="vehicle")])
    assert c.step(replace(ahead, snap=replace(ahead.snap, passing=frozenset({"peer"})))) is None
    assert c.declined["unsafe"] == 1
