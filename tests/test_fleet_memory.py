"""What each ego of a fleet holds of the static world (issue 29, item 6), against real SUMO: the
egos of one route read one road-edge array, each keeps its obstacle part only where obstacles
reach, and every value the planners read equals one computed from the shapes for that ego alone."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.raster import TILE, GridSpec, TiledArray
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.sim import backend as be
from tests.test_fleet import flow_agents

FLEET = Path(__file__).resolve().parent / "data" / "fleet" / "fleet.sumocfg"


def _on_road_centres(f: ClearanceField) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(rows, cols, xy (K, 2))`` of every cell of the field's allocated tiles."""
    tr, tc = np.nonzero(f.tile_slots)
    i, j = np.meshgrid(np.arange(TILE), np.arange(TILE), indexing="ij")
    r = (tr[:, None, None] * TILE + i).ravel()
    c = (tc[:, None, None] * TILE + j).ravel()
    ok = (r < f.spec.ny) & (c < f.spec.nx)
    r, c = r[ok], c[ok]
    xs, ys = f.spec.centres()
    return r, c, np.stack([xs[c], ys[r]], -1)


def test_obstacle_part_is_sparse_and_exact():
    """A 40 x 8 m road with two obstacles: the obstacle part holds the zero tile, the cap tile and the
    tiles the obstacles reach within the cap, no others; read back in the field's layout it is the
    capped exact distance to the shapes at every cell centre of the road's tiles, and ``dist`` is the
    least of it and the road edge, which is the cache's own array: the first part of ``dist``'s, which
    holds after it only the tiles the obstacles reach."""
    area = DrivableArea.box(0.0, 0.0, 40.0, 8.0)
    obst = ShapeSet.from_shapes([Disc(8.0, 4.0, 0.5), Disc(30.0, 2.0, 0.8)])
    cache: dict = {}
    f = ClearanceField.build(area, obst, 0.1, 2.0, None, cache)
    assert f.edge is cache["edge"]
    n_tiles = int((f.tile_slots > 0).sum())
    reach = f.obstacle_index
    assert 2 < f.obstacle.shape[0] < 0.5 * n_tiles + 2     # measured 15 of the 39 tiles, + 2
    assert set(np.unique(reach[f.tile_slots > 0])) >= {1}  # tiles no obstacle reaches read the cap tile
    assert (f.obstacle[1] == 2.0).all() and (f.obstacle[0] == 0.0).all()
    r, c, xy = _on_road_centres(f)
    exact = np.minimum(obst.distance_to_points(xy).min(axis=1), 2.0)
    got = f.obstacle_slots()[f.tile_slots[r // TILE, c // TILE], r % TILE, c % TILE]
    assert np.array_equal(got, exact)
    assert np.array_equal(f.dense("obstacle")[r, c], exact)
    assert np.array_equal(f.dist_slots(), np.minimum(f.obstacle_slots(), f.edge))
    # one array for both: the road edge's tiles, then one tile for each tile an obstacle reaches
    assert f.dist.shape[0] == f.edge.shape[0] + f.obstacle.shape[0] - 2 and np.shares_memory(f.dist, f.edge)
    assert np.array_equal(f.dist[:f.edge.shape[0]], f.edge)
    assert np.array_equal(f.lookup(probe := np.array([[8.0, 5.2], [30.0, 4.0], [20.0, 4.0]])),
                          ClearanceField(f.spec, f.dist_slots(), f.obstacle_slots(), 2.0, f.edge, f.tiles).lookup(probe))
    probe = np.array([[8.0, 5.2], [30.0, 4.0], [20.0, 4.0]])
    assert np.allclose(f.part("obstacle").lookup(probe), [0.7, 1.2, 2.0], atol=0.08)


def test_tiled_lane_map_resamples_tiled_with_the_dense_values():
    """A two-way street and a crossing one, tiled at 0.25 m: resampled to a 0.5 m route grid it stays
    tiled (the tiles holding a lane centre, fewer than the box's) with the values of the dense map's
    resample, cell for cell, and a route grid reads the same move costs from either."""
    lanes = [(np.array([[0.0, -1.6], [60.0, -1.6]]), 3.2, True, 20.0), (np.array([[60.0, 1.6], [0.0, 1.6]]), 3.2, False),
             (np.array([[30.0, -40.0], [31.0, 40.0]]), 3.0, False)]
    fine = GridSpec.covering(-2.0, -42.0, 62.0, 42.0, 0.25)
    tiled = LaneMap.from_lanes(lanes, fine, end_margin_m=1.0)
    dense = LaneMap(fine, *(TiledArray(fine, tiled.tiles, a).dense() for a in (tiled.direction, tiled.on_route)),
                    slack=TiledArray(fine, tiled.tiles, tiled.slack).dense())
    coarse = GridSpec(-1.9, -41.7, 0.5, 127, 167)
    t, d = tiled.resample(coarse), dense.resample(coarse)
    assert t.tiles is not None and d.tiles is None
    assert int((t.tiles > 0).sum()) == 14 and t.tiles.size == 24      # the tiles the two streets cross
    td, tr = t.dense()
    assert np.array_equal(td, d.direction, equal_nan=True) and np.array_equal(tr, d.on_route)
    assert np.array_equal(TiledArray(coarse, t.tiles, t.slack).dense(), d.slack, equal_nan=True)
    blocked = np.zeros(coarse.shape, bool)
    kw = dict(wrong_way_cost=2.0, off_route_cost=0.5, body_half_m=0.9, body_cost=2.0)
    g_t, g_d = RouteGrid(coarse, blocked, 1.0, lanes=tiled, **kw), RouteGrid(coarse, blocked, 1.0, lanes=dense, **kw)
    assert np.array_equal(g_t.move_costs(), g_d.move_costs())
    rng = np.random.default_rng(3)
    r, c, k = rng.integers(0, coarse.ny, 400), rng.integers(0, coarse.nx, 400), rng.integers(0, 8, 400)
    assert np.array_equal(g_t.lane_move_cost(r, c, k), g_d.lane_move_cost(r, c, k))
    assert g_t.segment_lane_cost((80, 10), (84, 100)) == g_d.segment_lane_cost((80, 10), (84, 100)) > 0.0


@pytest.mark.sumo
def test_a_flows_egos_read_one_road_edge_array_and_exact_values():
    """fleet.sumocfg with a cone on the oncoming lane: the marked flow's 3 vehicles on one route, in one
    static world, hold one static layer and one route grid (not a copy each); its obstacle part and
    ``dist`` equal the cone's exact distance (capped) at the centres, and its route grid's clearance (read from the field when asked) equals the
    field's lookups at the grid's centres."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(FLEET), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        c.poi.add("cone", 175.0, 2.6, (255, 80, 0, 255), width=0.6)
        fleet = Fleet(c)
        ags = flow_agents(c, fleet)
        assert len(ags) == 3 and all(a.ctrl is not None and a.snap is not None for a in ags)
        fields = [a.ctrl.costmap.field for a in ags]
        assert all(f is not None for f in fields)
        assert fields[1].edge is fields[0].edge and fields[2].edge is fields[0].edge
        # one static world (the cone), one car size: one static layer and one route grid for the three
        assert fields[1] is fields[0] and fields[2] is fields[0]
        assert ags[1].ctrl.costmap.grid is ags[0].ctrl.costmap.grid is ags[2].ctrl.costmap.grid
        for a, f in zip(ags, fields):
            assert f is not None and f.edge is a.ctrl.costmap._cache["edge"]
            cap = f.cap_m
            r, cc, xy = _on_road_centres(f)
            static = a.snap.static
            assert list(static.ids) == ["cone"]
            exact = np.minimum(static.distance_to_points(xy).min(axis=1), cap)
            slot = f.tile_slots[r // TILE, cc // TILE]
            assert np.array_equal(f.obstacle_slots()[slot, r % TILE, cc % TILE], exact)
            assert np.array_equal(f.dist_slots()[slot, r % TILE, cc % TILE],
                                  np.minimum(exact, f.edge[slot, r % TILE, cc % TILE]))
            assert 2 < f.obstacle.shape[0] < 0.2 * int((f.tile_slots > 0).sum())
            # the fleet's road-edge tiles hold the road edge and, in tiles of this field's own, dist where
            # the cone reaches (as many as the obstacle part's tiles but the zero and the cap tile)
            assert a.edge_tiles is not None and f.edge is a.edge_tiles.data and np.shares_memory(f.dist, f.edge)
            assert int((f.dist_index != f.tile_slots).sum()) == f.obstacle.shape[0] - 2
            grid = a.ctrl.costmap.grid
            assert isinstance(grid, RouteGrid) and grid.clearance is None and grid.source is f
            assert grid.lanes is not None and grid.lanes.tiles is not None
            xs, ys = grid.spec.centres()
            gx, gy = np.meshgrid(xs, ys)
            assert np.array_equal(grid.clearances(), f.lookup_xy(gx, gy))
        fleet.close()
    finally:
        c.close()
