"""Several simulations in one process (libsumo), against real SUMO: a run leaves nothing pending for
the next one. libsumo keeps a ``moveToXY`` not yet applied when the simulation is closed and applies
it at the first step of the next simulation, to the vehicle of that id there (sim/scene.py,
``moves_pending``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_acodwa import Config
from sumo_acodwa.sim import backend as be
from sumo_acodwa.sim.cosim import RunOptions, run_scenario
from sumo_acodwa.sim.scene import moves_pending

DATA = Path(__file__).resolve().parent / "data" / "fleet"
FLEET = DATA / "fleet.sumocfg"
QUEUE = DATA / "queue.sumocfg"


def _start(cfg_path: Path):
    import libsumo
    import sumolib
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg_path), *be.SUMO_DEFAULTS, "--seed", "42"])
    return libsumo


def _ids_after_two_steps() -> tuple[str, ...]:
    """queue.sumocfg's vehicles after two steps: its flow's first vehicle, auto.0, has departed."""
    c = _start(QUEUE)
    try:
        c.simulationStep()
        c.simulationStep()
        return tuple(sorted(c.vehicle.getIDList()))
    finally:
        c.close()


@pytest.mark.sumo
def test_sumo_applies_a_pending_move_to_the_next_simulations_vehicle(monkeypatch):
    """The SUMO behaviour the runs guard against: auto.0 moved and the simulation closed before the
    next step, the next simulation's auto.0 is gone from the network after its first steps (with the
    step before closing, it is there). Should a SUMO release stop doing this, this test says so."""
    import sumo_acodwa.sim.scene as scene
    monkeypatch.setattr(scene, "_COMMANDED", {})   # other tests' commands: the suite's guard reads them
    for pending in (True, False):
        c = _start(QUEUE)
        for _ in range(5):
            c.simulationStep()
        x, y = c.vehicle.getPosition("auto.0")
        c.vehicle.moveToXY("auto.0", "", 0, x + 1.0, y, 90.0, 2)
        if not pending:
            c.simulationStep()
        c.close()
        assert ("auto.0" in _ids_after_two_steps()) is (not pending)


@pytest.mark.sumo
def test_a_fleet_run_ended_by_its_end_time_leaves_no_move_for_the_next_simulation(tmp_path):
    """A fleet run stopped by --end while its agents drive (they have just moved): run_scenario steps
    once more before closing, so the next simulation's vehicles of the same ids are all there
    (before, the queue's auto.0 vanished at its departure and its agent waited for it until the end)."""
    res = run_scenario(RunOptions(FLEET, tmp_path / "o", plot=False, automate={"car": 0.25},
                                  sumo_args=["--end", "4"]), Config())
    assert {s["ego"] for s in res.summaries} >= {"auto.0"}
    assert all(s["end_reason"] == "end_time" for s in res.summaries)
    import libsumo
    assert not moves_pending(libsumo)
    assert _ids_after_two_steps() == ("auto.0", "block", "lead")


@pytest.mark.sumo
def test_the_next_simulation_on_the_same_network_gets_a_shared_world_of_its_own(tmp_path):
    """A fleet run on fleet.sumocfg ended by --end leaves its agents in its SharedWorld (egos, their ways);
    queue.sumocfg, on the same network with no POIs or polygons, started in the same process, gets a new
    world (SUMO's time went back), empty of them, which its own egos then share for the whole run."""
    import libsumo

    from sumo_acodwa.sim.agent import _WORLDS, backend_of, shared_world
    run_scenario(RunOptions(FLEET, tmp_path / "o", plot=False, automate={"car": 0.25},
                            sumo_args=["--end", "4"]), Config())
    old = _WORLDS[id(libsumo)][2]
    assert "auto.0" in old.egos
    c = _start(QUEUE)
    try:
        b = backend_of(c)
        new = shared_world(b)
        assert new is not old and not new.egos and not new.ways
        assert new.net_file.resolve() == old.net_file.resolve()
        for _ in range(20):
            c.simulationStep()
        assert shared_world(b) is new          # later in the same simulation: the same world
    finally:
        c.close()


@pytest.mark.sumo
def test_a_closed_simulations_commands_are_not_the_next_ones():
    """A scene's last command is kept by connection, and libsumo is one module for every simulation: a move
    commanded at t = 0.1 s and stepped (nothing pending at the close) was read in the next simulation, at its own
    t = 0.1 s, as a move pending there (tests/test_real_networks.py's gzipped-network test failed the suite's
    guard for another test's command in its xdist worker). Closing forgets them: ``Backend.close`` and, for a
    script that closes libsumo itself, ``forget_commands``."""
    import sumo_acodwa.sim.scene as scene

    for close in ("backend", "script"):
        b = be.start(["-c", str(QUEUE), *be.SUMO_DEFAULTS, "--seed", "42"])
        c = b.conn
        c.simulationStep()                                       # t = 0.1 s
        scene._COMMANDED.setdefault(id(c), {})["auto.x"] = scene.Commanded(0.1, 1.0, 0.0, 0.0, 0.0, 0.0)
        assert moves_pending(c)
        c.simulationStep()                                       # applied
        assert not moves_pending(c)
        if close == "backend":
            b.close()
        else:
            b._closed = True
            c.close()              # the suite's guard (tests/conftest.py) forgets them, as a script would
            scene.forget_commands(c)
        assert id(c) not in scene._COMMANDED
        c2 = _start(QUEUE)
        try:
            c2.simulationStep()                                  # t = 0.1 s again
            assert not moves_pending(c2)
        finally:
            c2.simulationStep()
            c2.close()


def test_backend_close_forgets_its_connections_commands():
    """``Backend.close`` itself forgets (in the suite libsumo's close is wrapped by the guard, which forgets too)."""
    import sumo_acodwa.sim.scene as scene

    class Conn:
        def close(self) -> None:
            pass

    conn = Conn()
    scene._COMMANDED[id(conn)] = {"auto.x": scene.Commanded(0.1, 1.0, 0.0, 0.0, 0.0, 0.0)}
    be.Backend(conn, RuntimeError, "stub").close()
    assert id(conn) not in scene._COMMANDED


@pytest.mark.sumo
def test_closing_an_agent_forgets_its_last_command_unless_its_move_is_pending():
    """A script's agent closed after a simulation step leaves no command behind for the next simulation the
    process runs (its last move at t = 0.3 s read there at its own t = 0.3 s as pending, or as a vehicle another
    scene commands); one closed with its move still pending keeps it, so that ``pending_move`` still asks for the
    step that applies it."""
    import sumo_acodwa.sim.scene as scene
    from sumo_acodwa import EgoAgent

    c = _start(Path(__file__).resolve().parents[1] / "scenarios" / "corridor_dense" / "corridor_dense.sumocfg")
    try:
        agent = EgoAgent(c, "ego", config=Config())
        while c.simulation.getTime() < 0.25 or agent.waiting:
            agent.step()
            c.simulationStep()
        agent.step()                                   # a move commanded, not yet stepped
        assert agent.pending_move and "ego" in scene._COMMANDED.get(id(c), {})
        c.simulationStep()
        assert not agent.pending_move and "ego" in scene._COMMANDED.get(id(c), {})
        agent.close()
        assert "ego" not in scene._COMMANDED.get(id(c), {})

        other = EgoAgent(c, "ego", config=Config())
        other.step()                                   # it takes the vehicle over and moves it
        assert other.pending_move
        other.close()
        assert other.pending_move and "ego" in scene._COMMANDED.get(id(c), {})
        c.simulationStep()
    finally:
        c.close()
