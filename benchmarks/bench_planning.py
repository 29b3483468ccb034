"""Planning-core speed, measured side by side in one run (run by hand, not in CI).

1. The controller step (DWA over the whole window + ACO weight adaptation) at 10,
   100 and 1000 obstacles, beside the baseline's when ``--baseline`` names a checkout of the
   old code (each in fresh processes, alternating ``--rounds`` times; issue 14 item 3's targets
   printed with them), and against a plain per-trajectory Python loop over the
   same candidates the way PythonRobotics' dynamic_window_approach.py evaluates
   them (integrate each trajectory step by step, then numpy over the obstacles
   for that trajectory).
2. ACO against A* on the same grids (eight 60 x 60 random grids and corridor_dense's
   route grid as the controller builds it): times, time ratio, lengths, each beside the
   baseline's figure when ``--baseline`` names a checkout of the old code (both measured
   in fresh processes, one after the other), and the numba kernels' first-call time.
3. The graded costmap on corridor_dense, and the cost of a replan from the middle of its
   route (cold, and warm-started from the first colony's pheromone).
4. Replans in the closed loop (kinematic, no SUMO), this code beside the baseline: on
   corridor_dense a 2 m box appears on the route 40 m from its start at 2 s (a route-blocked
   replan: ACO + Hybrid A*), and a car parked 0.3 m nose to a wall (a recovery replan from the
   pose with reverse). Per step: the compute time of every control step, of the steps that
   replanned (the baseline plans inside them; this code asks a worker thread in one step and
   takes its route ``planner.replan_latency_steps`` later), the time the taking step waited for
   the worker, and the worker's own time. ``--paced`` runs the loop in real time (0.1 s per
   step, as a car would): the worker then has its latency's worth of time and nothing waits.

    git worktree add /tmp/base ffd62c1      (or: git archive ffd62c1 | tar -x -C /tmp/base)
    python benchmarks/bench_planning.py [--repeat 20] [--seeds 20] [--baseline /tmp/base]
                                        [--baseline-json base.json] [--only controller|routes|costmap|replan]
                                        [--rounds 2] [--no-loop] [--paced]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pickle
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sumo_acodwa.config import ACOConfig, Config
from sumo_acodwa.drivable import DrivableArea
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Disc, Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.paths import path_length_cells
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import EgoState, Snapshot

SIZE = 200.0   # the square field [m]


def field(n: int, seed: int = 0) -> tuple[DrivableArea, ShapeSet]:
    rng = np.random.default_rng(seed)
    shapes = []
    while len(shapes) < n:
        x, y = rng.uniform(0, SIZE, 2)
        if abs(x - 100) < 12 and abs(y - 100) < 6:      # keep the ego's start clear
            continue
        if rng.random() < 0.6:
            shapes.append(Rect(x, y, rng.uniform(-math.pi, math.pi), 4.5, 1.8))
        else:
            shapes.append(Disc(x, y, 0.3))
    return DrivableArea.box(0, 0, SIZE, SIZE), ShapeSet.from_shapes(shapes)


def snapshot(area, static, v=6.0) -> Snapshot:
    return Snapshot(0.0, EgoState(100.0, 100.0, 0.0, v, 0.0), static, ShapeSet.empty(), area, (190.0, 100.0))


def python_loop_step(ev: dwa.Evaluation, snap: Snapshot, obstacles: np.ndarray, dt: float = 0.1,
                     predict_time: float = 3.0) -> tuple[float, float]:
    """The PythonRobotics way (dynamic_window_approach.py, rectangle robot): for each (v, w) of
    the window, integrate the trajectory step by step (appending a row per step), then cost the
    obstacles for that trajectory with numpy: rotate every obstacle point into the robot frame
    at every trajectory point (one matrix product per point) and test it against the rectangle;
    otherwise 1 / (closest distance). Returns the best (v, w)."""
    e = snap.ego
    goal = (e.x + 20.0, e.y)
    best, best_cost = (0.0, 0.0), math.inf
    ob = obstacles[:, :2]
    for v, w in zip(ev.v, ev.w):
        x = np.array([e.x, e.y, e.yaw, v, w])
        traj = np.array(x)
        t = 0.0
        while t <= predict_time:
            x = x.copy()
            x[2] += w * dt
            x[0] += v * math.cos(x[2]) * dt
            x[1] += v * math.sin(x[2]) * dt
            traj = np.vstack((traj, x))
            t += dt
        dx = traj[:, 0] - ob[:, 0][:, None]
        dy = traj[:, 1] - ob[:, 1][:, None]
        r = np.hypot(dx, dy)
        yaw = traj[:, 2]
        rot = np.transpose(np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]), [2, 0, 1])
        local = (ob[:, None] - traj[:, 0:2]).reshape(-1, 2)
        local = np.array([local @ m for m in rot]).reshape(-1, 2)
        inside = ((local[:, 0] <= e.length / 2) & (local[:, 0] >= -e.length / 2)
                  & (local[:, 1] <= e.width / 2) & (local[:, 1] >= -e.width / 2))
        ob_cost = math.inf if inside.any() else 1.0 / float(np.min(r))
        ang = math.atan2(goal[1] - traj[-1, 1], goal[0] - traj[-1, 0]) - traj[-1, 2]
        to_goal = abs(math.atan2(math.sin(ang), math.cos(ang)))
        cost = 0.15 * to_goal + 1.0 * (13.89 - v) + 1.0 * ob_cost
        if cost < best_cost:
            best, best_cost = (float(v), float(w)), cost
    return best


def controller_worker(repeat: int) -> dict:
    """Controller.step with the code on sys.path, at 10, 100 and 1000 obstacles: the median wall and
    process CPU time of ``repeat`` steps on a prepared map (the machine is shared: CPU time is the
    steadier figure), with the window's size. The three maps are stepped in turn (one step each,
    ``repeat`` times), so that the load of the other work on the machine falls on all three alike
    and their ratio (the growth target) holds still."""
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    ctrls = {}
    for n in (10, 100, 1000):
        area, static = field(n)
        snap = snapshot(area, static)
        ctrl = Controller(cfg, np.random.default_rng(0))
        ctrl.prepare(snap)
        ctrl.step(snap)
        ctrls[n] = (ctrl, snap)
    wall: dict = {n: [] for n in ctrls}
    cpu: dict = {n: [] for n in ctrls}
    for _ in range(repeat):
        for n, (ctrl, snap) in ctrls.items():
            t0, c0 = time.perf_counter(), time.process_time()
            ctrl.step(snap)
            wall[n].append(time.perf_counter() - t0)
            cpu[n].append(time.process_time() - c0)
    out = {}
    for n, (ctrl, _) in ctrls.items():
        ev = ctrl.local.last_evaluation[0]
        out[str(n)] = {"wall_ms": statistics.median(wall[n]) * 1e3, "cpu_ms": statistics.median(cpu[n]) * 1e3,
                       "candidates": len(ev.v), "samples": len(ev.t)}
    return out


def run_controller_worker(pythonpath: Path, repeat: int) -> dict:
    """controller_worker in a fresh process with ``pythonpath`` first on its path."""
    env = dict(os.environ, PYTHONPATH=str(pythonpath))
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(tmp) / "out.json"
        subprocess.run([sys.executable, __file__, "--controller-worker", str(res), "--repeat", str(repeat)], env=env,
                       check=True)
        return json.loads(res.read_text())


def bench_controller(repeat: int, baseline: Path | None = None, rounds: int = 1, loop: bool = True) -> None:
    print("1. controller step (DWA + weight adaptation), this code beside the baseline, and against a per-trajectory")
    print("   Python loop (vectorised: the whole Controller.step on a prepared map, each code in a fresh process,")
    print("   alternating, best median of the rounds; loop: PythonRobotics-style evaluation of the same (v, w)")
    print("   candidates, 31 integration steps of 0.1 s each, obstacles as points)")
    here = Path(__file__).resolve().parent.parent
    runs, base_runs = [], []
    for _ in range(rounds):
        runs.append(run_controller_worker(here, repeat))
        if baseline is not None:
            base_runs.append(run_controller_worker(baseline, repeat))

    def best(rs: list[dict]) -> dict | None:
        if not rs:
            return None
        return {n: {k: min(r[n][k] for r in rs) if k.endswith("_ms") else rs[0][n][k] for k in rs[0][n]}
                for n in rs[0]}
    new, base = best(runs), best(base_runs)
    print(f"   {'obstacles':>9s} {'candidates':>10s} {'samples':>7s} {'wall ms':>8s} {'cpu ms':>7s} {'base wall':>9s} "
          f"{'base cpu':>8s} {'speed-up wall/cpu':>17s} {'loop ms':>9s} {'vs loop':>7s}")
    for n in ("10", "100", "1000"):
        r = new[n]
        b = base[n] if base else None
        t_loop = math.nan
        if loop:
            area, static = field(int(n))
            snap = snapshot(area, static)
            ctrl = Controller(Config().with_overrides({"planner.global_planner": "astar"}), np.random.default_rng(0))
            ctrl.prepare(snap)
            # the same candidates and sample times as the controller's own evaluation
            ego = EgoState(100.0, 100.0, 0.0, 6.0, 0.0, length=4.5, width=1.8)
            ev = dwa.evaluate(ego, ctrl.field, ShapeSet.empty(), np.zeros((0, 3)), (120.0, 100.0), 0.1, ctrl.vehicle(snap),
                              ctrl.cfg.dwa, 1.0, 3.0)
            obst = np.column_stack([static.centre, static.radius])
            ts = []
            for _ in range(max(2, repeat // 10)):
                t0 = time.perf_counter()
                python_loop_step(ev, snap, obst)
                ts.append(time.perf_counter() - t0)
            t_loop = statistics.median(ts) * 1e3
        bw = f"{b['wall_ms']:9.2f} {b['cpu_ms']:8.2f} {b['wall_ms'] / r['wall_ms']:8.1f}x/{b['cpu_ms'] / r['cpu_ms']:.1f}x" \
            if b else f"{'':9s} {'':8s} {'':17s}"
        print(f"   {n:>9s} {r['candidates']:10d} {r['samples']:7d} {r['wall_ms']:8.2f} {r['cpu_ms']:7.2f} {bw:>36s} "
              f"{t_loop:9.1f} {t_loop / r['wall_ms']:6.0f}x")
    g_new = new["1000"]["cpu_ms"] / new["10"]["cpu_ms"]
    print(f"   item 3 target: mean <= 3 ms at 900 candidates and 100 obstacles: this code {new['100']['wall_ms']:.2f} ms wall, "
          f"{new['100']['cpu_ms']:.2f} ms CPU" + (f"; baseline {base['100']['wall_ms']:.2f} ms wall, {base['100']['cpu_ms']:.2f} "
                                                   f"ms CPU (the issue measured 5.5 ms)" if base else ""))
    print(f"   item 3 target: growth from 10 to 1000 obstacles <= 1.5x (CPU time): this code {g_new:.2f}x"
          + (f", baseline {base['1000']['cpu_ms'] / base['10']['cpu_ms']:.2f}x (the issue measured 1.37x)" if base else ""))


def grids(n: int):
    out, seed = [], 500
    while len(out) < n:
        rng = np.random.default_rng(seed)
        seed += 1
        size = 60
        b = rng.random((size, size)) < 0.25
        b[0, 0] = b[-1, -1] = False
        g = RouteGrid.from_array(b)
        try:
            astar(g, (0, 0), (size - 1, size - 1))
        except NoPathError:
            continue
        out.append(g)
    return out


# -- 2. routes: one worker measures the code on its sys.path (this checkout or a baseline's) --

CORRIDOR = Path(__file__).resolve().parent.parent / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg"


def corridor_snapshot(cache: Path):
    """corridor_dense's first snapshot as SUMO places it (the world the controller's first map is
    built from), pickled in ``cache`` after the first SUMO run."""
    if cache.exists():
        return pickle.loads(cache.read_bytes())
    from dataclasses import replace

    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.sim import backend as be
    from sumo_acodwa.sim.cosim import start_pose, wait_for_ego
    from sumo_acodwa.sim.scene import Scene, drivable_area
    scn = read_scenario(CORRIDOR, "ego")
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        wait_for_ego(b, scn, "ego")
        for _ in range(int(round(1.0 / b.conn.simulation.getDeltaT()))):
            be.step(b)
        scene = Scene(b, "ego", drivable_area(str(scn.net)), 60.0)
        sx, sy, syaw = start_pose(scn, scene)
        goal = scn.ego.point_param("goal", 2) or (sx, sy)
        snap = scene.snapshot(0.0, 0.0, 0.0, 0.0, (goal[0], goal[1]), 0.1)
        snap = replace(snap, ego=replace(snap.ego, x=sx, y=sy, yaw=syaw))
    finally:
        b.close()
    cache.write_bytes(pickle.dumps(snap))
    return snap


def corridor_grid(snap, cost_scale: float = 0.0):
    """The route grid the controller builds for the snapshot (``Costmap.build``), with start and
    goal cells; ``cost_scale > 0``: the same field read as a graded costmap (lethal at half the
    ego's width + 0.2 m, cost falling to 0 at the controller's inflation)."""
    from sumo_acodwa.config import Config
    from sumo_acodwa.planning.route import snap_free
    ctrl = Controller(Config(), np.random.default_rng(0))
    ctrl.costmap.build(snap, ctrl.vehicle(snap))
    g = ctrl.grid
    if cost_scale > 0:
        g = RouteGrid.from_field(ctrl.field, g.spec.cell, 0.5 * snap.ego.width + 0.2,
                                 ctrl.costmap.inflation_m(ctrl.vehicle(snap)), cost_scale)
    xy = (snap.ego.x, snap.ego.y)
    s = snap_free(g, xy, 5.0, "start", xy, snap.goal)
    t = snap_free(g, snap.goal, 5.0, "goal", xy, snap.goal)
    return g, s, t


def _timed(fn, cpu: list | None = None):
    """fn's result and wall time [s]; its process CPU time [s] appended to ``cpu`` if given
    (on a shared machine the CPU time is the steadier figure)."""
    t0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    if cpu is not None:
        cpu.append(time.process_time() - c0)
    return out, time.perf_counter() - t0


def route_worker(seeds: int, grid_seeds: int, snapshot: Path) -> dict:
    """ACO (Table 2) and A* times and lengths with the code on sys.path."""
    out: dict = {"grids": [], "corridor": {}}
    # one untimed colony first: a compiled implementation loads (or compiles) its kernels here
    g0 = grids(1)[0]
    _, out["first_call_s"] = _timed(lambda: aco_route(g0, (0, 0), (59, 59), ACOConfig(iterations=1),
                                                      np.random.default_rng(0)))
    for k, g in enumerate(grids(8)):
        s, t = (0, 0), (59, 59)
        ta = min(_timed(lambda: astar(g, s, t))[1] for _ in range(3))
        (_, L), _ = _timed(lambda: astar(g, s, t))
        runs = []
        cpu: list = []
        for _ in range(3):
            _timed(lambda: astar(g, s, t), cpu)
        ta_cpu = min(cpu)
        for seed in range(grid_seeds):
            r, tc = _timed(lambda: aco_route(g, s, t, ACOConfig(), np.random.default_rng(1000 * k + seed)), cpu)
            runs.append((tc, r.length_cells, r.best_iteration, cpu[-1]))
        out["grids"].append({"astar_s": ta, "astar_len": L, "aco": runs, "astar_cpu_s": ta_cpu})
    g, s, t = corridor_grid(corridor_snapshot(snapshot))
    cpu = []
    (_, L), ta = _timed(lambda: astar(g, s, t), cpu)
    runs = []
    for seed in range(seeds):
        r, tc = _timed(lambda: aco_route(g, s, t, ACOConfig(), np.random.default_rng(seed)), cpu)
        runs.append((tc, r.length_cells, r.best_iteration, cpu[-1]))
    out["corridor"] = {"shape": list(g.blocked.shape), "astar_s": ta, "astar_len": L, "aco": runs,
                       "astar_cpu_s": cpu[0]}
    return out


def run_worker(pythonpath: Path, seeds: int, grid_seeds: int, snapshot: Path) -> dict:
    """route_worker in a fresh process with ``pythonpath`` first on its path."""
    env = dict(os.environ, PYTHONPATH=str(pythonpath))
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(tmp) / "out.json"
        subprocess.run([sys.executable, __file__, "--worker", str(res), "--seeds", str(seeds), "--grid-seeds", str(grid_seeds),
                        "--snapshot", str(snapshot)], env=env, check=True)
        return json.loads(res.read_text())


def compile_times(snapshot: Path) -> tuple[float, float]:
    """First colony call in a fresh process: with an empty numba cache (compiling) and with the cache filled."""
    here = Path(__file__).resolve().parent.parent
    code = ("import time, numpy as np; t0 = time.perf_counter(); from sumo_acodwa.config import ACOConfig; "
            "from sumo_acodwa.planning.aco import aco_route; from sumo_acodwa.planning.route_grid import RouteGrid; "
            "aco_route(RouteGrid.from_array(np.zeros((5, 5), bool)), (0, 0), (4, 4), ACOConfig(iterations=1), "
            "np.random.default_rng(0)); print(time.perf_counter() - t0)")
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(2):   # the first compiles into the empty cache, the second loads it
            env = dict(os.environ, PYTHONPATH=str(here), NUMBA_CACHE_DIR=tmp)
            r = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True)
            out.append(float(r.stdout.strip().splitlines()[-1]))
    return out[0], out[1]


def _med(xs):
    return statistics.median(xs)


def _fastest(runs: list[dict]) -> dict:
    """Route workers' results combined: each colony's and A*'s times the least of the runs (the
    least disturbed by the other work on the machine; lengths and iterations are the same in each)."""
    out = json.loads(json.dumps(runs[0]))
    for r in runs[1:]:
        for g, h in zip(out["grids"] + [out["corridor"]], r["grids"] + [r["corridor"]]):
            for k in ("astar_s", "astar_cpu_s"):
                g[k] = min(g[k], h[k])
            g["aco"] = [[min(a[0], b[0]), a[1], a[2], min(a[3], b[3])] for a, b in zip(g["aco"], h["aco"])]
    return out


def _route_summary(res: dict) -> dict:
    """The medians :func:`bench_routes` prints, of one worker's result (:func:`_fastest`)."""
    gr = res["grids"]
    t_aco = [_med([r[0] for r in g["aco"]]) for g in gr]
    t_ratio = [_med([r[0] for r in g["aco"]]) / g["astar_s"] for g in gr]
    l_ratio = [_med([r[1] for r in g["aco"]]) / g["astar_len"] for g in gr]
    c = res["corridor"]
    return dict(grid_aco_ms=_med(t_aco) * 1e3, grid_astar_ms=_med([g["astar_s"] for g in gr]) * 1e3,
                grid_time_ratio=_med(t_ratio), grid_len_ratio=_med(l_ratio),
                grid_len=_med([_med([r[1] for r in g["aco"]]) for g in gr]),
                cor_aco_s=_med([r[0] for r in c["aco"]]), cor_astar_s=c["astar_s"],
                cor_len=_med([r[1] for r in c["aco"]]), cor_len_ratio=_med([r[1] for r in c["aco"]]) / c["astar_len"],
                cor_best_it=_med([r[2] for r in c["aco"]]))


def _route_cpu_summary(res: dict) -> dict | None:
    """The CPU-time medians of one worker's result; None when it measured none (an older baseline)."""
    gr, c = res["grids"], res["corridor"]
    if "astar_cpu_s" not in c:
        return None
    return dict(cor_aco=_med([r[3] for r in c["aco"]]), cor_astar=c["astar_cpu_s"],
                grid_aco=_med([_med([r[3] for r in g["aco"]]) for g in gr]),
                grid_ratio=_med([_med([r[3] for r in g["aco"]]) / g["astar_cpu_s"] for g in gr]))


def _print_cpu_times(nc: dict | None, bc: dict | None) -> None:
    """This code's and the baseline's CPU times (:func:`_route_cpu_summary`), and the speed-up when both exist."""
    for who, x in (("this code", nc), ("baseline", bc)):
        if x:
            print(f"   {who} in process CPU time: corridor_dense ACO {x['cor_aco']:.3f} s, A* {x['cor_astar']:.3f} s "
                  f"({x['cor_aco'] / x['cor_astar']:.1f}x); 60x60 ACO {x['grid_aco'] * 1e3:.1f} ms, "
                  f"{x['grid_ratio']:.1f}x A*")
    if nc and bc:
        print(f"   speed-up over the baseline in CPU time: corridor_dense {bc['cor_aco'] / nc['cor_aco']:.1f}x, "
              f"60x60 {bc['grid_aco'] / nc['grid_aco']:.1f}x")


def bench_routes(seeds: int, grid_seeds: int, snapshot: Path, baseline: Path | None, baseline_json: Path | None,
                 rounds: int = 1) -> None:
    print("2. ACO (Table 2: K=100, M=80, alpha=2, beta=7, rho=0.2, Q=100) against A* on the same grids")
    print(f"   ({seeds} colony seeds on corridor_dense, {grid_seeds} on each of eight 60x60 grids; medians; each colony's "
          f"least time of {rounds} alternating rounds)")
    here = Path(__file__).resolve().parent.parent
    corridor_snapshot(snapshot)   # SUMO once, before any timing
    base = None
    if baseline_json is not None and baseline_json.exists():
        base = json.loads(baseline_json.read_text())
    new_runs, base_runs = [], []
    for _ in range(rounds):     # alternating with the baseline, each colony's least time counts
        new_runs.append(run_worker(here, seeds, grid_seeds, snapshot))
        if base is None and baseline is not None:
            base_runs.append(run_worker(baseline, seeds, grid_seeds, snapshot))
    new = _fastest(new_runs)
    if base_runs:
        base = _fastest(base_runs)
        if baseline_json is not None:
            baseline_json.write_text(json.dumps(base))
    cold, warm = compile_times(snapshot)
    print(f"   numba kernels: first colony call in a fresh process {cold:.2f} s with an empty cache (compiling), "
          f"{warm:.2f} s with the cache filled")
    n = _route_summary(new)
    b = _route_summary(base) if base else None
    nc = _route_cpu_summary(new)
    c = new["corridor"]
    print(f"   corridor_dense route grid {c['shape'][0]} x {c['shape'][1]} (0.5 m cells, as the costmap builds it)")
    print(f"   {'':44s} {'this code':>12s} {'baseline':>12s} {'target':>22s}")

    def row(name, key, fmt, target, better=None):
        bv = "" if b is None else format(b[key], fmt)
        print(f"   {name:44s} {format(n[key], fmt):>12s} {bv:>12s} {target:>22s}")
    row("corridor_dense: ACO median time [s]", "cor_aco_s", ".3f", "<= 0.5 s")
    if b:
        print(f"   {'corridor_dense: speed-up over the baseline':44s} {b['cor_aco_s'] / n['cor_aco_s']:11.1f}x "
              f"{'':>12s} {'>= 12x':>22s}")
    row("corridor_dense: A* time [s]", "cor_astar_s", ".3f", "")
    print(f"   {'corridor_dense: ACO time / A* time':44s} {n['cor_aco_s'] / n['cor_astar_s']:11.1f}x "
          f"{'' if b is None else format(b['cor_aco_s'] / b['cor_astar_s'], '11.1f') + 'x':>12s}")
    row("corridor_dense: median ACO length [cells]", "cor_len", ".2f", "within 1 % of baseline")
    row("corridor_dense: median ACO length / A*", "cor_len_ratio", ".4f", "<= 1.05")
    row("corridor_dense: median best iteration", "cor_best_it", ".0f", "")
    row("60x60 grids: ACO median time [ms]", "grid_aco_ms", ".1f", "")
    row("60x60 grids: A* median time [ms]", "grid_astar_ms", ".2f", "")
    row("60x60 grids: median ACO time / A* time", "grid_time_ratio", ".1f", "<= 20x")
    if b:
        print(f"   {'60x60 grids: ACO time / the baseline A* time':44s} {n['grid_aco_ms'] / b['grid_astar_ms']:12.1f}")
    row("60x60 grids: median ACO length [cells]", "grid_len", ".2f", "within 1 % of baseline")
    row("60x60 grids: median ACO length / A*", "grid_len_ratio", ".4f", "<= 1.05")
    _print_cpu_times(nc, _route_cpu_summary(base) if base else None)
    if b:
        for key, name in (("cor_len", "corridor_dense"), ("grid_len", "60x60 grids")):
            print(f"   {name}: median length {100 * (n[key] / b[key] - 1):+.2f} % against the baseline (target within 1 %)")


def bench_costmap_and_replan(snapshot: Path) -> None:
    print("3. the graded costmap and a replan from the middle of corridor_dense (this code only)")
    snap = corridor_snapshot(snapshot)
    g, s, t = corridor_grid(snap, cost_scale=2.0)
    cpu: list = []
    (pa, ca), ta = _timed(lambda: astar(g, s, t), cpu)
    r, tc = _timed(lambda: aco_route(g, s, t, ACOConfig(), np.random.default_rng(0)), cpu)
    print(f"   costmap (lethal {g.inflation_m:.2f} m, cost 2 -> 0 at {g.comfort_m:.2f} m): {int(g.blocked.sum())} lethal "
          f"cells, {int((g.cost > 0).sum())} costed")
    print(f"   A*  {ta:6.3f} s ({cpu[0]:.3f} s CPU): cost {ca:8.2f}, length {path_length_cells(pa):7.2f} cells")
    print(f"   ACO {tc:6.3f} s ({cpu[1]:.3f} s CPU): cost {r.cost_cells:8.2f} ({r.cost_cells / ca:.4f}x A*), "
          f"length {r.length_cells:7.2f} cells, best at iteration {r.best_iteration}")
    g, s, t = corridor_grid(snap)
    first = aco_route(g, s, t, ACOConfig(), np.random.default_rng(0))
    mid = tuple(int(v) for v in first.path[len(first.path) // 2])
    (_, L), ta = _timed(lambda: astar(g, mid, t))
    print(f"   replan from the route's middle cell {mid} to the goal (A* {ta:.3f} s, {L:.2f} cells):")
    for name, cfg, tau in (("cold, K=100", ACOConfig(), None),
                           ("warm (tau_init = first run's tau), K=100", ACOConfig(), first.tau),
                           ("warm, K=20", ACOConfig(iterations=20), first.tau),
                           ("cold, K=20", ACOConfig(iterations=20), None)):
        r, tc = _timed(lambda: aco_route(g, mid, t, cfg, np.random.default_rng(1), tau_init=tau), cpu)
        print(f"   {name:42s} {tc:6.3f} s ({cpu[-1]:.3f} s CPU), {r.length_cells:7.2f} cells "
              f"({r.length_cells / L:.4f}x A*), best at {r.best_iteration}")


# -- 4. replans in the closed loop: one worker process per checkout ---------------------------


def _box_on(route, s_m: float):
    """A 2 m x 2 m box on the route at arc length ``s_m``."""
    x, y = route.point_at(s_m)
    x2, y2 = route.point_at(s_m + 1.0)
    return Rect(x, y, math.atan2(y2 - y, x2 - x), 2.0, 2.0, id="new_box")


def closed_loop(ctrl, snap, steps: int, paced: bool, event=None) -> list[dict]:
    """Drive ``ctrl`` kinematically from ``snap`` (poses as commanded); ``event(k, snap)`` may
    return a changed snapshot before step k. One record per step: compute ms, replanned, waits."""
    from dataclasses import replace
    out = []
    rp = getattr(ctrl, "replanner", None)
    for k in range(steps):
        if event is not None:
            snap = event(k, snap) or snap
        busy = rp is not None and rp.busy
        t0, c0 = time.perf_counter(), time.thread_time()
        cmd = ctrl.step(snap)
        dt_s = time.perf_counter() - t0
        rec = {"ms": 1e3 * dt_s, "cpu_ms": 1e3 * (time.thread_time() - c0), "replanned": bool(cmd.trace.replanned),
               "recovery": cmd.trace.recovery}
        if rp is not None:
            took = rec["replanned"] or (busy and not rp.busy)
            rec["asked"] = (not busy and rp.busy) or (rec["replanned"] and rp.latency_steps <= 0)
            # this step's wait for the worker (a baseline before the paced replanner: at adoption only)
            rec["wait_ms"] = cmd.trace.replan_wait_ms if hasattr(cmd.trace, "replan_wait_ms") else \
                (1e3 * rp.last_wait_s if took else 0.0)
            rec["job_ms"] = 1e3 * rp.last_job_s if took else 0.0
            rec["job_cpu_ms"] = 1e3 * getattr(rp, "last_job_cpu_s", math.nan) if took else 0.0
        out.append(rec)
        e = snap.ego
        acc = (cmd.v - e.v) / snap.dt
        snap = replace(snap, time_s=snap.time_s + snap.dt,
                       ego=replace(e, x=cmd.x, y=cmd.y, yaw=cmd.yaw, v=cmd.v, w=cmd.w, accel=acc))
        if math.hypot(snap.goal[0] - cmd.x, snap.goal[1] - cmd.y) <= ctrl.cfg.planner.goal_tolerance_m:
            break
        if paced:
            time.sleep(max(0.0, snap.dt - (time.perf_counter() - t0)))
    if rp is not None:
        rp.close()
    return out


def replan_worker(snapshot: Path, paced: bool) -> dict:
    """The two replan cases with the code on sys.path."""
    from dataclasses import replace
    cfg = Config()
    snap = corridor_snapshot(snapshot)
    ctrl = Controller(cfg, np.random.default_rng(7))
    ctrl.prepare(snap)
    route0 = ctrl.route

    def add_box(k, s):
        if k == 20:
            box = ShapeSet.from_shapes([_box_on(route0, 40.0)])
            return replace(s, static=s.static.concat(box), static_version=s.static_version + 1)
        return None
    blocked = closed_loop(ctrl, snap, 160, paced, add_box)
    area = DrivableArea.box(0.0, -6.0, 45.0, 6.0)
    wall = ShapeSet.from_shapes([Rect(34.0 + 2.25 + 0.3 + 0.5, 0.0, 0.0, 1.0, 12.0, id="wall")])
    snap2 = Snapshot(0.0, EgoState(34.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.5, 1.8), wall, ShapeSet.empty(), area,
                     (8.0, 0.0), 0.1)
    ctrl2 = Controller(cfg, np.random.default_rng(0))
    ctrl2.prepare(snap2)
    nose = closed_loop(ctrl2, snap2, 260, paced)
    return {"blocked": blocked, "nose": nose}


def run_replan_worker(pythonpath: Path, snapshot: Path, paced: bool) -> dict:
    env = dict(os.environ, PYTHONPATH=str(pythonpath))
    with tempfile.TemporaryDirectory() as tmp:
        res = Path(tmp) / "out.json"
        subprocess.run([sys.executable, __file__, "--replan-worker", str(res), "--snapshot", str(snapshot)]
                       + (["--paced"] if paced else []), env=env, check=True)
        return json.loads(res.read_text())


def bench_replan(snapshot: Path, baseline: Path | None, paced: bool) -> None:
    print(f"4. replans in the closed loop (kinematic; {'paced to 0.1 s per step' if paced else 'as fast as it runs'})")
    here = Path(__file__).resolve().parent.parent
    corridor_snapshot(snapshot)
    runs = {"this code": run_replan_worker(here, snapshot, paced)}
    if baseline is not None:
        runs["baseline"] = run_replan_worker(baseline, snapshot, paced)

    def pct(xs, q):
        return float(np.percentile(xs, q)) if len(xs) else math.nan
    print("   wall time of each control step; in brackets the control thread's CPU time (steadier on a shared"
          " machine)")
    print(f"   {'case / code':24s} {'steps':>5s} {'p50 ms':>12s} {'p99 ms':>12s} {'max ms':>14s} | replan steps: "
          f"{'n':>2s} {'p50 ms':>13s} {'max ms':>14s} {'waited ms':>9s} {'worker ms (CPU)':>16s}")
    for case in ("blocked", "nose"):
        for who, res in runs.items():
            recs = res[case]
            ms = [r["ms"] for r in recs]
            cpu = [r.get("cpu_ms", math.nan) for r in recs]
            # the steps a replan costs: the baseline's planning steps; here the asking and the taking steps
            sel = [r for r in recs if r["replanned"] or r.get("asked")]
            rs, rc = [r["ms"] for r in sel], [r.get("cpu_ms", math.nan) for r in sel]
            waits = [r.get("wait_ms", 0.0) for r in recs if r.get("wait_ms", 0.0) > 0]
            jobs = [(r["job_ms"], r.get("job_cpu_ms", math.nan)) for r in recs if r.get("job_ms", 0.0) > 0]
            job = max(jobs, default=(math.nan, math.nan))
            print(f"   {case + ' / ' + who:24s} {len(ms):5d} {pct(ms, 50):5.1f} ({pct(cpu, 50):4.1f}) "
                  f"{pct(ms, 99):5.1f} ({pct(cpu, 99):4.1f}) {max(ms):6.1f} ({max(cpu):5.1f}) | {'':13s} {len(rs):2d} "
                  f"{pct(rs, 50):6.1f} ({pct(rc, 50):4.1f}) {max(rs, default=math.nan):6.1f} "
                  f"({max(rc, default=math.nan):5.1f}) {max(waits, default=0.0):9.1f} {job[0]:7.1f} ({job[1]:6.1f})")
            if waits:
                wo = [r["ms"] - r.get("wait_ms", 0.0) for r in recs]
                print(f"   {'':24s} wall without the waits for the worker: p99 {pct(wo, 99):.1f} ms, max {max(wo):.1f} ms")
    print("   targets: a replan's in-step cost <= 50 ms; every step p99 <= 30 ms, max <= 100 ms (the control period)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--seeds", type=int, default=20, help="colony seeds on corridor_dense")
    ap.add_argument("--grid-seeds", type=int, default=3, help="colony seeds on each 60x60 grid")
    ap.add_argument("--snapshot", type=Path, default=Path(tempfile.gettempdir()) / "sumo_acodwa_corridor_dense.pkl",
                    help="corridor_dense's snapshot, pickled after the first SUMO run")
    ap.add_argument("--baseline", type=Path, help="a checkout of the baseline (git worktree add /tmp/base cbf619d)")
    ap.add_argument("--baseline-json", type=Path, help="the baseline's measurements: read if present, else written")
    ap.add_argument("--only", choices=("controller", "routes", "costmap", "replan"))
    ap.add_argument("--rounds", type=int, default=2, help="controller step and routes: runs of each code, alternating")
    ap.add_argument("--no-loop", action="store_true", help="controller step: leave out the Python-loop reference")
    ap.add_argument("--paced", action="store_true", help="4.: run the closed loop in real time (0.1 s per step)")
    ap.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    ap.add_argument("--controller-worker", type=Path, help=argparse.SUPPRESS)
    ap.add_argument("--replan-worker", type=Path, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        a.worker.write_text(json.dumps(route_worker(a.seeds, a.grid_seeds, a.snapshot)))
        return
    if a.controller_worker:
        a.controller_worker.write_text(json.dumps(controller_worker(a.repeat)))
        return
    if a.replan_worker:
        a.replan_worker.write_text(json.dumps(replan_worker(a.snapshot, a.paced)))
        return
    if a.only in (None, "controller"):
        bench_controller(a.repeat, a.baseline, a.rounds, not a.no_loop)
        print()
    if a.only in (None, "routes"):
        bench_routes(a.seeds, a.grid_seeds, a.snapshot, a.baseline, a.baseline_json, a.rounds)
        print()
    if a.only in (None, "costmap"):
        bench_costmap_and_replan(a.snapshot)
        print()
    if a.only in (None, "replan"):
        bench_replan(a.snapshot, a.baseline, a.paced)


if __name__ == "__main__":
    main()
