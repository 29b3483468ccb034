"""The fine clearance field in tiles on a real SUMO network: memory in proportion to the route's road,
values equal to the dense raster's, and a lookup off the corridor reads as blocked."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import shapely

from sumo_acodwa.geometry import Disc, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField, capped_edt
from sumo_acodwa.planning.raster import TILE, GridSpec
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim.scene import drivable_area, read_net, route_corridor

ROOT = Path(__file__).resolve().parents[1]
CELL_M, CAP_M, MARGIN_M = 0.1, 2.7, 30.0


@pytest.fixture(scope="module")
def ingolstadt():
    scn = read_scenario(ROOT / "scenarios" / "real_ingolstadt" / "real_ingolstadt.sumocfg")
    net = read_net(scn.net)
    route = ET.parse(scn.routes[0]).getroot().find("route[@id='r_ego']").get("edges").split()
    area = drivable_area(scn.net, net, route_edges=route, margin_m=MARGIN_M)
    return net, route, area


@pytest.mark.sumo
def test_the_field_allocates_the_corridor_not_its_bounding_box(ingolstadt):
    net, route, area = ingolstadt
    lane = next(ln for ln in net.getEdge(route[1]).getLanes() if ln.allows("passenger"))
    obstacles = ShapeSet.from_shapes([Disc(*map(float, np.asarray(lane.getShape()).mean(axis=0)[:2]), 0.5)])
    f = ClearanceField.build(area, obstacles, CELL_M, CAP_M)
    s = f.spec
    corridor = route_corridor(net, route, MARGIN_M).area / CELL_M ** 2
    road = area.area_m2 / CELL_M ** 2
    # the tiles holding road: at least the road, at most a few times it, less than the corridor
    assert road <= f.cells_allocated <= 3.0 * road + TILE * TILE
    assert f.cells_allocated < 0.5 * corridor < 0.5 * s.nx * s.ny
    # the values are the exact distance from each on-road centre to the road edge (the area's boundary
    # within the box of the field's inner cells: its outermost rows and columns are off the road), by
    # shapely; on the road exactly where the scanline raster of the whole box has it
    inside = area.rasterise(s.x0, s.y0, s.cell, s.nx, s.ny)
    inside[0, :] = inside[-1, :] = inside[:, 0] = inside[:, -1] = False
    xs, ys = s.centres()
    rr, cc = np.nonzero(inside)
    inner = shapely.box(s.x0 + s.cell, s.y0 + s.cell, s.x0 + (s.nx - 1) * s.cell, s.y0 + (s.ny - 1) * s.cell)
    exact = np.minimum(shapely.distance(shapely.points(xs[cc], ys[rr]), area.geom.intersection(inner).boundary), CAP_M)
    edge = np.zeros((s.ny, s.nx))
    edge[rr, cc] = exact
    assert np.allclose(f.dense("edge"), edge, rtol=0.0, atol=1e-9)
    # where a transform of the raster reads more than the road has (half a cell beside a straight edge,
    # more at a narrow off-road wedge): the exact field is the only one the lookups' bounds hold on
    big = int(math.ceil(CAP_M / CELL_M))
    raster = np.minimum(np.maximum(capped_edt(~inside, big) * CELL_M - 0.5 * CELL_M, 0.0), CAP_M)
    assert (raster[rr, cc] - exact).max() > 0.05
    assert (f.dense("dist") <= f.dense("edge")).all() and f.dense("dist").min() == 0.0
    # a point of the box whose tile holds no road (off the corridor) reads as blocked
    nty, ntx = f.tiles.shape
    empty = np.argwhere(f.tiles[:-1, :-1] == 0)
    assert len(empty) > 0.5 * nty * ntx
    tr, tc = empty[len(empty) // 2]
    p = GridSpec(s.x0, s.y0, s.cell, s.nx, s.ny).to_world(np.array([tr * TILE + TILE // 2, tc * TILE + TILE // 2]))
    assert not area.contains(p[None])[0] and f.lookup(p[None])[0] <= 0.0
    lane = next(ln for ln in net.getEdge(route[0]).getLanes() if ln.allows("passenger"))
    on = np.asarray(lane.getShape())[:, :2].mean(axis=0)    # on the route's first passenger lane
    assert area.contains(on[None])[0] and f.lookup(on[None])[0] > 0.5
