"""cellfly: shortest UAV paths inside the coverage of ground base stations (Yang et al. 2021).

    import cellfly
    sc = cellfly.load_scenario("examples/scenarios/default.json")
    p = cellfly.plan(sc)                      # the paper's method
    p.length, p.waypoints                     # metres, (n, 2) float64 array
    cellfly.check(sc, p.waypoints)["feasible"]

See docs/python.md for the whole API and how its objects map to the command's JSON.
"""

from ._cellfly import (
    CAMPAIGN_COLUMNS,
    GlobalNetwork,
    LimitError,
    Plan,
    Scenario,
    ScenarioError,
    __version__,
    check,
    load_scenario,
    methods,
    parameters,
    plan,
    verify,
)
from ._campaign import campaign

# Named as the package exports them (tracebacks say cellfly.ScenarioError).
for _exported in (ScenarioError, LimitError, Scenario, Plan, GlobalNetwork):
    _exported.__module__ = "cellfly"
del _exported

__all__ = [
    "CAMPAIGN_COLUMNS",
    "GlobalNetwork",
    "LimitError",
    "Plan",
    "Scenario",
    "ScenarioError",
    "__version__",
    "campaign",
    "check",
    "load_scenario",
    "methods",
    "parameters",
    "plan",
    "verify",
]
