"""Operations on cell paths of the route grid: length, loop removal, string pulling.

:func:`remove_loops` and :func:`taut_path` shorten a legal 8-connected cell path and keep it
legal and never dearer under :meth:`~sumo_acodwa.planning.route_grid.RouteGrid.path_cost`;
:func:`prune_line_of_sight` keeps the waypoints where the line of sight breaks (the colony's
walks and the A* route are shortened by them, :mod:`~sumo_acodwa.planning.aco`,
:mod:`~sumo_acodwa.planning.route`). The loops are compiled (numba) on flat cell indices
``row * nx + col``.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_acodwa.errors import InputError
from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.route_grid import _MOVE_TABLE, _MOVES, RouteGrid

#: :func:`prune_line_of_sight` reads the lines from an anchor to this many later cells at once (with a lane map)
SIGHT_BLOCK = 16


def path_length_cells(path: np.ndarray) -> float:
    """Length of a cell path ``(N, 2)`` in cells (1 per axis move, sqrt 2 per diagonal)."""
    p = np.asarray(path, float)
    if len(p) < 2:
        return 0.0
    return float(np.sum(np.hypot(*np.diff(p, axis=0).T)))


def _move_costs_flat(grid: RouteGrid, move_costs: np.ndarray | None) -> np.ndarray:
    mc = grid.move_costs() if move_costs is None else move_costs
    return np.ascontiguousarray(mc, np.float64).reshape(-1, 8)


def _flat(path: np.ndarray, nx: int) -> np.ndarray:
    """Flat cell indices of an 8-connected cell path (each step a unit move)."""
    p = np.asarray(path, np.int64).reshape(-1, 2)
    if len(p) > 1 and np.abs(np.diff(p, axis=0)).max() > 1:
        raise InputError("not an 8-connected cell path: a step moves more than one cell")
    return p[:, 0] * nx + p[:, 1]


def _unflat(cells: np.ndarray, nx: int) -> np.ndarray:
    return np.stack([cells // nx, cells % nx], -1).astype(int)


@kernel
def _prefix_costs(cells: np.ndarray, mc: np.ndarray, nx: int) -> np.ndarray:
    """Cost of the path up to each of its cells (mc[i, k]: move k out of cell i)."""
    n = len(cells)
    pre = np.zeros(n)
    for i in range(1, n):
        a, b = cells[i - 1], cells[i]
        k = _MOVE_TABLE[b // nx - a // nx + 1, b % nx - a % nx + 1]
        pre[i] = pre[i - 1] + (mc[a, k] if k >= 0 else 0.0)   # k < 0: the cell repeated
    return pre


@kernel
def _remove_loops_flat(cells: np.ndarray, mc: np.ndarray, nx: int, last: np.ndarray) -> np.ndarray:
    """remove_loops on flat cell indices; ``last (N,)``: -1 everywhere (left so on return)."""
    n = len(cells)
    for i in range(n):
        last[cells[i]] = i
    pre = _prefix_costs(cells, mc, nx)
    out = np.empty(n, np.int64)
    out[0] = cells[0]
    m = 1
    i = 0
    while i < n - 1:
        c = cells[i]
        if last[c] > i:          # a repeated cell: jump to its last occurrence (drops a loop)
            i = last[c]
            continue
        best = i + 1
        r, q = c // nx, c % nx
        for k in range(8):
            step = mc[c, k]
            if not step < np.inf:
                continue
            j = last[(r + _MOVES[k, 0]) * nx + q + _MOVES[k, 1]]
            if j > best and step <= pre[j] - pre[i]:
                best = j
        i = best
        out[m] = cells[i]
        m += 1
    for i in range(n):
        last[cells[i]] = -1
    return out[:m]


def remove_loops(path: np.ndarray, grid: RouteGrid, move_costs: np.ndarray | None = None) -> np.ndarray:
    """Shortcut a cell path: from each cell jump to the furthest later cell that is a legal move
    no dearer than the stretch of path it replaces.

    Removes revisits and detours of one cell; the result is still a legal 8-connected
    path (free cells, no corner cutting) and never dearer under :meth:`RouteGrid.path_cost`
    (without costs: never longer). ``move_costs``: ``grid.move_costs()`` if the caller has it.
    """
    path = np.asarray(path, int).reshape(-1, 2)
    if len(path) < 3:
        return path
    nx = grid.spec.nx
    mc = _move_costs_flat(grid, move_costs)
    return _unflat(_remove_loops_flat(_flat(path, nx), mc, nx, np.full(mc.shape[0], -1, np.int64)), nx)


@kernel
def _sight_cost(a: int, b: int, blocked: np.ndarray, cost: np.ndarray, nx: int, ny: int) -> float:
    """Cost of the straight segment between two cell centres, sampled as RouteGrid.line_of_sight
    samples it: ``length * (1 + mean sample cost)``; inf when a sample is blocked or outside."""
    r0, c0, r1, c1 = a // nx, a % nx, b // nx, b % nx
    length = math.hypot(r1 - r0, c1 - c0)
    n = int(length * 20) + 2
    step = 1.0 / (n - 1)           # the same samples as np.linspace(0, 1, n)
    total = 0.0
    for i in range(n):
        t = 1.0 if i == n - 1 else i * step
        r = int(math.floor(r0 + (r1 - r0) * t + 0.5))
        c = int(math.floor(c0 + (c1 - c0) * t + 0.5))
        if r < 0 or c < 0 or r >= ny or c >= nx or blocked[r * nx + c]:
            return np.inf
        total += cost[r * nx + c]
    return length * (1.0 + total / n)


@kernel
def _prune_flat(cells: np.ndarray, blocked: np.ndarray, cost: np.ndarray, nx: int, ny: int) -> np.ndarray:
    n = len(cells)
    pre = np.zeros(n)   # the cell path's cost, any step length (trapezoid rule)
    for i in range(1, n):
        a, b = cells[i - 1], cells[i]
        pre[i] = pre[i - 1] + math.hypot(b // nx - a // nx, b % nx - a % nx) * (1.0 + 0.5 * (cost[a] + cost[b]))
    keep = np.empty(n, np.int64)
    keep[0] = 0
    m = 1
    anchor = 0
    for j in range(2, n):
        if not _sight_cost(cells[anchor], cells[j], blocked, cost, nx, ny) <= pre[j] - pre[anchor] + 1e-9:
            anchor = j - 1
            keep[m] = anchor
            m += 1
    keep[m] = n - 1
    return keep[:m + 1]


def prune_line_of_sight(path: np.ndarray, grid: RouteGrid) -> np.ndarray:
    """Waypoints by string pulling: keep a cell only where the line from the last kept one breaks
    (a blocked sample, as :meth:`RouteGrid.line_of_sight` samples it) or would be dearer than the
    cells it replaces (its length times 1 + the mean cost of its samples; without costs the
    straight line is never dearer, so only sight counts).

    With a lane map the line must also pay no more lane term than the cells it replaces
    (:meth:`RouteGrid.segment_lane_cost`), so a pulled string does not cut a corner across
    the oncoming lane that the cell path kept to its own.
    """
    path = np.asarray(path, int)
    if len(path) <= 2:
        return path
    ny, nx = grid.blocked.shape
    keep = _prune_flat(path[:, 0].astype(np.int64) * nx + path[:, 1], np.ascontiguousarray(grid.blocked).reshape(-1),
                       np.ascontiguousarray(grid.cost, np.float64).reshape(-1), nx, ny)
    if grid.lanes is None:
        return path[keep]
    pre = grid.path_lane_costs(path)
    out = [int(keep[0])]
    for a_i, b_i in zip(keep[:-1], keep[1:]):
        anchor, end = int(a_i), int(b_i)
        j = anchor + 2
        while j <= end:
            # the lines from the anchor to the next few cells at once; the first that breaks is the next anchor
            js = np.arange(j, min(end, j + SIGHT_BLOCK - 1) + 1)
            cost, sight = grid.sight_lane_costs(tuple(path[anchor]), path[js])
            bad = np.flatnonzero((cost > pre[js] - pre[anchor] + 1e-9) | ~sight)
            if not len(bad):
                j = int(js[-1]) + 1
                continue
            anchor = int(js[bad[0]]) - 1
            out.append(anchor)
            j = anchor + 2
        out.append(end)
    return path[np.unique(out)]


@kernel
def _octile_line(a: int, b: int, kind: int, mc: np.ndarray, nx: int, out: np.ndarray, m: int) -> tuple:
    """One of the canonical shortest 8-connected cell lines from a to b: ``kind`` 0 diagonal
    moves first, 1 axis moves first, 2 evenly interleaved. Returns (its cost or inf if a move
    is illegal, m); with ``m >= 0`` writes its cells after ``a`` into ``out[m:]`` and returns
    the new end."""
    dr, dc = b // nx - a // nx, b % nx - a % nx
    sr = (dr > 0) - (dr < 0)
    sc = (dc > 0) - (dc < 0)
    nd = min(abs(dr), abs(dc))
    ns = max(abs(dr), abs(dc)) - nd
    n = nd + ns
    kd = _MOVE_TABLE[sr + 1, sc + 1]
    ka = _MOVE_TABLE[sr + 1, 1] if abs(dr) > abs(dc) else _MOVE_TABLE[1, sc + 1]
    cost = 0.0
    cur = a
    for t in range(1, n + 1):
        if kind == 0:
            diag = t <= nd
        elif kind == 1:
            diag = t > ns
        else:   # the t-th step is diagonal where t / n of the way reaches the next diagonal
            diag = (t * nd) // n - ((t - 1) * nd) // n > 0
        k = kd if diag else ka
        step = mc[cur, k]
        if not step < np.inf:
            return np.inf, m
        cost += step
        cur += _MOVES[k, 0] * nx + _MOVES[k, 1]
        if m >= 0:
            out[m] = cur
            m += 1
    return cost, m


@kernel
def _taut_flat(cells: np.ndarray, mc: np.ndarray, nx: int) -> np.ndarray:
    n = len(cells)
    pre = _prefix_costs(cells, mc, nx)
    out = np.empty(n, np.int64)   # a line is never more cells than the path stretch it replaces
    out[0] = cells[0]
    m = 1
    anchor = 0
    best_kind = -1                # -1: the path's own move to anchor + 1
    j = 2
    while j <= n:
        found = -1
        if j < n:
            a, b = cells[anchor], cells[j]
            dr, dc = abs(b // nx - a // nx), abs(b % nx - a % nx)
            kinds = 3 if (dr != 0 and dc != 0 and dr != dc) else 2
            best = np.inf
            for kind in range(kinds):   # the cheapest legal line (the first on a tie) ...
                c, _ = _octile_line(a, b, np.int64(kind), mc, nx, out, np.int64(-1))
                if c < best - 1e-9:
                    best, found = c, kind
            if not best <= pre[j] - pre[anchor] + 1e-9:   # ... if no dearer than the path
                found = -1
        if found >= 0:
            best_kind = found
            j += 1
            continue
        if best_kind < 0:
            out[m] = cells[anchor + 1]
            m += 1
        else:
            _, m = _octile_line(cells[anchor], cells[j - 1], np.int64(best_kind), mc, nx, out, np.int64(m))
        anchor = j - 1
        if anchor >= n - 1:
            break
        best_kind = -1
        j = anchor + 2
    return out[:m]


def taut_path(path: np.ndarray, grid: RouteGrid, move_costs: np.ndarray | None = None) -> np.ndarray:
    """Local search on a legal cell path: replace sub-paths by shortest octile lines.

    Greedy string pulling on the grid: from an anchor cell, extend to later cells
    while the cheapest of the canonical shortest 8-connected lines to them (diagonal
    first, axis first, interleaved) is legal and no dearer than the path between;
    the result stays a legal grid path and is never dearer under
    :meth:`RouteGrid.path_cost` (without costs: never longer).
    ``move_costs``: ``grid.move_costs()`` if the caller has it.
    """
    path = np.asarray(path, int).reshape(-1, 2)
    if len(path) < 3:
        return path
    nx = grid.spec.nx
    mc = _move_costs_flat(grid, move_costs)
    cells = _flat(path, nx)
    res = _taut_flat(cells, mc, nx)
    pre = _prefix_costs(cells, mc, nx)
    if _prefix_costs(res, mc, nx)[-1] > pre[-1] + 1e-9:  # cannot happen; keep the safer one
        return path
    return _unflat(res, nx)
