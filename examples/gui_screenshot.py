"""A sumo-gui screenshot of the planner at work: the route, the chosen trajectory, the ego's state.

Runs a scenario in sumo-gui (through traci) with one :class:`sumo_acodwa.EgoAgent` that draws
(``draw=True``, what ``run --gui`` does: sim/view.py), follows the ego with the view at a zoom
that shows the field around it, and saves sumo-gui's view after ``--step`` control steps with
``gui.screenshot``. sumo-gui needs a display; without one, under Xvfb::

    xvfb-run -s "-screen 0 1280x900x24" python examples/gui_screenshot.py docs/img/gui.png

    python examples/gui_screenshot.py OUT.png [--scenario corridor_dense] [--step 90] [--zoom 350]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import sumolib
import traci

from sumo_acodwa import EgoAgent
from sumo_acodwa.sim import backend as be

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="the PNG to write")
    ap.add_argument("--scenario", default="corridor_dense", help="a folder under scenarios/ (default corridor_dense)")
    ap.add_argument("--ego", default="ego")
    ap.add_argument("--step", type=int, default=90, help="control steps before the screenshot (default 90)")
    ap.add_argument("--zoom", type=float, default=350.0, help="sumo-gui zoom in percent (default 350)")
    ap.add_argument("--size", default="1280,900", help="window size W,H in pixels (default 1280,900)")
    args = ap.parse_args()
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        print("gui_screenshot: sumo-gui needs a display; run under xvfb-run -s \"-screen 0 1280x900x24\"",
              file=sys.stderr)
        return 2
    cfg = SCENARIOS / args.scenario / f"{args.scenario}.sumocfg"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    traci.start([sumolib.checkBinary("sumo-gui"), "-c", str(cfg), *be.SUMO_DEFAULTS, "--seed", "42",
                 "--window-size", args.size, "--start", "--quit-on-end", "--delay", "0"])
    try:
        agent = EgoAgent(traci, args.ego, seed=42, draw=True)
        tracked = shot = False
        while not agent.done and not shot:
            agent.step()              # observe, plan, draw, moveToXY
            if not tracked and args.ego in traci.vehicle.getIDList():
                traci.gui.trackVehicle("View #0", args.ego)
                traci.gui.setSchema("View #0", "real world")   # light ground, vehicles drawn to their size
                traci.gui.setZoom("View #0", args.zoom)
                tracked = True
            if agent.stats.steps >= args.step and not agent.done:
                traci.gui.screenshot("View #0", str(args.out.resolve()))
                shot = True
            traci.simulationStep()    # sumo-gui saves a screenshot at the end of the step it was asked in
        if not shot:
            print(f"gui_screenshot: the episode ended ({agent.end_reason}) before step {args.step}", file=sys.stderr)
            return 1
        agent.close()
    finally:
        traci.close()
    print(f"{args.out}: {args.scenario} after {args.step} steps, ego {agent.view.state if agent.view else ''}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
