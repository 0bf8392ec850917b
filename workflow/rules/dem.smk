# DEM stage 1: compile the kernels once, then pack the snow beds (one per bed kind / repeat seed).


rule warmup:
    """Compile every DEM kernel into numba's on-disk cache before any DEM job starts, so that
    parallel jobs load the cache instead of racing to write it. DEM rules take its flag as an
    ancient() input: re-running the warm-up never invalidates finished runs."""
    output:
        flag=WARMUP,
    log:
        f"{LOGS}/warmup.log",
    benchmark:
        f"{BENCH}/warmup.tsv"
    threads: 1
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["bed_runtime_min"],
    params:
        dem=config["dem"],
    conda:
        ENV
    script:
        "../scripts/warmup.py"


rule pack_plate_bed:
    """A plate-test snow bed, shared by every plate run on it: 'standard' (seed plate_test.seed),
    'standard-r<k>' (seed + k), 'deep' (the control bed twice as deep), 'tiredepth' (the tire bed's
    depth, for the like-for-like Bekker law)."""
    input:
        warmup=ancient(WARMUP),
    output:
        bed=f"{RDIR}/beds/plate_{{bed}}.npz",
        info=f"{RDIR}/beds/plate_{{bed}}.json",
    log:
        f"{LOGS}/pack_plate_bed/{{bed}}.log",
    benchmark:
        f"{BENCH}/pack_plate_bed/{{bed}}.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["bed_runtime_min"],
    params:
        cfg=rig_config("plate_bed"),
        rig="plate",
        deep=lambda w: plate_bed_params(w.bed)[0],
        depth_m=lambda w: plate_bed_params(w.bed)[1],
        bed_repeat=lambda w: plate_bed_params(w.bed)[2],
        bed_name=lambda w: w.bed,
        repeat=None,
    conda:
        ENV
    script:
        "../scripts/pack_bed.py"


rule pack_tire_bed:
    """The tire-test snow bed of one repeat (seed tire_test.seed + repeat), shared by every
    (load, slip) cell of that repeat."""
    input:
        warmup=ancient(WARMUP),
    output:
        bed=f"{RDIR}/beds/tire_rep{{repeat}}.npz",
        info=f"{RDIR}/beds/tire_rep{{repeat}}.json",
    log:
        f"{LOGS}/pack_tire_bed/rep{{repeat}}.log",
    benchmark:
        f"{BENCH}/pack_tire_bed/rep{{repeat}}.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["bed_runtime_min"],
    params:
        cfg=rig_config("tire_bed"),
        rig="tire",
        deep=False,
        repeat=lambda w: int(w.repeat),
    conda:
        ENV
    script:
        "../scripts/pack_bed.py"
