"""The moving vehicles' rows of one simulation step, made once for every scene that sees them alike.

A scene's moving obstacles (:meth:`~sumo_acodwa.sim.scene.Scene.moving`) are one row a vehicle: its
rectangle and velocity (:meth:`~sumo_acodwa.geometry.ShapeSet.from_rects`) and its path prediction
(:meth:`~sumo_acodwa.prediction.PathPrediction.build`). Every value of a row is made from that
vehicle's own inputs alone (its centre, yaw, size, speed, acceleration, allowed speed, how long the
acceleration holds, and its path ahead), row by row, so a row made once serves every scene of the
step that reads the same inputs. Within one simulation step those are the same for every ego but
where another ego's scene has changed them since: an ego that published a new way
(:attr:`~sumo_acodwa.sim.scene.Scene.peer_ways`) or a new command (its braking or backing) earlier in
the same step (the agents step in turn). A row is therefore kept by its inputs, the path by identity
(the step's :class:`~sumo_acodwa.sim.scene.LanePaths` memo gives one array a vehicle and reach; a
published way is its own array), and a scene takes the rows it needs from the sets made so far in
the step, the missing ones made in one batch: at 100 egos each ego sees about 100 vehicles, each
made about twice a step instead of a hundred times.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.prediction import PathPrediction


class RowInput(NamedTuple):
    """What one vehicle's row is made of: centre [m], ENU yaw [rad], length and width [m], speed
    [m/s] (signed: a car backing up), acceleration [m/s^2] held for ``hold_s`` [s], allowed speed
    [m/s], and its path ahead ``(N, 2)`` [m] (None: constant velocity)."""

    vid: str
    cx: float
    cy: float
    yaw: float
    length: float
    width: float
    speed: float
    accel: float
    hold_s: float
    v_max: float
    path: np.ndarray | None

    def key(self) -> tuple:
        return self[:10]


class VehicleRows:
    """Rows of one simulation step (module doc): :meth:`sync` at each scene's read, :meth:`shapes`
    for its vehicles."""

    def __init__(self) -> None:
        self._key: Hashable | None = None
        # vid -> (its inputs but the path, the path, the set holding its row, the row's index there)
        self._rows: dict[str, tuple[tuple, np.ndarray | None, ShapeSet, int]] = {}
        self.made = 0     # rows made (misses), for the benchmark's and tests' counts
        self.taken = 0    # rows taken from a set made earlier in the step

    def sync(self, key: Hashable) -> None:
        """Drop the rows of another simulation step (``key``: SUMO's time and vehicle count)."""
        if key != self._key:
            self._key = key
            self._rows.clear()

    def shapes(self, rows: Sequence[RowInput]) -> ShapeSet:
        """The moving set of ``rows``, in their order: equal, array for array, to
        ``ShapeSet.from_rects`` of their rectangles with ``PathPrediction.build`` of their paths
        (without paths when none has one), but for the paths' padding (a row's points beyond its own
        are its last point repeated, however many). Not to be changed by the reader: its arrays may be
        another scene's of the step too."""
        if not rows:
            return ShapeSet.from_shapes([])
        got: list[tuple[ShapeSet, int] | None] = []
        miss: list[RowInput] = []
        for r in rows:
            k = r.key()
            old = self._rows.get(r.vid)
            if old is not None and old[1] is r.path and old[0] == k:
                got.append((old[2], old[3]))
            else:
                got.append(None)
                miss.append(r)
        self.made += len(miss)
        self.taken += len(rows) - len(miss)
        if miss:
            new = _build(miss)
            j = 0
            for i, r in enumerate(rows):
                if got[i] is None:
                    got[i] = (new, j)
                    self._rows[r.vid] = (r.key(), r.path, new, j)
                    j += 1
        pairs = [g for g in got if g is not None]
        out = _gather(pairs)
        if all(r.path is None for r in rows):
            return replace(out, paths=None)
        return out


def _build(rows: Sequence[RowInput]) -> ShapeSet:
    """The rows made: the rectangles' set with their paths (``has`` false where none)."""
    rects = [Rect(r.cx, r.cy, r.yaw, r.length, r.width, r.speed * math.cos(r.yaw), r.speed * math.sin(r.yaw),
                  id=r.vid, kind="vehicle") for r in rows]
    shapes = ShapeSet.from_rects(rects)
    return shapes.with_paths(PathPrediction.build(shapes.centre, [r.path for r in rows], [r.speed for r in rows],
                                                  [r.accel for r in rows], [r.v_max for r in rows],
                                                  [r.yaw for r in rows], [r.length for r in rows],
                                                  [r.hold_s for r in rows]))


def _gather(pairs: Sequence[tuple[ShapeSet, int]]) -> ShapeSet:
    """The rows ``(set, index)`` in this order, as one set (of :func:`_build`'s sets: one part a row,
    part ``k`` row ``k``'s, as :meth:`~sumo_acodwa.geometry.ShapeSet.from_rects` makes them)."""
    sets: list[ShapeSet] = []
    start: dict[int, int] = {}        # id(set) -> its first row in the sets one after another
    n = 0
    for s, _ in pairs:
        if id(s) not in start:
            start[id(s)] = n
            n += s.n
            sets.append(s)
    idx = np.fromiter((start[id(s)] + i for s, i in pairs), np.int64, len(pairs))
    if len(sets) == 1:
        one = sets[0]
        if len(idx) == one.n and bool((idx == np.arange(one.n)).all()):
            return one
    def cat(name: str) -> np.ndarray:
        a = [getattr(s, name) for s in sets]
        return (a[0] if len(a) == 1 else np.concatenate(a))[idx]

    paths = sets[0].paths
    for s in sets[1:]:
        assert paths is not None and s.paths is not None
        paths = paths.concat(s.paths)
    assert paths is not None
    ids = sum((s.ids for s in sets), ())
    return ShapeSet(ids=tuple(ids[i] for i in idx), kinds=("vehicle",) * len(idx), vel=cat("vel"),
                    verts=cat("verts"), part_owner=np.arange(len(idx)), part_area=cat("part_area"),
                    disc_c=np.zeros((0, 2)), disc_r=np.zeros(0), disc_owner=np.zeros(0, int),
                    centre=cat("centre"), radius=cat("radius"), _edge_ok=cat("_edge_ok"), paths=paths.subset(idx))
