"""``vehicle.length_m`` / ``vehicle.width_m`` set to other than their defaults are what runs: the SUMO
ego is given them, and the planner plans with them; at their defaults the vType's size stays."""

from __future__ import annotations

from pathlib import Path

import pytest
from traci_session import end_agent, start_sumo

from sumo_acodwa import EgoAgent
from sumo_acodwa.config import Config
from sumo_acodwa.paramdoc import documented_toml
from sumo_acodwa.sim.agent import resize_ego

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parent.parent
PAPER3 = ROOT / "scenarios" / "paper_3" / "paper_3.sumocfg"


def planned(cfg: Config) -> tuple[EgoAgent, object]:
    conn = start_sumo(PAPER3)
    agent = EgoAgent(conn, "ego", config=cfg)
    for _ in range(100):
        agent.step()
        if agent.ctrl is not None and agent.ctrl.route is not None:
            break
        conn.simulationStep()
    if agent.ctrl is None or agent.ctrl.route is None:
        end_agent(agent, conn)
        conn.close()
        pytest.fail("the agent planned no route in 100 steps")
    return agent, conn


def test_a_width_and_length_set_in_the_config_are_given_to_the_sumo_ego_and_planned_with():
    cfg = Config().with_overrides({"planner.global_planner": "astar", "planner.refine": "none", "vehicle.width_m": 2.2,
                                   "vehicle.length_m": 4.8})
    agent, c = planned(cfg)
    try:
        assert c.vehicle.getWidth("ego") == 2.2 and c.vehicle.getLength("ego") == 4.8
        assert (agent.scene.width, agent.scene.length) == (2.2, 4.8)
        assert (agent.snap.ego.width, agent.snap.ego.length) == (2.2, 4.8)
        assert agent.ctrl.costmap.inflation_m(agent.ctrl.vehicle(agent.snap)) == pytest.approx(0.5 * 2.2 + cfg.map.min_clearance_m)
    finally:
        end_agent(agent, c)
        c.close()
    # config.toml records them as changed and says what that does
    toml = documented_toml(cfg)
    assert "the SUMO vehicle is then given it); valid [0.3, 5]; default 1.8  (CHANGED)\nwidth_m = 2.2\n" in toml


def test_at_the_defaults_the_vtypes_size_stays():
    """(Without SUMO: this needs no simulation.)"""
    calls = []

    class Vehicle:
        def setWidth(self, ego, w):
            calls.append(("width", ego, w))

        def setLength(self, ego, v):
            calls.append(("length", ego, v))

    class Conn:
        vehicle = Vehicle()

    resize_ego(Conn(), "ego", Config())
    assert calls == []
    resize_ego(Conn(), "ego", Config().with_overrides({"vehicle.width_m": 2.0}))
    assert calls == [("width", "ego", 2.0)]
