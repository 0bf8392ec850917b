"""Rule tire_drop: the tire dropped and settled under one load on the bed of one repeat, saved
as the checkpoint (written atomically) that every slip's tire_run of this (load, repeat) starts from."""

from _helpers import logged, rig_cfg, set_threads, study

RULE = "tire_drop"


def main(snakemake):
    with logged(snakemake) as log:
        import time

        from tiresnow.artifacts import read_bed
        from tiresnow.rigs import drop_tire

        cfg = rig_cfg(snakemake)
        set_threads(snakemake.threads)
        p = snakemake.params
        bed = read_bed(snakemake.input.bed, study(snakemake), rig="tire")
        t = time.perf_counter()
        n = drop_tire(cfg, bed, p.load_N, p.repeat, snakemake.output.drop, progress=True)
        log.info("tire drop Fz = %g N, repeat %d: %d steps, %.0f s wall", p.load_N, p.repeat, n,
                 time.perf_counter() - t)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
