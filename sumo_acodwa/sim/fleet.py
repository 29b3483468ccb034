"""Automated vehicles as traffic: an :class:`EgoAgent` for every automated vehicle as it departs.

::

    import libsumo
    from sumo_acodwa import Fleet

    libsumo.start(["sumo", "-c", "city.sumocfg"])
    fleet = Fleet(libsumo, automate={"car": 0.25}, seed=7, steps_csv="steps.csv")
    while not fleet.done:
        fleet.step()              # new agents for the vehicles that departed, every agent steps
        libsumo.simulationStep()
    fleet.close()
    rows = fleet.summaries()      # one summary.csv row per automated vehicle

A vehicle is automated when it carries ``<param key="acodwa" value="1"/>`` itself or through its
vType (``marked=True``), or when its vType is a key of ``automate`` and its share pick is below that
share: :func:`share_pick` of (seed, vehicle id), uniform in [0, 1), so a run is reproducible and
a larger share automates a superset of a smaller one's vehicles. The vehicles of flows and trips,
and any that depart later, are found through SUMO's departed ids; call :meth:`Fleet.step` once
per simulation step (the departures of a skipped step are not seen).

Each agent's goal is its vehicle's ``goal`` param, else the end of its route; its start its
``start`` param, else where SUMO puts it. At the goal the vehicle leaves the network or is handed
back to SUMO's driver (``run.at_goal``); a vehicle SUMO removes, teleports or lets arrive ends its
agent with ``end_reason`` "vehicle left" and ``end_detail`` saying how. An agent whose vehicle
cannot be planned for (a goal off the drivable area, no path) ends with ``end_reason`` "error"
and its message, its vehicle handed back to SUMO; the other agents drive on. An agent that ends
stuck (or out of its gap-wait time) takes its vehicle out of the way, as SUMO's time-to-teleport
does with a stuck car: by default it leaves the network (``run.on_stuck = "remove"``, ``end_detail``
"removed"), else it is handed back to SUMO's driver ("release") or stands where it stopped ("hold"):
one stuck agent held there holds every car queued behind it until the end. An agent that ends on a
contact or on an internal error (or stuck, with "hold") leaves its vehicle standing where it stopped,
held at its pose every step (:meth:`EgoAgent.keep_standing`) until SUMO no longer has it.

All agents share the connection's :class:`~sumo_acodwa.sim.agent.SharedWorld` (the network, POIs
and polygons, the drivable areas), the fleet's road-edge tiles (:attr:`Fleet.edge_tiles`, made for the
network's bounds with the first agent: each agent's static layer holds its road edge there, a tile two
agents' corridors have alike once; planning/clearance_field.py ``EdgeTiles``) and see each other as
moving vehicles. ``steps_csv``: every
agent's rows in one file, with an ``ego_id`` column first (docs/outputs.md).
"""

from __future__ import annotations

import hashlib
import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from sumo_acodwa.config import Config
from sumo_acodwa.errors import InputError
from sumo_acodwa.metrics.records import STEP_COLUMNS, RowWriter
from sumo_acodwa.planning.clearance_field import EdgeTiles
from sumo_acodwa.sim.agent import AUTOMATED_PARAM, EgoAgent, backend_of, shared_world
from sumo_acodwa.sim.fleet_junction import Crossings
from sumo_acodwa.sim.memory import release_freed
from sumo_acodwa.sim.scene import StepVehicles, moves_pending

log = logging.getLogger(__name__)

#: the columns of a fleet's long steps.csv: ``ego_id``, then steps.csv's
FLEET_STEP_COLUMNS = ["ego_id", *STEP_COLUMNS]


def share_pick(seed: int, vehicle_id: str) -> float:
    """A number in [0, 1) fixed by (seed, vehicle id): a vehicle of an automated vType is
    automated when this is below the vType's share."""
    h = hashlib.sha256(f"{seed}\0{vehicle_id}".encode()).digest()
    return int.from_bytes(h[:8], "big") / 2.0 ** 64


def parse_automate(specs: list[str] | tuple[str, ...]) -> dict[str, float]:
    """``--automate TYPE[=SHARE]`` values as {vType: share} (share default 1; a fraction in [0, 1]
    or a percentage ``25%``); InputError names a bad one."""
    out: dict[str, float] = {}
    for spec in specs:
        name, eq, raw = spec.partition("=")
        name = name.strip()
        if not name:
            raise InputError(f"--automate {spec!r}: give a vType id, e.g. --automate car=0.25")
        share = 1.0
        if eq:
            txt = raw.strip()
            try:
                share = float(txt[:-1]) / 100.0 if txt.endswith("%") else float(txt)
            except ValueError:
                share = math.nan
            if not 0.0 <= share <= 1.0:
                raise InputError(f"--automate {spec!r}: the share must be a number in [0, 1] (or 0%..100%)")
        if name in out:
            raise InputError(f"--automate names vType {name!r} twice")
        out[name] = share
    return out


class Fleet:
    """Makes an :class:`EgoAgent` for every automated vehicle as it departs and steps them all (module doc)."""

    def __init__(self, conn: Any, config: Config | None = None, seed: int = 42, *,
                 automate: Mapping[str, float] | None = None, marked: bool = True,
                 end_time_s: float = math.inf, steps_csv: str | Path | None = None, scenario: str = "",
                 net_file: str | Path | None = None, draw: bool = False) -> None:
        """``automate``: {vType id: share in [0, 1]}; ``marked``: automate the vehicles marked with
        the ``acodwa`` param. ``end_time_s``, ``scenario``, ``net_file``, ``draw``: as
        :class:`EgoAgent`'s, for every agent. ``steps_csv``: one long steps file of all agents."""
        self.b = backend_of(conn)
        self.conn = self.b.conn
        self.cfg = config or Config()
        self.seed = seed
        self.automate = dict(automate or {})
        for t, share in self.automate.items():
            if not 0.0 <= float(share) <= 1.0:
                raise InputError(f"automate {t!r}: share {share!r} is not in [0, 1]")
        self.marked = marked
        self.end_time_s = end_time_s
        self.scenario = scenario
        self.net_file = net_file
        self.draw = draw
        self.writer = RowWriter(Path(steps_csv), FLEET_STEP_COLUMNS) if steps_csv is not None else None
        self.agents: list[EgoAgent] = []       # every agent made, in departure order
        self.active: dict[str, EgoAgent] = {}  # the agents still driving
        self._standing: dict[str, EgoAgent] = {}   # ended agents whose vehicles stand where they stopped
        self._seen: set[str] = set()
        self._first = True
        self._ids: set[str] = set()
        self._type_marked: dict[str, bool] = {}
        self.vclass: dict[str, str] = {}      # the vClass of every vType that departed
        self.edge_tiles: EdgeTiles | None = None   # the road edge the agents' static layers share (_add)
        #: who goes when two agents approach a junction on conflicting links (sim/fleet_junction.py);
        #: None with ``rules.enabled = false``
        self.crossings = Crossings(self.conn, self.cfg) if self.cfg.rules.enabled else None
        #: the variables of the vehicles the agents see, read from SUMO once a step for all (sim/scene.py)
        self.vehicles = StepVehicles(self.conn, self.b.error)

    # -- which vehicles ---------------------------------------------------------
    def automated(self, vid: str) -> bool:
        """Whether the vehicle ``vid`` (in the simulation) is the planner's."""
        v = self.conn.vehicle
        vtype = v.getTypeID(vid)
        if self.marked:
            if _truthy(v.getParameter(vid, AUTOMATED_PARAM)):
                return True
            if vtype not in self._type_marked:
                self._type_marked[vtype] = _truthy(self.conn.vehicletype.getParameter(vtype, AUTOMATED_PARAM))
            if self._type_marked[vtype]:
                return True
        share = self.automate.get(vtype)
        return share is not None and share_pick(self.seed, vid) < share

    # -- the loop ---------------------------------------------------------------
    def step(self) -> None:
        """Agents for the vehicles that departed in the last simulation step (on the first call:
        every vehicle in the simulation), then one :meth:`EgoAgent.step` of every active agent;
        agents that ended leave :attr:`active`."""
        c = self.conn
        self._ids = set(c.vehicle.getIDList())
        new = self._ids if self._first else c.simulation.getDepartedIDList()
        self._first = False
        for vid in new:
            if vid in self._seen:
                continue
            self._seen.add(vid)
            vtype = c.vehicle.getTypeID(vid)
            if vtype not in self.vclass:
                self.vclass[vtype] = c.vehicletype.getVehicleClass(vtype)
            if self.automated(vid):
                self._add(vid)
        setting_up = sum(not a.driving for a in self.active.values())
        self._share_vehicles()
        self._crossings()
        for vid, a in list(self.active.items()):
            try:
                a.step()
            except InputError as exc:   # this vehicle cannot be planned for: SUMO drives it, the others go on
                log.warning("%s: %s; SUMO drives it", vid, exc)
                a.end_reason, a.error = "error", str(exc)   # step() has closed the agent
                if vid in self._ids:
                    a.hand_back()
            except RuntimeError as exc:   # SUMO's errors (TraCIException, FatalTraCIError) are not RuntimeErrors
                # a planner bug in this agent (e.g. a Hybrid A* path under its margin): its summary row
                # says so with end_reason "error", the vehicle stands where it is (as after a contact:
                # SUMO's driver does not see the obstacles it was avoiding) and the other agents go on
                log.error("%s: internal error in its planner: %s; it stands where it is", vid, exc)
                a.stand_still()
                a.abort("")
                a.end_reason, a.error = "error", f"internal error: {type(exc).__name__}: {exc}"
            if a.done:
                del self.active[vid]
                if a.standing is not None:
                    self._standing[vid] = a
        if setting_up and sum(not a.driving for a in self.active.values()) < setting_up:
            release_freed()   # an agent's first route freed its temporaries (sim/memory.py)
        for vid, a in list(self._standing.items()):   # ended standing: held where they stopped
            if vid in self._ids and a.standing is not None:
                a.keep_standing()
            else:
                del self._standing[vid]

    def _share_vehicles(self) -> None:
        """Every agent's scene reads the vehicles' variables from :attr:`vehicles` (a scene made in the last
        step from now on), read and subscribed before any agent acts in this step."""
        scenes = [a.scene for a in self.active.values() if a.scene is not None]
        for sc in scenes:
            if sc.vehicles is None:
                try:
                    sc.share_vehicles(self.vehicles)
                except self.b.error:   # its vehicle has left: its agent ends in its step
                    continue
        self.vehicles.sync([sc for sc in scenes if sc.vehicles is self.vehicles])

    def _crossings(self) -> None:
        """Who yields to whom at junctions this step (:class:`~sumo_acodwa.sim.fleet_junction.Crossings`),
        handed to every agent's scene before the agents step."""
        if self.crossings is None:
            return
        agents = list(self.active.values())
        self.crossings.update(agents if len(agents) > 1 else [], shared_world(self.b, self.net_file).net)
        for a in agents:
            if a.scene is not None:
                a.scene.yields, a.scene.passing = self.crossings.lines, self.crossings.passing

    def _add(self, vid: str) -> None:
        a = EgoAgent(self.b, vid, config=self.cfg, seed=self.seed, end_time_s=self.end_time_s,
                     scenario=self.scenario, net_file=self.net_file, draw=self.draw, steps_writer=self.writer)
        a.present_ids = lambda: self._ids
        if self.edge_tiles is None:
            world = shared_world(self.b, self.net_file)
            self.edge_tiles = EdgeTiles.for_bounds(world.road_bounds(), self.cfg.map.field_cell_m)
        a.edge_tiles = self.edge_tiles
        self.agents.append(a)
        self.active[vid] = a

    @property
    def done(self) -> bool:
        """No agent is driving and SUMO expects no more vehicles (all departed have left)."""
        return not self.active and self.conn.simulation.getMinExpectedNumber() == 0

    @property
    def pending_move(self) -> bool:
        """An agent's move waits for the next simulation step: step once before closing SUMO
        (:func:`~sumo_acodwa.sim.scene.moves_pending`: libsumo would apply it to the vehicle of that
        id in the next simulation of this process)."""
        return moves_pending(self.conn)

    def abort(self, error: str) -> None:
        """End every active agent with ``end_reason`` "error" (SUMO failed, ...)."""
        for a in self.active.values():
            a.abort(error)
        self.active.clear()

    def close(self) -> None:
        """Release every active agent and close the steps file: ``end_reason`` "end_time" once
        SUMO's time has reached ``end_time_s``, else "closed"."""
        try:
            ended = self.conn.simulation.getTime() >= self.end_time_s - 1e-9
        except self.b.error:
            ended = False
        for a in self.active.values():
            if ended and not a.end_reason:
                a.end_reason = "end_time"
            a.close()
        self.active.clear()
        self.vehicles.close()
        if self.writer is not None:
            self.writer.close()
            self.writer = None

    def summaries(self) -> list[dict[str, Any]]:
        """One summary row per agent ever made (departure order; keys of summary.csv)."""
        return [a.summary() for a in self.agents]


def _truthy(raw: str) -> bool:
    return raw.strip().lower() in ("1", "true")


__all__ = ["Fleet", "FLEET_STEP_COLUMNS", "parse_automate", "share_pick"]
