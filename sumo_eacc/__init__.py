"""sumo-eacc: hybrid-MPC eco adaptive cruise control for a diesel city bus, co-simulated in SUMO."""

__version__ = "0.1.0"
