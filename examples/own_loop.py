"""Your own libsumo loop, two vehicles driven by the planner.

The script owns the simulation: it starts SUMO on the ``two_egos`` scenario, adds SUMO traffic
of its own, hands the vehicles ``ego_a`` and ``ego_b`` to two :class:`sumo_acodwa.EgoAgent` and
calls ``simulationStep()`` itself until both agents are done. Then it prints both summaries
(the keys of a ``summary.csv`` row, docs/outputs.md).

    python examples/own_loop.py [--out DIR]     # DIR: one steps CSV per ego
"""

from __future__ import annotations

import argparse
from pathlib import Path

import libsumo
import sumolib

from sumo_acodwa import EgoAgent

SCENARIO = Path(__file__).resolve().parent.parent / "scenarios" / "two_egos" / "two_egos.sumocfg"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, help="folder for steps.<ego>.csv (default: no CSV)")
    args = ap.parse_args()
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)

    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(SCENARIO), "--no-step-log", "true",
                   "--collision.action", "none", "--seed", "42"])   # contacts: the agents check them exactly
    try:
        # the user's own traffic: a car crossing the plaza behind the egos, added before they start
        libsumo.vehicle.add("visitor", "r_plaza", typeID="traffic_car", depart="3", departPos="0",
                            departSpeed="2")
        agents = [EgoAgent(libsumo, ego, seed=42,
                           steps_csv=args.out / f"steps.{ego}.csv" if args.out else None)
                  for ego in ("ego_a", "ego_b")]
        while not all(a.done for a in agents):
            for a in agents:
                a.step()          # read the surroundings, plan, moveToXY
            libsumo.simulationStep()
            if libsumo.simulation.getTime() > 120.0:   # the user's own time limit
                for a in agents:
                    a.close()
    finally:
        libsumo.close()
    for a in agents:
        s = a.summary()
        print(f"{a.ego_id}: {a.end_reason} after {s['steps']} steps, path {s['path_length_m']:.1f} m, "
              f"min clearance {s['min_clearance_m']:.2f} m")
        print("  " + ", ".join(f"{k}={v}" for k, v in s.items()))
    return 0 if all(a.end_reason == "goal" for a in agents) else 1


if __name__ == "__main__":
    raise SystemExit(main())
