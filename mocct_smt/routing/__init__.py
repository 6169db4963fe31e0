"""The route view of MOCCT: plans whose robots tow chains of bundles to one goal site.

The paper's Section 4 reduces vehicle routing to TS-MOCCT: one goal site (the
depot), one object per customer, solo moves, ``combine: sum``. This package
works that reduction backwards, on any instance where it applies:

* :mod:`.view` recognises the instances whose goal sends every loose object
  to one goal site and whose robots may act alone (:func:`routing_view`), and
  says when the MOCCT optimum is a routing optimum (:attr:`RoutingView.exact`);
* :mod:`.realise` turns routes (trips of customer sites, per robot) into MOCCT
  steps: each trip is a chain of solo tows that merges its customers into one
  bundle and tows it to the goal;
* :mod:`.solver` asks PyVRP, a state-of-the-art routing solver, for routes;
* :mod:`.trivial` builds a plan that always exists when any does by direct
  moves (each object towed, alone or by a pair, straight to a goal site).

Every plan made here is checked by the validator before an engine returns it.
"""

from .realise import routes_to_steps
from .solver import route_plan
from .trivial import trivial_plan
from .view import RoutingView, routing_view

__all__ = ["RoutingView", "route_plan", "routes_to_steps", "routing_view", "trivial_plan"]
