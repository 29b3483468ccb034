"""A flow's automated vehicles departing at one place to one goal plan their first route once
(planning/planners.py ``first_plan``), and each gets the route it would have planned alone: against
real SUMO, on tests/data/fleet (three vehicles of a marked flow, departPos 110, one route)."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_acodwa import Fleet
from sumo_acodwa.planning import planners
from sumo_acodwa.planning.costmap import Costmap
from tests.test_fleet import FLEET, _start, flow_agents


def _first_routes(monkeypatch: pytest.MonkeyPatch, share: bool) -> tuple[int, list]:
    """(colonies run, per flow ego: its first route, its random stream's state after planning, its
    shared entry) of the flow's three vehicles, with or without the table of first plans."""
    runs = [0]
    real = planners.aco_route

    def counted(*a, **k):  # type: ignore[no-untyped-def]
        runs[0] += 1
        return real(*a, **k)

    monkeypatch.setattr(planners, "aco_route", counted)
    if not share:
        monkeypatch.setattr(Costmap, "shared_plans", lambda self: None)
    c = _start(FLEET)
    try:
        fleet = Fleet(c)
        ags = flow_agents(c, fleet)
        out = [(a.ctrl.first_route, a.ctrl.rng.bit_generator.state, a.ctrl._shared_plan) for a in ags]
        fleet.close()
    finally:
        c.close()
    monkeypatch.undo()
    return runs[0], out


@pytest.mark.sumo
def test_a_flows_vehicles_at_one_start_plan_once_and_get_their_own_route(monkeypatch):
    shared_runs, shared = _first_routes(monkeypatch, True)
    alone_runs, alone = _first_routes(monkeypatch, False)
    assert len(shared) == len(alone) == 3
    assert alone_runs == 3 and shared_runs == 1           # one colony for the three
    assert shared[1][2] is shared[0][2] is shared[2][2] is not None
    for (r, state, _), (r0, state0, _) in zip(shared, alone):
        for name in ("waypoints", "cells", "curve", "poses", "directions"):
            assert np.array_equal(getattr(r, name), getattr(r0, name)), name
        assert r.planner == r0.planner and r.best_iteration == r0.best_iteration
        assert state == state0                              # the stream goes on as after its own plan
        assert not r.waypoints.flags.writeable              # shared: read-only
