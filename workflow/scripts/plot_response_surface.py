"""Rule plot_response_surface: steady sinkage vs load per slip with the power-law fit; parity."""

from _helpers import logged, read_fit, read_table, save_figure

RULE = "plot_response_surface"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures, study

        runs = read_table(snakemake, snakemake.input.table, "steady_state")
        surf = study.surfaces_from_dict(read_fit(snakemake, snakemake.input.fit, "surface_fit"))
        fig = figures.response_surface(runs, surf["power_law"], study.PAPER["median_sinkage_mm"])
        save_figure(fig, snakemake.output.figure, snakemake.params.dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
