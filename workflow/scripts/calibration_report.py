"""Rule calibration_report: the calibrated snow preset, the fit (fit.json, fit_report.md) and its
figure, from the search's final state (tiresnow.calibration.report)."""

from _helpers import atomic_path, logged, read_json, write_json, write_text

RULE = "calibration_report"


def main(snakemake):
    with logged(snakemake) as log:
        import matplotlib.pyplot as plt

        from tiresnow.calibration import target_from_config
        from tiresnow.calibration.report import fit_summary, plot_fit, preset_text, report_text

        p = snakemake.params
        state = read_json(snakemake.input.state)
        summary = fit_summary(state, target_from_config(p.calibration), p.confidence)
        write_json(snakemake.output.fit, summary)
        write_text(snakemake.output.report, report_text(summary))
        fig = plot_fit(summary)
        with atomic_path(snakemake.output.figure) as tmp:
            fig.savefig(tmp, dpi=p.dpi)
        plt.close(fig)
        write_text(snakemake.output.preset, preset_text(p.cfg, summary, p.preset_name, p.calibration, snakemake.output.report))
        log.info("calibrated snow %s: best of %d evaluations, misfit %.4f, largest sinkage error %.1f %%",
                 snakemake.output.preset, summary["evaluations_used"], summary["misfit"], 100 * summary["max_rel_error"])


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
