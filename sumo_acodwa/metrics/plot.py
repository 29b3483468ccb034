"""Pictures of a run or a scenario: network, obstacles, route, driven path coloured by speed.

matplotlib is imported on the first picture, not with this module: a run imports it only when it
draws (about 0.5 s and 30 MB of a run's start-up otherwise, measured on corridor_dense).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sumo_acodwa.geometry import DrivableArea, ShapeSet


def _pyplot():
    """matplotlib's pyplot on the file-only Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def draw_world(ax, area: DrivableArea, static: ShapeSet, bbox: tuple[float, float, float, float] | None = None,
               moving: ShapeSet | None = None) -> None:
    """Drivable area in light grey, static obstacles in dark colours by kind."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Patch, Polygon as MplPolygon
    a = area.areas
    road: list[Patch] = [MplPolygon(a.verts[i], closed=True) for i in range(len(a.verts)) if a.part_area[i] > 1e-9]
    road += [Circle(c, r) for c, r in zip(a.disc_c, a.disc_r)]
    ax.add_collection(PatchCollection(road, facecolor="#e6e6e6", edgecolor="none", zorder=0))
    colours = {"vehicle": "#2f4f8f", "poi": "#ff8c00", "polygon": "#b22222"}
    for kind in ("vehicle", "poi", "polygon"):
        idx = [i for i, k in enumerate(static.kinds) if k == kind]
        if not idx:
            continue
        sub = static.subset(np.array(idx))
        patches: list[Patch] = [MplPolygon(sub.verts[i], closed=True) for i in range(len(sub.verts))]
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
             routes: list[np.ndarray] | np.ndarray | None, start: tuple[float, float], goal: tuple[float, float],
             title: str, bbox: tuple[float, float, float, float] | None = None,
             tracks: dict[str, np.ndarray] | None = None) -> None:
    """trajectory.png: the world, every global route (earlier ones thin, the last bold), the moving
    vehicles' tracks, the driven path coloured by speed, start and goal."""
    plt = _pyplot()
    from matplotlib.collections import LineCollection
    from mpl_toolkits.axes_grid1 import make_axes_locatable
    if isinstance(routes, np.ndarray):
        routes = [routes]
    routes = [r for r in (routes or []) if r is not None and len(r) > 1]
    x0, y0, x1, y1 = bbox or area.bounds()
    w = max(x1 - x0, 1.0)
    h = max(y1 - y0, 1.0)
    fig_w = 12.0
    plot_w = fig_w - 1.6                                  # room for the y label and the colour bar
    ax_h = min(9.0, max(1.2, plot_w * h / w))          # the plot's own aspect [in]
    fig, ax = plt.subplots(figsize=(fig_w, ax_h + 1.2))
    draw_world(ax, area, static, (x0, y0, x1, y1))
    for k, r in enumerate(routes):
        last = k == len(routes) - 1
        label = ("global route" if len(routes) == 1 else f"last of {len(routes)} routes") if last else (
            "earlier routes (replanned)" if k == 0 else None)
        ax.plot(r[:, 0], r[:, 1], "--" if last else ":", color="#2e8b57" if last else "#7fbf9f",
                lw=2.0 if last else 1.0, label=label, zorder=3)
    first_track = True
    for t in (tracks or {}).values():
        if len(t) > 1:
            ax.plot(t[:, 0], t[:, 1], "-", color="#b07aa1", lw=0.8, alpha=0.7, zorder=3,
                    label="moving vehicles (centre)" if first_track else None)
            first_track = False
    if len(xy) > 1:
        seg = np.stack([xy[:-1], xy[1:]], axis=1)
        # matplotlib's stub asks for a Sequence; its documentation takes an (N, 2, 2) array
        lc = LineCollection(seg, cmap="viridis", zorder=4, linewidths=2.0)  # type: ignore[arg-type]
        lc.set_array(np.asarray(speed[1:], float))
        ax.add_collection(lc)
        ax.plot([], [], "-", color=plt.get_cmap("viridis")(0.6), lw=2.0, label="ego path (centre)")
        cax = make_axes_locatable(ax).append_axes("right", size="1.5%", pad=0.08)   # as tall as the plot
        cb = fig.colorbar(lc, cax=cax)
        cb.set_label("ego speed [m/s]")
    ax.plot(*start, "o", color="black", ms=7, label="start", zorder=5)
    ax.plot(*goal, "*", color="red", ms=12, label="goal", zorder=5)
    ax.set_title(title, fontsize=10)
    handles, labels = ax.get_legend_handles_labels()
    # below the x label: the pad is in font sizes (8 pt), whatever the height of the plot
    ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), borderaxespad=4.0,
              ncol=min(len(labels), 5), fontsize=8, frameon=False)
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.1)   # no empty margins
    plt.close(fig)
