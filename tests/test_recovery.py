"""Recovery (planning/recovery.py) and the no-passage message, in the kinematic closed loop (no SUMO)."""

import math
from dataclasses import replace

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.kinematic import Field, run_closed_loop
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.world import EgoState, Snapshot

FAST = {"planner.global_planner": "astar"}


def _nose_to_wall(gap_m: float) -> Field:
    """The car faces a wall ``gap_m`` ahead of its bumper; the goal lies behind it."""
    area = DrivableArea.box(0.0, -6.0, 45.0, 6.0)
    x_front = 34.0 + 2.25
    wall = ShapeSet.from_shapes([Rect(x_front + gap_m + 0.5, 0.0, 0.0, 1.0, 12.0, id="wall")])
    return Field(area, wall, (34.0, 0.0, 0.0), (8.0, 0.0), 0, 1)


def _reversed(poses: np.ndarray) -> bool:
    """Whether some step moved the centre backwards along its own heading (more than 5 cm)."""
    step = np.diff(poses[:, :2], axis=0) * np.stack([np.cos(poses[:-1, 2]), np.sin(poses[:-1, 2])], -1)
    return bool(np.sum(step, axis=1).min() < -0.05)


def test_stalled_car_backs_up_and_reaches_the_goal():
    f = _nose_to_wall(0.3)
    cfg = Config().with_overrides(FAST)
    r = run_closed_loop(f, cfg, 0, max_steps=1500)
    assert r.collisions == 0
    assert r.reached, f"stuck={r.stuck} after {r.steps} steps at {r.poses[-1]}"
    assert _reversed(r.poses)
    assert r.min_clearance_m >= cfg.map.min_clearance_m - 0.05


def test_without_recovery_the_same_car_stays_stuck():
    f = _nose_to_wall(0.3)
    cfg = Config().with_overrides({**FAST, "recovery.enabled": False})
    r = run_closed_loop(f, cfg, 0, max_steps=600)
    assert not r.reached and r.collisions == 0


def test_recovery_state_machine():
    from sumo_acodwa.config import RecoveryConfig
    from sumo_acodwa.planning.recovery import BACKUP, FOLLOW, GAVE_UP, WAIT, Recovery
    rec = Recovery(RecoveryConfig(stall_s=4.0, max_attempts=2, max_wait_s=4.0, backup_speed_mps=1.0))
    # progress or motion restarts the timer; a hold by the rules does too
    assert not rec.stalled(0.0, 0.0, 0.0, False)
    assert not rec.stalled(3.9, 0.3, 0.0, False)
    assert rec.stalled(4.0, 0.3, 0.0, False)
    assert not rec.stalled(5.0, 0.3, 0.0, True) and not rec.stalled(8.9, 0.3, 0.0, False)
    assert rec.stalled(9.0, 0.3, 0.0, False)
    # one wait fits the budget, a second does not
    assert rec.start_wait(9.0, 0.1) and rec.state == WAIT
    rec.resume(13.0)
    assert not rec.start_wait(17.0, 0.1)
    # attempts run out
    assert rec.attempt() and rec.attempt() and not rec.attempt()
    assert rec.state == GAVE_UP and rec.attempts == 2
    # backing up follows the given poses at the backup speed and ends at the last
    rec.state = FOLLOW
    rec.start_backup(np.array([[0.0, 0.0, 0.0], [-1.0, 0.0, 0.1], [-2.0, 0.0, 0.2]]))
    assert rec.state == BACKUP
    x, y, yaw, last = rec.backup_pose(0.5)
    assert (x, yaw, last) == (pytest.approx(-0.5), pytest.approx(0.05), False)
    for _ in range(3):
        x, y, yaw, last = rec.backup_pose(0.5)
    assert last and x == pytest.approx(-2.0) and yaw == pytest.approx(0.2)


@pytest.mark.parametrize("gap, fits", [(2.0, False), (2.1, False), (2.3, True), (2.8, True)])
def test_no_passage_names_the_narrowest_gap(gap, fits):
    """A wall across a 12 m road with one gap: refused with where the gap is and what it leaves when
    the car (1.8 m) cannot keep 0.2 m either side; planned through it otherwise -- also at 2.3 m
    (0.25 m either side), which the 0.5 m route raster alone cannot resolve (the Hybrid A* plans it)."""
    half = (12.0 - gap) / 2
    wall = ShapeSet.from_shapes([Rect(30, -6 + half / 2 + 1, 0, 1.0, half, id="w1"),
                                 Rect(30, 6 - half / 2 + 1, 0, 1.0, half, id="w2")])
    snap = Snapshot(0.0, EgoState(5.0, 0.0, 0.0), wall, ShapeSet.empty(), DrivableArea.box(0, -6, 60, 6), (55.0, 0.0))
    c = Controller(Config().with_overrides(FAST), np.random.default_rng(0))
    if fits:
        route = c.prepare(snap)
        assert route.poses is not None   # drivable (Hybrid A*) through the gap
        assert np.all(np.abs(route.poses[np.abs(route.poses[:, 0] - 30) < 0.5, 1] - 1.0) < 0.5)
        return
    with pytest.raises(NoPathError) as exc:
        c.prepare(snap)
    msg = str(exc.value)
    assert "narrowest gap of the best way, at (29.6, 1.0)" in msg   # the gap's middle: y = 1
    side = (gap - 1.8) / 2
    if side > 0.05:
        left = float(msg.split("leaves about ")[1].split(" m")[0])
        assert left == pytest.approx(side, abs=0.07)


def test_attempts_come_back_after_the_car_got_on():
    """The attempt budget is per narrow place: driving recovery.reset_after_m after an attempt gives
    it back (a dense field stalled the car at four places in turn and it gave up 20 m from the goal)."""
    from sumo_acodwa.config import RecoveryConfig
    from sumo_acodwa.planning.recovery import FOLLOW, Recovery
    rec = Recovery(RecoveryConfig(stall_s=4.0, max_attempts=2, reset_after_m=20.0))
    assert rec.attempt() and rec.attempt()
    rec.resume(0.0)
    t = 0.0
    for _ in range(190):                  # 19 m at 1 m/s: not yet
        t += 0.1
        rec.stalled(t, t, 1.0, False)
    assert rec.attempts == 2
    for _ in range(15):                   # past 20 m
        t += 0.1
        rec.stalled(t, t, 1.0, False)
    assert rec.attempts == 0 and rec.state == FOLLOW
    assert rec.attempt() and rec.attempts == 1
    # a new route after a recovery starts its arc length at 0: a car inching on along it (1 m of
    # progress every 3.3 s) is not stalled by the old route's progress (20 m)
    rec.resume(t)
    assert not any(rec.stalled(t + k, 0.3 * k, 0.15, False) for k in range(1, 16))


def test_manoeuvre_tracks_a_three_point_turn_past_its_last_cusp():
    from sumo_acodwa.planning.recovery import manoeuvre
    # forward 4 m, back 3 m, forward 20 m (poses 0.5 m apart, along x for simplicity)
    xs = np.concatenate([np.arange(0, 4.01, 0.5), np.arange(3.5, 0.99, -0.5), np.arange(1.5, 21.01, 0.5)])
    dirs = np.concatenate([[1.0], np.ones(8), -np.ones(6), np.ones(len(xs) - 15)])
    poses = np.stack([xs, np.zeros_like(xs), np.zeros_like(xs)], 1)
    p, d = manoeuvre(np.zeros((0, 3)), poses, 5.0, dirs)   # the reverse leg starts within track_m
    assert (d < 0).sum() == 6                               # and is driven in reverse
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p[:, :2], axis=0).T))])
    assert s[-1] == pytest.approx(4.0 + 3.0 + 5.0, abs=0.5)   # on to 5 m past its end
    p1, d1 = manoeuvre(np.zeros((0, 3)), poses, 2.0, dirs)  # a reverse leg beyond track_m: a later attempt's
    assert (d1 > 0).all() and len(p1) == 5
    p2, d2 = manoeuvre(np.zeros((0, 3)), poses, 2.0)         # without directions: all forward, 2 m
    assert (d2 > 0).all() and len(p2) == 5


def test_a_standing_car_is_kept_clear_of_not_handed_over_for():
    from sumo_acodwa.geometry import Rect, ShapeSet
    from sumo_acodwa.planning.recovery import _traffic_near
    poses = np.array([[0.0, 0.0, 0.0]] * 3)
    t = np.array([0.25, 0.5, 0.75])
    # a car 0.35 m beside the ego's side: within the 0.5 m for traffic in motion, clear of the 0.2 m
    # kept from one standing still
    side = 0.9 + 0.35 + 0.9
    standing = ShapeSet.from_shapes([Rect(0.0, side, 0.0, 4.5, 1.8)])
    rolling = ShapeSet.from_shapes([Rect(-3.0, side, 0.0, 4.5, 1.8, 4.0, 0.0)])
    assert not _traffic_near(standing, poses, t, 4.5, 1.8)
    assert _traffic_near(rolling, poses, t, 4.5, 1.8)
    touching = ShapeSet.from_shapes([Rect(0.0, 0.9 + 0.15 + 0.9, 0.0, 4.5, 1.8)])
    assert _traffic_near(touching, poses, t, 4.5, 1.8)


def test_a_stalled_car_waits_only_for_traffic_moving_near_its_way():
    from sumo_acodwa.planning.recovery import traffic_in_the_way
    from sumo_acodwa.planning.route import Route
    ctrl = Controller(Config(), np.random.default_rng(0))
    ctrl.follower.follow(Route(np.array([[0.0, 0.0], [60.0, 0.0]]), np.zeros((0, 2), int), 0.0, "test"))
    snap = Snapshot(0.0, EgoState(5.0, 0.0, 0.0), ShapeSet.empty(), ShapeSet.empty(),
                    DrivableArea.box(0, -6, 60, 6), (55.0, 0.0))

    def one(x, y, vx):
        return ShapeSet.from_shapes([Rect(x, y, math.pi, 4.5, 1.8, vx, 0.0)])

    def in_the_way(traffic):
        return traffic_in_the_way(snap, traffic, ctrl.follower, ctrl.cfg.recovery.wait_near_m)
    assert in_the_way(one(12.0, 0.5, -3.0))        # coming down the route
    assert not in_the_way(one(12.0, 0.5, 0.0))     # standing: waiting will not clear it
    assert not in_the_way(one(12.0, 6.5, -3.0))    # passing in a far lane
    assert not in_the_way(one(40.0, 0.0, -3.0))    # beyond recovery.wait_near_m
    assert not in_the_way(ShapeSet.empty())


def test_a_car_stopped_on_the_manoeuvre_since_its_plan_ends_it():
    from sumo_acodwa.planning.recovery import Recovery, backup_step
    cfg = Config()
    xs = np.arange(0.0, 10.01, 0.1)
    poses = np.stack([xs, np.zeros_like(xs), np.zeros_like(xs)], 1)
    area = DrivableArea.box(-10, -6, 30, 6)
    for blocked, expect_none in ((False, False), (True, True)):
        rec = Recovery(cfg.recovery)
        rec.start_backup(poses, np.ones(len(poses)))
        static = ShapeSet.from_shapes([Rect(4.5 if blocked else 20.0, 0.0, 0.0, 4.5, 1.8, id="stopped")])
        snap = Snapshot(0.0, EgoState(0.0, 0.0, 0.0), static, ShapeSet.empty(), area, (25.0, 0.0))
        cmd = backup_step(rec, snap, ShapeSet.empty(), 0.0, False)
        assert (cmd is None) == expect_none
        assert rec.state == ("follow" if expect_none else "track")


@pytest.mark.parametrize("budget_ms", [50.0, 0.2])
def test_a_recovery_plan_is_taken_when_the_budget_would_have_finished_it(monkeypatch, tmp_path, budget_ms):
    """The recovery replan of the car nose to a wall is taken max(latency, ceil(work / budget)) steps
    after it was asked for; the car holds still until then (recovery "plan" in steps.csv), and
    then drives the same manoeuvre, only later."""
    from sumo_acodwa.planning import replan
    taken = []
    real = replan.Replanner.result

    def result(self, job):
        try:
            return real(self, job)
        finally:
            taken.append((job.kind, job.asked_step, job.due_step, self.last_work_us, self.budget_us))
    monkeypatch.setattr(replan.Replanner, "result", result)
    cfg = Config().with_overrides({**FAST, "planner.replan_budget_ms": budget_ms})
    csv_path = tmp_path / "steps.csv"
    r = run_closed_loop(_nose_to_wall(0.3), cfg, 0, max_steps=1500, steps_csv=csv_path)
    assert r.reached and r.collisions == 0
    rec = [t for t in taken if t[0] == "recovery"]
    assert len(rec) == 1
    _, asked, due, work, budget = rec[0]
    assert work > 0
    assert due - asked == max(cfg.planner.replan_latency_steps, math.ceil(work / budget - 1e-9))
    import csv
    with open(csv_path) as fh:
        states = [row["recovery"] for row in csv.DictReader(fh)]
    # step k (1-based) is row k - 1: the car holds from the asking step to the one before the taking one
    assert states[asked - 1:due - 1] == ["plan"] * (due - asked)
    assert states[due - 1] != "plan"
    if budget_ms < 1.0:
        assert due - asked > cfg.planner.replan_latency_steps   # the small budget made it wait longer


def test_the_way_out_goes_round_a_car_standing_nose_to_nose():
    """A car stands 1.2 m in front of the ego's bumper on a 9 m road (a car held nose to nose, as
    sim/footprint.py holds one): the recovery plans around it (reversing first); its plan once
    ignored standing traffic, drove at the car and was handed back, 4 attempts, stuck (measured with
    Controller._standing_traffic returning nothing)."""
    area = DrivableArea.box(0.0, -4.5, 60.0, 4.5)
    x_front = 20.0 + 2.25
    car = Rect(x_front + 1.2 + 2.25, 0.0, math.pi, 4.5, 1.8, 0.0, 0.0, id="held_car")
    f = Field(area, ShapeSet.empty(), (20.0, 0.0, 0.0), (55.0, 0.0), 0, 1, moving=(car,))
    cfg = Config().with_overrides(FAST)
    r = run_closed_loop(f, cfg, 0, max_steps=2000)
    assert r.collisions == 0
    assert r.reached, f"{r.end_reason} after {r.steps} steps at {r.poses[-1]}"
    assert _reversed(r.poses)                          # it reversed to get round
    assert np.abs(r.poses[:, 1]).max() > 1.5           # and went round the car, not through it


def test_the_manoeuvre_waits_where_it_stands_clear_for_traffic_to_pass():
    """Traffic predicted on the manoeuvre's next 6 s, none where the car stands: it waits there (the
    same state, speed 0) and drives on once the car has passed; traffic it cannot stand clear of
    within 3 s hands it to the local planner; a wait is bounded by recovery.max_wait_s."""
    from sumo_acodwa.planning.recovery import Recovery, backup_step
    cfg = Config()
    xs = np.arange(0.0, 10.01, 0.1)
    ys = np.minimum(xs, 4.0)                   # the way out turns up into the other lane (y = 3.5)
    poses = np.stack([xs, ys, np.zeros_like(xs)], 1)
    area = DrivableArea.box(-10, -6, 40, 8)

    def step(rec, ego_x, car_x, car_y=3.5, dt=0.1):
        car = ShapeSet.from_shapes([Rect(car_x, car_y, math.pi, 4.5, 1.8, -10.0, 0.0, id="car")])
        snap = Snapshot(0.0, EgoState(ego_x, 0.0, 0.0), ShapeSet.empty(), car, area, (30.0, 0.0), dt)
        return backup_step(rec, snap, car, 0.0, False)

    rec = Recovery(cfg.recovery)
    rec.start_backup(poses, np.ones(len(poses)))
    cmd = step(rec, 0.0, 45.0)                 # 10 m/s, 45 m off: meets the way out in about 4 s
    assert cmd is not None and cmd.v == 0.0 and (cmd.x, cmd.y) == (0.0, 0.0) and rec.state == "track"
    assert rec.yielded_s == pytest.approx(0.1)
    cmd = step(rec, 0.0, -20.0)                # it has passed: on along the way out
    assert cmd is not None and cmd.v > 0.0 and cmd.x > 0.0
    # far beyond the look-ahead: no wait
    rec = Recovery(cfg.recovery)
    rec.start_backup(poses, np.ones(len(poses)))
    assert step(rec, 0.0, 120.0).v > 0.0
    # coming down the car's own lane within 3 s: it cannot stand clear, the local planner takes over
    rec = Recovery(cfg.recovery)
    rec.start_backup(poses, np.ones(len(poses)))
    assert step(rec, 0.0, 20.0, car_y=0.0) is None and rec.state == "follow"
    # the wait is bounded: past max_wait_s the manoeuvre goes on as before (the 4 s conflict is not
    # within the handover's 3 s)
    rec = Recovery(cfg.recovery)
    rec.start_backup(poses, np.ones(len(poses)))
    rec.yielded_s = cfg.recovery.max_wait_s
    assert step(rec, 0.0, 45.0).v > 0.0


def test_the_recovery_gets_a_car_out_from_0_1_m_beside_a_standing_car():
    """The DWA's escape off (dwa.escape_inside), a car standing 0.1 m beside a standing car: the
    recovery plans the way out from where it stands and drives it (the standing car, grown by the full
    0.2 m a side, covered the start and the planner refused it; every plan was handed back for the car
    it stands beside, 4 attempts, gave_up: measured with the growth and the check as they were)."""
    area = DrivableArea.box(0.0, -4.0, 80.0, 4.0)
    car = Rect(22.0, 1.0 - 1.8 - 0.1, 0.0, 4.5, 1.8, 0.0, 0.0, id="other")
    f = Field(area, ShapeSet.empty(), (20.0, 1.0, 0.0), (75.0, 1.0), 0, 1, moving=(car,))
    cfg = Config().with_overrides({**FAST, "dwa.escape_inside": False})
    r = run_closed_loop(f, cfg, 0, max_steps=600)
    assert r.reached and r.collisions == 0
    assert r.min_clearance_m >= 0.1 - 1e-3


def test_standing_traffic_leaves_the_car_its_start():
    """A car 0.12 m from a standing one: grown for the way out, the standing car leaves the car at least
    START_KEEP_M (grown by the full 0.2 m a side it overlapped the car's pose); one 1 m away is grown by
    the full margin."""
    from sumo_acodwa.planning.recovery import STANDING_SIDE_M, START_KEEP_M, standing_traffic
    area = DrivableArea.box(0.0, -6.0, 60.0, 6.0)
    near = Rect(20.0, -(1.8 + 0.12), 0.0, 4.5, 1.8, 0.0, 0.0, id="near")
    far = Rect(20.0, 1.8 + 1.0, 0.0, 4.5, 1.8, 0.0, 0.0, id="far")
    snap = Snapshot(0.0, EgoState(20.0, 0.0, 0.0), ShapeSet.empty(), ShapeSet.from_shapes([near, far]), area,
                    (55.0, 0.0))
    grown = standing_traffic(snap)
    d = grown.rect_distance(np.array([[20.0, 0.0, 0.0]]), 4.5, 1.8)[0]
    assert d[0] >= START_KEEP_M - 1e-9 and d[0] < 0.12
    assert d[1] == pytest.approx(1.0 - STANDING_SIDE_M)


def test_straight_backup_from_beside_a_standing_car_keeps_the_manoeuvres_margin():
    """A car 0.12 m beside a standing car, a third standing 0.53 m behind it: backing straight may come
    within 0.2 m of the one behind and never nearer to the one beside (before: None, the car within
    0.5 m of the one beside it at its first pose); a car in motion 0.3 m away still ends it there."""
    from sumo_acodwa.planning.recovery import STANDING_SIDE_M, straight_backup
    area = DrivableArea.box(0.0, -6.0, 60.0, 6.0)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    beside = Rect(20.0, -(1.8 + 0.12), 0.0, 4.5, 1.8, 0.0, 0.0, id="beside")
    behind = Rect(20.0 - 4.5 - 0.53, 0.0, 0.0, 4.5, 1.8, 0.0, 0.0, id="behind")
    traffic = ShapeSet.from_shapes([beside, behind])
    snap = Snapshot(0.0, EgoState(20.0, 0.0, 0.0), ShapeSet.empty(), traffic, area, (55.0, 0.0))
    back = straight_backup(snap, field, traffic)
    assert back is not None and len(back) == 4                          # 0.3 m: 0.53 - 0.3 >= 0.2
    d = traffic.rect_distance(back, 4.5, 1.8)
    assert np.allclose(d[:, 0], 0.12) and d[:, 1].min() >= STANDING_SIDE_M
    rolling = ShapeSet.from_shapes([beside, Rect(20.0, 1.8 + 0.3, 0.0, 4.5, 1.8, 2.0, 0.0, id="rolling")])
    assert straight_backup(replace(snap, moving=rolling), field, rolling) is None
