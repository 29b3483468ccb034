"""Batch studies: validation and expansion, summary.csv safety, statistics, and real SUMO batches
on the local and the Dask engine (equal rows), with interruption, worker kills, failures and resume."""

from __future__ import annotations

import csv
import io
import json
import math
import os
import signal
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sumo_acodwa.cli import main
from sumo_acodwa.errors import StudyError
from sumo_acodwa.study import results
from sumo_acodwa.study.child import TEST_HOOK_ENV
from sumo_acodwa.study.engines import LocalEngine
from sumo_acodwa.study.progress import Progress
from sumo_acodwa.study.report import report
from sumo_acodwa.study.runner import run_study
from sumo_acodwa.study.spec import load_study
from sumo_acodwa.study.stats import mean_ci, t_quantile, wilson

REPO = Path(__file__).resolve().parents[1]
SCEN = REPO / "scenarios"


def _rel(p: Path, base: Path) -> str:
    return Path(os.path.relpath(p, base)).as_posix()


def _is_run_of(p, token: str) -> bool:
    """`p` is a run process whose task names `token` (a run id or a study directory): a fresh
    interpreter names its task file on its command line; a forked run works in its task's directory."""
    return any(token in a for a in p.cmdline() if "task.json" in a) or \
        (token in p.cwd() and f"{os.sep}.work-" in p.cwd())


def _run_process(run_id: str, timeout_s: float):
    """The first descendant run process of `run_id`, once it exists (None on timeout)."""
    import psutil
    t_end = time.monotonic() + timeout_s
    while time.monotonic() < t_end:
        for p in psutil.Process().children(recursive=True):
            try:
                if _is_run_of(p, run_id):
                    return p
            except psutil.Error:
                pass
        time.sleep(0.05)
    return None


def write_study(tmp: Path, *, scenarios=("paper_3", "paper_4"), repeats=3, timeout_s=120, extra_planner="",
                name="t", extra_study="", overrides='"run.max_sim_time_s" = 20') -> Path:
    files = ", ".join(f'"{_rel(SCEN / s / (s + ".sumocfg"), tmp)}"' for s in scenarios)
    text = f"""
[study]
name = "{name}"
seed = 4
repeats = {repeats}
timeout_s = {timeout_s}
plot = false
scenarios = [{files}]
{extra_study}

[overrides]
{overrides}

[[planners]]
name = "aco-dwa"
local_planner = "aco-dwa"
global_planner = "astar"

[[planners]]
name = "dwa"
local_planner = "dwa"
weights = "default"
global_planner = "astar"
{extra_planner}
"""
    path = tmp / "study.toml"
    path.write_text(text, encoding="utf-8")
    return path


def rows_by_id(d: Path) -> dict[str, dict[str, str]]:
    return results.latest_rows(d / "summary.csv")


def non_timing(rows: dict[str, dict[str, str]]) -> dict[str, dict[str, str]]:
    return {k: {c: v for c, v in r.items() if c not in results.TIMING_COLUMNS} for k, r in rows.items()}


def run_parent(d: Path, run_id: str) -> int:
    """The process that started a run (its task's parent_pid): the fork server, a Dask worker or the batch."""
    return int(json.loads((d / "runs" / run_id / "task.json").read_text())["parent_pid"])


def startup_s(d: Path, run_ids: list[str]) -> list[float]:
    """Each run's start-up: from the engine starting it to its run_scenario [s] (its result.json)."""
    return [float(json.loads((d / "runs" / k / "result.json").read_text())["startup_s"]) for k in run_ids]


def result_stamps(d: Path) -> dict[str, tuple[float, str]]:
    """run_id -> (mtime, attempt) of every published result.json: changes iff a run was redone."""
    out = {}
    for p in (d / "runs").glob("*/result.json"):
        out[p.parent.name] = (p.stat().st_mtime, json.loads(p.read_text())["attempt"])
    return out


# --- validation and expansion (no SUMO) ----------------------------------------------------------

@pytest.mark.parametrize("edit, key", [
    (lambda s: s.replace('weights = "default"', 'wieghts = "default"'), "planners[1].wieghts: unknown key"),
    (lambda s: s.replace('weights = "default"', 'weights = "heavy"'), "planners[1].weights: 'heavy' is not one of"),
    (lambda s: s.replace('local_planner = "dwa"', 'local_planner = "rrt"'), "planners[1].local_planner"),
    (lambda s: s.replace('"run.max_sim_time_s" = 20', '"run.max_sim_tme_s" = 20'),
     "overrides.run.max_sim_tme_s: unknown parameter"),
    (lambda s: s.replace('"run.max_sim_time_s" = 20', '"run.max_sim_time_s" = -5'), "overrides.run.max_sim_time_s"),
    (lambda s: s.replace("paper_4.sumocfg", "paper_9.sumocfg"), "study.scenarios[1]: scenario file not found"),
    (lambda s: s.replace("repeats = 3", "repeats = 0"), "study.repeats: 0 is out of range"),
    (lambda s: s.replace("timeout_s = 120", "timeout_s = -1"), "study.timeout_s"),
    (lambda s: s.replace("[study]", "[study]\ncolour = 1"), "study.colour: unknown key"),
    (lambda s: s + "\n[extra]\nx = 1\n", "extra: unknown key"),
    (lambda s: s.replace('name = "dwa"', 'name = "aco-dwa"'), "planners[1].name: 'aco-dwa' is used"),
    (lambda s: s + '\noverrides = {"planner.local_planner" = "dwa"}\n', "planners[1].overrides.planner.local_planner"),
    (lambda s: s.replace('scenarios = [', 'scenarios = [{network = "corridor", density = "thick", seeds = [1]}, '),
     "study.scenarios[0].density: 'thick' is not one of"),
    (lambda s: s.replace('scenarios = [', 'scenarios = [{network = "corridor", densty = "dense"}, '),
     "study.scenarios[0].densty: unknown key"),
    (lambda s: s.replace("[[planners]]\nname = \"dwa\"", "[[planners]]\nname = \"dwa2\"\nlocal_planner = \"aco-dwa\"\n"
                         "global_planner = \"astar\"\n[[planners]]\nname = \"dwa\""),
     "planners[1]: runs the same set-up"),
])
def test_invalid_study_rejected_before_anything_runs(tmp_path, capsys, edit, key):
    path = write_study(tmp_path)
    path.write_text(edit(path.read_text()), encoding="utf-8")
    with pytest.raises(StudyError, match=None) as exc:
        load_study(path)
    assert key in str(exc.value)
    assert str(exc.value).startswith(str(path))
    out = tmp_path / "out"
    assert main(["batch", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0]
    assert not out.exists()


def test_bad_toml_and_missing_file(tmp_path):
    with pytest.raises(StudyError, match="study file not found"):
        load_study(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[study\nname=1", encoding="utf-8")
    with pytest.raises(StudyError, match="not valid TOML"):
        load_study(bad)


def test_expansion_seeds_and_stable_run_ids(tmp_path):
    path = write_study(tmp_path)
    st = load_study(path)
    assert len(st.runs) == 2 * 2 * 3
    assert sorted({r.seed for r in st.runs}) == [4000, 4001, 4002]
    ids = [r.run_id for r in st.runs]
    assert len(set(ids)) == 12 and all(len(i) == 12 for i in ids)
    assert [r.run_id for r in load_study(path).runs] == ids  # stable
    # Renaming a planner or swapping the planners' order keeps every run id; a new study seed changes them.
    text = path.read_text()
    path.write_text(text.replace('name = "dwa"', 'name = "classic"'), encoding="utf-8")
    assert sorted(r.run_id for r in load_study(path).runs) == sorted(ids)
    path.write_text(text.replace("seed = 4", "seed = 5"), encoding="utf-8")
    assert not set(r.run_id for r in load_study(path).runs) & set(ids)
    # A dwa run carries its whole set-up as overrides.
    path.write_text(text, encoding="utf-8")
    run = next(r for r in load_study(path).runs if r.planner.name == "dwa")
    assert dict(run.overrides) == {"run.max_sim_time_s": 20, "planner.local_planner": "dwa",
                                   "dwa.weights": "default", "planner.global_planner": "astar"}


def test_generate_specs_expand(tmp_path):
    path = write_study(tmp_path, repeats=2)
    path.write_text(path.read_text().replace(
        "scenarios = [", 'scenarios = [{network = "corridor", density = ["sparse", 3.5], seed_range = [1, 3]}, '),
        encoding="utf-8")
    st = load_study(path)
    gen = [s for s in st.scenarios if s.generated]
    assert [(s.density, s.layout_seed) for s in gen] == [("sparse", 1), ("sparse", 2), ("sparse", 3),
                                                         (3.5, 1), (3.5, 2), (3.5, 3)]
    assert len(st.runs) == (6 + 2) * 2 * 2


# --- summary.csv, statistics, progress (no SUMO) -------------------------------------------------

def test_summary_rows_whole_and_compacted(tmp_path):
    p = tmp_path / "summary.csv"
    for i, status in enumerate(["failed", "ok", "ok"]):
        results.append_row(p, {"run_id": "a" if i < 2 else "b", "status": status, "steps": i})
    with open(p, "a", encoding="utf-8") as fh:
        fh.write("c,ok,half a ro")  # a torn last line (never written by the module) is ignored
    latest = results.latest_rows(p)
    assert set(latest) == {"a", "b"} and latest["a"]["status"] == "ok" and latest["a"]["steps"] == "1"
    results.compact(p, ["b", "a"])
    lines = p.read_text().splitlines()
    assert lines[0].split(",")[:2] == ["run_id", "status"] and len(lines) == 3
    assert [ln.split(",")[0] for ln in lines[1:]] == ["b", "a"]


def test_t_and_wilson_known_values():
    assert t_quantile(0.975, 1) == pytest.approx(12.7062047, rel=1e-7)
    assert t_quantile(0.975, 4) == pytest.approx(2.7764451, rel=1e-7)
    assert t_quantile(0.975, 30) == pytest.approx(2.0422725, rel=1e-7)
    assert t_quantile(0.025, 9) == pytest.approx(-2.2621572, rel=1e-7)
    m, lo, hi, n = mean_ci([1.0, 2.0, 3.0, 4.0, 5.0])
    assert (m, n) == (3.0, 5) and hi - m == pytest.approx(2.7764451 * math.sqrt(2.5) / math.sqrt(5), rel=1e-7)
    assert math.isnan(mean_ci([2.0])[1])
    p, lo, hi = wilson(8, 10)
    assert (p, lo, hi) == pytest.approx((0.8, 0.4901625, 0.9433178), abs=1e-6)
    assert wilson(0, 5)[1] == 0.0 and wilson(5, 5)[2] == 1.0


def test_progress_bar_on_a_terminal_and_lines_otherwise():
    class Tty(io.StringIO):
        def isatty(self):
            return True
    tty, plain = Tty(), io.StringIO()
    for stream in (tty, plain):
        pr = Progress(4, stream)
        pr.start(skipped=1)
        pr.update("a", {"status": "ok", "summary": {"end_reason": "goal"}, "run_wall_s": 1.0})
        pr.update("b", {"status": "timeout", "error": "time limit"})
        pr.finish()
    assert "\r[##############--------------] 2/4 done, 0 failed, 1 timeout" in tty.getvalue()
    assert "ETA" in tty.getvalue()
    assert "\r" not in plain.getvalue() and "[2/4] b: timeout: time limit" in plain.getvalue()


def test_report_known_answer(tmp_path):
    """Synthetic summary: rates, t intervals and the paired comparison by hand."""
    rows = []
    for seed, (sa, sd, pa, pd_, ca, cd) in enumerate([(100, 125, 50, 52, 1.0, 0.8), (110, 110, 51, 51, 1.2, 1.0),
                                                      (90, 120, 49, 50, 0.9, 0.9)]):
        for name, lp, steps, path, clr in (("aco", "aco-dwa", sa, pa, ca), ("dwa", "dwa", sd, pd_, cd)):
            rows.append(dict(run_id=f"{name}{seed}", status="ok", scenario="x.sumocfg", scenario_name="x",
                             planner=name, local_planner=lp, global_planner="astar", weights="default",
                             seed=seed, reached_goal=1, collision=0, steps=steps, path_length_m=path,
                             min_clearance_m=clr, mean_compute_ms=5.0, sumo_collisions=0))
    rows.append(dict(rows[-1], run_id="dwa9", seed=9, reached_goal=0, steps=999))  # not reached: unpaired
    rows.append(dict(rows[-1], run_id="dwa10", seed=10, status="failed"))  # failed: not in the rates
    for r in rows:
        results.append_row(tmp_path / "summary.csv", r)
    out = report(tmp_path)
    with open(out / "report.csv", newline="") as fh:
        rep = {r["planner"]: r for r in csv.DictReader(fh)}
    assert float(rep["aco"]["steps_mean"]) == pytest.approx(100.0)
    assert float(rep["aco"]["steps_ci_hi"]) - 100.0 == pytest.approx(t_quantile(0.975, 2) * 10 / math.sqrt(3))
    assert float(rep["dwa"]["success_rate"]) == pytest.approx(0.75)
    assert (float(rep["dwa"]["success_rate_ci_lo"]), float(rep["dwa"]["success_rate_ci_hi"])) == pytest.approx(
        wilson(3, 4)[1:])
    assert rep["dwa"]["failed_runs"] == "1" and rep["dwa"]["steps_n"] == "3"
    with open(out / "comparison.csv", newline="") as fh:
        (cmp_,) = list(csv.DictReader(fh))
    fewer = [100 * 25 / 125, 0.0, 100 * 30 / 120]
    assert int(cmp_["pairs"]) == 3
    assert float(cmp_["fewer_steps_pct_mean"]) == pytest.approx(sum(fewer) / 3)
    assert float(cmp_["min_clearance_change_m_mean"]) == pytest.approx((0.2 + 0.2 + 0.0) / 3)
    md = (out / "report.md").read_text()
    assert "ACO-DWA against classic DWA" in md and "| x | - | aco | dwa | 3 |" in md
    for png in ("steps_vs_density.png", "success_vs_density.png"):
        assert (out / png).stat().st_size > 5000


# --- real SUMO batches ---------------------------------------------------------------------------

@pytest.mark.sumo
@pytest.mark.slow
def test_local_and_dask_give_the_same_rows_and_resume(tmp_path, monkeypatch):
    study = write_study(tmp_path)
    loc, dsk = tmp_path / "local", tmp_path / "dask"
    # Local: every run forked from the warmed-up server; Dask: every run a fresh interpreter.
    monkeypatch.setattr(LocalEngine, "warm_wait_s", 300.0)
    r1 = run_study(study, out=loc, engine="local", workers=2)
    assert r1.all_ok and len(r1.ran) == 12
    r2 = run_study(study, out=dsk, engine="dask", workers=2, fork=False)
    assert r2.all_ok and len(r2.ran) == 12
    forked_from = {run_parent(loc, k) for k in r1.ran}
    assert len(forked_from) == 1 and os.getpid() not in forked_from  # one fork server, not this process
    assert _no_run_processes_left(loc)
    assert len({run_parent(dsk, k) for k in r2.ran} & forked_from) == 0
    # A forked run enters run_scenario with everything imported: well before a fresh interpreter does.
    forked_s, fresh_s = startup_s(loc, r1.ran), startup_s(dsk, r2.ran)
    # medians: on a loaded 2-core machine one forked run of 12 took 0.39 s against fresh ones of 0.8-1.1 s
    assert min(forked_s) > 0 and statistics.median(forked_s) < 0.25 * statistics.median(fresh_s), (forked_s, fresh_s)
    a, b = rows_by_id(loc), rows_by_id(dsk)
    assert len(a) == 12 and non_timing(a) == non_timing(b)  # forked runs drive as fresh ones
    # Deterministic and sensible: every run reached the goal, seeds as the study says.
    assert {r["status"] for r in a.values()} == {"ok"}
    assert {r["seed"] for r in a.values()} == {"4000", "4001", "4002"}
    assert all(r["reached_goal"] == "1" and int(r["steps"]) > 50 for r in a.values())
    # Both files are in the study's order (compacted), so they are equal line by line apart from timing.
    assert [r["run_id"] for r in results.read_rows(loc / "summary.csv")] == [r.run_id for r in load_study(study).runs]
    assert (loc / "study.toml").read_text().count("[[runs]]") == 12

    # Resume: nothing is run again; a row lost from summary.csv comes back from its run directory.
    stamps = result_stamps(loc)
    lines = (loc / "summary.csv").read_text().splitlines(keepends=True)
    (loc / "summary.csv").write_text("".join(lines[:-2]))
    r3 = run_study(study, out=loc, engine="local", workers=2)
    assert r3.ran == [] and r3.skipped == 12 and r3.all_ok
    assert result_stamps(loc) == stamps and non_timing(rows_by_id(loc)) == non_timing(a)

    # The report of the real study.
    out = report(loc)
    with open(out / "report.csv", newline="") as fh:
        rep = list(csv.DictReader(fh))
    assert len(rep) == 4 and {r["success_rate"] for r in rep} == {"1.0"}
    assert (out / "report.md").is_file() and (out / "steps_vs_density.png").is_file()


@pytest.mark.sumo
@pytest.mark.slow
def test_raising_hanging_and_killed_runs_are_recorded_and_retried(tmp_path, monkeypatch):
    study = write_study(tmp_path, scenarios=("paper_3",), repeats=2, timeout_s=12)
    runs = load_study(study).runs
    raiser, hanger, killed, normal = (r.run_id for r in runs)
    monkeypatch.setenv(TEST_HOOK_ENV, f"{raiser}:raise,{hanger}:hang,{killed}:sleep=60")
    d = tmp_path / "out"

    def kill_worker():  # SIGKILL the run process of `killed` once it is running
        p = _run_process(killed, timeout_s=30)
        if p is not None:
            time.sleep(0.5)
            p.send_signal(signal.SIGKILL)
    t = threading.Thread(target=kill_worker)
    t.start()
    t0 = time.monotonic()
    monkeypatch.setattr(LocalEngine, "warm_wait_s", 300.0)  # every run forked from the warmed-up server
    res = run_study(study, out=d, engine="local", workers=2)
    t.join()
    assert os.getpid() not in {run_parent(d, r.run_id) for r in runs}
    rows = rows_by_id(d)
    assert {k: r["status"] for k, r in rows.items()} == {raiser: "failed", hanger: "timeout", killed: "failed",
                                                         normal: "ok"}
    assert "RuntimeError: test hook" in rows[raiser]["error"]
    assert "time limit of 12 s" in rows[hanger]["error"]
    assert "SIGKILL" in rows[killed]["error"]
    assert rows[normal]["reached_goal"] == "1"
    assert res.counts == {"ok": 1, "failed": 2, "timeout": 1} and not res.all_ok
    assert time.monotonic() - t0 < 40
    assert (d / "runs" / raiser / "error.txt").is_file()  # the traceback is kept

    # Without --retry-failed nothing runs; with it, exactly the three bad runs (the hook gone).
    monkeypatch.delenv(TEST_HOOK_ENV)
    stamp = result_stamps(d)[normal]
    assert run_study(study, out=d, engine="local", workers=2).ran == []
    res = run_study(study, out=d, engine="local", workers=2, retry_failed=True)
    assert sorted(res.ran) == sorted([raiser, hanger, killed]) and res.all_ok
    assert result_stamps(d)[normal] == stamp
    assert len(results.read_rows(d / "summary.csv")) == 4


def _victim_study(tmp_path: Path, monkeypatch, sleep_s: float) -> tuple[Path, list[str], str]:
    """A 4-run study whose second run (the victim) sleeps ``sleep_s`` first: the study, its run ids, the victim."""
    study = write_study(tmp_path, scenarios=("paper_3",), repeats=2)
    ids = [r.run_id for r in load_study(study).runs]
    monkeypatch.setenv(TEST_HOOK_ENV, f"{ids[1]}:sleep={sleep_s:g}")
    return study, ids, ids[1]


@pytest.mark.sumo
@pytest.mark.slow
def test_a_dead_fork_server_fails_only_its_running_run_and_the_rest_start_fresh(tmp_path, monkeypatch):
    study, ids, victim = _victim_study(tmp_path, monkeypatch, sleep_s=60)
    monkeypatch.setattr(LocalEngine, "warm_wait_s", 300.0)
    d = tmp_path / "out"
    server: list[int] = []

    def kill_server():  # SIGKILL the fork server while the victim's run sleeps
        p = _run_process(victim, timeout_s=60)
        if p is not None and p.ppid() != os.getpid():  # (a fresh interpreter's parent is this process)
            time.sleep(0.5)
            server.append(p.ppid())
            os.kill(p.ppid(), signal.SIGKILL)
    t = threading.Thread(target=kill_server)
    t.start()
    t0 = time.monotonic()
    res = run_study(study, out=d, engine="local", workers=1)
    t.join()
    assert server and server[0] != os.getpid()
    assert res.counts == {"ok": 3, "failed": 1, "timeout": 0}
    rows = rows_by_id(d)
    assert {k: r["status"] for k, r in rows.items()} == {ids[0]: "ok", victim: "failed", ids[2]: "ok", ids[3]: "ok"}
    assert "exited with code 70 without a result" in rows[victim]["error"]  # it ended with its server
    assert time.monotonic() - t0 < 40  # not the victim's 60 s sleep
    assert run_parent(d, ids[0]) == server[0]
    assert run_parent(d, ids[2]) == run_parent(d, ids[3]) == os.getpid()  # fresh interpreters from here on
    assert all(rows[k]["reached_goal"] == "1" for k in (ids[0], ids[2], ids[3]))
    assert _no_run_processes_left(d)


@pytest.mark.sumo
def test_a_fork_server_that_does_not_warm_up_in_time_is_stopped_and_runs_start_fresh(tmp_path, monkeypatch,
                                                                                      caplog):
    from sumo_acodwa.study.engines import ForkServer
    study = write_study(tmp_path, scenarios=("paper_3",), repeats=1)
    monkeypatch.setattr(ForkServer, "READY_TIMEOUT_S", 0.0)
    d = tmp_path / "out"
    with caplog.at_level("WARNING", logger="sumo_acodwa.study.engines"):
        res = run_study(study, out=d, engine="local", workers=1)
    assert res.all_ok and len(res.ran) == 2
    assert {run_parent(d, k) for k in res.ran} == {os.getpid()}
    told = [r.getMessage() for r in caplog.records if "fork server" in r.getMessage()]
    assert len(told) == 1 and "did not warm up within 0 s" in told[0], told
    assert _no_run_processes_left(d)


@pytest.mark.sumo
def test_a_stuck_fork_server_is_stopped_and_forks_nothing(tmp_path, monkeypatch):
    from sumo_acodwa.study.engines import ForkServer
    monkeypatch.setattr(ForkServer, "FORK_TIMEOUT_S", 1.0)
    server = ForkServer([], tmp_path / "forkserver.log")   # no warm-up runs: the imports only
    try:
        assert server.usable(wait_s=120) and server.pid != os.getpid()
        os.kill(server.pid, signal.SIGSTOP)
        t0 = time.monotonic()
        assert server.spawn(tmp_path / "task.json", tmp_path / "child.log", tmp_path) is None
        assert time.monotonic() - t0 < 10   # the fork timeout, not for good
        assert not server.alive and not server.usable()
    finally:
        server.close()
    assert not (tmp_path / "child.log").exists()   # no run was forked


def _default_sigint() -> None:
    # pytest-xdist workers ignore SIGINT, and an ignored SIGINT is inherited (Python then keeps
    # it ignored): give the batch the disposition it has under a terminal
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _batch(study: Path, d: Path, env: dict[str, str]) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "sumo_acodwa", "batch", str(study), "--out", str(d),
                             "--workers", "2"], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_default_sigint)


def _wait_rows(d: Path, n: int, proc: subprocess.Popen, limit_s: float = 60) -> int:
    t0 = time.monotonic()
    while time.monotonic() - t0 < limit_s:
        k = len(results.read_rows(d / "summary.csv"))
        if k >= n:
            return k
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError("no progress")


def _no_run_processes_left(d: Path) -> bool:
    """Neither a run of the study in `d` nor its fork server is alive (within 5 s)."""
    import psutil
    for _ in range(50):
        alive = []
        for p in psutil.process_iter(["cmdline"]):
            try:
                cmd = p.info["cmdline"] or []
                server = any("sumo_acodwa.study.forkserver" in a for a in cmd) and Path(p.cwd()) == d.resolve()
                if (server or _is_run_of(p, str(d))) and p.status() != psutil.STATUS_ZOMBIE:
                    alive.append(p)
            except psutil.Error:
                pass
        if not alive:
            return True
        time.sleep(0.1)
    return False


@pytest.mark.sumo
@pytest.mark.slow
def test_sigint_and_sigkill_of_the_batch_lose_no_finished_run(tmp_path):
    study = write_study(tmp_path, scenarios=("paper_3",), repeats=3)
    ids = [r.run_id for r in load_study(study).runs]
    d = tmp_path / "out"
    # The last runs sleep a little so that the batch is surely busy when it is interrupted.
    env = dict(os.environ, **{TEST_HOOK_ENV: ",".join(f"{i}:sleep=3" for i in ids[2:])})

    # 1. SIGINT (Ctrl-C) once one run is in summary.csv.
    p = _batch(study, d, env)
    _wait_rows(d, 1, p)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130, err
    assert "resume" in err
    assert _no_run_processes_left(d)
    done1 = rows_by_id(d)
    assert 1 <= len(done1) < 6 and {r["status"] for r in done1.values()} == {"ok"}
    stamps1 = result_stamps(d)
    assert set(done1) <= set(stamps1)

    # 2. Resume, then SIGKILL the batch once one more run is recorded.
    p = _batch(study, d, env)
    _wait_rows(d, len(done1) + 1, p)
    p.kill()
    p.communicate(timeout=30)
    assert _no_run_processes_left(d)  # its runs stopped with it
    done2 = rows_by_id(d)
    assert set(done1) < set(done2)
    stamps2 = result_stamps(d)
    assert all(stamps2[k] == stamps1[k] for k in done1)  # nothing done twice

    # 3. Resume to the end: only the rest run.
    res = run_study(study, out=d, engine="local", workers=2)
    assert res.all_ok
    # Runs that finished after their row could be written come back from their run dirs, unrun.
    assert set(res.ran) == set(ids) - set(stamps2)
    stamps3 = result_stamps(d)
    assert all(stamps3[k] == stamps2[k] for k in stamps2 if k in done2)
    assert [r["run_id"] for r in results.read_rows(d / "summary.csv")] == ids


@pytest.mark.sumo
@pytest.mark.slow
def test_sigkill_of_a_dask_worker_loses_nothing(tmp_path, monkeypatch):
    """Dask reschedules the lost worker's task; the run's orphaned process exits with its worker."""
    import psutil
    study, ids, victim = _victim_study(tmp_path, monkeypatch, sleep_s=3)
    killed: list[int] = []

    def kill_worker():
        p = _run_process(victim, timeout_s=60)
        if p is not None:
            try:
                worker = p.parent()
                while any("sumo_acodwa.study.forkserver" in a for a in worker.cmdline()):
                    worker = worker.parent()  # a forked run: its server's parent is the worker
                worker.send_signal(signal.SIGKILL)
                killed.append(worker.pid)
            except psutil.Error:
                pass
    t = threading.Thread(target=kill_worker)
    t.start()
    res = run_study(study, out=tmp_path / "out", engine="dask", workers=2)
    t.join()
    assert killed, "the victim's worker was never seen"
    assert res.all_ok and sorted(res.ran) == sorted(ids)
    assert [r["run_id"] for r in results.read_rows(tmp_path / "out" / "summary.csv")] == ids
    assert _no_run_processes_left(tmp_path / "out")


@pytest.mark.sumo
@pytest.mark.slow
def test_generated_scenarios_and_density_report(tmp_path, monkeypatch):
    """Generate specs go through scenario.generate once, before any run (a stand-in generator here)."""
    import types
    calls = []

    def fake_generate(network, density, seed, out_dir, allow_blocked=False):
        calls.append((network, density, seed))
        src = SCEN / "paper_3"
        cfg = Path(out_dir) / f"fake_{density}_{seed}.sumocfg"
        text = (src / "paper_3.sumocfg").read_text()
        for name in ("../../networks/plaza/plaza.net.xml", "paper_3.rou.xml", "paper_3.add.xml"):
            text = text.replace(f'"{name}"', f'"{(src / name).resolve()}"')
        cfg.write_text(text)
        return cfg
    monkeypatch.setitem(sys.modules, "sumo_acodwa.scenario.generate",
                        types.SimpleNamespace(generate_scenario=fake_generate))
    study = write_study(tmp_path, repeats=1)
    study.write_text(study.read_text().replace(
        'scenarios = [', 'scenarios = [{network = "plaza", density = ["sparse", "dense"], seeds = [5]}]\n#'),
        encoding="utf-8")
    d = tmp_path / "out"
    res = run_study(study, out=d, engine="local", workers=2)
    assert res.all_ok and len(res.ran) == 4
    assert sorted(calls) == [("plaza", "dense", 5), ("plaza", "sparse", 5)]
    assert (d / "scenarios" / "plaza-dense-5" / "fake_dense_5.sumocfg").is_file()
    rows = rows_by_id(d)
    assert {(r["network"], r["density"], r["layout_seed"]) for r in rows.values()} == {
        ("plaza", "sparse", "5"), ("plaza", "dense", "5")}
    assert run_study(study, out=d, engine="local", workers=2).ran == [] and len(calls) == 2  # generated once
    out = report(d)
    with open(out / "report.csv", newline="") as fh:
        rep = list(csv.DictReader(fh))
    assert [(r["scenario"], r["density"], r["planner"]) for r in rep] == [
        ("plaza", "sparse", "aco-dwa"), ("plaza", "sparse", "dwa"), ("plaza", "dense", "aco-dwa"),
        ("plaza", "dense", "dwa")]
