"""Real SUMO networks (Ingolstadt, Braunschweig, Berlin cuts): the drivable area, gz files, parking."""

from __future__ import annotations

import gzip
import logging
import math
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon as ShapelyPolygon

from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea, lane_polygon
from sumo_acodwa.errors import ScenarioError
from sumo_acodwa.geometry import Rect
from sumo_acodwa.planning.raster import GridSpec
from sumo_acodwa.scenario import files
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import RunOptions, run_scenario, wait_for_ego
from sumo_acodwa.sim.scene import Scene, drivable_area, exact_clearance, on_road_share, read_net, route_corridor

ROOT = Path(__file__).resolve().parents[1]
REAL = ["real_ingolstadt", "real_braunschweig", "real_berlin"]
CELL_M = 0.1


def cfg_of(name: str) -> Path:
    return ROOT / "scenarios" / name / f"{name}.sumocfg"


_CACHE: dict = {}


def net_and_area(name: str):
    if name not in _CACHE:
        scn = read_scenario(cfg_of(name))
        net = read_net(scn.net)
        _CACHE[name] = (scn, net, drivable_area(scn.net, net))
    return _CACHE[name]


def passenger_lanes(net, internal: bool = True):
    return [ln for e in net.getEdges(withInternal=internal) for ln in e.getLanes() if ln.allows("passenger")]


def lane_samples(lane, step_m: float = 0.5, inset_m: float = 0.05) -> np.ndarray:
    """Points on a lane every ``step_m`` along it, at 5 lateral offsets up to +-(w/2 - inset_m).

    The first and last 5 cm are left out (a lane's flat end is cut perpendicular to its end segment).
    """
    pts = np.asarray(lane.getShape(), float)[:, :2]
    seg = np.diff(pts, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    pts, seg, seg_len = pts[np.r_[True, seg_len > 1e-9]], seg[seg_len > 1e-9], seg_len[seg_len > 1e-9]
    if len(seg) == 0:
        return np.zeros((0, 2))
    cum = np.r_[0.0, np.cumsum(seg_len)]
    s = np.r_[np.arange(0.05, cum[-1] - 0.05, step_m), cum[-1] - 0.05]
    s = s[(s >= 0.05) & (s <= cum[-1] - 0.05)]
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    u = seg[k] / seg_len[k, None]
    centre = pts[k] + (s - cum[k])[:, None] * u
    n = np.stack([-u[:, 1], u[:, 0]], -1)
    half = 0.5 * lane.getWidth() - inset_m
    return np.concatenate([centre + f * half * n for f in (-1.0, -0.5, 0.0, 0.5, 1.0)])


def lanes_reference(net, widen_m: float = 0.01) -> DrivableArea:
    """The passenger lanes as they would be without SUMO's 0.01 m rounding: each lane widened by
    ``widen_m`` on both sides (so gaps up to 2 ``widen_m`` between adjacent lanes are covered), their
    union shrunk by ``widen_m + 1 mm`` (so nothing beyond the real outer edges counts)."""
    wide = [lane_polygon(ln.getShape(), ln.getWidth() + 2 * widen_m) for ln in passenger_lanes(net)]
    return DrivableArea(shapely.union_all(wide).buffer(-(widen_m + 0.001)))


def sliver_cells(area: DrivableArea, net) -> int:
    """Cells of the 0.1 m raster inside the lanes' (rounding-free) union but off the area."""
    ref = lanes_reference(net)
    b = ref.bounds()
    spec = GridSpec.covering(b[0] - 1, b[1] - 1, b[2] + 1, b[3] + 1, CELL_M)
    on = area.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)
    lanes = ref.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)
    return int((lanes & ~on).sum())


@pytest.mark.parametrize("name", REAL)
def test_every_passenger_lane_is_inside_without_slivers(name):
    _, net, area = net_and_area(name)
    pts = np.concatenate([lane_samples(ln) for ln in passenger_lanes(net)])
    assert len(pts) > 2000
    inside = area.contains(pts)
    assert int((~inside).sum()) == 0, f"{name}: {int((~inside).sum())} lane points off the area: {pts[~inside][:5]}"
    assert sliver_cells(area, net) == 0


def test_the_raw_lane_union_has_the_slivers_the_closing_removes():
    # the check above can fail: without the closing, SUMO's 0.01 m rounding leaves slivers on the raster
    _, net, _ = net_and_area("real_ingolstadt")
    raw = DrivableArea.from_lanes([(ln.getShape(), ln.getWidth()) for ln in passenger_lanes(net)])
    assert sliver_cells(raw, net) > 0


@pytest.mark.parametrize("name", REAL)
def test_junction_interiors_are_drivable(name):
    _, net, area = net_and_area(name)
    nodes = {n.getID(): n for ln in passenger_lanes(net, internal=False)
             for n in (ln.getEdge().getFromNode(), ln.getEdge().getToNode())}
    walking = shapely.union_all([shapely.make_valid(ShapelyPolygon([p[:2] for p in ln.getShape()]))
                                 for e in net.getEdges(withInternal=True) if e.getFunction() == "walkingarea"
                                 for ln in e.getLanes() if len(ln.getShape()) >= 3])
    checked = 0
    for n in nodes.values():
        shape = n.getShape() or []
        if len(shape) < 3:
            continue
        j = shapely.make_valid(ShapelyPolygon([p[:2] for p in shape])).difference(walking)
        if j.area < 1.0:
            continue
        p = j.point_on_surface()
        checked += 1
        assert area.contains(np.array([[p.x, p.y]]))[0], f"{name}: junction {n.getID()} interior {p} not drivable"
    assert checked >= 3


@pytest.mark.parametrize("name", ["real_ingolstadt", "real_berlin"])
def test_sidewalks_are_not_drivable(name):
    _, net, area = net_and_area(name)
    cars = shapely.union_all([lane_polygon(ln.getShape(), ln.getWidth()) for ln in passenger_lanes(net)])
    shapely.prepare(cars)
    pts = []
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            if ln.allows("pedestrian") and not ln.allows("passenger") and not ln.allows("bicycle"):
                line = shapely.LineString([p[:2] for p in ln.getShape()])
                for d in np.arange(1.0, line.length - 1.0, 2.0):
                    p = line.interpolate(d)
                    if cars.distance(p) > 0.5:  # sidewalk points clear of every car lane (OSM overlaps aside)
                        pts.append(p.coords[0])
    assert len(pts) > 50
    assert int(area.contains(np.array(pts)).sum()) == 0


@pytest.mark.parametrize("name", REAL)
def test_raster_agrees_with_point_test(name):
    _, _, area = net_and_area(name)
    x0, y0, x1, y1 = area.bounds()
    rng = np.random.default_rng(1)
    ox, oy = rng.uniform(0, CELL_M, 2)  # a grid not aligned with SUMO's 0.01 m coordinates
    spec = GridSpec.covering(x0 - 1 + ox, y0 - 1 + oy, x1 + 1, y1 + 1, 0.25)
    xs, ys = spec.centres()
    gx, gy = np.meshgrid(xs, ys)
    ras = area.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)
    pt = area.contains(np.stack([gx.ravel(), gy.ravel()], -1)).reshape(gx.shape)
    assert ras.sum() > 10000
    assert int((ras != pt).sum()) == 0


@pytest.mark.parametrize("name", REAL)
def test_route_corridor_restricts_the_area(name):
    scn, net, full = net_and_area(name)
    import xml.etree.ElementTree as ET
    route = ET.parse(scn.routes[0]).getroot().find("route[@id='r_ego']").get("edges").split()
    corr = drivable_area(scn.net, net, route_edges=route, margin_m=20.0)
    buf = route_corridor(net, route, 20.0)
    assert corr.geom.difference(buf.buffer(1e-6)).area == pytest.approx(0.0, abs=1e-6)
    assert corr.area_m2 < full.area_m2
    pts = np.concatenate([lane_samples(ln) for e in route for ln in net.getEdge(e).getLanes()
                          if ln.allows("passenger")])
    assert corr.contains(pts).all()
    with pytest.raises(ScenarioError, match="not in net file"):
        drivable_area(scn.net, net, route_edges=["no_such_edge"])


def test_gzipped_network_is_read(tmp_path):
    scn = read_scenario(cfg_of("real_ingolstadt"))
    assert scn.net.name.endswith(".net.xml.gz")
    raw = gzip.decompress(scn.net.read_bytes())
    assert files.parse_xml(scn.net, "net file").tag == "net"
    assert len(raw) > 100_000
    bad = tmp_path / "bad.net.xml.gz"
    bad.write_bytes(scn.net.read_bytes()[:5000])
    with pytest.raises(ScenarioError, match="truncated"):
        files.parse_xml(bad, "net file")


def test_gzip_bomb_is_refused(tmp_path, monkeypatch):
    p = tmp_path / "big.net.xml.gz"
    p.write_bytes(gzip.compress(b"<net>" + b" " * 100_000 + b"</net>"))
    assert files.parse_xml(p, "net file").tag == "net"
    monkeypatch.setattr(files, "MAX_GUNZIP_BYTES", 50_000)
    with pytest.raises(ScenarioError, match="decompresses to more than"):
        files.parse_xml(p, "net file")


@pytest.mark.sumo
def test_gzipped_network_scenario_reaches_first_step():
    scn = read_scenario(cfg_of("real_ingolstadt"))
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        be.step(b)
        assert b.conn.simulation.getTime() == pytest.approx(0.1)
        assert len(b.conn.edge.getIDList()) == len(read_net(scn.net).getEdges(withInternal=True))
    finally:
        b.close()


@pytest.mark.sumo
def test_parked_cars_off_the_road_are_ignored_with_one_warning_on_road_ones_are_obstacles(caplog):
    scn, net, area = net_and_area("real_ingolstadt")
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        wait_for_ego(b, scn, "ego")
        c = b.conn
        with caplog.at_level(logging.WARNING, logger="sumo_acodwa.sim.scene"):
            scene = Scene(b, "ego", area, 60.0)
        warnings = [r for r in caplog.records if r.levelno == logging.WARNING]
        assert len(warnings) == 1 and warnings[0].getMessage().startswith("3 parked/stopped vehicle(s) stand off")
        # SUMO: parking="true" and roadside parkingArea cars leave the lane; onRoad and lane stops stay on it
        assert {v: c.vehicle.getLaneID(v) for v in sorted(scene.off_road_stopped)} == \
            {"parked_1": "", "parked_2": "", "parked_3": ""}
        assert sorted(scene.static_vehicles) == ["stopped_1", "stopped_2"]
        assert c.vehicle.getStopState("stopped_2") & 1 and c.vehicle.getLaneID("stopped_2") == "28639688#2_2"
        for v in ("parked_1", "parked_2", "parked_3"):
            assert c.vehicle.getStopState(v) & 1
            assert on_road_share(area, scene._vehicle_rect(v)) == 0.0
        assert "stopped_2" in scene.static().ids
        assert not set(scene.off_road_stopped) & set(scene.moving().ids)
        # a pose on the onRoad-parked car touches it: it is an obstacle in the exact clearance
        r: Rect = scene.static_vehicles["stopped_2"]
        d, hits = exact_clearance(scene.static(), scene.moving(), (r.cx, r.cy, r.yaw), 4.5, 1.8)
        assert d == 0.0 and "stopped_2" in hits
    finally:
        b.close()


# The DWA variants plan their global route with A* (the ACO colony's 100 iterations dominate a run's
# time; the ACO-DWA variants keep it): each run is 20-35 s of CPU.
PLANNERS = {
    "aco-dwa": Config(),
    "dwa": Config().with_overrides({"planner.local_planner": "dwa", "planner.global_planner": "astar"}),
}


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize("planner", list(PLANNERS))
@pytest.mark.parametrize("name", REAL)
def test_real_scenario_drives(name, planner, tmp_path):
    res = run_scenario(RunOptions(cfg_of(name), tmp_path / "o", plot=False), PLANNERS[planner])
    s = res.summary
    where = f"{name} ({planner}): {s['end_reason']} after {s['steps']} steps, {s['recovery_detail']}"
    assert s["end_reason"] == "goal" and s["reached_goal"], where
    assert not s["collision"], where                                   # no contact by exact geometry
    assert math.isfinite(s["min_clearance_m"]) and s["min_clearance_m"] > 0.0, where
    assert s["red_light_violations"] == 0, where
    assert s["speed_excess_max_mps"] <= 0.1, where
    assert s["path_length_m"] > 150.0, where                           # it drove the route, not a shortcut
