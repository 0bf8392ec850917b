"""The search: Bayesian optimisation (a Gaussian-process surrogate) over the moving parameters,
in rounds of ``batch`` evaluations, with its whole state a plain JSON-ready dict.

Optimiser: ``bayes_opt`` (bayesian-optimization, maintained; numpy, scipy and scikit-learn only): a
GP surrogate (scikit-learn's, Matern 5/2 with a fitted white-noise term: DEM plate sinkage is noisy
at grain scale) over the parameters' unit cube (log or linear in the bounds), expected improvement,
and its constant-liar acquisition for a batch of q points evaluated in parallel; the first
``initial`` points are a Latin hypercube (scipy's, seeded); the last evaluation is a Gauss-Newton
polish step (:func:`ask`). The state is the evaluations themselves (parameter values, misfit, the
response): :func:`ask` rebuilds the optimiser from them (registers them all, same seed), so a
search resumes from its saved state file, and nothing of the optimiser's internals is stored.

Misfit of one evaluation (:func:`misfit`): the root mean square of the log errors
ln(z_DEM / z_measured) over the target points, plus ``density_weight`` x ln(rho_DEM / rho_measured)
as one more term (0: the density is reported, not fitted). A log error of 0.05 is a 5 % error.

A failed evaluation (a candidate whose bed would not pack or whose run turned unphysical; its record
has ``failed`` and no misfit) is kept in the state and told to the optimiser as a bad point: the
worst misfit any evaluation reached, and at least :data:`FAILED_MISFIT` (:func:`told_misfits`), so
the surrogate learns to avoid that region without a failure's made-up value shaping the rest of it.
It is never the best.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from .interval import local_fit, succeeded
from .parameters import Parameter

__all__ = ["new_state", "round_sizes", "ask", "tell", "misfit", "residuals", "best", "progress_line", "told_misfits",
           "SINKAGE_FLOOR_M", "FAILED_MISFIT"]

SINKAGE_FLOOR_M = 1e-6  # a DEM plate that did not sink at all counts as 1 um (its log error stays finite)
FAILED_MISFIT = 1.0  # least misfit told for a failed evaluation: a log error of 1, a factor e on every point


def residuals(sinkage_m, target, bulk_density_kg_m3=None, density_weight=0.0) -> np.ndarray:
    """Log errors of one evaluation's response against the target (and the weighted density term)."""
    z = np.maximum(np.asarray(sinkage_m, float), SINKAGE_FLOOR_M)
    r = np.log(z / target.sinkage_m)
    if density_weight > 0 and bulk_density_kg_m3 is not None:
        r = np.append(r, density_weight * math.log(bulk_density_kg_m3 / target.bulk_density_kg_m3))
    return r


def misfit(sinkage_m, target, bulk_density_kg_m3=None, density_weight=0.0) -> float:
    r = residuals(sinkage_m, target, bulk_density_kg_m3, density_weight)
    return float(np.sqrt(np.mean(r**2)))


def new_state(params: list[Parameter], *, evaluations: int, batch: int, initial: int, seed: int,
              polish: bool = True) -> dict:
    return {"parameters": [p.to_dict() for p in params], "evaluations_planned": int(evaluations),
            "batch": int(batch), "initial": int(initial), "seed": int(seed), "polish": bool(polish),
            "evaluations": []}


def round_sizes(evaluations: int, batch: int, polish: bool = True) -> list[int]:
    """Evaluations per round: batches of ``batch`` and, with ``polish``, a last round of one (the
    Gauss-Newton step to the linearised optimum, :func:`ask`)."""
    n = evaluations - (1 if polish else 0)
    sizes = [batch] * (n // batch) + ([n % batch] if n % batch else [])
    return sizes + ([1] if polish else [])


def told_misfits(evaluations) -> list[float]:
    """The misfit the optimiser is told for each evaluation: its own, or for a failed one the worst
    any evaluation reached (at least :data:`FAILED_MISFIT`)."""
    ok = [e["misfit"] for e in succeeded(evaluations)]
    bad = max([FAILED_MISFIT] + ok)
    return [bad if e.get("failed") else e["misfit"] for e in evaluations]


def _params(state):
    return [Parameter(**p) for p in state["parameters"]]


def _units(state, values) -> list[float]:
    return [min(max(p.to_unit(values[p.key]), 0.0), 1.0) for p in _params(state)]


def _propose(state, n: int) -> list[dict]:
    """The next ``n`` points of the search (before the polish step): the rest of the Latin
    hypercube while it lasts, then the GP's, each batch by the constant liar (the points already
    proposed in the round are told as the worst misfit seen, so the next one goes elsewhere)."""
    try:
        from bayes_opt import BayesianOptimization, acquisition
    except ImportError:
        raise RuntimeError("the calibration's optimiser needs bayesian-optimization: python -m pip install -e \".[calibrate]\"") from None
    from scipy.stats import qmc
    from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel

    params, done, seed = _params(state), state["evaluations"], state["seed"]
    d = len(params)
    lhs = qmc.LatinHypercube(d=d, seed=seed).random(state["initial"])
    units = [list(u) for u in lhs[len(done):len(done) + n]]
    if len(units) < n:
        names = [f"u{i}" for i in range(d)]
        # expected improvement on -misfit (bayes_opt maximises); its acquisition maximised over
        # 10 000 random points and 10 L-BFGS-B starts: well below a second per round, against
        # minutes per DEM evaluation
        liar = acquisition.ConstantLiar(acquisition.ExpectedImprovement(xi=0.01), strategy="max")
        opt = BayesianOptimization(f=None, pbounds={k: (0.0, 1.0) for k in names}, acquisition_function=liar,
                                   random_state=seed, verbose=0, allow_duplicate_points=True)
        opt.set_gp_params(kernel=ConstantKernel(1.0, (1e-2, 1e3))
                          * Matern(length_scale=np.ones(d), length_scale_bounds=(1e-2, 1e2), nu=2.5)
                          + WhiteKernel(1e-2, (1e-6, 1.0)), alpha=1e-10, n_restarts_optimizer=0)
        for e, m in zip(done, told_misfits(done)):
            opt.register(dict(zip(names, _units(state, e["values"]))), -m)
        liar.dummies.extend(np.asarray(u) for u in units)  # this round's Latin-hypercube points: lies too
        with warnings.catch_warnings():  # the GP's kernel bounds warn on tiny or repeated data
            warnings.simplefilter("ignore")
            while len(units) < n:  # (nothing told yet: bayes_opt draws at random)
                x = opt.suggest()
                units.append([x[k] for k in names])
    return [{p.key: float(p.from_unit(u)) for p, u in zip(params, row)} for row in units]


def ask(state, n: int | None = None, polish_step: bool | None = None) -> list[dict]:
    """The next ``n`` (default: the batch, at most what is left of the budget) parameter sets,
    each ``{key: value}``, from the evaluations in ``state``. With ``state['polish']`` the last
    evaluation of the budget is the polish step: the linearised least-squares optimum of the
    evaluations near the best (:func:`~tiresnow.calibration.interval.local_fit`; the best evaluated
    point is biased by its own noise, the plane through its neighbours averages it), inside the
    bounds; a parameter whose interval spans its bounds (not identified) stays at the best's value. ``polish_step`` True / False asks for it / for GP points whatever the budget says (the
    workflow's rounds know which they are)."""
    done = len(state["evaluations"])
    polish = bool(state.get("polish"))
    left = state["evaluations_planned"] - done
    if polish_step is None:
        if left <= 0:
            return []
        polish_step = polish and left == 1
        n = min(state["batch"] if n is None else n, left - (1 if polish and left > 1 else 0))
    if polish_step:
        point = _polish_point(state)
        if point is not None:
            return [point]
        n = 1
    n = state["batch"] if n is None else n
    if n <= 0:
        return []
    return _propose(state, n)


def _polish_point(state):
    try:
        fit = local_fit(state)
    except ValueError:
        return None  # too few evaluations or not identified: the GP proposes instead
    out = {}
    for p in _params(state):
        q = fit["parameters"][p.key]
        lo, hi = q["interval"]
        if lo < p.low and hi > p.high:  # not identified by the targets: the plane's step is noise, keep the best
            out[p.key] = float(q["best"])
        else:
            out[p.key] = float(min(max(q["linearised_optimum"], p.low), p.high))
    return out


def tell(state, evaluations: list[dict]) -> dict:
    """A new state with ``evaluations`` appended; each a dict with ``values`` ({key: value}),
    ``misfit`` and whatever else it measured (the response), or ``failed`` and ``failure`` (the
    reason) for a candidate that could not be tested. Numbered k = 1, 2, ... in order."""
    out = dict(state, evaluations=list(state["evaluations"]))
    for e in evaluations:
        if e.get("failed"):
            if not e.get("failure"):
                raise ValueError(f"failed evaluation {e.get('values')} gives no reason ('failure')")
        elif e.get("misfit") is None or not math.isfinite(e["misfit"]):
            raise ValueError(f"evaluation {e.get('values')} has a non-finite misfit {e['misfit']!r}")
        out["evaluations"].append(dict(e, k=len(out["evaluations"]) + 1))
    return out


def best(state) -> dict:
    """The evaluation of least misfit (the search's answer; it was measured, not predicted)."""
    ok = succeeded(state["evaluations"])
    if not ok:
        n = len(state["evaluations"])
        raise ValueError("no evaluation yet" if not n else
                         f"all {n} evaluations failed (the first: {state['evaluations'][0]['failure']}); "
                         "narrow calibration.parameters to snows that pack and run")
    return min(ok, key=lambda e: e["misfit"])


def progress_line(state, e) -> str:
    """One log line for evaluation ``e`` of ``state``: k of N, its misfit, the best so far."""
    upto = succeeded(x for x in state["evaluations"] if x["k"] <= e["k"])
    vals = "  ".join(f"{k.rsplit('.', 1)[-1] if k.count('.') < 2 else k.split('.', 1)[1]}={v:.4g}"
                     for k, v in e["values"].items())
    own = f"failed, {e['failure']}" if e.get("failed") else f"misfit {e['misfit']:.4f}"
    if upto:
        b = min(upto, key=lambda x: x["misfit"])
        so_far = f"best so far {b['misfit']:.4f} (evaluation {b['k']})"
    else:
        so_far = "no evaluation has succeeded yet"
    return f"evaluation {e['k']} of {state['evaluations_planned']}: {own} ({vals})  {so_far}"
