"""The recovery manoeuvre against the lane map (planning/recovery.py): it never takes the car deeper into an
oncoming lane in front of traffic, and a car standing there does not wait for that traffic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.oncoming import hold_obstacle
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.planning.recovery import Recovery, backup_step, entry_blocker, lane_depth, lane_safe, oncoming_traffic
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState, Snapshot

LANES = LaneMap.from_lanes([([(-20.0, -1.6), (200.0, -1.6)], 3.2, True), ([(200.0, 1.6), (-20.0, 1.6)], 3.2, False)],
                           GridSpec.covering(-21.0, -4.0, 201.0, 4.0, 0.25))
AREA = DrivableArea.from_lanes([([(-20.0, 0.0), (200.0, 0.0)], 6.4)])


def snap_at(x: float, y: float, yaw: float, moving: ShapeSet) -> Snapshot:
    return Snapshot(0.0, EgoState(x, y, yaw), ShapeSet.empty(), moving, AREA, (150.0, -1.6), lanes=LANES)


def car(x: float, y: float, speed: float, yaw: float = math.pi, kind: str = "vehicle") -> ShapeSet:
    return ShapeSet.from_shapes([Rect(x, y, yaw, 4.5, 1.8, speed * math.cos(yaw), speed * math.sin(yaw),
                                      id="onc", kind=kind)])


def test_lane_depth_counts_the_body_over_the_oncoming_lane():
    snap = snap_at(10.0, -1.6, 0.0, ShapeSet.empty())
    poses = np.array([[10.0, -1.6, 0.0], [10.0, -0.5, 0.0], [10.0, 0.3, 0.0], [10.0, 1.6, 0.0]])
    # in its lane; one side (5 of 15 points) over the centre line; that side and the middle; all of it
    assert lane_depth(snap, poses).tolist() == [0, 5, 10, 15]
    # the same poses heading west are in the westbound lane's direction: the eastbound lane is the oncoming one
    assert lane_depth(snap, poses * [1, 1, 0] + [0, 0, math.pi]).tolist() == [15, 10, 5, 0]


def test_oncoming_traffic_is_a_car_coming_at_the_ego_or_standing_in_front_of_it_in_the_oncoming_lane():
    assert oncoming_traffic(snap_at(10.0, -1.6, 0.0, car(60.0, 1.6, 13.9)), car(60.0, 1.6, 13.9))
    assert not oncoming_traffic(snap_at(10.0, -1.6, 0.0, car(120.0, 1.6, 13.9)), car(120.0, 1.6, 13.9))  # too far
    assert not oncoming_traffic(snap_at(10.0, -1.6, 0.0, car(-20.0, 1.6, 13.9)), car(-20.0, 1.6, 13.9))  # gone by
    same = car(60.0, -1.6, 13.9, 0.0)                          # ahead in the ego's own lane, driving with it
    assert not oncoming_traffic(snap_at(10.0, -1.6, 0.0, same), same)
    standing = car(20.0, 1.6, 0.0)                             # waiting in the oncoming lane 10 m ahead
    assert oncoming_traffic(snap_at(10.0, -1.6, 0.0, standing), standing)
    parked = car(20.0, -1.6, 0.0, 0.0)                         # standing in the ego's own lane: not oncoming
    assert not oncoming_traffic(snap_at(10.0, -1.6, 0.0, parked), parked)
    # a virtual line (the gap keeper's hold, a stop line) is no traffic
    line = ShapeSet.from_shapes([hold_obstacle(Route(np.array([[0.0, 0.0], [100.0, 0.0]]), np.zeros((0, 2)), 100.0,
                                                     "t"), 15.0, "x")])
    assert not oncoming_traffic(snap_at(10.0, -1.6, 0.0, line), line)


def test_a_manoeuvre_is_cut_before_it_backs_deeper_into_the_oncoming_lane_in_front_of_traffic():
    xs = np.arange(0.0, 8.01, 0.1)
    out = np.stack([10.0 - xs, -1.6 + 0.25 * xs, np.zeros_like(xs)], 1)   # backing up and across the centre line
    onc = car(60.0, 1.6, 13.9)
    kept = lane_safe(snap_at(10.0, -1.6, 0.0, onc), onc, out)
    assert 1 < len(kept) < len(out) and lane_depth(snap_at(10.0, -1.6, 0.0, onc), kept).max() == 0
    assert len(lane_safe(snap_at(10.0, -1.6, 0.0, ShapeSet.empty()), ShapeSet.empty(), out)) == len(out)
    # the same poses driven forward (a pass, the local planner's and the gap keeper's to judge) are not cut
    assert len(lane_safe(snap_at(10.0, -1.6, 0.0, onc), onc, out, np.ones(len(out)))) == len(out)
    back = out[::-1].copy()                                   # the other way: out of the oncoming lane, kept whole
    assert len(lane_safe(snap_at(*back[0], onc), onc, back)) == len(back)
    # driving it: the step that would take the car over the line hands it to the local planner (a car 67 m
    # off at 10 m/s: beyond the manoeuvre's next 6 s, so no wait for it to pass)
    rec = Recovery(Config().recovery)
    rec.start_backup(out[25:])                                # 0.25 m short of a side over the line at the start
    x, y, yaw = out[25]
    onc = car(75.0, 1.6, 10.0)
    assert backup_step(rec, snap_at(x, y, yaw, onc), onc, 0.0, False) is None and rec.state == "follow"
    rec = Recovery(Config().recovery)
    rec.start_backup(out[25:])
    assert backup_step(rec, snap_at(x, y, yaw, ShapeSet.empty()), ShapeSet.empty(), 0.0, False) is not None


def _leg_out() -> np.ndarray:
    """A recovery's way out forward round a van: from the own lane's centre over the centre line in 8 m,
    then 7 m on wholly in the oncoming lane (15.6 m of arc, 15.6 s at the manoeuvre's 1 m/s)."""
    xs = np.arange(0.0, 15.01, 0.1)
    ys = -1.6 + 3.2 * np.clip(xs / 8.0, 0.0, 1.0)
    return np.stack([10.0 + xs, ys, np.zeros_like(xs)], 1)


def test_a_way_out_into_the_oncoming_lane_waits_in_the_own_lane_for_the_whole_gap():
    cfg = Config()
    leg = _leg_out()
    rec = Recovery(cfg.recovery, traffic=cfg.traffic)
    rec.start_backup(leg, np.ones(len(leg)))
    far = car(250.0, 1.6, 13.9)     # 240 m off: 17 s away, beyond the look of 6 s, within the leg's 15 s
    snap = snap_at(10.0, -1.6, 0.0, far)
    assert entry_blocker(rec, snap) == "onc"
    cmd = backup_step(rec, snap, far, 0.0, False)
    assert cmd is not None and cmd.v == 0.0 and cmd.trace.wait == "gap:onc" and rec.state == "track"
    # without the entry check (traffic None: traffic.gap_acceptance off) the car drives out, as it did and the
    # car coming down the lane braked at its limit (fields 86041, 86165)
    bare = Recovery(cfg.recovery)
    bare.start_backup(leg, np.ones(len(leg)))
    cmd = backup_step(bare, snap, far, 0.0, False)
    assert cmd is not None and cmd.v > 0.5
    # a car so far that the leg (15.6 s), 4 s on top for the rest of the pass and 2 s margin, is over before it
    # comes within its room to stop (6 m + 13.9^2 / 8 = 30.2 m) of the car's front grown by 0.5 m: go. At
    # 21.6 s the car stands at 25 m, its front and margin at 27.75 m, so the room ends at 57.9 m; the other's
    # front, from x, is at x - 2.25 - 13.9 * 21.6 = x - 302.5: go from x = 360.4 m
    for x_far, wait in ((600.0, False), (362.0, False), (358.0, True)):
        onc = car(x_far, 1.6, 13.9)
        assert bool(entry_blocker(rec, snap_at(10.0, -1.6, 0.0, onc))) is wait, x_far
    # a car gone by, one in the own direction ahead, a car standing far ahead: no wait for them
    for other in (car(-10.0, 1.6, 13.9), car(80.0, -1.6, 13.9, 0.0), car(200.0, 1.6, 0.0)):
        assert entry_blocker(rec, snap_at(10.0, -1.6, 0.0, other)) == ""
    # standing half over the centre line (an emergency stop at a van's corner), the leg ahead still takes the
    # car deeper into the oncoming lane: held as from the own lane
    rec.start_backup(leg[40:], np.ones(len(leg) - 40))
    assert 0 < lane_depth(snap_at(*leg[40], far), leg[40:41])[0] < 15
    assert entry_blocker(rec, snap_at(*leg[40], far)) == "onc"
    # wholly in the oncoming lane, the leg keeps the depth it has: the way on (or out), not held here
    rec.start_backup(leg[90:], np.ones(len(leg) - 90))
    assert entry_blocker(rec, snap_at(*leg[90], far)) == ""
    # the way back into the own lane, driven forward: the depth only falls, not held
    home = np.stack([leg[:, 0], leg[::-1, 1], leg[:, 2]], 1)       # from the oncoming lane's centre to the own
    rec.start_backup(home, np.ones(len(home)))
    assert lane_depth(snap_at(*home[0], far), home[:1])[0] == 15 and lane_depth(snap_at(*home[-1], far), home[-1:])[0] == 0
    assert entry_blocker(rec, snap_at(*home[0], far)) == ""


def test_a_back_out_holds_the_look_ahead_at_its_end_then_drives_back_and_on():
    """:meth:`Recovery.back_out`: the reverse out of the oncoming lane, forward again to where the car stood,
    then the rest of the manoeuvre; while it backs out, the look ahead ends where the car will wait."""
    cfg = Config()
    leg = _leg_out()[40:]
    rec = Recovery(cfg.recovery, traffic=cfg.traffic)
    rec.start_backup(leg, np.ones(len(leg)))
    x, y, yaw = leg[0]
    back = np.stack([x - np.arange(0.0, 2.01, 0.1), np.full(21, y), np.zeros(21)], 1)
    rec.back_out(back)
    assert rec.backed_out and rec.state == "backup" and rec.direction() < 0
    assert rec.remaining_m() == pytest.approx(2.0 + 2.0 + float(np.hypot(*np.diff(leg[:, :2], axis=0).T).sum()))
    far = rec.ahead(np.array([0.5, 1.0, 10.0]))
    assert far[:, 0] == pytest.approx([x - 0.5, x - 1.0, x - 2.0])      # held at the back-out's end
    for _ in range(20):
        rec.backup_pose(0.1)
    assert rec.direction() > 0 and rec.ahead(np.array([2.0]))[0, 0] == pytest.approx(x)   # back where it stood
    # the rest is the manoeuvre as it was
    plain = Recovery(cfg.recovery, traffic=cfg.traffic)
    plain.start_backup(leg, np.ones(len(leg)))
    assert rec.ahead(np.array([4.0, 30.0])) == pytest.approx(plain.ahead(np.array([2.0, 28.0])), abs=1e-9)
