"""Two-way streets with oncoming traffic: the ego among other road users (issue 27; run by hand).

Fields from the street generator (``generate --network street``, sumo_acodwa/scenario/street.py)
over a grid of lanes each way (1, 2) x straight / curved x oncoming flow (0, 150, 350, 700 veh/h)
x obstacle mix (:data:`MIXES`), 150 veh/h following traffic on two lanes each way, one fresh seed per
field (``--seeds-from``). Every planner (``--planners``) runs every field in its own process
(``python -m sumo_acodwa run ... -- --fcd-output fcd.xml.gz --fcd-output.acceleration true``),
and each run is judged by exact geometry against SUMO's FCD output
(:func:`sumo_acodwa.metrics.interaction.judge`): contacts with moving and static vehicles, cones and
polygons; head-on standoffs; oncoming vehicles braking at their limit near the ego; wrong-way
metres (in all, and beyond 10 m before and after the bottlenecks that block every own lane);
seconds in an oncoming lane; junction entries from a lane without a connection to the edge entered. Per field, whether a polite pass exists
(:func:`~sumo_acodwa.metrics.interaction.polite_pass`: a gap in the oncoming lane next to the
ego's long enough at every bottleneck that needs it, within the scenario's end time), judged on
SUMO's own run of the field without the ego (:func:`free_flow_fcd`, the same ``--seed`` as the
runs): a run that ends early shows no traffic after its end, and an ego that holds traffic up
would make its own gaps.

``--real`` adds the real-network routes with traffic (the scenarios/real_* with an ego) as extra rows (no polite
pass: "n/a"). ``--base-rev REV`` also runs REV's code (``git archive`` into a temporary folder,
run with ``--python``, default this interpreter) on the same files, rows marked ``code=REV``.

    python benchmarks/traffic.py --fields 200 --jobs 2 --planners aco-dwa,dwa --out DIR [--real] [--set KEY=VALUE]
    python -m sumo_acodwa run scenarios/street_one_lane_parked/street_one_lane_parked.sumocfg --out R \
        -- --fcd-output fcd.xml.gz --fcd-output.acceleration true
    python benchmarks/traffic.py --judge R        # one run's measures as JSON

Writes ``DIR/rows.jsonl`` as runs end, each run's ``interaction.csv`` beside its steps.csv,
``DIR/runs.csv`` (one row per run) and ``DIR/table.md`` (one line per lanes each way x flow x
planner x code); ``--report`` rebuilds the last two from rows.jsonl.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tarfile
import tempfile
import time
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))   # runlib beside this file

ROOT = Path(__file__).resolve().parents[1]
LANES = (1, 2)
SHAPES = (False, True)          # curved?
FLOWS = (0.0, 150.0, 350.0, 700.0)
MIXES = ("parked,stopped,van,cones", "parked", "van,stopped", "parked,cones")
FOLLOWING_VPH = 150.0           # behind the ego, on two lanes each way
SUMO_OUT = ("--", "--fcd-output", "fcd.xml.gz", "--fcd-output.acceleration", "true")
#: ``--set KEY=VALUE`` pairs given to every run (from the benchmark's own ``--set``)
RUN_SETS: list[str] = []
COLUMNS = ["field", "lanes", "curved", "flow_vph", "mix", "seed", "bottlenecks", "needs_oncoming", "polite_pass",
           "planner", "code", "status", "exit", "end_reason", "reached", "steps", "sim_time_s", "contacts_moving",
           "contacts_static", "summary_collision", "standoffs", "max_standoff_s", "standoff_s", "min_standoff_gap_m",
           "hard_brakers", "hard_brakers_oncoming", "wrong_way_m", "wrong_way_excess_m", "unconnected_entries", "in_oncoming_s", "max_intrusion_m",
           "min_gap_moving_m", "min_clearance_m", "wall_s", "message", "scenario", "run_dir"]


def field_spec(k: int, seeds_from: int) -> dict:
    """Field k: lanes, shape and flow cycle fastest (16 combinations), the obstacle mix over each 16."""
    lanes = LANES[k % 2]
    curved = SHAPES[(k // 2) % 2]
    flow = FLOWS[(k // 4) % 4]
    return {"field": k, "lanes": lanes, "curved": curved, "flow_vph": flow, "mix": MIXES[(k // 16) % len(MIXES)],
            "seed": seeds_from + k, "following_vph": FOLLOWING_VPH if lanes == 2 else 0.0}


# ----------------------------------------------------------------------------- judging one run


def judge_run(scenario: Path, run_dir: Path) -> dict:
    """The interaction measures of one finished run."""
    import sumolib

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.scenario.files import read_scenario
    scn = read_scenario(scenario)
    fcd = ia.read_fcd(run_dir / "fcd.xml.gz", scn.step_length_s)
    ego = ia.read_ego(run_dir / "steps.csv", scn.step_length_s)
    net = sumolib.net.readNet(str(scn.net))
    pad = 50.0
    bbox = (float(ego.x.min()) - pad, float(ego.y.min()) - pad, float(ego.x.max()) + pad, float(ego.y.max()) + pad) \
        if ego.x.size else None
    ref, allowed = None, None
    sj = list(scenario.parent.glob("*.street.json"))
    if sj:   # a street: the ego's kerb lane and the bottlenecks that block all its own lanes
        import numpy as np
        street = json.loads(sj[0].read_text())
        ref = np.array([p[:2] for p in net.getLane(f"{street['ego_edge']}_0").getShape()])
        allowed = [(b["from_m"], b["to_m"]) for b in street["bottlenecks"] if b["needs_oncoming"]]
    return ia.judge(fcd, ego, ia.read_vtypes(list(scn.routes)), ia.lanes_from_net(net, bbox),
                    ia.read_statics(list(scn.additionals)), step_length_s=scn.step_length_s, ref_line=ref,
                    allowed=allowed)


def free_flow_fcd(cfg: Path, seed: int, out: Path) -> Path:
    """SUMO alone on the field without the ego (its ``<vehicle id="ego">`` left out of the route file),
    the same ``--seed``, to the scenario's end: the oncoming flow as it runs when nobody disturbs it.
    The departures are the runs' too (checked on four fields' 40 oncoming vehicles: the same vehicles,
    on the same lanes, at the same times but two 0.1 s later or earlier), and so are the speed factors:
    the generator gives the ego its own (``speedFactor="1"``), and SUMO draws the others' in the same
    order with the ego as without (tests/test_street.py)."""
    import re

    import sumolib
    rou = next(cfg.parent.glob("*.rou.xml"))
    text = re.sub(r'\s*<vehicle id="ego".*?</vehicle>', "", rou.read_text(encoding="utf-8"), count=1, flags=re.S)
    out.mkdir(parents=True, exist_ok=True)
    (out / "no_ego.rou.xml").write_text(text, encoding="utf-8")
    fcd = out / "fcd.xml.gz"
    r = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(cfg), "-r", str(out / "no_ego.rou.xml"),
                        "--seed", str(seed), "--fcd-output", str(fcd), "--no-step-log", "true", "--no-warnings", "true"],
                       capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError(f"free-flow SUMO run failed: {r.stderr.strip()[-300:]}")
    return fcd


def street_polite_pass(fcd, street: dict, net, scenario_dir: Path | None = None) -> tuple[bool, list[dict]]:
    """Polite pass on a generated street (:func:`~sumo_acodwa.metrics.interaction.polite_pass`): the oncoming
    vehicles in the lane next to the centre line (``back_<lanes-1>``; they keep their lanes) along their FCD
    rows there (SUMO's drivers dawdle: at their highest speed from their first row, a car was put 3 s
    early at the end of the street on field 88028), with their vType's decel and minGap; the ego's length, width and accel
    from its vType; each bottleneck's free width (:func:`free_widths`) from ``scenario_dir``'s files."""
    import xml.etree.ElementTree as ET

    import numpy as np

    from sumo_acodwa.metrics import interaction as ia
    inner = f"{street['oncoming_edge']}_{street['lanes'] - 1}"
    L = float(net.getLane(inner).getLength())
    rows: dict[str, list[tuple[float, float, float]]] = defaultdict(list)
    vtype: dict[str, str] = {}
    for t, vid, lane, pos, sp, vt in zip(fcd.t, fcd.vid, fcd.lane, fcd.pos, fcd.speed, fcd.vtype):
        if lane == inner:
            rows[vid].append((float(t), L - float(pos), float(sp)))
            vtype.setdefault(vid, str(vt))
    types: dict[str, dict[str, str]] = {}
    if scenario_dir is not None:
        for rou in scenario_dir.glob("*.rou.xml"):
            types |= {el.get("id", ""): el.attrib for el in ET.parse(str(rou)).getroot().iter("vType")}

    def num(vt: str, key: str, default: float) -> float:
        return float(types.get(vt, {}).get(key, default))
    onc = []
    for vid, r in rows.items():
        a = np.array(r)
        vt = vtype[vid]
        onc.append(ia.Oncoming(float(a[0, 0]), float(a[0, 1]), float(a[:, 2].max()), num(vt, "length", 4.5),
                               num(vt, "decel", 4.5), num(vt, "minGap", 2.5), (a[:, 0], a[:, 1], a[:, 2])))
    widths = free_widths(scenario_dir, street, net) if scenario_dir is not None else {}
    need = [ia.Bottleneck(b["from_m"], b["to_m"], widths.get(k, math.inf))
            for k, b in enumerate(street["bottlenecks"]) if b["needs_oncoming"]]
    from sumo_acodwa.scenario.street import DEPART_POS_M
    ego = "ego_type"
    return ia.polite_pass(onc, need, DEPART_POS_M, float(street["end_s"]), ego_length_m=num(ego, "length", 4.5),
                          ego_width_m=num(ego, "width", 1.8), ego_accel_mps2=num(ego, "accel", 2.6))


def free_widths(scenario_dir: Path, street: dict, net) -> dict[int, float]:
    """Per bottleneck (index in ``street["bottlenecks"]``) the least free width [m] of the road beside its
    obstacles: from the edge of the obstacle that reaches farthest towards the centre line to the far edge
    of the oncoming lane next to it. Stopped vehicles from the route file (``<stop>`` on the ego's edge,
    ``departPosLat`` and their vType's width), cones from the additional file (their distance from the
    ego's inner lane's centreline)."""
    import xml.etree.ElementTree as ET

    import numpy as np

    from sumo_acodwa.metrics import interaction as ia
    W = float(street["lane_width_m"])
    lanes = int(street["lanes"])
    edge = street["ego_edge"]
    spans: list[tuple[float, float, float]] = []       # (from, to, depth right of the centre line of its left edge)
    for rou in scenario_dir.glob("*.rou.xml"):
        root = ET.parse(str(rou)).getroot()
        widths = {el.get("id", ""): float(el.get("width", "1.8")) for el in root.iter("vType")}
        for veh in root.iter("vehicle"):
            stop = veh.find("stop")
            if stop is None or not stop.get("lane", "").startswith(f"{edge}_"):
                continue
            i = int(stop.get("lane", "").rsplit("_", 1)[1])
            lat = float(veh.get("departPosLat", "0"))
            d = (lanes - 1 - i + 0.5) * W - lat - 0.5 * widths.get(veh.get("type", ""), 1.8)
            spans.append((float(stop.get("startPos", "0")), float(stop.get("endPos", "0")), d))
    ref = np.array([p[:2] for p in net.getLane(f"{edge}_{lanes - 1}").getShape()])
    for add in scenario_dir.glob("*.add.xml"):
        for poi in ET.parse(str(add)).getroot().iter("poi"):
            x, y, r = float(poi.get("x", "0")), float(poi.get("y", "0")), 0.5 * float(poi.get("width", "0.6"))
            s = float(ia.along(ref, np.array([x]), np.array([y]))[0])
            k = min(max(int(np.searchsorted(np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(ref, axis=0).T))]), s))
                        - 1, 0), len(ref) - 2)
            t = ref[k + 1] - ref[k]
            left = float(t[0] * (y - ref[k][1]) - t[1] * (x - ref[k][0])) / max(float(np.hypot(*t)), 1e-9)
            spans.append((s - r, s + r, 0.5 * W - left - r))
    out = {}
    for k, b in enumerate(street["bottlenecks"]):
        d = [dd for a, z, dd in spans if z >= b["from_m"] - 0.5 and a <= b["to_m"] + 0.5]
        if d:
            out[k] = W + min(d)
    return out


def run_and_judge(cfg: Path, out: Path, planner: str, seed: int, limit_s: float, python: str | None,
                  code_dir: Path | None) -> dict:
    from runlib import run_cli
    env = None
    if code_dir is not None:
        env = {**os.environ, "PYTHONPATH": str(code_dir)}
    row, s = run_cli(cfg, out, planner, seed, limit_s, ("--no-plot", "--force", *RUN_SETS, *SUMO_OUT), env=env,
                     cwd=str(code_dir) if code_dir else None, python=python)
    row["run_dir"] = str(out)
    if s is None:
        return row
    row.update(end_reason=s["end_reason"], reached=int(s["end_reason"] == "goal"), steps=int(s["steps"]),
               sim_time_s=float(s["sim_time_s"] or "nan"), summary_collision=int(s["collision"] == "1"),
               min_clearance_m=float(s["min_clearance_m"] or "nan"))
    try:
        j = judge_run(cfg, out)
    except Exception as exc:  # noqa: BLE001 - recorded, the benchmark goes on
        row.update(status="unjudged", message=f"{type(exc).__name__}: {exc}"[:300])
        return row
    for k in ("contacts_moving", "contacts_static", "hard_brakers", "hard_brakers_oncoming", "unconnected_entries"):
        j[k] = ";".join(j[k])
    row.update(j)
    with open(out / "interaction.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, list(j))
        w.writeheader()
        w.writerow(j)
    return row


# ----------------------------------------------------------------------------- fields


def run_field(spec: dict, root: Path, planners: list[str], codes: list[tuple[str, str | None, Path | None]],
              limit_s: float) -> list[dict]:
    from sumo_acodwa.scenario.street import generate_street
    d = root / f"f{spec['field']:04d}_s{spec['seed']}"
    base = {k: spec[k] for k in ("field", "lanes", "curved", "flow_vph", "mix", "seed")}
    try:
        cfg = generate_street(spec["seed"], d / "scenario", spec["lanes"], spec["curved"], spec["flow_vph"],
                              spec["following_vph"], tuple(spec["mix"].split(",")))
    except Exception as exc:  # noqa: BLE001 - recorded, the benchmark goes on
        return _write([{**base, "planner": p, "code": c, "status": "no-field", "message": str(exc)[:300]}
                       for p in planners for c, _, _ in codes], root)
    street = json.loads(next(cfg.parent.glob("*.street.json")).read_text())
    base.update(scenario=str(cfg), bottlenecks=len(street["bottlenecks"]),
                needs_oncoming=sum(b["needs_oncoming"] for b in street["bottlenecks"]))
    try:
        base["polite_pass"] = int(field_polite_pass(cfg, spec["seed"], street, d / "free_flow"))
    except Exception as exc:  # noqa: BLE001 - recorded, the runs go on
        base.update(polite_pass="", message=f"polite pass: {type(exc).__name__}: {exc}"[:300])
    rows = []
    for code, python, code_dir in codes:
        for p in planners:
            row = {**base, "planner": p, "code": code,
                   **run_and_judge(cfg, d / f"run-{p}-{code}", p, spec["seed"], limit_s, python, code_dir)}
            rows.append(row)
            _print(row)
    return _write(rows, root)


def field_polite_pass(cfg: Path, seed: int, street: dict, out: Path) -> bool:
    """Whether a polite pass exists on the field (:func:`street_polite_pass` on :func:`free_flow_fcd`);
    the bottlenecks' verdicts in ``out/polite_pass.json``."""
    import sumolib

    from sumo_acodwa.metrics import interaction as ia
    from sumo_acodwa.scenario.files import read_scenario
    scn = read_scenario(cfg)
    fcd = ia.read_fcd(free_flow_fcd(cfg, seed, out), scn.step_length_s)
    ok, detail = street_polite_pass(fcd, street, sumolib.net.readNet(str(scn.net)), cfg.parent)
    (out / "polite_pass.json").write_text(json.dumps({"polite_pass": ok, "bottlenecks": detail}, indent=1))
    return ok


def judge_folder(run_dir: Path) -> dict:
    """:func:`judge_run` on a run folder; its scenario from the first line of its config.toml; on a street,
    with the field's polite pass (SUMO without the ego, the run's seed, in ``run_dir/free_flow``)."""
    import re
    head = (run_dir / "config.toml").read_text(encoding="utf-8").splitlines()[:2]
    cfg = Path(head[0].removeprefix("# sumo_acodwa run of ").strip())
    m = re.search(r"seed (\d+)", head[1])
    out = judge_run(cfg, run_dir)
    sj = list(cfg.parent.glob("*.street.json"))
    if sj and m:
        out["polite_pass"] = field_polite_pass(cfg, int(m.group(1)), json.loads(sj[0].read_text()),
                                               run_dir / "free_flow")
        out["pass_detail"] = json.loads((run_dir / "free_flow" / "polite_pass.json").read_text())["bottlenecks"]
    return out


def rejudge(row: dict) -> dict:
    """A row of rows.jsonl with its run judged again from the outputs on disk."""
    if row.get("status") not in ("ran", "unjudged") or not row.get("run_dir"):
        return row
    out = Path(row["run_dir"])
    cfg = Path(row["scenario"])
    sj = list(cfg.parent.glob("*.street.json"))
    try:
        j = judge_run(cfg, out)
        if sj:
            j["polite_pass"] = int(field_polite_pass(cfg, int(row["seed"]), json.loads(sj[0].read_text()),
                                                     out.parent / "free_flow"))
    except Exception as exc:  # noqa: BLE001
        return {**row, "status": "unjudged", "message": f"{type(exc).__name__}: {exc}"[:300]}
    for k in ("contacts_moving", "contacts_static", "hard_brakers", "hard_brakers_oncoming", "unconnected_entries"):
        j[k] = ";".join(j[k])
    return {**row, **j, "status": "ran"}


def run_real(name: str, root: Path, planners: list[str], codes, limit_s: float) -> list[dict]:
    cfg = ROOT / "scenarios" / name / f"{name}.sumocfg"
    rows = []
    for code, python, code_dir in codes:
        for p in planners:
            row = {"field": name, "lanes": "real", "curved": "", "flow_vph": "real", "mix": "", "seed": 42,
                   "polite_pass": "n/a", "planner": p, "code": code, "scenario": str(cfg),
                   **run_and_judge(cfg, root / name / f"run-{p}-{code}", p, 42, limit_s, python, code_dir)}
            rows.append(row)
            _print(row)
    return _write(rows, root)


def _print(r: dict) -> None:
    what = "real network" if r["lanes"] == "real" else \
        f"{r['lanes']}x{r['lanes']} {'curved' if r.get('curved') is True else 'straight'} {r.get('flow_vph')!s:>5s}"
    print(f"  {str(r['field']):>17s} {what:19s} {r['planner']:7s} {r['code']:8s} {r.get('status')}/{r.get('end_reason', '')} "
          f"contacts {r.get('contacts_moving', '')}|{r.get('contacts_static', '')} standoffs {r.get('standoffs', '')} "
          f"wrong-way {r.get('wrong_way_m', float('nan')):.0f} m {r.get('wall_s', '')} s", flush=True)


def _write(rows: list[dict], root: Path) -> list[dict]:
    with open(root / "rows.jsonl", "a", encoding="utf-8") as fh:
        for r in rows:
            fh.write(json.dumps(r, default=str) + "\n")
    return rows


def base_checkout(rev: str, root: Path) -> Path:
    """REV's tree (``git archive``, no worktree) in ``root/code-REV``."""
    d = root / f"code-{rev.replace('/', '_')}"
    if (d / "sumo_acodwa").is_dir():
        return d
    d.mkdir(parents=True, exist_ok=True)
    tar = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", rev], capture_output=True, check=False)
    if tar.returncode != 0:
        raise SystemExit(f"error: --base-rev {rev}: {tar.stderr.decode().strip()}")
    with tempfile.TemporaryFile() as fh:
        fh.write(tar.stdout)
        fh.seek(0)
        with tarfile.open(fileobj=fh) as tf:
            tf.extractall(d, filter="data")
    return d


# ----------------------------------------------------------------------------- report


def _num(r: dict, k: str) -> float:
    try:
        return float(r.get(k))
    except (TypeError, ValueError):
        return math.nan


def _n(r: dict, k: str) -> int:
    v = r.get(k)
    if isinstance(v, str):
        return len([x for x in v.split(";") if x])
    return int(v or 0)


def table(rows: list[dict]) -> str:
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[(str(r["lanes"]), str(r["flow_vph"]), r["planner"], r["code"])].append(r)
    head = ("| lanes each way | oncoming veh/h | planner | code | runs | reached | polite pass: reached | no polite "
            "pass: reached / stuck / other | contacts moving / static | standoffs (runs) | max standoff s | "
            "hard brakers (oncoming) | wrong-way m median / max | beyond blocked stretches +-10 m: median / max | "
            "in oncoming lane s median / max | unconnected junction entries | end reasons |")
    lines = [head, "|" + "---|" * 17]

    def key(kv):
        lanes, flow, pl, code = kv[0]
        return (lanes, float(flow) if flow.replace(".", "").isdigit() else 1e9, pl, code)
    for (lanes, flow, pl, code), rs in sorted(groups.items(), key=key):
        ran = [r for r in rs if r.get("status") == "ran"]
        reached = sum(r.get("end_reason") == "goal" for r in ran)
        pol = [r for r in ran if str(r.get("polite_pass")) == "1"]
        imp = [r for r in ran if str(r.get("polite_pass")) == "0"]
        ww = sorted(v for r in ran if not math.isnan(v := _num(r, "wrong_way_m")))
        io = sorted(v for r in ran if not math.isnan(v := _num(r, "in_oncoming_s")))
        wx = sorted(v for r in ran if not math.isnan(v := _num(r, "wrong_way_excess_m")))
        so = [v for r in ran if not math.isnan(v := _num(r, "max_standoff_s"))]
        med = lambda v: f"{v[len(v) // 2]:.0f} / {v[-1]:.0f}" if v else "-"  # noqa: E731
        reasons = defaultdict(int)
        for r in rs:
            reasons[r.get("end_reason") or r.get("status")] += 1
        lines.append(
            f"| {lanes} | {flow} | {pl} | {code} | {len(rs)} | {reached}/{len(ran)} | "
            f"{sum(r.get('end_reason') == 'goal' for r in pol)}/{len(pol)} | "
            f"{sum(r.get('end_reason') == 'goal' for r in imp)} / {sum(r.get('end_reason') == 'stuck' for r in imp)} / "
            f"{sum(r.get('end_reason') not in ('goal', 'stuck') for r in imp)} | "
            f"{sum(_n(r, 'contacts_moving') for r in ran)} / {sum(_n(r, 'contacts_static') for r in ran)} | "
            f"{sum(_n(r, 'standoffs') for r in ran)} ({sum(_n(r, 'standoffs') > 0 for r in ran)}) | "
            f"{max(so, default=0.0):.1f} | "
            f"{sum(_n(r, 'hard_brakers') for r in ran)} ({sum(_n(r, 'hard_brakers_oncoming') for r in ran)}) | "
            f"{med(ww)} | {med(wx)} | {med(io)} | {sum(_n(r, 'unconnected_entries') for r in ran)} | {', '.join(f'{k} {v}' for k, v in sorted(reasons.items()))} |")
    return "\n".join(lines) + "\n"


def failures(rows: list[dict]) -> str:
    out = []
    for r in rows:
        bad = r.get("status") != "ran" or _n(r, "contacts_moving") or _n(r, "contacts_static") or _n(r, "standoffs") \
            or _n(r, "hard_brakers") or (str(r.get("polite_pass")) == "1" and r.get("end_reason") != "goal")
        if bad:
            what = "real network" if r["lanes"] == "real" else \
                f"{r['lanes']}x{r['lanes']}{' curved' if r.get('curved') is True else ''}, {r['flow_vph']} veh/h, " \
                f"mix {r.get('mix')}"
            out.append(f"- field {r['field']} ({what}, seed {r['seed']}, polite pass {r.get('polite_pass')}) {r['planner']} {r['code']}: {r.get('status')} {r.get('end_reason', '')}"
                       f"; contacts {r.get('contacts_moving', '')}|{r.get('contacts_static', '')}; standoffs "
                       f"{r.get('standoffs', '')} (max {r.get('max_standoff_s', '')} s); hard brakers "
                       f"{r.get('hard_brakers', '')} {r.get('message', '')}")
    return "\n".join(out) + ("\n" if out else "")


def report(rows: list[dict], root: Path, header: str) -> str:
    with open(root / "runs.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    text = header + "\n\n" + table(rows) + "\nRuns with a contact, a standoff, a hard braker, or not reached where a " \
        "polite pass exists:\n\n" + (failures(rows) or "none\n")
    (root / "table.md").write_text(text, encoding="utf-8")
    return text


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fields", type=int, default=200)
    ap.add_argument("--seeds-from", type=int, default=27000, help="seed of field 0 (field k: this + k)")
    ap.add_argument("--first", type=int, default=0, help="index of the first field")
    ap.add_argument("--only", help="comma-separated field indices instead of --first/--fields")
    ap.add_argument("--jobs", type=int, default=2, help="fields run at once (each run is its own process)")
    ap.add_argument("--planners", default="aco-dwa,dwa", help="comma-separated local planners")
    ap.add_argument("--real", action="store_true", help="also run scenarios/real_* (traffic on real networks)")
    ap.add_argument("--base-rev", help="also run this git revision's code on the same files (rows code=REV)")
    ap.add_argument("--python", help="interpreter for --base-rev's runs (default this one)")
    ap.add_argument("--limit-s", type=float, default=900.0, help="wall-time limit per run [s]")
    ap.add_argument("--out", help="fields, runs, runs.csv and table.md here (default: a temporary directory)")
    ap.add_argument("--report", action="store_true", help="only rebuild runs.csv and table.md from --out's rows.jsonl")
    ap.add_argument("--rejudge", action="store_true", help="with --report: judge every finished run's outputs again")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a parameter for every run, as run's --set (repeatable; e.g. traffic.gap_acceptance=true)")
    ap.add_argument("--judge", metavar="RUN_DIR", help="only judge one run folder (a run with SUMO's "
                    "--fcd-output fcd.xml.gz --fcd-output.acceleration true) and print the measures as JSON")
    a = ap.parse_args()
    from sumo_acodwa.cli import parse_sets
    from sumo_acodwa.config import Config
    from sumo_acodwa.errors import SumoAcodwaError
    try:
        Config().with_overrides(parse_sets(a.set))
    except SumoAcodwaError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    RUN_SETS[:] = [x for kv in a.set for x in ("--set", kv)]
    if a.judge:
        print(json.dumps(judge_folder(Path(a.judge)), indent=1, default=str))
        return
    planners = [p.strip() for p in a.planners.split(",") if p.strip()]
    root = (Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="traffic-"))).resolve()
    root.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    if a.report:
        with open(root / "rows.jsonl", encoding="utf-8") as fh:
            rows = [json.loads(ln) for ln in fh if ln.strip()]
        if a.rejudge:
            rows = [rejudge(r) for r in rows]
    else:
        codes: list[tuple[str, str | None, Path | None]] = [("head", None, None)]
        if a.base_rev:
            codes.append((a.base_rev, a.python, base_checkout(a.base_rev, root)))
        ks = [int(k) for k in a.only.split(",")] if a.only else list(range(a.first, a.first + a.fields))
        with ThreadPoolExecutor(a.jobs) as ex:
            per = list(ex.map(lambda k: run_field(field_spec(k, a.seeds_from), root, planners, codes, a.limit_s), ks))
            if a.real:
                # the real-network routes with an ego (real_berlin_mixed has none: a fleet study's street)
                names = sorted(p.name for p in (ROOT / "scenarios").iterdir() if p.name.startswith("real_")
                               and (p / f"{p.name}.sumocfg").exists()
                               and 'id="ego"' in (p / f"{p.name}.rou.xml").read_text())
                per += list(ex.map(lambda n: run_real(n, root, planners, codes, a.limit_s), names))
        rows = [r for rs in per for r in rs]
    fields = len({r["field"] for r in rows})
    header = (f"{fields} fields (two-way streets, lanes each way {'/'.join(map(str, LANES))}, straight/curved, "
              f"oncoming {'/'.join(f'{f:.0f}' for f in FLOWS)} veh/h, mixes {' | '.join(MIXES)}, {FOLLOWING_VPH:.0f} "
              f"veh/h following on two lanes), planners {', '.join(sorted({r['planner'] for r in rows}))}; "
              f"{time.perf_counter() - t0:.0f} s")
    print(report(rows, root, header))
    print(f"rows in {root / 'runs.csv'}")


if __name__ == "__main__":
    main()
