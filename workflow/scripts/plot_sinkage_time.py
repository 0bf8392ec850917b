"""Rule plot_sinkage_time: tire sinkage over time, one panel per slip, one curve per load."""

from _helpers import logged, read_series, read_table, save_figure

RULE = "plot_sinkage_time"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import figures

        runs = read_table(snakemake, snakemake.input.table, "steady_state")
        series = {}
        for (load, slip, _), path in zip(snakemake.params.cells, snakemake.input.series):
            series.setdefault((load, slip), []).append(read_series(snakemake, path, "tire_run", ("time_s", "sinkage_m")))
        steady = runs[runs["steady"]].groupby(["load_N", "slip"])["steady_start_s"].mean()
        starts = {(float(f), float(s)): float(v) for (f, s), v in steady.items()}
        save_figure(figures.sinkage_time(series, starts), snakemake.output.figure, snakemake.params.dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
