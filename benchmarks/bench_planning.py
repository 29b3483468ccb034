"""Planning-core speed, measured side by side in one run (run by hand, not in CI).

1. The controller step (DWA over the whole window + ACO weight adaptation) at 10,
   100 and 1000 obstacles, against a plain per-trajectory Python loop over the
   same candidates the way PythonRobotics' dynamic_window_approach.py evaluates
   them (integrate each trajectory step by step, then numpy over the obstacles
   for that trajectory).
2. ACO against A* on the same grids: time ratio and length ratio.

    python benchmarks/bench_planning.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

from sumo_acodwa.config import ACOConfig, Config
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.geometry import Disc, DrivableArea, Rect, ShapeSet
from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.aco import aco_route
from sumo_acodwa.planning.astar import astar
from sumo_acodwa.planning.controller import Controller
from sumo_acodwa.planning.grid import RouteGrid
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


def bench_controller(repeat: int) -> None:
    cfg = Config().with_overrides({"planner.global_planner": "astar"})
    print("1. controller step (DWA + weight adaptation) against a per-trajectory Python loop")
    print("   (vectorised: the whole Controller.step on a prepared map; loop: PythonRobotics-style evaluation of the")
    print("    same (v, w) candidates, 31 integration steps of 0.1 s each, obstacles as points)")
    print(f"   {'obstacles':>9s} {'candidates':>10s} {'samples':>7s} {'vectorised ms':>13s} {'loop ms':>9s} {'speed-up':>8s}")
    base = None
    rows = []
    for n in (10, 100, 1000):
        area, static = field(n)
        snap = snapshot(area, static)
        ctrl = Controller(cfg, np.random.default_rng(0))
        ctrl.prepare(snap)
        ctrl.step(snap)
        t_vec = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            ctrl.step(snap)
            t_vec.append(time.perf_counter() - t0)
        # the same candidates and sample times as the controller's own evaluation
        fp_ev = dwa.evaluate(100.0, 100.0, 0.0, 6.0, 0.0, 4.5, 1.8, ctrl.field, ShapeSet.empty(), np.zeros((0, 3)),
                             (120.0, 100.0), 0.1, ctrl._veh, cfg.dwa, 1.0, 3.0)
        obst = np.column_stack([static.centre, static.radius])
        t_loop = []
        for _ in range(max(2, repeat // 10)):
            t0 = time.perf_counter()
            python_loop_step(fp_ev, snap, obst)
            t_loop.append(time.perf_counter() - t0)
        mv, ml = statistics.median(t_vec) * 1e3, statistics.median(t_loop) * 1e3
        base = base or mv
        rows.append((n, mv, ml))
        print(f"   {n:9d} {len(fp_ev.v):10d} {len(fp_ev.t):7d} {mv:13.2f} {ml:9.1f} {ml / mv:7.1f}x")
    print(f"   growth of the vectorised step from 10 to 1000 obstacles: {rows[-1][1] / rows[0][1]:.2f}x"
          f" (target <= 2x); speed-up at 100 obstacles {rows[1][2] / rows[1][1]:.0f}x (target >= 50x)")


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


def bench_routes() -> None:
    print("2. ACO (Table 2: K=100, M=80, alpha=2, beta=7, rho=0.2, Q=100) against A* on the same 60x60 grids")
    print(f"   {'grid':>4s} {'A* ms':>7s} {'ACO ms':>8s} {'time ratio':>10s} {'length ratio':>12s} {'best iter':>9s}")
    tr, lr = [], []
    for k, g in enumerate(grids(8)):
        s, t = (0, 0), (59, 59)
        t0 = time.perf_counter()
        _, L = astar(g, s, t)
        ta = time.perf_counter() - t0
        t0 = time.perf_counter()
        r = aco_route(g, s, t, ACOConfig(), np.random.default_rng(k))
        tc = time.perf_counter() - t0
        tr.append(tc / ta)
        lr.append(r.length_cells / L)
        print(f"   {k:4d} {ta * 1e3:7.1f} {tc * 1e3:8.0f} {tc / ta:9.0f}x {r.length_cells / L:12.3f} {r.best_iteration:9d}")
    print(f"   median: ACO takes {statistics.median(tr):.0f}x the time of A*, for {statistics.median(lr):.3f}x its length")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=20)
    a = ap.parse_args()
    bench_controller(a.repeat)
    print()
    bench_routes()


if __name__ == "__main__":
    main()
