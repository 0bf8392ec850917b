"""Rule fit_unloading: Wong's unloading modulus k_u = k_0 + A_u z_u over the plate unload steps."""

from _helpers import logged, read_table, stamped, write_json

RULE = "fit_unloading"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis.unloading_fit import fit_unloading_modulus

        plates = read_table(snakemake, snakemake.input.table, "plate_runs")
        bed = snakemake.params.bed  # the plate bed the models' Bekker law comes from
        used = plates[(plates["bed"] == bed) & plates["equilibrium"] & plates["unload_equilibrium"].astype(bool)]
        fit = fit_unloading_modulus(used["sinkage_m"], used["unloading_modulus_Pa_m"], snakemake.params.confidence)
        fit["n_runs"] = int(len(plates[plates["bed"] == bed]))
        fit["left_out"] = [f"r = {r.plate_radius_m:g} m, {r.load_N:g} N" for r in plates.itertuples()
                           if r.bed == bed and not (r.equilibrium and bool(r.unload_equilibrium))]
        fit["bed"] = bed
        write_json(snakemake.output.fit, stamped(fit, snakemake, "unloading_fit"))
        log.info("k_u: mean %.3g Pa/m, k0 %.3g, A_u %.3g (%s), %d runs", fit["mean_Pa_m"], fit["k0_Pa_m"],
                 fit["A_u_Pa_m2"], fit["model"], fit["n"])


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
