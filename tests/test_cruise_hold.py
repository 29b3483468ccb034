"""The cruise step of a car standing with its heading off the route's: held where it stands (a stop line, a
leader the car-following law stops it behind) it stays, cruised; free to go it is the full controller's turn
onto the route (planning/cruise.py, ``Cruise.corridor_clear``)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from test_cruise import _input

from sumo_acodwa.geometry import Rect
from sumo_acodwa.planning.cruise import DECLINED, cruise
from sumo_acodwa.planning.world import EgoState

#: a red light's stop line across the lane, its near face 0.75 m before the front of a car centred at x = 20 m
LINE = Rect(23.5, 0.0, 0.5 * np.pi, 8.0, 1.0, id="stop:red:J", kind="virtual")


def _turned(inp, yaw: float, v: float):
    e = inp.snap.ego
    return replace(inp, snap=replace(inp.snap, ego=EgoState(e.x, e.y, yaw, v, 0.0, 0.0, e.length, e.width)))


def test_standing_at_a_stop_line_off_the_routes_heading_is_cruised_standing():
    """A car standing at a red light's stop line with its heading 0.2 rad off the route's (twice
    ``cruise.max_heading_error_rad``): the step is cruised and stays, speed 0 and yaw rate 0 (main's code declined
    it for the heading and ran the window). The same car at 5 m/s, or standing with nothing ahead but a leader far
    off (the law lets it go), or with nothing moving at all, is declined for the heading: the full controller turns
    it onto the route."""
    inp, cfg = _input(moving=[LINE], v=0.0)
    c = cruise(cfg)
    assert c is not None
    res = c.step(_turned(inp, 0.2, 0.0))
    assert res is not None and res.v == 0.0 and res.w == 0.0, res
    assert sum(c.declined.values()) == 0 and c.followed == 1
    far, _ = _input(moving=[Rect(90.0, 0.0, 0.0, 4.5, 1.8, vx=8.0, id="leader", kind="vehicle")], v=0.0)
    empty, _ = _input(v=0.0)
    for case in (_turned(inp, 0.2, 5.0), _turned(far, 0.2, 0.0), _turned(empty, 0.2, 0.0)):
        assert c.step(case) is None
    assert c.declined == dict.fromkeys(DECLINED, 0) | {"heading": 3}
    # on the route's heading the standing car at the line is cruised standing, as before
    assert c.step(_turned(inp, 0.0, 0.0)) is not None and c.declined["heading"] == 3
