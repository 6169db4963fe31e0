"""Admissible lower bounds on the MOCCT optimum, each with its argument in its docstring.

* :mod:`.routing`: the bounds of vehicle routing (the exact TSP for one robot
  that holds everything, the two-index relaxation with rounded capacity cuts
  otherwise) on instances whose route view is pure.
"""

from .routing import RoutingBound, routing_lower_bound, tsp_tour_bound

__all__ = ["RoutingBound", "routing_lower_bound", "tsp_tour_bound"]
