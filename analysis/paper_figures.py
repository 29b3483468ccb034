"""The paper's figures in SUMO: trajectories (its Figs 1-5, 7) and the objective G over the window (Figs 6, 8).

After the paper study has run:

    python -m sumo_acodwa batch scenarios/studies/paper.toml --out studies/paper
    python analysis/paper_figures.py studies/paper [--out docs/figures]

Writes, for paper_3, paper_4 and paper_5 at 10 and 50 km/h, the trajectories of classic
DWA with the paper's three fixed weight sets (Figs 1-3) and of ACO-DWA (Figs 4, 5, 7),
first seed of the study; and G over the (v, w) dynamic window at the first dense-area
step where the colony adapted the weights, at 10 and 50 km/h (Figs 6, 8), next to the
classic G of the default weights at the same instant (replayed in SUMO).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon as MplPolygon  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import PLANNER_COLOURS, PLANNER_LABELS, ROOT, polygons_of, steps_of, study_rows  # noqa: E402

TRAJ_PLANNERS = ["dwa-fig1_high", "dwa-fig2_low_heading", "dwa-fig3_low_dist_speed", "aco-dwa"]
SCENARIOS = [("paper_3", 3, 10), ("paper_4", 4, 10), ("paper_5", 5, 10),
             ("paper_3_fast", 3, 50), ("paper_4_fast", 4, 50), ("paper_5_fast", 5, 50)]
FIG_NAME = {("paper_3", 10): "fig4", ("paper_3_fast", 50): "fig5", ("paper_4_fast", 50): "fig7"}


def trajectories(study: Path, out: Path) -> list[Path]:
    rows = study_rows(study)
    written = []
    for name, n_obs, kmh in SCENARIOS:
        cfg = ROOT / "scenarios" / name / f"{name}.sumocfg"
        sel = [r for r in rows if Path(r["scenario"]).stem == name and r["seed_index"] == "0"]
        if not sel:
            print(f"  {name}: no runs in {study}")
            continue
        fig, ax = plt.subplots(figsize=(6.8, 8.2))
        ax.add_patch(MplPolygon([(0, 0), (50, 0), (50, 50), (0, 50)], facecolor="#eeeeee", edgecolor="#999999"))
        for p in polygons_of(cfg):
            ax.add_patch(MplPolygon(p, facecolor="#333333"))
        for planner in TRAJ_PLANNERS:
            r = next((x for x in sel if x["planner"] == planner), None)
            if r is None:
                continue
            s = steps_of(study, r["run_id"])
            end = "goal" if r["reached_goal"] in ("1", "True") else r["end_reason"]
            ax.plot(s["x_m"], s["y_m"], "-", color=PLANNER_COLOURS[planner], lw=1.8,
                    label=f"{PLANNER_LABELS[planner]}: {r['steps']} steps, {float(r['path_length_m']):.1f} m, {end}")
        ax.plot(12.5, 2.5, "ko", ms=7, label="start (0.25, 0.05) of the 10x10 raster")
        ax.plot(32.5, 47.5, "r*", ms=13, label="target (0.65, 0.95)")
        ax.set_xlim(0, 50)
        ax.set_ylim(0, 50)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m] (SUMO; 5 m raster cells)")
        ax.set_ylabel("y [m] (SUMO)")
        tag = FIG_NAME.get((name, kmh), "figs1-3")
        ax.set_title(f"{name}: {n_obs} obstacles, start {kmh} km/h -- trajectories ({tag} of the paper)", fontsize=9)
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=7, frameon=False)
        fig.tight_layout()
        path = out / f"trajectories_{name}.png"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


def capture_dense_instant(name: str, seed: int):
    """Replay a paper scenario with ACO-DWA; return the first dense, adapted step's evaluation."""
    from sumo_acodwa.config import Config, weight_set
    from sumo_acodwa.planning import controller as C
    from sumo_acodwa.sim.cosim import RunOptions, run_scenario

    captured: dict = {}
    orig = C.Controller.step

    def step(self, snap):
        cmd = orig(self, snap)
        adapted = cmd.trace.adapted
        # the first dense-area step where the colony's weights were used; else the first dense step
        if cmd.trace.dense and ("ev" not in captured or (adapted and not captured["adapted"])):
            ev, w = self.local.last_evaluation
            colony = w if adapted else self.local.scorer.adapter.expected_weights()
            captured.update(ev=ev, weights=colony, adapted=adapted, t=snap.time_s, v=snap.ego.v, trace=cmd.trace,
                            fixed=np.asarray(weight_set(self.cfg.dwa.weights)))
        return cmd

    C.Controller.step = step
    try:
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            run_scenario(RunOptions(ROOT / "scenarios" / name / f"{name}.sumocfg", Path(tmp), seed=seed, plot=False),
                         Config())
    finally:
        C.Controller.step = orig
    return captured


def g_surface(name: str, kmh: int, seed: int, out: Path, fig_tag: str) -> Path | None:
    cap = capture_dense_instant(name, seed)
    if not cap:
        print(f"  {name}: no dense-area step")
        return None
    ev = cap["ev"]
    vs, ws = np.unique(ev.v), np.unique(ev.w)
    fig = plt.figure(figsize=(12, 5.2))
    right = ("ACO-DWA, the colony's weights (used)" if cap["adapted"] else
             "ACO-DWA, the colony's weights (not used: the gate kept the fixed ones)")
    for k, (wts, label) in enumerate([(cap["fixed"], "classic DWA, default weights"), (cap["weights"], right)]):
        g = ev.terms @ wts
        G = np.full((len(vs), len(ws)), np.nan)
        iv = np.searchsorted(vs, ev.v)
        iw = np.searchsorted(ws, ev.w)
        G[iv, iw] = np.where(ev.admissible, g, np.nan)
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        W, V = np.meshgrid(ws, vs)
        ax.plot_surface(W, V * 3.6, G, cmap="viridis", linewidth=0, antialiased=True)
        best = int(np.nanargmax(np.where(ev.admissible, g, np.nan)))
        ax.scatter([ev.w[best]], [ev.v[best] * 3.6], [g[best]], color="red", s=30, label="chosen (max G)")
        ax.set_xlabel("yaw rate w [rad/s]")
        ax.set_ylabel("speed v [km/h]")
        ax.set_zlabel("objective G")
        l, m, n = wts
        ax.set_title(f"{label}\nl={l:.2f} (heading), m={m:.2f} (dist), n={n:.2f} (speed)", fontsize=9)
        ax.legend(fontsize=7)
    tr = cap["trace"]
    fig.suptitle(f"{name} ({kmh} km/h start), t = {cap['t']:.1f} s, v = {cap['v'] * 3.6:.0f} km/h, "
                 f"{tr.n_sensed} obstacles sensed (dense area): G over the (v, w) window, inadmissible cut "
                 f"-- {fig_tag} of the paper", fontsize=10)
    fig.tight_layout()
    path = out / f"objective_G_{name}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir", nargs="?", default="studies/paper")
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    study = Path(a.study_dir)
    for p in trajectories(study, out):
        print(f"wrote {p}")
    seed = int(next(r["seed"] for r in study_rows(study) if r["seed_index"] == "0"))
    for name, kmh, tag in (("paper_3", 10, "Fig. 6 (at 10 km/h)"), ("paper_3_fast", 50, "Fig. 6"),
                           ("paper_4_fast", 50, "Fig. 8"), ("paper_5", 10, "the denser case at 10 km/h")):
        p = g_surface(name, kmh, seed, out, tag)
        if p:
            print(f"wrote {p}")


if __name__ == "__main__":
    main()
