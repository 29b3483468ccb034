"""A* and the ant colony on the graded costmap, and the path tools that must never make a path dearer."""

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from sumo_acodwa.config import ACOConfig
from sumo_acodwa.errors import InputError, NoPathError
from sumo_acodwa.planning.aco import COMPACT_BELOW, Pheromone, aco_route
from sumo_acodwa.planning.astar import astar, reachable
from sumo_acodwa.planning.clearance_field import capped_edt
from sumo_acodwa.planning.paths import path_length_cells, remove_loops, taut_path
from sumo_acodwa.planning.route_grid import MOVES, RouteGrid


def two_gaps(wide_rows: slice, gap_cost: float = 2.0) -> RouteGrid:
    """41 x 41: a wall across columns 19-21 with a one-cell gap at row 20 whose cells cost
    ``gap_cost``, and a free five-row gap at ``wide_rows``; start (20, 2), goal (20, 38)."""
    b = np.zeros((41, 41), bool)
    b[:, 19:22] = True
    b[20, 19:22] = False
    b[wide_rows, 19:22] = False
    cost = np.zeros(b.shape)
    cost[20, 19:22] = gap_cost
    return RouteGrid.from_array(b, cost=cost)


def through_narrow(path: np.ndarray) -> bool:
    return (20, 20) in {tuple(p) for p in path}


def assert_legal(path, grid, s, g):
    assert tuple(path[0]) == tuple(s) and tuple(path[-1]) == tuple(g)
    t = grid.neighbour_table()
    moves = [tuple(m) for m in MOVES]
    for a, b in zip(path[:-1], path[1:]):
        assert t[a[0], a[1], moves.index(tuple(b - a))]


# the straight line through the narrow gap: 36 cells, + 6 for its three costed cells (42);
# the wide gap at rows 23-27: about 38.5 free; at rows 0-4: about 49.3 free
@pytest.mark.parametrize("rows, narrow", [(slice(23, 28), False), (slice(0, 5), True)])
def test_narrow_costed_gap_against_a_wide_detour(rows, narrow):
    grid = two_gaps(rows)
    s, g = (20, 2), (20, 38)
    path, cost = astar(grid, s, g)
    assert through_narrow(path) == narrow
    assert cost == pytest.approx(grid.path_cost(path))
    assert (cost == pytest.approx(36 + 6)) == narrow
    for seed in range(3):
        r = aco_route(grid, s, g, ACOConfig(), np.random.default_rng(seed))
        assert_legal(r.path, grid, s, g)
        assert through_narrow(r.path) == narrow, seed
        assert r.cost_cells == pytest.approx(grid.path_cost(r.path))
        assert r.length_cells == pytest.approx(path_length_cells(r.path))
        assert cost - 1e-9 <= r.cost_cells <= 1.05 * cost
        assert np.all(np.diff(r.best_per_iteration[np.isfinite(r.best_per_iteration)]) <= 1e-9)


def test_without_the_gap_cost_both_take_the_short_way():
    grid = two_gaps(slice(23, 28), gap_cost=0.0)
    path, L = astar(grid, (20, 2), (20, 38))
    assert through_narrow(path) and L == pytest.approx(36.0)
    r = aco_route(grid, (20, 2), (20, 38), ACOConfig(), np.random.default_rng(0))
    assert through_narrow(r.path) and r.length_cells == pytest.approx(36.0)


def random_costed(seed: int, shape=(25, 35)) -> RouteGrid:
    rng = np.random.default_rng(seed)
    b = rng.random(shape) < rng.uniform(0.05, 0.3)
    cost = np.where(rng.random(shape) < 0.5, rng.exponential(2.0, shape), 0.0)
    return RouteGrid.from_array(b, cost=cost)


def dijkstra_cost(grid: RouteGrid, s, g) -> float:
    ny, nx = grid.blocked.shape
    mc = grid.move_costs().reshape(-1, 8)
    src, k = np.nonzero(np.isfinite(mc))
    dst = src + MOVES[k, 0] * nx + MOVES[k, 1]
    m = csr_matrix((mc[src, k], (src, dst)), shape=(ny * nx, ny * nx))
    return float(dijkstra(m, indices=s[0] * nx + s[1])[g[0] * nx + g[1]])


def test_astar_is_the_cheapest_path_and_aco_no_cheaper():
    checked, ratios = 0, []
    for seed in range(40):
        grid = random_costed(seed)
        free = np.argwhere(~grid.blocked)
        s, g = tuple(free[0]), tuple(free[-1])
        best = dijkstra_cost(grid, s, g)
        assert reachable(grid, s, g) == math.isfinite(best)
        if not math.isfinite(best):
            with pytest.raises(NoPathError):
                astar(grid, s, g)
            continue
        path, cost = astar(grid, s, g)
        assert_legal(path, grid, s, g)
        assert cost == pytest.approx(best) and grid.path_cost(path) == pytest.approx(best)
        if checked < 6:
            r = aco_route(grid, s, g, ACOConfig(iterations=30, ants=40), np.random.default_rng(seed))
            assert_legal(r.path, grid, s, g)
            assert r.cost_cells == pytest.approx(grid.path_cost(r.path)) and r.cost_cells >= best - 1e-9
            ratios.append(r.cost_cells / best)
        checked += 1
    assert checked >= 20
    # rough random costs (half the cells, exponential with mean 2): a small colony (K=30, M=40)
    # measured 1.04-1.31x, median 1.09x; the Table 2 colony median 1.08x
    assert np.median(ratios) <= 1.15 and max(ratios) <= 1.4


def test_reachable_is_exact_without_corner_cutting():
    # joined only through a diagonal whose side cells are blocked: not reachable
    b = np.array([[0, 1], [1, 0]], bool)
    assert not reachable(RouteGrid.from_array(b), (0, 0), (1, 1))
    for seed in range(60):
        rng = np.random.default_rng(seed)
        b = rng.random((12, 15)) < 0.45
        grid = RouteGrid.from_array(b)
        free = np.argwhere(~b)
        for s, g in zip(free[::7], free[3::5]):
            assert reachable(grid, tuple(s), tuple(g)) == math.isfinite(dijkstra_cost(grid, tuple(s), tuple(g)))
    assert not reachable(RouteGrid.from_array(np.array([[1, 0]], bool)), (0, 0), (0, 1))


def random_walk(grid: RouteGrid, rng, n: int) -> np.ndarray:
    t = grid.neighbour_table()
    free = np.argwhere(~grid.blocked)
    p = [tuple(free[rng.integers(len(free))])]
    for _ in range(n):
        ks = np.flatnonzero(t[p[-1]])
        if not len(ks):
            break
        k = rng.choice(ks)
        p.append((p[-1][0] + int(MOVES[k, 0]), p[-1][1] + int(MOVES[k, 1])))
    return np.array(p)


def test_path_tools_never_make_a_path_dearer():
    rng = np.random.default_rng(7)
    shortened = 0
    for seed in range(200):
        grid = random_costed(seed, (15, 20))
        p = random_walk(grid, rng, int(rng.integers(2, 120)))
        c0 = grid.path_cost(p)
        for fn in (remove_loops, taut_path, lambda q, g: taut_path(remove_loops(q, g), g)):
            q = fn(p, grid)
            assert tuple(q[0]) == tuple(p[0]) and tuple(q[-1]) == tuple(p[-1])
            assert_legal(q, grid, p[0], p[-1])
            assert grid.path_cost(q) <= c0 + 1e-9
            shortened += grid.path_cost(q) < c0 - 1e-9
    assert shortened > 100   # they do shortcut


def test_a_shortcut_through_costed_cells_is_not_taken():
    # two axis moves around a corner through a free cell against one diagonal between costly cells
    b = np.zeros((3, 3), bool)
    cost = np.zeros((3, 3))
    cost[0, 0] = cost[1, 1] = 5.0
    grid = RouteGrid.from_array(b, cost=cost)
    p = np.array([(0, 0), (0, 1), (1, 1)])
    assert grid.path_cost(p) < grid.path_cost(p[[0, 2]])    # the diagonal is dearer here
    assert np.array_equal(remove_loops(p, grid), p)
    assert np.array_equal(taut_path(p, grid), p)
    flat = RouteGrid.from_array(b)
    assert np.array_equal(remove_loops(p, flat), p[[0, 2]])  # and taken without costs


def old_capped_edt(blocked: np.ndarray, cap_cells: int) -> np.ndarray:
    """The separable brute force capped_edt replaced (commit cbf619d)."""
    ny, nx = blocked.shape
    big = cap_cells + 1
    g = np.empty((ny, nx), np.int32)
    run = np.full(nx, big, np.int32)
    for i in range(ny):
        run = np.where(blocked[i], 0, np.minimum(run + 1, big))
        g[i] = run
    run = np.full(nx, big, np.int32)
    for i in range(ny - 1, -1, -1):
        run = np.where(blocked[i], 0, np.minimum(run + 1, big))
        np.minimum(g[i], run, out=g[i])
    g2 = g.astype(np.float64) ** 2
    d2 = g2.copy()
    for k in range(1, cap_cells + 1):
        if k >= nx:
            break
        kk = float(k * k)
        np.minimum(d2[:, :-k], g2[:, k:] + kk, out=d2[:, :-k])
        np.minimum(d2[:, k:], g2[:, :-k] + kk, out=d2[:, k:])
    return np.minimum(np.sqrt(d2), big)


def test_capped_edt_equals_the_old_brute_force_up_to_the_cap():
    rng = np.random.default_rng(3)
    for _ in range(40):
        shape = (int(rng.integers(1, 60)), int(rng.integers(1, 80)))
        b = rng.random(shape) < rng.choice([0.0, 0.002, 0.02, 0.2, 1.0])
        cap = int(rng.integers(1, 15))
        old, new = old_capped_edt(b, cap), capped_edt(b, cap)
        within = old <= cap
        assert np.array_equal(within, new <= cap)
        assert np.allclose(new[within], old[within], rtol=0, atol=1e-12)
        assert np.all((new[~within] > cap) & (new[~within] <= cap + 1))


def test_same_seed_same_colony_across_calls_and_processes():
    grid = random_costed(11, (30, 40))
    free = np.argwhere(~grid.blocked)
    s, g = tuple(free[0]), tuple(free[-1])
    cfg = ACOConfig(iterations=15)
    a = aco_route(grid, s, g, cfg, np.random.default_rng(5))
    aco_route(grid, s, g, cfg, np.random.default_rng(6))          # another colony between
    b = aco_route(grid, s, g, cfg, np.random.default_rng(5))
    for x, y in ((a.path, b.path), (a.best_per_iteration, b.best_per_iteration),
                 (a.arrived_per_iteration, b.arrived_per_iteration), (a.tau.values, b.tau.values),
                 (a.tau.cells, b.tau.cells)):
        assert np.array_equal(x, y)
    code = ("import numpy as np, sys; from tests.test_costmap_planners import random_costed; "
            "from sumo_acodwa.config import ACOConfig; from sumo_acodwa.planning.aco import aco_route; "
            "g = random_costed(11, (30, 40)); f = np.argwhere(~g.blocked); "
            "r = aco_route(g, tuple(f[0]), tuple(f[-1]), ACOConfig(iterations=15), np.random.default_rng(5)); "
            "print(r.path.tolist(), repr(r.cost_cells))")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-c", code], cwd=root, env=dict(os.environ, PYTHONPATH=root),
                         capture_output=True, text=True, check=True).stdout.strip()
    assert out == f"{a.path.tolist()} {a.cost_cells!r}"


def test_warm_start_from_a_previous_colony():
    grid = two_gaps(slice(23, 28))
    first = aco_route(grid, (20, 2), (20, 38), ACOConfig(iterations=30), np.random.default_rng(0))
    # a mostly free grid: the trail is held on every cell (on the free cells only below aco.COMPACT_BELOW)
    assert (~grid.blocked).mean() >= COMPACT_BELOW
    assert first.tau.shape == (41, 41) and first.tau.values.shape == (41 * 41, 8)
    assert np.all(first.tau.values > 0) and first.tau.dense().shape == (41, 41, 8)
    # the trail learnt from the start leads from the middle of the left half too
    r = aco_route(grid, (10, 10), (20, 38), ACOConfig(iterations=5), np.random.default_rng(1), tau_init=first.tau)
    assert_legal(r.path, grid, (10, 10), (20, 38))
    with pytest.raises(InputError):
        aco_route(grid, (20, 2), (20, 38), ACOConfig(iterations=1), np.random.default_rng(0), tau_init=np.ones(5))
    with pytest.raises(InputError):   # a trail of another grid
        aco_route(grid, (20, 2), (20, 38), ACOConfig(iterations=1), np.random.default_rng(0),
                  tau_init=Pheromone((40, 41), first.tau.cells, first.tau.values))


def test_kernels_compile_without_a_writable_cache(tmp_path):
    """A read-only install with no user cache directory: the kernels compile in memory, silently."""
    import shutil
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    shutil.copytree(os.path.join(root, "sumo_acodwa"), tmp_path / "sumo_acodwa",
                    ignore=shutil.ignore_patterns("__pycache__"))
    for d in ("", "planning"):   # a file where numba would make its in-tree cache directory
        (tmp_path / "sumo_acodwa" / d / "__pycache__").write_text("")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env.update(PYTHONPATH=str(tmp_path), XDG_CACHE_HOME=str(tmp_path / "sumo_acodwa" / "__init__.py"),
               PYTHONDONTWRITEBYTECODE="1")
    code = ("import numpy as np; from sumo_acodwa.planning import aco, paths, route_grid; "
            "g = route_grid.RouteGrid.from_array(np.zeros((3, 3), bool)); "
            "print(type(aco._colony._cache).__name__, paths.remove_loops(np.array([(0, 0), (0, 1), (1, 1)]), g).tolist())")
    r = subprocess.run([sys.executable, "-c", code], cwd=str(tmp_path), env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split(None, 1) == ["NullCache", "[[0, 0], [1, 1]]\n"]
    assert r.stderr == ""


@pytest.mark.parametrize("opts", [dict(rho=1.0), dict(alpha=20.0, q=1e9), dict(rho=0.0), dict(beta=0.0)])
def test_extreme_colony_parameters_give_legal_paths(opts):
    """Trails that are wiped every iteration (rho = 1: the floor everywhere off the last walks),
    that overflow tau^alpha, that never evaporate, or a colony without the heuristic."""
    grid = random_costed(4, (20, 25))
    free = np.argwhere(~grid.blocked)
    s, g = tuple(free[0]), tuple(free[-1])
    _, best = astar(grid, s, g)
    r = aco_route(grid, s, g, ACOConfig(iterations=8, ants=20, **opts), np.random.default_rng(0))
    assert_legal(r.path, grid, s, g)
    assert r.cost_cells >= best - 1e-9 and np.all(r.arrived_per_iteration >= 1)
