"""Rule calibration_tell: one round's evaluations appended to the search state; one progress line
per evaluation (k of N, misfit, best so far) in the log and on the terminal."""

import sys

from _calibration import search_state
from _helpers import logged, read_json, write_json

RULE = "calibration_tell"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.calibration import progress_line, tell

        state = search_state(snakemake)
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
