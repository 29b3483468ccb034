"""real_berlin with vehicles of the vType ``auto`` added on given routes, for the fleet and cruise tests."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from sumo_acodwa.sim import backend as be

BERLIN = Path(__file__).resolve().parent.parent / "scenarios" / "real_berlin" / "real_berlin.sumocfg"
LENGTH, WIDTH = 4.5, 1.8


def start_berlin(routes: dict[str, list[str]], depart_s: Callable[[str], float]) -> Any:
    """libsumo on real_berlin (seed 1) with the vType ``auto`` (4.5 m x 1.8 m, 13.89 m/s) and a vehicle of it on each
    of ``routes``, departing at ``depart_s(vid)`` [s], 10 m along its first edge, from a stand."""
    import libsumo as c
    import sumolib

    c.start([sumolib.checkBinary("sumo"), "-c", str(BERLIN), *be.SUMO_DEFAULTS, "--seed", "1", "--no-warnings", "true"])
    c.vehicletype.copy("DEFAULT_VEHTYPE", "auto")
    c.vehicletype.setLength("auto", LENGTH)
    c.vehicletype.setWidth("auto", WIDTH)
    c.vehicletype.setMaxSpeed("auto", 13.89)
    for vid, edges in routes.items():
        c.route.add(f"r_{vid}", edges)
        c.vehicle.add(vid, f"r_{vid}", typeID="auto", depart=f"{depart_s(vid):.1f}", departLane="best",
                      departPos="10.0", departSpeed="0")
    return c


def drive_pair(c: Any, pair: tuple[str, str], until_s: float,
               each: Callable[[Any], None] | None = None) -> tuple[list[float], int, dict[str, dict[str, int]]]:
    """A fleet (every ``auto`` automated, seed 1) driven on connection ``c`` to ``until_s`` [s], closed after:
    the exact gaps between the two vehicles of ``pair`` after each step both are in, the agents' steps with a
    contact, and each agent's cruise declines by reason. ``each(fleet)`` runs after every fleet step."""
    from sumo_bodies import body_gap

    from sumo_acodwa import Fleet

    fleet = Fleet(c, automate={"auto": 1.0}, seed=1)
    gaps: list[float] = []
    hits = 0
    while c.simulation.getTime() < until_s:
        fleet.step()
        if each is not None:
            each(fleet)
        hits += sum(bool(a.last_row and a.last_row["collision"]) for a in fleet.active.values())
        c.simulationStep()
        if set(pair) <= set(c.vehicle.getIDList()):
            gaps.append(body_gap(c, *pair))
    declined = {a.ego_id: dict(a.ctrl.cruise.declined) for a in fleet.agents if a.ctrl is not None}
    fleet.close()
    return gaps, hits, declined
