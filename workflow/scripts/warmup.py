"""Rule warmup: compile every DEM kernel once into numba's on-disk cache; write a flag (JSON)."""

import time

from _helpers import logged, set_threads, write_json

RULE = "warmup"


def main(snakemake):
    with logged(snakemake) as log:
        import numba

        import tiresnow
        from tiresnow.rigs import warmup

        set_threads(snakemake.threads)
        t0 = time.perf_counter()
        warmup()
        seconds = time.perf_counter() - t0
        from tiresnow._kernel_cache import cache_dir

        log.info("DEM kernels compiled or loaded from cache in %.1f s; kernel cache: %s", seconds, cache_dir())
        write_json(snakemake.output.flag, {
            "tiresnow_version": tiresnow.__version__, "numba_version": numba.__version__,
            "wall_time_s": seconds, "kernel_cache_dir": str(cache_dir()), "dem": snakemake.params.dem,
        })


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
