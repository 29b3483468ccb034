"""The vehicles' variables a fleet's agents share (sim/scene.py ``StepVehicles``, issue 29 scale), against
real SUMO: each agent's context subscription asks SUMO for the ids in range alone, the variables come from
one junction subscription read once a step, and every context an agent reads is, vehicle for vehicle and
value for value, the one its own subscription of the nine variables gives (the same run without sharing);
the agents drive the same. A car the script removes does not fail SUMO's next step."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.scene import StepVehicles

pytestmark = pytest.mark.sumo

FLEET = Path(__file__).resolve().parent / "data" / "fleet" / "fleet.sumocfg"


def _run(share: bool, remove_at: float = -1.0) -> tuple[list[Any], list[Any], int]:
    """fleet.sumocfg for 12 s: every agent's context after each fleet step and its row; with ``share`` the
    fleet's :class:`StepVehicles` (else each scene its own nine-variable subscription); ``remove_at``: the
    script removes the car ``human.0`` then. Also how many agent steps read the shared variables."""
    import libsumo as c
    import sumolib
    c.start([sumolib.checkBinary("sumo"), "-c", str(FLEET), *be.SUMO_DEFAULTS, "--seed", "42"])
    contexts: list[Any] = []
    rows: list[Any] = []
    shared = 0
    try:
        fleet = Fleet(c)
        assert isinstance(fleet.vehicles, StepVehicles)
        if not share:
            fleet._share_vehicles = lambda: None     # type: ignore[method-assign]
        while not fleet.done and c.simulation.getTime() < 12.0:
            fleet.step()
            t = c.simulation.getTime()
            for vid, a in sorted(fleet.active.items()):
                if a.scene is None or a.last_row is None:
                    continue
                ctx = a.scene.context()
                contexts.append((t, vid, [(v, sorted(var.items())) for v, var in ctx.items()]))
                rows.append((t, vid, a.last_row["x_m"], a.last_row["y_m"], a.last_row["speed_mps"]))
                if a.scene.vehicles is not None:
                    shared += 1
                    # SUMO evaluates no variable for this ego's context: ids alone
                    assert all(not var for var in c.vehicle.getContextSubscriptionResults(vid).values())
            if abs(t - remove_at) < 1e-6:
                assert any(v == "human.0" for _, _, ctx in contexts[-3:] for v, _ in ctx)
                c.vehicle.remove("human.0")
            c.simulationStep()
        # every vehicle an agent read came from the junction's results, none by its own variables
        assert fleet.vehicles.read_alone == 0 and (fleet.vehicles.range_m > 0.0) is share
        fleet.close()
        if fleet.pending_move:
            c.simulationStep()
        assert fleet.vehicles.range_m == 0.0     # (closed: SUMO no longer gathers the junction's vehicles)
    finally:
        c.close()
    return contexts, rows, shared


def test_shared_variables_are_each_agents_own():
    """Three automated vehicles east, three cars SUMO drives west on one street: with the shared variables
    every agent's context is the one its own nine-variable subscription gives, at every step, and the
    agents' rows are the same; without sharing no agent reads them."""
    own, own_rows, none = _run(False)
    got, got_rows, shared = _run(True)
    assert none == 0 and shared > 100, shared
    assert len(got) == len(own) and sum(len(ctx) for _, _, ctx in own) > 300
    for a, b in zip(got, own):
        assert a == b
    assert got_rows == own_rows


def test_a_car_the_script_removes_ends_nothing():
    """The script removes a car every agent sees (``vehicle.remove``): SUMO's next step runs (a
    subscription of that vehicle's own would fail it in SUMO 1.28) and the car is in no context after."""
    got, _, shared = _run(True, remove_at=6.0)
    assert shared > 100
    after = [ctx for t, _, ctx in got if t > 6.05]
    assert after and not any(v == "human.0" for ctx in after for v, _ in ctx)
