"""A* on the route grid's costmap (octile heuristic, the same move rules and costs as the ant colony).

The optimal baseline: the test oracle for ACO and a selectable global planner
(``planner.global_planner = "astar"``). It minimises the sum of
:meth:`RouteGrid.move_costs` (each move's length times 1 + the mean cost of its
two cells); the octile distance stays admissible because no move costs less
than its length. Without costs that is the shortest path.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from sumo_acodwa.errors import NoPathError
from sumo_acodwa.jit import kernel
from sumo_acodwa.planning.route_grid import MOVES, RouteGrid

_SQRT2 = math.sqrt(2.0)


def octile(a: tuple[int, int], b: tuple[int, int]) -> float:
    """Octile distance between cells [cells]: the exact 8-connected distance on an empty grid."""
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return (dr + dc) + (_SQRT2 - 2.0) * min(dr, dc)


def _unreachable(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int], why: str) -> NoPathError:
    return NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)), why)


def astar(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int]) -> tuple[np.ndarray, float]:
    """Cheapest 8-connected path without corner cutting under :meth:`RouteGrid.move_costs`.

    Returns the path ``(N, 2)`` of (row, col) cells from start to goal and its
    cost in cells (its length when the grid has no costs). Raises
    :class:`NoPathError` when the goal is unreachable.
    """
    start = (int(start[0]), int(start[1]))
    goal = (int(goal[0]), int(goal[1]))
    for name, cell in (("start", start), ("goal", goal)):
        if not grid.is_free(cell):
            raise _unreachable(grid, start, goal, f"the {name} cell {cell} is blocked")
    ny, nx = grid.blocked.shape
    mc = grid.move_costs().reshape(-1, 8)
    moves = [(int(dr) * nx + int(dc), int(dr), int(dc)) for dr, dc in MOVES]
    gr, gcol = goal
    s, t = start[0] * nx + start[1], goal[0] * nx + goal[1]
    g = [math.inf] * (ny * nx)
    parent = [-1] * (ny * nx)
    closed = bytearray(ny * nx)
    g[s] = 0.0
    heap = [(octile(start, goal), 0.0, s)]   # (f, g, cell): row-major cell order breaks ties as (row, col)
    while heap:
        _, gc, cur = heapq.heappop(heap)
        if closed[cur]:
            continue
        if cur == t:
            path = [cur]
            while path[-1] != s:
                path.append(parent[path[-1]])
            cells = np.asarray(path[::-1], int)
            return np.stack([cells // nx, cells % nx], -1), gc
        closed[cur] = 1
        r, c = divmod(cur, nx)
        for (off, dr, dc), step in zip(moves, mc[cur].tolist()):
            if step == math.inf:
                continue
            nb = cur + off
            ng = gc + step
            if ng < g[nb] - 1e-12:
                g[nb] = ng
                parent[nb] = cur
                hr, hc = abs(r + dr - gr), abs(c + dc - gcol)
                heapq.heappush(heap, (ng + ((hr + hc) + (_SQRT2 - 2.0) * min(hr, hc)), ng, nb))
    raise _unreachable(grid, start, goal, "the goal is not reachable on the inflated raster")


def reachable(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int]) -> bool:
    """Whether any legal path joins start and goal.

    Exact by a 4-connected flood fill of the free cells from the start: a diagonal move is legal
    only when both cells beside it are free (no corner cutting), so it can always be replaced by
    two axis moves through free cells -- the 8-connected moves without corner cutting join
    exactly the cells that axis moves join.
    """
    if not (grid.is_free(start) and grid.is_free(goal)):
        return False
    ny, nx = grid.blocked.shape
    return bool(_joined4(np.ascontiguousarray(grid.blocked).reshape(-1), ny, nx, int(start[0]) * nx + int(start[1]),
                         int(goal[0]) * nx + int(goal[1])))


@kernel
def _joined4(blocked: np.ndarray, ny: int, nx: int, s: int, g: int) -> bool:
    """Whether the free cell ``g`` is 4-connected to the free cell ``s`` (flat indices): a flood fill
    from ``s`` that stops when it reaches ``g``."""
    seen = np.zeros(ny * nx, np.uint8)
    queue = np.empty(ny * nx, np.int64)
    queue[0], seen[s], head, tail = s, 1, 0, 1
    while head < tail:
        cur = queue[head]
        head += 1
        if cur == g:
            return True
        r, c = cur // nx, cur % nx
        for nb, ok in ((cur - nx, r > 0), (cur + nx, r < ny - 1), (cur - 1, c > 0), (cur + 1, c < nx - 1)):
            if ok and not seen[nb] and not blocked[nb]:
                seen[nb] = 1
                queue[tail] = nb
                tail += 1
    return False
