"""Batch studies: expand a study file into runs, run them (local processes or Dask), resume, report.

- :mod:`.spec`: the study file, its validation and expansion (scenarios x planners x seeds).
- :mod:`.runner`: the batch (``python -m sumo_acodwa batch STUDY.toml``).
- :mod:`.engines`, :mod:`.child`: one process per run, with a time limit; local or Dask.
- :mod:`.results`: the study's summary.csv (whole rows, atomic compaction, resume).
- :mod:`.report`, :mod:`.stats`: tables, confidence intervals and plots (``report DIR``).
"""

from sumo_acodwa.study.spec import PlannerSetup, RunSpec, ScenarioSource, Study, load_study

__all__ = ["PlannerSetup", "RunSpec", "ScenarioSource", "Study", "load_study"]
