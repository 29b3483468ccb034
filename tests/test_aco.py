"""ACO against the A* optimum on seeded random grids (the known-answer oracle)."""

import functools

import numpy as np
import pytest

from sumo_acodwa.config import ACOConfig
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.astar import astar, octile
from sumo_acodwa.planning.paths import path_length_cells
from sumo_acodwa.planning.route_grid import MOVES, RouteGrid


def _grids(n: int):
    out, seed = [], 100
    while len(out) < n:
        rng = np.random.default_rng(seed)
        seed += 1
        size = 30 if len(out) % 2 == 0 else 60
        b = rng.random((size, size)) < rng.uniform(0.2, 0.3)
        s, g = (0, 0), (size - 1, size - 1)
        b[s] = b[g] = False
        grid = RouteGrid.from_array(b)
        try:
            _, L = astar(grid, s, g)
        except NoPathError:
            continue
        out.append((grid, s, g, L, seed))
    return out


def assert_legal(path: np.ndarray, grid: RouteGrid, s, g):
    assert tuple(path[0]) == tuple(s) and tuple(path[-1]) == tuple(g)
    assert not grid.blocked[path[:, 0], path[:, 1]].any()
    table = grid.neighbour_table()
    moves = [tuple(m) for m in MOVES]
    for a, b in zip(path[:-1], path[1:]):
        assert tuple(b - a) in moves
        assert table[a[0], a[1], moves.index(tuple(b - a))], "illegal move (corner cut)"


GRIDS = _grids(20)


def test_aco_paths_are_valid_and_near_optimal():
    ratios = []
    for grid, s, g, L, seed in GRIDS:
        r = aco_route(grid, s, g, ACOConfig(), np.random.default_rng(seed))
        assert_legal(r.path, grid, s, g)
        assert r.length_cells == pytest.approx(path_length_cells(r.path))
        assert r.length_cells >= L - 1e-9
        assert 1 <= r.best_iteration <= 100
        assert len(r.best_per_iteration) == 100 and np.all(np.diff(r.best_per_iteration[np.isfinite(r.best_per_iteration)]) <= 1e-9)
        ratios.append(r.length_cells / L)
    assert np.median(ratios) <= 1.05
    assert max(ratios) <= 1.15


@pytest.mark.parametrize("opts", [dict(deposit="ant-cycle"), dict(mmas=True, iterations=20),
                                  dict(heuristic="edge-length", iterations=10, ants=20)])
def test_aco_options_give_valid_paths(opts):
    grid, s, g, L, seed = GRIDS[0]
    r = aco_route(grid, s, g, ACOConfig(**opts), np.random.default_rng(1))
    assert_legal(r.path, grid, s, g)
    assert r.length_cells >= L - 1e-9


def test_same_seed_same_route():
    grid, s, g, L, seed = GRIDS[1]
    a = aco_route(grid, s, g, ACOConfig(iterations=10), np.random.default_rng(5))
    b = aco_route(grid, s, g, ACOConfig(iterations=10), np.random.default_rng(5))
    assert np.array_equal(a.path, b.path) and a.best_iteration == b.best_iteration


def test_no_path_names_start_and_goal():
    b = np.zeros((10, 10), bool)
    b[:, 5] = True
    grid = RouteGrid.from_array(b, cell_m=1.0)
    for fn in (lambda: astar(grid, (0, 0), (9, 9)),
               lambda: aco_route(grid, (0, 0), (9, 9), ACOConfig(iterations=2), np.random.default_rng(0))):
        with pytest.raises(NoPathError) as e:
            fn()
        msg = str(e.value)
        assert "start (0.50, 0.50)" in msg and "goal (9.50, 9.50)" in msg


def test_astar_known_answers():
    g = RouteGrid.from_array(np.zeros((5, 8), bool))
    _, L = astar(g, (0, 0), (4, 7))
    assert L == pytest.approx(octile((0, 0), (4, 7)))
    b = np.zeros((5, 5), bool)
    b[1:, 2] = True  # a wall with a gap at row 0: the two moves through it cannot be diagonal
    path, L = astar(RouteGrid.from_array(b), (4, 0), (4, 4))
    assert L == pytest.approx(8 + 2 * np.sqrt(2))
    assert (0, 2) in [tuple(p) for p in path]


def test_trail_tau_lays_the_path_both_ways():
    from sumo_acodwa.planning.aco import trail_tau
    grid, s, g, _, _ = GRIDS[0]
    cells, _ = astar(grid, s, g)
    cfg = ACOConfig()
    trail = trail_tau(grid, cells, cfg, boost=10.0)
    tau, base = trail.dense(), trail.values.min()
    moves = [tuple(m) for m in MOVES]
    for a, b in zip(cells[:-1], cells[1:]):
        assert tau[a[0], a[1], moves.index(tuple(b - a))] == pytest.approx(11.0 * base)
        assert tau[b[0], b[1], moves.index(tuple(a - b))] == pytest.approx(11.0 * base)
    assert (np.isclose(tau, 11.0 * base)).sum() == 2 * (len(cells) - 1)   # nothing else


def test_a_colony_that_finds_nothing_runs_again_on_the_a_star_trail(monkeypatch):
    # the goal is reachable but no ant arrives (as on a 1 km city route): the colony search runs the
    # colony again with a trail along A*'s path, and its route is the colony's, legal
    from sumo_acodwa.planning import planners
    from sumo_acodwa.planning import route as route_mod
    grid, s, g, L, _ = GRIDS[1]
    calls = []
    real = planners.aco_route

    def flaky(grid_, s_, g_, cfg_, rng_, tau_init=None, **kw):
        calls.append(tau_init)
        if len(calls) == 1:
            raise NoPathError(grid_.spec.to_world(np.array(s_)), grid_.spec.to_world(np.array(g_)),
                              "no ant reached the goal in 100 iterations")
        return real(grid_, s_, g_, cfg_, rng_, tau_init=tau_init, **kw)
    monkeypatch.setattr(planners, "aco_route", flaky)
    r = route_mod.plan_route(grid, tuple(grid.spec.to_world(np.array(s))), tuple(grid.spec.to_world(np.array(g))),
                             planners.ColonySearch(ACOConfig()), np.random.default_rng(0))
    assert len(calls) == 2 and calls[0] is None and calls[1] is not None
    assert calls[1].values.max() > calls[1].values.min()   # a trail was laid
    assert r.planner == "aco" and r.length_m <= 1.1 * L * grid.spec.cell
    assert_legal(r.cells, grid, s, g)


def test_the_compact_colony_walks_as_the_full_one(monkeypatch):
    """On the free cells only (a city corridor's mostly blocked box) or on every cell, the same seed
    gives the same walks: the same route, iteration curve and trail on the free cells."""
    from sumo_acodwa.planning import aco
    b = np.ones((40, 60), bool)
    b[5:35, 2:58] = False                # a road in a blocked box: 70 % of the grid blocked
    b[10:30, 20:24] = True               # with an obstacle in it
    b[5:35, 2:58] |= np.random.default_rng(3).random((30, 56)) < 0.15   # and scattered blocked cells
    s, g = (20, 2), (20, 57)
    b[s] = b[g] = False
    grid = RouteGrid.from_array(b)
    out = {}
    for share in (0.0, 1.01):            # never compact / always compact
        monkeypatch.setattr(aco, "COMPACT_BELOW", share)
        out[share] = aco.aco_route(grid, s, g, ACOConfig(iterations=20), np.random.default_rng(4))
    a, c = out[0.0], out[1.01]
    assert len(c.tau.cells) == int((~b).sum()) < len(a.tau.cells) == b.size
    assert np.array_equal(a.path, c.path) and np.array_equal(a.best_per_iteration, c.best_per_iteration)
    assert np.array_equal(a.tau.dense()[~b], c.tau.dense()[~b])


def test_a_trail_beyond_the_weight_cap_still_walks_valid_routes():
    """A warm start whose trail squared overflows a float (1e200 on the moves of a previous route,
    both ways): the weights stop at W_MAX, so from a cell of that route the ants draw among its two
    moves alike; the walks stay legal, reach the goal, and keep mostly to that route."""
    from sumo_acodwa.planning import aco
    grid, s, g, L, seed = GRIDS[0]
    cfg = ACOConfig(iterations=5)
    ref = aco_route(grid, s, g, cfg, np.random.default_rng(2))
    tau = aco.trail_tau(grid, ref.path, cfg)
    tau.values[tau.values > tau.values.min()] = 1e200
    r = aco_route(grid, s, g, cfg, np.random.default_rng(3), tau_init=tau)
    assert_legal(r.path, grid, s, g)
    assert np.isfinite(r.length_cells) and r.length_cells >= L - 1e-9
    on = np.isin(r.path[:, 0] * grid.blocked.shape[1] + r.path[:, 1], ref.path[:, 0] * grid.blocked.shape[1] + ref.path[:, 1])
    assert on.mean() > 0.8, on.mean()


def test_a_walk_leaves_no_marks_and_repeats_itself():
    """The walk marks each ant's visited cells in one shared byte array and clears them after the
    ant: on return it is all zero again, so walking the same iteration again (same seed, the same
    array) gives the same walks; a mark left behind would forbid that cell to the next ants."""
    from sumo_acodwa.planning import aco
    grid, s, g, L, seed = GRIDS[1]
    ny, nx = grid.blocked.shape
    mc = grid.move_costs().reshape(-1, 8)
    table = np.isfinite(mc)
    cells, inv = np.arange(ny * nx), np.arange(ny * nx, dtype=np.int32)
    cfg = ACOConfig()
    eta_b = aco._heuristic(grid, cells, mc, table, g, cfg)
    w = np.empty_like(eta_b)
    aco._weights(np.full_like(eta_b, 1.0), eta_b, 2.0, w)
    legal = (table * (1 << np.arange(8))).sum(axis=1).astype(np.uint8)
    offset = (MOVES[:, 0] * nx + MOVES[:, 1]).astype(np.int64)
    s_idx, g_idx, n_ants, max_steps = s[0] * nx + s[1], g[0] * nx + g[1], 40, 4000
    to_goal = aco._moves_to_goal(legal, inv, offset, g_idx, len(cells), max_steps + 1)
    seen = np.zeros(ny * nx + 2 * (nx + 1), np.uint8)
    visits = np.empty(max_steps + 2, np.int64)
    runs = []
    for _ in range(2):
        stack = np.zeros((n_ants, max_steps + 2), np.int32)
        moves = np.zeros((n_ants, max_steps + 2), np.int8)
        depth = np.zeros(n_ants, np.int64)
        taken, state = np.zeros(n_ants, np.int64), np.zeros(n_ants, np.int64)
        first = aco._walk_ants(w, eta_b, legal, inv, False, offset, s_idx, g_idx, 0, n_ants, max_steps, 100.0,
                               to_goal, 12345, stack, moves, depth, seen, visits, taken, state)
        arrived = aco._arrivals(taken, state, first, 100.0)
        assert not seen.any()
        runs.append((arrived, stack, depth))
    (a0, s0, d0), (a1, s1, d1) = runs
    assert a0.sum() >= n_ants // 2 and np.array_equal(a0, a1) and np.array_equal(d0, d1) and np.array_equal(s0, s1)
    for a in np.flatnonzero(a0):       # an arrived walk: start to goal, each cell once (dead ends stepped back off)
        walk = s0[a, :d0[a]]
        assert walk[0] == s_idx and walk[-1] == g_idx and len(np.unique(walk)) == len(walk)


def _colony_digest(res) -> tuple:
    return (res.path.tobytes(), res.best_per_iteration.tobytes(), res.iteration_best.tobytes(),
            res.arrived_per_iteration.tobytes(), res.best_iteration, res.tau.values.tobytes())


def test_ants_walked_in_threads_give_the_colony_of_one_thread_bit_for_bit():
    """Each iteration's ants walk in ranges at once, each range to the straggler stop its own
    arrivals give: the arrivals in time, hence routes, curves and trail, are those of one range,
    on the open grids and on a tight corridor (few ants arrive, the stop matters), with the
    straggler factor at its tightest; a metered replan walks in one thread and counts the same work."""
    from sumo_acodwa.planning import replan
    blocked = np.zeros((24, 90), bool)
    blocked[:, 20:22] = True
    blocked[3:5, 20:22] = False       # two narrow gates: the ants' walks differ in length a lot
    blocked[:, 60:62] = True
    blocked[19:21, 60:62] = False
    tight = (RouteGrid.from_array(blocked), (12, 2), (12, 87))
    cases = [(grid, s, g, ACOConfig(iterations=12, ants=30)) for grid, s, g, _, _ in GRIDS[:2]]
    cases += [(*tight, ACOConfig(iterations=20, ants=40, straggler_factor=1.0)), (*tight, ACOConfig(iterations=20))]
    for grid, s, g, cfg in cases:
        for seed in (0, 7):
            one = aco_route(grid, s, g, cfg, np.random.default_rng(seed), threads=1)
            assert one.arrived_per_iteration.sum() > 0
            for threads in (2, 3, 7):
                many = aco_route(grid, s, g, cfg, np.random.default_rng(seed), threads=threads)
                assert _colony_digest(many) == _colony_digest(one), (threads, seed)
            # in a replanning job: one thread whatever is asked, and the work metered as one thread counts it
            jobs = []
            for threads in (1, 4):
                counts = np.zeros(len(replan.WORK_US), np.int64)
                res, *_ = replan._timed(functools.partial(aco_route, grid, s, g, cfg, np.random.default_rng(seed),
                                                          threads=threads), counts)
                jobs.append((_colony_digest(res), int(counts[replan.ANT_MOVES])))
            assert jobs[0] == jobs[1] and jobs[0][0] == _colony_digest(one) and jobs[0][1] > 0
