"""Rule calibration_evaluate: one candidate snow of a round: its bed (the shared calibration bed
re-bonded, or packed), the plate rig at every target point, the misfit
(tiresnow.calibration.evaluate.run_evaluation)."""

from pathlib import Path

from _helpers import logged, read_json, rig_cfg, set_threads, write_json

RULE = "calibration_evaluate"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.calibration import target_from_config
        from tiresnow.calibration.evaluate import run_evaluation
        from tiresnow.dem.packing import load_bed

        cfg = rig_cfg(snakemake)
        set_threads(snakemake.threads)
        cal = snakemake.params.calibration
        ask = read_json(snakemake.input.ask)
        j = int(snakemake.wildcards.ceval)
        values = ask["points"][j]
        bed = load_bed(snakemake.input.bed[0]) if snakemake.input.bed else None
        out = Path(snakemake.output.evaluation)
        rec = run_evaluation(cfg, target_from_config(cal), values, out.parent / out.stem, cal["density_weight"],
                             shared_bed=bed, log=log.info, params=cal["parameters"],
                             max_settlement_fraction=cal["max_settlement_fraction"])
        rec.update(round=int(snakemake.wildcards.cround), k_planned=ask["first_k"] + j)
        if rec.get("failed"):  # a bad point for the search (tiresnow.calibration.search), not a failed job
            log.info("evaluation %d failed: %s, %.0f s", rec["k_planned"], rec["failure"], rec["wall_time_s"])
        else:
            log.info("evaluation %d: misfit %.4f, largest sinkage error %.1f %%, bulk density %.0f kg/m^3, %.0f s",
                     rec["k_planned"], rec["misfit"], 100 * rec["max_rel_error"], rec["bulk_density_kg_m3"],
                     rec["wall_time_s"])
        write_json(out, rec)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
