"""Rule plot_tire_steady: steady-sinkage boxplots, forces vs slip with the models, and the
equivalent friction coefficient against the literature band."""

import pandas as pd

from _helpers import logged, read_table, save_figure

RULE = "plot_tire_steady"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures

        runs = read_table(snakemake, snakemake.input.table, "steady_state")
        cells = read_table(snakemake, snakemake.input.cells, "steady_cells")
        pred = pd.read_csv(snakemake.input.predictions)
        theory = pred[pred["model"] == "theoretical"].drop_duplicates("load_N")[["load_N", "sinkage_m"]]
        dpi = snakemake.params.dpi
        save_figure(figures.sinkage_boxplot(runs, theory), snakemake.output.boxplot, dpi)
        save_figure(figures.forces_vs_slip(cells, pred), snakemake.output.forces, dpi)
        save_figure(figures.friction_vs_slip(cells), snakemake.output.friction, dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
