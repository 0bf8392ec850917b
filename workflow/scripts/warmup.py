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
        cache = numba.config.CACHE_DIR or "(beside the sources: __pycache__)"
        log.info("DEM kernels compiled or loaded from cache in %.1f s; numba cache: %s", seconds, cache)
        write_json(snakemake.output.flag, {
            "tiresnow_version": tiresnow.__version__, "numba_version": numba.__version__,
            "wall_time_s": seconds, "numba_cache_dir": numba.config.CACHE_DIR, "dem": snakemake.params.dem,
        })


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
