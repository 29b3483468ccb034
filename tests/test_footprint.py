"""SUMO's traffic brakes for the ego's whole body (sim/footprint.py), against real SUMO.

The ego stands diagonally across the centre line of the corridor (front bumper in ``east_3``,
rear 1.2 m into the oncoming ``west_1``); an oncoming car drives down ``west_1``. SUMO maps the
ego to ``east_3`` only, so without the footprint hold the car drives into the ego's rear; with
it the car stops before the ego's body and drives on once the ego has left its lane.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.footprint import FootprintLeader, footprint_points
from sumo_acodwa.sim.scene import centre_to_front, front_to_centre, read_net

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "corridor" / "corridor.net.xml"
EGO = (120.0, -0.6, -0.45)   # centre, ENU yaw: rear-left corner at y ~ +1.3 (west_1's centre line is y = 1.75)
L, W = 4.5, 1.8


def _scenario(tmp: Path) -> Path:
    (tmp / "r.rou.xml").write_text(
        '<routes><vType id="car" length="4.5" width="1.8"/>'
        '<route id="e" edges="east"/><route id="w" edges="west"/>'
        '<vehicle id="ego" type="car" route="e" depart="0" departPos="100" departLane="3"/>'
        '<vehicle id="onc" type="car" route="w" depart="0" departLane="1" departSpeed="13.89"/>'
        '</routes>')
    cfg = tmp / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NET}"/><route-files value="r.rou.xml"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    return cfg


def _drive(tmp: Path, hold: bool, leave_at_s: float = math.inf) -> dict:
    """Stand the ego across the centre line (until ``leave_at_s``, then put it back in east_3) and
    step 25 s; the oncoming car's least distance to the ego's body, its least speed, its distance
    travelled."""
    import libsumo
    import sumolib
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_scenario(tmp)), *be.SUMO_DEFAULTS])
    try:
        libsumo.simulationStep()
        leader = FootprintLeader(libsumo, libsumo.TraCIException, "ego", read_net(NET), L, W)
        libsumo.vehicle.setSpeedMode("ego", 32)
        least_d, least_v, x0 = math.inf, math.inf, None
        for k in range(250):
            t = 0.1 * k
            pose = EGO if t < leave_at_s else (EGO[0], -5.25, 0.0)
            fx, fy, ang = centre_to_front(*pose, L)
            libsumo.vehicle.moveToXY("ego", "", -1, fx, fy, ang, keepRoute=2)
            if hold:
                leader.update(*pose)
            libsumo.simulationStep()
            if "onc" not in libsumo.vehicle.getIDList():
                break
            ox, oy = libsumo.vehicle.getPosition("onc")
            cx, cy, yaw = front_to_centre(ox, oy, libsumo.vehicle.getAngle("onc"), L)
            x0 = cx if x0 is None else x0
            d = ShapeSet.from_shapes([Rect(cx, cy, yaw, L, W)]).rect_distance(np.array([pose]), L, W)[0, 0]
            if t < leave_at_s:
                least_d = min(least_d, float(d))
                least_v = min(least_v, float(libsumo.vehicle.getSpeed("onc")))
        return dict(least_d=least_d, least_v=least_v, gone=x0 - cx, held=leader.held.copy(), events=leader.events)
    finally:
        libsumo.close()


def test_the_ego_body_covers_the_oncoming_lane():
    pts = footprint_points(*EGO, L, W)
    assert pts.shape == (2 * 9 + 2 * 4 + 1, 2)      # the outline every <= 0.5 m, and the centre
    assert np.hypot(*np.diff(pts[:-1], axis=0).T).max() <= 0.5 + 1e-9
    assert pts[:, 1].max() == pytest.approx(-0.6 + 2.25 * math.sin(0.45) + 0.9 * math.cos(0.45), abs=1e-9)
    assert pts[:, 1].max() > 1.75 - 0.9 - 0.3   # within the band a car on west_1 sweeps


def test_without_the_hold_the_oncoming_car_drives_into_the_ego(tmp_path):
    r = _drive(tmp_path, hold=False)
    assert r["least_d"] <= 0.0          # SUMO's car does not see the ego's rear in its lane
    assert r["least_v"] > 10.0          # and never brakes


def test_with_the_hold_the_oncoming_car_stops_before_the_body_and_goes_on_after(tmp_path):
    r = _drive(tmp_path, hold=True, leave_at_s=15.0)
    assert r["least_v"] == pytest.approx(0.0, abs=0.05)   # it stopped for the ego
    # clear of the body: its front stops min gap + 3 m along the lane before the ego's first point in
    # its band; the least distance, diagonal to the ego's slanted side, is less (2.3 m measured)
    assert 1.5 <= r["least_d"] <= 6.0
    assert r["events"] > 0
    assert r["held"] == {}                                   # released once the ego left west_1
    assert r["gone"] > 100.0                                 # and it drove on


def _head_on(tmp: Path, tell_speed: bool, v0: float = 13.9, brake_at_m: float = 55.0) -> dict:
    """The ego drives east down the middle of the westbound ``west_1`` at ``v0`` towards the oncoming
    car and brakes at 4.5 m/s^2 to a stop once the car is ``brake_at_m`` ahead; the hold is told
    the ego's speed (``tell_speed``) or not. The least distance between the two bodies, the car's
    least speed."""
    import libsumo
    import sumolib
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_scenario(tmp)), *be.SUMO_DEFAULTS])
    try:
        libsumo.simulationStep()
        leader = FootprintLeader(libsumo, libsumo.TraCIException, "ego", read_net(NET), L, W, ego_decel_mps2=4.5)
        libsumo.vehicle.setSpeedMode("ego", 32)
        x, v, braking, least_d, least_v = 60.0, v0, False, math.inf, math.inf
        for _ in range(300):
            ox, oy = libsumo.vehicle.getPosition("onc")
            cx, cy, yaw = front_to_centre(ox, oy, libsumo.vehicle.getAngle("onc"), L)
            braking = braking or cx - x < brake_at_m
            v = max(0.0, v - 4.5 * 0.1) if braking else v
            x += 0.1 * v
            pose = (x, 1.75, 0.0)
            libsumo.vehicle.moveToXY("ego", "", -1, *centre_to_front(*pose, L), keepRoute=2)
            leader.update(*pose, v if tell_speed else 0.0)
            libsumo.simulationStep()
            if "onc" not in libsumo.vehicle.getIDList():
                break
            ox, oy = libsumo.vehicle.getPosition("onc")
            cx, cy, yaw = front_to_centre(ox, oy, libsumo.vehicle.getAngle("onc"), L)
            least_d = min(least_d, float(ShapeSet.from_shapes([Rect(cx, cy, yaw, L, W)]).rect_distance(
                np.array([pose]), L, W)[0, 0]))
            least_v = min(least_v, float(libsumo.vehicle.getSpeed("onc")))
        return dict(least_d=least_d, least_v=least_v, stood_at=x)
    finally:
        libsumo.close()


def test_a_car_the_ego_drives_at_in_its_lane_brakes_for_the_way_the_ego_still_covers(tmp_path):
    # SUMO takes the ego for a leader driving west, away from the car: told only where the ego is,
    # the hold brakes the car for a standing ego, too late for one still coming at it
    blind = _head_on(tmp_path, tell_speed=False)
    assert blind["least_d"] <= 0.0
    told = _head_on(tmp_path, tell_speed=True)
    assert told["least_d"] >= 1.0                 # both stopped, apart (1.7 m measured)
    assert told["least_v"] == pytest.approx(0.0, abs=0.05)
    assert told["stood_at"] == pytest.approx(blind["stood_at"], abs=0.5)    # the ego drove the same


@pytest.mark.parametrize("scenario", ["real_berlin", "real_braunschweig", "real_ingolstadt", "corridor_dense"])
def test_the_lane_locator_gives_sumos_convert_road_on_the_normal_lanes(scenario):
    """LaneLocator answers convertRoad itself on the normal lanes and asks SUMO where an internal
    lane is as near: on points scattered about the lanes of four shipped networks, every answer it
    gives is SUMO's lane, position (to 1e-9 m) and band decision, and every point it calls far is
    out of the band for SUMO too."""
    import libsumo

    from sumo_acodwa.sim.footprint import ASK, BAND_MARGIN_M, CAR_WIDTH_M, FAR, LOCATOR_SLACK_M, LaneLocator
    band = 0.5 * CAR_WIDTH_M + BAND_MARGIN_M
    cfg = next((ROOT / "scenarios" / scenario).glob("*.sumocfg"))
    libsumo.start([be.sumo_binary(False), "-c", str(cfg), *be.SUMO_DEFAULTS, "--no-warnings"])
    try:
        net = read_net(libsumo.simulation.getOption("net-file"))
        loc = LaneLocator(net, band + LOCATOR_SLACK_M)
        rng = np.random.default_rng(3)
        lanes = [ln for e in net.getEdges(withInternal=False) for ln in e.getLanes() if ln.allows("passenger")]
        pts = []
        for k in rng.integers(len(lanes), size=1500):       # about the normal lanes, up to 3-4 m off them
            sh = np.asarray(lanes[k].getShape())
            i, f = rng.integers(len(sh) - 1), rng.random()
            pts.append(sh[i] + f * (sh[i + 1] - sh[i]) + rng.normal(0.0, 1.5, 2))
        status, lane, pos, at = loc.locate(np.array(pts))
        counts = {"far": 0, "here": 0, "ask": 0, "differ": 0}
        for (px, py), st, k, p, (cx, cy) in zip(pts, status, lane, pos, at):
            try:
                edge, sp, idx = libsumo.simulation.convertRoad(float(px), float(py), False, "passenger")
                sx, sy = libsumo.simulation.convert2D(edge, sp, idx)
                sumo_in = math.hypot(px - sx, py - sy) <= band
            except libsumo.TraCIException:
                sumo_in = False
            if st == FAR:
                counts["far"] += 1
                assert not sumo_in
            elif st == ASK:
                counts["ask"] += 1
            else:
                counts["here"] += 1
                mine_in = not math.isnan(cx) and math.hypot(px - cx, py - cy) <= band
                same = mine_in == sumo_in and (not sumo_in or (loc.edges[k], int(loc.index[k])) == (edge, idx)
                                               and abs(p - sp) < 1e-9 and math.hypot(cx - sx, cy - sy) < 1e-9)
                counts["differ"] += not same
        # measured: SUMO's answer everywhere on Berlin, Braunschweig and the corridor; on Ingolstadt
        # SUMO picks an internal lane 1.6 m off over a normal lane 0.3 m off at one junction (9 of 20000)
        assert counts["differ"] <= 0.002 * counts["here"], counts
        assert counts["here"] > 0.4 * len(pts) and counts["far"] > 0.1 * len(pts), counts
    finally:
        libsumo.close()


def _beside_scenario(tmp: Path) -> Path:
    (tmp / "b.rou.xml").write_text(
        '<routes><vType id="car" length="4.5" width="1.8"/><route id="e" edges="east"/>'
        '<vehicle id="ego" type="car" route="e" depart="0" departPos="100" departLane="0"/>'
        '<vehicle id="blk2" type="car" route="e" depart="0" departPos="128" departLane="2">'
        '<stop lane="east_2" endPos="128" duration="1000"/></vehicle>'
        '<vehicle id="blk3" type="car" route="e" depart="0" departPos="128" departLane="3">'
        '<stop lane="east_3" endPos="128" duration="1000"/></vehicle>'
        '<vehicle id="side" type="car" route="e" depart="0" departPos="120" departLane="2" departSpeed="0"/>'
        '</routes>')
    cfg = tmp / "b.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NET}"/><route-files value="b.rou.xml"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    return cfg


@pytest.mark.parametrize("keep", [True, False])
def test_a_car_beside_the_body_keeps_its_lane(tmp_path, keep):
    """The ego stands with its centre 0.02 m inside east_0 (SUMO has it there) and its left side
    0.88 m into east_1; beside it, in east_2, a car stands behind a stopped one (east_3 is shut too).
    SUMO's driver jumps sideways into east_1, free as SUMO sees it, into the ego's body (exact
    distance 0); with the footprint it keeps east_2 while it is alongside (its lane change mode 0),
    and its own mode (1621) comes back once the ego has left."""
    import libsumo
    import sumolib
    ego = (120.0, -10.52, 0.0)   # east_0 | east_1 at y = -10.5; east_1's band reaches y = -9.95
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_beside_scenario(tmp_path)), *be.SUMO_DEFAULTS])
    try:
        libsumo.simulationStep()
        leader = FootprintLeader(libsumo, libsumo.TraCIException, "ego", read_net(NET), L, W)
        libsumo.vehicle.setSpeedMode("ego", 32)
        least, lanes = math.inf, set()
        for k in range(120):
            pose = ego if k < 100 else (60.0, -12.25, 0.0)     # the ego leaves at 10 s
            libsumo.vehicle.moveToXY("ego", "", -1, *centre_to_front(*pose, L), keepRoute=2)
            libsumo.vehicle.setSpeed("ego", 0.0)
            if keep:
                leader.update(*pose)
            libsumo.simulationStep()
            if k < 100:
                fx, fy = libsumo.vehicle.getPosition("side")
                side = Rect(*front_to_centre(fx, fy, libsumo.vehicle.getAngle("side"), L), L, W)
                least = min(least, float(ShapeSet.from_shapes([side]).rect_distance(np.array([ego]), L, W).min()))
                lanes.add(libsumo.vehicle.getLaneID("side"))
                assert libsumo.vehicle.getLaneID("ego") == "east_0"
        if keep:
            assert lanes == {"east_2"} and least > 3.0
            assert libsumo.vehicle.getLaneChangeMode("side") == 1621 and not leader.kept
        else:
            assert "east_1" in lanes and least == 0.0
    finally:
        libsumo.close()


def test_one_egos_release_does_not_undo_anothers_hold(tmp_path):
    """Two egos' holds on one board: the oncoming car is held to the least speed either wants (0),
    one ego letting it go leaves it held by the other, and it drives on only once neither holds it."""
    import libsumo
    import sumolib

    from sumo_acodwa.sim.footprint import HoldBoard
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_scenario(tmp_path)), *be.SUMO_DEFAULTS])
    try:
        board = HoldBoard(libsumo, libsumo.TraCIException)
        for _ in range(10):
            libsumo.simulationStep()
        board.hold("a", "onc", 0.0)
        board.hold("b", "onc", 5.0)
        speeds = []
        for k in range(60):
            if k == 10:
                board.release("b", "onc")     # b, later in the step, lets it go: a still holds it
            if k == 40:
                board.release("a", "onc")
            libsumo.simulationStep()
            speeds.append(libsumo.vehicle.getSpeed("onc"))
        assert max(speeds[35:40]) == 0.0          # braked (4.5 m/s², 3.1 s from 13.89 m/s) to a stop and held there
        assert speeds[-1] > 1.0 and "onc" not in board.speeds
    finally:
        libsumo.close()



def _own_lane_scenario(tmp: Path, front_m: float, speed: float = 0.0) -> Path:
    (tmp / "o.rou.xml").write_text(
        '<routes><vType id="car" length="4.5" width="1.8"/><route id="e" edges="east"/>'
        '<vehicle id="ego" type="car" route="e" depart="0" departPos="160" departLane="1"/>'
        f'<vehicle id="car" type="car" route="e" depart="0" departPos="{front_m}" departLane="1" '
        f'departSpeed="{speed}"/></routes>')
    cfg = tmp / "o.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NET}"/><route-files value="o.rou.xml"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    return cfg


@pytest.mark.parametrize(("front_m", "kept"), [(117.5, True), (114.0, False)])
def test_a_car_on_the_egos_own_lane_keeps_it_only_where_its_jump_lands_in_the_body(tmp_path, front_m, kept):
    """The ego stands with its centre 0.05 m inside east_1 (SUMO has it there, by its front bumper)
    and its right side 0.85 m into east_0, whose band it covers from x = 117.75 on. A car stands
    behind it on east_1: with its front 0.25 m behind that stretch a jump to east_0 would put it into
    the body, and it keeps its lane (mode 0) until the ego lets it go; 3.75 m behind, it keeps its own
    mode (1621): kept there too, a car behind a straddling agent and the ones behind it waited for
    each other (docs/algorithm.md)."""
    import libsumo
    import sumolib
    ego = (120.0, -10.45, 0.0)
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_own_lane_scenario(tmp_path, front_m)), *be.SUMO_DEFAULTS])
    try:
        libsumo.simulationStep()
        leader = FootprintLeader(libsumo, libsumo.TraCIException, "ego", read_net(NET), L, W)
        libsumo.vehicle.setSpeedMode("ego", 32)
        for _ in range(3):
            libsumo.vehicle.moveToXY("ego", "", -1, *centre_to_front(*ego, L), keepRoute=2)
            libsumo.vehicle.setSpeed("ego", 0.0)
            leader.update(*ego)
            libsumo.simulationStep()
        assert libsumo.vehicle.getLaneID("ego") == "east_1"
        assert leader.spans(*ego)["east_0"][0] == pytest.approx(117.75, abs=0.3)
        assert libsumo.vehicle.getLaneID("car") == "east_1"
        assert libsumo.vehicle.getLanePosition("car") == pytest.approx(front_m, abs=0.05)
        assert leader.kept == ({"car"} if kept else set())
        assert libsumo.vehicle.getLaneChangeMode("car") == (0 if kept else 1621)
        leader.release()
        assert libsumo.vehicle.getLaneChangeMode("car") == 1621
        libsumo.simulationStep()
    finally:
        libsumo.close()


def test_a_fast_car_on_the_egos_own_lane_keeps_it_where_it_could_not_stop_after_the_jump(tmp_path):
    """As above, but the car drives at 12 m/s, its front 17 m behind the stretch of east_0 the ego's
    body covers when the keep is checked: a jump there would put it in front of the body closer than
    it can stop (16 m at 4.5 m/s^2, 18.2 m with the step and 1 m), and it keeps east_1 (mode 0); the one-step
    reach alone (2.2 m)
    let it jump (tests/test_stress.py field 3: such a car jumped 14 m before the body and hit it)."""
    import libsumo
    import sumolib
    ego = (120.0, -10.45, 0.0)
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(_own_lane_scenario(tmp_path, 98.0, 12.0)),
                   *be.SUMO_DEFAULTS])
    try:
        libsumo.simulationStep()
        leader = FootprintLeader(libsumo, libsumo.TraCIException, "ego", read_net(NET), L, W)
        libsumo.vehicle.setSpeedMode("ego", 32)
        libsumo.vehicle.setLaneChangeMode("car", 0)        # no jump before the keep is looked at
        libsumo.vehicle.setSpeedMode("car", 0)             # nor braking for the ego: 12 m/s on
        libsumo.vehicle.setSpeed("car", 12.0)
        for _ in range(2):
            libsumo.vehicle.moveToXY("ego", "", -1, *centre_to_front(*ego, L), keepRoute=2)
            libsumo.vehicle.setSpeed("ego", 0.0)
            libsumo.simulationStep()
        libsumo.vehicle.setLaneChangeMode("car", 1621)
        lo = leader.spans(*ego)["east_0"][0]
        gap = lo - libsumo.vehicle.getLanePosition("car")
        assert libsumo.vehicle.getLaneID("car") == "east_1" and 16.5 < gap < 18.0
        assert libsumo.vehicle.getSpeed("car") == pytest.approx(12.0, abs=0.1)
        leader.update(*ego)
        assert leader.kept == {"car"} and libsumo.vehicle.getLaneChangeMode("car") == 0
    finally:
        libsumo.close()
