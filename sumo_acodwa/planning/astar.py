"""A* on the route grid (octile heuristic, the same move rules as the ant colony).

The optimal baseline: the test oracle for ACO and a selectable global planner
(``planner.global_planner = "astar"``).
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from sumo_acodwa.errors import NoPathError
from sumo_acodwa.planning.grid import MOVE_LEN, MOVES, RouteGrid

_SQRT2 = math.sqrt(2.0)


def octile(a: tuple[int, int], b: tuple[int, int]) -> float:
    """Octile distance between cells [cells]: the exact 8-connected distance on an empty grid."""
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return (dr + dc) + (_SQRT2 - 2.0) * min(dr, dc)


def astar(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int]) -> tuple[np.ndarray, float]:
    """Shortest 8-connected path without corner cutting.

    Returns the path ``(N, 2)`` of (row, col) cells from start to goal and its
    length in cells. Raises :class:`NoPathError` when the goal is unreachable.
    On a grid with a lane map the path is the cheapest under
    :meth:`RouteGrid.move_costs` (clearance cost and lane term; the octile
    heuristic stays admissible, no move costs less than its length) and the
    second value its cost.
    """
    start = (int(start[0]), int(start[1]))
    goal = (int(goal[0]), int(goal[1]))
    for name, cell in (("start", start), ("goal", goal)):
        if not grid.is_free(cell):
            raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                              f"the {name} cell {cell} is blocked")
    table = grid.neighbour_table()
    mc = grid.move_costs() if grid.lanes is not None else None
    g = {start: 0.0}
    parent: dict[tuple[int, int], tuple[int, int]] = {}
    heap = [(octile(start, goal), 0.0, start)]
    closed = set()
    moves = [(int(dr), int(dc), float(l)) for (dr, dc), l in zip(MOVES, MOVE_LEN)]
    while heap:
        _, gc, cur = heapq.heappop(heap)
        if cur in closed:
            continue
        if cur == goal:
            path = [cur]
            while path[-1] != start:
                path.append(parent[path[-1]])
            return np.asarray(path[::-1], int), gc
        closed.add(cur)
        r, c = cur
        ok = table[r, c]
        for k, (dr, dc, step) in enumerate(moves):
            if not ok[k]:
                continue
            nb = (r + dr, c + dc)
            ng = gc + (step if mc is None else float(mc[r, c, k]))
            if ng < g.get(nb, math.inf) - 1e-12:
                g[nb] = ng
                parent[nb] = cur
                heapq.heappush(heap, (ng + octile(nb, goal), ng, nb))
    raise NoPathError(grid.spec.to_world(np.array(start)), grid.spec.to_world(np.array(goal)),
                      "the goal is not reachable on the inflated raster")


def reachable(grid: RouteGrid, start: tuple[int, int], goal: tuple[int, int]) -> bool:
    """Whether any legal path joins start and goal."""
    try:
        astar(grid, start, goal)
    except NoPathError:
        return False
    return True
