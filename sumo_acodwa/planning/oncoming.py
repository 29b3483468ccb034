"""Gap acceptance before a pass through the oncoming lane (a two-way street with parked cars).

On a two-way street a row of parked cars in the ego's lane is passed through the
oncoming lane. Entering that lane when an oncoming car will arrive before the pass
is over ends with both cars nose to nose: the oncoming driver brakes for the ego,
the ego cannot finish the pass nor get back. A driver waits behind the parked cars,
wholly in the own lane, until the oncoming traffic leaves a gap long enough for the
whole pass (Autoware's obstacle avoidance checks the oncoming lane the same way).

The route ahead is read against the lane map (:class:`~sumo_acodwa.planning.lanes.LaneMap`):
a **stretch** is a run of route arc lengths where a side of the car, at the route's
heading, lies 0.3 m (``-SIDE_MARGIN_M``) deep in a lane of the opposite direction
(:meth:`LaneMap.sides_opposed`) with a static obstacle within :data:`BLOCKAGE_REACH_M` of
the car's side (a route drifting along the centre line with nothing beside it is no pass);
stretches closer than ``traffic.merge_gap_m`` are one pass. Before the next stretch
the ego needs the time to drive from where it is to the stretch's end plus half
its length: up to the stretch at its speed, in it at ``traffic.pass_speed_mps``, accelerating at
``traffic.pass_accel_mps2``, and beside the first obstacle of a row where the road is narrow
(:func:`narrow_parts`) at ``traffic.pass_narrow_mps``, as slowly as the local planner creeps past a
van standing well into the lane, and so is the swing-out round the blockage's first obstacle
(:meth:`GapKeeper.swing_out`; at the ego's speed if that is more). Every vehicle near the route (within
``traffic.lateral_reach_m``) is projected onto the route -- its position and speed
measured along the road, so a car on a curve is followed round it rather than on a
straight line; beyond the route's end (the goal) along the line of its last tangent (:func:`beyond_end`)
-- and an oncoming one (heading against the route) must still need
``traffic.gap_margin_s`` more than that to bring its front to the stretch's end plus
``traffic.exit_buffer_m`` plus its own way to a stop at ``traffic.oncoming_decel_mps2``
(a driver meeting a car still half in their lane brakes for it); with ``traffic.gone_by`` (off by default),
for a car whose body keeps ``traffic.gone_by_margin_m`` off the oncoming lanes, one whose rear will have passed
the ego's front before the body, driven along the route, comes that near them has gone by, and a wall along
the divide keeps the body off them until it has (:func:`swing_time`, :meth:`GapKeeper._gone_wall`). A vehicle standing in
the stretch (a queue) blocks it. Only vehicles in the oncoming lanes the pass's body enters count:
one whose body keeps more than ``traffic.lane_margin_m`` beyond the pass's depth from the divide
between the two directions (:func:`depth_beyond_divide`, :func:`pass_depth`) drives in a lane the
pass does not use (the outer oncoming lane of two).

When the gap is not there, :meth:`GapKeeper.hold` returns a virtual standing obstacle
across the road ``HOLD_BACK_M`` before the point where the route starts to leave its lane's
centre for the stretch (as the traffic rules' stop lines are), so the
local planner brings the car to a stand before it, in its own lane, and goes when the
obstacle is lifted. Once the gap is there and the car can no longer stop before the
entry braking at ``traffic.wait_decel_mps2``, it is committed to the pass. A car held while its
body is not wholly in its own lane (back from the last pass) gets its line ``STRAIGHTEN_GAP_M``
before the blockage instead, slows and straightens into its lane; one with a side well over an
oncoming lane that cannot stop gently before that line gets no line -- it would stand there, in the
oncoming traffic's way -- but the same decision, and while it says wait the speed cap slows the
car for the wait point ahead, so that it reaches its own lane able to stop there rather than
committed by its speed. Two passes between which the route does not keep the car wholly in its
own lane for its length and a little more are one pass: between them is no place to wait. On by
default (``traffic.gap_acceptance``): docs/results.md section 7 says what it does.

The next pass's gap is checked from inside the current one; when it is not there the car slows and
pulls in behind the blockage, towards a line no nearer than ``STRAIGHTEN_GAP_M`` before the next blockage,
and a car held while its body is still over the centre line waits there instead of at the usual line
(:meth:`GapKeeper.step`).
With ``traffic.row_by_row`` (off by default) a stretch is cut at the rows of its blockage instead
(:func:`blockage_rows`, :func:`split_rows`): two rows between which the own lane holds the car's swing in, a
stand wholly in its lane and the swing out again (:func:`tuck_fits`) are two passes, and the car pulls in
between the rows and waits there; closer rows stay one pass (:func:`merge_tight_rows`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from sumo_acodwa.config import TrafficConfig
from sumo_acodwa.geometry import Rect, ShapeSet
from sumo_acodwa.planning.clearance_field import ClearanceField
from sumo_acodwa.planning.footprint_clearance import exact_static_clearance
from sumo_acodwa.planning.lanes import WRONG_WAY_COS, LaneMap
from sumo_acodwa.planning.route import Route
from sumo_acodwa.planning.world import EgoState, Snapshot

#: the speed [m/s] of the oncoming vehicle assumed beyond sight where the lane's limit is not known (50 km/h)
PHANTOM_MPS = 13.9
#: a stretch is a pass when a static obstacle comes within this [m] of the car's side in it
BLOCKAGE_REACH_M = 1.5
#: a stretch is read this far [m] beyond the look-ahead for its end
MAX_STRETCH_M = 300.0
#: sample spacing of the route ahead [m]
STEP_M = 0.5
#: an oncoming vehicle's heading is within this of the route's reversed tangent (cos) [-]
ONCOMING_COS = -0.5
#: below this along-road speed [m/s] a vehicle counts as standing
STANDING_MPS = 0.5
#: depth [m] of the virtual obstacle along the road and its reach across it from the route [m]
HOLD_DEPTH_M, HOLD_HALF_SPAN_M = 1.0, 6.0
#: the virtual obstacle stands this far [m] before where the route starts to leave its lane's centre
#: for the stretch: a car turning out towards the look-ahead point swings its front corner over the
#: centre line before its centre's side reaches it, and from a stand it needs room to pull out
HOLD_BACK_M = 2.0
#: a side of the car this far [m] short of the oncoming lane counts as over it; negative: the side must
#: reach that far into it. A route brushing the centre line, as the lane costs leave it free to, is no
#: pass: a margin of 0 or more takes a route a little off its lane's centre for a long pass, and the
#: car waits for a gap it does not need
SIDE_MARGIN_M = -0.3
#: the route leaves its lane's centre where a side comes within this [m] of an oncoming lane (a 1.8 m
#: car centred in a 3.2 m lane keeps 0.7 m); the wait point is looked for at most PULL_OUT_M before the stretch
CENTRE_MARGIN_M, PULL_OUT_M = 0.6, 15.0
#: between two passes the route must keep both sides STAND_SIDE_M [m] off the oncoming lane for the car's
#: length, HOLD_BACK_M and STAND_MARGIN_M [m] on end, or the two are one pass: with less there is no place
#: to wait wholly in the own lane (the car stands turned, its nose over the centre line, and the oncoming
#: car stops for it)
STAND_SIDE_M, STAND_MARGIN_M = 0.0, 6.0
#: rows of a blockage (its static obstacles beside a stretch, grouped along the route where less than
#: ``TUCK_M`` apart): a pass ends ROW_TAIL_M [m] beyond a row's last obstacle, where the car's rear is back
#: in its own lane (the routes and the local planner pull in within 4-6 m behind a parked car), and the
#: next begins ROW_LEAD_M [m] before the next row's first obstacle (where its side crosses the centre line)
ROW_TAIL_M, ROW_LEAD_M = 6.0, 4.0
#: a car held before a pass aims at its own lane this far [m] ahead of its front, and at most as far beyond
#: the wait line (the line stops it): aimed at a point just before the line, a car pulling in after a row
#: turned towards it and stood there at 16 deg, its rear corner 0.7 m over the centre line (field 98008);
#: aimed at a point far beyond, it converged on its lane too slowly to be in it at the line
WAIT_AIM_M = 6.0
#: a car that will pull in between two rows is slowed to TUCK_MPS [m/s] from TUCK_SLOW_M [m] before the
#: end of the row it is passing
TUCK_MPS, TUCK_SLOW_M = 5.0, 10.0
#: a static obstacle within this [m] of the car's side on the route beside a stretch belongs to its
#: blockage's rows (beside a parked row the route runs in the oncoming lane, 2-3 m off the cars)
ROW_REACH_M = 3.5
#: with ``traffic.row_by_row`` the wait line before a row stands at most this far [m] before its first obstacle (else
#: ``traffic.wait_back_max_m``, the same 9 m by default, caps it before a blockage): a route that leaves
#: its lane's centre early (a gentle lane change, 20 m and more before a parked row on field 98030) would
#: otherwise hold the car 40 m back, and the pass from there is too long for any gap at 700 veh/h
WAIT_BACK_MAX_M = 9.0
#: a car held before a pass aims at a point of its own lane where its sides keep this far [m] off the
#: oncoming lane (the route there may already lean over the centre line): about its lane's centre (a
#: 1.8 m car in a 3.2 m lane keeps 0.7 m), so that a car pulling in after a row, stopped by the wait
#: line before it is straight, has no corner over the line (0.3 m left a rear corner 0.13 m over)
OWN_LANE_SLACK_M = 0.6
#: a car held before a pass whose body is not wholly in its own lane (back from the last pass, a rear corner
#: still over the centre line) may drive on up to this far [m] before the blockage's first obstacle to
#: straighten into its lane: stopped at the usual wait line turned, a corner over the line, it held the
#: oncoming car, which the keeper then waited for (field 94004: 220 s); with 1 m, on a curve (field 91026)
#: it stood too close to the first parked car to pull out, and the recovery gave up
STRAIGHTEN_GAP_M = 4.0
#: a held car aimed at its own lane aims WAIT_AIM_M ahead of its front, or as far as it drives in this long [s]
STRAIGHTEN_AIM_S = 1.5
#: and slows to TUCK_MPS by at most this much [m/s] a control step
STRAIGHTEN_BRAKE_MPS = 0.25
#: the body counts as wholly in its own lane for the wait with both sides this far [m] off the oncoming lane
STRAIGHT_SLACK_M = 0.1
#: an aborted pass backs the car at most this far [m] to bring its body back into its own lane
ABORT_BACK_M = 12.0
#: an aborted pass ends with the car's front at least this far [m] behind the blockage's first obstacle
ABORT_GAP_M = 1.0
#: an abort's stop line stands this far [m] beyond the car's front and its way to a stop at wait_decel_mps2
ABORT_LINE_M = 1.5
#: an aborted pass whose car stands this long [s] without a way back (a car closed up behind it) is completed
ABORT_GIVE_UP_S = 3.0
#: the return of an aborted pass keeps this much [m] from the static obstacles and the road's edge, and its
#: pure pursuit (reversing) aims this far [m] back along the route
ABORT_CLEAR_M, ABORT_LOOK_M = 0.15, 4.0


#: two stretches read at different steps whose starts lie this close [m] are one (:meth:`Stretch.same`)
SAME_STRETCH_M = 2.0
#: the swing-out round a blockage's first obstacle (:meth:`GapKeeper.swing_out`) ends this far [m] past the
#: obstacle's nearest point along the route: there the car is lined up beside it and speeds up (field 89014:
#: 2 m/s up to 0.7 m before the parked row, 5 m/s 4 m on)
SWING_ON_M = 1.0
#: with ``traffic.gone_by`` an oncoming vehicle counts as gone by when its rear will be this far [m] past the
#: ego's front at the moment the body comes within ``traffic.gone_by_margin_m`` of its lane
GONE_BY_LEAD_M = 1.0
#: while a vehicle counted as gone by is still ahead of the ego's front a wall of standing virtual pieces lies along
#: the divide, its near face this less ``traffic.gone_by_margin_m`` [m] beyond it in the oncoming lane (0.2 m): the
#: local planner keeps dwa.dist_threshold_m (0.5 m) to it at speed, as measured by its disc cover, which takes the
#: ego about 0.2 m wider than it is, so the body keeps about the margin from the divide while it rolls on (with the
#: face nearer, the car in its lane was already nearer than the threshold, kept to its clearance less 2 cm, and
#: crept at 0.2 m/s: field 88012); creeping, at map.min_clearance_m (0.2 m), about 0.2 m. The pieces' length
#: along the road and depth across it [m], and how far [m] beyond the ego's front and its way to a stop at
#: ``traffic.wait_decel_mps2`` the wall reaches
WALL_KEEP_M, WALL_PIECE_M, WALL_DEPTH_M, WALL_AHEAD_M = 0.6, 2.0, 0.4, 6.0
#: in a pass, the wall beyond the pass's depth (:meth:`GapKeeper._depth_wall`) reaches at most this far [m] beyond
#: the ego's front (the local planner's horizon at the pass's speeds), and it stands while an oncoming vehicle in a
#: lane beyond that depth is within this [m] beyond the stretch's end
DEPTH_WALL_AHEAD_M, DEPTH_WALL_SIGHT_M = 30.0, 150.0
#: a piece of that wall stands only where this much [m] of oncoming lane lies beyond it (a lane a car can drive in);
#: a body already deeper than the wall's face keeps this [m] to it (dwa.dist_threshold_m, 0.5 m, and the disc
#: cover's 0.2 m, with 0.2 m to spare: nearer, every arc fell under the threshold at once)
DEPTH_WALL_ROOM_M, DEPTH_WALL_KEEP_M = 1.5, 0.9

#: the run [m] of the car's centre from its usual wait (its front 6-8 m behind the blockage's first obstacle)
#: to the swing-out's end: over it the local planner swings out at about ``traffic.pass_narrow_mps``; from
#: farther back it turns out over the longer run in about the same time, faster (:func:`pass_speeds`)
SWING_RUN_M = 10.0


@dataclass(frozen=True)
class Stretch:
    """Route arc lengths [m] where the car's body lies over an oncoming lane: from ``s_in`` to ``s_out``."""

    s_in: float
    s_out: float

    def same(self, other: Stretch | None) -> bool:
        """Whether ``other`` is this stretch as read at another step (its start within
        :data:`SAME_STRETCH_M`: the route's samples move a little as the ego drives on)."""
        return other is not None and abs(other.s_in - self.s_in) < SAME_STRETCH_M


def stretches(route: Route, lanes: LaneMap, half_width: float, s0: float, s1: float,
              merge_gap_m: float, stand_m: float = 0.0, centre_half_width: float | None = None) -> list[Stretch]:
    """The stretches of ``route`` between arc lengths ``s0`` and ``s1`` [m] where a side of a car
    ``2 half_width`` wide, at the route's heading, lies on a lane against it; runs closer than
    ``merge_gap_m`` merged, and runs between which the route does not stay ``stand_m`` [m] on end
    with both sides of a car ``2 centre_half_width`` wide off the oncoming lanes (no room to stand
    wholly in the own lane between the two passes, so no wait between them)."""
    s1 = min(s1, route.length_m)
    if s1 - s0 < STEP_M:
        return []
    # on a fixed grid of arc lengths: samples that move with the ego flip a borderline merge from one step to the
    # next (one row or three rows read as one pass, 22 m or 125 m, on field 89024)
    s = np.arange(math.floor(s0 / STEP_M) * STEP_M, s1, STEP_M)
    pts = route.points_at(s)
    ahead = route.points_at(s + STEP_M)
    heading = np.arctan2(ahead[:, 1] - pts[:, 1], ahead[:, 0] - pts[:, 0])
    opp = lanes.sides_opposed(pts, heading, half_width)
    if not opp.any():
        return []
    runs = list(zip(*(r.tolist() for r in _runs(opp))))
    centred = None
    if stand_m > 0.0 and centre_half_width is not None:
        centred = ~lanes.sides_opposed(pts, heading, centre_half_width)
    out = [[float(s[runs[0][0]]), float(s[runs[0][1] - 1])]]
    for k, (a, b) in enumerate(runs[1:]):
        merge = float(s[a]) - out[-1][1] <= merge_gap_m
        if not merge and centred is not None:
            merge = _longest_run(centred[runs[k][1]:a]) * STEP_M < stand_m
        if merge:
            out[-1][1] = float(s[b - 1])
        else:
            out.append([float(s[a]), float(s[b - 1])])
    return [Stretch(a, b) for a, b in out]


def _runs(flags: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The runs of True in ``flags``: their first indices and the indices just past their ends."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], flags.astype(np.int8), [0]])))
    return edges[::2], edges[1::2]


def _longest_run(flags: np.ndarray) -> int:
    """The length of the longest run of True in ``flags``."""
    a, b = _runs(flags)
    return int((b - a).max()) if len(a) else 0


def along_route(route: Route, xy: np.ndarray, yaw: np.ndarray, s0: float, s1: float,
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Project points ``xy (K, 2)`` with headings ``yaw (K,)`` onto the route between ``s0`` and ``s1``:
    their arc length [m], distance from the route [m] and the cosine of their heading against the
    route's tangent there [-]."""
    s0, s1 = max(s0, 0.0), min(s1, route.length_m)
    k = len(xy)
    if k == 0 or s1 <= s0:
        return np.zeros(k), np.full(k, np.inf), np.zeros(k)
    s = np.arange(s0, s1 + STEP_M, STEP_M)
    a = route.points_at(s[:-1])
    b = route.points_at(s[1:])
    ab = b - a
    seg = np.maximum(np.hypot(ab[:, 0], ab[:, 1]), 1e-9)
    u = np.clip(((xy[:, None, 0] - a[None, :, 0]) * ab[None, :, 0]
                 + (xy[:, None, 1] - a[None, :, 1]) * ab[None, :, 1]) / seg[None] ** 2, 0.0, 1.0)
    qx = a[None, :, 0] + u * ab[None, :, 0]
    qy = a[None, :, 1] + u * ab[None, :, 1]
    d = np.hypot(xy[:, None, 0] - qx, xy[:, None, 1] - qy)
    j = np.argmin(d, axis=1)
    rows = np.arange(k)
    tangent = np.arctan2(ab[j, 1], ab[j, 0])
    return s[j] + u[rows, j] * seg[j], d[rows, j], np.cos(yaw - tangent)


#: beyond the route's end a vehicle counts within ``lateral_reach_m`` plus this share of its distance past the
#: end squared [1/m] of the end's tangent line: a road bending at a radius of 1 / (2 * this) or more
BEYOND_BEND_PER_M = 1.0 / 200.0


def beyond_end(route: Route, xy: np.ndarray, yaw: np.ndarray, s: np.ndarray, d: np.ndarray, cos: np.ndarray,
               reach_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`along_route`'s ``(s, d, cos)`` with the vehicles beyond the route's end measured along the
    line of its last tangent: its arc length plus the distance along that line, the distance off it and
    the cosine of the heading against it, for those that lie ahead of the end within ``reach_m`` of the
    line (plus :data:`BEYOND_BEND_PER_M` times the distance along squared: the road may bend). The route
    ends at the goal, and an oncoming car beyond it (the road goes on) is on its way to the pass: measured
    from the route's last point alone it lay off the street until it was 7 m from the goal, and it met
    the ego coming off the last row of a street (field 89028)."""
    if len(xy) == 0 or route.length_m < STEP_M:
        return s, d, cos
    end = route.length_m
    tail = (s >= end - STEP_M) & (d > reach_m)
    if not tail.any():
        return s, d, cos
    a = np.asarray(route.point_at(end))
    h = float(_tangent(route, np.array([end - STEP_M]))[0])
    t = np.array([math.cos(h), math.sin(h)])
    rel = xy[tail] - a[None, :]
    along = rel @ t
    across = np.abs(rel[:, 0] * t[1] - rel[:, 1] * t[0])
    ok = (along > 0.0) & (across <= reach_m + BEYOND_BEND_PER_M * along * along)
    idx = np.flatnonzero(tail)[ok]
    s, d, cos = s.copy(), d.copy(), cos.copy()
    s[idx] = end + along[ok]
    d[idx] = np.minimum(across[ok], reach_m)
    cos[idx] = np.cos(yaw[idx] - h)
    return s, d, cos


def time_to_cover(v_allowed: np.ndarray, step_m: float, v0: float, accel: float) -> float:
    """Time [s] to drive samples ``step_m`` [m] apart whose speeds are capped at ``v_allowed (N,)`` [m/s],
    from speed ``v0`` accelerating at ``accel`` [m/s^2] (no braking ahead of a lower cap: a lower bound
    only where the caps fall)."""
    if len(v_allowed) == 0:
        return 0.0
    v = max(v0, 0.0)
    t = 0.0
    for cap in np.maximum(np.asarray(v_allowed, float), 0.1):
        v1 = min(cap, math.sqrt(v * v + 2.0 * accel * step_m))
        t += 2.0 * step_m / (min(v, cap) + v1)
        v = v1
    return t


#: spacing [m] of the points sampled across a body and along its normal by :func:`depth_beyond_divide`
ACROSS_STEP_M = 0.1
#: how far [m] beyond a body's side :func:`depth_beyond_divide` looks for a lane of the other direction
ACROSS_REACH_M = 8.0
#: narrow parts of a pass closer than this [m] are beside one row of obstacles (:func:`narrow_parts`)
ROW_GAP_M = 10.0
#: a gap in the lane map across the road of at most this many of its cells between two lanes is road
#: (:func:`free_width`)
LANE_HOLE_CELLS = 2


def depth_beyond_divide(lanes: LaneMap, xy: np.ndarray, heading: np.ndarray, half_width: np.ndarray | float,
                        ) -> tuple[np.ndarray, np.ndarray]:
    """How deep bodies centred at ``xy (K, 2)``, ``2 half_width`` wide across ``heading (K,)`` [rad], lie
    beyond the divide between the lanes of ``heading``'s direction and those against it: over the
    body's cross-section, a point on a lane against ``heading`` lies as deep as its distance along the
    normal to the nearest lane with ``heading`` (within :data:`ACROSS_REACH_M` of the side; farther:
    that far), one on a lane with ``heading`` at 0. ``(nearest, deepest)`` [m] per body: the least and
    greatest depth of its points (NaN: no point of it on a lane).

    For the ego heading along its route, ``deepest`` is how far its body enters the oncoming lanes;
    for an oncoming vehicle, with ``heading`` its own reversed (the ego's direction), ``nearest`` is how
    far from the divide its body keeps on its side of the road: a car in the inner oncoming lane of a
    street with two lanes each way keeps about 0.7 m, one in the outer lane 3.9 m."""
    xy = np.asarray(xy, float).reshape(-1, 2)
    h = np.asarray(heading, float).reshape(-1)
    hw = np.broadcast_to(np.asarray(half_width, float), h.shape)
    k = len(h)
    if k == 0:
        return np.zeros(0), np.zeros(0)
    reach = float(hw.max()) + ACROSS_REACH_M
    u = np.arange(-reach, reach + 0.5 * ACROSS_STEP_M, ACROSS_STEP_M)                  # (U,)
    n = np.stack([-np.sin(h), np.cos(h)], -1)                                          # (K, 2)
    pts = xy[:, None, :] + u[None, :, None] * n[:, None, :]                            # (K, U, 2)
    d, _ = lanes.cells_at(pts)
    with np.errstate(invalid="ignore"):
        c = np.cos(h[:, None] - d)
        against = np.isfinite(d) & (c < WRONG_WAY_COS)
        along = np.isfinite(d) & (c > -WRONG_WAY_COS)
    # the body's samples: the distance along the normal from each to the nearest sample on a lane with the heading
    b = np.flatnonzero(np.abs(u) <= float(hw.max()) + 1e-9)
    gap = np.abs(u[b][:, None] - u[None, :])                                            # (B, U)
    to_along = np.where(along[:, None, :], gap[None], ACROSS_REACH_M).min(axis=2)      # (K, B)
    depth = np.where(against[:, b], to_along, 0.0)
    body = (np.abs(u[b])[None, :] <= hw[:, None] + 1e-9) & (against[:, b] | along[:, b])
    near = np.where(body, depth, np.inf).min(axis=1)
    deep = np.where(body, depth, -np.inf).max(axis=1)
    none = ~body.any(axis=1)
    return np.where(none, np.nan, near), np.where(none, np.nan, deep)


def _across(route: Route, lanes: LaneMap, s: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Across the route at arc lengths ``s (N,)``, at the offsets ``u (U,)`` [m] along its normal (left positive):
    whether each point lies on a lane against the route's heading and on one with it, ``(N, U)`` each."""
    pts, h = route.points_at(s), _tangent(route, s)
    n = np.stack([-np.sin(h), np.cos(h)], -1)
    d, _ = lanes.cells_at(pts[:, None, :] + u[None, :, None] * n[:, None, :])
    with np.errstate(invalid="ignore"):
        c = np.cos(h[:, None] - d)
        return np.isfinite(d) & (c < WRONG_WAY_COS), np.isfinite(d) & (c > -WRONG_WAY_COS)


def divide_offsets(route: Route, lanes: LaneMap, s: np.ndarray, u_from: float) -> tuple[np.ndarray, np.ndarray]:
    """Where the divide between the route's direction and the lanes against it lies across the route at arc
    lengths ``s (N,)``, looked for from ``u_from`` [m] (the ego's offset from the route, left positive): the
    signed offset [m] of the first point on a lane against the route's heading nearest to ``u_from`` along the
    normal (sampled every :data:`ACROSS_STEP_M` within :data:`ACROSS_REACH_M`), less half a sample, and the side
    it lies on (+1 left, -1 right); nan and 0 where none is."""
    s = np.asarray(s, float)
    if len(s) == 0:
        return np.zeros(0), np.zeros(0)
    u = u_from + np.arange(-ACROSS_REACH_M, ACROSS_REACH_M + 0.5 * ACROSS_STEP_M, ACROSS_STEP_M)
    against, _ = _across(route, lanes, s, u)
    dist = np.where(against, np.abs(u - u_from)[None, :], np.inf)
    j = np.argmin(dist, axis=1)
    rows = np.arange(len(s))
    ok = np.isfinite(dist[rows, j])
    sign = np.where(ok, np.sign(u[j] - u_from), 0.0)
    return np.where(ok, u[j] - sign * 0.5 * ACROSS_STEP_M, np.nan), sign


def divide_across(route: Route, lanes: LaneMap, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where the divide between the lanes of the route's direction and those against it lies across the route
    at arc lengths ``s (N,)``, wherever the route point itself lies (in its own lane or over the centre line in a
    pass): the signed offset [m] (left positive) of the border between two neighbouring samples along the normal
    (every :data:`ACROSS_STEP_M` within :data:`ACROSS_REACH_M`), the one on a lane of the route's direction and
    the other on a lane against it, nearest the route, and the side the lanes against it lie on (+1 left, -1
    right); nan and 0 where no such border is (a median or a junction between the two)."""
    s = np.asarray(s, float)
    if len(s) == 0:
        return np.zeros(0), np.zeros(0)
    u = np.arange(-ACROSS_REACH_M, ACROSS_REACH_M + 0.5 * ACROSS_STEP_M, ACROSS_STEP_M)
    against, along = _across(route, lanes, s, u)
    left = along[:, :-1] & against[:, 1:]    # the lanes against the route's way to the left of the border
    right = against[:, :-1] & along[:, 1:]
    mid = 0.5 * (u[:-1] + u[1:])
    dist = np.where(left | right, np.abs(mid)[None, :], np.inf)
    j = np.argmin(dist, axis=1)
    rows = np.arange(len(s))
    ok = np.isfinite(dist[rows, j])
    sign = np.where(ok, np.where(left[rows, j], 1.0, -1.0), 0.0)
    return np.where(ok, mid[j], np.nan), sign


def _half_widths(shapes: ShapeSet, yaw: np.ndarray) -> np.ndarray:
    """Half the extent [m] of each obstacle of ``shapes`` across its heading ``yaw (n,)`` (its convex
    parts and discs)."""
    hw = np.zeros(shapes.n)
    if len(shapes.part_owner):
        own = shapes.part_owner
        nrm = np.stack([-np.sin(yaw[own]), np.cos(yaw[own])], -1)                     # (P, 2)
        off = np.einsum("pvk,pk->pv", shapes.verts - shapes.centre[own][:, None, :], nrm)
        np.maximum.at(hw, own, np.abs(off).max(axis=1))
    if len(shapes.disc_owner):
        own = shapes.disc_owner
        nrm = np.stack([-np.sin(yaw[own]), np.cos(yaw[own])], -1)
        off = np.abs(np.einsum("dk,dk->d", shapes.disc_c - shapes.centre[own], nrm)) + shapes.disc_r
        np.maximum.at(hw, own, off)
    return hw


def _tangent(route: Route, s: np.ndarray) -> np.ndarray:
    """The route's heading [rad] at arc lengths ``s``."""
    s = np.clip(np.asarray(s, float), 0.0, max(route.length_m - STEP_M, 0.0))
    a, b = route.points_at(s), route.points_at(s + STEP_M)
    return np.arctan2(b[:, 1] - a[:, 1], b[:, 0] - a[:, 0])


def _bridge_holes(on: np.ndarray, k: int) -> np.ndarray:
    """``on (N, U)`` with every run of False of at most ``k`` samples between two True samples of its row made
    True."""
    u = np.arange(on.shape[1])
    prev = np.maximum.accumulate(np.where(on, u, -1), axis=1)
    nxt = np.minimum.accumulate(np.where(on, u, on.shape[1])[:, ::-1], axis=1)[:, ::-1]
    return on | ((prev >= 0) & (nxt < on.shape[1]) & (nxt - prev - 1 <= k))


def free_width(route: Route, lanes: LaneMap, static: ShapeSet, s: np.ndarray) -> np.ndarray:
    """The free width [m] of the road across the route at arc lengths ``s (N,)``: the run of the
    route's normal, sampled every :data:`ACROSS_STEP_M`, on a lane (either direction) and outside every
    static obstacle, that holds the route point or lies nearest to it (searched :data:`ACROSS_REACH_M`
    either side). A hole in the lane map between two lanes of at most :data:`LANE_HOLE_CELLS` of its cells is
    road: on a curve the cells whose centres neither lane's polygon covers at a joint of their shapes lie along
    the divide (field 75030: a cell of 0.25 m at lane positions 31 m and 46 m), and cut there the free width read one
    lane's width, 3.0-3.3 m against 4.4-4.5 m, at four samples beside its two rows of parked cars at the kerb,
    each a narrow part timed at ``traffic.pass_narrow_mps``."""
    s = np.asarray(s, float)
    if len(s) == 0:
        return np.zeros(0)
    pts = route.points_at(s)
    h = _tangent(route, s)
    u = np.arange(-ACROSS_REACH_M, ACROSS_REACH_M + 0.5 * ACROSS_STEP_M, ACROSS_STEP_M)
    n = np.stack([-np.sin(h), np.cos(h)], -1)
    q = pts[:, None, :] + u[None, :, None] * n[:, None, :]                              # (N, U, 2)
    d, _ = lanes.cells_at(q)
    free = _bridge_holes(np.isfinite(d), int(math.ceil((LANE_HOLE_CELLS * lanes.spec.cell + ACROSS_STEP_M) / ACROSS_STEP_M)))
    if static.n:
        mid = pts[len(pts) // 2]
        sub = static.near((float(mid[0]), float(mid[1])),
                          0.5 * float(np.hypot(*(pts[-1] - pts[0]))) + ACROSS_REACH_M + 5.0)
        if sub.any():
            near = static.subset(sub)
            free &= near.distance_to_points(q.reshape(-1, 2)).min(axis=1).reshape(free.shape) > 0.0
    out = np.zeros(len(s))
    centre = len(u) // 2
    for i in range(len(s)):
        a, b = _runs(free[i])
        if not len(a):
            continue
        # the run holding the route point, else the nearest one
        gap = np.where((a <= centre) & (b > centre), 0, np.minimum(np.abs(a - centre), np.abs(b - 1 - centre)))
        j = int(np.argmin(gap))
        out[i] = (b[j] - a[j]) * ACROSS_STEP_M
    return out


def narrow_parts(route: Route, lanes: LaneMap, static: ShapeSet, stretch: Stretch, ego_length: float,
                 width: float, narrow_m: float) -> list[tuple[float, float]]:
    """The route arc lengths ``(from, to)`` [m] in ``stretch`` (and half the car's length before it)
    where a car ``width`` wide, centred in the free width (:func:`free_width`), would keep less than
    ``narrow_m`` [m] to either side."""
    s = np.arange(max(stretch.s_in - 0.5 * ego_length, 0.0), stretch.s_out + 0.5 * STEP_M, STEP_M)
    return _parts(s, 0.5 * (free_width(route, lanes, static, s) - width) < narrow_m)


def _parts(s: np.ndarray, flags: np.ndarray) -> list[tuple[float, float]]:
    """The ``(first, last)`` values of ``s`` of each run of True in ``flags`` that begins more than
    :data:`ROW_GAP_M` after the one before it ends: the narrow part beside the first obstacle of a row,
    where the car swings out. Beside the next ones, lined up, the local planner drives on at speed (on
    the tests' street of parked cars leaving 1.1 m either side: 1-2 m/s beside the first car, 9 m/s at
    the row's end)."""
    a, b = _runs(flags)
    out: list[tuple[float, float]] = []
    last = -math.inf
    for i, j in zip(a, b):
        if float(s[i]) - last > ROW_GAP_M:
            out.append((float(s[i]), float(s[j - 1])))
        last = float(s[j - 1])
    return out


def pass_speeds(s: np.ndarray, stretch: Stretch, v_ego: float, v_limit: float, cfg: TrafficConfig,
                narrow: Sequence[tuple[float, float]] = (), swing: tuple[float, float] | None = None,
                run_up: bool = False) -> np.ndarray:
    """The speeds [m/s] the pass is driven at, at route arc lengths ``s (N,)``: up to the stretch at the
    ego's speed ``v_ego`` (it need not slow down before the pass), in it at ``traffic.pass_speed_mps``
    (both at most the lane's limit ``v_limit``), and where the road beside the obstacles is narrow
    (``narrow``: ``(from, to)`` arc lengths, :func:`narrow_parts`) at ``traffic.pass_narrow_mps``,
    braking for it at ``traffic.pass_accel_mps2``: the local planner creeps past a stopped car or a
    van standing well into the lane at 1-2 m/s (measured on the generated streets), and passes a
    row of parked cars at the kerb near the pass speed. ``swing``: ``(from, to)`` [m], where the car
    swings out round the blockage's first obstacle (:meth:`GapKeeper.swing_out`), driven at
    ``traffic.pass_narrow_mps`` or the ego's speed if that is more (up to the pass speed): from its wait
    the local planner turns out behind a parked row at about 2 m/s (7.5 m in 4 s on field 89014, timed
    at the pass speed 2.9 s) and is up to speed only once lined up beside it. The swing-out is a move
    across the road of about a lane's width that takes about the same time whatever the run-up: a car
    whose centre (``s[0]``, where it stands) is more than :data:`SWING_RUN_M` before the swing-out's end
    drives it at ``traffic.pass_narrow_mps`` times its run in it over SWING_RUN_M (the run from where it
    stands or from the swing-out's start, whichever is nearer: at most 1.6 times; from 37 m back, timed at
    the pass speed, the car on field 83042 crept past the van at 1-2 m/s and aborted the pass; on the
    200 streets of seeds 86000 the front covered 6-8 m from a stand to 1 m past the first obstacle in
    2.2-4.9 s, 10-17 m in 3.0-5.8 s: at 2 m/s throughout, 12-17 m took 6-8.5 s). Only with ``run_up``
    (a car wholly in its own lane): one already turned out, back from an aborted pass with a corner over the
    line, creeps on beside a van at 1.2 m/s (field 83042; timed faster, an oncoming car passed it 0.45 m
    off)."""
    v_pass = max(min(cfg.pass_speed_mps, v_limit), 0.5)
    v = np.where(s < stretch.s_in, max(min(v_ego, v_limit), v_pass), v_pass).astype(float)
    v_slow = min(cfg.pass_narrow_mps, v_pass)
    parts = [(rear, front, v_slow) for rear, front in narrow]
    if swing is not None:
        run = swing[1] - max(float(s[0]), swing[0]) if len(s) else 0.0
        v_swing = min(v_pass, v_slow * max(run, 0.0) / SWING_RUN_M) if run_up else 0.0
        parts.append((swing[0], swing[1], max(v_slow, min(v_ego, v_pass), v_swing)))
    for rear, front, v_slow in parts:
        v = np.where((s >= rear) & (s <= front), np.minimum(v, v_slow), v)
        ahead = s < rear
        v[ahead] = np.minimum(v[ahead], np.sqrt(v_slow * v_slow + 2.0 * cfg.pass_accel_mps2 * (rear - s[ahead])))
    return v


def pass_depth(stretch: Stretch, route: Route, lanes: LaneMap, half_width: float) -> float:
    """How deep [m] beyond the divide the body of a car ``2 half_width`` wide, on the route at its
    heading, enters the oncoming lanes in ``stretch`` at most (:func:`depth_beyond_divide`; NaN:
    nowhere on a lane)."""
    s = np.arange(stretch.s_in, stretch.s_out + 0.5 * STEP_M, STEP_M)
    _, deep = depth_beyond_divide(lanes, route.points_at(s), _tangent(route, s), half_width)
    return float(np.nanmax(deep)) if np.isfinite(deep).any() else math.nan


@dataclass(frozen=True)
class GapDecision:
    """The gap check of the next stretch: ``wait`` with the vehicle that closes the gap (its id and
    the time [s] it needs to the stretch's end) against the ego's ``t_clear`` [s]."""

    stretch: Stretch
    wait: bool
    t_clear: float
    blocker: str = ""
    t_blocker: float = math.inf
    #: with ``traffic.gone_by``: the oncoming vehicles counted as gone by (their rear past the ego's front before
    #: its body comes within ``traffic.gone_by_margin_m`` of the oncoming lanes); :meth:`GapKeeper.step` keeps
    #: the body that far off them until each has passed the ego's front
    gone: tuple[str, ...] = ()


def decide(stretch: Stretch, route: Route, traffic: ShapeSet, s_ego: float, v_ego: float, ego_length: float,
           v_limit: float, cfg: TrafficConfig, margin_s: float | None = None, sight_m: float = math.inf,
           lanes: LaneMap | None = None, half_width: float = 0.0,
           narrow: Sequence[tuple[float, float]] = (), swing: tuple[float, float] | None = None,
           gone_by: bool = False, run_up: bool = False, let_go: frozenset[str] = frozenset(),
           hold_for: frozenset[str] = frozenset()) -> GapDecision:
    """Whether the ego, at arc length ``s_ego`` [m] and speed ``v_ego`` [m/s], must wait before
    ``stretch`` for the vehicles of ``traffic`` (module doc); ``margin_s`` [s] the time kept to the
    first oncoming vehicle (default ``cfg.gap_margin_s``); ``sight_m`` [m]: how far along the road
    vehicles are seen (beyond it one is assumed at the lane's limit, at most :data:`PHANTOM_MPS`).
    With ``lanes`` and ``half_width`` (half the ego's width [m]) a vehicle whose body keeps more than
    ``cfg.lane_margin_m`` beyond the depth the pass's body enters the oncoming lanes (:func:`pass_depth`,
    :func:`depth_beyond_divide`) does not close the gap: it drives in an oncoming lane the pass does not
    use (the outer one of two). ``narrow``, ``swing``, ``run_up``: where the pass is driven slowly
    (:func:`pass_speeds`).
    ``gone_by`` (for an ego whose body keeps ``cfg.gone_by_margin_m`` off the oncoming lanes, with ``lanes``): an
    oncoming vehicle whose rear will be :data:`GONE_BY_LEAD_M` past the ego's front when the body, driven so,
    first comes within that margin of them (:func:`swing_time`; a body that near already: none) does not count
    and is named in ``gone`` (the keeper keeps the body off the oncoming lanes until it has gone by the front:
    :meth:`GapKeeper._gone_wall`); else it counts until its rear has gone by the ego's rear. ``let_go``: the
    vehicles already counted as gone by for this stretch do not count again (the wall keeps the body off their lane
    until each has passed the ego's front; counted again, the decision flipped to wait and back while the car
    rolled at 1.6 m/s: field 81012), but the pass is timed that much later where one's rear will pass the ego's
    front, closing at its speed and the ego's, after the body was timed to near its lane. ``hold_for``: vehicles
    that close the gap whenever they count at all, until their rear has gone by the ego's rear: those a pass of this
    stretch was aborted for. Braked by the ego's body in their lane, they drive on slowly at first; timed at that
    speed, the car went again into the gap it had just left, turned out, and stood there 110 s with the oncoming
    cars passing 0.33 m off its corner (field 77012).

    The room an oncoming vehicle is left is counted from where the ego's body is back in its own lane:
    ``cfg.return_s`` after the route's end of the pass, that much farther at the speed the pass ends at
    (the local planner pulls the body back in behind the route, 8-34 m after the blockage at 6-14 m/s);
    the room is ``cfg.exit_buffer_m`` plus its speed times ``cfg.oncoming_reaction_s`` and its way to a
    stop at ``cfg.oncoming_decel_mps2`` (SUMO's driver brakes at its limit when the body over its lane is
    nearer than its safe gap, ``v tau + v^2 / 2b``). ``t_blocker`` is on the ego's clock to the route's
    end (the return's time taken off), comparable with ``t_clear``."""
    margin_s = cfg.gap_margin_s if margin_s is None else margin_s
    exit_s = stretch.s_out + 0.5 * ego_length
    yaw = np.arctan2(traffic.vel[:, 1], traffic.vel[:, 0])
    speed = np.hypot(traffic.vel[:, 0], traffic.vel[:, 1])
    s_k, d_k, cos_k = along_route(route, traffic.centre, yaw, s_ego - 5.0, math.inf)
    s_k, d_k, cos_k = beyond_end(route, traffic.centre, yaw, s_k, d_k, cos_k, cfg.lateral_reach_m)
    # the road's direction at each vehicle and its half extent across it
    tangent = _tangent(route, s_k) if traffic.n else np.zeros(0)
    half_wid = _half_widths(traffic, tangent)
    s_way = np.arange(s_ego, max(exit_s, s_ego), STEP_M)
    v_way = pass_speeds(s_way, stretch, v_ego, v_limit, cfg, narrow, swing, run_up)
    t_clear = time_to_cover(v_way, STEP_M, v_ego, cfg.pass_accel_mps2)
    # with gone_by: the time and the front's arc length at which the body, driven along the route so, first comes
    # within gone_by_margin_m of an oncoming lane; an oncoming vehicle whose rear has passed the ego's front by then
    # has gone by (GapKeeper.step keeps the body that far off the oncoming lanes until it has)
    t_sw, front_sw = swing_time(route, lanes, s_way, v_way, v_ego, ego_length, half_width, cfg) \
        if gone_by and lanes is not None else (-math.inf, -math.inf)
    # where the body is back in its lane, and how much later than the route's end
    back_m = cfg.return_s * float(v_way[-1] if len(v_way) else max(v_ego, 0.0))
    reach_back = traffic.radius   # the front of vehicle k lies about this nearer the ego than its centre
    # a vehicle counts until it is a car's length behind the stretch's entry and its rear has gone by the
    # ego's rear: a car pulling out swings its front corner over the centre line, beside one still there
    near = (d_k <= cfg.lateral_reach_m) & ((s_k > stretch.s_in - ego_length)
                                           | (s_k + reach_back > s_ego - 0.5 * ego_length))
    if lanes is not None and half_width > 0.0 and near.any():
        depth = pass_depth(stretch, route, lanes, half_width)
        if math.isfinite(depth):
            idx = np.flatnonzero(near)
            keep, _ = depth_beyond_divide(lanes, traffic.centre[idx], tangent[idx], half_wid[idx])
            # a vehicle not on a lane (in a junction) or nearer than the pass's depth and the margin counts, and
            # so does one with no lane of the ego's direction within reach beside it (keep at its cap): the road
            # beyond the street's end, where the oncoming lanes come in alone (read as an outer lane, a car
            # coming down it was ignored until it reached the street: field 89012)
            near[idx] = ~(keep > depth + cfg.lane_margin_m) | (keep >= ACROSS_REACH_M - 1e-6)
    worst, who = math.inf, ""
    gone: list[str] = []
    delay = 0.0   # how much later [s] than timed the swing-out can begin (a car let go past still ahead of the front)
    if math.isfinite(sight_m):
        # the first vehicle not yet in sight, at the lane's limit: a worst case already, so it is given
        # no margin on top (with one, a 32 m pass on an empty street waited for good)
        u = min(v_limit, PHANTOM_MPS) if math.isfinite(v_limit) else PHANTOM_MPS
        # (and left the room to stop beyond the route's end of the pass only: a worst case does not brake late)
        worst = (s_ego + sight_m - exit_s - cfg.exit_buffer_m - u * u / (2.0 * cfg.oncoming_decel_mps2)) / u
        worst += margin_s
        who = "unseen"
    for k in np.flatnonzero(near):
        front = float(s_k[k] - reach_back[k])
        standing = speed[k] < STANDING_MPS
        if standing:
            if front <= exit_s + cfg.exit_buffer_m and float(s_k[k] + reach_back[k]) >= stretch.s_in - 0.5 * ego_length \
                    and cos_k[k] <= ONCOMING_COS:   # waiting in the oncoming lane, not queued behind the ego
                return GapDecision(stretch, True, t_clear, str(traffic.ids[k]), 0.0)
            continue
        if cos_k[k] > ONCOMING_COS:
            continue   # driving with the ego, or across
        u = float(-cos_k[k] * speed[k])   # its speed towards the ego along the road
        if str(traffic.ids[k]) in hold_for:
            worst, who = -math.inf, str(traffic.ids[k])
            break
        if str(traffic.ids[k]) in let_go:
            # let go past as gone by: the wall keeps the body off its lane until its rear has passed the ego's
            # front, so the swing-out, timed from t_sw, waits for that
            rear = float(s_k[k] + reach_back[k]) - (s_ego + 0.5 * ego_length)
            if rear > 0.0:
                delay = max(delay, rear / max(u + max(v_ego, 0.0), 1e-6) - max(t_sw, 0.0))
            continue
        if 0.0 < t_sw < math.inf and float(s_k[k] + reach_back[k]) - u * t_sw < front_sw - GONE_BY_LEAD_M:
            gone.append(str(traffic.ids[k]))
            continue   # it will have gone by
        t_k = (front - exit_s - back_m - oncoming_room(u, cfg)) / max(u, 1e-6) - cfg.return_s
        if t_k < worst:
            worst, who = t_k, str(traffic.ids[k])
    t_clear += delay
    wait = bool(worst < t_clear + margin_s)
    return GapDecision(stretch, wait, float(t_clear), who if wait else "", float(worst), tuple(gone))


def swing_time(route: Route, lanes: LaneMap, s_way: np.ndarray, v_way: np.ndarray, v_ego: float, ego_length: float,
               half_width: float, cfg: TrafficConfig) -> tuple[float, float]:
    """When the ego's body, its centre driven along the route's arc lengths ``s_way`` at the speeds ``v_way``
    (:func:`pass_speeds`) at the route's heading, first comes within ``traffic.gone_by_margin_m`` of a lane
    against it (a side at its centre or its front): the time [s] from now and the arc length [m] of its front
    then; ``(0, front now)`` when it is that near already, ``(inf, inf)`` when it never is."""
    if len(s_way) == 0:
        return math.inf, math.inf
    h = _tangent(route, s_way)
    near = np.zeros(len(s_way), bool)
    for ahead in (0.0, 0.5 * ego_length):
        near |= lanes.sides_opposed(route.points_at(s_way + ahead), h if ahead == 0.0 else
                                    _tangent(route, s_way + ahead), half_width + cfg.gone_by_margin_m)
    if not near.any():
        return math.inf, math.inf
    i = int(np.argmax(near))
    return time_to_cover(v_way[:i], STEP_M, v_ego, cfg.pass_accel_mps2), float(s_way[i]) + 0.5 * ego_length


def oncoming_room(u: float, cfg: TrafficConfig) -> float:
    """The room [m] an oncoming vehicle at ``u`` [m/s] is left beyond where the ego's body is back in its
    lane (:func:`decide`; the recovery's way out into the oncoming lane leaves it the same,
    planning/recovery.py ``entry_blocker``)."""
    return cfg.exit_buffer_m + u * cfg.oncoming_reaction_s + u * u / (2.0 * cfg.oncoming_decel_mps2)


def _beside_obstacle(route: Route, st: Stretch, static: ShapeSet, reach_m: float) -> bool:
    """Whether a static obstacle lies within ``reach_m`` [m] of the route's centre somewhere in ``st``."""
    if not static.n:
        return False
    pts = route.points_at(np.arange(st.s_in, st.s_out + STEP_M, STEP_M))
    mid = pts[len(pts) // 2]
    half = 0.5 * float(np.hypot(*(pts[-1] - pts[0]))) + reach_m + 5.0
    near = static.near((float(mid[0]), float(mid[1])), half)
    if not near.any():
        return False
    return bool(static.subset(near).distance_to_points(pts).min() <= reach_m)


def _body_over(lanes: LaneMap, pose: tuple[float, float, float], length: float, half_width: float) -> bool:
    """Whether a side of the car at ``pose`` (x, y, yaw), at its centre or its front, lies
    ``-SIDE_MARGIN_M`` deep in an oncoming lane (a car turning out swings its front over first)."""
    x, y, yaw = pose
    pts = np.array([[x, y], [x + 0.5 * length * math.cos(yaw), y + 0.5 * length * math.sin(yaw)]])
    return bool(lanes.sides_opposed(pts, np.array([yaw, yaw]), half_width + SIDE_MARGIN_M).any())


def in_own_lane(lanes: LaneMap, pose: tuple[float, float, float], length: float, half_width: float,
                margin: float = 0.0) -> bool:
    """Whether the whole body of the car at ``pose`` (x, y, yaw) is off every lane against its heading:
    both its sides, ``margin`` [m] wider, at its rear, centre and front."""
    x, y, yaw = pose
    u = 0.5 * length * np.array([-1.0, 0.0, 1.0])
    pts = np.stack([x + u * math.cos(yaw), y + u * math.sin(yaw)], -1)
    return not bool(lanes.sides_opposed(pts, np.full(3, yaw), half_width + margin).any())


def blockage_start(route: Route, st: Stretch, static: ShapeSet, reach_m: float) -> float:
    """The route arc length [m] of the nearest point of the first static obstacle within ``reach_m`` [m]
    of the route beside ``st`` (from :data:`PULL_OUT_M` before it to its end); nan without one."""
    if not static.n:
        return math.nan
    s0, s1 = max(st.s_in - PULL_OUT_M, 0.0), st.s_out
    pts = route.points_at(np.arange(s0, s1 + STEP_M, STEP_M))
    near = static.distance_to_points(pts).min(axis=0) <= reach_m          # (n,)
    if not near.any():
        return math.nan
    idx = np.flatnonzero(near)
    parts = np.isin(static.part_owner, idx)
    xy = [static.verts[parts].reshape(-1, 2), static.disc_c[np.isin(static.disc_owner, idx)]]
    r = np.concatenate([np.zeros(len(xy[0])), static.disc_r[np.isin(static.disc_owner, idx)]])
    xy_all = np.concatenate(xy)
    if not len(xy_all):
        return math.nan
    s_k, _, _ = along_route(route, xy_all, np.zeros(len(xy_all)), s0, s1)
    return float((s_k - r).min())


def blockage_rows(route: Route, st: Stretch, static: ShapeSet, reach_m: float, tuck_m: float,
                  ) -> list[tuple[float, float]]:
    """The rows of the blockage beside ``st``: the route arc lengths ``(near, far)`` [m] of the static
    obstacles within ``reach_m`` [m] of the route (from :data:`PULL_OUT_M` before ``st`` to its end),
    grouped where the next one begins less than ``tuck_m`` [m] after the group's far end (a row of parked
    cars 0.8-2.5 m apart is one row; two rows with room to stand between them are two)."""
    if not static.n:
        return []
    s0, s1 = max(st.s_in - PULL_OUT_M, 0.0), st.s_out
    pts = route.points_at(np.arange(s0, s1 + STEP_M, STEP_M))
    near = static.distance_to_points(pts).min(axis=0) <= reach_m          # (n,)
    spans = []
    for i in np.flatnonzero(near):
        verts = static.verts[static.part_owner == i].reshape(-1, 2) if len(static.part_owner) else np.zeros((0, 2))
        dm = static.disc_owner == i if len(static.disc_owner) else np.zeros(0, bool)
        xy = np.concatenate([verts, static.disc_c[dm]])
        r = np.concatenate([np.zeros(len(verts)), static.disc_r[dm]])
        if not len(xy):
            continue
        s_k, _, _ = along_route(route, xy, np.zeros(len(xy)), s0, s1 + PULL_OUT_M)
        if float((s_k + r).max()) <= s0 + STEP_M:
            # wholly behind the window's start (its projection clipped there): a row the car has passed,
            # which would otherwise join the next row as one and put the pass's start behind the car
            continue
        spans.append((float((s_k - r).min()), float((s_k + r).max())))
    spans.sort()
    rows: list[list[float]] = []
    for a, b in spans:
        if rows and a - rows[-1][1] < tuck_m:
            rows[-1][1] = max(rows[-1][1], b)
        else:
            rows.append([a, b])
    return [(a, b) for a, b in rows]


#: a car tucked in between two rows stands with both sides this far [m] off the oncoming lane at least
TUCK_KEEP_M = 0.2
#: the tightest curvature [1/m] the local planner turns at the defaults (vehicle.max_steer_rad 0.5 over a
#: 2.7 m wheelbase: tan(0.5) / 2.7), and at 5 m/s its yaw-rate limit (1 rad/s) allows the same
TUCK_K_MAX = 0.2
#: the room [m] the swing out to the next row takes from a stand: the front stands where the usual wait puts
#: it, a metre and half the hold line's depth before a line ROW_LEAD_M + HOLD_BACK_M before the row (7.5 m;
#: from there the local planner swings out round parked rows, vans and stopped cars: docs/results.md section 7)
TUCK_OUT_M = ROW_LEAD_M + HOLD_BACK_M + 0.5 * HOLD_DEPTH_M + 1.0


def tuck_swing_m(d_in: float, ego_length: float, curvature: float = 0.0) -> float:
    """The run [m] along the own lane over which a car ``d_in`` [m] across from the point where it stands
    in its own lane (:func:`own_lane_point`) swings in, straight in that lane: about its lane's centre, both
    sides within ``OWN_LANE_SLACK_M - TUCK_KEEP_M`` of where they keep :data:`OWN_LANE_SLACK_M` off the
    oncoming lane, on a lane of ``curvature`` [1/m].

    The keeper aims the tucking car at its own lane :data:`WAIT_AIM_M` ahead of its front, so the local
    planner follows it as a pure pursuit with a look-ahead of ``l = WAIT_AIM_M + ego_length / 2`` from the
    centre: for a small heading error the offset ``y`` obeys ``y'' + 2 y' / l + 2 y / l^2 = 0`` along the
    road and shrinks as ``exp(-x / l)`` (measured on field 86136: 3.2 m down to 0.76 m over 13.5 m, an ``l``
    of 9.4 m against 8.25 m here), so it is within ``tol`` after ``l ln(d_in / tol)``. The car's turning limit
    bounds it from below: two opposite arcs of curvature ``k`` shift it ``d_in`` over
    ``2 sqrt(d_in / k - d_in^2 / 4)``, where ``k`` is :data:`TUCK_K_MAX` less the lane's curvature (turning into
    a bend takes that much of it). With a 3.2 m lane and a 4.5 m car, ``d_in`` 3.2 m takes 17.2 m (the arcs
    7.3 m), 2.5 m takes 15.1 m."""
    tol = OWN_LANE_SLACK_M - TUCK_KEEP_M
    if d_in <= tol:
        return 0.0
    pursuit = (WAIT_AIM_M + 0.5 * ego_length) * math.log(d_in / tol)
    k = max(TUCK_K_MAX - abs(curvature), 1e-3)
    arcs = 2.0 * math.sqrt(max(d_in / k - 0.25 * d_in * d_in, 0.0))
    return max(pursuit, arcs)


def tuck_fits(route: Route, lanes: LaneMap, hi: float, lo: float, ego_length: float, half_width: float) -> bool:
    """Whether a car of ``ego_length`` and ``2 half_width`` [m] can pull in between a row ending at route arc
    length ``hi`` [m] and the next beginning at ``lo`` [m] and wait there, wholly in its own lane, for the
    next pass (:func:`merge_tight_rows`). Measured along the own lane (the points :func:`own_lane_point`
    finds across the route, on the lane map's geometry: on a bend the own lane runs longer or shorter than
    the route over the centre line), the room between the rows must hold, one after the other:

    - the car itself, its rear past the first row's end (turned in earlier, its rear corner cuts in towards
      the row, and the local planner keeps it off it: the swing begins there);
    - the swing in (:func:`tuck_swing_m`), from the route's offset beside the row's last car length (the
      farthest, where the car leaves the row) to its own lane, with the lane's curvature over the room;
    - :data:`TUCK_OUT_M`: the front stops where the usual wait line leaves it, and swings out from there.

    And every stand in between (the car may be stopped anywhere from straight in its lane to that line)
    must be wholly in the own lane with :data:`TUCK_KEEP_M` to spare (:func:`in_own_lane`): the car
    straight along its lane's direction there, centred where :func:`own_lane_point` puts it. On a bend a
    straight car's ends lie off the arc by its sagitta, ``ego_length^2 kappa / 8``, towards the outside,
    which the stand checks see. Where any of it fails the two rows are one pass: the car tucked in after the
    first would stand turned, a corner over the centre line, in the way of the oncoming car it waits for
    (field 86046: 22 m between a stopped car and a van on a curve, 207.7 s; 86136, 20.6 m between cones and
    a van, an oncoming car 0.48 m off the turned car)."""
    if lo - hi < ego_length + TUCK_OUT_M:
        return False
    s = np.arange(hi, lo + 0.5 * STEP_M, STEP_M)
    own = np.array([own_lane_point(route, lanes, float(v), half_width) for v in s])
    d, _ = lanes.cells_at(own)
    ok = np.isfinite(d)
    if ok.sum() < 2:
        return False
    # the points' steps along the lane's direction: across it they jitter by the search's 0.1 m
    dd = np.where(ok, d, np.interp(np.arange(len(d)), np.flatnonzero(ok), d[ok]))
    step = np.diff(own, axis=0)
    mid = dd[:-1] + 0.5 * np.angle(np.exp(1j * (dd[1:] - dd[:-1])))
    room = float(np.abs(step[:, 0] * np.cos(mid) + step[:, 1] * np.sin(mid)).sum())
    turn = np.unwrap(d[ok])
    kappa = abs(float(turn[-1] - turn[0])) / room
    # the car's offset as it leaves the row: the route's beside the row's last car length, at its farthest
    sb = np.arange(max(hi - ego_length, 0.0), hi + 0.5 * STEP_M, STEP_M)
    far = route.points_at(sb)
    at = np.array([own_lane_point(route, lanes, float(v), half_width) for v in sb])
    d_in = float(np.hypot(*(far - at).T).max())
    swing = tuck_swing_m(d_in, ego_length, kappa)
    if room < ego_length + swing + TUCK_OUT_M:
        return False
    # the stands, every metre: from straight in the lane to the line, in route arc lengths
    f = room / max(lo - hi, 1e-9)
    first = hi + (ego_length + swing - 0.5 * ego_length) / f
    last = lo - (TUCK_OUT_M + 0.5 * ego_length) / f
    for sc in np.arange(first, last + 1e-6, 1.0):
        px, py = own_lane_point(route, lanes, float(sc), half_width)
        dc, _ = lanes.cells_at(np.array([[px, py]]))
        if not np.isfinite(dc[0]) or not in_own_lane(lanes, (px, py, float(dc[0])), ego_length, half_width,
                                                      TUCK_KEEP_M):
            return False
    return True


def merge_tight_rows(route: Route, lanes: LaneMap, rows: Sequence[tuple[float, float]], ego_length: float,
                     half_width: float) -> list[tuple[float, float]]:
    """``rows`` (:func:`blockage_rows`) with every two next to each other between which the car cannot tuck in
    (:func:`tuck_fits`) made one: they are passed as one."""
    out: list[list[float]] = []
    for a, b in rows:
        if out and not tuck_fits(route, lanes, out[-1][1], a, ego_length, half_width):
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [(a, b) for a, b in out]


def split_rows(st: Stretch, rows: Sequence[tuple[float, float]]) -> list[Stretch]:
    """``st`` cut into one pass per row of its blockage (:func:`blockage_rows`): a pass ends
    :data:`ROW_TAIL_M` beyond its row and the next begins :data:`ROW_LEAD_M` before its own (within
    ``st``); ``[st]`` with one row or none."""
    if len(rows) < 2:
        return [st]
    out = []
    s_in = st.s_in
    for (_, hi), (lo, _) in zip(rows[:-1], rows[1:]):
        s_out = min(hi + ROW_TAIL_M, st.s_out)
        if s_out > s_in:
            out.append(Stretch(s_in, s_out))
        s_in = max(lo - ROW_LEAD_M, s_out)
    if st.s_out > s_in:
        out.append(Stretch(s_in, st.s_out))
    return out


def own_lane_point(route: Route, lanes: LaneMap, s: float, half_width: float) -> tuple[float, float]:
    """The point across the route at arc length ``s`` [m] (within :data:`ACROSS_REACH_M`) nearest to it
    where a car ``2 half_width`` wide at the route's heading keeps both sides :data:`OWN_LANE_SLACK_M` off
    every lane against it, its centre on a lane with it; the route point itself when that is one or none is."""
    x, y = route.point_at(s)
    h = float(_tangent(route, np.array([s]))[0])
    u = np.arange(-ACROSS_REACH_M, ACROSS_REACH_M + 0.5 * ACROSS_STEP_M, ACROSS_STEP_M)
    u = u[np.argsort(np.abs(u), kind="stable")]
    pts = np.stack([x - u * math.sin(h), y + u * math.cos(h)], -1)
    d, _ = lanes.cells_at(pts)
    with np.errstate(invalid="ignore"):
        along = np.isfinite(d) & (np.cos(h - d) > -WRONG_WAY_COS)
    ok = along & ~lanes.sides_opposed(pts, np.full(len(u), h), half_width + OWN_LANE_SLACK_M)
    if not ok.any():
        return x, y
    px, py = pts[int(np.argmax(ok))]
    return float(px), float(py)


def return_path(route: Route, lanes: LaneMap, field: ClearanceField, static: ShapeSet, traffic: ShapeSet,
                ego: EgoState, s_ego: float, front_max: float, back_mps: float, k_max: float) -> np.ndarray | None:
    """The way back out of an aborted pass: poses ``(R, 3)`` 0.1 m apart from the car's pose (first) in
    reverse, pure pursuit of the route :data:`ABORT_LOOK_M` behind (turning at most ``k_max`` [1/m]),
    up to the first pose with the body wholly in the own lane (:func:`in_own_lane`, 0.1 m to spare) and
    the front no farther along the route than ``front_max`` [m]; None when that takes more than
    :data:`ABORT_BACK_M`, or a pose comes within :data:`ABORT_CLEAR_M` of a static obstacle or the road's
    edge (or nearer than the car is now), or meets a vehicle as predicted (driven at ``back_mps`` [m/s],
    grown 0.5 m a side)."""
    ds, hw = 0.1, 0.5 * ego.width
    x, y, yaw, s = ego.x, ego.y, ego.yaw, s_ego
    out = [(x, y, yaw)]
    done = False
    for _ in range(int(ABORT_BACK_M / ds)):
        if s + 0.5 * ego.length <= front_max and in_own_lane(lanes, (x, y, yaw), ego.length, hw, 0.1):
            done = True
            break
        tx, ty = route.point_at(max(s - ABORT_LOOK_M, 0.0))
        # the car backing up is a car driving forward with its heading turned round (yaw + pi)
        alpha = math.atan2(ty - y, tx - x) - (yaw + math.pi)
        k = min(max(2.0 * math.sin(alpha) / ABORT_LOOK_M, -k_max), k_max)
        mid = yaw + 0.5 * k * ds
        x, y, yaw = x - ds * math.cos(mid), y - ds * math.sin(mid), yaw + k * ds
        s = route.project((x, y), s)[0]
        out.append((x, y, yaw))
    if not done:
        return None
    poses = np.array(out)
    if len(poses) < 2:
        return poses
    if static.n:
        near = static.subset(static.near((ego.x, ego.y), ABORT_BACK_M + ego.length))
        clear = exact_static_clearance(field, near, poses, ego.length, ego.width)
    else:
        clear = np.full(len(poses), np.inf)
    if (clear < min(float(clear[0]), ABORT_CLEAR_M) - 1e-3).any():
        return None
    if traffic.n:
        t = np.arange(len(poses)) * ds / max(back_mps, 1e-3)
        if traffic.rect_overlaps(poses, ego.length + 1.0, ego.width + 1.0, t=t).any():
            return None
    return poses


def hold_obstacle(route: Route, s: float, what: str) -> Rect:
    """A standing virtual obstacle across the road at route arc length ``s`` [m]."""
    x, y = route.point_at(s)
    x2, y2 = route.point_at(s + STEP_M)
    yaw = math.atan2(y2 - y, x2 - x)
    # the rectangle's length runs across the road: the planner covers obstacles by discs along
    # their length axis (dwa.disc_cover)
    return Rect(x, y, yaw + 0.5 * math.pi, 2.0 * HOLD_HALF_SPAN_M, HOLD_DEPTH_M, 0.0, 0.0,
                id=f"gap:{what}", kind="virtual")


class GapKeeper:
    """Holds the ego before the next stretch in the oncoming lane until the gap is there (module doc).

    One per controller; :meth:`hold` every step. ``decision``: the last check (None: no stretch
    ahead within reach, or committed to it)."""

    def __init__(self, cfg: TrafficConfig) -> None:
        self.cfg = cfg
        self.decision: GapDecision | None = None
        self._committed: Stretch | None = None
        self.current: Stretch | None = None   # the next stretch, or the one the ego is in
        self._pull_out = math.nan              # where the route leaves its lane's centre for it [m]
        self._narrow_key: tuple = ()
        self._widths: dict[int, float] = {}    # free width [m] at route arc length index * STEP_M
        #: while an aborted pass brings the car back into its own lane: the vehicle it makes way for
        self.abort = ""
        #: how often a pass was aborted so far
        self.aborts = 0
        self._aborted: Stretch | None = None  # the stretch of the last aborted pass, until it is passed
        self._abort_for: set[str] = set()     # the vehicles its passes were aborted for (decide's hold_for)
        self._line_min = -math.inf            # after an abort the wait line stands no nearer than this [m]
        #: held with its body not wholly in its own lane: the stretch and the line [m] at its blockage
        self._straighten: tuple[Stretch, float] | None = None
        self._line = math.nan                  # the hold line [m] decided this step
        self._near = False                     # it stands traffic.wait_back_max_m before the blockage (_wait_line)
        self._return: np.ndarray | None = None   # the return's reverse poses, for the controller to drive
        self._no_way_since = math.nan         # since when [s] the car stands in a return without a way back
        self._abort_line = math.nan           # the route arc length [m] of an abort's stop line, fixed when decided
        #: the gap check of the pass after the one the ego is committed to (row by row), None without one
        self._next: GapDecision | None = None
        self._next_hold = math.nan            # its wait line [m]
        self._tuck_from = math.nan            # where [m] the row before it ends: from there the car tucks in
        self._tucking = False                 # this step the car tucks in between two rows for the next pass
        self._ends_key = 0                    # the route the row ends below were read on
        self._ends: list[float] = []          # the route arc lengths [m] of the ends of the rows seen on it
        self._swing_key: tuple = ()           # the route, obstacles and stretch the swing-out point was read on
        self._swing_s = math.nan              # its blockage's first obstacle's nearest point [m] (swing_out)
        #: with ``traffic.gone_by``: the oncoming vehicles a pass was let go past as gone by, until each has
        #: passed the ego's front (:meth:`_gone_wall`)
        self.gone: set[str] = set()
        self._let_go: set[str] = set()        # every vehicle counted as gone by for the stretch below
        self._let_go_st: Stretch | None = None
        #: in a pass, the oncoming vehicles in a lane beyond the pass's depth it keeps its body off (:meth:`_depth_wall`)
        self.outer: set[str] = set()
        self._depth_key: tuple = ()            # the route, lanes and stretch (end, start) the pass's depth was read on
        self._depth = math.nan                 # that depth [m] (pass_depth)
        self._face = math.inf                  # the depth wall's face beyond the divide [m], for that stretch

    def hold(self, route: Route, lanes: LaneMap | None, traffic: ShapeSet, s_ego: float, v_ego: float,
             ego_length: float, half_width: float, v_limit: float, sight_m: float = math.inf,
             pose: tuple[float, float, float] | None = None, static: ShapeSet | None = None) -> Rect | None:
        """The virtual obstacle that holds the ego this step, or None (``sight_m``: :func:`decide`'s).
        ``pose``: the ego's (x, y, yaw); a car whose body is over an oncoming lane now is held at a line
        before the blockage, where it can straighten into its lane (:meth:`_wait_line`), and not at all
        when it cannot stop gently before that line with a side well over (it would wait there, in the
        oncoming traffic's way). ``static``: the static obstacles; with
        them, only a stretch that passes one (within :data:`BLOCKAGE_REACH_M` of the car's side) is a
        pass: a route drifting along the centre line with nothing beside it is not held."""
        last, self.decision, self._line = self.decision, None, math.nan
        if not self.cfg.gap_acceptance or lanes is None:
            return None
        # look as far as the stop before a stretch can matter: the braking distance and a pass
        look = max(v_ego * v_ego / (2.0 * self.cfg.wait_decel_mps2), 0.0) + 0.5 * ego_length + 40.0
        # the stretch is read to its end (up to MAX_STRETCH_M): cut at the look-ahead, the pass's length
        # would be underestimated and a gap too short for it accepted
        found = stretches(route, lanes, half_width + SIDE_MARGIN_M, max(s_ego - 0.5 * ego_length, 0.0),
                          s_ego + look + MAX_STRETCH_M, self.cfg.merge_gap_m,
                          stand_m=ego_length + HOLD_BACK_M + STAND_MARGIN_M, centre_half_width=half_width + STAND_SIDE_M)
        found = [st for st in found if static is None or _beside_obstacle(route, st, static,
                                                                          half_width + BLOCKAGE_REACH_M)]
        if self.cfg.row_by_row:
            # the passes are cut from every stretch read, so that the next one is known while the ego is in one
            passes = [p for p in self._passes(route, lanes, static, found, ego_length, half_width)
                      if p[0].s_out >= s_ego - 0.5 * ego_length]
        else:
            # each with about where the blockage before it ends (its stretch ends ROW_TAIL_M later), for the
            # tuck in between (:meth:`_look_next`)
            passes = [(st, self._pull_out_s(route, lanes, st, half_width),
                       found[k - 1].s_out - ROW_TAIL_M if k else -math.inf)
                      for k, st in enumerate(found) if st.s_in <= s_ego + look]
        next_last, self._next = self._next, None
        if not passes or passes[0][0].s_in > s_ego + look:
            self.current = None
            return None
        st, pull_out, _ = passes[0]
        self.current, self._pull_out = st, pull_out
        if last is None and next_last is not None and st.same(next_last.stretch):
            last = next_last   # the pass looked at from the one before it: the same decision goes on

        def look_next() -> None:   # committed to st: the next pass's gap, checked from inside this one
            self._look_next(passes, route, lanes, traffic, s_ego, v_ego, ego_length, half_width, v_limit, sight_m,
                            static, next_last)
        let_go = self._let_go_for(st)
        aborted = st.same(self._aborted)
        if not aborted:
            self._aborted, self._line_min = None, -math.inf
            self._abort_for = set()
        if st.same(self._committed):
            look_next()
            return None
        if st.s_in <= s_ego and not aborted:
            self._committed = st   # already in it (the route was planned into it from where the ego stands)
            look_next()
            return None
        # a pass once begun keeps going unless a vehicle would now meet it (no margin): else a gap
        # taken at the margin's edge flips back to a wait a step later, the car half turned out
        going = last is not None and not last.wait and st.same(last.stretch)
        over = pose is not None and _body_over(lanes, pose, ego_length, half_width)
        if over and going:
            self._committed = st   # pulling out for a pass it was let into, a side well over the line: go on
            look_next()
            return None
        own = pose is not None and in_own_lane(lanes, pose, ego_length, half_width, STRAIGHT_SLACK_M)
        # gone by only for a body that keeps the margin now: the wall (_gone_wall) keeps it there
        clear = own and self.cfg.gone_by and pose is not None and \
            in_own_lane(lanes, pose, ego_length, half_width, self.cfg.gone_by_margin_m)
        dec = decide(st, route, traffic, s_ego, v_ego, ego_length, v_limit, self.cfg,
                     margin_s=0.0 if going else self.cfg.gap_margin_s, sight_m=sight_m, lanes=lanes,
                     half_width=half_width, narrow=self._narrow_parts(route, lanes, static, st, ego_length, half_width),
                     swing=self.swing_out(route, static, st, s_ego, half_width),
                     gone_by=clear, run_up=own and not aborted, let_go=let_go,
                     hold_for=frozenset(self._abort_for) if aborted else frozenset())
        if not dec.wait:
            self.gone.update(dec.gone)
            self._let_go.update(dec.gone)
        stop_need = v_ego * v_ego / (2.0 * self.cfg.wait_decel_mps2)
        if not dec.wait and st.s_in - (s_ego + 0.5 * ego_length) < stop_need:
            self._committed = st   # the gap is there and stopping before the stretch is no longer gentle: go
            self._aborted, self._line_min = None, -math.inf
            look_next()
            return None
        self._committed = None
        self.decision = dec
        if not dec.wait:
            self._straighten = None
            return None
        line = self._wait_line(route, lanes, None if aborted else static, st, s_ego, v_ego, ego_length, half_width,
                               pose)
        if not math.isfinite(line):
            if over:
                # a side well over the line and too fast to stop before the blockage gently: no line (it would
                # stand in the oncoming lane), the speed cap brakes it for the wait point (committed there, it
                # drove on deeper into the pass before the abort stopped it, and stood there: field 95006)
                return None
            # it cannot stop before the line before the blockage: it is in the pass
            self._committed, self.decision = st, None
            look_next()
            return None
        self._line = line
        return hold_obstacle(route, line, dec.blocker or "oncoming")

    def _let_go_for(self, st: Stretch) -> frozenset[str]:
        """The vehicles counted as gone by for ``st`` so far (none for a stretch other than the last one's)."""
        if not st.same(self._let_go_st):
            self._let_go, self._let_go_st = set(), st
        return frozenset(self._let_go)

    def _wait_line(self, route: Route, lanes: LaneMap, static: ShapeSet | None, st: Stretch, s_ego: float,
                   v_ego: float, ego_length: float, half_width: float,
                   pose: tuple[float, float, float] | None) -> float:
        """The route arc length [m] of the hold line before ``st``: :data:`HOLD_BACK_M` before where the
        route leaves its lane's centre for it (no nearer than an abort left it), and no farther than
        ``traffic.wait_back_max_m`` before the blockage's first obstacle for a car wholly in its own lane (a route
        leaving its lane early held the car 28 m back, field 69014; it is then aimed along its own lane,
        :meth:`_held_target`). A car held while its body
        is not wholly in its own lane (back from the last pass with a side or a corner over the centre
        line) gets its line :data:`STRAIGHTEN_GAP_M` before the blockage's first obstacle instead, kept
        until the stretch is passed: it straightens into its lane, slowed for that line, and waits there.
        nan when such a car cannot stop before that line braking at ``traffic.wait_decel_mps2`` (it is in the
        pass: held there from 11 m/s the local planner found no admissible arc, braked at its limit along the
        one it had and stood turned towards the kerb, field 91026). Not after an abort (``static`` None: its
        own line holds)."""
        line = max(self._pull_out - HOLD_BACK_M, self._line_min)
        self._near = False
        if self._straighten is not None and not st.same(self._straighten[0]):
            self._straighten = None
        if pose is None or static is None:
            return line
        if self._straighten is None:
            if in_own_lane(lanes, pose, ego_length, half_width, STRAIGHT_SLACK_M):
                near = self._block_s(route, static, st, half_width) - self.cfg.wait_back_max_m
                if self.cfg.wait_back_max_m > 0.0 and near > line:
                    # the route leaves its lane's centre early (a long diagonal to the pass): the car waits
                    # nearer the blockage, aimed along its own lane (:meth:`_held_target`)
                    self._near = True
                    return near
                return line
            s_block = blockage_start(route, st, static, half_width + BLOCKAGE_REACH_M)
            if not math.isfinite(s_block):
                return line
            self._straighten = (st, max(line, straighten_line(s_block)))
        far = self._straighten[1]
        stop = max(v_ego, 0.0) ** 2 / (2.0 * self.cfg.wait_decel_mps2)
        if s_ego + 0.5 * ego_length + stop > far - 0.5 * HOLD_DEPTH_M:
            return math.nan
        return far

    def _passes(self, route: Route, lanes: LaneMap, static: ShapeSet | None, found: Sequence[Stretch],
                ego_length: float, half_width: float) -> list[tuple[Stretch, float, float]]:
        """The passes ahead, in order, each with where its car pulls out [m] (the wait line stands
        :data:`HOLD_BACK_M` before it) and about where the row before it ends (the pass before it ends
        :data:`ROW_TAIL_M` later; -inf for none): each stretch of ``found`` cut row by row
        (:func:`blockage_rows`, :func:`split_rows`), where the own lane between two rows holds the car's
        swing in, its stand wholly in the lane and the swing out (:func:`merge_tight_rows`). A pass beside static obstacles begins :data:`ROW_LEAD_M` before
        its row, wherever the route leaves its lane; its wait line stands :data:`WAIT_BACK_MAX_M` before the
        row, or nearer where the row before it leaves less room (the row ends seen are kept while the
        route stays, so the line does not move once the ego has left that row behind). A stretch without
        static obstacles near it pulls out where the route leaves its lane's centre."""
        if self._ends_key != id(route):
            self._ends_key, self._ends = id(route), []
        out: list[tuple[Stretch, float, float]] = []
        tuck = ROW_TAIL_M + ego_length + ROW_LEAD_M + HOLD_BACK_M + 0.5 * HOLD_DEPTH_M + 1.0
        for st in found:
            rows = blockage_rows(route, st, static, half_width + ROW_REACH_M, tuck) if static is not None else []
            rows = merge_tight_rows(route, lanes, rows, ego_length, half_width)
            if not rows:
                out.append((st, self._pull_out_s(route, lanes, st, half_width), -math.inf))
                continue
            for _, hi in rows:
                if not any(abs(hi - e) < 2.0 for e in self._ends):
                    self._ends.append(hi)
            first = rows[0][0] - ROW_LEAD_M
            parts = split_rows(Stretch(first, st.s_out), rows) if first < st.s_out else [st]
            for part, (lo, _) in zip(parts, rows):
                before = [e for e in self._ends if e < lo - 1.0]
                prev = max(before) if before else -math.inf
                # the car stands with its rear ROW_TAIL_M past the row before, its front stopped before the line
                line = max(lo - WAIT_BACK_MAX_M, min(part.s_in - HOLD_BACK_M,
                                                     prev + ROW_TAIL_M + ego_length + 0.5 * HOLD_DEPTH_M + 1.0))
                out.append((part, min(line + HOLD_BACK_M, part.s_in), prev))
        return out

    def _look_next(self, passes: Sequence[tuple[Stretch, float, float]], route: Route, lanes: LaneMap,
                   traffic: ShapeSet, s_ego: float, v_ego: float, ego_length: float, half_width: float,
                   v_limit: float, sight_m: float, static: ShapeSet | None, last: GapDecision | None) -> None:
        """In a pass it is committed to, the gap check of the next pass (the next row of the same blockage,
        :meth:`_passes`, or the next blockage): while it says wait the car pulls in after the row and slows
        for the next wait line (:meth:`step`), so that it can stop there (a car leaving a pass at 11 m/s
        with the next line 15 m on cannot). A pass once let go keeps going unless a vehicle would now meet
        it (no margin), as :meth:`hold`'s."""
        self._next, self._next_hold, self._tuck_from = None, math.nan, math.nan
        if len(passes) < 2:
            return
        nxt, pull, row_end = passes[1]
        going = last is not None and not last.wait and nxt.same(last.stretch)
        sw = self.swing_out(route, static, nxt, s_ego, half_width)
        self._next = decide(nxt, route, traffic, s_ego, v_ego, ego_length, v_limit, self.cfg,
                            margin_s=0.0 if going else self.cfg.gap_margin_s, sight_m=sight_m, lanes=lanes,
                            half_width=half_width,
                            narrow=self._narrow_parts(route, lanes, static, nxt, ego_length, half_width), swing=sw)
        self._next_hold, self._tuck_from = pull - HOLD_BACK_M, row_end
        if not self.cfg.row_by_row and sw is not None:
            # the car pulls in from the pass it is in, its body over the line: it stops no nearer than it may to
            # straighten (:meth:`_wait_line`). Where the route between the two never comes back to its lane's
            # centre, the usual line stood PULL_OUT_M before the next stretch, within a metre of the front: the
            # car crawled at 1 m/s towards it, turned, a rear corner over the line, and the oncoming car braked
            # at its limit (field 77012)
            self._next_hold = max(self._next_hold, straighten_line(sw[0] + PULL_OUT_M))

    def _narrow_parts(self, route: Route, lanes: LaneMap, static: ShapeSet | None, st: Stretch, ego_length: float,
                      half_width: float) -> list[tuple[float, float]]:
        """:func:`narrow_parts` of ``st`` (the free widths on a grid of the route's arc length, kept while the
        route and the static obstacles stay)."""
        if static is None:
            return []
        key = (id(route), id(static), static.n)
        if self._narrow_key != key:
            self._narrow_key, self._widths = key, {}
        s = np.arange(math.floor(max(st.s_in - 0.5 * ego_length, 0.0) / STEP_M), math.floor(st.s_out / STEP_M) + 1)
        todo = [int(i) for i in s if int(i) not in self._widths]
        if todo:
            self._widths.update(zip(todo, free_width(route, lanes, static, np.asarray(todo, float) * STEP_M).tolist()))
        w = np.array([self._widths[int(i)] for i in s])
        return _parts(s * STEP_M, 0.5 * (w - 2.0 * half_width) < self.cfg.pass_narrow_m)

    def swing_out(self, route: Route, static: ShapeSet | None, st: Stretch, s_ego: float,
                  half_width: float) -> tuple[float, float] | None:
        """Where [m] the car swings out round the first obstacle of ``st``'s blockage: from
        :data:`PULL_OUT_M` before the obstacle's nearest point along the route (:func:`blockage_start`) to
        :data:`SWING_ON_M` beyond it; None once the car's centre is past that point, or without one
        (kept per stretch while the route and the static obstacles stay)."""
        s_block = self._block_s(route, static, st, half_width)
        if not math.isfinite(s_block) or s_ego >= s_block:
            return None
        return s_block - PULL_OUT_M, s_block + SWING_ON_M

    def _block_s(self, route: Route, static: ShapeSet | None, st: Stretch, half_width: float) -> float:
        """:func:`blockage_start` of ``st`` (nan without static obstacles), kept per stretch while the route and
        the static obstacles stay."""
        if static is None or not static.n:
            return math.nan
        key = (id(route), id(static), static.n, round(st.s_in / SAME_STRETCH_M))
        if self._swing_key != key:
            self._swing_key = key
            self._swing_s = blockage_start(route, st, static, half_width + BLOCKAGE_REACH_M)
        return self._swing_s

    @staticmethod
    def _pull_out_s(route: Route, lanes: LaneMap, st: Stretch, half_width: float) -> float:
        """Where [m] the route starts to leave its lane's centre for ``st``: the last arc length before
        ``st.s_in`` (at most :data:`PULL_OUT_M` before) where both sides keep :data:`CENTRE_MARGIN_M`
        from the oncoming lane."""
        s = np.arange(st.s_in, max(st.s_in - PULL_OUT_M, 0.0), -STEP_M)
        if len(s) < 2:
            return st.s_in
        pts = route.points_at(s)
        ahead = route.points_at(s + STEP_M)
        heading = np.arctan2(ahead[:, 1] - pts[:, 1], ahead[:, 0] - pts[:, 0])
        clear = ~lanes.sides_opposed(pts, heading, half_width + CENTRE_MARGIN_M)
        return float(s[np.argmax(clear)]) if clear.any() else float(s[-1])

    def step(self, snap: Snapshot, route: Route, s_ego: float, target: tuple[float, float], field: ClearanceField,
             need_m: float, back_mps: float = 1.0, k_max: float = 0.2,
             idle: bool = True) -> tuple[Snapshot, tuple[float, float]]:
        """The gap keeper's part of a control step: the snapshot with its hold among the virtual obstacles
        (before a pass without a gap in the oncoming traffic the ego stands in its own lane as at a stop
        line, and slows towards it; the recovery then does not count it as stalled), and the look-ahead
        point: the wait point in the own lane while held, :func:`pass_target` (``need_m``: the clearance
        its line keeps) near and in a pass, else ``target``.

        In a pass it has been let into, the ego whose pass can no longer be completed before an oncoming
        vehicle arrives aborts it while it still can get back (:meth:`check_abort`): a line across the road
        just ahead of its front stops it, and standing (``idle``: no recovery manoeuvre under way),
        :meth:`take_return` gives the reverse poses (driven at ``back_mps`` [m/s], turning at most
        ``k_max`` [1/m]) that bring its body wholly back into its own lane behind the blockage. There
        the return ends and the gap wait takes over."""
        ego = snap.ego
        self._tucking = False
        snap, walled = self._with_gone_wall(snap, route, s_ego)
        if self._aborted is not None:
            # backing out of an aborted pass moved the car back along the route; its progress does not go back
            s_ego = min(s_ego, route.project((ego.x, ego.y), s_ego)[0])
        if self.abort and snap.lanes is not None and in_own_lane(snap.lanes, (ego.x, ego.y, ego.yaw), ego.length,
                                                                 0.5 * ego.width):
            # back in its own lane: the return is over, the wait line no nearer than its front
            self.abort, self._return, self._abort_line = "", None, math.nan
            self._line_min = s_ego + 0.5 * ego.length + 0.5 * HOLD_DEPTH_M + 0.5
        if self.abort:
            out = self._returning(snap, route, s_ego, field, back_mps, k_max, idle)
            if out is not None:
                return out
        line = self.hold(route, snap.lanes, snap.moving, s_ego, ego.v, ego.length, 0.5 * ego.width,
                         snap.speed_limit_mps, self.cfg.sight_m, (ego.x, ego.y, ego.yaw), snap.static)
        if line is None and self.check_abort(route, snap.lanes, snap.moving, s_ego, ego, snap.speed_limit_mps,
                                             field, snap.static, self.cfg.sight_m, back_mps, k_max):
            out = self._returning(snap, route, s_ego, field, back_mps, k_max, idle)
            assert out is not None
            return out
        snap = _with_hold(snap, line) if line is not None else self._with_depth_wall(snap, route, s_ego)
        front = s_ego + 0.5 * ego.length
        self._tucking = line is None and self._next is not None and self._next.wait and front >= self._tuck_from
        if line is None and self._next is not None and self._next.wait and front >= self._tuck_from - TUCK_SLOW_M:
            # the next pass held: slow in time to pull in behind the row (at 11.8 m/s off a row with the next
            # one 24 m on, the car could not, and stood in the oncoming lane: field 98024)
            cap = min(_stop_speed(self._next_hold, front, self.cfg.wait_decel_mps2), TUCK_MPS)
            snap = replace(snap, speed_limit_mps=min(snap.speed_limit_mps, max(cap, 1.0)))
        if self.decision is not None and self.decision.wait:
            cap = max(self.speed_cap(s_ego, ego.length), 1.0)
            if self._straighten is not None:
                # back into its lane at the speed of a car tucking in between two rows, braked for gently: cut
                # from 11 m/s to 5 at once, the car braked hard while turning back, swung 25 deg towards the
                # kerb and stalled there (field 91026)
                cap = min(cap, max(TUCK_MPS, ego.v - STRAIGHTEN_BRAKE_MPS))
            snap = replace(snap, speed_limit_mps=min(snap.speed_limit_mps, cap))
            target = self._held_target(snap, route, s_ego, target)
        elif self._tucking and self._next is not None:
            # past the row, the next one's gap not there: back into the own lane between the two, stopping
            # before the next wait line (the line itself once the body is wholly in the own lane)
            cap = _stop_speed(self._next_hold, front, self.cfg.wait_decel_mps2)
            snap = replace(snap, speed_limit_mps=min(snap.speed_limit_mps, max(cap, 1.0)))
            if snap.lanes is not None and in_own_lane(snap.lanes, (ego.x, ego.y, ego.yaw), ego.length, 0.5 * ego.width):
                snap = _with_hold(snap, hold_obstacle(route, self._next_hold, self._next.blocker or "oncoming"))
            target = self._wait_point(route, snap.lanes, min(front, max(self._next_hold, s_ego)) + WAIT_AIM_M,
                                      0.5 * ego.width)
        elif walled:
            # the wall stands: the car rolls on straight in its own lane (aimed at the oncoming lane, it turned
            # towards the wall and crept at 0.2 m/s until the car went by: field 88012)
            target = self._wait_point(route, snap.lanes, front + WAIT_AIM_M + STRAIGHTEN_AIM_S * max(ego.v, 0.0),
                                      0.5 * ego.width)
        elif self.current is not None and s_ego >= self.current.s_in - 2.0 * ego.length:
            target = pass_target(route, s_ego, target, (ego.x, ego.y), field, need_m)
        return snap, target

    def _held_target(self, snap: Snapshot, route: Route, s_ego: float, target: tuple[float, float]) -> tuple[float, float]:
        """The look-ahead point of a car held for a pass (``target``: the route follower's)."""
        ego = snap.ego
        if self.cfg.row_by_row or self._straighten is not None or self._near:
            # between two rows, back from the last pass not yet straight in its lane, or held nearer the blockage
            # than where the route leaves its lane: aim at its own lane ahead, farther when fast (6 m ahead at
            # 11 m/s it turned 25 deg towards the kerb and stalled there: field 91026; held for a pass 30 m on
            # while it changed lanes round cones at 7 m/s, the local planner braked for the near aim and the car
            # stopped beside the cones' taper between its two lanes: field 79005 with row_by_row)
            aim = max(WAIT_AIM_M, STRAIGHTEN_AIM_S * max(ego.v, 0.0))
            front = s_ego + 0.5 * ego.length
            return self._wait_point(route, snap.lanes, min(front, max(self.hold_s(), s_ego)) + aim, 0.5 * ego.width)
        # the route's own look-ahead point, no farther than the line: aimed at a line 40 m on, the car cut the
        # route's lane change round cones in its lane and met the cones' taper head on (field 79005)
        s_line = max(self.hold_s() - 1.0, s_ego)
        reach = math.hypot(target[0] - ego.x, target[1] - ego.y) + 10.0
        if route.project(target, s_ego, max(reach, 30.0))[0] > s_line:
            return route.point_at(s_line)
        return target

    def _with_gone_wall(self, snap: Snapshot, route: Route, s_ego: float) -> tuple[Snapshot, bool]:
        """``snap`` with :meth:`_gone_wall` among its virtual obstacles, and whether there is one."""
        wall = self._gone_wall(snap, route, s_ego) if self.gone else []
        return _with_hold(snap, *wall), bool(wall)

    def _gone_wall(self, snap: Snapshot, route: Route, s_ego: float) -> list[Rect]:
        """While a vehicle the pass was let go past as gone by (:func:`decide`, ``traffic.gone_by``) has its rear
        ahead of the ego's front: standing virtual pieces along the divide between the ego's lane and the
        oncoming lanes (:func:`divide_offsets`), from behind the ego to :data:`WALL_AHEAD_M` beyond its front
        and its way to a stop, their near face :data:`WALL_KEEP_M` less ``traffic.gone_by_margin_m`` beyond the
        divide: the local planner, which keeps its distance threshold to a standing obstacle at speed, cannot
        turn the body out much nearer the oncoming lane than the margin before the vehicle has passed its front
        (without the wall it turned out at once, a front corner 0.2 m over the centre line beside the car going
        by at 13 m/s: field 84028). Meanwhile :meth:`step` aims the car along its own lane.
        :attr:`gone` keeps only the vehicles still ahead of the front (one out of sight or off the street is
        dropped); none: no wall."""
        ego, mv = snap.ego, snap.moving
        front = s_ego + 0.5 * ego.length
        still: set[str] = set()
        if mv.n:
            idx = np.array([j for j, v in enumerate(mv.ids) if str(v) in self.gone], int)
            if len(idx):
                yaw = np.arctan2(mv.vel[idx, 1], mv.vel[idx, 0])
                s_k, d_k, _ = along_route(route, mv.centre[idx], yaw, s_ego - 2.0 * ego.length, s_ego + MAX_STRETCH_M)
                rear = s_k + mv.radius[idx]
                still = {str(mv.ids[j]) for j, r, d in zip(idx, rear, d_k)
                         if r >= front and d <= self.cfg.lateral_reach_m}
        self.gone = still
        if not still or snap.lanes is None:
            return []
        stop = max(ego.v, 0.0) ** 2 / (2.0 * self.cfg.wait_decel_mps2)
        s = np.arange(s_ego - 0.5 * ego.length - WALL_PIECE_M, front + WALL_AHEAD_M + stop + WALL_PIECE_M,
                      WALL_PIECE_M) + 0.5 * WALL_PIECE_M
        s = s[(s >= 0.0) & (s <= route.length_m)]
        # the ego's offset across the route, where it is: the divide is looked for from there
        _, off, _ = along_route(route, np.array([[ego.x, ego.y]]), np.array([ego.yaw]), s_ego - 5.0, s_ego + 5.0)
        rx, ry = route.point_at(min(max(s_ego, 0.0), route.length_m))
        h0 = float(_tangent(route, np.array([s_ego]))[0])
        side = (ego.x - rx) * -math.sin(h0) + (ego.y - ry) * math.cos(h0)
        u_ego = math.copysign(float(off[0]), side)
        u_div, sign = divide_offsets(route, snap.lanes, s, u_ego)
        face = self.cfg.gone_by_margin_m - WALL_KEEP_M
        pts, h = route.points_at(s), _tangent(route, s)
        out = []
        for k in np.flatnonzero(np.isfinite(u_div)):
            u = u_div[k] - sign[k] * face + sign[k] * 0.5 * WALL_DEPTH_M
            out.append(Rect(float(pts[k, 0] - u * math.sin(h[k])), float(pts[k, 1] + u * math.cos(h[k])), float(h[k]),
                            WALL_PIECE_M, WALL_DEPTH_M, 0.0, 0.0, id="gone:" + "+".join(sorted(still)), kind="virtual"))
        return out

    def _with_depth_wall(self, snap: Snapshot, route: Route, s_ego: float) -> Snapshot:
        """``snap`` with :meth:`_depth_wall` among its virtual obstacles."""
        return _with_hold(snap, *self._depth_wall(snap, route, s_ego))

    def _depth_wall(self, snap: Snapshot, route: Route, s_ego: float) -> list[Rect]:
        """In a pass (:meth:`passing`), while an oncoming vehicle drives in a lane beyond the pass's depth -- one
        :func:`decide` leaves out, its body keeping more than ``traffic.lane_margin_m`` beyond the depth the pass's
        body enters the oncoming lanes (the outer oncoming lane of two) -- and its rear is ahead of the ego's rear:
        standing virtual pieces along the road, their near face ``traffic.lane_margin_m`` beyond that depth from
        the divide (:func:`divide_across`), from behind the ego to the stretch's end (at most
        :data:`DEPTH_WALL_AHEAD_M` beyond its front), where at least :data:`DEPTH_WALL_ROOM_M` of oncoming lane lies
        beyond the face (on a street of one lane each way the lane ends there, and the road edge bounds the body).
        The gap was judged for the lanes the route's body enters; the local planner, which has no lane bar in a
        pass, held its 0.45 rad swing-out past the route's turn back and took the body 4.9 m over the centre line
        into the outer lane, where a car the decision had left out braked at its limit (field 77009). A body already deeper than the face keeps :data:`DEPTH_WALL_KEEP_M` to the
        wall, and the wall never moves out again for this stretch: it follows the body back to the face.
        :attr:`outer` names those vehicles; none: no wall (``traffic.depth_wall`` off: never)."""
        self.outer = set()
        ego, mv, st = snap.ego, snap.moving, self.current
        if not self.cfg.depth_wall or st is None or snap.lanes is None or not mv.n \
                or not self.passing(s_ego, ego.length):
            return []
        half = 0.5 * ego.width
        # the depth of what is left of the stretch ahead (its start moves on with the ego's rear); the face's
        # ratchet holds for the pass (its end)
        key = (id(route), id(snap.lanes), round(st.s_out / SAME_STRETCH_M))
        if self._depth_key[:3] != key:
            self._face = math.inf
        if self._depth_key != key + (round(st.s_in / SAME_STRETCH_M),):
            self._depth_key, self._depth = key + (round(st.s_in / SAME_STRETCH_M),), pass_depth(st, route, snap.lanes,
                                                                                             half)
        depth = self._depth
        if not math.isfinite(depth):
            return []
        yaw = np.arctan2(mv.vel[:, 1], mv.vel[:, 0])
        speed = np.hypot(mv.vel[:, 0], mv.vel[:, 1])
        s_k, d_k, cos_k = along_route(route, mv.centre, yaw, s_ego - ego.length - 2.0 * self.cfg.lateral_reach_m,
                                      st.s_out + DEPTH_WALL_SIGHT_M)
        # across the whole street: the route runs in the ego's outer lane beyond the pass, farther from the outer
        # oncoming lane than traffic.lateral_reach_m
        near = (d_k <= 2.0 * self.cfg.lateral_reach_m) & (cos_k <= ONCOMING_COS) & (speed >= STANDING_MPS) \
            & (s_k + mv.radius > s_ego - 0.5 * ego.length)
        if not near.any():
            return []
        idx = np.flatnonzero(near)
        keep, _ = depth_beyond_divide(snap.lanes, mv.centre[idx], _tangent(route, s_k[idx]),
                                      _half_widths(mv, yaw)[idx])
        beyond = (keep > depth + self.cfg.lane_margin_m) & (keep < ACROSS_REACH_M - 1e-6)
        if not beyond.any():
            return []
        self.outer = {str(mv.ids[j]) for j in idx[beyond]}
        # the body's depth now, at its rear, centre and front across the road's heading there
        h0 = float(_tangent(route, np.array([s_ego]))[0])
        ax = 0.5 * ego.length * np.array([-1.0, 0.0, 1.0])
        body = np.stack([ego.x + ax * math.cos(ego.yaw), ego.y + ax * math.sin(ego.yaw)], -1)
        _, deep = depth_beyond_divide(snap.lanes, body, np.full(3, h0), half)
        now = float(np.nanmax(deep)) if np.isfinite(deep).any() else 0.0
        self._face = min(self._face, max(depth + self.cfg.lane_margin_m, now + DEPTH_WALL_KEEP_M))
        front = s_ego + 0.5 * ego.length
        end = min(st.s_out + 0.5 * ego.length, front + DEPTH_WALL_AHEAD_M)
        s = np.arange(s_ego - 0.5 * ego.length - WALL_PIECE_M, end + WALL_PIECE_M, WALL_PIECE_M) + 0.5 * WALL_PIECE_M
        s = s[(s >= 0.0) & (s <= route.length_m)]
        u_div, sign = divide_across(route, snap.lanes, s)
        u = u_div + sign * (self._face + 0.5 * WALL_DEPTH_M)
        pts, h = route.points_at(s), _tangent(route, s)
        nx, ny = -np.sin(h), np.cos(h)
        # oncoming lane beyond the face
        room = u + sign * (0.5 * WALL_DEPTH_M + DEPTH_WALL_ROOM_M)
        d, _ = snap.lanes.cells_at(np.stack([pts[:, 0] + room * nx, pts[:, 1] + room * ny], -1))
        with np.errstate(invalid="ignore"):
            lane_beyond = np.isfinite(d) & (np.cos(h - d) < WRONG_WAY_COS)
        name = "depth:" + "+".join(sorted(self.outer))
        return [Rect(float(pts[k, 0] + u[k] * nx[k]), float(pts[k, 1] + u[k] * ny[k]), float(h[k]),
                     WALL_PIECE_M, WALL_DEPTH_M, 0.0, 0.0, id=name, kind="virtual")
                for k in np.flatnonzero(np.isfinite(u) & lane_beyond)]

    @staticmethod
    def _wait_point(route: Route, lanes: LaneMap | None, s: float, half_width: float) -> tuple[float, float]:
        """The look-ahead point of a car held before a pass: in its own lane across the route at ``s``
        [m] (:func:`own_lane_point`; the route there may lean over the centre line already)."""
        return own_lane_point(route, lanes, s, half_width) if lanes is not None else route.point_at(s)

    def check_abort(self, route: Route, lanes: LaneMap | None, traffic: ShapeSet, s_ego: float, ego: EgoState,
                    v_limit: float, field: ClearanceField, static: ShapeSet, sight_m: float = math.inf,
                    back_mps: float = 1.0, k_max: float = 0.2) -> bool:
        """Whether the pass the ego is committed to is aborted now: :func:`decide` (no margin; with
        ``traffic.gone_by`` and the body still ``traffic.gone_by_margin_m`` off the oncoming lanes, a vehicle that goes
        by before the body comes that near them does not count, as when the pass was let go) finds a
        vehicle in sight that arrives before the pass can be completed, and :func:`return_path` finds the
        way back (reversing at most :data:`ABORT_BACK_M`, free of the static obstacles and of the traffic
        as predicted) to a pose with the body wholly in the own lane and the front :data:`ABORT_GAP_M`
        behind the blockage's first obstacle, looked for from where the car stands after braking at
        ``traffic.wait_decel_mps2`` (that distance, not capped: a car too fast to stop before the blockage
        cannot abort). Without that way the car is past the point of no return and completes the pass. On
        an abort the keeper holds the car at a line fixed :data:`ABORT_LINE_M` beyond that stand
        (:meth:`_returning`; the wait reason ``gap_abort:<vehicle>``) and :meth:`take_return` has the poses."""
        st = self._committed
        if st is None or lanes is None or self.current is None or abs(st.s_in - self.current.s_in) >= 2.0:
            return False
        half = 0.5 * ego.width
        dec = decide(st, route, traffic, s_ego, ego.v, ego.length, v_limit, self.cfg, margin_s=0.0, sight_m=sight_m,
                     lanes=lanes, half_width=half, narrow=self._narrow_parts(route, lanes, static, st, ego.length, half),
                     swing=self.swing_out(route, static, st, s_ego, half),
                     gone_by=self.cfg.gone_by and in_own_lane(lanes, (ego.x, ego.y, ego.yaw), ego.length, half,
                                                              self.cfg.gone_by_margin_m),
                     let_go=frozenset(self._let_go) if st.same(self._let_go_st) else frozenset())
        self.gone.update(dec.gone)
        if not dec.wait or dec.blocker in ("", "unseen"):
            return False   # the pass is completed in time (an unseen vehicle is a worst case, not one that came)
        s_block = blockage_start(route, st, static, 0.5 * ego.width + BLOCKAGE_REACH_M)
        if not math.isfinite(s_block) or s_ego - 0.5 * ego.length >= s_block:
            return False   # its rear beside the blockage already: past the point of no return
        # it stops first (the line ahead of its front, braking at wait_decel_mps2: the line stays where it is
        # put and the speed cap holds the car to that braking), then backs: the way back is looked for from
        # there. Not capped: a stand assumed nearer than the car can stop aborts a pass it cannot abort
        d = max(ego.v, 0.0) ** 2 / (2.0 * self.cfg.wait_decel_mps2)
        stand = replace(ego, x=ego.x + d * math.cos(ego.yaw), y=ego.y + d * math.sin(ego.yaw), v=0.0, w=0.0)
        if s_ego + d - 0.5 * ego.length >= s_block or return_path(
                route, lanes, field, static, traffic, stand, s_ego + d, s_block - ABORT_GAP_M, back_mps, k_max) is None:
            return False
        self.abort, self.aborts = dec.blocker, self.aborts + 1
        if not st.same(self._aborted):
            self._abort_for = set()
        self._abort_for.add(dec.blocker)
        self._aborted, self._committed, self.decision = st, None, dec
        self._abort_line = s_ego + 0.5 * ego.length + ABORT_LINE_M + d
        return True

    def take_return(self) -> np.ndarray | None:
        """The reverse poses ``(R, 3)`` of an abort's return decided this step (the first is where the car
        stands), once; None without one."""
        poses, self._return = self._return, None
        return poses

    def _returning(self, snap: Snapshot, route: Route, s_ego: float, field: ClearanceField, back_mps: float,
                   k_max: float, idle: bool) -> tuple[Snapshot, tuple[float, float]] | None:
        """A step of an abort's return (the car's body not yet wholly in its own lane): a line beyond the
        car's stopping point holds it, where the abort put it (nearer once the car has braked harder), with
        a speed cap from which the car stops before it at ``traffic.wait_decel_mps2``; once it stands, and no recovery manoeuvre is under way, the way
        back from where it stands (:meth:`take_return`). Standing without a way back for
        :data:`ABORT_GIVE_UP_S` (a car has closed up behind it) the abort is dropped and the car completes
        the pass: None."""
        ego = snap.ego
        assert snap.lanes is not None and self._aborted is not None
        self._return = None
        if idle and abs(ego.v) <= 0.05:
            s_block = blockage_start(route, self._aborted, snap.static, 0.5 * ego.width + BLOCKAGE_REACH_M)
            if math.isfinite(s_block):
                self._return = return_path(route, snap.lanes, field, snap.static, snap.moving, ego, s_ego,
                                           s_block - ABORT_GAP_M, back_mps, k_max)
            if self._return is not None:
                self._no_way_since = math.nan
            elif math.isnan(self._no_way_since):
                self._no_way_since = snap.time_s
            elif snap.time_s - self._no_way_since >= ABORT_GIVE_UP_S:
                self.abort, self._no_way_since, self._abort_line = "", math.nan, math.nan
                self._committed, self._aborted, self.decision = self._aborted, None, None
                return None
        front = s_ego + 0.5 * ego.length
        stop = max(ego.v, 0.0) ** 2 / (2.0 * self.cfg.wait_decel_mps2)
        # the line stays where the abort put it (nearer once the car has braked harder): a line kept at the
        # stopping distance ahead of the car recedes as it drives on, and the local planner, which can brake
        # harder than wait_decel_mps2, keeps its speed towards it (field 99022: 7.3 to 8.9 m/s, on into the
        # parked row)
        s_line = front + ABORT_LINE_M + stop
        if math.isfinite(self._abort_line):
            s_line = max(min(s_line, self._abort_line), front + 0.5 * HOLD_DEPTH_M + 0.2)
        # and the speed cap makes it brake for the line at least at wait_decel_mps2
        snap = _with_hold(snap, hold_obstacle(route, s_line, self.abort))
        cap = max(_stop_speed(s_line, front, self.cfg.wait_decel_mps2), 0.5)
        snap = replace(snap, speed_limit_mps=min(snap.speed_limit_mps, cap))
        return snap, route.point_at(s_line - 1.0)

    def wait_reason(self) -> str:
        """``gap_abort:<vehicle>`` while the ego backs out of a pass it aborted for that oncoming vehicle,
        ``gap:<vehicle>`` while it is held for it, else ""."""
        if self.abort:
            return f"gap_abort:{self.abort}"
        if self._tucking and self._next is not None:
            return f"gap:{self._next.blocker or 'oncoming'}"
        dec = self.decision
        return f"gap:{dec.blocker or 'oncoming'}" if dec is not None and dec.wait else ""

    def hold_s(self) -> float:
        """The route arc length [m] of the hold's virtual obstacle (nan without a hold)."""
        dec = self.decision
        if dec is None or not dec.wait:
            return math.nan
        return self._line if math.isfinite(self._line) else max(self._pull_out - HOLD_BACK_M, self._line_min)

    def passing(self, s_ego: float, ego_length: float) -> bool:
        """Whether the ego, at arc length ``s_ego`` [m], is in a stretch it has been let into: its front past
        the entry (with ``traffic.pass_from_pull_out``, past where the route leaves its lane's centre for it,
        the swing-out), its rear not yet past the end.

        From the entry alone, a car swinging out from its own lane on a street of two lanes each way had
        its window's arcs over the centre line barred for the escape from moving vehicles (dwa._escape_road)
        up to the entry: 786 of 900 at once on field 77009, leaving those towards the van it swung out
        round, and it braked at its limit 0.21 m from the van, its nose over the line, the car behind it
        braking at its limit too."""
        st = self.current
        if st is None or (self.decision is not None and self.decision.wait):
            return False
        start = st.s_in
        if self.cfg.pass_from_pull_out and math.isfinite(self._pull_out):
            start = min(start, self._pull_out)
        return start - 0.5 * ego_length <= s_ego <= st.s_out + 0.5 * ego_length

    def speed_cap(self, s_ego: float, ego_length: float) -> float:
        """The speed [m/s] from which the ego still stops before a held stretch braking at
        ``traffic.wait_decel_mps2`` (inf without a hold), as a driver slows towards a blockage."""
        dec = self.decision
        if dec is None or not dec.wait:
            return math.inf
        return _stop_speed(self.hold_s(), s_ego + 0.5 * ego_length, self.cfg.wait_decel_mps2)


def straighten_line(s_block: float) -> float:
    """The route arc length [m] of the hold line of a car not yet straight in its own lane before a blockage
    whose first obstacle's nearest point lies at ``s_block`` [m]: its face towards the blockage
    :data:`STRAIGHTEN_GAP_M` before it (:meth:`GapKeeper._wait_line`, and the tucking car's line of :meth:`GapKeeper._look_next`)."""
    return s_block - STRAIGHTEN_GAP_M - 0.5 * HOLD_DEPTH_M


def _stop_speed(line_s: float, front_s: float, decel: float) -> float:
    """The speed [m/s] from which a car whose front is at route arc length ``front_s`` [m] stops, braking at
    ``decel`` [m/s^2], a metre short of the hold line at ``line_s`` (:func:`hold_obstacle`)."""
    return math.sqrt(2.0 * decel * max(line_s - front_s - 0.5 * HOLD_DEPTH_M - 1.0, 0.0))


def _with_hold(snap: Snapshot, *pieces: Rect) -> Snapshot:
    """``snap`` with the hold line (or a wall's ``pieces``) among its virtual obstacles."""
    if not pieces:
        return snap
    held = ShapeSet.from_shapes(list(pieces))
    return replace(snap, virtual=snap.virtual.concat(held) if snap.virtual.n else held)


def pass_target(route: Route, s_ego: float, target: tuple[float, float], ego_xy: tuple[float, float],
                field: ClearanceField, need_m: float) -> tuple[float, float]:
    """The look-ahead point during a pass through the oncoming lane: the farthest route point (up to
    the follower's ``target``) to which the straight line from the car keeps ``need_m`` of clearance
    (half the car's width plus the distance threshold), the point shifted across the route by up to
    1.5 m where that finds one (a lateral offset from the route, as Autoware's avoidance shifts its
    lane-following path). Aiming past the parked car's corner makes the DWA cut it and creep by; the
    route itself, pulled towards the own lane by the lane costs, passes close to the first parked
    car's corner."""
    ex, ey = ego_xy
    s_t, _ = route.project(target, s_ego)
    u = np.linspace(0.0, 1.0, 24)[1:]
    shifts = np.array([0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0, 1.5, -1.5])
    while s_t > s_ego + 3.0:
        a = np.asarray(route.point_at(s_t))
        b = np.asarray(route.point_at(s_t + 0.5))
        t = (b - a) / max(float(np.hypot(*(b - a))), 1e-9)
        pts = a[None, :] + shifts[:, None] * np.array([-t[1], t[0]])[None, :]         # (O, 2)
        chords = np.stack([ex + u[None, :] * (pts[:, None, 0] - ex),
                           ey + u[None, :] * (pts[:, None, 1] - ey)], -1)            # (O, U, 2)
        ok = field.lookup(chords).min(axis=1) >= need_m
        if ok.any():
            px, py = pts[int(np.argmax(ok))]
            return float(px), float(py)
        s_t -= 0.5
    return route.point_at(s_t)
