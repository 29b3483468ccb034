"""Many egos at once in a city: simulated seconds per wall second, controller compute per ego step, peak RSS.

Run from the repository root (on a shared machine with ``nice -n 10``):

    python benchmarks/fleet.py --egos 1 10 50 100 --sim-s 10            # the table (markdown) on stdout
    python benchmarks/fleet.py --egos 10 --profile prof.out              # cProfile of one run
    python benchmarks/fleet.py --egos 10 --profile prof.out --profile-setup   # and of its setup (prof.out.setup)
    python benchmarks/fleet.py --egos 10 50 --per-route 5               # 5 egos on each route (as flows)
    PYTHONPATH=/tmp/main python benchmarks/fleet.py --egos 1 10 --agents # another checkout (no Fleet)
    cd /tmp/main && PYTHONPATH=/tmp/main python benchmarks/fleet.py --egos 1 10 50   # its code, its script

Compare two checkouts in one session, taking turns, by ``rtf_cpu``: the wall columns (``mean_ms``,
``agent_ms``) move with the machine's load.

The scenario is the shipped ``scenarios/real_berlin`` (its parked and stopped cars, cones and
background flows on the Berlin DRT network, a cut of 550 x 490 m) with N extra vehicles of a vType
``bench_auto``, each on its own route of 150 to 700 m between random passenger edges (fixed by
``--seed``; the egos on one start edge 20 m apart; by default only routes that never drive a street
back the way they came, so that each goal lies ahead along the streets: half the shortest paths
between random edges (49 of seed 1's 100) turn round and come back along a street they drove, where
an ego drives off its route towards the goal rather than round the block and the cruise is not asked
(at 100 egos 15 % of the steps cruised on such routes, 30 % on these), which measures the benchmark's
routes, not the planner; ``--routes any`` keeps them, as the tables in docs/results.md before
``--routes`` were measured; ``--per-route K``: K egos on each route, as a
flow's vehicles, which share their static layers), departing in the first 2 s from 0 m/s. ``Fleet(conn, automate={"bench_auto": 1.0})`` drives them
(``--agents``: one ``EgoAgent`` per vehicle id in a plain loop, as any checkout can). Each N runs
in its own process (its own peak RSS). Two phases are timed: ``setup`` -- from the start until
every ego has planned its first route (the drivable areas, lane maps, first ACO routes); then
``--sim-s`` simulated seconds of driving, in which are measured

- ``rtf``: simulated seconds per wall second of the whole loop (the egos' steps and SUMO's);
  ``rtf_cpu``: per second of the process's CPU time (all its threads), ``cpu_s`` that CPU time [s]
  (``rtf_cpu`` rounds to 0.04 at 100 egos), and ``setup_cpu_s`` the setup's: on a machine other jobs
  share, these move less with their load than the wall times;
- ``egos``: the mean number of egos driving (an ego that reaches its goal leaves);
- ``mean_ms``, ``p99_ms``, ``max_ms``: the controller's compute per ego step (``compute_ms`` of
  steps.csv, replanning steps included); ``cruise_pct``: the share of those steps that cruised
  (``recovery`` "cruise": planning/cruise.py);
- ``declined``: of the steps the controller asked the cruise step for, how many it declined and why
  (``Cruise.declined``: another vehicle or a rules' stop line in the corridor, the heading, the goal in
  reach, ...; the three most frequent), each such step then paying for the window's evaluation;
- ``agent_ms``: the wall time of all agents' steps per simulation step, ``sumo_ms`` SUMO's;
- ``rss_mb``: the process's peak resident memory in MiB (``ru_maxrss`` / 1024; numba and SUMO included);
- ``edge_tiles``: the fleet's road-edge tiles at the end (``EdgeTiles``: the tiles held, 8 KiB each, the
  number of times an ego's field took a tile the pool held instead of adding its own, and the largest
  difference of such a tile from the ego's own values); empty for a checkout without it;
- ``ends``: how the egos' episodes stand at the end, ``contacts``: ``ego:what it touched`` of those
  that ended on a contact (exact geometry);
- ``dev_mean_m``: the driving egos' mean distance from the route they follow at the end (their last
  step's ``route_dev_m``), ``off_route``: ``ego:metres`` of those more than 1 m from it; ``lanes_first``: the
  egos whose first route follows their SUMO route's lanes (``+lanes``: the Hybrid A* found no way along the
  grid route, planning/planners.py);
- ``poses``: a digest of every measured ego step's pose, speed and command (steps.csv's ``x_m``, ``y_m``,
  ``yaw_rad``, ``speed_mps``, ``cmd_x_m``, ``cmd_y_m``, by ego and time): two checkouts with the same
  digest drove the same run, step for step (a speed-up that keeps the decisions keeps it).
"""

from __future__ import annotations

import argparse
import cProfile
import hashlib
import json
import math
import random
import resource
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = ROOT / "scenarios" / "real_berlin" / "real_berlin.sumocfg"
NET = ROOT / "networks" / "real_berlin" / "berlin.net.xml.gz"
TYPE = "bench_auto"


def routes(n: int, seed: int, per_route: int = 1, ahead: bool = True) -> list[tuple[list[str], float]]:
    """``n`` routes of 150 to 700 m between random passenger edges of the Berlin network (a cut of
    550 x 490 m), with their depart positions: the egos on one start edge 20 m apart, so that they
    do not queue at one insertion point. ``per_route``: each route is driven by that many egos (as a
    flow's vehicles on one route), 10 m apart on its first edge; the first ``n`` of those. ``ahead``:
    only routes that never drive a street back the way they came (no edge whose reverse, the edge
    between the same junctions the other way, is on the route too): on such a route the goal lies
    ahead along the streets, not back along the street the ego stands on."""
    import sumolib
    net = sumolib.net.readNet(str(NET))
    edges = [e for e in net.getEdges() if e.allows("passenger") and e.getLength() > 40.0 and e.getFunction() == ""]
    rng = random.Random(seed)
    out: list[tuple[list[str], float]] = []
    taken: dict[str, int] = {}
    tries = 0
    while len(out) < n and tries < 500 * n:
        tries += 1
        a, b = rng.choice(edges), rng.choice(edges)
        k = taken.get(a.getID(), 0)
        pos = 10.0 + 20.0 * k
        if a is b or pos + 10.0 * (per_route - 1) > a.getLength() - 10.0:
            continue
        path, cost = net.getShortestPath(a, b, vClass="passenger")
        if path and ahead:
            ends = {(e.getFromNode().getID(), e.getToNode().getID()) for e in path}
            if any((t, f) in ends for f, t in ends):
                continue
        if path and 150.0 <= cost <= 700.0:
            out.extend(([e.getID() for e in path], pos + 10.0 * j) for j in range(per_route))
            taken[a.getID()] = k + (per_route + 1) // 2
    if len(out) < n:
        raise SystemExit(f"only {len(out)} routes of 150-700 m found for {n} egos")
    return out[:n]


def start(n: int, seed: int, per_route: int = 1, ahead: bool = True) -> list[str]:
    """SUMO with the scenario and the ``n`` egos of :func:`routes` (libsumo); their ids."""
    import libsumo as c
    import sumolib

    from sumo_acodwa.sim import backend as be

    rts = routes(n, seed, per_route, ahead)
    c.start([sumolib.checkBinary("sumo"), "-c", str(SCENARIO), *be.SUMO_DEFAULTS, "--seed", str(seed),
             "--no-warnings", "true"])
    c.vehicletype.copy("DEFAULT_VEHTYPE", TYPE)
    c.vehicletype.setLength(TYPE, 4.5)
    c.vehicletype.setWidth(TYPE, 1.8)
    c.vehicletype.setMaxSpeed(TYPE, 13.89)
    ids = []
    for i, (r, pos) in enumerate(rts):
        vid = f"auto_{i}"
        c.route.add(f"r_{vid}", r)
        c.vehicle.add(vid, f"r_{vid}", typeID=TYPE, depart=f"{2.0 * i / max(n, 1):.1f}", departLane="best",
                      departPos=f"{pos:.1f}", departSpeed="0")
        ids.append(vid)
    return ids


def drivers(c: Any, ids: list[str], agents_mode: bool, seed: int) -> tuple[Callable[[], None], Callable[[], list]]:
    """The egos' driver: a Fleet, or (``agents_mode``) a plain loop of EgoAgents; (step all, all agents)."""
    from sumo_acodwa.sim.agent import EgoAgent

    if agents_mode:
        agent_list = [EgoAgent(c, vid) for vid in ids]

        def step_all() -> None:
            for a in agent_list:
                a.step()

        return step_all, lambda: agent_list
    from sumo_acodwa.sim.fleet import Fleet
    fleet = Fleet(c, automate={TYPE: 1.0}, seed=seed)
    return fleet.step, lambda: fleet.agents


def _declined(agents: list) -> dict[str, int]:
    """The cruise steps the agents' controllers declined so far, by why (``Cruise.declined``; a
    checkout without it: none)."""
    out: dict[str, int] = {}
    for a in agents:
        cr = getattr(a.ctrl, "cruise", None) if a.ctrl is not None else None
        for k, v in getattr(cr, "declined", {}).items():
            out[k] = out.get(k, 0) + v
    return out


def child(n: int, sim_s: float, seed: int, agents_mode: bool, profile: str | None,
          profile_setup: bool = False, per_route: int = 1, ahead: bool = True) -> dict:
    """One N: the run as the module doc says; returns its row."""
    import libsumo as c

    step_all, all_agents = drivers(c, start(n, seed, per_route, ahead), agents_mode, seed)
    prof = cProfile.Profile() if profile else None
    if prof is not None and profile_setup:
        prof.enable()
    t0, c0 = time.perf_counter(), time.process_time()
    # setup: until every ego drives (or has ended), at most 60 simulated seconds
    while c.simulation.getTime() < 60.0:
        step_all()
        ags = all_agents()
        if len(ags) == n and all(a.done or a._phase == "driving" for a in ags):
            break
        c.simulationStep()
    setup_s, setup_cpu = time.perf_counter() - t0, time.process_time() - c0
    t_start = c.simulation.getTime()
    compute: list[float] = []
    cruised = 0
    driving: list[int] = []
    agent_s = sumo_s = 0.0
    seen = {id(a): len(a.stats.compute_ms) + len(a.stats.replan_ms) for a in all_agents()}
    digest = hashlib.sha1()
    declined0 = _declined(all_agents())
    if prof is not None and profile_setup:
        prof.disable()
        prof.dump_stats(profile + ".setup")
        prof = cProfile.Profile()
    if prof is not None:
        prof.enable()
    t1, c1 = time.perf_counter(), time.process_time()
    while c.simulation.getTime() < t_start + sim_s - 1e-9:
        s0 = time.perf_counter()
        c.simulationStep()
        s1 = time.perf_counter()
        step_all()
        agent_s += time.perf_counter() - s1
        sumo_s += s1 - s0
        live = [a for a in all_agents() if not a.done]
        driving.append(len(live))
        for a in live:
            if a.last_row is not None and len(a.stats.compute_ms) + len(a.stats.replan_ms) > seen.get(id(a), 0):
                compute.append(float(a.last_row["compute_ms"]))
                cruised += a.last_row.get("recovery") == "cruise"
                r = a.last_row
                digest.update(repr((a.ego_id, r.get("time_s"), r.get("x_m"), r.get("y_m"), r.get("yaw_rad"),
                                    r.get("speed_mps"), r.get("cmd_x_m"), r.get("cmd_y_m"))).encode())
                seen[id(a)] = len(a.stats.compute_ms) + len(a.stats.replan_ms)
    wall, cpu = time.perf_counter() - t1, time.process_time() - c1
    declined = {k: v - declined0.get(k, 0) for k, v in _declined(all_agents()).items()}
    if prof is not None:
        prof.disable()
        prof.dump_stats(profile)
    steps = max(len(driving), 1)
    ends: dict[str, int] = {}
    for a in all_agents():
        ends[a.end_reason or "driving"] = ends.get(a.end_reason or "driving", 0) + 1
    hits = [f"{a.ego_id}:{a.last_row.get('collision', '')}" for a in all_agents()
            if a.end_reason == "collision" and a.last_row is not None]
    # how far each driving ego ends from the route it follows (its last step's trace), those beyond 1 m by name
    devs = {a.ego_id: float(a._cmd.trace.route_dev_m) for a in all_agents()
            if not a.done and getattr(a, "_cmd", None) is not None}
    off = sorted(((v, k) for k, v in devs.items() if v > 1.0), reverse=True)
    # the egos whose first route follows their route's lanes (the Hybrid A* found no way along the grid route)
    lanes_first = [a.ego_id for a in all_agents() if a.ctrl is not None and a.ctrl.first_route is not None
                   and a.ctrl.first_route.planner.endswith("+lanes")]
    pool = next((a.edge_tiles for a in all_agents() if getattr(a, "edge_tiles", None) is not None), None)
    edge_tiles = "" if pool is None else f"{pool.tiles_in_use} ({pool.shared} taken, {pool.worst_m:.0e} m)"
    c.close()
    cs = sorted(compute)
    return dict(n=n, mode="agents" if agents_mode else "fleet", setup_s=round(setup_s, 1),
                setup_cpu_s=round(setup_cpu, 1), sim_s=round(len(driving) * 0.1, 1), wall_s=round(wall, 2),
                rtf=round(len(driving) * 0.1 / wall, 2), rtf_cpu=round(len(driving) * 0.1 / max(cpu, 1e-9), 2), cpu_s=round(cpu, 1),
                egos=round(sum(driving) / steps, 1),
                mean_ms=round(sum(cs) / len(cs), 2) if cs else math.nan,
                p99_ms=round(cs[min(len(cs) - 1, int(0.99 * len(cs)))], 2) if cs else math.nan,
                max_ms=round(cs[-1], 1) if cs else math.nan, cruise_pct=round(100.0 * cruised / max(len(cs), 1)),
                declined=", ".join(f"{k} {v}" for k, v in sorted(declined.items(), key=lambda kv: -kv[1])[:3] if v),
                agent_ms=round(1e3 * agent_s / steps, 1), sumo_ms=round(1e3 * sumo_s / steps, 1),
                rss_mb=round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024), edge_tiles=edge_tiles, ends=ends,
                contacts=" ".join(hits), poses=digest.hexdigest()[:10],
                dev_mean_m=round(sum(devs.values()) / len(devs), 2) if devs else math.nan,
                off_route=" ".join(f"{k}:{v:.1f}" for v, k in off), lanes_first=" ".join(lanes_first))


COLUMNS = ("n", "mode", "setup_s", "setup_cpu_s", "sim_s", "wall_s", "rtf", "rtf_cpu", "cpu_s", "egos", "mean_ms", "p99_ms", "max_ms", "cruise_pct",
           "declined", "agent_ms",
           "sumo_ms", "rss_mb", "edge_tiles", "ends", "contacts", "poses", "dev_mean_m", "off_route",
           "lanes_first")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--egos", type=int, nargs="+", default=[1, 10, 50, 100])
    ap.add_argument("--sim-s", type=float, default=10.0, help="simulated seconds measured after the setup")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--agents", action="store_true", help="a plain loop of EgoAgents (no Fleet)")
    ap.add_argument("--profile", help="cProfile the measured phase into this file (one N)")
    ap.add_argument("--profile-setup", action="store_true", help="with --profile: the setup phase too, into FILE.setup")
    ap.add_argument("--per-route", type=int, default=1,
                    help="egos per route (a flow's vehicles on one route; 1: every ego its own route)")
    ap.add_argument("--routes", choices=("ahead", "any"), default="ahead",
                    help="ahead: routes that never drive a street back the way they came (default); any: every "
                         "shortest path of 150-700 m (a goal may lie back along the start street)")
    ap.add_argument("--child", type=int, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child is not None:
        print("ROW " + json.dumps(child(args.child, args.sim_s, args.seed, args.agents, args.profile,
                                             args.profile_setup, args.per_route, args.routes == "ahead")))
        return 0
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    for n in args.egos:
        cmd = [sys.executable, __file__, "--child", str(n), "--sim-s", str(args.sim_s), "--seed", str(args.seed)]
        cmd += ["--agents"] if args.agents else []
        cmd += ["--profile", args.profile] if args.profile else []
        cmd += ["--profile-setup"] if args.profile_setup else []
        cmd += ["--per-route", str(args.per_route)] if args.per_route != 1 else []
        cmd += ["--routes", args.routes]
        r = subprocess.run(cmd, capture_output=True, text=True)
        rows = [ln[4:] for ln in r.stdout.splitlines() if ln.startswith("ROW ")]
        if not rows:
            print(f"| {n} | failed: {r.stderr.strip()[-300:]} |")
            continue
        row = json.loads(rows[0])
        print("| " + " | ".join(str(row.get(k, "")) for k in COLUMNS) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
