"""Moving vehicles predicted along their lanes (sumo_acodwa/prediction.py), in the geometry, the DWA's
clearance and the safety check, and against SUMO's own vehicles on a curved lane."""

from __future__ import annotations

import math
import subprocess
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from sumo_acodwa.config import VehicleConfig
from sumo_acodwa.geometry import Disc, Polygon, Rect, ShapeSet
from sumo_acodwa.planning import dwa, safety
from sumo_acodwa.prediction import PathPrediction, travel

R = 150.0           # arc radius [m]
V = 14.0            # speed [m/s]
L, W = 4.5, 1.8     # car [m]
LANE = 3.2          # lane width [m]


def arc(radius: float, a0: float, a1: float, step_m: float = 2.0, centre=(0.0, 0.0)) -> np.ndarray:
    """Points on a circle around ``centre`` from angle ``a0`` to ``a1`` [rad], about ``step_m`` apart."""
    n = max(2, int(abs(a1 - a0) * radius / step_m) + 1)
    a = np.linspace(a0, a1, n)
    return np.stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)], -1)


def car_on_circle(radius: float, a: float, v: float, ccw: bool = True, chord: float = 0.0,
                  ahead_rad: float = 1.0, **kw) -> ShapeSet:
    """One car on a circle around the origin at angle ``a`` [rad], heading along it, with its lane."""
    d = 1.0 if ccw else -1.0
    yaw = a + d * 0.5 * math.pi
    cx, cy = radius * math.cos(a), radius * math.sin(a)
    car = ShapeSet.from_shapes([Rect(cx, cy, yaw, L, W, v * math.cos(yaw), v * math.sin(yaw), id="car")])
    path = arc(radius, a - d * 0.1, a + d * ahead_rad)
    return car.with_paths(PathPrediction.build(car.centre, [path], [v], [kw.get("accel", 0.0)],
                                               [kw.get("v_max", 20.0)], [yaw], [chord]))


def test_travel_holds_the_speed_between_zero_and_the_top_speed():
    t = np.array([0.0, 1.0, 2.0, 5.0])
    s = travel(t, np.array([10.0, 10.0, 10.0, 16.0]), np.array([-4.0, 2.0, 0.0, 1.0]), np.full(4, 14.0))
    assert s[0] == pytest.approx([0.0, 8.0, 12.0, 12.5])     # stops after 2.5 s, 12.5 m
    assert s[1] == pytest.approx([0.0, 11.0, 24.0, 66.0])    # 14 m/s after 2 s, then cruises
    assert s[2] == pytest.approx([0.0, 10.0, 20.0, 50.0])
    assert s[3] == pytest.approx([0.0, 16.0, 32.0, 80.0])    # over the top speed already: holds its own
    # the acceleration held 1 s, then the speed reached
    s = travel(t, np.array([10.0, 10.0]), np.array([-4.0, 2.0]), np.full(2, 14.0), 1.0)
    assert s[0] == pytest.approx([0.0, 8.0, 14.0, 32.0])
    assert s[1] == pytest.approx([0.0, 11.0, 23.0, 59.0])


@pytest.mark.parametrize("chord", [0.0, L])
def test_a_car_on_an_arc_is_predicted_on_the_arc_where_the_straight_line_leaves_the_lane(chord):
    car = car_on_circle(R, -0.5 * math.pi, V, chord=chord)      # at (0, -R), heading east, turning left
    t = np.linspace(0.0, 4.0, 41)
    mo = car.motion(t)[0]
    c = car.centre[0] + mo[:, :2]
    radial = np.abs(np.hypot(c[:, 0], c[:, 1]) - R)
    along = (np.arctan2(c[:, 1], c[:, 0]) + 0.5 * math.pi) * R
    tangent = np.arctan2(c[:, 1], c[:, 0]) + 0.5 * math.pi
    # on the arc: within 0.1 m of it (the chord's midpoint sits L^2 / (8 R) = 0.017 m inside), at 14 m/s
    assert radial.max() < 0.1
    assert along == pytest.approx(V * t, abs=0.02)
    assert mo[:, 2] == pytest.approx(tangent - tangent[0], abs=2e-3)     # it turns with the lane
    # the straight line leaves the lane: more than a lane width (10.1 m) after 4 s
    straight = ShapeSet.from_shapes([Rect(0.0, -R, 0.0, L, W, V, 0.0)]).motion(t)[0]
    off = np.hypot(straight[:, 0], straight[:, 1] - R) - R
    assert off[-1] == pytest.approx(math.hypot(4 * V, R) - R, abs=1e-9)
    assert off[-1] > 10.0 and off[20] > 0.5 * LANE
    # the rectangle turns about its centre: its corners are where the turned rectangle's are
    k = 40
    got = car.rect_overlaps(np.array([[c[k, 0], c[k, 1], mo[k, 2]]]), L - 0.02, W - 0.02, t=np.array([4.0]))
    assert got[0, 0]
    shifted = c[k] + 1.0 * np.array([-math.sin(mo[k, 2]), math.cos(mo[k, 2])])   # 1 m to its left
    assert car.rect_distance(np.array([[*shifted, mo[k, 2]]]), L, 0.2, t=np.array([4.0]))[0, 0] == \
        pytest.approx(1.0 - 0.5 * W - 0.1, abs=1e-6)


def test_a_braking_car_stops_on_its_path_and_an_accelerating_one_cruises_at_its_top_speed():
    stop = car_on_circle(R, -0.5 * math.pi, 10.0, accel=-5.0)
    mo = stop.motion(np.array([2.0, 3.0, 6.0]))[0]
    assert mo[0] == pytest.approx(mo[2]) and mo[1] == pytest.approx(mo[2])       # 10 m, then standing
    assert math.hypot(*mo[2, :2]) == pytest.approx(2 * R * math.sin(10.0 / (2 * R)), abs=1e-3)
    go = car_on_circle(R, -0.5 * math.pi, 10.0, accel=2.0, v_max=14.0, ahead_rad=2.0)
    mo = go.motion(np.array([4.0]))[0, 0]
    c = go.centre[0] + mo[:2]
    assert (np.arctan2(c[1], c[0]) + 0.5 * math.pi) * R == pytest.approx(24.0 + 14.0 * 2.0, abs=0.02)


def test_beyond_its_end_a_path_goes_on_straight():
    car = ShapeSet.from_shapes([Rect(0.0, 0.0, 0.0, L, W, 10.0, 0.0)])
    car = car.with_paths(PathPrediction.build(car.centre, [np.array([[-5.0, 0.0], [10.0, 0.0]])], [10.0],
                                              [0.0], [20.0]))
    assert car.motion(np.array([3.0]))[0, 0] == pytest.approx([30.0, 0.0, 0.0])


def test_a_car_driving_against_its_path_keeps_its_velocity():
    # an automated car passing through the oncoming lane: SUMO reports it on that lane
    car = ShapeSet.from_shapes([Rect(0.0, 0.0, math.pi, L, W, -10.0, 0.0)])
    lane = np.array([[-20.0, 0.0], [80.0, 0.0]])
    p = PathPrediction.build(car.centre, [lane], [10.0], [0.0], [14.0], [math.pi], [L])
    assert not p.has[0]
    assert car.with_paths(p).motion(np.array([2.0]))[0, 0] == pytest.approx([-20.0, 0.0, 0.0])
    ok = PathPrediction.build(car.centre, [lane], [10.0], [0.0], [14.0], [math.radians(50.0)], [L])
    assert ok.has[0]


def mixed() -> ShapeSet:
    return ShapeSet.from_shapes([
        Rect(10.0, 2.0, 0.3, 4.5, 1.8, 5.0, 1.0, id="a"),
        Polygon(((20.0, 0.0), (24.0, 0.0), (24.0, 3.0), (22.0, 1.0), (20.0, 3.0)), vx=-2.0, id="p"),
        Disc(15.0, -3.0, 0.5, vy=1.5, id="d"),
        Rect(30.0, -2.0, 0.0, 1.0, 15.0, id="stop line"),
    ])


def test_obstacles_without_a_path_are_evaluated_bit_for_bit_as_at_constant_velocity():
    cv = mixed()
    far = car_on_circle(R, -0.5 * math.pi, V)                   # at (0, -150): far from every pose
    both = cv.concat(far)
    assert both.paths is not None and both.on_paths and not cv.on_paths
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(0, 35, 400), rng.uniform(-6, 6, 400), rng.uniform(-3, 3, 400)])
    t = np.repeat(np.linspace(0.0, 3.0, 20), 20)
    for distance in (True, False):
        f = cv.rect_distance if distance else cv.rect_overlaps
        g = both.rect_distance if distance else both.rect_overlaps
        np.testing.assert_array_equal(g(poses, 4.5, 1.8, t=t)[:, :cv.n], f(poses, 4.5, 1.8, t=t))
    np.testing.assert_array_equal(both._discs_at(t), cv._discs_at(t))
    dims = np.array([[0.3, 4.5, 1.8], [0.0, 4.0, 3.0], [0.0, 1.0, 1.0], [0.0, 1.0, 15.0], [0.0, L, W]])
    rp = poses[:300].reshape(15, 20, 3)
    tt = np.linspace(0.1, 3.0, 20)
    np.testing.assert_array_equal(dwa.moving_clearance(both, dims, rp, tt, 4.5, 1.8, 5.0),
                                  dwa.moving_clearance(cv, dims[:4], rp, tt, 4.5, 1.8, 5.0))
    # subsets and concatenations keep each obstacle's own path
    sub = both.subset(np.array([4, 0]))
    assert sub.paths is not None and list(sub.paths.has) == [True, False]
    np.testing.assert_array_equal(sub.motion(tt), both.motion(tt)[[4, 0]])


def oncoming_on_a_bend() -> tuple[ShapeSet, ShapeSet, float]:
    """The ego in the outer lane of a left bend (radius R + 1.6 m), an oncoming car in the inner lane
    (R - 1.6 m) 45 m ahead: its tangent points into the ego's lane. Both sets and the ego's radius."""
    r_ego, r_car = R + 0.5 * LANE, R - 0.5 * LANE
    car_a = -0.5 * math.pi + 45.0 / R
    cv = ShapeSet.from_shapes([Rect(r_car * math.cos(car_a), r_car * math.sin(car_a), car_a - 0.5 * math.pi, L, W,
                                    V * math.cos(car_a - 0.5 * math.pi), V * math.sin(car_a - 0.5 * math.pi),
                                    id="oncoming")])
    lanes = car_on_circle(r_car, car_a, V, ccw=False, chord=L)
    return cv, cv.with_paths(lanes.paths), r_ego


def test_no_phantom_conflict_with_a_car_in_the_adjacent_lane_of_a_bend():
    cv, on_lane, r_ego = oncoming_on_a_bend()
    veh = VehicleConfig()
    v = 14.0
    x, y, yaw = 0.0, -r_ego, 0.0                    # heading east along the outer lane
    t = np.linspace(0.1, 3.0, 30)
    poses = dwa.rollout_poses(x, y, yaw, np.array([v]), np.array([v / r_ego]), t)
    dims = np.array([[math.atan2(cv.vel[0, 1], cv.vel[0, 0]), L, W]])
    c_line = dwa.moving_clearance(cv, dims, poses, t, L, W, 5.0)[0]
    c_lane = dwa.moving_clearance(on_lane, dims, poses, t, L, W, 5.0)[0]
    # the straight line brings the oncoming car into the ego's lane; along its lane it passes 1.4 m
    # off (the lanes' 3.2 m less a car's width, less the disc cover's conservatism)
    assert c_line.min() < 0.0
    assert c_lane.min() > 0.9
    exact = on_lane.rect_distance(poses[0], L, W, t=t)[:, 0]
    assert exact.min() == pytest.approx(LANE - W, abs=0.05)
    # the safety filter's exact check (up to the stopping time, 1.66 s): the ego's arc is free against
    # the car on its lane only (the straight line overlaps the ego from 1.5 s on)
    ev = SimpleNamespace(v=np.array([v]), w=np.array([v / r_ego]), t=t)
    snap = SimpleNamespace(dt=0.1, ego=SimpleNamespace(x=x, y=y, yaw=yaw, length=L, width=W))
    empty = ShapeSet.empty()
    assert not safety.verify(ev, np.array([0]), snap, empty, cv, veh)[0]
    assert safety.verify(ev, np.array([0]), snap, empty, on_lane, veh)[0]


# ----------------------------------------------------------------------------- against SUMO

ARC_R = 80.0        # the test network's bend [m]


def curved_network(d: Path) -> Path:
    """A 1-lane road bending right on an arc of ARC_R over 0.9 rad to a junction, then straight on
    (turning 30 deg left there): a car every 8 s at the lane's limit; the config file."""
    import sumo
    pts = [(ARC_R * math.sin(a), -ARC_R * (1.0 - math.cos(a))) for a in np.linspace(0.0, 0.9, 31)]
    jx, jy = pts[-1]
    h = -0.9 + math.radians(30.0)
    (d / "n.nod.xml").write_text(
        f'<nodes><node id="A" x="0" y="0"/><node id="J" x="{jx:.2f}" y="{jy:.2f}" type="priority"/>'
        f'<node id="B" x="{jx + 150 * math.cos(h):.2f}" y="{jy + 150 * math.sin(h):.2f}"/></nodes>')
    shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)
    (d / "n.edg.xml").write_text(
        f'<edges><edge id="AJ" from="A" to="J" numLanes="1" speed="13.89" shape="{shape}"/>'
        '<edge id="JB" from="J" to="B" numLanes="1" speed="13.89"/></edges>')
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml",
                    "-o", "n.net.xml", "--no-turnarounds", "--offset.disable-normalization", "true"],
                   cwd=d, check=True, capture_output=True)
    (d / "n.rou.xml").write_text(
        '<routes><vType id="car" length="4.5" width="1.8" sigma="0" speedFactor="1"/>'
        '<vType id="still" length="4.5" width="1.8"/>'
        '<route id="r" edges="AJ JB"/>'
        '<vehicle id="ego" type="still" route="r" depart="0" departPos="1"><stop lane="AJ_0" endPos="6" '
        'duration="1000" parking="true"/></vehicle>'
        '<flow id="f" type="car" route="r" begin="1" end="60" period="8" departSpeed="max"/></routes>')
    cfg = d / "n.sumocfg"
    cfg.write_text('<configuration><input><net-file value="n.net.xml"/><route-files value="n.rou.xml"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    return cfg


@pytest.mark.sumo
def test_a_sumo_vehicle_is_predicted_along_its_curved_lane_and_through_the_junction(tmp_path):
    import traci
    from traci_session import start_sumo

    from sumo_acodwa.sim.backend import Backend
    from sumo_acodwa.sim.scene import Scene, drivable_area, front_to_centre
    cfg = curved_network(tmp_path)
    conn = start_sumo(cfg)
    try:
        area = drivable_area(tmp_path / "n.net.xml")
        for _ in range(30):                  # the ego is parked beside the start of the bend
            conn.simulationStep()
        scene = Scene(Backend(conn, traci.TraCIException, "traci"), "ego", area, 150.0)
        pred: dict[str, list] = {}
        actual: dict[float, tuple[np.ndarray, str]] = {}
        for step in range(150):
            conn.simulationStep()
            now = round(conn.simulation.getTime(), 1)
            if "f.0" not in conn.vehicle.getIDList():
                continue
            fx, fy = conn.vehicle.getPosition("f.0")
            lane = conn.vehicle.getLaneID("f.0")
            actual[now] = (np.array(front_to_centre(fx, fy, conn.vehicle.getAngle("f.0"), 4.5)[:2]), lane)
            mv = scene.moving()
            k = mv.ids.index("f.0") if "f.0" in mv.ids else -1
            if (step % 5 == 0 or lane.startswith(":")) and k >= 0 and mv.paths is not None and mv.paths.has[k]:
                at = mv.centre[k] + mv.motion(np.array([2.0]))[k, 0, :2]
                line = mv.centre[k] + 2.0 * mv.vel[k]
                pred.setdefault(lane, []).append((round(now + 2.0, 1), at, line))
    finally:
        conn.close()
    on_arc = [(np.hypot(*(at - actual[t][0])), np.hypot(*(line - actual[t][0]))) for t, at, line in pred["AJ_0"]
              if t in actual and actual[t][1] == "AJ_0"]
    assert len(on_arc) >= 4
    err_lane, err_line = np.array(on_arc).T
    # 2 s ahead on the bend (28 m at 13.89 m/s on 80 m): within 0.5 m along the lane, metres off on the line
    assert err_lane.max() < 0.5
    assert err_line.min() > 3.0
    inside = [np.hypot(*(at - actual[t][0])) for lane, rows in pred.items() if lane.startswith(":")
              for t, at, _ in rows if t in actual]
    print(f"2 s ahead: along the lane {err_lane.max():.3f} m, straight {err_line.min():.2f}-{err_line.max():.2f} m; "
          f"from the junction {max(inside, default=np.nan):.3f} m ({len(inside)})")
    assert inside and max(inside) < 1.0          # from inside the junction onto the lane after it


def test_braking_stops_each_obstacle_after_v2_over_2d_along_its_path():
    """braking(d): 8 m/s at 4 m/s^2 stands after 2 s, 8 m on along its path (a straight one here and
    round a right angle), then stays; the speeds and paths are the prediction's."""
    centres = np.array([[0.0, 0.0], [0.0, 10.0]])
    paths = [np.array([[-5.0, 0.0], [50.0, 0.0]]), np.array([[-5.0, 10.0], [3.0, 10.0], [3.0, -40.0]])]
    pp = PathPrediction.build(centres, paths, [8.0, 8.0], [1.0, 0.0], [13.9, 13.9]).braking(4.0)
    assert pp.accel == pytest.approx([-4.0, -4.0]) and pp.speed == pytest.approx([8.0, 8.0])
    mo = pp.motion(np.array([1.0, 2.0, 5.0]))
    assert mo[0, :, 0] == pytest.approx([6.0, 8.0, 8.0]) and mo[0, :, 1] == pytest.approx([0.0, 0.0, 0.0])
    assert mo[1, 2, :2] == pytest.approx([3.0, -5.0])        # 3 m to the corner, 5 m down after it
