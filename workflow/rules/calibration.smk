# Calibration: the plate-sinkage runs (plate_test.protocol: one load staircase per bed and radius, or a
# dead-load run per bed, radius and load) and the Bekker fit.


rule plate_staircase:
    """One plate load staircase: the disk of radius {radius} m on the {bed} bed through the design's
    loads in rising order, each held to rest (with an unload-reload cycle per step on the bed whose
    runs give Wong's k_u)."""
    input:
        bed=f"{RDIR}/beds/plate_{{bed}}.npz",
        warmup=ancient(WARMUP),
    output:
        **run_outputs(PLATE_STAIRCASE),
    log:
        f"{LOGS}/plate_staircase/{{bed}}_radius{{radius}}m.log",
    benchmark:
        f"{BENCH}/plate_staircase/{{bed}}_radius{{radius}}m.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=lambda w: RES["plate_runtime_min"] * len(staircase_loads(w)),
    params:
        cfg=plate_rig_config,
        radius_m=lambda w: design_value("plate_test.radii_m", w.radius),
        loads_N=staircase_loads,
    conda:
        ENV
    script:
        "../scripts/run_plate.py"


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
        cfg=plate_rig_config,
        radius_m=lambda w: design_value("plate_test.radii_m", w.radius),
        load_N=lambda w: design_value("plate_test.loads_N", w.load),
    conda:
        ENV
    script:
        "../scripts/run_plate.py"


rule collect_plate_runs:
    """Every plate run's summary in one table (one row per bed, radius and load, a staircase's steps
    included; equilibrium flag kept)."""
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
        protocol=PROTOCOL,
    conda:
        ENV
    script:
        "../scripts/collect_runs.py"


rule fit_bekker:
    """Bekker k_c, k_phi, n with confidence intervals from the runs at equilibrium: bekker.json from
    the paper-protocol beds (bootstrapped over beds with >= 3 of them), bekker_tiredepth.json from
    the bed of the tire bed's depth; plus the floor checks, the deep-bed control and the systematics."""
    input:
        table=f"{RDIR}/calibration/plate_runs.csv",
    output:
        **bekker_outputs(),
    log:
        f"{LOGS}/fit_bekker.log",
    benchmark:
        f"{BENCH}/fit_bekker.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        confidence=config["analysis"]["confidence"],
        bootstrap=config["analysis"]["bekker_bootstrap"],
        resolution_bias=config["analysis"]["plate_resolution_bias"],
    conda:
        ENV
    script:
        "../scripts/fit_bekker.py"


# Controls: the tire on a bed twice as deep (one cell, repeat 0's seed), the floor's share under it.


rule pack_tire_control_bed:
    """Repeat 0's tire bed packed twice as deep (tire_test.control_deep_bed)."""
    input:
        warmup=ancient(WARMUP),
    output:
        bed=f"{RDIR}/beds/tire_deep.npz",
        info=f"{RDIR}/beds/tire_deep.json",
    log:
        f"{LOGS}/pack_tire_bed/deep.log",
    benchmark:
        f"{BENCH}/pack_tire_bed/deep.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["bed_runtime_min"],
    params:
        cfg=rig_config("tire_bed"),
        rig="tire",
        deep=True,
        depth_m=2 * config["tire_test"]["bed_depth_m"],
        repeat=0,
    conda:
        ENV
    script:
        "../scripts/pack_bed.py"


rule tire_control_run:
    """The deep-bed tire control: {load} N at slip {slip} on the bed twice as deep."""
    input:
        bed=f"{RDIR}/beds/tire_deep.npz",
        warmup=ancient(WARMUP),
    output:
        **run_outputs(TIRE_CONTROL_RUN),
    log:
        f"{LOGS}/tire_control/load{{load}}N_slip{{slip}}.log",
    benchmark:
        f"{BENCH}/tire_control/load{{load}}N_slip{{slip}}.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["tire_runtime_min"],
    params:
        cfg=rig_config("tire"),
        load_N=lambda w: design_value("tire_test.loads_N", w.load),
        slip=lambda w: design_value("tire_test.slips", w.slip),
        repeat=0,
    conda:
        ENV
    script:
        "../scripts/run_tire.py"


rule collect_tire_controls:
    """The deep-bed tire control against its twin on the study bed (repeat 0)."""
    input:
        controls=tire_control_summaries,
        bed=f"{RDIR}/beds/tire_deep.json",
        table=f"{RDIR}/tire/steady_state.csv",
    output:
        table=f"{RDIR}/tire/controls.csv",
    log:
        f"{LOGS}/collect_tire_controls.log",
    benchmark:
        f"{BENCH}/collect_tire_controls.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    conda:
        ENV
    script:
        "../scripts/collect_tire_controls.py"
