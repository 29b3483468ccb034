"""Pictures of a run or a scenario: network, obstacles, route, driven path coloured by speed."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle, Polygon as MplPolygon  # noqa: E402

from sumo_acodwa.geometry import DrivableArea, ShapeSet  # noqa: E402


def draw_world(ax, area: DrivableArea, static: ShapeSet, bbox: tuple[float, float, float, float] | None = None,
               moving: ShapeSet | None = None) -> None:
    """Drivable area in light grey, static obstacles in dark colours by kind."""
    a = area.areas
    road = [MplPolygon(a.verts[i], closed=True) for i in range(len(a.verts)) if a.part_area[i] > 1e-9]
    road += [Circle(c, r) for c, r in zip(a.disc_c, a.disc_r)]
    ax.add_collection(PatchCollection(road, facecolor="#e6e6e6", edgecolor="none", zorder=0))
    colours = {"vehicle": "#2f4f8f", "poi": "#ff8c00", "polygon": "#b22222"}
    for kind in ("vehicle", "poi", "polygon"):
        idx = [i for i, k in enumerate(static.kinds) if k == kind]
        if not idx:
            continue
        sub = static.subset(np.array(idx))
        patches = [MplPolygon(sub.verts[i], closed=True) for i in range(len(sub.verts))]
        patches += [Circle(c, r) for c, r in zip(sub.disc_c, sub.disc_r)]
        ax.add_collection(PatchCollection(patches, facecolor=colours[kind], edgecolor="none", zorder=2))
        ax.plot([], [], "s", color=colours[kind], label={"vehicle": "stopped/parked vehicle", "poi": "POI (cone)",
                                                         "polygon": "polygon (barrier)"}[kind] + f" x{len(idx)}")
    if moving is not None and moving.n:
        ax.add_collection(PatchCollection([MplPolygon(moving.verts[i]) for i in range(len(moving.verts))],
                                          facecolor="none", edgecolor="#555555", zorder=2))
    x0, y0, x1, y1 = bbox or area.bounds()
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (SUMO)")
    ax.set_ylabel("y [m] (SUMO)")


def plot_run(path: Path, area: DrivableArea, static: ShapeSet, xy: np.ndarray, speed: np.ndarray,
             route: np.ndarray | None, start: tuple[float, float], goal: tuple[float, float], title: str,
             bbox: tuple[float, float, float, float] | None = None) -> None:
    """trajectory.png: the world, the global route, the driven path coloured by speed, start, goal."""
    x0, y0, x1, y1 = bbox or area.bounds()
    w = max(x1 - x0, 1.0)
    h = max(y1 - y0, 1.0)
    fig_w = 12.0
    fig, ax = plt.subplots(figsize=(fig_w, max(3.6, min(10.0, fig_w * h / w + 2.0))))
    draw_world(ax, area, static, (x0, y0, x1, y1))
    if route is not None and len(route) > 1:
        ax.plot(route[:, 0], route[:, 1], "--", color="#2e8b57", lw=1.2, label="global route", zorder=3)
    if len(xy) > 1:
        seg = np.stack([xy[:-1], xy[1:]], axis=1)
        lc = LineCollection(seg, cmap="viridis", zorder=4, linewidths=2.0)
        lc.set_array(np.asarray(speed[1:], float))
        ax.add_collection(lc)
        cb = fig.colorbar(lc, ax=ax, fraction=0.03, pad=0.01)
        cb.set_label("speed [m/s]")
    ax.plot(*start, "o", color="black", ms=7, label="start", zorder=5)
    ax.plot(*goal, "*", color="red", ms=12, label="goal", zorder=5)
    ax.set_title(title)
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=7, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
