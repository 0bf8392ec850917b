"""Rule fit_shear: Janosi-Hanamoto c, phi, K over the shear curves, and the Mohr-Coulomb lines."""

import pandas as pd

from _helpers import logged, read_series, read_summary, stamped, write_csv, write_json

RULE = "fit_shear"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis import traction

        summaries = [read_summary(snakemake, p, "shear_run") for p in snakemake.input.summaries]
        frames = [read_series(snakemake, p, "shear_run") for p in snakemake.input.series]
        cal = traction.calibrate_shear(frames, summaries, confidence=snakemake.params.confidence)
        write_csv(snakemake.output.table, pd.DataFrame(cal["runs"]))
        write_json(snakemake.output.fit, stamped(cal, snakemake, "shear_fit"))
        jh = cal["janosi_hanamoto"]
        log.info("Janosi-Hanamoto: c = %.3g Pa, phi = %.1f deg, K = %.3g m, R2 = %.3f, at bound: %s",
                 jh["cohesion_Pa"], jh["friction_angle_deg"], jh["shear_modulus_m"], jh["r2"], jh["at_bound"] or "none")


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
