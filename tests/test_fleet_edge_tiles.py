"""A fleet's egos hold the road edge once (issue 29: 100 egos in 2 GB): every ego's static layer reads
its road-edge tiles from the fleet's :class:`EdgeTiles`, the tiles two egos on crossing routes both
cover are one tile of it, and each ego's values are those it computes alone (to ``SHARE_TOL_M``)."""

from __future__ import annotations

import gc
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Disc, ShapeSet
from sumo_acodwa.planning.clearance_field import SHARE_TOL_M, ClearanceField, EdgeTiles, _edge_field
from sumo_acodwa.sim import backend as be

CROSSING = Path(__file__).resolve().parent / "data" / "fleet" / "crossing.sumocfg"


def _places(pool: EdgeTiles, f: ClearanceField) -> dict[tuple[int, int], int]:
    """The pool slot of each allocated tile of ``f``, by its tile of the pool's lattice."""
    org = pool.origin_tile(f.spec)
    assert org is not None
    tr, tc = np.nonzero(f.tile_slots)
    return {(int(r) + org[0], int(c) + org[1]): int(f.tile_slots[r, c]) for r, c in zip(tr, tc)}


def test_two_boxes_share_tiles_with_their_own_values_and_release_them():
    """Two overlapping roads' boxes (a 60 x 8 m road and its last 40 m with a crossing street): each
    field's road edge equals its own unshared build on its grid to SHARE_TOL_M (measured: exactly),
    ``dist`` is the least of it and the obstacle's exact distance, the tiles away from the boxes'
    ends are one tile of the pool, and once both fields are gone the pool is empty again."""
    pool = EdgeTiles.for_bounds((-5.0, -20.0, 65.0, 30.0), 0.1)
    a1 = DrivableArea.box(0.0, 0.0, 60.0, 8.0)
    a2 = DrivableArea(DrivableArea.box(20.0, 0.0, 60.0, 8.0).geom.union(DrivableArea.box(40.0, -15.0, 47.0, 25.0).geom))
    obst = ShapeSet.from_shapes([Disc(44.0, 4.0, 0.5)])
    f1 = ClearanceField.build(a1, obst, 0.1, 2.0, None, {}, pool)
    f2 = ClearanceField.build(a2, obst, 0.1, 2.0, None, {}, pool)
    assert f1.spec != f2.spec and f1.edge is pool.data is f2.edge
    for area, f in ((a1, f1), (a2, f2)):
        tiles, edge = _edge_field(area, f.spec, 2.0)          # the ego's own, unshared
        on = tiles > 0
        assert np.array_equal(on, f.tile_slots > 0)
        assert np.abs(pool.data[f.tile_slots[on]] - edge[tiles[on]]).max() <= SHARE_TOL_M
        assert np.array_equal(f.dense("dist"), np.minimum(f.dense("edge"), f.dense("obstacle")))
        own = ClearanceField(f.spec, edge, edge, 2.0, edge, tiles)
        xy = np.random.default_rng(1).uniform([20.0, 0.0], [60.0, 8.0], (500, 2))
        assert np.abs(f.part("edge").lookup(xy) - own.lookup(xy)).max() <= SHARE_TOL_M
    p1, p2 = _places(pool, f1), _places(pool, f2)
    common = set(p1) & set(p2)
    same = sum(p1[k] == p2[k] for k in common)
    assert len(common) >= 20 and same >= 0.5 * len(common)   # measured: 24 of 30
    reached = f1.obstacle.shape[0] - 2 + f2.obstacle.shape[0] - 2     # each field's own dist tiles at the disc
    assert reached > 0 and pool.tiles_in_use == 1 + len(set(p1.values()) | set(p2.values())) + reached
    del f1, f2, f   # (f: the loop's last field)
    gc.collect()
    assert pool.tiles_in_use == 1


@pytest.mark.sumo
def test_two_egos_on_crossing_routes_read_one_tile_where_they_cross():
    """crossing.sumocfg with its car automated too: two egos on crossing routes (different areas and
    boxes) read their road edge from the fleet's pool; at the junction both cover, a tile of one is
    the other's, and every ego's road edge is the one its own area gives on its grid (SHARE_TOL_M)."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(CROSSING), *be.SUMO_DEFAULTS, "--seed", "42"])
    try:
        fleet = Fleet(c, automate={"car": 1.0})
        while c.simulation.getTime() < 5.0 and sum(a.ctrl is not None for a in fleet.agents) < 2:
            fleet.step()
            c.simulationStep()
        ags = [a for a in fleet.agents if a.ctrl is not None and a.ctrl.field is not None]
        assert len(ags) == 2
        pool = fleet.edge_tiles
        assert pool is not None and all(a.edge_tiles is pool and a.ctrl.costmap.pool is pool for a in ags)
        f1, f2 = (a.ctrl.field for a in ags)
        assert f1.spec != f2.spec and f1.edge is pool.data is f2.edge
        for a, f in zip(ags, (f1, f2)):
            tiles, edge = _edge_field(a.snap.area, f.spec, f.cap_m)
            on = tiles > 0
            assert np.array_equal(on, f.tile_slots > 0)
            assert np.abs(pool.data[f.tile_slots[on]] - edge[tiles[on]]).max() <= SHARE_TOL_M
        p1, p2 = _places(pool, f1), _places(pool, f2)
        common = set(p1) & set(p2)
        same = sum(p1[k] == p2[k] for k in common)
        assert len(common) >= 50 and same >= 0.5 * len(common), (len(common), same)
        assert pool.tiles_in_use < len(p1) + len(p2)
        fleet.close()
    finally:
        c.close()


def test_egos_with_and_without_the_pool_on_one_shared_dict_each_get_their_own_road_edge():
    """The dict egos on one area and box share their layers through (``Costmap.share``) is used, in turn,
    by an ego alone (no pool), one of a fleet (the pool), one alone again and the fleet's: each one's clearance
    field is the one it builds unshared (the road edge of a pool's lattice on a box of its own is not
    an ego's without it), and the dict holds the key, tiles and edge of one build."""
    from sumo_acodwa.config import Config
    from sumo_acodwa.planning.costmap import Costmap
    from sumo_acodwa.planning.world import EgoState, Snapshot
    cfg = Config()
    area = DrivableArea.box(0.0, -3.2, 80.0, 3.2)
    obst = ShapeSet.from_shapes([Disc(40.0, 1.6, 0.5)])
    snap = Snapshot(0.0, EgoState(5.0, -1.6, 0.0, 0.0, 0.0, 0.0, 4.5, 1.8), obst, ShapeSet.empty(), area,
                    (75.0, -1.6), 0.1)
    box = (0.0, -3.2, 80.0, 3.2)
    pool = EdgeTiles.for_bounds((-11.37, -9.91, 90.0, 10.0), cfg.map.field_cell_m)

    def built(shared: dict | None, with_pool: EdgeTiles | None) -> ClearanceField:
        cm = Costmap.of(cfg, box)
        cm.share({} if shared is None else shared, with_pool)   # a dict of its own: unshared
        cm.build(snap, cfg.vehicle)
        assert cm.field is not None
        return cm.field

    own_pool, own_alone = built(None, pool), built(None, None)
    assert own_pool.spec != own_alone.spec        # the lattice moves the pool's grid
    sh: dict = {}
    held = []   # the fleet's egos stay alive, the lone ones' runs end (their fields go)
    for with_pool, own in ((None, own_alone), (pool, own_pool), (None, own_alone), (pool, own_pool)):
        got = built(sh, with_pool)
        if with_pool is not None:
            held.append(got)
        assert got.spec == own.spec and np.abs(got.dense("dist") - own.dense("dist")).max() <= SHARE_TOL_M
        assert sh["key"][-1] == id(sh["pool"]) or sh["pool"] is None
