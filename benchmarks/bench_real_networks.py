"""Real SUMO networks: generated fields driven in SUMO, the map of a 2 km route, the drivable area.

Run from the repository root (each part by hand; on a shared machine with ``nice -n 10``):

    python benchmarks/bench_real_networks.py fields --out DIR --workers 2   # generate + run every field
    python benchmarks/bench_real_networks.py report --out DIR               # DIR/table.md from DIR/rows.jsonl
    python benchmarks/bench_real_networks.py map                            # time and memory, 2 km route
    python benchmarks/bench_real_networks.py startup [--planner astar]      # ... up to the first plan
    python benchmarks/bench_real_networks.py area                           # the drivable area's numbers

``fields``: :data:`ROUTES` on three networks cut from the eclipse-sumo wheel (Ingolstadt
``tools/game/fkk_in``, Braunschweig ``tools/game/bs3d``, Berlin ``tools/game/DRT``; see
``networks/real_*/README.md``), each route through at least one signalised junction and its
bends. Field k is ``generate --net NET --from A --to B --density D --seed S --moving 300``
(on-road parked and stopped cars, cones, barriers, background flows on the oncoming carriageway
and across the route's junctions), the densities cycling sparse, dense, very_dense; then every
planner runs it in SUMO (``python -m sumo_acodwa run``, its own process, a wall-time limit) and
its summary.csv is read: reached, ``collision`` (exact geometry), ``red_light_violations``,
``speed_excess_max_mps``. Rows land in ``DIR/rows.jsonl`` as runs end (a cut run keeps them;
``fields`` skips finished ones), the table in ``DIR/table.md``.

``map``: a route of about 2 km through the whole DRT game network (2.6 x 3.3 km, not cut) and its
first half (about 1 km), side by side, and with ``--baseline DIR`` the 2 km route as another
checkout (e.g. ``/work/main``) builds it: the time of each stage a run builds before it plans --
the route's corridor and its drivable area (``drivable_area(route_edges=...)``), the lane map, the
clearance field and the route grid (``Costmap.build``) -- the peak RSS the map adds
(``peak_MB``: the process's peak RSS less its RSS before the map; the kernels are loaded before)
and the cells: the bounding box's, the field's allocated tiles', the corridor's (the route's lanes
buffered by ``map.area_margin_m``) and the road's. Each in a fresh process; the ratios route / half
show what grows with the route's length and what with its bounding box.

``startup``: the whole start-up of a run on the same route and its half (and ``--baseline DIR``):
the drivable area, the lane map, then ``Controller.prepare`` on the first snapshot (the map, the
passage check, the global route -- ``--planner``, ACO by default -- and its Hybrid A* refinement),
each stage's time and the peak RSS it adds (``_MB``: the process's peak during the stage less its
RSS at the stage's start; VmHWM is reset at each stage's start), in a fresh process each. The route
starts after the shortest path's opening U-turn (the DRT route's first edge runs 190 m out and back).

``area``: build time, point test and raster time, slivers and corridor size on the shipped
scenarios ("before" is the former area: the union of passenger lanes only, as convex parts and
discs, no junction shapes, no closing; sliver cells are cells of the 0.1 m raster inside the
rounding-free lane union (tests/test_real_networks.py ``lanes_reference``) but off the area).
"""

from __future__ import annotations

import argparse
import csv
import functools
import json
import os
import subprocess
import sys
import time
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))   # runlib beside this file
CELL_M = 0.1

NETWORKS = {
    "ingolstadt": ROOT / "networks" / "real_ingolstadt" / "ingolstadt.net.xml.gz",
    "braunschweig": ROOT / "networks" / "real_braunschweig" / "braunschweig.net.xml",
    "berlin": ROOT / "networks" / "real_berlin" / "berlin.net.xml.gz",
}
#: (network, from edge, to edge): 150-280 m, at least one signalised junction, 70-280 deg of turning
ROUTES = [
    ("ingolstadt", "737320747#4", "24890429#2"),
    ("ingolstadt", "737320747#4", "-148050455#0"),
    ("ingolstadt", "29119850.76", "-30399663#1"),
    ("ingolstadt", "29119849#1", "-148050455#0"),
    ("braunschweig", "4314834#3", "7745711#1"),
    ("braunschweig", "4314834#3", "9363503#0"),
    ("braunschweig", "166445406", "29136063#0"),
    ("braunschweig", "25363135#1", "29136063#1"),
    ("berlin", "-142575688#6", "-142575674#5"),
    ("berlin", "143308546#9", "-71028777#2"),
    ("berlin", "143308542#4", "143308546#3"),
    ("berlin", "24733698#1", "670062902#2"),
]
DENSITIES = ["sparse", "dense", "very_dense"]
MOVING_VPH = 300.0
PLANNERS = ["aco-dwa", "dwa"]
ROW_COLUMNS = ["field", "network", "from", "to", "density", "seed", "route_m", "obstacles", "road_margin_m",
               "gen_s", "planner", "status", "exit", "end_reason", "reached", "collision", "sumo_collisions",
               "red_light_violations", "speed_excess_max_mps", "min_clearance_m", "path_length_m", "sim_time_s",
               "wall_s", "message"]


def field_specs(n_fields: int, seed_base: int = 3000) -> list[dict]:
    """Field k: the routes in turn (networks interleaved), the densities cycling, seed ``seed_base`` + k."""
    order = sorted(range(len(ROUTES)), key=lambda i: (i % 4, i))   # one route of each network in turn
    out = []
    for k in range(n_fields):
        net, a, b = ROUTES[order[k % len(ROUTES)]]
        dens = DENSITIES[(k + k // len(ROUTES)) % len(DENSITIES)]   # every route meets every density
        out.append({"field": k, "network": net, "from": a, "to": b, "density": dens, "seed": seed_base + k})
    return out


# ----------------------------------------------------------------------------- fields

def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT)
    return env


def generate_field(spec: dict, d: Path, limit_s: float) -> dict:
    """``generate --net`` in its own process; the scenario's .sumocfg, its obstacles and road margin."""
    t0 = time.perf_counter()
    cmd = [sys.executable, "-m", "sumo_acodwa", "generate", "--net", str(NETWORKS[spec["network"]]),
           f"--from={spec['from']}", f"--to={spec['to']}", "--density", spec["density"], "--seed", str(spec["seed"]),
           "--moving", f"{MOVING_VPH:g}", "--max-draws", "60", "--out", str(d / "scenario")]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=limit_s, env=_env(), cwd=str(ROOT))
    except subprocess.TimeoutExpired:
        return {"status": "gen_timeout", "gen_s": limit_s}
    row = {"gen_s": round(time.perf_counter() - t0, 1)}
    if r.returncode != 0:
        return {**row, "status": "gen_refused" if r.returncode == 2 else "gen_failed",
                "message": r.stderr.strip().splitlines()[-1][:300] if r.stderr.strip() else ""}
    cfg = Path(r.stdout.strip().split("wrote ", 1)[1])
    rou = cfg.with_suffix(".rou.xml").read_text()
    head = rou.split("<!--", 1)[1].split("-->", 1)[0]
    import re
    m = re.search(r"(\d+) edges, (\d+) m\), (\d+) obstacles", head)
    road = re.search(r"keeps only ([0-9.]+) m from the road edge", r.stderr)
    return {**row, "status": "generated", "cfg": str(cfg), "route_m": int(m.group(2)) if m else "",
            "obstacles": int(m.group(3)) if m else "", "road_margin_m": float(road.group(1)) if road else 0.4}


def run_planner(cfg: Path, out: Path, planner: str, seed: int, limit_s: float) -> dict:
    """One run in its own process; the row from its summary.csv."""
    from runlib import run_cli
    row, s = run_cli(cfg, out, planner, seed, limit_s, ("--force",), env=_env(), cwd=str(ROOT))
    if s is None:
        return row

    def num(k: str, cast=float):
        v = s.get(k, "")
        return cast(v) if v not in ("", None) else ""

    return {**row, "end_reason": s["end_reason"], "reached": int(s["reached_goal"] == "1"),
            "collision": int(s["collision"] == "1"), "sumo_collisions": num("sumo_collisions", int),
            "red_light_violations": num("red_light_violations", int),
            "speed_excess_max_mps": num("speed_excess_max_mps"), "min_clearance_m": num("min_clearance_m"),
            "path_length_m": num("path_length_m"), "sim_time_s": num("sim_time_s")}


def run_field(spec: dict, root: Path, planners: list[str], limit_s: float) -> list[dict]:
    d = root / f"f{spec['field']:02d}_{spec['network']}_{spec['density']}_s{spec['seed']}"
    g = generate_field(spec, d, limit_s)
    base = {**spec, **{k: v for k, v in g.items() if k not in ("status", "cfg", "message")}}
    if g["status"] != "generated":
        return [{**base, "planner": p, "status": g["status"], "message": g.get("message", "")} for p in planners]
    rows = []
    for p in planners:
        rows.append({**base, "planner": p, **run_planner(Path(g["cfg"]), d / p, p, 42, limit_s)})
    return rows


def fields_main(out: Path, n_fields: int, workers: int, planners: list[str], limit_s: float,
                only: list[int] | None = None, seed_base: int = 3000) -> None:
    out.mkdir(parents=True, exist_ok=True)
    rows_path = out / "rows.jsonl"
    done = set()
    if rows_path.exists():
        done = {(r["field"], r["planner"]) for r in map(json.loads, rows_path.read_text().splitlines())}
    todo = [s for s in field_specs(n_fields, seed_base) if any((s["field"], p) not in done for p in planners)]
    if only:                                   # run these again (after a fix); the report keeps the last row
        todo = [s for s in field_specs(max(only) + 1, seed_base) if s["field"] in only]
    print(f"{len(todo)} fields to run ({len(done)} runs done) with {workers} workers", flush=True)

    def one(spec: dict) -> None:
        rows = run_field(spec, out, planners, limit_s)
        with open(rows_path, "a") as f:
            for r in rows:
                f.write(json.dumps({k: r.get(k, "") for k in ROW_COLUMNS}) + "\n")
        for r in rows:
            print(f"field {r['field']:2d} {r['network']:12s} {r['density']:10s} {r['planner']:7s} {r['status']:10s} "
                  f"{r.get('end_reason', '')} reached={r.get('reached', '')} collision={r.get('collision', '')} "
                  f"red={r.get('red_light_violations', '')} excess={r.get('speed_excess_max_mps', '')} "
                  f"wall={r.get('wall_s', '')} {r.get('message', '')[:120]}", flush=True)

    with ThreadPoolExecutor(max_workers=workers) as ex:
        list(ex.map(one, todo))
    report_main(out)


def _fmt(v, nd=2) -> str:
    return "" if v == "" or v is None else (f"{v:.{nd}f}" if isinstance(v, float) else str(v))


def report_main(out: Path) -> str:
    rows = [json.loads(ln) for ln in (out / "rows.jsonl").read_text().splitlines() if ln.strip()]
    last: dict = {}
    for r in rows:                              # a field run again replaces its row
        last[(r["field"], r["planner"])] = r
    rows = sorted(last.values(), key=lambda r: (r["field"], r["planner"]))
    with open(out / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, ROW_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    groups = defaultdict(list)
    for r in rows:
        groups[(r["network"], r["planner"])].append(r)
    lines = ["| network | planner | fields | generated | reached | success | contacts (exact) | SUMO collisions "
             "| red-light violations | max speed excess [m/s] | timeouts / failed |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    tot = defaultdict(int)
    for net in NETWORKS:
        for p in PLANNERS:
            rs = groups.get((net, p), [])
            if not rs:
                continue
            ran = [r for r in rs if r["status"] == "ran"]
            gen = [r for r in rs if not str(r["status"]).startswith("gen_")]
            reached = sum(int(r.get("reached") or 0) for r in ran)
            contacts = sum(int(r.get("collision") or 0) for r in ran)
            sumo_c = sum(int(r.get("sumo_collisions") or 0) > 0 for r in ran)
            red = sum(int(r.get("red_light_violations") or 0) for r in ran)
            exc = max([float(r["speed_excess_max_mps"]) for r in ran if r.get("speed_excess_max_mps") != ""],
                      default=float("nan"))
            bad = sum(r["status"] in ("timeout", "failed", "refused") for r in rs)
            lines.append(f"| {net} | {p} | {len(rs)} | {len(gen)} | {reached} | "
                         f"{100.0 * reached / max(len(gen), 1):.0f} % | {contacts} | {sumo_c} | {red} | {exc:.2f} | "
                         f"{bad} |")
            for k, v in (("fields", len(rs)), ("gen", len(gen)), ("reached", reached), ("contacts", contacts),
                         ("red", red)):
                tot[(p, k)] += v
    detail = ["", "| field | network | route | density | obstacles | road margin [m] | planner | end | "
                  "contacts | red | excess [m/s] | min clearance [m] | path [m] | sim [s] | wall [s] |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        detail.append(f"| {r['field']} | {r['network']} | {r['from']} -> {r['to']} ({r.get('route_m', '')} m) | "
                      f"{r['density']} | {r.get('obstacles', '')} | {_fmt(r.get('road_margin_m'))} | {r['planner']} | "
                      f"{r.get('end_reason') or r['status']} | {r.get('collision', '')} | "
                      f"{r.get('red_light_violations', '')} | {_fmt(r.get('speed_excess_max_mps'))} | "
                      f"{_fmt(r.get('min_clearance_m'))} | {_fmt(r.get('path_length_m'), 1)} | "
                      f"{_fmt(r.get('sim_time_s'), 1)} | {_fmt(r.get('wall_s'), 0)} |")
    text = "\n".join(lines + detail) + "\n"
    (out / "table.md").write_text(text)
    print(text)
    return text


# ----------------------------------------------------------------------------- map of a 2 km route

DRT = "tools/game/DRT/osm.net.xml"


def drt_path() -> Path:
    import sumo
    return Path(os.path.dirname(sumo.__file__)) / DRT


def long_route(net, length_m: float) -> list:
    """A deterministic passenger route of about ``length_m`` on ``net``: from the edge nearest the
    network's south-west quarter point, the shortest path to the edge whose route is nearest in length."""
    import math
    edges = sorted((e for e in net.getEdges(withInternal=False) if any(ln.allows("passenger") for ln in e.getLanes())
                    and e.getLength() > 30), key=lambda e: e.getID())
    (x0, y0), (x1, y1) = net.getBBoxXY()
    ax, ay = x0 + 0.3 * (x1 - x0), y0 + 0.3 * (y1 - y0)
    a = min(edges, key=lambda e: math.dist(e.getShape()[0], (ax, ay)))
    best, best_err = None, math.inf
    for b in edges[::7]:
        bx, by = b.getShape()[0]
        if abs(math.dist((ax, ay), (bx, by)) - 0.8 * length_m) > 0.25 * length_m:
            continue
        p, _ = net.getShortestPath(a, b, vClass="passenger")
        if not p:
            continue
        err = abs(sum(e.getLength() for e in p) - length_m)
        if err < best_err:
            best, best_err = list(p), err
    return best


def map_child(length_m: float, half: bool = False) -> dict:
    """In this process: the map a run builds for a route of about ``length_m`` on the whole DRT network
    (``half``: the first half of its edges), each stage timed (the field and the route grid inside
    ``Costmap.build``); ``PYTHONPATH`` may name another checkout (the baseline)."""
    import resource

    import numpy as np

    from sumo_acodwa.config import Config
    from sumo_acodwa.geometry import ShapeSet
    from sumo_acodwa.planning.clearance_field import ClearanceField
    from sumo_acodwa.planning.controller import Controller
    from sumo_acodwa.planning.route_grid import RouteGrid
    from sumo_acodwa.planning.world import EgoState, Snapshot
    from sumo_acodwa.sim.scene import drivable_area, lane_map, read_net, route_corridor

    path = drt_path()
    net = read_net(path)
    route = long_route(net, length_m)
    if half:
        route = route[:max(1, len(route) // 2)]
    ids = [e.getID() for e in route]
    cfg = Config()
    start = route[0].getLanes()[0].getShape()[0]
    goal = route[-1].getLanes()[0].getShape()[-1]
    times: dict = {}

    def timed(name: str, fn):
        def run(*a, **k):
            t = time.perf_counter()
            out = fn(*a, **k)
            times[name] = time.perf_counter() - t
            return out
        return run

    from sumo_acodwa.drivable import DrivableArea
    warm = DrivableArea.box(0.0, 0.0, 20.0, 6.0)     # load (or compile) the kernels outside the figures
    wc = Controller(cfg, np.random.default_rng(0), warm.bounds())
    ws = Snapshot(0.0, EgoState(2.0, 3.0, 0.0), ShapeSet.empty(), ShapeSet.empty(), warm, (18.0, 3.0))
    wc.costmap.build(ws, wc.vehicle(ws))
    ClearanceField.build = staticmethod(timed("field_s", ClearanceField.build))
    RouteGrid.from_field = staticmethod(timed("route_grid_s", RouteGrid.from_field))

    def rss_mb() -> float:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6

    rss0 = rss_mb()
    t0 = time.perf_counter()
    area = drivable_area(str(path), net, route_edges=ids, margin_m=cfg.map.area_margin_m)
    t_area = time.perf_counter() - t0
    box = area.bounds()
    t0 = time.perf_counter()
    lanes = lane_map(net, ids, (box[0] - 1.0, box[1] - 1.0, box[2] + 1.0, box[3] + 1.0))
    t_lanes = time.perf_counter() - t0
    ctrl = Controller(cfg, np.random.default_rng(0), box)
    snap = Snapshot(0.0, EgoState(float(start[0]), float(start[1]), 0.0), ShapeSet.empty(), ShapeSet.empty(), area,
                    (float(goal[0]), float(goal[1])), lanes=lanes)
    veh = ctrl.vehicle(snap)
    t0 = time.perf_counter()
    ctrl.costmap.build(snap, veh)
    t_grids = time.perf_counter() - t0
    f, gr = ctrl.field, ctrl.grid
    cell2 = f.spec.cell ** 2
    alloc = getattr(f, "cells_allocated", f.spec.nx * f.spec.ny)
    return {"route_m": round(sum(e.getLength() for e in route)), "edges": len(ids),
            "box_m": f"{box[2] - box[0]:.0f} x {box[3] - box[1]:.0f}",
            "bbox_cells_M": round(f.spec.nx * f.spec.ny / 1e6, 2), "field_cells_M": round(alloc / 1e6, 2),
            "corridor_cells_M": round(route_corridor(net, ids, cfg.map.area_margin_m).area / cell2 / 1e6, 2),
            "road_cells_M": round(area.area_m2 / cell2 / 1e6, 2),
            "route_grid_cells_M": round(gr.spec.nx * gr.spec.ny / 1e6, 2), "lane_map_cells_M":
            round(lanes.spec.nx * lanes.spec.ny / 1e6, 2), "area_s": round(t_area, 2), "lane_map_s": round(t_lanes, 2),
            "field_s": round(times.get("field_s", 0.0), 2), "route_grid_s": round(times.get("route_grid_s", 0.0), 2),
            "map_s": round(t_grids, 2), "total_s": round(t_area + t_lanes + t_grids, 2), "peak_MB": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3 - rss0),
            "maxrss_MB": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e3)}


def _hwm_mb() -> float:
    with open("/proc/self/status") as fh:
        for ln in fh:
            if ln.startswith("VmHWM:"):
                return int(ln.split()[1]) / 1e3
    return 0.0


def _reset_hwm() -> None:
    """Reset the process's peak RSS to its RSS now (Linux ``clear_refs`` 5)."""
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")


def _rss_now_mb() -> float:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


class _Stages:
    """Wall time and peak RSS added [MB] of nested stages (functions wrapped in place)."""

    def __init__(self) -> None:
        self.times: dict = defaultdict(float)
        self.peaks: dict = defaultdict(float)
        self.open: list = []          # [name, rss at start, peak seen so far]
        self.max_mb = 0.0             # the process's peak RSS over all stages [MB]

    def _flush(self) -> None:
        hwm = _hwm_mb()
        self.max_mb = max(self.max_mb, hwm)
        for fr in self.open:
            fr[2] = max(fr[2], hwm)

    def wrap(self, owner, attr: str, name: str) -> None:
        fn = getattr(owner, attr, None)
        if fn is None:         # another checkout (the baseline) may not have it
            return
        stages = self
        is_static = isinstance(owner, type) and isinstance(owner.__dict__.get(attr), staticmethod)

        @functools.wraps(fn)
        def run(*a, **k):
            stages._flush()
            _reset_hwm()
            frame = [name, _rss_now_mb(), 0.0]
            stages.open.append(frame)
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                stages.times[name] += time.perf_counter() - t
                stages._flush()
                stages.open.pop()
                stages.peaks[name] = max(stages.peaks[name], frame[2] - frame[1])
                for fr in stages.open:
                    fr[2] = max(fr[2], frame[2])
        setattr(owner, attr, staticmethod(run) if is_static else run)


def startup_child(length_m: float, half: bool = False, planner: str = "aco") -> dict:  # noqa: PLR0915 - one measured script
    """In this process: the whole start-up of a run on a route of about ``length_m`` on the DRT network
    (``half``: its first half): the drivable area, the lane map, then ``Controller.prepare`` on the first
    snapshot (the map, the passage check, the ACO route and its Hybrid A* refinement, as ``run`` does it
    by default; ``planner``: ``planner.global_planner``), each stage's time and the peak RSS it adds [MB]."""
    import math

    import numpy as np

    from sumo_acodwa.config import Config
    from sumo_acodwa.drivable import DrivableArea
    from sumo_acodwa.geometry import ShapeSet
    from sumo_acodwa.planning import hybrid_astar as ha
    from sumo_acodwa.planning import planners as planners_mod
    from sumo_acodwa.planning import route as route_mod
    from sumo_acodwa.planning.clearance_field import ClearanceField
    from sumo_acodwa.planning.controller import Controller
    from sumo_acodwa.planning.costmap import Costmap
    from sumo_acodwa.planning.planners import PlannerServer, Refiner
    from sumo_acodwa.planning.route_grid import RouteGrid
    from sumo_acodwa.planning.world import EgoState, Snapshot
    from sumo_acodwa.sim import scene as scene_mod
    from sumo_acodwa.sim.scene import read_net

    path = drt_path()
    net = read_net(path)
    route = long_route(net, length_m)
    # the shortest path starts with a U-turn at the end of its first edge (DRT: 190 m out and back); a
    # run's planners turn on the spot, the Hybrid A* cannot (forward only, in a lane): start after it
    while len(route) > 1 and route[1].getID().lstrip("-") == route[0].getID().lstrip("-"):
        route = route[1:]
    if half:
        route = route[:max(1, len(route) // 2)]
    ids = [e.getID() for e in route]
    cfg = Config()
    cfg = replace(cfg, planner=replace(cfg.planner, global_planner=planner))
    from sumolib.geomhelper import positionAtShapeOffset
    lane0 = next(ln for ln in route[0].getLanes() if ln.allows("passenger")).getShape()   # the ego as SUMO inserts it: its centre half a car in, plus 3 m
    sx, sy = positionAtShapeOffset(lane0, 5.25)
    ax, ay = positionAtShapeOffset(lane0, 5.0)
    bx, by = positionAtShapeOffset(lane0, 5.5)
    yaw = math.atan2(by - ay, bx - ax)
    laneg = next(ln for ln in route[-1].getLanes() if ln.allows("passenger"))
    goal = positionAtShapeOffset(laneg.getShape(), max(0.0, laneg.getLength() - 10.0))   # 10 m before its end
    # load (or compile) the kernels outside the figures: a whole prepare on a small box
    warm = DrivableArea.box(0.0, 0.0, 40.0, 8.0)
    ws = Snapshot(0.0, EgoState(3.0, 4.0, 0.0), ShapeSet.empty(), ShapeSet.empty(), warm, (36.0, 4.0))
    Controller(cfg, np.random.default_rng(0), warm.bounds()).prepare(ws)
    st = _Stages()
    st.wrap(scene_mod, "drivable_area", "area")
    st.wrap(scene_mod, "lane_map", "lane_map")
    st.wrap(Controller, "prepare", "prepare")
    st.wrap(Costmap, "build", "map")
    st.wrap(ClearanceField, "build", "field")
    st.wrap(RouteGrid, "from_field", "route_grid")
    st.wrap(PlannerServer, "check_passage", "passage")
    st.wrap(planners_mod, "plan_route", "aco")
    st.wrap(Refiner, "drivable", "hybrid")
    st.wrap(ha, "corridor_mask", "h_corridor")
    st.wrap(ha, "cost_to_go_grid", "h_cost_to_go")
    st.wrap(ha, "guide_cost_at", "h_guide")
    st.wrap(ha, "guide_cost_to_go", "h_guide")
    st.wrap(ha, "search", "h_search")
    st.wrap(ha, "path_clearance", "h_verify")
    st.wrap(ha, "exact_buckets", "h_buckets")
    st.wrap(ha, "_sample_path", "h_sample")
    _ = route_mod
    st.wrap(sys.modules[__name__], "_startup_body", "total")
    out = sys.modules[__name__]._startup_body(scene_mod, net, path, ids, cfg, (sx, sy, yaw), goal)
    row = {"route_m": round(sum(e.getLength() for e in route)), "edges": len(ids)}
    for k in STARTUP_STAGES:
        row[f"{k}_s"] = round(st.times.get(k, 0.0), 2)
        row[f"{k}_MB"] = round(st.peaks.get(k, 0.0))
    row.update(out)
    st._flush()
    row["maxrss_MB"] = round(st.max_mb)
    return row


def _startup_body(scene_mod, net, path, ids, cfg, pose, goal) -> dict:
    import inspect

    import numpy as np

    from sumo_acodwa.geometry import ShapeSet
    from sumo_acodwa.planning.controller import Controller
    from sumo_acodwa.planning.world import EgoState, Snapshot
    area = scene_mod.drivable_area(str(path), net, route_edges=ids, margin_m=cfg.map.area_margin_m)
    box = area.bounds()
    lanes = scene_mod.lane_map(net, ids, (box[0] - 1.0, box[1] - 1.0, box[2] + 1.0, box[3] + 1.0),
                               **({"area": area} if "area" in inspect.signature(scene_mod.lane_map).parameters else {}))
    ctrl = Controller(cfg, np.random.default_rng(0), box)
    snap = Snapshot(0.0, EgoState(*pose), ShapeSet.empty(), ShapeSet.empty(), area,
                    (float(goal[0]), float(goal[1])), lanes=lanes)
    from sumo_acodwa.errors import NoPathError
    try:
        r = ctrl.prepare(snap)
        plan_m, planner = round(r.length_m), r.planner
    except NoPathError as exc:      # recorded: the stages' figures up to the refusal stand
        plan_m, planner = "", f"refused ({str(exc).split(': ')[-1][:60]})"
    return {"box_m": f"{box[2] - box[0]:.0f} x {box[3] - box[1]:.0f}", "plan_m": plan_m,
            "planner": planner, "field_cells_M": round(ctrl.field.cells_allocated / 1e6, 2) if ctrl.field else "",
            "route_grid_cells_M": round(ctrl.grid.spec.nx * ctrl.grid.spec.ny / 1e6, 2) if ctrl.grid else "",
            "lane_cells_M": round(getattr(lanes, "cells_allocated", lanes.spec.nx * lanes.spec.ny) / 1e6, 2)}


STARTUP_STAGES = ("total", "area", "lane_map", "prepare", "map", "field", "route_grid", "passage", "aco", "hybrid",
                  "h_corridor", "h_cost_to_go", "h_guide", "h_search", "h_buckets", "h_sample", "h_verify")


def startup_main(lengths: list[float], baseline: Path | None = None, planner: str = "aco") -> None:
    """The start-up of each length's route and its first half (and the baseline's full route): one
    child process each; a table per figure kind (time [s], peak RSS added [MB])."""
    rows = []
    for L in lengths:
        got = {}
        for name, half, root in (("half route", True, ROOT), ("route", False, ROOT),
                                 (f"baseline {baseline}", False, baseline)):
            if root is None:
                continue
            env = _env()
            env["PYTHONPATH"] = str(root)
            args = [sys.executable, str(Path(__file__).resolve()), "startup-child", str(L), "--planner", planner] + \
                (["--half"] if half else [])
            r = subprocess.run(args, capture_output=True, text=True, env=env, cwd=str(ROOT))
            if r.returncode != 0:
                print(f"{name} {L:.0f} m: failed: {r.stderr.strip()[-600:]}")
                continue
            got[name] = json.loads(r.stdout.strip().splitlines()[-1])
            rows.append((name, got[name]))
        if "route" in got and "half route" in got:
            a, b = got["route"], got["half route"]
            rows.append(("ratio route / half", {k: round(a[k] / b[k], 2) if isinstance(a.get(k), (int, float))
                                                and b.get(k) else "" for k in a}))
    for unit in ("s", "MB"):
        cols = ["route_m"] + [f"{k}_{unit}" for k in STARTUP_STAGES]
        if unit == "MB":
            cols += ["maxrss_MB", "field_cells_M", "route_grid_cells_M", "lane_cells_M", "box_m", "planner", "plan_m"]
        print("| what | " + " | ".join(cols) + " |")
        print("|---|" + "---|" * len(cols))
        for name, r in rows:
            print(f"| {name} | " + " | ".join(str(r.get(k, "")) for k in cols) + " |", flush=True)
        print()


MAP_COLUMNS = ("route_m", "edges", "box_m", "bbox_cells_M", "field_cells_M", "corridor_cells_M", "road_cells_M",
               "route_grid_cells_M", "lane_map_cells_M", "area_s", "lane_map_s", "field_s", "route_grid_s", "total_s",
               "peak_MB", "maxrss_MB")


def map_main(lengths: list[float], baseline: Path | None = None) -> None:
    """Each length's route and its first half, side by side (and the baseline checkout's figures of the
    full route): one child process each, so peak memory is each map's own."""
    def child(L: float, half: bool, root: Path) -> dict | None:
        env = _env()
        env["PYTHONPATH"] = str(root)
        args = [sys.executable, str(Path(__file__).resolve()), "map-child", str(L)] + (["--half"] if half else [])
        r = subprocess.run(args, capture_output=True, text=True, env=env, cwd=str(root))
        if r.returncode != 0:
            print(f"{L:.0f} m{' (half)' if half else ''} at {root}: failed: {r.stderr.strip()[-400:]}")
            return None
        return json.loads(r.stdout.strip().splitlines()[-1])

    rows = []
    for L in lengths:
        full, part = child(L, False, ROOT), child(L, True, ROOT)
        base = child(L, False, baseline) if baseline is not None else None
        for name, r in (("half route", part), ("route", full), (f"baseline {baseline}", base)):
            if r is not None:
                rows.append((name, r))
        if full is not None and part is not None:
            rows.append(("ratio route / half", {k: round(full[k] / part[k], 2) if isinstance(full[k], (int, float))
                                                and part[k] else "" for k in MAP_COLUMNS}))
        if full is not None and base is not None:
            rows.append(("ratio route / baseline", {k: round(full[k] / base[k], 3) if isinstance(full[k], (int, float))
                                                    and base[k] else "" for k in MAP_COLUMNS}))
    print("| what | " + " | ".join(MAP_COLUMNS) + " |")
    print("|---|" + "---|" * len(MAP_COLUMNS))
    for name, r in rows:
        print(f"| {name} | " + " | ".join(str(r.get(k, "")) for k in MAP_COLUMNS) + " |", flush=True)


# ----------------------------------------------------------------------------- the drivable area

def area_main() -> None:
    import xml.etree.ElementTree as ET

    import numpy as np
    sys.path.insert(0, str(ROOT / "tests"))
    from test_real_networks import REAL, cfg_of, lanes_reference, passenger_lanes

    from sumo_acodwa.drivable import DrivableArea, bbox_cells
    from sumo_acodwa.planning.raster import GridSpec
    from sumo_acodwa.scenario.files import read_scenario
    from sumo_acodwa.sim.scene import drivable_area, read_net, route_corridor

    def raster(area: DrivableArea, spec: GridSpec) -> np.ndarray:
        return area.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)

    for name in REAL:
        scn = read_scenario(cfg_of(name))
        net = read_net(scn.net)
        t = time.perf_counter()
        area = drivable_area(scn.net, net)
        t_build = time.perf_counter() - t
        lanes = [(ln.getShape(), ln.getWidth()) for ln in passenger_lanes(net)]
        t = time.perf_counter()
        before = DrivableArea.from_lanes(lanes)  # the former area's geometry: lanes only, no closing
        t_before = time.perf_counter() - t
        ref = lanes_reference(net)
        b = ref.bounds()
        spec = GridSpec.covering(b[0] - 1, b[1] - 1, b[2] + 1, b[3] + 1, CELL_M)
        ref_r = raster(ref, spec)
        sl_before = int((ref_r & ~raster(before, spec)).sum())
        sl_after = int((ref_r & ~raster(area, spec)).sum())
        # the planning box of the scenario: start/goal bbox + 30 m, as planning_bbox cuts it
        route = ET.parse(scn.routes[0]).getroot().find("route[@id='r_ego']").get("edges").split()
        pts = np.concatenate([np.asarray(net.getEdge(e).getShape()) for e in route])
        x0, y0 = pts.min(0) - 30
        x1, y1 = pts.max(0) + 30
        box = GridSpec.covering(x0, y0, x1, y1, CELL_M)
        xs, ys = box.centres()
        gx, gy = np.meshgrid(xs, ys)
        P = np.stack([gx.ravel(), gy.ravel()], -1)
        t = time.perf_counter()
        area.contains(P)
        t_pts = time.perf_counter() - t
        t = time.perf_counter()
        raster(area, box)
        t_ras = time.perf_counter() - t
        t = time.perf_counter()
        corr = drivable_area(scn.net, net, route_edges=route, margin_m=30.0)
        t_corr = time.perf_counter() - t
        corr_poly = route_corridor(net, route, 30.0)
        cb = corr.bounds()
        route_len = sum(net.getEdge(e).getLength() for e in route)
        corr_cells = int(raster(DrivableArea(corr_poly), GridSpec.covering(*corr_poly.bounds, CELL_M)).sum())
        print(f"{name}: build {t_build:.2f} s (lanes-only union {t_before:.2f} s); area bounds "
              f"{area.bounds()[2] - area.bounds()[0]:.0f} x {area.bounds()[3] - area.bounds()[1]:.0f} m; "
              f"sliver cells before {sl_before}, after {sl_after}; planning box {box.nx} x {box.ny} = "
              f"{box.nx * box.ny / 1e6:.1f} M cells: point test {t_pts:.2f} s, scanline raster {t_ras:.3f} s; "
              f"route {route_len:.0f} m: corridor(30 m) area build {t_corr:.2f} s, bounds {cb[2] - cb[0]:.0f} x "
              f"{cb[3] - cb[1]:.0f} m, cells in corridor {corr_cells / 1e6:.1f} M vs its bbox "
              f"{bbox_cells(corr_poly.bounds, CELL_M) / 1e6:.1f} M")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("fields")
    f.add_argument("--out", required=True, type=Path)
    f.add_argument("--fields", type=int, default=36)
    f.add_argument("--workers", type=int, default=1)
    f.add_argument("--planners", default=",".join(PLANNERS))
    f.add_argument("--limit-s", type=float, default=900.0, help="wall-time limit of one process [s]")
    f.add_argument("--only", help="fields K,K,... to run again (after a fix)")
    f.add_argument("--seed-base", type=int, default=3000, help="field k's seed is this + k (fresh fields: another base)")
    r = sub.add_parser("report")
    r.add_argument("--out", required=True, type=Path)
    m = sub.add_parser("map")
    m.add_argument("--lengths", default="2000")
    m.add_argument("--baseline", type=Path, help="a checkout of the baseline (e.g. /work/main) to measure beside")
    c = sub.add_parser("map-child")
    c.add_argument("length", type=float)
    c.add_argument("--half", action="store_true")
    su = sub.add_parser("startup")
    su.add_argument("--lengths", default="2000")
    su.add_argument("--baseline", type=Path, help="a checkout of the baseline (e.g. /work/main) to measure beside")
    su.add_argument("--planner", default="aco", help="planner.global_planner (aco, astar, hybrid-astar)")
    sc = sub.add_parser("startup-child")
    sc.add_argument("length", type=float)
    sc.add_argument("--half", action="store_true")
    sc.add_argument("--planner", default="aco")
    sub.add_parser("area")
    a = ap.parse_args()
    if a.cmd == "fields":
        fields_main(a.out, a.fields, a.workers, a.planners.split(","), a.limit_s,
                    [int(k) for k in a.only.split(",")] if a.only else None, a.seed_base)
    elif a.cmd == "report":
        report_main(a.out)
    elif a.cmd == "map":
        map_main([float(x) for x in a.lengths.split(",")], a.baseline)
    elif a.cmd == "startup":
        startup_main([float(x) for x in a.lengths.split(",")], a.baseline, a.planner)
    elif a.cmd == "startup-child":
        import logging
        logging.basicConfig(level=logging.INFO, stream=sys.stderr, format="%(name)s: %(message)s")
        print(json.dumps(startup_child(a.length, a.half, a.planner)))
    elif a.cmd == "map-child":
        print(json.dumps(map_child(a.length, a.half)))
    else:
        area_main()


if __name__ == "__main__":
    main()
