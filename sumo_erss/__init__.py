"""sumo_erss: eRSS-RAMP motion planning co-simulated with Eclipse SUMO.

The method is Lin et al., "eRSS-RAMP: A Rule-Adherence Motion Planner Based on
Extended Responsibility-Sensitive Safety for Autonomous Driving"; the package
layout and the errata we apply are described in DESIGN.md.
"""

__version__ = "0.1.0"
