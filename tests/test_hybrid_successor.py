"""The Hybrid A* successor test (planning/hybrid_kernels.py ``_successor``) reads the cheap checks first
(the arc's end cell, closed or not, the heuristic there, the cost but its clearance term against the
cell's best) and checks the arc only after them: the same decision and the same numbers, bit for bit,
as checking the arc first, on a two-way street with a parked car, lanes and the body term."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sumo_acodwa.planning.hybrid_astar as ha
from sumo_acodwa.config import Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.hybrid_kernels import (
    LAT_SHIFT,
    LAT_TILE,
    _arc_cost,
    _arc_free,
    _clearance_cost,
    _h_at,
    _lattice_cell,
    _successor,
)
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.raster import GridSpec

CFG = Config()
L, W = 4.5, 1.8


def street() -> tuple[ClearanceField, ShapeSet, LaneMap]:
    """A 3.2 m lane each way over 0..80 m (east at y = -1.6, west at y = +1.6), a parked car in the east
    lane at x = 40 and another in the west lane at x = 55."""
    area = DrivableArea.box(0.0, -3.2, 80.0, 3.2)
    static = ShapeSet.from_shapes([Rect(40.0, -2.0, 0.0, 4.5, 1.9), Rect(55.0, 2.0, 0.0, 4.5, 1.9)])
    lanes = [([(0.0, -1.6), (80.0, -1.6)], 3.2, True), ([(80.0, 1.6), (0.0, 1.6)], 3.2, False)]
    lm = LaneMap.from_lanes(lanes, GridSpec.covering(-1.0, -4.0, 81.0, 4.0, 0.25))
    return ClearanceField.build(area, static, 0.1, 3.0), static, lm


def search_args(monkeypatch) -> tuple:
    """The arguments the search is called with on :func:`street`, from the ego's start in its lane to
    the lane's end (the search itself runs too: it must find the pass)."""
    field, static, lm = street()
    seen: dict[str, tuple] = {}
    real = ha.search

    def keep(*args):
        seen["args"] = args
        return real(*args)

    monkeypatch.setattr(ha, "search", keep)
    pl = CFG.planner
    path = ha.hybrid_astar(field, (8.0, -1.6, 0.0), (75.0, -1.6), L, W, CFG.vehicle, CFG.hybrid, static,
                           lanes=lm, wrong_way_cost=pl.wrong_way_cost, off_route_cost=pl.off_route_cost,
                           lane_body_cost=2.0)
    assert path.poses[:, 1].max() > 0.0 > path.poses[-1, 1]     # out into the west lane and back
    return seen["args"]


def arc_first(args: tuple, tslot, closed, best, per, x, y, th, gk, d, kap, kprev, turned) -> tuple:
    """The successor test in its plain order: the arc check first, then the cell, the heuristic and the
    whole cost against the cell's best."""
    (flat, g, fpa, bnd, mk, use_mask, h, hg, _start, _goal, _hh, _tol, _htol, R, _k, _d, par, lat, _mx, _mt,
     xb, lb, _meter) = args
    kind, Rk = (0, R) if abs(kap) < 1e-12 else ((1 if kap > 0 else -1), 1.0 / abs(kap))
    step = par[0]
    n_sub = max(1, int(math.ceil(step / par[1])))
    n_lane = max(1, int(math.ceil(step / lb[4][3])))
    ltx = (int(lat[3]) + LAT_TILE - 1) >> LAT_SHIFT
    no = (False, -1, 0)
    ok, lbmin, nx_, ny_, nth = _arc_free(flat, g, fpa, bnd, x, y, th, kind, d * step, Rk, n_sub, mk, use_mask, xb)
    if not ok:
        return no
    jtile, jsub = _lattice_cell(lat, ltx, nx_, ny_, nth)
    if jtile < 0 or (tslot[jtile] >= 0 and closed[tslot[jtile] * per + jsub]):
        return no
    hv = _h_at(h, hg, nx_, ny_)
    if not math.isfinite(hv):
        return no
    gn = gk + _clearance_cost(par, _arc_cost(par, lb, x, y, th, kind, d, Rk, kap, kprev, turned, 1.0 / R, n_lane),
                              lbmin, fpa[1][4])
    if tslot[jtile] >= 0 and gn >= best[tslot[jtile] * per + jsub] - 1e-9:
        return no
    return True, jtile, jsub, nx_, ny_, nth, hv, gn


def test_the_cheap_checks_first_decide_and_cost_as_the_arc_check_first(monkeypatch):
    args = search_args(monkeypatch)
    (flat, g, fpa, bnd, mk, use_mask, h, hg, _start, _goal, _hh, _tol, _htol, R, kappas, _d, par, lat, _mx, _mt,
     xb, lb, _meter) = args
    rng = np.random.default_rng(7)
    ltx = (int(lat[3]) + LAT_TILE - 1) >> LAT_SHIFT
    lty = (int(lat[4]) + LAT_TILE - 1) >> LAT_SHIFT
    per = LAT_TILE * LAT_TILE * int(lat[5])
    # every lattice tile allocated; a fifth of the cells closed, the best costs around the successors'
    tslot = np.arange(ltx * lty, dtype=np.int64)
    closed = (rng.random(ltx * lty * per) < 0.2).astype(np.uint8)
    best = rng.uniform(0.0, 12.0, ltx * lty * per)
    best[rng.random(best.shape) < 0.3] = np.inf
    step = par[0]
    n_sub = max(1, int(math.ceil(step / par[1])))
    n_lane = max(1, int(math.ceil(step / lb[4][3])))
    # parents along both lanes, around both parked cars, some off the road, at any heading
    xs = rng.uniform(2.0, 78.0, 400)
    ys = rng.uniform(-3.0, 3.0, 400)
    ths = rng.choice([0.0, math.pi, *rng.uniform(-math.pi, math.pi, 6)], 400)
    kinds = {"kept": 0, "refused": 0, "refused by the arc": 0}
    for x, y, th in zip(xs, ys, ths):
        gk = float(rng.uniform(0.0, 6.0))
        for d in (1.0, -1.0):
            for kap in kappas:
                kprev = float(rng.choice(kappas))
                turned = bool(rng.random() < 0.2)
                got = _successor(flat, g, fpa, bnd, mk, use_mask, xb, lb, h, hg, par, lat, ltx, tslot, closed, best,
                                 per, R, n_sub, n_lane, float(x), float(y), float(th), gk, d, float(kap), kprev,
                                 turned)
                want = arc_first(args, tslot, closed, best, per, float(x), float(y), float(th), gk, d, float(kap),
                                 kprev, turned)
                assert got[0] == want[0]
                if want[0]:
                    assert tuple(got) == want          # bit for bit: == on floats
                    kinds["kept"] += 1
                else:
                    kinds["refused"] += 1
                    kind = 0 if abs(kap) < 1e-12 else (1 if kap > 0 else -1)
                    Rk = R if kind == 0 else 1.0 / abs(kap)
                    if not _arc_free(flat, g, fpa, bnd, float(x), float(y), float(th), kind, d * step, Rk, n_sub, mk,
                                     use_mask, xb)[0]:
                        kinds["refused by the arc"] += 1
    # the sample meets every branch: successors kept, and refused by the arc and otherwise
    assert kinds["kept"] > 300 and kinds["refused by the arc"] > 300
    assert kinds["refused"] - kinds["refused by the arc"] > 300


@pytest.mark.parametrize("d", [1.0, -1.0])
def test_the_end_of_the_arc_is_the_arc_checks_own(monkeypatch, d):
    """The successor's end pose is the one _arc_free reaches, to the last bit (its lattice cell and the
    heuristic there are read at it before the arc is checked)."""
    args = search_args(monkeypatch)
    (flat, g, fpa, bnd, mk, use_mask, h, hg, _start, _goal, _hh, _tol, _htol, R, kappas, _d, par, lat, _mx, _mt,
     xb, lb, _meter) = args
    ltx = (int(lat[3]) + LAT_TILE - 1) >> LAT_SHIFT
    lty = (int(lat[4]) + LAT_TILE - 1) >> LAT_SHIFT
    per = LAT_TILE * LAT_TILE * int(lat[5])
    tslot = np.full(ltx * lty, -1, np.int64)
    closed = np.zeros(per, np.uint8)
    best = np.full(per, np.inf)
    step = par[0]
    n_sub = max(1, int(math.ceil(step / par[1])))
    n_lane = max(1, int(math.ceil(step / lb[4][3])))
    for x, y, th in ((10.0, -1.6, 0.0), (30.3, -1.1, 0.37), (62.0, 1.6, math.pi), (47.1, 0.4, -2.2)):
        for kap in kappas:
            kind = 0 if abs(kap) < 1e-12 else (1 if kap > 0 else -1)
            Rk = R if kind == 0 else 1.0 / abs(kap)
            ok, _, ex, ey, eth = _arc_free(flat, g, fpa, bnd, x, y, th, kind, d * step, Rk, n_sub, mk, use_mask, xb)
            got = _successor(flat, g, fpa, bnd, mk, use_mask, xb, lb, h, hg, par, lat, ltx, tslot, closed, best, per,
                             R, n_sub, n_lane, x, y, th, 0.0, d, float(kap), 0.0, False)
            if ok:
                assert (got[3], got[4], got[5]) == (ex, ey, eth)
