"""tiresnow.calibration — fit the DEM snow's micro-parameters to a measured snow's plate sinkage.

- :mod:`~tiresnow.calibration.targets`     the measured snow (points, or a Bekker law over plate sizes and loads)
- :mod:`~tiresnow.calibration.parameters`  which micro-parameters move, their bounds, their checks
- :mod:`~tiresnow.calibration.search`      Bayesian optimisation in batches, its state a JSON-ready dict; the misfit
- :mod:`~tiresnow.calibration.evaluate`    one candidate: bed, the plate rig at every target point, its record
- :mod:`~tiresnow.calibration.interval`    sensitivities and intervals from the evaluations near the best
- :mod:`~tiresnow.calibration.report`      the preset overlay, the fit report, the figure

The optimiser (bayesian-optimization) is the optional extra ``calibrate``: ``pip install -e ".[calibrate]"``.
The workflow stage is ``snakemake --cores 2 calibrate_snow`` (workflow/rules/snow_calibration.smk).
"""

from .interval import local_fit
from .parameters import Parameter, check_calibration, parameters_from_config, with_values
from .search import ask, best, misfit, new_state, progress_line, residuals, round_sizes, tell
from .targets import PlateTarget, bekker_sinkage, target_from_config

__all__ = ["PlateTarget", "bekker_sinkage", "target_from_config", "Parameter", "parameters_from_config",
           "with_values", "check_calibration", "new_state", "ask", "tell", "best", "misfit", "residuals",
           "progress_line", "round_sizes", "local_fit", "run_search"]


def run_search(state, evaluate, log=print, mapper=map):
    """Run a search to its budget in rounds: ``ask`` a batch, ``evaluate(values) -> record`` each
    (a dict with ``misfit`` and ``residuals``; :func:`tiresnow.calibration.evaluate.evaluation`),
    ``tell`` the round; one progress line per evaluation. ``mapper(evaluate, batch)`` runs a round
    (``map``: one after another; a process pool's ``map``: in parallel, records in batch order). The
    workflow runs the same three steps as jobs (ask, one job per evaluation, tell). Returns the final
    state."""
    while True:
        batch = ask(state)
        if not batch:
            break
        n0 = len(state["evaluations"])
        state = tell(state, list(mapper(evaluate, batch)))
        for e in state["evaluations"][n0:]:
            log(progress_line(state, e))
    return state
