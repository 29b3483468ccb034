"""sumo_acodwa: ACO global route and ACO-adapted DWA, co-simulated with Eclipse SUMO.

``from sumo_acodwa import EgoAgent`` drives one SUMO vehicle from your own TraCI/libsumo loop
(:mod:`sumo_acodwa.sim.agent`). The planning core (:mod:`sumo_acodwa.planning`, :mod:`sumo_acodwa.geometry`,
:mod:`sumo_acodwa.config`) is pure numpy and never imports SUMO; only
:mod:`sumo_acodwa.sim` talks to SUMO.
"""

__version__ = "0.1.0"

__all__ = ["EgoAgent", "__version__"]


def __getattr__(name: str):
    """``EgoAgent`` (sumo_acodwa.sim.agent), imported on first use: importing the planning core
    alone never loads the SUMO side."""
    if name == "EgoAgent":
        from sumo_acodwa.sim.agent import EgoAgent
        return EgoAgent
    raise AttributeError(f"module 'sumo_acodwa' has no attribute {name!r}")
