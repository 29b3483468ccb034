"""A status line for a long ``run`` on a terminal: simulated time and, per ego, the distance to its
goal, its speed and what it is doing (following, adapting, recovering, braking, waiting).

Written every :data:`EVERY_S` simulated seconds, one line each, when stderr is a terminal (the CLI
asks: ``RunOptions.progress``); nothing at all when it is not (a log file, a pipe, a batch run), so
logs stay as they were.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from typing import Any, TextIO

from sumo_acodwa.sim.view import state_of

#: simulated seconds between two status lines [s]
EVERY_S = 5.0


def ego_status(agent: Any) -> str:
    """``ego: 84.3 m to the goal, 3.2 m/s, following`` (or waiting to enter, or how it ended)."""
    who = agent.ego_id
    if agent.done:
        return f"{who}: {agent.end_reason}"
    if agent.waiting:
        return f"{who}: waiting to enter"
    row, cmd = agent.last_row, agent._cmd
    if row is None or cmd is None:
        return f"{who}: planning its route"
    dist = float(row.get("dist_to_goal_m", math.nan))
    state = state_of(cmd)
    recovery = str(row.get("recovery", "follow"))
    if state == "recovering":
        state += f" ({recovery})"
    if row.get("rule_holds"):
        state += f", holding for {row['rule_holds']}"
    return f"{who}: {dist:.1f} m to the goal, {float(row.get('speed_mps', 0.0)):.1f} m/s, {state}"


class StatusLine:
    """Status lines on ``stream`` (default stderr) every ``every_s`` simulated seconds, if ``enabled``."""

    def __init__(self, stream: TextIO | None = None, every_s: float = EVERY_S, enabled: bool = False) -> None:
        """``enabled``: whether stderr is a terminal, asked before SUMO starts (a libsumo run's stderr
        is a pipe meanwhile, through which SUMO's messages are filtered; the line passes it)."""
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled
        self.every_s = every_s
        self._next_s = every_s

    def update(self, time_s: float, agents: Sequence[Any]) -> None:
        """After a simulation step at ``time_s``: a line when another ``every_s`` has passed."""
        if not self.enabled or time_s + 1e-9 < self._next_s:
            return
        while self._next_s <= time_s + 1e-9:
            self._next_s += self.every_s
        line = f"t={time_s:.0f} s  " + " | ".join(ego_status(a) for a in agents)
        try:
            print(line, file=self.stream, flush=True)
        except (OSError, ValueError):
            self.enabled = False
