"""Hybrid A* speed on the shipped fields as SUMO places them (run by hand, not in CI).

For corridor_dense / corridor_very_dense (250 m) and the plaza (paper_3), reads the
static obstacles through SUMO, builds the clearance field once, then times
``hybrid_astar`` at margins 0.2 and 0.4 m, forward only and with reverse, and the
whole ``classify_passage`` (field build included). The times are CPU seconds of this process
(``time.process_time``: the machine is shared, wall time would time the others too). The first call
compiles the numba kernels (cached on disk afterwards); it is run once before timing.

    python benchmarks/bench_hybrid.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import contextlib
import statistics
import time
from pathlib import Path

from sumo_acodwa.config import Config
from sumo_acodwa.errors import NoPathError
from sumo_acodwa.planning.hybrid_astar import hybrid_astar
from sumo_acodwa.planning.passage import classify_passage, passage_field
from sumo_acodwa.scenario.files import read_scenario
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import start_pose, wait_for_ego
from sumo_acodwa.sim.scene import Scene, drivable_area

ROOT = Path(__file__).resolve().parents[1]


def load_field(name: str):
    scn = read_scenario(ROOT / "scenarios" / name / f"{name}.sumocfg")
    b = be.start(["-c", str(scn.cfg), *be.SUMO_DEFAULTS])
    try:
        wait_for_ego(b, scn, "ego")
        for _ in range(5):
            be.step(b)
        scene = Scene(b, "ego", drivable_area(str(scn.net)), 60.0)
        start = start_pose(scn, scene)
        goal = tuple(scn.ego.point_param("goal", 2))[:2]
        return scene.area, scene.static(), start, goal
    finally:
        b.close()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    cfg = Config()
    for name in ("corridor_dense", "corridor_very_dense", "paper_3"):
        area, static, start, goal = load_field(name)
        t0 = time.process_time()
        field = passage_field(area, static, start[:2], goal, 0.1, 30.0, 3.0)
        t_field = time.process_time() - t0
        print(f"{name}: {static.n} obstacles, field {field.spec.nx}x{field.spec.ny} built in {t_field:.2f} s CPU")
        for margin in (0.2, 0.4):
            for rev in (False, True):
                with contextlib.suppress(NoPathError):
                    hybrid_astar(field, start, goal, 4.5, 1.8, cfg.vehicle, cfg.hybrid, static, margin, rev)
                times = []
                res = "no path"
                for _ in range(args.repeat):
                    t0 = time.process_time()
                    try:
                        p = hybrid_astar(field, start, goal, 4.5, 1.8, cfg.vehicle, cfg.hybrid, static, margin, rev)
                        res = (f"length {p.length_m:6.1f} m, min clearance {p.min_clearance_m:.3f} m, "
                               f"{p.expansions} expansions, {p.cusps} cusps")
                    except NoPathError as exc:
                        res = f"no path ({exc.detail})"
                    times.append(time.process_time() - t0)
                print(f"  margin {margin:.1f} reverse {str(rev):5}: median {statistics.median(times):.3f} s CPU  {res}")
        t0 = time.process_time()
        ps = classify_passage(area, static, start, goal)
        print(f"  classify_passage: {ps.kind} in {time.process_time() - t0:.2f} s CPU (field build included)")


if __name__ == "__main__":
    main()
