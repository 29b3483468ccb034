"""generate --net FILE --from EDGE --to EDGE: route fields on any network; areal densities."""

from __future__ import annotations

import hashlib
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import shapely

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import lane_polygon
from sumo_acodwa.errors import InputError
from sumo_acodwa.planning.passage import classify_passage
from sumo_acodwa.scenario import generate as g
from sumo_acodwa.scenario.files import read_scenario

ROOT = Path(__file__).resolve().parents[1]
INGOLSTADT = ROOT / "networks" / "real_ingolstadt" / "ingolstadt.net.xml.gz"
BRAUNSCHWEIG = ROOT / "networks" / "real_braunschweig" / "braunschweig.net.xml"
ING_FROM, ING_TO = "29119850.76", "28639688#1"     # 93 m, two signalised junctions, 3-lane curve
L, W = 4.5, 1.8


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sumo_acodwa", "generate", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})


def digest(d: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.iterdir())}


@pytest.mark.sumo
def test_net_field_loads_on_the_route_lanes_comfortable_without_a_jump(tmp_path, capfd):
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.cosim import start_pose
    from sumo_acodwa.sim.scene import Scene, drivable_area, read_net

    out = tmp_path / "g"
    res = cli("--net", str(INGOLSTADT), "--from", ING_FROM, "--to", ING_TO, "--density", "very_dense", "--seed", "1",
              "--out", str(out))
    assert res.returncode == 0, res.stderr
    cfg = out / "ingolstadt_very_dense_s1.sumocfg"
    assert res.stdout.strip() == f"wrote {cfg}"
    assert (out / "ingolstadt_very_dense_s1.net.xml.gz").read_bytes() == INGOLSTADT.read_bytes()
    scn = read_scenario(cfg)
    net = read_net(scn.net)
    route, _ = net.getShortestPath(net.getEdge(ING_FROM), net.getEdge(ING_TO), vClass="passenger")
    route_ids = [e.getID() for e in route]
    area = drivable_area(scn.net, net, route_edges=route_ids, margin_m=30.0)
    lanes = shapely.union_all([lane_polygon(ln.getShape(), ln.getWidth()) for e in route for ln in e.getLanes()
                               if ln.allows("passenger")])
    capfd.readouterr()
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        be.step(b)
        c = b.conn
        assert list(c.vehicle.getRoute("ego")) == route_ids and c.vehicle.getRoadID("ego") == ING_FROM
        assert c.vehicle.getLanePosition("ego") == pytest.approx(g.ROUTE_DEPART_POS_M, abs=1e-6)
        scene = Scene(b, "ego", area, 60.0)
        start = start_pose(scn, scene)
        sumo_pose = scene.ego_pose()        # where SUMO inserted the ego = its start param (2-decimal rounding)
        assert math.hypot(sumo_pose[0] - start[0], sumo_pose[1] - start[1]) < 0.01
        assert sumo_pose[2] == pytest.approx(start[2], abs=1e-3)
        scene.place(*start, 2.78)           # what the co-simulation does first
        for _ in range(5):
            be.step(b)
            scene.update_static()           # stop-starting events, as the co-simulation reads them
        static = scene.static()
        vehicles = [v for v in c.vehicle.getIDList() if v != "ego"]
    finally:
        b.close()
    assert "implied speed" not in capfd.readouterr().err
    # every obstacle of the files is an obstacle SUMO placed, on a lane of the route, clear of start and goal
    add = (out / "ingolstadt_very_dense_s1.add.xml").read_text()
    n_files = len(vehicles) + add.count("<poi ") + add.count("<poly ")
    assert n_files == static.n == g.obstacle_count(g.DENSITIES["very_dense"], g.route_layout(net, list(route)).area_m2)
    assert static.n == 5 and len(vehicles) >= 1
    assert len(scene.off_road_stopped) == 0
    assert lanes.buffer(0.01).contains(shapely.points(static.centre)).all()
    goal = scn.ego.point_param("goal", 2)
    assert np.hypot(*(static.centre - np.array(start[:2])).T).min() >= g.ROUTE_CLEAR_M
    assert np.hypot(*(static.centre - np.array(goal)).T).min() >= g.ROUTE_CLEAR_M
    last = net.getEdge(ING_TO)
    assert min(math.hypot(goal[0] - x, goal[1] - y) for ln in last.getLanes() for x, y in ln.getShape()[-1:]) < 7.0
    ps = classify_passage(area, static, start, goal, L, W, minimum_m=0.4)   # the field as SUMO placed it
    # the search holds the margin at its samples; between two the clearance may dip by half their spacing
    assert ps.kind == "comfortable" and ps.path.min_clearance_m >= 0.4 - 0.5 * Config().hybrid.sample_spacing_m


def one_line(res: subprocess.CompletedProcess, pattern: str) -> None:
    import re
    assert res.returncode == 2, (res.returncode, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert re.search(pattern, lines[0]), lines[0]


def test_bad_net_inputs_exit_2_with_one_line(tmp_path):
    base = ["--density", "dense", "--seed", "1", "--out", str(tmp_path / "o")]
    one_line(cli("--net", str(INGOLSTADT), "--from", "nosuch", "--to", ING_TO, *base),
             r"--from 'nosuch': no such edge in network .*ingolstadt.net.xml.gz")
    corridor = str(ROOT / "networks" / "corridor" / "corridor.net.xml")
    one_line(cli("--net", corridor, "--from", "east", "--to", "west", *base),
             r"no passenger route from edge 'east' to edge 'west' in network .*corridor.net.xml")
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='a'>\n<lane", encoding="utf-8")
    one_line(cli("--net", str(bad), "--from", "a", "--to", "a", *base), r"net file .*bad.net.xml cannot be read")
    one_line(cli("--net", str(tmp_path / "none.net.xml.gz"), "--from", "a", "--to", "a", *base),
             r"network file not found: .*none.net.xml.gz")
    one_line(cli("--net", str(BRAUNSCHWEIG), "--from", "33049438#1", "--to", "166445406", "--density", "150",
                 "--seed", "1", "--max-draws", "2", "--out", str(tmp_path / "o")),
             r"no passable field of 85 obstacles in 2 draws \(seed 1\); lower the density")
    one_line(cli("--net", str(INGOLSTADT), "--from", ING_FROM, *base), r"give both --from and --to")
    one_line(cli("--net", corridor, "--network", "plaza", "--from", "east", "--to", "east", *base),
             r"give the network once")
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_same_arguments_give_byte_identical_files(tmp_path):
    args = (str(BRAUNSCHWEIG), "dense", 3)
    kw = dict(from_edge="33049438#1", to_edge="166445406", net_is_file=True)
    a = g.generate_scenario(*args, tmp_path / "a", **kw)
    b = g.generate_scenario(*args, tmp_path / "b", **kw)
    c = g.generate_scenario(str(BRAUNSCHWEIG), "dense", 4, tmp_path / "c", **kw)
    assert digest(a.parent) == digest(b.parent) and len(digest(a.parent)) == 4
    assert digest(a.parent)["braunschweig_dense_s3.rou.xml"] != digest(c.parent)["braunschweig_dense_s4.rou.xml"]


def test_densities_scale_with_the_field_area():
    from sumo_acodwa.sim.scene import drivable_area
    counts, areas = {}, {}
    for name in ("corridor", "plaza"):
        p, _ = g.resolve_network(name)
        areas[name] = g.field_area_m2(drivable_area(str(p)), g.LAYOUTS[name])
    p, _ = g.resolve_network("grid")
    net = g._read(p)
    areas["grid"] = g.route_layout(net, g.find_route(net, p, *g.ROUTES["grid"])).area_m2
    for name, a in areas.items():
        counts[name] = tuple(g.obstacle_count(g.DENSITIES[d], a) for d in ("sparse", "dense", "very_dense"))
    assert areas["corridor"] == pytest.approx(3780.0, abs=1.0)       # 180 m x 21 m, six lanes
    assert counts["corridor"] == (11, 25, 45)                         # as before: the density study's fields
    assert areas["plaza"] == pytest.approx(2154.0, abs=2.0)           # 50 x 50 m less the start and goal discs
    assert counts["plaza"] == (6, 14, 26)                             # was 2, 6, 10 (40 m of "field length")
    assert areas["grid"] == pytest.approx(1402.0, abs=2.0)            # 2 lanes x 3 edges, two junctions
    assert counts["grid"] == (4, 9, 17)                               # was 3, 6, 10 on one straight edge
    for name, a in areas.items():                                     # the same obstacles per m^2 everywhere
        assert counts[name][2] == pytest.approx(12.0 * a / 1000.0, abs=0.5)


def test_grid_field_follows_a_route_through_its_junctions(tmp_path):
    cfg = g.generate_scenario("grid", "dense", 2, tmp_path / "g")
    rou = cfg.with_suffix(".rou.xml").read_text()
    assert '<route id="r_ego" edges="A0B0 B0B1 B1C1"/>' in rou
    add = cfg.with_suffix(".add.xml").read_text()
    obs_edges = {e for e in ("A0B0", "B0B1", "B1C1") if f'route="r_{e}"' in rou or f'lane="{e}_' in add}
    assert len(obs_edges) >= 2
    xy = file_obstacles(cfg)
    junctions = np.array([(100.0, 0.0), (100.0, 100.0)])   # B0 (a left turn), B1 (signalised, a right turn)
    near = np.hypot(*(xy[:, None, :] - junctions[None]).transpose(2, 0, 1)).min(axis=1)
    # the count follows the area; which draw the passage guarantee accepts depends on the
    # classifier, but the field reaches the junctions' surroundings in any draw
    assert len(xy) == 9 and (near < 25.0).sum() >= 1


def file_obstacles(cfg: Path) -> np.ndarray:
    """Obstacle centres from the files: cars from their lane and front bumper, cones, barrier centres."""
    import xml.etree.ElementTree as ET
    scn = read_scenario(cfg)
    net = g._read(scn.net)
    pts = []
    rou = ET.parse(cfg.with_suffix(".rou.xml")).getroot()
    add = ET.parse(cfg.with_suffix(".add.xml")).getroot()
    pas = {pa.get("id"): pa for pa in add.iter("parkingArea")}
    for v in rou.iter("vehicle"):
        if v.get("id") == "ego":
            continue
        stop = v.find("stop")
        lane = stop.get("lane") or pas[stop.get("parkingArea")].get("lane")
        pts.append(g._slot(net.getLane(lane)).vehicle(float(v.get("departPos")))[:2])
    pts += [(float(p.get("x")), float(p.get("y"))) for p in add.iter("poi")]
    for poly in add.iter("poly"):
        xy = np.array([[float(c) for c in q.split(",")] for q in poly.get("shape").split()])[:-1]
        pts.append(tuple(xy.mean(axis=0)))
    return np.array(pts)


def test_route_without_room_is_refused():
    p = INGOLSTADT
    net = g._read(p)
    with pytest.raises(InputError, match="too short|a field needs more than"):
        g.route_layout(net, g.find_route(net, p, "28639688#3", "28639688#3"))


BERLIN = ROOT / "networks" / "real_berlin" / "berlin.net.xml.gz"   # cut of the wheel's tools/game/DRT
BER_FROM, BER_TO = "143308546#9", "-71028777#2"    # 206 m, a signalised junction, a corner the road keeps 0.3 m at


def test_obstacles_are_judged_against_the_empty_roads_own_margin():
    """The corner of this Berlin route leaves the empty road 0.30 m, not 0.40 m: a field is accepted
    when its obstacles keep 0.40 m from the path and the road edge 0.30 m, as the empty road does."""
    from sumo_acodwa.config import Config
    from sumo_acodwa.planning.hybrid_astar import path_clearance
    from sumo_acodwa.planning.passage import passage_field, road_margin
    from sumo_acodwa.sim.scene import drivable_area
    net = g._read(BERLIN)
    lay = g.route_layout(net, g.find_route(net, BERLIN, BER_FROM, BER_TO))
    cfg = Config()
    area = drivable_area(str(BERLIN), net, route_edges=list(lay.edges), margin_m=cfg.map.area_margin_m)
    box, cache = area.bounds(), {}
    start = (lay.start[0], lay.start[1], math.radians(90.0 - lay.start[2]))
    kw = dict(length_m=L, width_m=W, veh=cfg.vehicle, reverse=False, cfg=cfg.hybrid,
              goal_tolerance_m=cfg.planner.goal_tolerance_m, plan_box=box, field_cache=cache)
    road = road_margin(area, start, lay.goal, g.ROAD_MARGINS_M, **kw)
    assert road.margin_m == 0.3 and road.kind == "tight"          # 0.4 m was tried and failed
    assert "0.40 m: hybrid A* (search space exhausted" in road.detail
    assert 0.3 - 0.005 <= road.path.min_clearance_m < 0.4
    obs = g._draw_route(np.random.default_rng(2), g.obstacle_count(g.DENSITIES["dense"], lay.area_m2), lay,
                        area.geom)
    static = g._shapes(obs)
    assert static.n == 4
    ps = classify_passage(area, static, start, lay.goal, comfortable_m=0.4, minimum_m=0.4,
                          road_margin_m=road.margin_m, **kw)
    assert ps.kind == "comfortable"
    to_obstacles = static.rect_distance(ps.path.poses, L, W).min()
    empty = passage_field(area, g._shapes([]), start[:2], lay.goal, cfg.map.field_cell_m, cap_m=3.0, plan_box=box)
    to_road = path_clearance(empty, ps.path.poses, L, W, None).min()
    assert to_obstacles >= 0.4 - 0.005                              # exact geometry
    assert 0.3 - 0.005 <= to_road < 0.4                             # the corner: as narrow as the road, no narrower


def test_relieve_road_moves_the_edge_on_the_road_only():
    from sumo_acodwa.drivable import DrivableArea
    from sumo_acodwa.geometry import Disc, ShapeSet
    from sumo_acodwa.planning.clearance_field import ClearanceField
    from sumo_acodwa.planning.passage import relieve_road
    area = DrivableArea.box(0.0, 0.0, 20.0, 6.0)
    f = ClearanceField.build(area, ShapeSet.from_shapes([Disc(10.0, 3.0, 0.5)]), 0.1, 3.0, (-2.0, -2.0, 22.0, 8.0))
    r = relieve_road(f, 0.25)
    on = f.edge > 0
    assert on.sum() > 10000 and (~on).sum() > 1000
    assert np.allclose(r.edge[on], np.minimum(f.edge[on] + 0.25, 3.0)) and (r.edge[~on] == 0).all()
    assert (r.obstacle == f.obstacle).all() and np.allclose(r.dist, np.minimum(r.obstacle_slots(), r.edge))
    assert relieve_road(f, 0.0) is f
    with pytest.raises(InputError):
        relieve_road(f, -0.1)


def test_background_routes_keep_off_the_route_lanes():
    net = g._read(INGOLSTADT)
    route = g.find_route(net, INGOLSTADT, "737320747#4", "24890429#2")
    flows = g.background_routes(net, route)
    on = {e.getID() for e in route}
    nodes = {e.getToNode().getID() for e in route[:-1]}
    assert flows == g.background_routes(net, route) and 1 <= len(flows) <= 1 + g.MAX_CROSSING_FLOWS
    for edges in flows:
        assert not on & set(edges)                                  # the obstacles' lanes stay free of traffic
        es = [net.getEdge(e) for e in edges]
        assert all(b in a.getOutgoing() for a, b in zip(es, es[1:]))   # a connected route SUMO can drive
        assert sum(e.getLength() for e in es) <= g.MAX_FLOW_LENGTH_M
    assert any(net.getEdge(e).getToNode().getID() in nodes for edges in flows for e in edges[:-1])
