# Recalibrating the snow to a measured one (calibration.*): `snakemake --cores 2 calibrate_snow`,
# its own target, not part of the default study.
#
# A Bayesian search in rounds of calibration.search.batch evaluations, each round three kinds of
# job: calibration_ask (the optimiser proposes the round's parameter sets from the state so far),
# calibration_evaluate (one job per evaluation: its bed, every target plate run, the misfit; they
# run in parallel), calibration_tell (the round's results appended to the state, one progress line
# per evaluation); with calibration.search.polish the last round is one evaluation, the Gauss-Newton
# step to the linearised optimum. The rounds are a static chain of files, so an interrupted search resumes where
# it stopped, and a larger calibration.search.evaluations reuses the rounds before the polish step.

rule calibration_bed:
    """The calibration bed packed once with the configured snow; every evaluation re-bonds it with its
    own bond parameters (only when every moving parameter is a bond or neck key; else each packs its own)."""
    input:
        warmup=ancient(WARMUP),
    output:
        bed=f"{CAL_DIR}/bed.npz",
        info=f"{CAL_DIR}/bed.json",
    log:
        f"{CAL_LOGS}/bed.log",
    benchmark:
        f"{BENCH}/snow_calibration/{CAL['name']}/bed.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["bed_runtime_min"],
    params:
        cfg=CAL_RIG,
        rig="plate",
        deep=False,
        repeat=0,
    conda:
        ENV
    script:
        "../scripts/pack_bed.py"


rule calibration_ask:
    """Round {cround}: the optimiser's parameter sets, from the state after the rounds before."""
    input:
        state=cal_previous_state,
    output:
        ask=f"{CAL_DIR}/round{{cround}}/ask.json",
    log:
        f"{CAL_LOGS}/round{{cround}}_ask.log",
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        search=cal_search_params(),
        n=lambda w: cal_round_size(w.cround),
        polish_step=lambda w: CAL["search"]["polish"] and int(w.cround) == CAL_ROUNDS - 1,
    conda:
        ENV
    script:
        "../scripts/calibration_ask.py"


rule calibration_evaluate:
    """Evaluation {ceval} of round {cround}: the candidate's bed, the plate rig at every target point,
    the misfit (plate runs under round{cround}/eval{ceval}/)."""
    input:
        ask=f"{CAL_DIR}/round{{cround}}/ask.json",
        bed=[f"{CAL_DIR}/bed.npz"] if CAL_SHARED_BED else [],
        warmup=ancient(WARMUP),
    output:
        evaluation=f"{CAL_DIR}/round{{cround}}/eval{{ceval}}.json",
    log:
        f"{CAL_LOGS}/round{{cround}}_eval{{ceval}}.log",
    benchmark:
        f"{BENCH}/snow_calibration/{CAL['name']}/round{{cround}}_eval{{ceval}}.tsv"
    threads: DEM_THREADS
    resources:
        mem_mb=RES["dem_mem_mb"],
        runtime=RES["plate_runtime_min"],
    params:
        cfg=CAL_RIG,
        calibration={k: CAL[k] for k in ("target", "density_weight", "parameters", "max_settlement_fraction")},
    conda:
        ENV
    script:
        "../scripts/calibration_evaluate.py"


rule calibration_tell:
    """Round {cround}'s evaluations told to the optimiser: the state after it (one progress line per
    evaluation: k of N, its misfit, the best so far)."""
    input:
        state=cal_previous_state,
        ask=f"{CAL_DIR}/round{{cround}}/ask.json",
        evaluations=cal_round_evaluations,
    output:
        state=f"{CAL_DIR}/round{{cround}}/state.json",
    log:
        f"{CAL_LOGS}/round{{cround}}_tell.log",
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        search=cal_search_params(),
    conda:
        ENV
    script:
        "../scripts/calibration_tell.py"


rule calibration_report:
    """The calibrated snow as a preset overlay, the fit report (measured against DEM pressure-sinkage,
    misfit, parameter values with sensitivities and intervals, evaluations used) and its figure."""
    input:
        state=f"{CAL_DIR}/round{CAL_ROUNDS - 1}/state.json",
    output:
        preset=CAL_PRESET,
        fit=f"{CAL_DIR}/fit.json",
        report=f"{CAL_DIR}/fit_report.md",
        figure=f"{CAL_DIR}/pressure_sinkage.png",
    log:
        f"{CAL_LOGS}/report.log",
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        cfg=CAL_RIG,
        calibration=CAL,
        preset_name=f"calibrated_{CAL['name']}",
        confidence=config["analysis"]["confidence"],
        dpi=config["figures"]["dpi"],
    conda:
        ENV
    script:
        "../scripts/calibration_report.py"


rule calibrate_snow:
    """Target: the calibrated snow preset and its fit report (not part of the default study)."""
    input:
        rules.calibration_report.output,
