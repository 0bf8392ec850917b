"""Rule plot_response_surface: steady sinkage vs load per slip with the power-law fit; parity."""

import pandas as pd

from _helpers import logged, read_json, save_figure

RULE = "plot_response_surface"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures, study

        runs = pd.read_csv(snakemake.input.table)
        surf = study.surfaces_from_dict(read_json(snakemake.input.fit))
        fig = figures.response_surface(runs, surf["power_law"], study.PAPER["median_sinkage_mm"])
        save_figure(fig, snakemake.output.figure, snakemake.params.dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
