"""The costmap: the layers the planners read, kept current with the snapshot's static obstacles.

Nav2's layered costmap is the model; here the layers are:

- **static**: the clearance field of the drivable area's edge and the static obstacles (parked
  and stopped vehicles, POIs, polygons) on the planning area, fine cells
  (:class:`~sumo_acodwa.planning.grid.ClearanceField`); the local controllers read it, exact
  geometry near the car (``near_static``) where its bound is in doubt;
- **inflation**: the route grid's lethal cells (half the car's width plus ``map.min_clearance_m``)
  and the cost that falls off to ``comfort_m`` (:class:`~sumo_acodwa.planning.grid.RouteGrid`);
- **lanes** (:class:`LaneLayer`, on a network with lanes): the cost of driving against a lane, off
  the route's edges, with the body across a lane line, and a road edge that costs only within the
  distance threshold of the car's side.

Moving obstacles are not rasterised: the local controllers predict them (their keep-out is the
rollouts' clearance). The layers are rebuilt when ``snapshot.static_version`` changes; the
per-obstacle patches of the static layer are cached across rebuilds, and its road-edge field, and the
whole static layer and route grid of one set of static obstacles, may be shared with the other egos
planning on the same area and box (:meth:`Costmap.share`); a fleet's egos on any area and box share the
road edge's tiles (its :class:`~sumo_acodwa.planning.clearance_field.EdgeTiles`).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from sumo_acodwa.config import Config, MapConfig, PlannerConfig, VehicleConfig
from sumo_acodwa.drivable import planning_bbox
from sumo_acodwa.geometry import ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField, EdgeTiles, obstacle_keys
from sumo_acodwa.planning.lanes import LaneMap
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.route_grid import RouteGrid
from sumo_acodwa.planning.world import Snapshot


@dataclass(frozen=True)
class LaneLayer:
    """The lane costs of the route grid (``planner.wrong_way_cost``, ``off_route_cost``,
    ``lane_body_cost``) for a car ``half_width_m`` wide; ``edge_comfort_m``: the road edge costs only
    within this distance of the car's centre [m]."""

    lanes: LaneMap
    wrong_way_cost: float
    off_route_cost: float
    body_cost: float
    half_width_m: float
    edge_comfort_m: float


class Costmap:
    """The layers of one ego's planning area (module doc)."""

    def __init__(self, map_cfg: MapConfig, planner: PlannerConfig, clearance_cap_m: float, dist_threshold_m: float,
                 plan_box: tuple[float, float, float, float] | None = None) -> None:
        """``map_cfg``: the ``map`` section; ``planner``: the lane costs' section; ``clearance_cap_m`` and
        ``dist_threshold_m``: the DWA's (the static layer measures as far as the DWA reads, the road edge
        costs within the threshold). ``plan_box``: the planning area (xmin, ymin, xmax, ymax) [m]; default
        the drivable area's bounds cut to start and goal plus ``map.area_margin_m``, fixed at the first
        build."""
        self.map = map_cfg
        self.planner = planner
        self.clearance_cap_m = clearance_cap_m
        self.dist_threshold_m = dist_threshold_m
        self.box = plan_box
        self.field: ClearanceField | None = None
        self.grid: RouteGrid | None = None
        self.version: int | None = None          # the static version the layers were built for
        self._cache: dict = {}                    # the static layer's road edge and per-obstacle patches
        self._shared: dict | None = None          # the road-edge field of other egos on this area and box
        self.pool: EdgeTiles | None = None         # the road-edge tiles of every ego on this network (share)

    @classmethod
    def of(cls, cfg: Config, plan_box: tuple[float, float, float, float] | None = None) -> Costmap:
        """A costmap with ``cfg``'s sections."""
        return cls(cfg.map, cfg.planner, cfg.dwa.clearance_cap_m, cfg.dwa.dist_threshold_m, plan_box)

    def inflation_m(self, veh: VehicleConfig) -> float:
        """The lethal distance of the route grid [m]: half the car's width plus the hard minimum clearance."""
        return 0.5 * veh.width_m + self.map.min_clearance_m

    def comfort_m(self, veh: VehicleConfig) -> float:
        """Clearance [m] beyond which the route grid is free of cost: half width + puff radius + route margin
        (the paper's inflation by the puffing radius, as the reach of the cost)."""
        return self.map.puff_radius_m + 0.5 * veh.width_m + self.map.route_margin_m

    def field_cap(self, veh: VehicleConfig) -> float:
        """How far the static layer measures clearance [m]: what the DWA and the route grid read, two cells more."""
        return max(self.clearance_cap_m, self.comfort_m(veh)) + 2 * self.map.field_cell_m

    def set_box(self, plan_box: tuple[float, float, float, float]) -> None:
        """Build on ``plan_box`` from the next update on (the caller grew the drivable area)."""
        self.box = plan_box
        self._cache = {}
        self.version = None

    def share(self, shared: dict, pool: EdgeTiles | None = None) -> None:
        """Share the layers through ``shared``, a dict the caller keeps per planning area and box for
        every ego planning there (a flow's vehicles on one route; the caller keeps the areas and lane
        maps it hands out for as long as the dict): the road-edge field (the first build fills it, later
        ones start from it instead of computing it again; ClearanceField.build keys it by grid, cap and
        area, and on another computes its own), and while some ego holds them the whole static layer of
        each set of static obstacles (the same shapes, in any order: the same field) and the route grid
        on it for each car size and set of lane costs, so egos in the same static world hold one of each
        instead of a copy each. Every layer is the one the ego would have built, bit for bit.

        ``pool``: the road-edge tiles of every ego on the network, whatever its area and box
        (:class:`~sumo_acodwa.planning.clearance_field.EdgeTiles`): the static layer's grid starts on
        the pool's lattice (its box widened by less than a tile, 3.2 m at 0.1 m cells, on the low
        sides) and holds the road edge in the pool's array, each tile the pool's copy wherever the
        ego's own equals it (to ``SHARE_TOL_M``, float rounding), so egos on crossing and shared streets
        hold those tiles once."""
        self._shared = shared
        if pool is not self.pool:
            self.pool = pool
            self._cache = {}
            self.version = None

    def shared_plans(self) -> weakref.WeakValueDictionary | None:
        """Where the egos sharing these layers (:meth:`share`) find each other's first plans
        (:func:`~sumo_acodwa.planning.planners.first_plan`); None when the costmap shares nothing."""
        if self._shared is None:
            return None
        return self._shared.setdefault("plans", weakref.WeakValueDictionary())

    def stale(self, snap: Snapshot) -> bool:
        """Whether the layers were built for other static obstacles than ``snap``'s."""
        return snap.static_version != self.version

    def build(self, snap: Snapshot, veh: VehicleConfig) -> None:
        """All layers for ``snap``'s static obstacles and lanes."""
        m = self.map
        if self.box is None:
            self.box = planning_bbox(snap.area.bounds(), (snap.ego.x, snap.ego.y), snap.goal, m.area_margin_m)
        sh = self._shared
        if sh is not None and "edge" in sh and not self._cache:
            self._cache.update(key=sh["key"], tiles=sh["tiles"], edge=sh["edge"], pool=sh.get("pool"), patches={})
        cap = self.field_cap(veh)
        lanes, pl = self.lane_layer(snap, veh), self.planner
        fkey = gkey = None
        field = grid = None
        if sh is not None:   # another ego on this area and box may have built these layers already
            fkey = (m.field_cell_m, cap, self.box, id(snap.area), id(self.pool),
                    frozenset(obstacle_keys(snap.static)))
            field = sh.setdefault("fields", weakref.WeakValueDictionary()).get(fkey)
        replaced = False   # the build replaced the edge the dict holds
        if field is None:
            edge0 = self._cache.get("edge")
            field = ClearanceField.build(snap.area, snap.static, m.field_cell_m, cap, self.box, self._cache, self.pool)
            if sh is not None:
                sh["fields"][fkey] = field
                # it moved the edge into its field, or (made for another pool, or none) built its own
                replaced = edge0 is not None and sh.get("edge") is edge0
        if sh is not None and (replaced or "edge" not in sh):
            # the dict holds the four of one build, never one build's key with another's edge
            sh.update(key=self._cache["key"], tiles=self._cache["tiles"], edge=self._cache["edge"],
                      pool=self._cache.get("pool"))
        if sh is not None:
            gkey = (id(field), m.route_cell_m, self.inflation_m(veh), self.comfort_m(veh), m.cost_scale,
                    id(snap.lanes), pl.wrong_way_cost, pl.off_route_cost,
                    lanes.edge_comfort_m if lanes is not None else None, 0.5 * veh.width_m, pl.lane_body_cost)
            grid = sh.setdefault("grids", weakref.WeakValueDictionary()).get(gkey)
            # the key holds the lane map's id only, and the grid a resampled copy: a lane map of another
            # route (another simulation on this network) that has died may leave its id to this one, whose
            # grid has that route's lane costs; the grid's lane map must be this very one
            made_for = sh.setdefault("grid_lanes", {}).get(gkey)
            if grid is not None and (grid.source is not field
                                     or (made_for() if made_for is not None else None) is not snap.lanes):
                grid = None
        if grid is None:
            grid = RouteGrid.from_field(field, m.route_cell_m, self.inflation_m(veh), self.comfort_m(veh),
                                        m.cost_scale, snap.lanes, pl.wrong_way_cost, pl.off_route_cost,
                                        lanes.edge_comfort_m if lanes is not None else None, 0.5 * veh.width_m,
                                        pl.lane_body_cost)
            if sh is not None:
                sh["grids"][gkey] = grid
                sh["grid_lanes"][gkey] = weakref.ref(snap.lanes) if snap.lanes is not None else (lambda: None)
        self.field, self.grid = field, grid
        self.version = snap.static_version

    def lane_layer(self, snap: Snapshot, veh: VehicleConfig) -> LaneLayer | None:
        """The lane costs on a network with lanes (None in free space, as in the paper)."""
        if snap.lanes is None:
            return None
        pl = self.planner
        return LaneLayer(snap.lanes, pl.wrong_way_cost, pl.off_route_cost, pl.lane_body_cost, 0.5 * veh.width_m,
                         0.5 * veh.width_m + self.dist_threshold_m)

    def cache_copy(self) -> dict:
        """A copy of the static layer's patch cache, for a build in a worker thread (:meth:`static_with`)
        while the control thread goes on using its own."""
        return dict(self._cache, patches=dict(self._cache.get("patches", {})))

    def static_with(self, snap: Snapshot, veh: VehicleConfig, static: ShapeSet, cache: dict) -> ClearanceField:
        """A static layer of the obstacles ``static`` on this box, built on ``cache`` (:meth:`cache_copy`)."""
        assert self.box is not None
        return ClearanceField.build(snap.area, static, self.map.field_cell_m, self.field_cap(veh), self.box, cache,
                                    self.pool)

    def route_blocked(self, route: Route, s_from: float, blocked_at_plan: np.ndarray | None) -> bool:
        """Whether ``route`` beyond ``s_from`` (and the car's cell) crosses a cell of the route grid
        blocked since ``blocked_at_plan`` (the grid's lethal cells when the route was planned: a
        drivable route may pass cells the coarse raster calls lethal, it was planned on the exact
        footprint), or leaves the grid."""
        assert self.grid is not None
        step = 0.5 * self.grid.spec.cell
        s = np.arange(s_from + 2.0 * self.grid.spec.cell, route.length_m - step, step)
        if len(s) == 0:
            return False
        pts = np.array([route.point_at(float(v)) for v in s])
        rc = self.grid.spec.to_cell(pts)
        ok = self.grid.spec.inside(rc)
        blocked = self.grid.blocked
        if blocked_at_plan is not None and blocked_at_plan.shape == blocked.shape:
            blocked = blocked & ~blocked_at_plan
        return bool((~ok).any() or blocked[rc[ok, 0], rc[ok, 1]].any())
