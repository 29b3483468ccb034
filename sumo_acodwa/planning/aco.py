"""Ant colony global route on the route grid's costmap (paper eqs 1-3, Table 2).

Dorigo's ant system on the 8-connected raster, as the paper uses it, read on the
graded costmap (:meth:`RouteGrid.move_costs`: ``c_ij``, the move's length times
1 + the mean cost of its two cells; the move length ``D_ij`` where there is no cost):

- eq 1: an ant at cell i moves to an unvisited allowed neighbour j with
  probability proportional to ``tau_ij^alpha * eta_ij^beta`` (roulette wheel,
  an exact draw from that distribution);
- eq 2: ``eta_ij = 1 / ((distance from j to the goal + 0.5 cell) * c_ij / D_ij)``,
  the goal-distance heuristic (the project's reading, ``aco.heuristic =
  "goal-distance"``) penalised by the move's cost factor, or the literal
  ``1 / c_ij`` (``"edge-length"``); without costs these are the plain
  ``1 / (d_goal + 0.5)`` and ``1 / D_ij``;
- eq 3: ant-quantity deposit ``Q / c_ij`` on every edge of every ant that
  reached the goal (the paper's AQS), or ant-cycle ``Q / L_k`` with ``L_k`` the
  cost of the ant's walk; evaporation ``tau <- (1 - rho) tau + sum(delta)``;
  optional MAX-MIN bounds. Costs enter the deposit in metres (cells x cell size).

Ants that reach a dead end step back along their own path (the dead cell stays
visited, so forbidden to that ant) instead of dying. An iteration ends when its
walks reach ``straggler_factor`` x the steps (forward or back) of its first
arrival; later arrivals are dropped. Each iteration's ``refine_top`` cheapest
walks are shortcut by :func:`~sumo_acodwa.planning.paths.remove_loops`, the best
distinct ones by :func:`~sumo_acodwa.planning.paths.taut_path` at the end; walks
are compared by :meth:`RouteGrid.path_cost` (their length without costs). The
result is the cheapest path found, its length and cost, the best cost per
iteration, the iteration at which the best was first found, and the final
pheromone (a replan can pass it back as ``tau_init`` to start from what this
colony learnt).

The colony is compiled (numba, cached on disk): the ants of an
iteration walk one after another on its fixed pheromone, each on its own random
stream (splitmix64, from one seed per iteration drawn from the
``numpy.random.Generator`` passed in, and the ant's number: one seed, one route),
each to the straggler stop known so far, which gives the walks of stepping them
all together and stopping at the straggler limit (an ant that could no longer
arrive in time is left where it is). A blocking plan walks each iteration's ants in
ranges, one thread each (:func:`~sumo_acodwa.jit.threads`; the walk holds no GIL): each range
walks to the stop its own arrivals give, and the arrivals in time are the same, so
is the route, bit for bit. An ant's visited cells are marked in one
byte array per walking thread (small enough for the core's first cache), and
cleared from a list of them after its walk; the draw multiplies each move's weight by
its mark instead of branching on it (which neighbours an ant has visited is what a
branch predictor cannot guess, so the branch costs more time than the multiplication).
The trail is kept as a scale times an array, so evaporation is one
multiplication and eq 1's weights change only on the edges a deposit touched.

Where the free cells are under half the route grid (:data:`COMPACT_BELOW`: a city route's
corridor, whose bounding box is mostly blocked) the colony's arrays (pheromone, weights,
heuristic, move costs) hold those cells only (:class:`Pheromone`), so they cost the corridor's
area, not the box's; the ants still walk in the grid's flat indices and read the trail through a
flat -> compact table. On a mostly free grid every cell is held and the walk skips the table.
The routes are the same either way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_acodwa.config import ACOConfig
from sumo_acodwa.errors import InputError, NoPathError
from sumo_acodwa.jit import in_threads, kernel, kernel_parts
from sumo_acodwa.planning.astar import reachable
from sumo_acodwa.planning.paths import _remove_loops_flat, path_length_cells, taut_path
from sumo_acodwa.planning.replan import meter
from sumo_acodwa.planning.route_grid import _MOVE_TABLE, MOVE_LEN, MOVES, RouteGrid, move_index

#: the colony holds only the free cells when they are fewer than this share of the route grid (a city
#: corridor's box); else every cell, and the walk reads the trail at the cell's own index
COMPACT_BELOW = 0.5

#: the move weights ``tau^alpha eta^beta`` are capped here: the eight of a cell then sum to a finite
#: number, so the walk's draw needs no overflow test (a trail that would overflow: its moves weigh
#: alike, and are drawn uniformly among them, as before the cap). Far above any real colony's
#: weights (tau is rescaled before it could overflow), so the draws are those without it
W_MAX = 1e300


@dataclass(frozen=True)
class Pheromone:
    """The colony's trail on cells of a route grid of ``shape`` (ny, nx) (its free cells, or all of
    them on a mostly free grid, or a trail's cells): ``values (n, 8)`` on the moves out of ``cells
    (n,)`` (flat indices ``row * nx + col``, ascending)."""

    shape: tuple[int, int]
    cells: np.ndarray
    values: np.ndarray

    def dense(self) -> np.ndarray:
        """``(ny, nx, 8)``, 0 off ``cells`` (for inspection of small grids)."""
        out = np.zeros((self.shape[0] * self.shape[1], 8))
        out[self.cells] = self.values
        return out.reshape(self.shape[0], self.shape[1], 8)


@dataclass(frozen=True)
class ACOResult:
    """Outcome of one colony run. Lengths and costs in cells of the route grid."""

    path: np.ndarray                 # (N, 2) row, col; start to goal
    length_cells: float
    best_per_iteration: np.ndarray   # (K,) best cost so far after each iteration (inf before any)
    iteration_best: np.ndarray       # (K,) best cost found in that iteration (inf if none arrived)
    best_iteration: int              # 1-based iteration at which the final best was first found
    arrived_per_iteration: np.ndarray  # (K,) ants that reached the goal (and were not stragglers)
    cost_cells: float = math.nan     # RouteGrid.path_cost of the path (its length without costs)
    tau: Pheromone | None = None     # the pheromone after the last iteration


def aco_route(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int], cfg: ACOConfig,
              rng: np.random.Generator, refine_top: int = 2, tau_init: Pheromone | None = None,
              threads: int | None = None, move_costs: np.ndarray | None = None) -> ACOResult:
    """Run the colony from ``start`` to ``goal`` (row, col cells); raise NoPathError if unreachable.

    ``tau_init``: the starting pheromone (e.g. a previous run's ``ACOResult.tau`` on a grid of
    the same shape, to warm-start a replan; cells it does not hold start at tau0); default:
    ``cfg.tau0`` everywhere (auto: one colony's deposit on an edge).

    ``threads``: walk each iteration's ants in this many threads at once (default
    :func:`~sumo_acodwa.jit.threads`), with the same result bit for bit. A replan walks
    in one (its work is metered as one thread walks it, and it leaves the other cores to the
    control loop), and so does a colony beside a running replan
    (:func:`~sumo_acodwa.jit.kernel_parts`).

    ``move_costs``: ``grid.move_costs()`` if the caller has it (read, never written).
    """
    start = (int(start[0]), int(start[1]))
    goal = (int(goal[0]), int(goal[1]))
    if not reachable(grid, start, goal):
        raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                          "the goal is not reachable on the inflated raster")
    ny, nx = grid.blocked.shape
    N = ny * nx
    if move_costs is None:
        move_costs = grid.move_costs()
    mc_dense = move_costs.reshape(N, 8)
    cells = np.flatnonzero(~grid.blocked.reshape(-1))        # the colony's cells: compact index -> flat
    compact = len(cells) < COMPACT_BELOW * N
    if not compact:             # mostly free: every cell, and the walk reads the trail at its own index
        cells = np.arange(N)
    inv = np.full(N, -1, np.int32 if N < 2**31 else np.int64)   # flat index -> compact, -1 off the free cells
    inv[cells] = np.arange(len(cells))
    mc = np.ascontiguousarray(mc_dense[cells]) if compact else mc_dense   # every cell: the grid's own array
    table = np.isfinite(mc)
    offset = (MOVES[:, 0] * nx + MOVES[:, 1]).astype(np.int64)            # move k: flat index + offset[k]
    s_idx = start[0] * nx + start[1]
    g_idx = goal[0] * nx + goal[1]
    cell_m = grid.spec.cell
    eta_b = _heuristic(grid, cells, mc, table, goal, cfg)
    tau = _initial_tau(grid, cells, inv, cfg, tau_init)
    M = int(cfg.ants)
    free_cells = int((~grid.blocked).sum())
    max_steps = int(cfg.max_walk_factor * 10 * math.sqrt(max(free_cells, 1))) + 4 * (ny + nx)

    K, R = int(cfg.iterations), max(0, int(refine_top))
    stack = np.zeros((M, max_steps + 2), np.int32)    # each ant's walk, cells
    moves = np.zeros((M, max_steps + 2), np.int8)     # the move into each of those cells
    cand = np.zeros((K * R, max_steps + 2), np.int32)  # each iteration's cheapest walks, loops removed
    cand_len = np.zeros(K * R, np.int64)
    cand_cost = np.full(K * R, np.inf)
    curve = np.full(K, math.inf)
    it_best = np.full(K, math.inf)
    arrived_count = np.zeros(K, np.int64)
    legal = (table * (1 << np.arange(8))).sum(axis=1).astype(np.uint8)   # bit k: move k allowed
    seeds = rng.integers(0, 2**63 - 1, size=K)                            # one per iteration's walks
    args = (tau, eta_b, mc, mc_dense, legal, inv, compact, offset, nx, s_idx, g_idx, M, max_steps, seeds,
            float(cfg.alpha), float(cfg.rho), float(cfg.q), cell_m, cfg.deposit == "ant-quantity",
            float(cfg.straggler_factor), bool(cfg.mmas), float(cfg.mmas_ratio),
            stack, moves, cand, cand_len, cand_cost, curve, it_best, arrived_count, meter())
    parts = kernel_parts(M, threads)
    scale = _colony_parts(parts, *args) if parts > 1 else _colony(*args)
    tau *= scale

    cost, iteration, path = _best_route(grid, move_costs, cand, cand_len, cand_cost, R)
    if path is None:
        raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                          f"no ant reached the goal in {cfg.iterations} iterations")
    return ACOResult(path, path_length_cells(path), curve, it_best, iteration, arrived_count, cost,
                     Pheromone((ny, nx), cells, tau))


def _heuristic(grid: RouteGrid, cells: np.ndarray, mc: np.ndarray, table: np.ndarray,
               goal: tuple[int, int], cfg: ACOConfig) -> np.ndarray:
    """eta^beta ``(n, 8)`` of every move out of the colony's ``cells`` (eq 2), normalised to 1 per
    cell (the draw only needs ratios); 0 where the move is not allowed. ``mc``: their move costs
    ``(n, 8)``, ``table``: allowed."""
    nx = grid.blocked.shape[1]
    rows, cols = cells // nx, cells % nx
    mc_safe = np.where(table, mc, 1.0)
    if cfg.heuristic == "goal-distance":
        # the goal distance of the cell each move leads to
        d_goal = np.hypot(rows[:, None] + MOVES[None, :, 0] - goal[0], cols[:, None] + MOVES[None, :, 1] - goal[1])
        log_eta = -np.log(d_goal + 0.5) - np.log(mc_safe / MOVE_LEN)
    else:
        log_eta = -np.log(mc_safe * grid.spec.cell)
    b = np.where(table, cfg.beta * log_eta, -np.inf)
    top = b.max(axis=1, keepdims=True)
    return np.where(table, np.exp(b - np.where(np.isfinite(top), top, 0.0)), 0.0)


def _tau0(grid: RouteGrid, cfg: ACOConfig) -> float:
    """The initial trail: ``cfg.tau0``, or automatically the size of one colony's deposit on an edge
    (with tau0 = 1 the first iteration's walks swamp it and the colony stagnates: docs/algorithm.md)."""
    return float(cfg.tau0) if cfg.tau0 > 0 else cfg.ants * cfg.q / grid.spec.cell


def _initial_tau(grid: RouteGrid, cells: np.ndarray, inv: np.ndarray, cfg: ACOConfig,
                 tau_init: Pheromone | None) -> np.ndarray:
    """The starting pheromone ``(n, 8)`` on the colony's ``cells`` (``inv``: flat index -> compact, -1
    off them): tau0, and ``tau_init``'s values on the cells it shares with them."""
    tau = np.full((len(cells), 8), _tau0(grid, cfg))
    if tau_init is None:
        return tau
    if not isinstance(tau_init, Pheromone) or tuple(tau_init.shape) != grid.blocked.shape \
            or tau_init.values.shape != (len(tau_init.cells), 8) or not np.all(tau_init.values > 0):
        got = f"{tau_init.values.shape} values on a {tau_init.shape} grid" if isinstance(tau_init, Pheromone) \
            else type(tau_init).__name__
        raise InputError(f"tau_init needs a Pheromone of positive values on the {grid.blocked.shape[0]} x "
                         f"{grid.blocked.shape[1]} grid, got {got}")
    idx = inv[tau_init.cells]
    ok = idx >= 0
    tau[idx[ok]] = tau_init.values[ok]
    return tau


def trail_tau(grid: RouteGrid, cells: np.ndarray, cfg: ACOConfig, boost: float = 10.0) -> Pheromone:
    """A starting pheromone with a trail along a path of 8-connected cells ``(P, 2)``: the
    automatic tau0 on the path's cells, ``(1 + boost)`` times that on the path's moves (both ways),
    tau0 on every other free cell (:func:`aco_route`'s default). With eq 1's tau^alpha the
    colony's ants take the trail's moves about ``(1 + boost)^alpha`` times as often as the others
    and still explore around it."""
    ny, nx = grid.blocked.shape
    cells = np.asarray(cells, int).reshape(-1, 2)
    flat = np.unique(cells[:, 0] * nx + cells[:, 1])
    tau = np.full((len(flat), 8), _tau0(grid, cfg))
    if len(cells) > 1:
        d = np.diff(cells, axis=0)
        unit = np.abs(d).max(axis=1) == 1
        a, d = cells[:-1][unit], d[unit]
        k, back = move_index(d[:, 0], d[:, 1]), move_index(-d[:, 0], -d[:, 1])
        b = a + d
        ia = np.searchsorted(flat, a[:, 0] * nx + a[:, 1])
        ib = np.searchsorted(flat, b[:, 0] * nx + b[:, 1])
        tau[ia, k] *= 1.0 + boost
        tau[ib, back] *= 1.0 + boost
    return Pheromone((ny, nx), flat, tau)


def _best_route(grid: RouteGrid, move_costs: np.ndarray, cand: np.ndarray, cand_len: np.ndarray,
                cand_cost: np.ndarray, per_iteration: int) -> tuple[float, int, np.ndarray | None]:
    """The route from the colony's candidate walks: the best distinct walks, each improved by local
    search (:func:`taut_path`); the cheapest result's (cost, 1-based iteration, path ``(P, 2)``),
    path None when no ant arrived."""
    nx = grid.blocked.shape[1]
    pool: list[tuple[float, int, np.ndarray]] = []   # the best distinct walks: (cost, iteration, path)
    pool_size = 8
    for c in np.argsort(cand_cost, kind="stable"):
        if not math.isfinite(cand_cost[c]) or len(pool) >= pool_size:
            break
        cells = cand[c, : cand_len[c]].astype(np.int64)
        path = np.stack([cells // nx, cells % nx], -1)
        _pool_add(pool, grid.path_cost(path), path, int(c // per_iteration) + 1, pool_size)
    if not pool:
        return math.inf, 0, None
    best = min(((grid.path_cost(t), it, t) for _, it, p in pool for t in [taut_path(p, grid, move_costs)]),
               key=lambda x: (x[0], x[1]))
    return float(best[0]), int(best[1]), best[2]


def _pool_add(pool: list, cost: float, path: np.ndarray, it: int, size: int) -> None:
    for C, _, p in pool:
        if abs(C - cost) < 1e-9 and len(p) == len(path) and np.array_equal(p, path):
            return
    pool.append((cost, it, path))
    pool.sort(key=lambda x: (x[0], x[1]))
    del pool[size:]


@kernel
def _colony(tau: np.ndarray, eta_b: np.ndarray, mc: np.ndarray, mc_dense: np.ndarray, legal: np.ndarray,
            inv: np.ndarray, compact: bool, offset: np.ndarray, nx: int, s: int, g: int, n_ants: int, max_steps: int,
            seeds: np.ndarray, alpha: float, rho: float, q: float, cell_m: float, per_edge: bool, straggler: float,
            mmas: bool, mmas_ratio: float, stack: np.ndarray, moves: np.ndarray, cand: np.ndarray,
            cand_len: np.ndarray, cand_cost: np.ndarray, curve: np.ndarray, it_best: np.ndarray,
            arrived_count: np.ndarray, meter: np.ndarray) -> float:
    """All iterations of the colony (eqs 1-3) on the pheromone ``tau (n, 8)`` of the colony's
    cells (updated in place, up to the returned scale: the trail is ``scale * tau``). ``mc``,
    ``legal``: the cells' move costs and allowed moves (bits); ``inv (ny * nx,)``: each flat grid
    index's compact cell (-1 off them; ``compact`` False: the cells are all the grid's, ``inv`` the
    identity, and the walk skips reading it); ``offset (8,)``: move k goes from flat index i to
    i + offset[k]; ``mc_dense (ny * nx, 8)``: the grid's move costs. The ants walk in flat indices
    (``s``, ``g``, the walks), the trail is read and laid on the compact cells.

    Each iteration's ``R = len(cand) / len(seeds)`` cheapest arrived walks, loops removed,
    go to ``cand`` (cells), ``cand_len`` and ``cand_cost`` (RouteGrid.path_cost [cells]);
    ``curve``, ``it_best`` and ``arrived_count`` per iteration as in ACOResult.

    ``tau_true = scale * tau``: evaporation is one multiplication of the scale, and eq 1's
    weights ``tau^alpha eta^beta`` change only on the edges a deposit touched (the common
    factor ``scale^alpha`` cancels in the draw); tau is rescaled before it could overflow,
    and under MAX-MIN every iteration (its bounds clip the true trail).
    """
    depth, seen, visits, last, walk_cost, to_goal, w, taken, state = _colony_setup(
        tau, eta_b, alpha, legal, inv, offset, g, n_ants, max_steps, nx, len(mc_dense))
    scale, best = 1.0, np.inf
    for it in range(len(seeds)):
        first = _walk_ants(w, eta_b, legal, inv, compact, offset, s, g, 0, n_ants, max_steps, straggler, to_goal,
                           seeds[it], stack, moves, depth, seen, visits, taken, state)
        scale, best = _colony_update(it, _arrivals(taken, state, first, straggler), tau, w, eta_b, alpha, mc,
                                     mc_dense, inv, compact, nx, rho, q, cell_m, per_edge, mmas, mmas_ratio, stack,
                                     moves, depth, last, walk_cost, cand, cand_len, cand_cost, curve, it_best,
                                     arrived_count, meter, scale, best)
    return scale


def _colony_parts(parts: int, tau: np.ndarray, eta_b: np.ndarray, mc: np.ndarray, mc_dense: np.ndarray,
                  legal: np.ndarray, inv: np.ndarray, compact: bool, offset: np.ndarray, nx: int, s: int, g: int,
                  n_ants: int, max_steps: int, seeds: np.ndarray, alpha: float, rho: float, q: float, cell_m: float,
                  per_edge: bool, straggler: float, mmas: bool, mmas_ratio: float, stack: np.ndarray,
                  moves: np.ndarray, cand: np.ndarray, cand_len: np.ndarray, cand_cost: np.ndarray,
                  curve: np.ndarray, it_best: np.ndarray, arrived_count: np.ndarray, meter: np.ndarray) -> float:
    """:func:`_colony` with each iteration's ants walked in ``parts`` ranges at once, one thread
    each (the walk holds no GIL): the same arrivals, so the same routes, curves and trail bit for
    bit (:func:`_walk_ants`). The ant moves counted into ``meter`` are those walked, a few more
    than :func:`_colony` counts (ants left where they are later), so a metered replan walks in
    one range (:func:`aco_route`)."""
    depth, seen0, visits0, last, walk_cost, to_goal, w, taken, state = _colony_setup(
        tau, eta_b, alpha, legal, inv, offset, g, n_ants, max_steps, nx, len(mc_dense))
    seen = [seen0] + [np.zeros_like(seen0) for _ in range(parts - 1)]
    visits = [visits0] + [np.empty_like(visits0) for _ in range(parts - 1)]
    cut = [n_ants * j // parts for j in range(parts + 1)]
    firsts = [-1] * parts
    scale, best = 1.0, np.inf
    for it in range(len(seeds)):
        def walk(j: int, it: int = it) -> None:
            firsts[j] = _walk_ants(w, eta_b, legal, inv, compact, offset, s, g, cut[j], cut[j + 1], max_steps,
                                   straggler, to_goal, seeds[it], stack, moves, depth, seen[j], visits[j], taken,
                                   state)
        in_threads(walk, parts)
        first = min((f for f in firsts if f >= 0), default=-1)
        scale, best = _colony_update(it, _arrivals(taken, state, first, straggler), tau, w, eta_b, alpha, mc,
                                     mc_dense, inv, compact, nx, rho, q, cell_m, per_edge, mmas, mmas_ratio,
                                     stack, moves, depth, last, walk_cost, cand, cand_len, cand_cost, curve,
                                     it_best, arrived_count, meter, scale, best)
    return scale


@kernel
def _colony_setup(tau: np.ndarray, eta_b: np.ndarray, alpha: float, legal: np.ndarray, inv: np.ndarray,
                  offset: np.ndarray, g: int, n_ants: int, max_steps: int, nx: int, n_flat: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                             np.ndarray, np.ndarray]:
    """The colony's working arrays: each ant's depth, the visited marks (padded: :func:`_walk_ants`)
    and the list to clear them, loop removal's table, the walks' costs, the fewest moves to g, eq
    1's weights, and each ant's steps and end state."""
    n_cells = tau.shape[0]
    depth = np.zeros(n_ants, np.int64)
    pad = nx + 1
    seen = np.zeros(len(inv) + 2 * pad, np.uint8)   # 1 on the cells the walking ant has visited
    visits = np.empty(max_steps + 2, np.int64)       # those cells, to clear them after its walk
    last = np.full(n_flat, -1, np.int64)
    walk_cost = np.zeros(n_ants)
    to_goal = _moves_to_goal(legal, inv, offset, g, n_cells, max_steps + 1)
    w = np.empty((n_cells, 8))
    _weights(tau, eta_b, alpha, w)
    taken = np.zeros(n_ants, np.int64)     # steps walked (forward or back)
    state = np.zeros(n_ants, np.int64)     # 1 arrived, 2 dead, 3 too far to arrive in time / out of steps
    return depth, seen, visits, last, walk_cost, to_goal, w, taken, state


@kernel
def _colony_update(it: int, arrived: np.ndarray, tau: np.ndarray, w: np.ndarray, eta_b: np.ndarray, alpha: float,
                   mc: np.ndarray, mc_dense: np.ndarray, inv: np.ndarray, compact: bool, nx: int, rho: float, q: float,
                   cell_m: float, per_edge: bool, mmas: bool, mmas_ratio: float, stack: np.ndarray,
                   moves: np.ndarray, depth: np.ndarray, last: np.ndarray, walk_cost: np.ndarray, cand: np.ndarray,
                   cand_len: np.ndarray, cand_cost: np.ndarray, curve: np.ndarray, it_best: np.ndarray,
                   arrived_count: np.ndarray, meter: np.ndarray, scale: float, best: float) -> tuple[float, float]:
    """The rest of iteration ``it`` after its walks (``arrived``): evaporation and deposit (eq 3),
    its cheapest walks to ``cand``, MAX-MIN bounds, the weights again; returns the trail's scale
    and the best cost so far."""
    n_cells = tau.shape[0]
    n_ants = len(arrived)
    R = len(cand) // len(curve)
    n_arr = 0
    for a in range(n_ants):
        n_arr += arrived[a]
        meter[1] += depth[a]    # the ant moves of this iteration (planning/replan.py's work meter)
    arrived_count[it] = n_arr
    # pheromone: evaporation, then the deposit of every arrived ant (eq 3)
    scale *= 1.0 - rho
    full = scale < 1e-6 or mmas
    if full:
        for i in range(n_cells):
            for k in range(8):
                tau[i, k] *= scale
        scale = 1.0
    _deposit(tau, w, eta_b, alpha, mc, inv, compact, stack, moves, depth, arrived, q / scale, cell_m, per_edge, walk_cost)
    best = _keep_cheapest(it, R, arrived, stack, depth, walk_cost, mc_dense, nx, last, cand, cand_len, cand_cost, it_best,
                          best)
    if full:
        if mmas and best < np.inf:
            tmax = q / (rho * max(best * cell_m, 1e-9)) if rho > 0 else q
            tmin = tmax / mmas_ratio
            for i in range(n_cells):
                for k in range(8):
                    tau[i, k] = min(max(tau[i, k], tmin), tmax)
        for i in range(n_cells):
            for k in range(8):
                tau[i, k] = max(tau[i, k], 1e-300)
        _weights(tau, eta_b, alpha, w)
    curve[it] = best
    return scale, best


@kernel
def _keep_cheapest(it: int, R: int, arrived: np.ndarray, stack: np.ndarray, depth: np.ndarray, walk_cost: np.ndarray,
                   mc_dense: np.ndarray, nx: int, last: np.ndarray, cand: np.ndarray, cand_len: np.ndarray,
                   cand_cost: np.ndarray, it_best: np.ndarray, best: float) -> float:
    """Iteration ``it``'s ``R`` cheapest arrived walks (the first on a tie; taken off ``arrived``), loops
    removed, into rows ``it * R ..`` of ``cand`` with their lengths and costs [cells]; ``it_best[it]``
    their least cost; returns the best cost so far (``best`` or less)."""
    n_ants = len(arrived)
    for r in range(R):
        j = -1
        for a in range(n_ants):
            if arrived[a] and (j < 0 or walk_cost[a] < walk_cost[j]):
                j = a
        if j < 0:
            break
        arrived[j] = False
        path = _remove_loops_flat(stack[j, :depth[j]].astype(np.int64), mc_dense, nx, last)
        c = 0.0
        for i in range(1, len(path)):
            a0, b0 = path[i - 1], path[i]
            c += mc_dense[a0, _MOVE_TABLE[b0 // nx - a0 // nx + 1, b0 % nx - a0 % nx + 1]]
        m = it * R + r
        cand[m, :len(path)] = path
        cand_len[m] = len(path)
        cand_cost[m] = c
        it_best[it] = min(it_best[it], c)
        best = min(best, c)
    return best


@kernel
def _moves_to_goal(legal: np.ndarray, inv: np.ndarray, offset: np.ndarray, g: int, n: int,
                   unreachable: int) -> np.ndarray:
    """Fewest legal moves from each of the ``n`` compact cells to the flat cell g (breadth-first;
    moves are symmetric), ``unreachable`` where none; ``inv``, ``offset`` as in :func:`_colony`."""
    dist = np.full(n, unreachable, np.int32)
    queue = np.empty(n, np.int64)
    dist[inv[g]] = 0
    queue[0] = g
    head, tail = 0, 1
    while head < tail:
        c = queue[head]
        head += 1
        dc = dist[inv[c]]
        m = legal[inv[c]]
        for k in range(8):
            if (m >> k) & 1:
                j = c + offset[k]
                if dist[inv[j]] == unreachable:
                    dist[inv[j]] = dc + 1
                    queue[tail] = j
                    tail += 1
    return dist


@kernel
def _weights(tau: np.ndarray, eta_b: np.ndarray, alpha: float, out: np.ndarray) -> None:
    """``out = min(tau^alpha * eta^beta, W_MAX)`` (0 for illegal moves)."""
    n, m = tau.shape
    for i in range(n):
        for k in range(m):
            e = eta_b[i, k]
            if e == 0.0:
                out[i, k] = 0.0
            elif alpha == 2.0:
                out[i, k] = min(tau[i, k] * tau[i, k] * e, W_MAX)
            elif alpha == 1.0:
                out[i, k] = min(tau[i, k] * e, W_MAX)
            else:
                out[i, k] = min(tau[i, k] ** alpha * e, W_MAX)


@kernel
def _walk_ants(w: np.ndarray, eta_b: np.ndarray, legal: np.ndarray, inv: np.ndarray, compact: bool,
               offset: np.ndarray, s: int, g: int, a0: int, a1: int, max_steps: int, straggler: float,
               to_goal: np.ndarray, seed: int, stack: np.ndarray, moves: np.ndarray, depth: np.ndarray,
               seen: np.ndarray, visits: np.ndarray, taken: np.ndarray, state: np.ndarray) -> int:
    """Walk the ants ``a0 .. a1 - 1`` of one iteration from s towards g (eq 1); returns the fewest
    steps of their arrivals (-1: none arrived). :func:`_arrivals` then says which arrived in time.

    Of the n compact cells: ``w (n, 8)``, the move weights, 0 where a move is not allowed;
    ``eta_b (n, 8)``, their heuristic part; ``legal (n,)``, bit k set where move k is allowed.
    ``inv (ny * nx,)``: a flat grid index's compact cell; ``offset (8,)``: move k goes from flat
    index i to i + offset[k]. The ants walk in flat indices (``s``, ``g``, ``stack``). ``seen (ny * nx + 2
    pad,)``: 1 on the flat cells the walking ant has visited, 0 elsewhere (so on return), read at
    ``cell + pad`` with ``pad = (len(seen) - ny * nx) >> 1`` (an illegal move off the raster reads
    the padding); ``visits (max_steps + 2,)``: room for one ant's visited cells, to clear them.

    The iteration stops when ``straggler`` x the steps (forward or back) of its first
    arrival have been walked, and later arrivals are dropped: each ant has its own random
    stream (a splitmix64 sequence from ``seed`` and its number), so its walk does not depend
    on the others, and the ants walk one after another, each to the stop known so far
    (``straggler`` x the fewest steps of an arrival before it); an ant that could no longer
    arrive before that stop (steps so far + its cell's fewest moves to g, ``to_goal (N,)``)
    is left where it is: it could not have counted. That gives the walks of stepping all ants
    together and stopping at the straggler limit.

    Ranges of ants walked apart (:func:`_colony_parts`, one per thread) therefore arrive in time
    exactly as when walked in one range: an ant walked to a later stop than one range would have
    given it (its range saw fewer arrivals) walks the same cells up to that stop, and an arrival
    after it is dropped by :func:`_arrivals`. Only ``depth`` and ``taken`` of the ants that do not
    arrive in time can differ (they walked further).
    ``taken (n_ants,)``, ``state (n_ants,)``: each ant's steps (forward or back) and how its walk
    ended (1 arrived, 2 dead, 3 too far to arrive in time or out of steps), written for a0 .. a1 - 1.
    ``seen`` and ``visits`` are the walking thread's own.
    """
    pad = (len(seen) - len(inv)) >> 1
    golden = np.uint64(0x9E3779B97F4A7C15)
    m1 = np.uint64(0xBF58476D1CE4E5B9)
    m2 = np.uint64(0x94D049BB133111EB)
    s30, s27, s31, s11 = np.uint64(30), np.uint64(27), np.uint64(31), np.uint64(11)
    first = -1
    bound = max_steps                      # the last step an arrival may take (known once one arrived)
    cum = np.empty(8)
    for a in range(a0, a1):
        st = np.uint64(seed) ^ (np.uint64(a + 1) * m2)
        p = s
        c = inv[p] if compact else p
        seen[p + pad] = 1
        visits[0] = p + pad
        nv = 1
        stack[a, 0] = s
        d = 1
        t = 0
        state[a] = 3
        while t < bound:
            if t + to_goal[c] > bound:    # hopeless: cannot arrive before the stop
                break
            t += 1
            total = 0.0
            for k in range(8):
                total += w[c, k] * (1 - seen[p + offset[k] + pad])   # 0 if visited: a product, no branch
                cum[k] = total
            if not total > 0.0:       # (the weights are finite, <= W_MAX: so is their sum)
                total = _weightless_draw(legal[c], eta_b, c, seen, p, pad, offset, cum)
                if not total > 0.0:      # dead end: step back; the dead cell stays visited
                    d -= 1
                    if d <= 0:
                        state[a] = 2
                        break
                    p = stack[a, d - 1]
                    c = inv[p] if compact else p
                    continue
            # the ant's next uniform (splitmix64), then the roulette wheel on the cumulative weights
            st += golden
            z = st
            z = (z ^ (z >> s30)) * m1
            z = (z ^ (z >> s27)) * m2
            z = z ^ (z >> s31)
            u = float(z >> s11) * (1.0 / 9007199254740992.0) * total
            pick = 0
            for k in range(8):
                pick += cum[k] <= u
            if pick == 8:      # u rounded up to the total: the last move with weight
                pick = 7
                while pick > 0 and cum[pick] == cum[pick - 1]:
                    pick -= 1
            p += offset[pick]
            c = inv[p] if compact else p
            seen[p + pad] = 1
            visits[nv] = p + pad
            nv += 1
            stack[a, d] = p
            moves[a, d] = pick
            d += 1
            if p == g:
                state[a] = 1
                if first < 0 or t < first:
                    first = t
                    bound = min(max_steps, int(math.ceil(straggler * first)))
                break
        depth[a] = d
        taken[a] = t
        for i in range(nv):
            seen[visits[i]] = 0
    return first


@kernel
def _weightless_draw(m: int, eta_b: np.ndarray, c: int, seen: np.ndarray, p: int, pad: int, offset: np.ndarray,
                     cum: np.ndarray) -> float:
    """The cumulative weights ``cum (8,)`` of an ant's draw at flat cell ``p`` (compact cell ``c``, allowed
    moves ``m``) where no move has weight: a dead end, or every trail here at its floor (tau^alpha
    underflowed: the heuristic ``eta_b`` alone); an allowed unvisited move left without weight at all:
    uniformly. Returns their total, 0 at a dead end (no allowed unvisited move)."""
    total = 0.0
    for rep in range(2):
        total = 0.0
        for k in range(8):
            x = 0.0
            if (m >> k) & 1 and not seen[p + offset[k] + pad]:
                x = 1.0 if rep == 1 else eta_b[c, k]
            total += x
            cum[k] = total
        if total > 0.0:
            break
    return total


@kernel
def _arrivals(taken: np.ndarray, state: np.ndarray, first: int, straggler: float) -> np.ndarray:
    """Which ants arrived in time: within ``straggler`` x the iteration's fewest steps ``first``."""
    arrived = np.zeros(len(taken), np.bool_)
    for a in range(len(taken)):
        arrived[a] = state[a] == 1 and taken[a] - 1 < straggler * first
    return arrived


@kernel
def _deposit(tau: np.ndarray, w: np.ndarray, eta_b: np.ndarray, alpha: float, mc: np.ndarray, inv: np.ndarray,
             compact: bool, stack: np.ndarray,
             moves: np.ndarray, depth: np.ndarray, arrived: np.ndarray, q: float, cell_m: float, per_edge: bool,
             walk_cost: np.ndarray) -> None:
    """eq 3: every arrived ant's deposit on its edges, ``Q / c_ij`` (ant-quantity) or ``Q / L_k``
    (ant-cycle), costs in metres, and the new weights ``w = tau^alpha eta^beta`` of those edges;
    ``walk_cost[a]``: the cost of ant a's walk [cells]."""
    for a in range(len(arrived)):
        if not arrived[a]:
            continue
        total = 0.0
        if per_edge:         # one pass: the walk's cost and the deposit on its edges
            for i in range(1, depth[a]):
                src, k = (inv[stack[a, i - 1]] if compact else stack[a, i - 1]), moves[a, i]
                c = mc[src, k]
                total += c
                t = tau[src, k] + q / (c * cell_m)
                tau[src, k] = t
                w[src, k] = min((t * t if alpha == 2.0 else t ** alpha) * eta_b[src, k], W_MAX)
        else:
            for i in range(1, depth[a]):
                total += mc[(inv[stack[a, i - 1]] if compact else stack[a, i - 1]), moves[a, i]]
            d = q / (total * cell_m)
            for i in range(1, depth[a]):
                src, k = (inv[stack[a, i - 1]] if compact else stack[a, i - 1]), moves[a, i]
                t = tau[src, k] + d
                tau[src, k] = t
                w[src, k] = min((t * t if alpha == 2.0 else t ** alpha) * eta_b[src, k], W_MAX)
        walk_cost[a] = total
