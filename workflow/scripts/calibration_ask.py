"""Rule calibration_ask: the optimiser's parameter sets for one round, from the state after the
rounds before (tiresnow.calibration.search.ask)."""

from _calibration import search_state
from _helpers import logged, write_json

RULE = "calibration_ask"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.calibration import ask

        p = snakemake.params
        state = search_state(snakemake)
        points = ask(state, int(p.n), polish_step=bool(p.polish_step))
        if len(points) != int(p.n):
            raise RuntimeError(f"the optimiser proposed {len(points)} points, the round needs {p.n}")
        r = int(snakemake.wildcards.cround)
        for j, v in enumerate(points):
            log.info("round %d, evaluation %d of %d%s: %s", r, len(state["evaluations"]) + j + 1, state["evaluations_planned"],
                     " (polish step)" if p.polish_step else "", v)
        write_json(snakemake.output.ask, {"round": r, "first_k": len(state["evaluations"]) + 1, "points": points})


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
