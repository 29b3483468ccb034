"""sumo_acodwa: ACO global route and ACO-adapted DWA, co-simulated with Eclipse SUMO.

What a user's own TraCI/libsumo loop needs, from the package itself (docs/api.md)::

    from sumo_acodwa import EgoAgent, Config, GoalError, InputError

:class:`EgoAgent` drives one SUMO vehicle (:mod:`sumo_acodwa.sim.agent`), :class:`Fleet` every
automated vehicle as it departs (:mod:`sumo_acodwa.sim.fleet`); :class:`Config` holds
every parameter (``python -m sumo_acodwa params``); the errors are those of
:mod:`sumo_acodwa.errors` (:class:`InputError` and its subclasses: bad input; :class:`RunError`: a
run that could not finish). The planning core (:mod:`sumo_acodwa.planning`,
:mod:`sumo_acodwa.geometry`, :mod:`sumo_acodwa.config`) is pure numpy and never imports SUMO; only
:mod:`sumo_acodwa.sim` talks to SUMO, and ``EgoAgent`` is imported from it on first use, so
importing the package alone does not load the SUMO side.
"""

from sumo_acodwa.config import Config, load_config
from sumo_acodwa.errors import (
    ConfigError,
    EgoNotFoundError,
    GoalError,
    InputError,
    NoPathError,
    OutputError,
    RunError,
    ScenarioError,
    SimulationError,
    StudyError,
    SumoAcodwaError,
)

__version__ = "0.1.0"

__all__ = ["EgoAgent", "Fleet", "Config", "load_config", "SumoAcodwaError", "InputError", "ConfigError", "ScenarioError",
           "EgoNotFoundError", "GoalError", "NoPathError", "StudyError", "RunError", "SimulationError", "OutputError",
           "__version__"]


def __getattr__(name: str) -> type:
    """``EgoAgent`` (sumo_acodwa.sim.agent) and ``Fleet`` (sumo_acodwa.sim.fleet), imported on first
    use: importing the planning core alone never loads the SUMO side."""
    if name == "EgoAgent":
        from sumo_acodwa.sim.agent import EgoAgent
        return EgoAgent
    if name == "Fleet":
        from sumo_acodwa.sim.fleet import Fleet
        return Fleet
    raise AttributeError(f"module 'sumo_acodwa' has no attribute {name!r}")
