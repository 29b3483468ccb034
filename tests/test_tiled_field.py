"""The fine clearance field in tiles on a real SUMO network: memory in proportion to the route's road,
values equal to the dense raster's, and a lookup off the corridor reads as blocked."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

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
    # the values are the dense raster's, bit for bit: the road-edge EDT of the whole box
    inside = area.rasterise(s.x0, s.y0, s.cell, s.nx, s.ny)
    big = int(math.ceil(CAP_M / CELL_M))
    edge = np.where(inside, np.maximum(capped_edt(~inside, big) * CELL_M - 0.5 * CELL_M, 0.0), 0.0)
    edge = np.minimum(edge, CAP_M)
    edge[0, :] = edge[-1, :] = edge[:, 0] = edge[:, -1] = 0.0
    assert np.array_equal(f.dense("edge"), edge)
    assert (f.dense("dist") <= edge).all() and f.dense("dist").min() == 0.0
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
