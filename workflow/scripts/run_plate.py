"""Rule plate_run: one plate-sinkage DEM run. The rig writes timeseries.csv, summary.json and
recording.rrd into the run directory, each atomically."""

from pathlib import Path

from _helpers import logged, rig_cfg, set_threads, study

RULE = "plate_run"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.artifacts import read_bed
        from tiresnow.rigs import run_plate_test

        cfg = rig_cfg(snakemake)
        set_threads(snakemake.threads)
        p = snakemake.params
        bed = read_bed(snakemake.input.bed, study(snakemake), rig="plate")
        out_dir = Path(snakemake.output.summary).parent
        s = run_plate_test(cfg, bed, p.radius_m, p.load_N, out_dir, progress=True)
        log.info("plate r = %g m, F = %g N: sinkage %.2f mm, equilibrium %s, %.0f s wall",
                 p.radius_m, p.load_N, 1e3 * s["sinkage_m"], s["equilibrium"], s["wall_time_s"])
        missing = [f for f in snakemake.output if not Path(f).is_file()]
        if missing:
            raise RuntimeError(f"the plate rig did not write {missing}")


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
