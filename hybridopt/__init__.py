"""hybridopt: joint sizing and optimisation of multirotor VTOL UAV propulsion (after ARL-CR-0850)."""

__version__ = "0.1.0"
