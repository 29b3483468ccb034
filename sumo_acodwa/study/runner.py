"""Run a study: validate, generate its scenarios, skip what is done, run the rest, record each run.

Study directory::

    DIR/study.toml      the resolved study (every run with its id, seed, overrides)
    DIR/summary.csv     one row per run (see results.COLUMNS)
    DIR/traffic.csv     with [automate]: every vehicle of every ok run (results.gather_traffic)
    DIR/runs/<run_id>/  the run's own outputs (steps.csv, summary.csv, config.toml,
                        trajectory.png, child.log, result.json)
    DIR/scenarios/      generated scenarios, one folder per layout

Resume: a run whose last summary.csv row has status ``ok`` is skipped; so is
one whose run directory holds a finished result that the summary lost (a
batch killed between the two writes): its row is appended from the run dir.
``failed`` and ``timeout`` runs are run again only with ``retry_failed``.
Only one batch at a time works in a directory (an ``flock`` on DIR/.lock).
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import logging
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from sumo_acodwa.errors import InputError, StudyError
from sumo_acodwa.metrics.records import write_text_atomic
from sumo_acodwa.study import results
from sumo_acodwa.study.engines import WORK_PREFIX, make_engine, new_attempt
from sumo_acodwa.study.progress import Progress
from sumo_acodwa.study.spec import RunSpec, Study, load_study, resolved_toml

log = logging.getLogger(__name__)


@dataclass
class BatchResult:
    out_dir: Path
    total: int
    skipped: int = 0
    counts: dict[str, int] = field(default_factory=lambda: {"ok": 0, "failed": 0, "timeout": 0})
    """Statuses of every run of the study after this batch (skipped ones included)."""
    ran: list[str] = field(default_factory=list)
    """Run ids started by this batch."""
    reached_goal: int = 0
    agents: tuple[int, int] | None = None
    """A fleet study's (``[automate]``) agents in its ok runs: (reached their goal, all)."""

    @property
    def all_ok(self) -> bool:
        return self.counts["ok"] == self.total


def study_dir(study: Study, out: str | Path | None) -> Path:
    if out:
        return Path(out)
    return study.out if study.out is not None else Path("studies") / study.name


class _Lock:
    """An exclusive flock on DIR/.lock, released when the batch ends or dies."""

    def __init__(self, d: Path) -> None:
        self.path = d / ".lock"
        self.fd = -1

    def __enter__(self) -> _Lock:
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(self.fd)
            raise StudyError(f"another batch is running in {self.path.parent} (it holds {self.path})") from None
        return self

    def __exit__(self, *exc: object) -> None:
        os.close(self.fd)


def _generate(study: Study, d: Path) -> dict[str, Path]:
    """The .sumocfg of every scenario; generated layouts are written once into DIR/scenarios/."""
    files: dict[str, Path] = {}
    gen_dir = d / "scenarios"
    for src in study.scenarios:
        if not src.generated:
            files[src.key] = src.file  # type: ignore[assignment]
            continue
        final = gen_dir / src.dir_name
        found = sorted(final.glob("*.sumocfg")) if final.is_dir() else []
        if found:
            files[src.key] = found[0]
            continue
        try:
            from sumo_acodwa.scenario.generate import generate_scenario
        except ImportError as exc:
            raise StudyError(f"{study.path}: scenarios: {src.key}: scenario generation is not available ({exc})") from None
        tmp = gen_dir / f".tmp-{src.dir_name}-{new_attempt()}"
        tmp.mkdir(parents=True)
        try:
            assert src.density is not None   # a generated source has one (spec.py)
            cfg = Path(generate_scenario(str(src.network), src.density, int(src.layout_seed or 0), tmp,
                                         allow_blocked=src.allow_blocked))
            rel = cfg.resolve().relative_to(tmp.resolve())
            if final.exists():
                shutil.rmtree(final)
            os.rename(tmp, final)
        except InputError as exc:
            shutil.rmtree(tmp, ignore_errors=True)
            raise StudyError(f"{study.path}: scenarios: {src.key}: {exc}") from None
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        files[src.key] = final / rel
    if study.automate is not None:
        _check_generated_vtype(study, files)
    return files


def _check_generated_vtype(study: Study, files: dict[str, Path]) -> None:
    """The ``[automate]`` vType is one of every generated scenario's (spec.py checks the files)."""
    from sumo_acodwa.scenario.files import fleet_sources
    assert study.automate is not None
    for src in study.scenarios:
        if src.generated:
            types = fleet_sources(files[src.key])[1]
            if study.automate.vtype not in types:
                raise StudyError(f"{study.path}: automate.vtype: {study.automate.vtype!r} is no vType of scenario "
                                 f"{src.key} (its vTypes: {', '.join(sorted(types))})")


def _task(run: RunSpec, scenario: Path, d: Path, study: Study) -> dict[str, Any]:
    return {"run_id": run.run_id, "scenario": str(scenario.resolve()), "overrides": dict(run.overrides),
            "seed": run.seed, "plot": study.plot, "timeout_s": study.timeout_s,
            "run_dir": str((d / "runs" / run.run_id).resolve()), "label": run.label(),
            "automate": dict(run.automate)}


def _clean_stale(runs_dir: Path) -> None:
    """Work directories of attempts that never finished (the batch holds the lock, so none is live)."""
    if not runs_dir.is_dir():
        return
    for p in runs_dir.iterdir():
        if p.name.startswith((WORK_PREFIX, ".old-")):
            shutil.rmtree(p, ignore_errors=True)


def run_study(study_path: str | Path, out: str | Path | None = None, engine: str = "local",
              workers: int | None = None, scheduler: str | None = None, retry_failed: bool = False,
              progress: TextIO | None = None, fork: bool = True) -> BatchResult:
    """Run (or resume) a study; returns the statuses. Raises StudyError before anything runs.

    ``fork``: fork each run from one warmed-up process (:mod:`sumo_acodwa.study.forkserver`)
    instead of starting a fresh interpreter for it."""
    study = load_study(study_path)
    if workers is not None and workers < 1:
        raise InputError(f"--workers {workers}: must be at least 1")
    n_workers = workers or os.cpu_count() or 1
    d = study_dir(study, out)
    fresh = [p for p in (d / "runs", *(d / "runs").parents) if not p.exists()]   # deepest first
    new_files = [f for f in (d / ".lock", d / "study.toml") if not f.exists()]
    try:
        (d / "runs").mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        _unmake(d, fresh, [])
        raise InputError(f"study directory {d} cannot be created: {exc.strerror or exc}") from None
    try:
        return _run_locked(study, d, n_workers, engine, scheduler, retry_failed, progress, fork)
    except InputError:
        if not (d / "summary.csv").exists():   # refused before any run: leave nothing behind
            _unmake(d, fresh, new_files)
        raise


def _unmake(d: Path, fresh: list[Path], new_files: list[Path]) -> None:
    """Remove what a refused batch made: the study directory if this batch created it, else the
    files and (empty) folders it added."""
    if d in fresh:
        shutil.rmtree(d, ignore_errors=True)
    else:
        for f in new_files:
            f.unlink(missing_ok=True)
    for p in fresh:
        with contextlib.suppress(OSError):
            p.rmdir()


def _run_locked(study: Study, d: Path, n_workers: int, engine: str, scheduler: str | None, retry_failed: bool,
                progress: TextIO | None, fork: bool) -> BatchResult:
    """:func:`run_study` in its directory ``d``, holding the lock."""
    with _Lock(d):
        files = _generate(study, d)
        write_text_atomic(d / "study.toml", resolved_toml(study, d))
        summary = d / "summary.csv"
        order = [r.run_id for r in study.runs]
        results.compact(summary, order)
        _clean_stale(d / "runs")
        res = BatchResult(d, len(study.runs))
        todo = _plan(study, d, summary, retry_failed, res)
        extra = set(results.latest_rows(summary)) - set(order)
        if extra:
            log.warning("%s holds %d runs that are not in this study; they stay in summary.csv", d, len(extra))
        tasks = [_task(r, files[r.source.key], d, study) for r in todo]
        by_id = {r.run_id: r for r in todo}
        if tasks and scheduler is None:     # this machine's workers: compile a cold cache once, not in each run
            _compile_kernels(progress)
        eng = make_engine(engine, n_workers, scheduler, fork) if tasks else None   # InputError: no scheduler
        prog = Progress(len(tasks), progress)
        prog.start(res.skipped)
        try:
            for task, result in (eng.run(tasks) if eng else ()):
                run = by_id[task["run_id"]]
                results.append_row(summary, results.make_row(run, result))
                res.ran.append(run.run_id)
                res.counts[result["status"]] += 1
                prog.update(task["label"], result)
        finally:
            if eng is not None:
                eng.close()
            prog.finish()
            results.compact(summary, order)
            if study.automate is not None:
                results.gather_traffic(d)
        ids = set(order)
        ok = [r for r in results.latest_rows(summary).values() if r["run_id"] in ids and r["status"] == "ok"]
        res.reached_goal = sum(1 for r in ok if r.get("reached_goal") == "1")
        if study.automate is not None:
            res.agents = (sum(int(r.get("agents_reached_goal") or 0) for r in ok),
                          sum(int(r.get("agents") or 0) for r in ok))
    return res


def _compile_kernels(progress: TextIO | None) -> None:
    """Compile the kernels numba's cache lacks (:func:`sumo_acodwa.warmup.ensure_compiled`) before
    the runs start, in a helper process (this one does not load the planners); its notes go to
    ``progress`` as they come. Never raises: the runs compile what is left."""
    try:
        with subprocess.Popen([sys.executable, "-m", "sumo_acodwa.warmup", "--quiet"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True) as proc:
            for line in proc.stdout or ():
                if progress is not None:
                    print(line.rstrip(), file=progress, flush=True)
    except OSError as exc:
        log.debug("kernels not compiled ahead: %s", exc)


def _plan(study: Study, d: Path, summary: Path, retry: bool, res: BatchResult) -> list[RunSpec]:
    """The runs to do; finished ones are counted in ``res`` (recovered rows are appended)."""
    latest = results.latest_rows(summary)
    todo = []
    for run in study.runs:
        row = latest.get(run.run_id)
        if row is not None and (row["status"] == "ok" or not retry):
            res.counts[row["status"]] += 1
            res.skipped += 1
            continue
        rec = results.read_run_dir(d / "runs" / run.run_id)
        if rec is not None and (rec["status"] == "ok" or (not retry and row is None)):
            log.info("run %s: finished result recovered from its run directory", run.run_id)
            results.append_row(summary, results.make_row(run, rec))
            res.counts[rec["status"]] += 1
            res.skipped += 1
            continue
        todo.append(run)
    return todo


def batch_cli(args: argparse.Namespace) -> int:
    """``python -m sumo_acodwa batch``: 0 when every run of the study is ok, else 1."""
    stream = sys.stderr
    try:
        res = run_study(args.study, out=args.out, engine=args.engine, workers=args.workers,
                        scheduler=args.scheduler, retry_failed=args.retry_failed, progress=stream,
                        fork=not args.fresh_interpreters)
    except KeyboardInterrupt:
        print("batch interrupted: finished runs are kept; run the same command again to resume", file=stream)
        raise
    c = res.counts
    reached = (f"{res.agents[0]} of {res.agents[1]} automated vehicles reached their goal" if res.agents is not None
               else f"{res.reached_goal} reached the goal")
    print(f"{res.total} runs: {c['ok']} ok ({reached}), {c['failed']} failed, "
          f"{c['timeout']} timeout; {len(res.ran)} run now, {res.skipped} already done")
    print(f"  results in {res.out_dir / 'summary.csv'}; tables and plots: python -m sumo_acodwa report {res.out_dir}")
    if c["failed"] or c["timeout"]:
        print("  failed or timed-out runs are run again with --retry-failed", file=stream)
    return 0 if res.all_ok else 1
