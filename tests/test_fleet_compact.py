"""What an ego's lane map and route grid hold (issue 29: 100 egos in 2 GB): the lane directions as
codes into their distinct headings, the route grid's cost in its non-zero tiles, each reading back
the float64 values it was given bit for bit, and on a real SUMO fleet a quarter of the bytes or less."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.raster import TILE, GridSpec, tile_counts
from sumo_acodwa.planning.route_grid import MOVE_LEN, RouteGrid, move_index
from sumo_acodwa.sim import backend as be
from tests.test_fleet import flow_agents

FLEET = Path(__file__).resolve().parent / "data" / "fleet" / "fleet.sumocfg"


def _bits(a: np.ndarray) -> np.ndarray:
    return np.asarray(a, np.float64).view(np.int64)


def test_lane_directions_read_back_bit_for_bit():
    """A street drawn east (its heading -0.0: atan2(-0.0, 60)), one west and a bent crossing one, tiled:
    ``direction`` is a uint16 code a cell (a quarter of float64's bytes) and reads every value the
    rasteriser wrote, -0.0 with its sign; the kernels' flat copy, a copy without the slack and the
    points' reads give the same bits. A dense map of 70,000 distinct values takes uint32 codes."""
    lanes = [(np.array([[0.0, -0.0], [60.0, -0.0]]), 3.2, True, 20.0), (np.array([[60.0, 3.2], [0.0, 3.2]]), 3.2, False),
             (np.array([[30.0, -40.0], [31.0, 0.0], [29.5, 40.0]]), 3.0, False)]
    spec = GridSpec.covering(-2.0, -42.0, 62.0, 42.0, 0.25)
    m = LaneMap.from_lanes(lanes, spec, end_margin_m=1.0)
    d = m.direction
    assert m.dir_codes.dtype == np.uint16 and m.dir_codes.nbytes * 4 == d.nbytes
    lane = m.dir_codes != 0
    assert np.array_equal(lane, np.isfinite(d)) and lane.sum() > 9000      # measured 9540
    # the street's route-end split (a vertex 20 m before its end) gives its last stretch +0.0, the rest -0.0
    want = {float(np.arctan2(b[1] - a[1], b[0] - a[0])) for p, *_ in lanes for a, b in zip(p[:-1], p[1:])}
    assert set(m.headings[1:].tolist()) == want and len(m.headings) == 2 + len(want)
    assert set(_bits(m.headings[1:]).tolist()) == set(_bits(d[lane]).tolist())
    east = d[lane] == 0.0
    assert 900 < np.signbit(d[lane][east]).sum() < east.sum()     # -0.0 kept beside +0.0 (measured 960 of 2808)
    flat_d, _, _, _ = m.flat()
    assert np.array_equal(_bits(flat_d), _bits(d.reshape(-1)))
    assert np.array_equal(_bits(replace(m, slack=None).direction), _bits(d))
    xy = np.random.default_rng(2).uniform([-2.0, -42.0], [62.0, 42.0], (3000, 2))
    got, _ = m.cells_at(xy)
    rc = spec.to_cell(xy)
    ok = spec.inside(rc)
    dense, _ = m.dense()
    assert np.array_equal(_bits(got[ok]), _bits(dense[rc[ok, 0], rc[ok, 1]]))
    many = np.random.default_rng(3).uniform(-np.pi, np.pi, (300, 250))
    many[::7, ::5] = np.nan
    g = GridSpec(0.0, 0.0, 0.5, 250, 300)
    big = LaneMap(g, many, np.ones(many.shape, np.uint8))
    assert big.dir_codes.dtype == np.uint32 and np.array_equal(_bits(big.direction), _bits(many))
    assert np.array_equal(_bits(big.values(np.arange(300), np.full(300, 7), False)[0]), _bits(many[:, 7]))


def test_route_grid_cost_keeps_its_non_zero_tiles_and_values():
    """A 150 x 200 cell grid whose cost is not 0 in a band and at one -0.0 cell: the grid holds the
    tiles of the band and of that cell (besides the zero tile), reads the given array back bit for bit,
    and ``cost_at``, ``path_cost`` and ``move_costs`` read those values."""
    rng = np.random.default_rng(5)
    cost = np.zeros((150, 200))
    cost[40:52, :] = rng.uniform(0.0, 3.0, (12, 200))
    cost[140, 190] = -0.0
    blocked = np.zeros(cost.shape, bool)
    blocked[:10, :] = True
    g = RouteGrid.from_array(blocked, 0.5, 0.0, 0.0, cost)
    t = g._cost_tiles
    nty, ntx = tile_counts(g.spec)
    assert t.tiles.shape == (nty, ntx) and int((t.tiles > 0).sum()) == ntx + 1    # the band is in tile row 1
    assert t.data.shape == (ntx + 2, TILE, TILE)
    assert np.array_equal(_bits(g.cost), _bits(cost))
    r, c = rng.integers(0, 150, 500), rng.integers(0, 200, 500)
    assert np.array_equal(_bits(g.cost_at(r, c)), _bits(cost[r, c]))
    path = np.array([[30, 5], [31, 6], [32, 6], [33, 7], [34, 7]] + [[35 + i, 8] for i in range(20)])
    d = np.diff(path, axis=0)
    k = move_index(d[:, 0], d[:, 1])
    want = float(np.sum(MOVE_LEN[k] * (1.0 + 0.5 * (cost[path[:-1, 0], path[:-1, 1]] + cost[path[1:, 0], path[1:, 1]]))))
    assert g.path_cost(path) == want
    mc = g.move_costs()
    assert mc[45, 100, 0] == MOVE_LEN[0] * (1.0 + 0.5 * (cost[45, 100] + cost[45, 101]))
    assert np.isinf(mc[5, 5]).all() and np.isfinite(mc[60, 60]).all()
    assert np.array_equal(RouteGrid(g.spec, blocked, 0.0).cost, np.zeros(cost.shape))
    with pytest.raises(ValueError):
        RouteGrid(g.spec, blocked, 0.0, np.zeros((3, 3)))


@pytest.mark.sumo
def test_a_fleets_lane_maps_and_grids_hold_codes_and_tiles():
    """fleet.sumocfg's marked flow (3 vehicles, one route) with a cone on the oncoming lane: each ego's
    lane map and its route grid's hold uint16 codes into its two headings (a straight two-way street),
    the grid's cost only the two tiles round the cone (11 cells not 0; without the cone every cell of
    this street's grid costs 0, measured); the grid's lanes read the lane map's directions at the
    grid's cell centres, bit for bit, and the Hybrid A*'s flat copy is the map's direction."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(FLEET), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        c.poi.add("cone", 175.0, 2.6, (255, 80, 0, 255), width=0.6)
        fleet = Fleet(c)
        ags = flow_agents(c, fleet)
        assert len(ags) == 3
        for a in ags:
            grid = a.ctrl.costmap.grid
            assert isinstance(grid, RouteGrid) and grid.lanes is not None
            world = next(m for m in a._world._lanes.values() if m is not None)
            for m in (world, grid.lanes):
                assert m.dir_codes.dtype == np.uint16 and len(m.headings) == 3   # NaN, east and west
                assert np.array_equal(_bits(m.flat()[0]), _bits(m.direction.reshape(-1)))
            t = grid._cost_tiles
            held = int((t.tiles > 0).sum())
            assert 0 < held <= 2 and t.tiles.size == 13 and np.count_nonzero(grid.cost) == 11   # measured
            xs, ys = grid.spec.centres()
            gx, gy = np.meshgrid(xs, ys)
            via_world, _ = world.cells_at(np.stack([gx, gy], -1))
            own, _ = grid.lanes.dense()
            assert np.array_equal(_bits(own), _bits(via_world))
        fleet.close()
    finally:
        c.close()


def test_sides_opposed_reads_as_two_cells_at_reads():
    """``sides_opposed`` reads both sides in one pass without the route state: on a tiled and a dense map
    of a bent two-way street and a crossing one, at points in and round the grid, in shapes (K,) and
    (C, S), it gives what reading each side's direction with ``cells_at`` gives."""
    lanes = [(np.array([[0.0, -1.6], [200.0, -1.6], [260.0, 40.0]]), 3.2, True, 20.0),
             (np.array([[260.0, 43.2], [200.0, 1.6], [0.0, 1.6]]), 3.2, False),
             (np.array([[100.0, -80.0], [101.0, 80.0]]), 3.0, False)]
    spec = GridSpec.covering(-2.0, -82.0, 262.0, 82.0, 0.5)
    tiled = LaneMap.from_lanes(lanes, spec)
    d, r = tiled.dense()
    dense = LaneMap(spec, d, r)
    rng = np.random.default_rng(4)

    def by_cells(m: LaneMap, xy: np.ndarray, h: np.ndarray | float, half: float) -> np.ndarray:
        h = np.broadcast_to(np.asarray(h, float), xy.shape[:-1])
        n = np.stack([-np.sin(h), np.cos(h)], -1) * half
        out = np.zeros(xy.shape[:-1], bool)
        for side in (xy + n, xy - n):
            dd, _ = m.cells_at(side)
            with np.errstate(invalid="ignore"):
                out |= np.isfinite(dd) & (np.cos(h - dd) < -0.3)
        return out

    for m in (tiled, dense):
        xy = rng.uniform([-10.0, -90.0], [270.0, 90.0], (5000, 2))
        h = rng.uniform(-4.0, 4.0, 5000)
        got = m.sides_opposed(xy, h, 0.9)
        assert np.array_equal(got, by_cells(m, xy, h, 0.9)) and 50 < got.sum() < 4950
        grid = rng.uniform([-10.0, -90.0], [270.0, 90.0], (40, 30, 2))
        assert np.array_equal(m.sides_opposed(grid, 2.9, 1.2), by_cells(m, grid, 2.9, 1.2))
