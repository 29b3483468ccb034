"""The first plan's per-cell arrays in tiles along the route, on a real SUMO network (Ingolstadt): the
Hybrid A*'s corridor mask and heuristic, the lane map and the route grid's move costs hold about the
corridor's cells, not the bounding box's, and their values equal the dense computations' cell for cell."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from scipy.ndimage import distance_transform_edt

from sumo_acodwa.config import Config
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_astar import _LOOKUP_SLACK_M, corridor_mask, cost_to_go_grid
from sumo_acodwa.planning.hybrid_kernels import dijkstra
from sumo_acodwa.planning.lanes import OFF_ROUTE, ROUTE_END, LaneMap, lane_cost
from sumo_acodwa.planning.raster import TILE, GridSpec, TiledArray
from sumo_acodwa.planning.route_grid import MOVE_HEADING, MOVE_LEN, MOVES, RouteGrid
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim.scene import drivable_area, lane_map, read_net

ROOT = Path(__file__).resolve().parents[1]
CFG = Config()


@pytest.fixture(scope="module")
def ingolstadt():
    scn = read_scenario(ROOT / "scenarios" / "real_ingolstadt" / "real_ingolstadt.sumocfg")
    net = read_net(scn.net)
    route = ET.parse(scn.routes[0]).getroot().find("route[@id='r_ego']").get("edges").split()
    area = drivable_area(scn.net, net, route_edges=route, margin_m=CFG.map.area_margin_m)
    field = ClearanceField.build(area, ShapeSet.empty(), 0.1, 2.7)
    # the route's centreline: its passenger lanes' shapes end to end
    pts = np.concatenate([np.asarray(next(ln for ln in net.getEdge(e).getLanes() if ln.allows("passenger"))
                                     .getShape())[:, :2] for e in route])
    return net, route, area, field, pts


def dense_corridor(field: ClearanceField, pts: np.ndarray, reach: float) -> np.ndarray:
    """The former corridor mask: an EDT of the polyline's cells over the whole box."""
    s = field.spec
    dense = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(np.hypot(*(b - a)) / (0.5 * s.cell))))
        dense.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    rc = s.to_cell(np.concatenate(dense))
    rc = rc[s.inside(rc)]
    seed = np.ones(s.shape, bool)
    seed[rc[:, 0], rc[:, 1]] = False
    return distance_transform_edt(seed) * s.cell <= reach + 0.5 * s.cell


@pytest.mark.sumo
def test_corridor_mask_and_heuristic_hold_the_corridor_and_equal_the_dense_ones(ingolstadt):
    net, route, area, field, pts = ingolstadt
    s = field.spec
    reach = CFG.planner.refine_corridor_m
    mask = corridor_mask(field, (pts, reach))
    ref = dense_corridor(field, pts, reach)
    assert np.array_equal(mask.dense() != 0, ref)
    inside = int(ref.sum())
    # the stamped tiles: the corridor's cells and the rim of its tiles, far below the box
    assert inside <= mask.cells_allocated <= 3.0 * inside + 4 * TILE * TILE
    assert mask.cells_allocated < 0.25 * s.nx * s.ny

    # the heuristic: tiles meeting the field's and the corridor's, equal to a Dijkstra over the whole box
    goal = tuple(pts[-1] - 5.0 * (pts[-1] - pts[-2]) / np.hypot(*(pts[-1] - pts[-2])))
    clear, cell = 0.9 + 0.2, CFG.hybrid.heuristic_cell_m
    lanes = lane_map(net, route, area.bounds(), area=area)
    rate = (lanes, CFG.planner.wrong_way_cost, CFG.planner.off_route_cost, None)
    hspec, h = cost_to_go_grid(field, goal, clear, cell, 1.0, mask, rate)
    xs, ys = hspec.centres()
    gx, gy = np.meshgrid(xs, ys)
    free = field.lookup_xy(gx, gy) + _LOOKUP_SLACK_M + math.sqrt(0.5) * cell >= clear
    rows = np.clip(((np.arange(s.ny) + 0.5) * s.cell // cell).astype(int), 0, hspec.ny - 1)
    cols = np.clip(((np.arange(s.nx) + 0.5) * s.cell // cell).astype(int), 0, hspec.nx - 1)
    any_in = np.zeros(hspec.shape, bool)
    rr, cc = np.nonzero(ref)
    any_in[rows[rr], cols[cc]] = True
    free &= any_in
    near = np.hypot(gx - goal[0], gy - goal[1]) <= 1.0
    seeds = np.flatnonzero((near & free).ravel()).astype(np.int64)
    assert len(seeds) > 0
    ft = TiledArray.of_dense(free, hspec, False)          # every tile: the whole box
    r_all, c_all, k_all = ft.cells()
    from sumo_acodwa.planning.hybrid_astar import lane_move_factors
    full = lane_move_factors(hspec, *rate, cells=(r_all, c_all, k_all), n=ft.flat.shape[0])
    d = TiledArray(hspec, ft.tiles, dijkstra(ft.flat, ft.geometry, seeds, float(cell), full).reshape(ft.data.shape))
    assert np.array_equal(h.dense(), d.dense())
    reached = int(np.isfinite(h.dense()).sum())
    assert reached > 0.5 * free.sum()
    assert h.cells_allocated < 0.35 * hspec.nx * hspec.ny


def dense_lanes(lanes: list, spec: GridSpec) -> tuple[np.ndarray, np.ndarray]:
    """The former dense lane raster (LaneMap.from_lanes before the tiles)."""
    best = np.full(spec.shape, np.inf)
    direction = np.full(spec.shape, np.nan)
    on_route = np.zeros(spec.shape, bool)
    xs, ys = spec.centres()
    for pts, width, route in lanes:
        pts = np.asarray(pts, float)
        hw = 0.5 * width
        pts = pts[np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)]]
        for i in range(len(pts) - 1):
            a, b = pts[i], pts[i + 1]
            rs, cs = spec.window(*(np.minimum(a, b) - hw), *(np.maximum(a, b) + hw))
            if rs.stop <= rs.start or cs.stop <= cs.start:
                continue
            gx, gy = np.meshgrid(xs[cs], ys[rs])
            L = float(np.hypot(*(b - a)))
            u = (b - a) / L
            t = (gx - a[0]) * u[0] + (gy - a[1]) * u[1]
            tc = np.clip(t, 0.0, L)
            dist = np.hypot(gx - a[0] - tc * u[0], gy - a[1] - tc * u[1])
            inside = (t >= 0.0) & (t <= L) & (dist <= hw)
            if i > 0:
                inside |= np.hypot(gx - a[0], gy - a[1]) <= hw
            if i < len(pts) - 2:
                inside |= np.hypot(gx - b[0], gy - b[1]) <= hw
            sub = best[rs, cs]
            win = inside & (dist < sub)
            sub[win] = dist[win]
            direction[rs, cs][win] = math.atan2(b[1] - a[1], b[0] - a[0])
            on_route[rs, cs][win] = bool(route)
    return direction, on_route & np.isfinite(direction)


@pytest.mark.sumo
def test_lane_map_holds_the_area_and_equals_the_dense_raster(ingolstadt):
    net, route, area, field, pts = ingolstadt
    b = area.bounds()
    box = (b[0] - 1.0, b[1] - 1.0, b[2] + 1.0, b[3] + 1.0)
    full = lane_map(net, route, box)                    # every tile with a lane cell
    kept = lane_map(net, route, box, area=area)         # only the drivable area's tiles
    spec = full.spec
    on = set(route)
    lanes = [(np.asarray(ln.getShape())[:, :2], ln.getWidth(), e.getID() in on) for e in net.getEdges()
             if e.getFunction() == "" for ln in e.getLanes() if ln.allows("passenger")]
    ref_d, ref_r = dense_lanes(lanes, spec)
    d, r = full.dense()
    assert np.array_equal(np.isnan(d), np.isnan(ref_d)) and np.array_equal(d[~np.isnan(d)], ref_d[~np.isnan(ref_d)])
    # the reference knows a lane of the route or not; the map also marks the route lanes' last stretch
    # before a junction they do not lead through (ROUTE_END: 737320747#4.146_4 here), all on the route
    assert np.array_equal(r != OFF_ROUTE, ref_r) and (r == ROUTE_END).any()
    # on the area's cell centres the kept map reads what the full one reads
    road = area.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)
    kd, kr = kept.dense()
    assert np.array_equal(np.nan_to_num(kd[road], nan=9.0), np.nan_to_num(d[road], nan=9.0))
    assert np.array_equal(kr[road], r[road])
    assert int(road.sum()) <= kept.cells_allocated <= 4.0 * road.sum() + 4 * TILE * TILE
    assert kept.cells_allocated < full.cells_allocated < spec.nx * spec.ny
    # the kernels' flat view reads the same cells
    fd, fr, fk, g = kept.flat()
    assert len(fd) == len(fk) == kept.cells_allocated and g[3] == spec.nx and g[4] == spec.ny

    # the route grid's move costs, one move at a time and the lane term per cell, equal the former
    # (ny, nx, 8) computation
    grid = RouteGrid.from_field(field, 0.5, 1.1, 2.4, CFG.map.cost_scale, kept, CFG.planner.wrong_way_cost,
                                CFG.planner.off_route_cost, 1.7)
    ny, nx = grid.blocked.shape
    ok = grid.neighbour_table()
    c = np.pad(np.asarray(grid.cost, float), 1)
    gd, gr = grid.lanes.dense()      # the grid's lane layer (tiled as the map is) as (ny, nx) arrays
    lc = lane_cost(gd[..., None], gr[..., None], MOVE_HEADING, grid.wrong_way_cost, grid.off_route_cost)
    lp = np.pad(lc, ((1, 1), (1, 1), (0, 0)))
    want = np.full((ny, nx, 8), np.inf)
    for k, (dr, dc) in enumerate(MOVES):
        extra = c[1:1 + ny, 1:1 + nx] + c[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx] + lc[..., k] \
            + lp[1 + dr:1 + dr + ny, 1 + dc:1 + dc + nx, k]
        want[..., k] = np.where(ok[..., k], MOVE_LEN[k] * (1.0 + 0.5 * extra), np.inf)
    assert np.array_equal(grid.move_costs(), want)
    assert np.isfinite(want).sum() > 1000 and (lc > 0).any()
    assert np.array_equal(grid.lane_costs(), lc)
    assert isinstance(kept, LaneMap)
