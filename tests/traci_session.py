"""SUMO through traci for the tests that must not share this process's libsumo session (a libsumo
session after another in the same process has crashed SUMO in its first steps)."""

from __future__ import annotations

import itertools

from sumo_acodwa import EgoAgent
from sumo_acodwa.sim import backend as be

_labels = itertools.count()


def start_sumo(cfg_path):
    """SUMO as its own process on ``cfg_path``, through a labelled traci connection."""
    import sumolib
    import traci
    label = f"traci-session-{next(_labels)}"
    traci.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS], label=label)
    return traci.getConnection(label)


def end_agent(agent: EgoAgent, conn) -> None:
    """End an agent left mid-run before its session closes (remove its vehicle, one step: "vehicle
    left"), so its threads and subscriptions are gone when its session closes."""
    if not agent.done and agent.ego_id in conn.vehicle.getIDList():
        conn.vehicle.remove(agent.ego_id)
        agent.step()
