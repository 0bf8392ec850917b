"""What the calibration rules share: the search state after the rounds before (or a new one)."""

from _helpers import read_json


def search_state(snakemake):
    """The state of rule input ``state`` (the round before's), or a new one from ``params.search``
    for the first round; ``evaluations_planned`` is the config's budget (not a param: raising it
    keeps the rounds already done)."""
    from tiresnow.calibration import new_state, parameters_from_config

    budget = int(snakemake.config["calibration"]["search"]["evaluations"])
    if snakemake.input.state:
        state = read_json(snakemake.input.state[0])
    else:
        p = snakemake.params.search
        s = p["search"]
        state = new_state(parameters_from_config(p), evaluations=budget, batch=s["batch"],
                          initial=s["initial"], seed=s["seed"], polish=s["polish"])
    state["evaluations_planned"] = budget
    return state
