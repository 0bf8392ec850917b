"""Rule calibration_tell: one round's evaluations appended to the search state; one progress line
per evaluation (k of N, misfit, best so far) in the log and on the terminal."""

import sys

from _helpers import logged, read_json, write_json

RULE = "calibration_tell"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.calibration import new_state, parameters_from_config, progress_line, tell

        p = snakemake.params
        budget = int(snakemake.config["calibration"]["search"]["evaluations"])  # not a param: a larger budget keeps done rounds
        if snakemake.input.state:
            state = read_json(snakemake.input.state[0])
        else:
            s = p.search["search"]
            state = new_state(parameters_from_config(p.search), evaluations=budget, batch=s["batch"],
                              initial=s["initial"], seed=s["seed"], polish=s["polish"])
        state["evaluations_planned"] = budget
        n0 = len(state["evaluations"])
        state = tell(state, [read_json(f) for f in snakemake.input.evaluations])
        for e in state["evaluations"][n0:]:
            line = progress_line(state, e)
            log.info(line)
            print(f"calibrate_snow: {line}", file=sys.__stderr__, flush=True)
        write_json(snakemake.output.state, state)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
