"""The drivable area: one shapely (multi)polygon, a vectorised point test and a fast raster.

A SUMO road is a set of lane polygons (centrelines buffered by half the lane
width, flat ends), internal lanes and junction shapes. Their union is held as
one valid shapely geometry, so holes, wedges and islands are exact, and
:meth:`DrivableArea.close` removes the sub-centimetre slivers SUMO's 0.01 m
rounding leaves between adjacent lanes (a morphological closing).

Two queries run on it, both vectorised:

- :meth:`DrivableArea.contains`: points on the area (boundary included), by
  ``shapely.intersects_xy`` on the prepared geometry;
- :meth:`DrivableArea.rasterise`: a boolean mask of the cell centres of a
  regular grid that lie on the area, by an even-odd scanline over the rings:
  every ring edge gives its crossings with the row centres, the crossings of a
  row are sorted and paired into spans, and the spans are filled with one
  difference array. Cost ``O(perimeter / cell + cells)``, independent of how
  many lanes made the area.

Units: metres.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import shapely
from shapely.geometry import LineString, MultiPolygon
from shapely.geometry import Polygon as ShapelyPolygon
from shapely.geometry.base import BaseGeometry

from sumo_acodwa.geometry import Polygon, ShapeSet

#: segments per quarter circle of the round joints and of the closing [-]:
#: the chord error is r (1 - cos(pi / 64)) = 1.2e-3 r, 2 mm for a 3.2 m lane
QUAD_SEGS = 16
#: closing radius [m] for SUMO networks: closes gaps narrower than 2 x this
#: (SUMO's rounding leaves gaps up to ~5 mm; 0.05 m is 10x that, far below a car)
DEFAULT_CLOSING_M = 0.05


def lane_polygon(shape: Sequence[Sequence[float]], width_m: float) -> BaseGeometry:
    """A lane: the union of its segments' rectangles (flat ends) and of discs at its joints, radius ``width_m / 2``."""
    pts = np.asarray(shape, float).reshape(-1, 2)
    if len(pts) < 2 or width_m <= 0:
        return ShapelyPolygon()
    keep = np.r_[True, np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)]
    pts = pts[keep]
    if len(pts) < 2:
        return ShapelyPolygon()
    r = 0.5 * float(width_m)
    body = LineString(pts).buffer(r, quad_segs=QUAD_SEGS, cap_style="flat", join_style="round")
    # The flat cap also cuts the joint discs of a bend close to an end; SUMO's (and the former
    # rectangles-and-discs) lane keeps them: add back the discs of joints within 2 r of an end.
    inner = pts[1:-1]
    near = (np.hypot(*(inner - pts[0]).T) < 2 * r) | (np.hypot(*(inner - pts[-1]).T) < 2 * r)
    if near.any():
        discs = shapely.buffer(shapely.points(inner[near]), r, quad_segs=QUAD_SEGS)
        body = shapely.union_all([body, *discs])
    return body


def _as_polygonal(geom: BaseGeometry) -> BaseGeometry:
    """Only the polygon parts of a geometry (an intersection may add lines or points)."""
    if geom.is_empty or geom.geom_type in ("Polygon", "MultiPolygon"):
        return geom
    parts = [g for g in getattr(geom, "geoms", [geom]) if g.geom_type in ("Polygon", "MultiPolygon")]
    return shapely.union_all(parts) if parts else ShapelyPolygon()


@dataclass(frozen=True, eq=False)
class DrivableArea:
    """The drivable area: a valid shapely Polygon or MultiPolygon [m]. Everything outside is road boundary."""

    geom: BaseGeometry

    def __post_init__(self) -> None:
        shapely.prepare(self.geom)

    # -- construction --------------------------------------------------------
    @staticmethod
    def from_lanes(lanes: Iterable[tuple[Sequence[Sequence[float]], float]],
                   polygons: Iterable[Sequence[Sequence[float]]] = ()) -> DrivableArea:
        """From (centreline points, lane width) pairs and optional filled polygons (plazas, junctions).

        Lanes have flat ends, as SUMO draws them, and round joints (the outer
        corner of a bend is covered by a disc of the lane's half width).
        """
        pieces = [lane_polygon(shape, w) for shape, w in lanes]
        pieces += [shapely.make_valid(ShapelyPolygon(p)) for p in polygons if len(p) >= 3]
        pieces = [p for p in pieces if not p.is_empty]
        return DrivableArea(_as_polygonal(shapely.union_all(pieces)) if pieces else ShapelyPolygon())

    @staticmethod
    def box(xmin: float, ymin: float, xmax: float, ymax: float) -> DrivableArea:
        """An axis-aligned rectangle (tests, kinematic fields)."""
        return DrivableArea(shapely.box(xmin, ymin, xmax, ymax))

    def close(self, radius_m: float = DEFAULT_CLOSING_M) -> DrivableArea:
        """Morphological closing by a disc of ``radius_m``: fills gaps and holes narrower than ``2 radius_m``.

        Convex corners are kept (to the round-joint chord error); concave corners get a fillet of ``radius_m``.
        """
        if radius_m <= 0 or self.geom.is_empty:
            return self
        g = self.geom.buffer(radius_m, quad_segs=QUAD_SEGS).buffer(-radius_m, quad_segs=QUAD_SEGS)
        return DrivableArea(_as_polygonal(g))

    def clip(self, region: BaseGeometry | tuple[float, float, float, float]) -> DrivableArea:
        """The area inside ``region``: a shapely polygon (a planning corridor) or a bbox (xmin, ymin, xmax, ymax)."""
        if not isinstance(region, BaseGeometry):
            region = shapely.box(*region)
        return DrivableArea(_as_polygonal(self.geom.intersection(region)))

    # -- queries -------------------------------------------------------------
    @property
    def is_empty(self) -> bool:
        return bool(self.geom.is_empty)

    @property
    def area_m2(self) -> float:
        return float(self.geom.area)

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) [m]; ValueError when empty."""
        if self.geom.is_empty:
            raise ValueError("empty drivable area")
        return tuple(float(v) for v in self.geom.bounds)  # type: ignore[return-value]

    def contains(self, points: np.ndarray) -> np.ndarray:
        """(Q,) bool: points ``(Q, 2)`` on the drivable area (its boundary included)."""
        p = np.asarray(points, float).reshape(-1, 2)
        if self.geom.is_empty:
            return np.zeros(len(p), bool)
        return shapely.intersects_xy(self.geom, p[:, 0], p[:, 1])

    def rasterise(self, x0: float, y0: float, cell_m: float, nx: int, ny: int) -> np.ndarray:
        """(ny, nx) bool: cell centres ``(x0 + (c + 0.5) cell, y0 + (r + 0.5) cell)`` on the area.

        Even-odd scanline over every ring (exterior and holes) of the valid
        geometry. A centre exactly on a vertical boundary counts as inside
        (it agrees with :meth:`contains` up to a centre exactly on a boundary).
        """
        mask = np.zeros((ny, nx), bool)
        rs, c0, c1 = self.spans(x0, y0, cell_m, nx, ny)
        if len(rs) == 0:
            return mask
        # spans of a row do not overlap (even-odd pairs of sorted crossings), so the starts are
        # distinct, the ends are distinct, and every row's marks sum to 0: one flat cumulative sum
        diff = np.zeros(ny * (nx + 1), np.int8)
        base = rs * (nx + 1)
        diff[base + c0] = 1
        diff[base + c1] -= 1
        return np.cumsum(diff, dtype=np.int8).reshape(ny, nx + 1)[:, :nx] > 0

    def spans(self, x0: float, y0: float, cell_m: float, nx: int, ny: int) -> tuple[np.ndarray, np.ndarray,
                                                                                    np.ndarray]:
        """The :meth:`rasterise` mask as row spans ``(rows, c0, c1)`` (int64, ``c1`` exclusive, each non-empty;
        the spans of a row do not overlap): cost ``O(perimeter / cell)``, no cell array."""
        none = np.zeros(0, np.int64)
        if self.geom.is_empty or nx <= 0 or ny <= 0:
            return none, none, none
        a, b = _ring_edges(self.geom)
        if len(a) == 0:
            return none, none, none
        # rows whose centre y_r = y0 + (r + 0.5) cell satisfies min(ya, yb) <= y_r < max(ya, yb)
        ylo = np.minimum(a[:, 1], b[:, 1])
        yhi = np.maximum(a[:, 1], b[:, 1])
        r0 = np.maximum(np.ceil((ylo - y0) / cell_m - 0.5).astype(np.int64), 0)
        r1 = np.minimum(np.ceil((yhi - y0) / cell_m - 0.5).astype(np.int64), ny)  # exclusive
        n = np.maximum(r1 - r0, 0)
        if n.sum() == 0:
            return none, none, none
        e = np.repeat(np.arange(len(a)), n)
        rows = r0[e] + (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n))
        yr = y0 + (rows + 0.5) * cell_m
        t = (yr - a[e, 1]) / (b[e, 1] - a[e, 1])
        xc = a[e, 0] + t * (b[e, 0] - a[e, 0])
        order = np.lexsort((xc, rows))
        rows, xc = rows[order], xc[order]
        # crossings of a row come in pairs (closed rings): span k is [x_2k, x_2k+1]
        rs, xa, xb = rows[0::2], xc[0::2], xc[1::2]
        c0 = np.clip(np.ceil((xa - x0) / cell_m - 0.5).astype(np.int64), 0, nx)
        c1 = np.clip(np.floor((xb - x0) / cell_m - 0.5).astype(np.int64) + 1, 0, nx)  # exclusive
        ok = c1 > c0
        return rs[ok], c0[ok], c1[ok]

    def polygons(self) -> list[ShapelyPolygon]:
        """The area's polygons (with their holes), e.g. for drawing."""
        if self.geom.is_empty:
            return []
        return list(self.geom.geoms) if hasattr(self.geom, "geoms") else [self.geom]

    @cached_property
    def areas(self) -> ShapeSet:
        """The area as convex parts (constrained Delaunay triangles) in a :class:`ShapeSet`.

        For drawing code that takes convex parts; planning code uses :meth:`contains` and
        :meth:`rasterise`.
        """
        tris = []
        for poly in self.polygons():
            tris.extend(shapely.constrained_delaunay_triangles(poly).geoms)
        return ShapeSet.from_shapes([Polygon(tuple(t.exterior.coords)[:-1]) for t in tris])


def _ring_edges(geom: BaseGeometry) -> tuple[np.ndarray, np.ndarray]:
    """Start and end points ``(E, 2)`` of every edge of every ring of a (multi)polygon."""
    polys = list(geom.geoms) if isinstance(geom, MultiPolygon) or hasattr(geom, "geoms") else [geom]
    starts, ends = [], []
    for poly in polys:
        if poly.geom_type != "Polygon" or poly.is_empty:
            continue
        for ring in (poly.exterior, *poly.interiors):
            c = np.asarray(ring.coords, float)[:, :2]
            starts.append(c[:-1])
            ends.append(c[1:])
    if not starts:
        return np.zeros((0, 2)), np.zeros((0, 2))
    a, b = np.concatenate(starts), np.concatenate(ends)
    keep = a[:, 1] != b[:, 1]  # horizontal edges never cross a row centre
    return a[keep], b[keep]


def bbox_cells(bounds: tuple[float, float, float, float], cell_m: float) -> int:
    """Cells [-] of a grid of ``cell_m`` covering ``bounds``."""
    x0, y0, x1, y1 = bounds
    return int(math.ceil((x1 - x0) / cell_m)) * int(math.ceil((y1 - y0) / cell_m))


def planning_bbox(area_bounds: tuple[float, float, float, float], start: tuple[float, float],
                  goal: tuple[float, float], margin: float) -> tuple[float, float, float, float]:
    """The drivable area's bounds cut to start and goal plus a margin [m]."""
    x0 = max(area_bounds[0], min(start[0], goal[0]) - margin)
    y0 = max(area_bounds[1], min(start[1], goal[1]) - margin)
    x1 = min(area_bounds[2], max(start[0], goal[0]) + margin)
    y1 = min(area_bounds[3], max(start[1], goal[1]) + margin)
    return x0, y0, x1, y1
