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
published way is its own array), and a scene takes the rows it needs from the set of the rows made so far in
the step, the missing ones made in one batch: at 100 egos each ego sees about 100 vehicles, each
made about twice a step instead of a hundred times.

A row's inputs are themselves kept for the step (:meth:`VehicleRows.row_of`, :meth:`VehicleRows.keep`) with
what another scene can change of them within it: the vehicle's last command (its object), its published way
(its array) and the distance to its yield line. A scene that finds those unchanged takes the row's inputs, the
same object, instead of making them from its context results again, and the set's row of that object is
taken without comparing its inputs.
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
    for its vehicles. The step's rows are one set, the rows each scene made appended to it."""

    def __init__(self) -> None:
        self._key: Hashable | None = None
        self._table: ShapeSet | None = None      # every row made in the step, in the order made
        # vid -> (its inputs but the path, the path, its latest row's index in the table, those inputs)
        self._rows: dict[str, tuple[tuple, np.ndarray | None, int, RowInput]] = {}
        # vid -> (its last command, its published way, its yield line's distance, its row's inputs) of the step
        self._inputs: dict[str, tuple[object, object, float | None, RowInput]] = {}
        self.made = 0     # rows made (misses), for the benchmark's and tests' counts
        self.taken = 0    # rows taken from the step's set, made by a scene before

    def sync(self, key: Hashable) -> None:
        """Drop the rows of another simulation step (``key``: SUMO's time and vehicle count)."""
        if key != self._key:
            self._key = key
            self._table = None
            self._rows.clear()
            self._inputs.clear()

    def row_of(self, vid: str, cmd: object, way: object, d_held: float | None) -> RowInput | None:
        """The inputs of vehicle ``vid``'s row a scene made in this step (:meth:`keep`) with the same last
        command ``cmd`` and published way ``way`` (the same objects: a scene makes new ones) and the same
        distance to its yield line ``d_held`` [m] (None: none), else None."""
        hit = self._inputs.get(vid)
        if hit is not None and hit[0] is cmd and hit[1] is way and hit[2] == d_held:
            return hit[3]
        return None

    def keep(self, vid: str, cmd: object, way: object, d_held: float | None, row: RowInput) -> RowInput:
        """Keep ``row``, the inputs made of ``cmd``, ``way`` and ``d_held`` (:meth:`row_of`), for the step; ``row``."""
        self._inputs[vid] = (cmd, way, d_held, row)
        return row

    def shapes(self, rows: Sequence[RowInput]) -> ShapeSet:
        """The moving set of ``rows``, in their order: equal, array for array, to
        ``ShapeSet.from_rects`` of their rectangles with ``PathPrediction.build`` of their paths
        (without paths when none has one), but for the paths' padding (a row's points beyond its own
        are its last point repeated, however many). Not to be changed by the reader: its arrays may be
        another scene's of the step too."""
        if not rows:
            return ShapeSet.from_shapes([])
        idx = np.empty(len(rows), np.int64)
        miss: list[int] = []
        for i, r in enumerate(rows):
            old = self._rows.get(r.vid)
            if old is not None and (old[3] is r or (old[1] is r.path and old[0] == r.key())):
                idx[i] = old[2]
            else:
                miss.append(i)
        self.made += len(miss)
        self.taken += len(rows) - len(miss)
        if miss:
            new = _build([rows[i] for i in miss])
            first = 0 if self._table is None else self._table.n
            self._table = new if self._table is None else self._table.concat(new)
            for j, i in enumerate(miss):
                idx[i] = first + j
                self._rows[rows[i].vid] = (rows[i].key(), rows[i].path, first + j, rows[i])
        assert self._table is not None
        out = _take(self._table, idx)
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


def _take(table: ShapeSet, idx: np.ndarray) -> ShapeSet:
    """The rows ``idx`` of the step's set (of :func:`_build`'s sets one after another: one part a row,
    part ``k`` row ``k``'s, as :meth:`~sumo_acodwa.geometry.ShapeSet.from_rects` makes them)."""
    if len(idx) == table.n and bool((idx == np.arange(table.n)).all()):
        return table
    assert table.paths is not None
    paths = table.paths.subset(idx)
    n = max(2, int(paths.npts.max(initial=0)))     # padded to its own rows' longest path, not the step's
    if n < paths.pts.shape[1]:
        paths = replace(paths, pts=np.ascontiguousarray(paths.pts[:, :n]), s=np.ascontiguousarray(paths.s[:, :n]),
                        head=np.ascontiguousarray(paths.head[:, :n]))
    return ShapeSet(ids=tuple(table.ids[i] for i in idx), kinds=("vehicle",) * len(idx), vel=table.vel[idx],
                    verts=table.verts[idx], part_owner=np.arange(len(idx)), part_area=table.part_area[idx],
                    disc_c=np.zeros((0, 2)), disc_r=np.zeros(0), disc_owner=np.zeros(0, int),
                    centre=table.centre[idx], radius=table.radius[idx], _edge_ok=table._edge_ok[idx],
                    paths=paths)
