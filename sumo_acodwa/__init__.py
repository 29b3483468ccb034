"""sumo_acodwa: ACO global route and ACO-adapted DWA, co-simulated with Eclipse SUMO.

``from sumo_acodwa import EgoAgent`` drives one SUMO vehicle from your own TraCI/libsumo loop
(:mod:`sumo_acodwa.sim.agent`); ``Fleet`` drives every automated vehicle as it departs
(:mod:`sumo_acodwa.sim.fleet`). The planning core (:mod:`sumo_acodwa.planning`, :mod:`sumo_acodwa.geometry`,
:mod:`sumo_acodwa.config`) is pure numpy and never imports SUMO; only
:mod:`sumo_acodwa.sim` talks to SUMO.
"""

__version__ = "0.1.0"

__all__ = ["EgoAgent", "Fleet", "__version__"]


def __getattr__(name: str):
    """``EgoAgent`` (sumo_acodwa.sim.agent) and ``Fleet`` (sumo_acodwa.sim.fleet), imported on first
    use: importing the planning core alone never loads the SUMO side."""
    if name == "EgoAgent":
        from sumo_acodwa.sim.agent import EgoAgent
        return EgoAgent
    if name == "Fleet":
        from sumo_acodwa.sim.fleet import Fleet
        return Fleet
    raise AttributeError(f"module 'sumo_acodwa' has no attribute {name!r}")
