# Calibration: plate-sinkage runs per (radius, load) and the Bekker fit.


rule plate_run:
    """One plate-sinkage DEM run: the disk of radius {radius} m under a ramped dead load of {load} N
    on the {bed} bed, until equilibrium or plate_test.max_time_s."""
    input:
        bed=f"{RDIR}/beds/plate_{{bed}}.npz",
        warmup=ancient(WARMUP),
    output:
        **run_outputs(PLATE_RUN),
    log:
        f"{LOGS}/plate_run/{{bed}}_radius{{radius}}m_load{{load}}N.log",
    benchmark:
        f"{BENCH}/plate_run/{{bed}}_radius{{radius}}m_load{{load}}N.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["plate_runtime_min"],
    params:
        cfg=rig_config("plate"),
        radius_m=lambda w: design_value("plate_test.radii_m", w.radius),
        load_N=lambda w: design_value("plate_test.loads_N", w.load),
    conda:
        ENV
    script:
        "../scripts/run_plate.py"


rule collect_plate_runs:
    """Every plate run's summary in one table (one row per run, equilibrium flag kept)."""
    input:
        summaries=plate_summaries,
        beds=expand(f"{RDIR}/beds/plate_{{bed}}.json", bed=plate_beds()),
    output:
        table=f"{RDIR}/calibration/plate_runs.csv",
    log:
        f"{LOGS}/collect_plate_runs.log",
    benchmark:
        f"{BENCH}/collect_plate_runs.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        kind="plate",
    conda:
        ENV
    script:
        "../scripts/collect_runs.py"


rule fit_bekker:
    """Bekker k_c, k_phi, n with confidence intervals from the standard-bed runs at equilibrium,
    plus the floor checks and the deep-bed control."""
    input:
        table=f"{RDIR}/calibration/plate_runs.csv",
    output:
        fit=f"{RDIR}/calibration/bekker.json",
        text=f"{RDIR}/calibration/bekker_fit.txt",
    log:
        f"{LOGS}/fit_bekker.log",
    benchmark:
        f"{BENCH}/fit_bekker.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        confidence=config["analysis"]["confidence"],
    conda:
        ENV
    script:
        "../scripts/fit_bekker.py"
