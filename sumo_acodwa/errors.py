"""One base error for the project, with typed subclasses.

Every error a user can cause by bad input derives from :class:`InputError` and
maps to exit code 2 in the CLI; errors that end a run that had started
properly (SUMO dying, the disk filling up) derive from :class:`RunError`.
"""

from __future__ import annotations

from typing import Any


class SumoAcodwaError(Exception):
    """Base class of every error this project raises on purpose."""

    exit_code = 1


class InputError(SumoAcodwaError):
    """Bad input: a file, an option, a parameter, a scenario. Exit code 2."""

    exit_code = 2


class ConfigError(InputError):
    """An unknown configuration key, a value of the wrong type or out of range."""


class ScenarioError(InputError):
    """A scenario file that is missing, malformed or inconsistent."""


class EgoNotFoundError(ScenarioError):
    """The ego vehicle is not defined in the scenario."""


class GoalError(InputError):
    """The start or the goal (the car's body there) is off the drivable area or inside an obstacle."""


class NoPathError(InputError):
    """No collision-free route exists between start and goal on the raster map."""

    def __init__(self, start: object, goal: object, detail: str = "") -> None:
        self.start = start
        self.goal = goal
        self.detail = detail
        msg = f"no passage from start {_fmt(start)} to goal {_fmt(goal)}"
        super().__init__(msg + (f": {detail}" if detail else ""))

    def __reduce__(self) -> tuple[type[NoPathError], tuple[object, object, str]]:  # picklable across worker processes
        return (NoPathError, (self.start, self.goal, self.detail))


class SearchLimitError(NoPathError):
    """A search stopped at its expansion or time limit: it proved nothing about the field, so it is
    not bad input. Exit code 1 (the run could not plan). A :class:`NoPathError` still, so a caller
    that tries another way (a wider corridor, keeping the old route) does so."""

    exit_code = 1

    def __init__(self, start: object, goal: object, detail: str = "") -> None:
        super().__init__(start, goal, detail)
        self.args = (f"no path found from start {_fmt(start)} to goal {_fmt(goal)} within the planner's limits "
                     "(the field is not proven blocked; hybrid.max_expansions and hybrid.max_time_s set them)"
                     + (f": {detail}" if detail else ""),)

    def __reduce__(self) -> tuple[type[NoPathError], tuple[object, object, str]]:
        return (SearchLimitError, (self.start, self.goal, self.detail))


class StudyError(InputError):
    """An invalid batch study file."""


class RunError(SumoAcodwaError):
    """A run that started but could not finish (SUMO died, output unwritable). Exit code 1."""

    exit_code = 1


class SimulationError(RunError):
    """SUMO stopped or failed in the middle of a run."""


class OutputError(RunError):
    """Results could not be written (unwritable directory, disk full)."""


def _fmt(p: Any) -> str:
    try:
        x, y = p
        return f"({float(x):.2f}, {float(y):.2f})"
    except (TypeError, ValueError):
        return str(p)
