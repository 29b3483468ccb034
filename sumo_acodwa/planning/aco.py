"""Ant colony global route on the route grid (paper eqs 1-3, Table 2).

Dorigo's ant system on the 8-connected raster, as the paper uses it:

- eq 1: an ant at cell i moves to an unvisited allowed neighbour j with
  probability proportional to ``tau_ij^alpha * eta_ij^beta`` (sampled with the
  Gumbel-max trick, which draws exactly from that distribution, for all ants
  at once);
- eq 2: ``eta_j = 1 / (distance from j to the goal + 0.5 cell)`` (the project's
  reading, ``aco.heuristic = "goal-distance"``) or the literal ``1 / D_ij``
  (``"edge-length"``);
- eq 3: ant-quantity deposit ``Q / D_ij`` on every edge of every ant that
  reached the goal (the paper's AQS), or ant-cycle ``Q / L_k``; evaporation
  ``tau <- (1 - rho) tau + sum(delta)``; optional MAX-MIN bounds.

Ants that reach a dead end step back along their own path (the dead cell stays
visited, so forbidden to that ant) instead of dying. All ants of an iteration
step together (vectorised over ants). Each iteration's best walks are
shortcut by :func:`~sumo_acodwa.planning.grid.remove_loops`; the result is the
shortest path found, its length, the best length per iteration and the
iteration at which the best was first found.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_acodwa.config import ACOConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.planning.astar import reachable
from sumo_acodwa.planning.grid import (MOVE_LEN, MOVES, RouteGrid, move_index, path_length_cells, remove_loops,
                                       taut_path)


@dataclass(frozen=True)
class ACOResult:
    """Outcome of one colony run. Lengths in cells of the route grid."""

    path: np.ndarray                 # (N, 2) row, col; start to goal
    length_cells: float
    best_per_iteration: np.ndarray   # (K,) best length so far after each iteration (inf before any)
    iteration_best: np.ndarray       # (K,) best length found in that iteration (inf if none arrived)
    best_iteration: int              # 1-based iteration at which the final best was first found
    arrived_per_iteration: np.ndarray  # (K,) ants that reached the goal


def aco_route(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int], cfg: ACOConfig,
              rng: np.random.Generator, refine_top: int = 2) -> ACOResult:
    """Run the colony from ``start`` to ``goal`` (row, col cells); raise NoPathError if unreachable."""
    start = (int(start[0]), int(start[1]))
    goal = (int(goal[0]), int(goal[1]))
    if not reachable(grid, start, goal):
        raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                          "the goal is not reachable on the inflated raster")
    ny, nx = grid.blocked.shape
    N = ny * nx
    table = grid.neighbour_table().reshape(N, 8)
    flat = np.arange(N)
    rows, cols = flat // nx, flat % nx
    nbr = (rows[:, None] + MOVES[None, :, 0]) * nx + (cols[:, None] + MOVES[None, :, 1])
    nbr = np.where(table, nbr, 0)
    s_idx = start[0] * nx + start[1]
    g_idx = goal[0] * nx + goal[1]
    cell_m = grid.spec.cell

    if cfg.heuristic == "goal-distance":
        d_goal = np.hypot(rows - goal[0], cols - goal[1])
        log_eta_cell = -np.log(d_goal + 0.5)
        log_eta = log_eta_cell[nbr]                       # (N, 8) by target cell
    else:
        log_eta = np.broadcast_to(-np.log(MOVE_LEN * cell_m), (N, 8)).copy()
    log_eta = np.where(table, log_eta, -np.inf)

    # an initial trail the size of one colony's deposit on an edge: with tau0 = 1 the
    # first iteration's walks swamp it and the colony stagnates (docs/algorithm.md)
    tau0 = float(cfg.tau0) if cfg.tau0 > 0 else cfg.ants * cfg.q / grid.spec.cell
    tau = np.full((N, 8), tau0)
    M = int(cfg.ants)
    free_cells = int((~grid.blocked).sum())
    max_steps = int(cfg.max_walk_factor * 10 * math.sqrt(max(free_cells, 1))) + 4 * (ny + nx)
    edge_len_m = MOVE_LEN * cell_m

    best_len = math.inf
    pool: list[tuple[float, int, np.ndarray]] = []   # best distinct walks: (length, iteration, path)
    pool_size = 8
    curve = np.full(cfg.iterations, math.inf)
    it_best = np.full(cfg.iterations, math.inf)
    arrived_count = np.zeros(cfg.iterations, int)
    tau_bounds: tuple[float, float] | None = None

    vis_flat_len = M * N
    for it in range(cfg.iterations):
        # eq 1 in log space, for every edge at once (tau is fixed within an iteration)
        W = cfg.alpha * np.log(tau) + cfg.beta * log_eta
        pos = np.full(M, s_idx)
        visited = np.zeros(vis_flat_len, bool)            # (M, N) flattened
        visited[np.arange(M) * N + s_idx] = True
        stack = np.zeros((M, max_steps + 2), np.int64)
        stack[:, 0] = s_idx
        depth = np.ones(M, np.int64)                    # cells on the stack
        active = np.ones(M, bool)
        arrived = np.zeros(M, bool)
        first_step = None
        a = np.arange(M)
        for step in range(max_steps):
            p = pos[a]
            cand = nbr[p]                                 # (A, 8)
            ok = table[p] & ~visited[(a * N)[:, None] + cand]
            # Gumbel-max: an exact draw from p ~ tau^alpha eta^beta over the allowed moves
            k = np.argmax(np.where(ok, W[p] - np.log(-np.log(rng.random(ok.shape))), -np.inf), axis=1)
            has = ok[np.arange(len(a)), k]
            mv = a[has]
            nxt = cand[has, k[has]]
            pos[mv] = nxt
            visited[mv * N + nxt] = True
            stack[mv, depth[mv]] = nxt
            depth[mv] += 1
            # dead end: step back; the dead cell stays visited
            bt = a[~has]
            if len(bt):
                depth[bt] -= 1
                dead = depth[bt] <= 0
                active[bt[dead]] = False
                alive_bt = bt[~dead]
                pos[alive_bt] = stack[alive_bt, depth[alive_bt] - 1]
            hit = mv[nxt == g_idx]
            if len(hit) or len(bt):
                arrived[hit] = True
                active[hit] = False
                a = np.flatnonzero(active)
                if len(a) == 0:
                    break
                if first_step is None and len(hit):
                    first_step = step + 1
            if first_step is not None and step + 1 >= cfg.straggler_factor * first_step:
                break  # stragglers: walks this much longer than the first arrival are abandoned
        arrived_count[it] = int(arrived.sum())

        # pheromone: evaporation, then the deposit of every arrived ant (eq 3)
        tau *= (1.0 - cfg.rho)
        win = np.flatnonzero(arrived)
        if len(win):
            st = stack[win]
            dep = depth[win]
            used = np.arange(st.shape[1] - 1)[None, :] < (dep - 1)[:, None]   # edges of each walk
            src = st[:, :-1][used]
            dst = st[:, 1:][used]
            kmove = move_index(dst // nx - src // nx, dst % nx - src % nx)
            seg = edge_len_m[kmove]
            owner = np.broadcast_to(np.arange(len(win))[:, None], used.shape)[used]
            lens_m = np.bincount(owner, weights=seg, minlength=len(win))
            amount = cfg.q / seg if cfg.deposit == "ant-quantity" else cfg.q / lens_m[owner]
            np.add.at(tau, (src, kmove), amount)
            # best of this iteration, after shortcutting its best walks
            for j in np.argsort(lens_m, kind="stable")[:refine_top]:
                cells = st[j, : dep[j]]
                path = remove_loops(np.stack([cells // nx, cells % nx], -1), grid)
                L = path_length_cells(path)
                it_best[it] = min(it_best[it], L)
                _pool_add(pool, L, path, it + 1, pool_size)
                if L < best_len - 1e-9:
                    best_len = L
        if cfg.mmas and math.isfinite(best_len):
            tmax = cfg.q / (cfg.rho * max(best_len * cell_m, 1e-9)) if cfg.rho > 0 else float(cfg.q)
            tau_bounds = (tmax / cfg.mmas_ratio, tmax)
            np.clip(tau, *tau_bounds, out=tau)
        np.maximum(tau, 1e-300, out=tau)
        curve[it] = best_len

    if not pool:
        raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                          f"no ant reached the goal in {cfg.iterations} iterations")
    # local search on the best distinct walks; the shortest result is the route
    best = min(((path_length_cells(t), it, t) for _, it, p in pool for t in [taut_path(p, grid)]),
               key=lambda x: (x[0], x[1]))
    return ACOResult(best[2], float(best[0]), curve, it_best, int(best[1]), arrived_count)


def _pool_add(pool: list, length: float, path: np.ndarray, it: int, size: int) -> None:
    for L, _, p in pool:
        if abs(L - length) < 1e-9 and len(p) == len(path) and np.array_equal(p, path):
            return
    pool.append((length, it, path))
    pool.sort(key=lambda x: (x[0], x[1]))
    del pool[size:]
