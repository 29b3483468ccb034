"""The planner drawn into SUMO (``run --gui``, ``EgoAgent(..., draw=True)``).

Each step, as SUMO polygons (unfilled lines, ids starting with :data:`PREFIX`, which the scene
never reads as obstacles): the current route, from the ego on, and the trajectory the chosen
command drives over ``dwa.predict_time_s``. The ego is coloured by its state
(:data:`STATE_COLOURS`). Polygons work in plain sumo too; sumo-gui shows them.
"""

from __future__ import annotations

import contextlib
import math
from typing import Any

import numpy as np

from sumo_acodwa.planning import dwa
from sumo_acodwa.planning.world import Command, EgoState

#: id prefix of every polygon the view draws
PREFIX = "acodwa:"
#: the ego's colour (RGBA) by state
STATE_COLOURS = {
    "following": (0, 200, 0, 255),      # tracking the route with the configured weights
    "adapting": (0, 140, 255, 255),     # the colony's weights in force (aco-dwa in a dense area)
    "recovering": (255, 160, 0, 255),   # the recovery manoeuvre (reverse, back up, track)
    "braking": (255, 0, 0, 255),        # nothing admissible: emergency braking
}
ROUTE_COLOUR = (0, 90, 255, 255)
TRAJECTORY_COLOUR = (255, 0, 200, 255)
#: SUMO draws at most this many points of a polygon's shape well; longer routes are thinned
MAX_POINTS = 200


def state_of(cmd: Command) -> str:
    """The ego's state for its colour: braking, recovering, adapting or following."""
    tr = cmd.trace
    if tr.braking:
        return "braking"
    if tr.recovery not in ("follow", "cruise", ""):   # cruise: the open-road step (planning/cruise.py)
        return "recovering"
    if tr.adapted:
        return "adapting"
    return "following"


def _thin(xy: np.ndarray) -> list[tuple[float, float]]:
    if len(xy) > MAX_POINTS:
        idx = np.unique(np.linspace(0, len(xy) - 1, MAX_POINTS).round().astype(int))
        xy = xy[idx]
    return [(float(x), float(y)) for x, y in xy]


class GuiView:
    """Draws one ego's route and chosen trajectory as polygons, and colours the ego."""

    def __init__(self, conn: Any, error: Any, ego_id: str, horizon_s: float) -> None:
        self.c, self.error, self.ego_id, self.horizon_s = conn, error, ego_id, horizon_s
        self.route_id = f"{PREFIX}{ego_id}:route"
        self.trajectory_id = f"{PREFIX}{ego_id}:trajectory"
        self._drawn: set[str] = set()
        self.state = ""

    def _draw(self, pid: str, shape: list[tuple[float, float]], colour: tuple[int, int, int, int],
              width_m: float) -> None:
        if len(shape) < 2:
            return
        if pid in self._drawn:
            self.c.polygon.setShape(pid, shape)
        else:
            self.c.polygon.add(pid, shape, colour, False, "acodwa", 100, width_m)
            self._drawn.add(pid)

    def update(self, route_xy: np.ndarray | None, route_s_m: float, ego: EgoState, cmd: Command) -> None:
        """Draw the route from ``route_s_m`` on, the arc of ``cmd`` from the ego, and colour the ego."""
        if route_xy is not None and len(route_xy) > 1:
            seg = np.linalg.norm(np.diff(route_xy, axis=0), axis=1)
            cum = np.concatenate([[0.0], np.cumsum(seg)])
            k = max(int(np.searchsorted(cum, route_s_m, side="right")) - 1, 0)
            rest = np.vstack([[ego.x, ego.y], route_xy[k + 1:]]) if k + 1 < len(route_xy) else route_xy[-2:]
            self._draw(self.route_id, _thin(rest), ROUTE_COLOUR, 0.3)
        t = np.linspace(0.0, self.horizon_s, 16)
        arc = dwa.rollout_poses(ego.x, ego.y, ego.yaw, np.array([cmd.v]), np.array([cmd.w]), t)[0, :, :2]
        if math.isfinite(float(arc.sum())):
            self._draw(self.trajectory_id, _thin(arc), TRAJECTORY_COLOUR, 0.2)
        state = state_of(cmd)
        if state != self.state:
            with contextlib.suppress(self.error):
                self.c.vehicle.setColor(self.ego_id, STATE_COLOURS[state])
            self.state = state

    def clear(self) -> None:
        """Remove what this view has drawn."""
        for pid in sorted(self._drawn):
            with contextlib.suppress(self.error):
                self.c.polygon.remove(pid)
        self._drawn.clear()
