"""Rule plot_plate: plate sinkage vs load per radius, and the fitted pressure-sinkage law."""

from _helpers import logged, read_fit, read_table, save_figure

RULE = "plot_plate"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures

        plates = read_table(snakemake, snakemake.input.table, "plate_runs")
        fit = read_fit(snakemake, snakemake.input.bekker, "bekker_fit")["fit"]
        dpi = snakemake.params.dpi
        save_figure(figures.plate_sinkage(plates, fit), snakemake.output.sinkage, dpi)
        save_figure(figures.pressure_sinkage(plates, fit), snakemake.output.pressure, dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
