"""Who goes when two automated vehicles approach a junction on conflicting links: :class:`Crossings`.

Each simulation step, before the agents step, a :class:`~sumo_acodwa.sim.fleet.Fleet` asks
:meth:`Crossings.update` which of its driving agents approach the same junction next (their rules' route
junctions, sim/rules.py) on links that are foes (the network's ``<request>`` at that node, sumolib
``Node.areFoes``) and would be in the junction at overlapping times (each at its speed, accelerating
at ``vehicle.accel_mps2`` to its limit, from where its front is to where its rear has left the junction's
internal lanes, ``rules.yield_gap_s`` either side). Of such a pair the one whose link the network gives
right of way (``Node.forbids``: its link prohibits the other's, and not the other way round) goes; where
the network gives neither (an all-way stop, two links of one rank) the one that reaches the junction first
goes (then the smaller id). The other *yields*: it holds short of the junction at a yield line, a
standing rectangle across its road ``rules.stop_line_offset_m`` before the junction's border, as the
rules' stop lines are (its snapshot's ``virtual`` obstacles, sim/scene.py), so the cruise follows it as
it follows a stop line (planning/cruise.py) and the window treats it as a standing obstacle. Every
other agent predicts the yielder braking to a stop at its line (sim/scene.py ``Scene.moving``): the one
going does not take a car that will stand short of the junction for one crossing its way.

A yielder must be able to stop at its line braking at most ``cruise.follow_decel_mps2``; one that no
longer can has committed and goes, and the other yields if it still can (else neither does, and each
agent's window handles the other as before). A pair's decision holds until the one going has left the
junction or no longer approaches it (so a yielder that slows down does not undo its own yield), and is
dropped when the one going stands short of the junction (held by a light, a queue or a yield of its own:
the other may go, as the rules let a car go past a standing foe), when either link shows red (the rules
hold that one) or when either agent ends. A pair whose links are not foes, from different roads into
different roads (two right turns from opposite approaches), both go: each is among the other's
:attr:`Crossings.passing`, which its snapshot carries (``Snapshot.passing``) and the cruise's corridor
check leaves to its safety check. Two agents on one road in or out (one following the other, side by
side) are never passing.

Only sim/ reads the network: the planner is handed a standing obstacle (the yield line), for the others
the yielder's braking, and the ids of the peers it passes.

Measured (docs/results.md, section 7): tests/data/fleet/junction.sumocfg, the car with right of way cruises
every step at its top speed through the junction (main's code: 13 steps declined, slowed to 13.3 m/s);
the 50-ego fleet benchmark, 54 % of the steps cruised against 42 %.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Any

from sumo_acodwa.config import Config
from sumo_acodwa.geometry import Rect
from sumo_acodwa.sim.rules import RED, STANDING_MPS, relevant_links, stop_line, travel_time_s

log = logging.getLogger(__name__)

#: an agent approaches its next junction only from this close [m] of its front to the junction's border
APPROACH_M = 60.0


@dataclass(frozen=True)
class Yield:
    """An agent's yield line this step: the rectangle (kind "virtual") and the distance [m] from its front
    to the line's near face; ``to``: the agent it yields to; ``node``: the junction."""

    line: Rect
    d_m: float
    to: str
    node: str


@dataclass
class _Approach:
    """An agent approaching (or inside) its next junction."""

    vid: str
    node: str
    conns: list            # its links there (sumolib connections)
    d_m: float             # its front's distance to the junction's border [m] (negative inside)
    t_in: float            # when its front reaches the border [s from now]
    t_out: float           # when its rear leaves the junction [s from now]
    v: float
    stop_m: float          # how far it needs to stop braking at cruise.follow_decel_mps2 [m]
    line: Rect             # its yield line, were it to yield
    red: bool              # its link shows red
    through_m: float       # its front is this far past the border when its rear has left the junction [m]

    @property
    def waits(self) -> bool:
        """It stands short of the junction (for a light, a queue, a yield of its own)."""
        return self.v < STANDING_MPS and self.d_m > 0.0


class Crossings:
    """The yields between a fleet's agents at junctions (module doc); :attr:`lines` maps each yielding
    agent's id to its :class:`Yield` for this step."""

    def __init__(self, conn: Any, cfg: Config) -> None:
        self.c = conn
        self.cfg = cfg
        self.lines: dict[str, Yield] = {}
        #: the agents each passes at the junction it comes to next, on links that are not foes (module doc)
        self.passing: dict[str, frozenset[str]] = {}
        self._pairs: dict[frozenset[str], tuple[str, str, str]] = {}   # {a, b}: (node, goes, yields)
        self._foes: dict[tuple[str, str, str, str], tuple[bool, int]] = {}
        self.decided = 0   # pairs decided so far (a new decision each time a pair starts)

    def update(self, agents: list[Any], net: Any) -> None:
        """This step's yields among ``agents`` (the fleet's driving agents; their rules and SUMO's state
        after the last simulation step)."""
        app = {a.ego_id: ap for a in agents if (ap := self._approach(a, net)) is not None}
        lines: dict[str, Yield] = {}
        passing: dict[str, set[str]] = {}
        keep: dict[frozenset[str], tuple[str, str, str]] = {}
        by_node: dict[str, list[_Approach]] = {}
        for ap in app.values():
            by_node.setdefault(ap.node, []).append(ap)
        for node, aps in by_node.items():
            if len(aps) < 2:
                continue
            n = net.getNode(node)
            for i, a in enumerate(aps):
                for b in aps[i + 1:]:
                    pair = frozenset((a.vid, b.vid))
                    d = self._decide(n, a, b, self._pairs.get(pair))
                    if d is None:
                        if self._pass(n, a, b):
                            passing.setdefault(a.vid, set()).add(b.vid)
                            passing.setdefault(b.vid, set()).add(a.vid)
                        continue
                    keep[pair] = d
                    go, y = app[d[1]], app[d[2]]
                    held = lines.get(y.vid)
                    if held is None or go.t_in < app[held.to].t_in:
                        lines[y.vid] = Yield(y.line, y.d_m - self.cfg.rules.stop_line_offset_m, go.vid, node)
        for p, (at, goes, yields) in keep.items():
            if p not in self._pairs:
                self.decided += 1
                log.debug("%s yields to %s at %s", yields, goes, at)
        self._pairs = keep
        self.lines.clear()     # one mapping for the agents' scenes to read (Scene.yields)
        self.lines.update(lines)
        self.passing.clear()   # (Scene.passing)
        self.passing.update((k, frozenset(v)) for k, v in passing.items())

    def _decide(self, node: Any, a: _Approach, b: _Approach,
                was: tuple[str, str, str] | None) -> tuple[str, str, str] | None:
        """(node, goes, yields) of the pair ``a``, ``b`` at ``node`` (sumolib), or None: no conflict."""
        if a.red or b.red:
            return None
        if was is not None and was[0] == a.node:
            go, y = (a, b) if was[1] == a.vid else (b, a)
            if go.d_m > -go.through_m and y.d_m > 0.0 and not go.waits:
                return was                   # held until the one going is through
            return None
        g = self.cfg.rules.yield_gap_s
        if a.t_in - g >= b.t_out or b.t_in - g >= a.t_out:
            return None                      # one is through before the other comes
        rank = self._rank(node, a, b)
        if rank is None:
            return None                      # their links do not cross
        first = a if (rank > 0 or (rank == 0 and (a.t_in, a.vid) < (b.t_in, b.vid))) else b
        go, y = (first, b if first is a else a)
        if go.waits:
            return None                      # it stands short of the junction: the other may go (as the rules')
        if y.d_m - self.cfg.rules.stop_line_offset_m < y.stop_m:   # committed: it goes, the other yields
            go, y = y, go
            if y.d_m - self.cfg.rules.stop_line_offset_m < y.stop_m:
                return None                  # neither can stop: each window handles the other
        return a.node, go.vid, y.vid

    def _pass(self, node: Any, a: _Approach, b: _Approach) -> bool:
        """Whether ``a`` and ``b`` go through ``node`` at overlapping times on links of which none is a foe of
        another (each may go as the other does: module doc), neither held by a red light."""
        g = self.cfg.rules.yield_gap_s
        if a.red or b.red or a.t_in - g >= b.t_out or b.t_in - g >= a.t_out:
            return False
        ends = {(cn.getFrom().getID(), cn.getTo().getID()) for cn in a.conns}
        froms, tos = {f for f, _ in ends}, {t for _, t in ends}
        if any(cn.getFrom().getID() in froms or cn.getTo().getID() in tos for cn in b.conns):
            return False     # one road in or out: one follows the other, or they run side by side (the cruise's own)
        return self._rank(node, a, b) is None

    def _rank(self, node: Any, a: _Approach, b: _Approach) -> int | None:
        """+1: ``a``'s links have right of way over ``b``'s, -1 the other way, 0 neither; None: no link
        of ``a`` is a foe of one of ``b``'s."""
        foes = False
        a_over = b_over = False
        for ca in a.conns:
            for cb in b.conns:
                key = (ca.getFromLane().getID(), ca.getToLane().getID(), cb.getFromLane().getID(), cb.getToLane().getID())
                hit = self._foes.get(key)
                if hit is None:
                    ia, ib = node.getLinkIndex(ca), node.getLinkIndex(cb)
                    if ia < 0 or ib < 0:
                        hit = (True, 0)    # not in the node's request: taken as crossing, neither ranked
                    else:
                        crossing = node.areFoes(ia, ib) or node.areFoes(ib, ia) or \
                            ca.getToLane().getID() == cb.getToLane().getID()
                        hit = (bool(crossing), int(node.forbids(ca, cb)) - int(node.forbids(cb, ca)))
                    self._foes[key] = hit
                if hit[0]:
                    foes = True
                    a_over |= hit[1] > 0
                    b_over |= hit[1] < 0
        if not foes:
            return None
        return int(a_over and not b_over) - int(b_over and not a_over)

    def _approach(self, a: Any, net: Any) -> _Approach | None:
        """The agent's approach to its next junction, or None (not driving, no junction within
        :data:`APPROACH_M`, or through its last one)."""
        rules, scene = getattr(a, "rules", None), getattr(a, "scene", None)
        if rules is None or scene is None or rules.k is None or not a.driving:
            return None
        try:
            x, y, yaw = scene.ego_pose()        # where the last simulation step put it
            v = max(float(self.c.vehicle.getSpeed(a.ego_id)), 0.0)
        except Exception:  # noqa: BLE001 - gone (its agent ends at its step)
            return None
        L = scene.length
        fx, fy = x + 0.5 * L * math.cos(yaw), y + 0.5 * L * math.sin(yaw)
        for jseg in sorted(rules.junctions):
            if jseg < rules.k:
                continue
            jn = rules.junctions[jseg]
            d = float((jn.stop_point[0] - fx) * jn.stop_dir[0] + (jn.stop_point[1] - fy) * jn.stop_dir[1])
            length = rules.segments[jseg].length_m
            through = length + L
            if d < -through:
                continue                    # through it (the rules' segment lags a step)
            if d > APPROACH_M:
                return None
            lane = str(self.c.vehicle.getLaneID(a.ego_id))     # present: its pose was read above
            conns = relevant_links(jn, lane)
            veh = self.cfg.vehicle
            lim = max(float(rules.segments[jseg].limit_mps), 1.0)
            v_max = min(veh.v_max_mps, lim if math.isfinite(lim) else veh.v_max_mps)
            red = False
            if jn.tls:
                state = self.c.trafficlight.getRedYellowGreenState(jn.tls)
                letters = [state[cn.getTLLinkIndex()] for cn in conns if 0 <= cn.getTLLinkIndex() < len(state)]
                red = bool(letters) and all(x in RED for x in letters)
            return _Approach(a.ego_id, jn.node, conns, d, travel_time_s(d, v, veh.accel_mps2, v_max),
                             travel_time_s(d + through, v, veh.accel_mps2, v_max), v,
                             v * v / (2.0 * self.cfg.cruise.follow_decel_mps2),
                             stop_line(jn, self.cfg.rules.stop_line_offset_m, f"yield:{jn.node}"), red, through)
        return None


__all__ = ["Crossings", "Yield", "APPROACH_M"]
