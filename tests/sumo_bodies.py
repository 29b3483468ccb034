"""Vehicles' bodies as SUMO has them, for tests that measure how near two vehicles came (exact geometry)."""

from __future__ import annotations

from typing import Any

import numpy as np

from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.sim.scene import front_to_centre


def body(c: Any, vid: str) -> Rect:
    """Vehicle ``vid``'s rectangle on connection ``c``: centred from SUMO's front position, its length and width."""
    fx, fy = c.vehicle.getPosition(vid)
    length = float(c.vehicle.getLength(vid))
    cx, cy, yaw = front_to_centre(fx, fy, c.vehicle.getAngle(vid), length)
    return Rect(cx, cy, yaw, length, float(c.vehicle.getWidth(vid)), id=vid)


def body_gap(c: Any, a: str, b: str) -> float:
    """The exact distance [m] between the bodies of vehicles ``a`` and ``b`` (0 where they touch)."""
    ra = body(c, a)
    return float(ShapeSet.from_shapes([body(c, b)]).rect_distance(np.array([[ra.cx, ra.cy, ra.yaw]]),
                                                                 ra.length, ra.width)[0, 0])
