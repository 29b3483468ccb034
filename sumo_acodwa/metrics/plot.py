"""Pictures of a run or a scenario: network, obstacles, route, driven path coloured by speed.

matplotlib is imported on the first picture, not with this module: a run imports it only when it
draws (otherwise it is a large share of a run's start-up time and memory). A run
draws in a helper process (:class:`Painter`, ``python -m sumo_acodwa.metrics.plot``) that imports
matplotlib on the other core while the simulation runs, and draws in this process if the helper
cannot. The drawing itself reads plain arrays (:func:`world_layers`), so the helper imports neither
the planning code nor numba.
"""

from __future__ import annotations

import logging
import os
import pickle
import subprocess
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import numpy as np

if TYPE_CHECKING:
    from types import ModuleType

    from matplotlib.axes import Axes
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import LineCollection
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    from sumo_acodwa.drivable import DrivableArea
    from sumo_acodwa.geometry import ShapeSet

log = logging.getLogger(__name__)

KIND_COLOURS = {"vehicle": "#2f4f8f", "poi": "#ff8c00", "polygon": "#b22222"}
KIND_LABELS = {"vehicle": "stopped/parked vehicle", "poi": "POI (cone)", "polygon": "polygon (barrier)"}


def _pyplot() -> ModuleType:
    """matplotlib's pyplot on the file-only Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def world_layers(area: DrivableArea, static: ShapeSet) -> dict[str, Any]:
    """What :func:`draw_run` draws of the world, as plain arrays: the drivable area's polygons and
    discs, the static obstacles' by kind, and the area's bounds."""
    a = area.areas
    layers: dict[str, Any] = {
        "road": ([a.verts[i] for i in range(len(a.verts)) if a.part_area[i] > 1e-9], np.asarray(a.disc_c),
                 np.asarray(a.disc_r)),
        "kinds": {}, "bounds": tuple(float(v) for v in area.bounds())}
    for kind in KIND_COLOURS:
        idx = [i for i, k in enumerate(static.kinds) if k == kind]
        if idx:
            sub = static.subset(np.array(idx))
            layers["kinds"][kind] = ([sub.verts[i] for i in range(len(sub.verts))], sub.disc_c, sub.disc_r, len(idx))
    return layers


def _draw_world(ax: Axes, layers: dict[str, Any], bbox: tuple[float, float, float, float], labels: bool = True) -> None:
    """Drivable area in light grey, static obstacles in dark colours by kind."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Patch
    from matplotlib.patches import Polygon as MplPolygon
    polys, disc_c, disc_r = layers["road"]
    road: list[Patch] = [MplPolygon(v, closed=True) for v in polys]
    road += [Circle(c, r) for c, r in zip(disc_c, disc_r)]
    ax.add_collection(PatchCollection(road, facecolor="#e6e6e6", edgecolor="none", zorder=0))
    for kind, (polys, disc_c, disc_r, count) in layers["kinds"].items():
        patches: list[Patch] = [MplPolygon(v, closed=True) for v in polys]
        patches += [Circle(c, r) for c, r in zip(disc_c, disc_r)]
        ax.add_collection(PatchCollection(patches, facecolor=KIND_COLOURS[kind], edgecolor="none", zorder=2))
        if labels:
            ax.plot([], [], "s", color=KIND_COLOURS[kind], label=KIND_LABELS[kind] + f" x{count}")
    x0, y0, x1, y1 = bbox
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (SUMO)")
    ax.set_ylabel("y [m] (SUMO)")


def plot_run(path: Path, area: DrivableArea, static: ShapeSet, xy: np.ndarray, speed: np.ndarray,
             routes: list[np.ndarray] | np.ndarray | None, start: tuple[float, float], goal: tuple[float, float],
             title: str, bbox: tuple[float, float, float, float] | None = None,
             tracks: dict[str, np.ndarray] | None = None) -> None:
    """trajectory.png: the world, every global route (earlier ones thin, the last bold), the moving
    vehicles' tracks, the driven path coloured by speed, start and goal."""
    draw_run(**run_job(path, area, static, xy, speed, routes, start, goal, title, bbox, tracks))


def run_job(path: Path, area: DrivableArea, static: ShapeSet, xy: np.ndarray, speed: np.ndarray,
            routes: list[np.ndarray] | np.ndarray | None, start: tuple[float, float], goal: tuple[float, float],
            title: str, bbox: tuple[float, float, float, float] | None = None,
            tracks: dict[str, np.ndarray] | None = None, lanes: Any = None) -> dict[str, Any]:
    """:func:`plot_run`'s arguments as :func:`draw_run` takes them (plain arrays, picklable).
    ``lanes``: the run's lane map (:class:`~sumo_acodwa.planning.lanes.LaneMap`), drawn as arrows
    of the lanes' directions."""
    if isinstance(routes, np.ndarray):
        routes = [routes]
    layers = world_layers(area, static)
    xy = np.asarray(xy, float).reshape(-1, 2)
    speed = np.asarray(speed, float)
    return {"path": Path(path), "layers": layers, "xy": xy, "speed": speed,
            "routes": [np.asarray(r, float) for r in (routes or []) if r is not None and len(r) > 1],
            "start": tuple(start), "goal": tuple(goal), "title": title,
            "bbox": tuple(bbox) if bbox is not None else layers["bounds"],
            "tracks": {k: np.asarray(t, float) for k, t in (tracks or {}).items()},
            "tight": tight_places(xy, static), "stops": stops(xy, speed),
            "arrows": lane_arrows(lanes, bbox if bbox is not None else layers["bounds"])}


def lane_arrows(lanes: Any, bbox: tuple[float, float, float, float], n: int = 25) -> np.ndarray:
    """Arrows of the lanes' directions ``(K, 4)`` = x, y and the arrow [m] (half the spacing long): rows
    ``max(1.6 m, height / 60)`` apart (a row or two in every lane of a street), ``max(4 m, width / n)``
    along them, where the lane map has a lane; none without a map."""
    if lanes is None:
        return np.zeros((0, 4))
    x0, y0, x1, y1 = bbox
    sx, sy = max(4.0, (x1 - x0) / n), max(1.6, (y1 - y0) / 60.0)
    gx, gy = np.meshgrid(np.arange(x0 + sx / 2, x1, sx), np.arange(y0 + sy / 2, y1, sy))
    pts = np.stack([gx.ravel(), gy.ravel()], -1)
    d, _ = lanes.cells_at(pts)
    ok = np.isfinite(d)
    return np.column_stack([pts[ok], 0.5 * sx * np.cos(d[ok]), 0.5 * sx * np.sin(d[ok])])


#: an inset's window [m]: wide along the path, high across it
INSET_M = (20.0, 14.0)
#: a picture whose overview draws a metre smaller than this [in] (2 mm: a 0.3 m gap is a hairline)
#: gets insets of its tight places
INSET_BELOW_IN_PER_M = 0.08


def tight_places(xy: np.ndarray, static: ShapeSet, n: int = 3, apart_m: float = INSET_M[0],
                 within_m: float = 3.0) -> list[tuple]:
    """Up to ``n`` places of the driven path nearest to a static obstacle, at least ``apart_m`` apart and
    within ``within_m`` of one: ``(x, y, centre distance [m])``, nearest first (the ego's centre, so the
    body's clearance is this less about half its width)."""
    if static.n == 0 or len(xy) < 2:
        return []
    d = np.full(len(xy), np.inf)
    for i0 in range(0, len(xy), 512):
        d[i0:i0 + 512] = static.distance_to_points(xy[i0:i0 + 512]).min(axis=1)
    out: list[tuple] = []
    for k in np.argsort(d, kind="stable"):
        if d[k] > within_m or len(out) >= n:
            break
        if all(np.hypot(xy[k, 0] - x, xy[k, 1] - y) >= apart_m for x, y, _ in out):
            out.append((float(xy[k, 0]), float(xy[k, 1]), float(d[k])))
    return out


def stops(xy: np.ndarray, speed: np.ndarray, min_samples: int = 10) -> dict[str, np.ndarray]:
    """Where the ego stood (``|speed| < 0.05`` m/s for ``min_samples`` samples or more, a step each:
    ``"stood" (K, 3)`` = x, y, samples) and where it drove backwards (``"reverse" (R, 2)``)."""
    n = min(len(xy), len(speed))
    still = np.abs(speed[:n]) < 0.05
    runs = []
    k = 0
    while k < n:
        if still[k]:
            j = k
            while j < n and still[j]:
                j += 1
            if j - k >= min_samples:
                runs.append((xy[k, 0], xy[k, 1], j - k))
            k = j
        else:
            k += 1
    return {"stood": np.asarray(runs, float).reshape(-1, 3), "reverse": xy[:n][speed[:n] < -0.05]}


def draw_run(path: Path, layers: dict[str, Any], xy: np.ndarray, speed: np.ndarray, routes: list[np.ndarray],
             start: tuple[float, float], goal: tuple[float, float], title: str,
             bbox: tuple[float, float, float, float], tracks: dict[str, np.ndarray],
             tight: list[tuple] | None = None, stops: dict[str, np.ndarray] | None = None,
             arrows: np.ndarray | None = None) -> None:
    """trajectory.png from :func:`run_job`'s arrays: the whole area and, where that draws a metre
    smaller than :data:`INSET_BELOW_IN_PER_M` (a 250 m corridor), below it zoomed insets of the path's
    tight places (``tight``), each marked on the overview; where the ego stood and drove backwards
    (``stops``) on both."""
    plt = _pyplot()
    from matplotlib.colors import Normalize
    from matplotlib.patches import Rectangle
    from mpl_toolkits.axes_grid1 import make_axes_locatable
    x0, y0, x1, y1 = bbox
    w = max(x1 - x0, 1.0)
    h = max(y1 - y0, 1.0)
    fig_w = 12.0
    plot_w = fig_w - 1.6                                  # room for the y label and the colour bar
    ax_h = min(9.0, max(1.2, plot_w * h / w))          # the plot's own aspect [in]
    tight = list(tight or []) if min(plot_w / w, 9.0 / h) < INSET_BELOW_IN_PER_M else []
    win = (min(INSET_M[0], w), min(INSET_M[1], h))       # an inset's window [m]
    # each inset as high as its window at the insets' scale (equal aspect leaves no gap around it)
    inset_h = (plot_w - 0.5 * (len(tight) - 1)) / len(tight) * win[1] / win[0] if tight else 0.0
    if tight:
        ax_h = min(9.0, plot_w * h / w)                 # the strip as high as it draws: no gap above the insets
    fig, ax = _figure(plt, fig_w, ax_h + 1.2 + (inset_h + 1.6 if tight else 0.0))
    if tight:   # the overview on top, the insets' row below it
        pos = ax.get_position()
        H = fig.get_size_inches()[1]
        ax.set_position((pos.x0, pos.y1 - ax_h / H, pos.width, ax_h / H))
        ax.set_anchor("S")      # the strip at the bottom of its box, next to the insets
    norm = Normalize(float(np.min(speed)) if len(speed) else 0.0, float(np.max(speed)) if len(speed) else 1.0)
    lc = _draw_content(ax, layers, (x0, y0, x1, y1), xy, speed, routes, start, goal, tracks, stops, arrows, norm,
                       True)
    if lc is not None:
        cax = make_axes_locatable(ax).append_axes("right", size="1.5%", pad=0.08)   # as tall as the plot
        cb = fig.colorbar(lc, cax=cax)
        cb.set_label("ego speed [m/s]")
    ax.set_title(title, fontsize=10)
    handles, labels = ax.get_legend_handles_labels()
    if not tight:
        # below the x label: the pad is in font sizes (8 pt), whatever the height of the plot
        ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), borderaxespad=4.0,
                  ncol=min(len(labels), 5), fontsize=8, frameon=False)
    else:
        pos = ax.get_position()
        W, H = fig.get_size_inches()
        gap = 0.5 / W
        iw = (pos.width - gap * (len(tight) - 1)) / len(tight)
        bottom = pos.y0 - (0.9 + inset_h) / H
        for k, (tx, ty, d) in enumerate(tight):
            name = "ABC"[k] if k < 3 else str(k + 1)
            wx, wy = win
            bx0, by0 = max(x0, tx - wx / 2), max(y0, ty - wy / 2)
            bx1, by1 = min(x1, bx0 + wx), min(y1, by0 + wy)
            bx0, by0 = max(x0, bx1 - wx), max(y0, by1 - wy)
            ax.add_patch(Rectangle((bx0, by0), bx1 - bx0, by1 - by0, fill=False, edgecolor="black", lw=0.8,
                                   zorder=6))
            ax.text(bx0, by1, f" {name}", va="top", ha="left", fontsize=8, fontweight="bold", zorder=7)
            iax = fig.add_axes((pos.x0 + k * (iw + gap), bottom, iw, inset_h / H))
            _draw_content(iax, layers, (bx0, by0, bx1, by1), xy, speed, routes, start, goal, tracks, stops, arrows,
                          norm, False)
            iax.plot(tx, ty, "o", mfc="none", mec="black", ms=9, zorder=6)
            iax.set_title(f"{name}: the path's centre {d:.2f} m from the nearest obstacle", fontsize=8)
            iax.tick_params(labelsize=7)
            iax.xaxis.label.set_fontsize(7)
            iax.yaxis.label.set_fontsize(7)
            if k:
                iax.set_ylabel("")
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, bottom - 0.45 / H),
                   ncol=min(len(labels), 5), fontsize=8, frameon=False)
    _save_tight(fig, path, dpi=110, pad_inches=0.1)   # no empty margins
    plt.close(fig)


def _draw_content(ax: Axes, layers: dict[str, Any], bbox: tuple[float, float, float, float], xy: np.ndarray,
                  speed: np.ndarray, routes: list[np.ndarray], start: tuple[float, float], goal: tuple[float, float],
                  tracks: dict[str, np.ndarray], stops: dict[str, np.ndarray] | None, arrows: np.ndarray | None,
                  norm: Normalize, labels: bool) -> LineCollection | None:
    """The world, the lanes' directions (``arrows``), the routes, the moving vehicles' tracks, the ego's
    path coloured by speed (``norm``), where it stood or reversed, start and goal, on ``ax`` over
    ``bbox``; legend labels when ``labels``. Returns the path's LineCollection (None without a path)."""
    from matplotlib.collections import LineCollection

    def lab(text: str | None) -> str | None:
        return text if labels else None

    _draw_world(ax, layers, bbox, labels)
    if arrows is not None and len(arrows):
        ax.quiver(arrows[:, 0], arrows[:, 1], arrows[:, 2], arrows[:, 3], color="#a0a0a0", angles="xy",
                  scale_units="xy", scale=1.0, pivot="middle", units="dots", width=1.2, headwidth=5,
                  headlength=6, headaxislength=5, zorder=1, label=lab("lane direction"))
    for k, r in enumerate(routes):
        last = k == len(routes) - 1
        label = ("global route" if len(routes) == 1 else f"last of {len(routes)} routes") if last else (
            "earlier routes (replanned)" if k == 0 else None)
        ax.plot(r[:, 0], r[:, 1], "--" if last else ":", color="#2e8b57" if last else "#7fbf9f",
                lw=2.0 if last else 1.0, label=lab(label), zorder=3)
    first_track = True
    for t in tracks.values():
        if len(t) > 1:
            ax.plot(t[:, 0], t[:, 1], "-", color="#b07aa1", lw=0.8, alpha=0.7, zorder=3,
                    label=lab("moving vehicles (centre)") if first_track else None)
            first_track = False
    lc = None
    if len(xy) > 1:
        seg = np.stack([xy[:-1], xy[1:]], axis=1)
        # matplotlib's stub asks for a Sequence; its documentation takes an (N, 2, 2) array
        lc = LineCollection(seg, cmap="viridis", norm=norm, zorder=4, linewidths=2.0)  # type: ignore[arg-type]
        lc.set_array(np.asarray(speed[1:], float))
        ax.add_collection(lc)
        ax.plot([], [], "-", color="#21918c", lw=2.0, label=lab("ego path (centre)"))
    if stops is not None:
        st, rv = stops["stood"], stops["reverse"]
        if len(rv):
            ax.plot(rv[:, 0], rv[:, 1], ".", color="#d62728", ms=3, zorder=5, label=lab("ego reversing"))
        if len(st):
            ax.plot(st[:, 0], st[:, 1], "X", color="#ff7f0e", mec="black", mew=0.5, ms=8, zorder=5,
                    label=lab(f"ego stood still, 10+ steps (x{len(st)})"))
    ax.plot(*start, "o", color="black", ms=7, label=lab("start"), zorder=5)
    ax.plot(*goal, "*", color="red", ms=12, label=lab("goal"), zorder=5)
    return lc


#: blank canvas around a picture's figure [in]: what the tight box reaches beyond the figure (the
#: legend under the x label) is drawn on it, and cut out with the rest (:func:`_save_tight`)
MARGIN_IN = 1.0


def _figure(plt: ModuleType, w: float, h: float) -> tuple[Figure, Axes]:
    """A ``w x h`` inch figure with one axes where matplotlib's default subplot parameters put it,
    on a canvas :data:`MARGIN_IN` larger on every side."""
    m = MARGIN_IN
    sp = plt.rcParams
    fig, ax = plt.subplots(figsize=(w + 2 * m, h + 2 * m))
    fig.subplots_adjust(left=(sp["figure.subplot.left"] * w + m) / (w + 2 * m),
                        right=1 - ((1 - sp["figure.subplot.right"]) * w + m) / (w + 2 * m),
                        bottom=(sp["figure.subplot.bottom"] * h + m) / (h + 2 * m),
                        top=1 - ((1 - sp["figure.subplot.top"]) * h + m) / (h + 2 * m))
    return fig, ax


def _save_tight(fig: Figure, path: str | Path, dpi: float, pad_inches: float) -> None:
    """``fig.savefig(path, dpi=dpi, bbox_inches="tight", pad_inches=pad_inches)`` in one drawing
    instead of two (savefig draws once to find the tight box, then again to write it): drawn once,
    the tight box, padded, is cut out of the pixels. Where the box reaches beyond the canvas
    (:func:`_figure`'s margin), savefig does it."""
    canvas = cast("FigureCanvasAgg", fig.canvas)     # the Agg backend's (:func:`_pyplot`)
    fig.set_dpi(dpi)
    canvas.draw()
    box = fig.get_tightbbox(canvas.get_renderer()).padded(pad_inches)
    W, H = fig.get_size_inches()
    if box.x0 < 0 or box.y0 < 0 or box.x1 > W or box.y1 > H:
        fig.savefig(path, dpi=dpi, bbox_inches="tight", pad_inches=pad_inches)
        return
    img = np.asarray(canvas.buffer_rgba())
    x0, x1 = int(np.floor(box.x0 * dpi)), int(np.ceil(box.x1 * dpi))
    y0, y1 = int(np.floor((H - box.y1) * dpi)), int(np.ceil((H - box.y0) * dpi))
    _pyplot().imsave(path, img[y0:y1, x0:x1], dpi=dpi)


class Painter:
    """Draws a run's pictures in a helper process started with the run, which imports matplotlib
    (half a second) on the other core while the simulation goes on; :meth:`draw` then only waits
    for the drawing. Any picture the helper does not confirm is drawn in this process, so a helper
    that fails to start, dies or hangs costs time, never a picture."""

    TIMEOUT_S = 120.0

    def __init__(self, proc: subprocess.Popen | None) -> None:
        self.proc = proc

    @classmethod
    def start(cls) -> Painter:
        """A painter with its helper importing matplotlib (none if it cannot be started)."""
        if not sys.executable:
            return cls(None)
        env = dict(os.environ)
        # the helper imports this package from where this process has it, whatever sys.path says
        root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        try:
            proc = subprocess.Popen([sys.executable, "-m", "sumo_acodwa.metrics.plot"], stdin=subprocess.PIPE,
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        except OSError as exc:
            log.debug("no drawing helper (%s): drawing in this process", exc)
            proc = None
        return cls(proc)

    def draw(self, jobs: list[dict[str, Any]]) -> None:
        """Draw every job (:func:`run_job`'s dicts), in the helper where it can; the helper is gone
        afterwards."""
        if not jobs:
            self.close()
            return
        done = self._in_helper(jobs)
        for k, job in enumerate(jobs):
            if k in done:
                continue
            try:
                draw_run(**job)
            except (OSError, ValueError) as exc:
                log.warning("%s not written: %s", Path(job["path"]).name, exc)

    def _in_helper(self, jobs: list[dict[str, Any]]) -> set[int]:
        """The jobs the helper drew (their indices); the helper is gone afterwards."""
        proc, self.proc = self.proc, None
        if proc is None:
            return set()
        try:
            out, err = proc.communicate(pickle.dumps(jobs), timeout=self.TIMEOUT_S)
        except (OSError, subprocess.TimeoutExpired) as exc:
            proc.kill()
            proc.communicate()
            log.warning("the drawing helper failed (%s): drawing in this process", exc)
            return set()
        done = {int(line.split()[1]) for line in out.decode(errors="replace").splitlines() if line.startswith("ok ")}
        if len(done) < len(jobs):
            why = (err.decode(errors="replace").strip().splitlines() or [f"exit code {proc.returncode}"])[-1]
            log.warning("the drawing helper drew %d of %d pictures (%s): drawing the rest in this process",
                        len(done), len(jobs), why)
        return done

    def close(self) -> None:
        """Stop a helper that was not used (the run ended before its pictures)."""
        if self.proc is not None:
            self.proc.kill()
            self.proc.communicate()
            self.proc = None


def _serve() -> int:
    """The helper: import matplotlib, then draw the jobs the run sends on stdin (one pickled
    list), answering ``ok K`` for each picture written; a failed picture is reported on stderr."""
    _pyplot()
    from matplotlib.collections import LineCollection, PatchCollection  # noqa: F401 - loaded before the jobs come
    from mpl_toolkits.axes_grid1 import make_axes_locatable  # noqa: F401
    data = sys.stdin.buffer.read()
    if not data:
        return 0          # the run ended without pictures
    for k, job in enumerate(pickle.loads(data)):
        try:
            draw_run(**job)
        except Exception as exc:  # noqa: BLE001 - reported; the run draws it itself
            print(f"picture {k}: {type(exc).__name__}: {exc}", file=sys.stderr, flush=True)
            continue
        print(f"ok {k}", flush=True)
    return 0


if __name__ == "__main__":
    rc = _serve()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(rc)   # the pictures are written and closed: no interpreter teardown for the run to wait on
