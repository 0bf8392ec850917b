"""Rule plot_plate: plate sinkage vs load per radius, and the fitted pressure-sinkage law."""

import pandas as pd

from _helpers import logged, read_json, save_figure

RULE = "plot_plate"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures

        plates = pd.read_csv(snakemake.input.table)
        fit = read_json(snakemake.input.bekker)["fit"]
        dpi = snakemake.params.dpi
        save_figure(figures.plate_sinkage(plates, fit), snakemake.output.sinkage, dpi)
        save_figure(figures.pressure_sinkage(plates, fit), snakemake.output.pressure, dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
