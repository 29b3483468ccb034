"""Vehicles coming from behind (planning/dwa.py: :func:`~sumo_acodwa.planning.dwa.rear_traffic`,
:func:`~sumo_acodwa.planning.dwa.rear_gaps`): gap acceptance before the ego's body enters their lane, no
escape from their prediction through the ego; the escape from moving vehicles keeps to the road."""

from __future__ import annotations

import csv
import gzip
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.world import EgoState

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "tests" / "data" / "follower"
L, W = 4.5, 1.8


def _car(vid: str, x: float, y: float, speed: float, yaw: float = 0.0) -> Rect:
    return Rect(x, y, yaw, L, W, speed * math.cos(yaw), speed * math.sin(yaw), id=vid, kind="vehicle")


def _rollouts(ego: EgoState, v: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.1, 3.0, 30)
    return dwa.rollout_poses(ego.x, ego.y, ego.yaw, v, w, t), t


def test_who_comes_from_behind():
    """Behind the ego its way and moving: a car 30 m back in the next lane, one in the ego's lane; not a car
    beside the ego, an oncoming one, nor one standing."""
    ego = EgoState(50.0, -4.8, 0.0, 5.0, 0.0, length=L, width=W)
    cars = [_car("next", 20.0, -1.6, 14.0), _car("own", 40.0, -4.8, 10.0), _car("beside", 48.0, -1.6, 14.0),
            _car("oncoming", 20.0, 1.6, 14.0, math.pi), _car("standing", 30.0, -1.6, 0.0)]
    moving = ShapeSet.from_shapes(cars)
    assert dwa.rear_traffic(moving, np.array([[c.yaw, L, W] for c in cars]), ego).tolist() == \
        [True, True, False, False, False]


def test_a_lane_change_needs_the_gap_the_car_from_behind_brakes_in():
    """The ego at 5 m/s in the outer lane (y = -4.8), a car in the inner lane (y = -1.6) at 14 m/s: the
    candidates that turn into the inner lane are accepted only when the car is far enough back to stay
    behind braking at dwa.rear_gap_decel_mps2 (about 14 * 0.5 + (14^2 - 5^2) / 8 + 2.5 = 31 m from its
    front to the ego's body); keeping the lane is accepted always; with the ego's centre in the inner lane
    the car is its driver's, nothing is refused."""
    cfg = Config().dwa
    ego = EgoState(50.0, -4.8, 0.0, 5.0, 0.0, length=L, width=W)
    v = np.full(3, 5.0)
    w = np.array([0.0, 0.25, 0.5])              # straight on, gently and sharply towards the inner lane
    poses, t = _rollouts(ego, v, w)
    assert poses[0, :, 1].max() < -4.7 and poses[1:, -1, 1].min() > -3.2   # the turns reach the inner lane

    def accepted(x_rear: float, ego_: EgoState = ego, poses_: np.ndarray = poses) -> list[bool]:
        rear = ShapeSet.from_shapes([_car("r", x_rear, -1.6, 14.0)])
        return dwa.rear_gaps(rear, np.array([[0.0, L, W]]), ego_, poses_, t, v, cfg).tolist()

    assert accepted(20.0) == [True, False, False]          # 30 m back: it would brake harder than 4 m/s^2
    assert accepted(-30.0) == [True, True, True]           # 80 m back: room to spare
    # the ego in the inner lane already, the car behind it there: its driver keeps the distance
    inner = EgoState(50.0, -1.8, 0.0, 5.0, 0.0, length=L, width=W)
    p_in, _ = _rollouts(inner, v, -w)
    assert accepted(40.0, inner, p_in) == [True, True, True]


def test_a_car_from_behind_in_the_lane_leaves_the_window_as_it_is():
    """A two-way street of two lanes each way, the ego in the inner lane at 6 m/s, a car coming up behind it
    in that lane at 14 m/s, 10 m from its rear: it is the follower's to brake (SUMO's drivers do). The window
    is the one without that car: the same admissible set, and the best arc stays in the lane."""
    cfg = Config()
    area = DrivableArea.box(-20.0, -6.4, 200.0, 6.4)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 3.2)
    ego = EgoState(50.0, -1.6, 0.0, 6.0, 0.0, length=L, width=W)

    def ev(moving: ShapeSet) -> dwa.Evaluation:
        dims = np.array([[0.0, L, W]] * moving.n).reshape(-1, 3)
        return dwa.evaluate(ego, field, moving, dims, (80.0, -1.6), 0.1, cfg.vehicle, cfg.dwa,
                            cfg.dwa.heading_time_s, 3.0, min_clearance=cfg.map.min_clearance_m,
                            obstacles=ShapeSet.empty())

    behind = ev(ShapeSet.from_shapes([_car("behind", 35.0, -1.6, 14.0)]))
    alone = ev(ShapeSet.empty())
    assert np.array_equal(behind.admissible, alone.admissible) and behind.admissible.any()
    best = int(np.argmax(behind.scores(np.array([0.6, 0.25, 0.15]))))
    assert np.abs(behind.poses[best, :, 1] + 1.6).max() < 1.0          # the chosen arc stays in the lane


def test_an_escape_does_not_run_off_the_road():
    """Every arc of the window crosses the line where the moving car's path lies: the ones that cross it
    before the car comes and end beyond the road's edge are no escape (field 89029: taken step after step,
    they led across both oncoming lanes); with the way to go in the hit test (:func:`_escape_road`: no
    oncoming lane from the own lanes) they are hit there."""
    adm = np.ones(3, bool)
    all_t = np.linspace(0.1, 6.0, 60)
    thr = np.full((3, 1), 0.5)
    held = np.full((3, 60), 3.0)
    held[0, 20:] = 0.0                # arc 0: in the car's path from 2 s on (the gentle one)
    held[1, 35:] = 0.0                # arc 1: from 3.5 s on
    static = np.full((3, 30), 2.0)    # arc 2: clear of the car, over an oncoming lane from 1.5 s on
    static[2, 15:] = -0.5
    assert dwa._escape_moving(adm, held, all_t, thr, 0.2).tolist() == [False, False, True]
    # with the road: nothing clears both; the one that puts the contact off longest
    assert dwa._escape_moving(adm, held, all_t, thr, 0.2, static).tolist() == [False, True, False]


def _fcd(path: Path) -> dict[str, list[tuple[float, float, float, float, float]]]:
    """Per vehicle: (time, x, y, speed, angle [deg]) of SUMO's FCD output (front bumper positions)."""
    out: dict[str, list[tuple[float, float, float, float, float]]] = {}
    with gzip.open(path) as fh:
        for _, el in ET.iterparse(fh):
            if el.tag == "timestep":
                t = float(el.get("time"))
                for v in el:
                    out.setdefault(v.get("id"), []).append((t, float(v.get("x")), float(v.get("y")),
                                                            float(v.get("speed")), float(v.get("angle"))))
                el.clear()
    return out


@pytest.mark.sumo
def test_sumo_a_car_from_behind_as_the_ego_pulls_out_past_parked_cars(tmp_path):
    """Two lanes each way, three cars parked in the ego's outer lane; as the ego pulls out past them, a
    car comes into sight 40 m behind in the inner lane at the speed limit, and an oncoming car approaches
    in the inner oncoming lane. The ego stays out of the oncoming lanes throughout, touches nothing, goes
    into the inner lane only when the car from behind is not driving up on it, and reaches the goal. On
    main's code (ff4adf5) the escape from that car's prediction through the ego (and the oncoming car's)
    took the ego 4.3 m across the centre line, 5.5 s in the oncoming lanes."""
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from traffic import judge_run

    out = tmp_path / "run"
    out.mkdir()
    res = run_scenario(RunOptions(DATA / "street2.sumocfg", out, plot=False,
                                  sumo_args=["--fcd-output", str(out / "fcd.xml.gz"), "--fcd-output.acceleration",
                                             "true"]), Config())
    assert res.summary["end_reason"] == "goal" and not res.summary["collision"]
    with open(out / "steps.csv", newline="") as fh:
        steps = list(csv.DictReader(fh))
    assert all(r["in_oncoming"] == "0" and r["wrong_way"] == "0" for r in steps)
    for r in steps:      # the whole body on the own side of the centre line (y = 0)
        x, y, yaw = float(r["x_m"]), float(r["y_m"]), float(r["yaw_rad"])
        corners = y + np.array([1, 1, -1, -1]) * 0.5 * L * math.sin(yaw) \
            + np.array([1, -1, 1, -1]) * 0.5 * W * math.cos(yaw)
        assert corners.max() < 0.0
    fcd = _fcd(out / "fcd.xml.gz")
    fast = {round(t, 1): (x, s) for t, x, _, s, _ in fcd["fast"]}
    # the first step with the centre in the inner lane (over y = -3.2): the car from behind ahead of the ego,
    # standing, or far enough back to brake comfortably (main's code: 21 m at 12.9 m/s)
    first = next(r for r in steps if float(r["y_m"]) > -3.2)
    t, x = round(float(first["time_s"]), 1), float(first["x_m"])
    xf, vf = fast[t]
    assert xf > x or vf < 1.0 or (x - 0.5 * L) - xf > 25.0
    j = judge_run(DATA / "street2.sumocfg", out)      # exact geometry against SUMO's FCD, moving cars included
    assert not j["contacts_moving"] and not j["contacts_static"] and j["in_oncoming_s"] == 0.0


def test_the_escape_road_keeps_out_of_the_oncoming_lanes_from_the_own_lanes():
    """A two-lane street each way (the ego's lanes at y < 0, the oncoming ones at y > 0): an arc's pose with a
    side over an oncoming lane is no escape for a car in its own lanes (one over the road's edge is: a swerve
    round a car driving at the ego leaves a narrow road within the horizon); for a car already over the
    oncoming lane (passing) the oncoming lanes are no bar; on one lane each way neither."""
    from sumo_acodwa.planning.lanes import LaneMap
    from sumo_acodwa.planning.raster import GridSpec
    lanes = LaneMap.from_lanes([([(0.0, -4.8), (200.0, -4.8)], 3.2, True), ([(0.0, -1.6), (200.0, -1.6)], 3.2, True),
                                ([(200.0, 1.6), (0.0, 1.6)], 3.2, False), ([(200.0, 4.8), (0.0, 4.8)], 3.2, False)],
                               GridSpec.covering(-1.0, -7.0, 201.0, 7.0, 0.25))
    poses = np.array([[[60.0, -1.6, 0.0], [60.0, 1.6, 0.0], [60.0, 8.0, 0.0]]])   # own lane, oncoming, off the road
    own = dwa._escape_road(EgoState(50.0, -1.6, 0.0, 5.0, 0.0, length=L, width=W), lanes, poses)
    assert own is not None and (own[0] < 0.0).tolist() == [False, True, False]
    assert dwa._escape_road(EgoState(50.0, 1.6, 0.0, 5.0, 0.0, length=L, width=W), lanes, poses) is None
    one = LaneMap.from_lanes([([(0.0, -1.6), (200.0, -1.6)], 3.2, True), ([(200.0, 1.6), (0.0, 1.6)], 3.2, False)],
                             GridSpec.covering(-1.0, -4.0, 201.0, 4.0, 0.25))
    assert dwa._escape_road(EgoState(50.0, -1.6, 0.0, 5.0, 0.0, length=L, width=W), one, poses) is None
    # with keep_lane (no pass near) the oncoming lane is no escape on one lane each way too: for a car in its
    # own lane, no side over it; for one 0.6 m over the centre line, no side deeper than that (a pose 0.5 m
    # over is free, one 0.8 m over is not); for one with its centre over it, no bar (it must get back)
    kept = dwa._escape_road(EgoState(50.0, -1.6, 0.0, 5.0, 0.0, length=L, width=W), one, poses, keep_lane=True)
    assert kept is not None and (kept[0] < 0.0).tolist() == [False, True, False]
    over = np.array([[[60.0, -0.4, 0.0], [60.0, -0.1, 0.0], [60.0, 1.6, 0.0]]])
    part = dwa._escape_road(EgoState(50.0, -0.3, 0.0, 5.0, 0.0, length=L, width=W), one, over, keep_lane=True)
    assert part is not None and (part[0] < 0.0).tolist() == [False, True, True]
    assert dwa._escape_road(EgoState(50.0, 0.3, 0.0, 5.0, 0.0, length=L, width=W), one, poses, keep_lane=True) is None


def test_back_in_its_lane_after_a_pass_the_car_does_not_swing_back_over_the_centre_line():
    """Field 86184 at 140.1 s: one lane each way (3.2 m), the ego back from a pass at 8.8 m/s, 0.72 m left of
    its lane's centre (its left side just over the centre line), still turned 0.12 rad towards the kerb and
    turning left at 0.07 rad/s; an oncoming car 64 m ahead at 14.2 m/s in its lane. Braking on the window's
    arcs that turn less than 0.077 rad/s meets the kerb; the constant-curvature rollouts of those between
    meet the oncoming car at 2.7 s, and only the sharpest left turn crosses its lane before it comes and reads
    clear: the car took it, swung back over the centre line, and the oncoming car braked at its limit. With
    ``keep_lane`` (no pass near) going deeper over the centre line is no escape: no arc clears both, and the
    escape keeps the gentlest, which stays in the lane."""
    from sumo_acodwa.planning.lanes import LaneMap
    from sumo_acodwa.planning.raster import GridSpec
    cfg = Config()
    one = LaneMap.from_lanes([([(0.0, -1.6), (300.0, -1.6)], 3.2, True), ([(300.0, 1.6), (0.0, 1.6)], 3.2, False)],
                             GridSpec.covering(-1.0, -4.0, 301.0, 4.0, 0.25))
    area = DrivableArea.from_lanes([([(0.0, 0.0), (300.0, 0.0)], 6.4)])
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, cfg.dwa.clearance_cap_m)
    ego = EgoState(100.0, -0.878, -0.1156, 8.79, 0.068, length=L, width=W)
    onc = ShapeSet.from_shapes([_car("onc", 164.1, 1.6, 14.16, math.pi)])
    dims = np.array([[math.pi, L, W]])

    def ev(keep: bool) -> dwa.Evaluation:
        return dwa.evaluate(ego, field, onc, dims, (113.19, -1.615), 0.1, cfg.vehicle, cfg.dwa,
                            cfg.dwa.heading_time_s, 1.09, 13.89, min_clearance=cfg.map.min_clearance_m,
                            obstacles=ShapeSet.empty(), lanes=one, keep_lane=keep)

    bare, kept = ev(False), ev(True)
    assert bare.admissible.any() and kept.admissible.any()
    # without: only the window's sharpest left turn, whose arc is over the oncoming lane within 2 s
    assert bare.w[bare.admissible].min() > 0.25
    assert bare.poses[bare.admissible][:, bare.t <= 2.0, 1].max() > 1.0
    # with: the gentlest of those the kerb allows, which keeps the car's centre in its lane over the next 2 s
    assert kept.w[kept.admissible].max() < 0.1
    assert kept.poses[kept.admissible][:, kept.t <= 2.0, 1].max() < -0.9


def _rear_gap_scan(poses, t, v, path, dtp, vk, lk, half, fp, out):
    """The rear gaps' kernel as a scan of every segment of the path at every sample (plain Python): the
    reference for the kernel's bounded search."""
    for c in range(poses.shape[0]):
        for s in range(poses.shape[1]):
            x, y, yaw = poses[c, s]
            best, bi = math.inf, 0
            for m in range(len(path) - 1):
                dx, dy = path[m + 1] - path[m]
                l2 = dx * dx + dy * dy
                if l2 < 1e-12:
                    continue
                u = min(max(((x - path[m, 0]) * dx + (y - path[m, 1]) * dy) / l2, 0.0), 1.0)
                d = (x - path[m, 0] - u * dx) ** 2 + (y - path[m, 1] - u * dy) ** 2
                if d < best:
                    best, bi = d, m
            if not math.isfinite(best):
                continue
            dx, dy = path[bi + 1] - path[bi]
            seg = math.hypot(dx, dy)
            ux, uy = dx / seg, dy / seg
            ox, oy = path[bi]
            if s == 0 and abs(-(x - ox) * uy + (y - oy) * ux) < half:
                out[3, c] = 1.0
            g, deep = math.inf, -math.inf
            for fx, fy in fp:
                px = x + math.cos(yaw) * fx - math.sin(yaw) * fy
                py = y + math.sin(yaw) * fx + math.cos(yaw) * fy
                inside = half - abs(-(px - ox) * uy + (py - oy) * ux)
                if inside <= 0.0:
                    continue
                gj = vk * ((bi + ((px - ox) * ux + (py - oy) * uy) / seg) * dtp - t[s]) - 0.5 * lk
                if gj >= -lk:
                    g, deep = min(g, gj), max(deep, inside)
            if math.isfinite(g):
                if math.isnan(out[0, c]):
                    out[0, c] = g
                    out[1, c] = max(0.0, v[c] * (math.cos(yaw) * ux + math.sin(yaw) * uy))
                if math.isnan(out[2, c]) or deep > out[2, c]:
                    out[2, c] = deep


@pytest.mark.parametrize("shape", ["straight", "bend", "u_turn", "repeats"])
def test_the_rear_gap_kernel_finds_the_segments_a_scan_of_all_finds(shape):
    """The kernel's nearest segment (started from a rollout's sample before, blocks of segments passed over
    by their bounding circles) is a full scan's, first of equals: on a straight path (ties between
    collinear segments' ends), a bend, a U-turn coming back beside its start, and a path with repeated
    points (zero-length segments); every output equal to the scan's, bit for bit, nan for nan, over
    rollouts of a window from poses in and beside the path."""
    rng = np.random.default_rng(7)
    dtp, vk = 0.1, 10.0
    k = np.arange(70)
    if shape == "straight":
        path = np.column_stack([k * 1.0, np.zeros(70)])
    elif shape == "bend":
        a = k * 0.02
        path = np.column_stack([40.0 * np.sin(a), 40.0 * (1.0 - np.cos(a))])
    elif shape == "u_turn":
        a = np.minimum(k * 0.08, math.pi)
        path = np.column_stack([np.where(k * 0.08 < math.pi, 8.0 * np.sin(a), -(k * 0.08 - math.pi) * 8.0),
                                8.0 * (1.0 - np.cos(a))])
    else:
        path = np.repeat(np.column_stack([k[:35] * 2.0, 0.1 * k[:35]]), 2, axis=0)
    fp = np.ascontiguousarray(dwa.footprint_points(L, W, 1.0)[0], np.float64)
    t = np.linspace(0.1, 3.0, 16)
    checked = 0
    for x0, y0 in [(5.0, 0.3), (20.0, 3.2), (-4.0, 1.0), (30.0, 8.0), (3.0, 14.0)]:
        yaw0 = float(rng.uniform(-0.5, 0.5))
        v = np.repeat(np.linspace(0.0, 12.0, 6), 5)
        w = np.tile(np.linspace(-0.6, 0.6, 5), 6)
        poses = np.ascontiguousarray(dwa.rollout_poses(x0, y0, yaw0, v, w, t), np.float64)
        args = (poses, t, v.astype(float), np.ascontiguousarray(path, np.float64), dtp, vk, L, 0.5 * W + 0.7, fp)
        got, want = np.full((4, len(v)), np.nan), np.full((4, len(v)), np.nan)
        dwa._rear_gap_kernel(*args, got)
        _rear_gap_scan(*args, want)
        assert np.array_equal(got, want, equal_nan=True), (x0, y0)
        checked += int(np.isfinite(want[0]).sum())
    assert checked > 0
