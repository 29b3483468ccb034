"""Drivable area on the shipped real networks: build time, point test and raster time, slivers, corridor size.

Run from the repository root: ``python benchmarks/bench_real_networks.py``. "before" is the
former area (the union of passenger lanes only, as convex parts and discs, no junction shapes,
no closing); sliver cells are cells of the 0.1 m raster inside the rounding-free lane union
(tests/test_real_networks.py ``lanes_reference``) but off the area.
"""

from __future__ import annotations

import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_real_networks import REAL, cfg_of, lanes_reference, passenger_lanes  # noqa: E402

from sumo_acodwa.drivable import DrivableArea, bbox_cells  # noqa: E402
from sumo_acodwa.planning.grid import GridSpec  # noqa: E402
from sumo_acodwa.scenario.files import read_scenario  # noqa: E402
from sumo_acodwa.sim.scene import drivable_area, read_net, route_corridor  # noqa: E402

CELL_M = 0.1


def raster(area: DrivableArea, spec: GridSpec) -> np.ndarray:
    return area.rasterise(spec.x0, spec.y0, spec.cell, spec.nx, spec.ny)


def main() -> None:
    for name in REAL:
        scn = read_scenario(cfg_of(name))
        net = read_net(scn.net)
        t = time.perf_counter()
        area = drivable_area(scn.net, net)
        t_build = time.perf_counter() - t
        lanes = [(ln.getShape(), ln.getWidth()) for ln in passenger_lanes(net)]
        t = time.perf_counter()
        before = DrivableArea.from_lanes(lanes)  # the former area's geometry: lanes only, no closing
        t_before = time.perf_counter() - t
        ref = lanes_reference(net)
        b = ref.bounds()
        spec = GridSpec.covering(b[0] - 1, b[1] - 1, b[2] + 1, b[3] + 1, CELL_M)
        ref_r = raster(ref, spec)
        sl_before = int((ref_r & ~raster(before, spec)).sum())
        sl_after = int((ref_r & ~raster(area, spec)).sum())
        # the planning box of the scenario: start/goal bbox + 30 m, as planning_bbox cuts it
        route = ET.parse(scn.routes[0]).getroot().find("route[@id='r_ego']").get("edges").split()
        pts = np.concatenate([np.asarray(net.getEdge(e).getShape()) for e in route])
        x0, y0 = pts.min(0) - 30
        x1, y1 = pts.max(0) + 30
        box = GridSpec.covering(x0, y0, x1, y1, CELL_M)
        xs, ys = box.centres()
        gx, gy = np.meshgrid(xs, ys)
        P = np.stack([gx.ravel(), gy.ravel()], -1)
        t = time.perf_counter()
        area.contains(P)
        t_pts = time.perf_counter() - t
        t = time.perf_counter()
        raster(area, box)
        t_ras = time.perf_counter() - t
        t = time.perf_counter()
        corr = drivable_area(scn.net, net, route_edges=route, margin_m=30.0)
        t_corr = time.perf_counter() - t
        corr_poly = route_corridor(net, route, 30.0)
        cb = corr.bounds()
        route_len = sum(net.getEdge(e).getLength() for e in route)
        corr_cells = int(raster(DrivableArea(corr_poly), GridSpec.covering(*corr_poly.bounds, CELL_M)).sum())
        print(f"{name}: build {t_build:.2f} s (lanes-only union {t_before:.2f} s); area bounds "
              f"{area.bounds()[2] - area.bounds()[0]:.0f} x {area.bounds()[3] - area.bounds()[1]:.0f} m; "
              f"sliver cells before {sl_before}, after {sl_after}; planning box {box.nx} x {box.ny} = "
              f"{box.nx * box.ny / 1e6:.1f} M cells: point test {t_pts:.2f} s, scanline raster {t_ras:.3f} s; "
              f"route {route_len:.0f} m: corridor(30 m) area build {t_corr:.2f} s, bounds {cb[2] - cb[0]:.0f} x "
              f"{cb[3] - cb[1]:.0f} m, cells in corridor {corr_cells / 1e6:.1f} M vs its bbox "
              f"{bbox_cells(corr_poly.bounds, CELL_M) / 1e6:.1f} M")


if __name__ == "__main__":
    main()
