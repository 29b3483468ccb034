
import numpy as np
import pytest

from sumo_acodwa.planning.grid import (
    ClearanceField,
    GridSpec,
    RouteGrid,
    capped_edt,
    path_length_cells,
    prune_line_of_sight,
    remove_loops,
    taut_path,
)


def test_capped_edt_matches_brute_force():
    rng = np.random.default_rng(1)
    b = rng.random((40, 55)) < 0.03
    d = capped_edt(b, 8)
    rr, cc = np.nonzero(b)
    yy, xx = np.mgrid[0:40, 0:55]
    ref = np.min(np.hypot(yy[..., None] - rr, xx[..., None] - cc), axis=-1)
    assert np.allclose(np.minimum(ref, 9), d)


def test_field_is_a_lower_bound_and_tight(small_world):
    area, static = small_world
    f = ClearanceField.build(area, static, 0.1, 3.0)
    rng = np.random.default_rng(2)
    pts = np.column_stack([rng.uniform(1, 39, 4000), rng.uniform(-5, 5, 4000)])
    exact = np.minimum(static.distance_to_points(pts).min(axis=1), 6.0 - np.abs(pts[:, 1]))
    exact = np.minimum(exact, np.minimum(pts[:, 0], 40 - pts[:, 0]))
    lb = f.lookup(pts)
    capped = np.minimum(exact, 3.0)
    assert np.all(lb <= capped + 1e-9)
    assert np.all(lb >= capped - 0.15)          # cell 0.1 m: within a cell diagonal
    assert f.lookup(np.array([[100.0, 0.0]]))[0] <= 0.0  # off the field: blocked


def test_route_grid_inflation(small_world):
    area, static = small_world
    f = ClearanceField.build(area, static, 0.1, 3.0)
    g = RouteGrid.from_field(f, 0.5, 1.4)
    xs, ys = g.spec.centres()
    X, Y = np.meshgrid(xs, ys)
    d = f.lookup(np.stack([X, Y], -1))
    assert np.array_equal(g.blocked, d < 1.4)
    # the cone at (22, -2) blocks everything within 1.4 m + its radius of its centre
    rc = g.spec.to_cell(np.array([22.0, -2.0]))
    assert g.blocked[rc[0], rc[1]]


def test_neighbour_table_forbids_corner_cutting():
    b = np.zeros((3, 3), bool)
    b[0, 1] = True
    g = RouteGrid.from_array(b)
    t = g.neighbour_table()
    # from (0,0) the diagonal to (1,1) needs (0,1) and (1,0) free: (0,1) is blocked
    k = [tuple(m) for m in np.array([(0, 1), (1, 0), (0, -1), (-1, 0), (1, 1), (1, -1), (-1, -1), (-1, 1)])].index((1, 1))
    assert not t[0, 0, k]
    assert t[1, 0, k]


def test_path_post_processing_keeps_paths_legal():
    b = np.zeros((10, 10), bool)
    b[3:7, 5] = True
    g = RouteGrid.from_array(b)
    wiggly = np.array([(0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (3, 2), (3, 3), (4, 3), (5, 4), (6, 4), (7, 4), (7, 5),
                       (7, 6), (8, 7), (9, 8), (9, 9)])
    for fn in (remove_loops, taut_path):
        p = fn(wiggly, g)
        assert tuple(p[0]) == (0, 0) and tuple(p[-1]) == (9, 9)
        assert path_length_cells(p) <= path_length_cells(wiggly) + 1e-9
        steps = np.abs(np.diff(p, axis=0))
        assert steps.max() <= 1 and not b[p[:, 0], p[:, 1]].any()
        t = g.neighbour_table()
        for a, c in zip(p[:-1], p[1:]):
            k = [(0, 1), (1, 0), (0, -1), (-1, 0), (1, 1), (1, -1), (-1, -1), (-1, 1)].index(tuple(c - a))
            assert t[a[0], a[1], k]
    w = prune_line_of_sight(taut_path(wiggly, g), g)
    assert len(w) < len(wiggly)
    for a, c in zip(w[:-1], w[1:]):
        assert g.line_of_sight(tuple(a), tuple(c))


def test_grid_spec_round_trip():
    s = GridSpec(-3.0, 2.0, 0.5, 20, 10)
    rc = s.to_cell(np.array([[-3.0 + 0.26, 2.0 + 4.9]]))
    assert rc.tolist() == [[9, 0]]
    assert s.to_world(rc)[0] == pytest.approx([-2.75, 6.75])


def _tiled(inside: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A dense on-road raster as tiles the way tiled_mask lays them out (tiles without road: slot 0)."""
    from sumo_acodwa.planning.grid import TILE
    ny, nx = inside.shape
    nty, ntx = -(-ny // TILE), -(-nx // TILE)
    pad = np.zeros((nty * TILE, ntx * TILE), np.uint8)
    pad[:ny, :nx] = inside
    blocks = pad.reshape(nty, TILE, ntx, TILE).transpose(0, 2, 1, 3).reshape(nty * ntx, TILE, TILE)
    tiles = np.zeros(nty * ntx, np.int64)
    used = np.flatnonzero(blocks.reshape(nty * ntx, -1).any(axis=1))
    tiles[used] = np.arange(1, len(used) + 1)
    mask = np.zeros((len(used) + 1, TILE, TILE), np.uint8)
    mask[1:] = blocks[used]
    return tiles, mask


@pytest.mark.parametrize("seed", range(8))
def test_the_tiled_road_edge_transform_is_scipys_capped_edt(seed):
    """grid._tiled_edt (column sweeps, then the rows' lower envelopes, on the allocated tiles only)
    against scipy's exact transform of the dense raster: roads of random width with gaps, tiles
    without road inside the field, fields not a whole number of tiles, caps below and above a tile."""
    from sumo_acodwa.planning.grid import TILE, _tiled_edt, tile_cells
    rng = np.random.default_rng(seed)
    ny, nx = int(rng.integers(20, 150)), int(rng.integers(100, 260))
    rr, cc = np.mgrid[0:ny, 0:nx]
    inside = np.zeros((ny, nx), bool)
    for _ in range(int(rng.integers(1, 5))):           # straight and slanted road bands
        r0, slope, half = rng.uniform(0, ny), rng.uniform(-0.6, 0.6), rng.uniform(2, 25)
        inside |= np.abs(rr - (r0 + slope * cc)) <= half
    inside &= rng.random((ny, nx)) > 0.02               # scattered off-road cells (obstacle footprints)
    inside[:, int(rng.integers(0, nx)):][:, :int(rng.integers(0, 40))] = False   # a cut across
    inside[:, TILE:2 * TILE] = False                    # a column of tiles without road inside the field
    big = int(rng.choice([3, 17, 33, 45]))
    tiles, mask = _tiled(inside)
    assert (tiles.reshape(-1, -(-nx // TILE))[:, 1] == 0).all() and len(mask) > 2
    out = np.zeros(mask.size)
    _tiled_edt(mask.reshape(-1), tiles, nx, ny, big, out)
    ref = np.where(inside, capped_edt(~inside, big), 0.0)
    got = out[tile_cells(tiles.reshape(-(-ny // TILE), -1), nx, rr, cc)]
    assert np.array_equal(got, np.minimum(ref, float(big))), np.argwhere(got != np.minimum(ref, float(big)))[:5]
