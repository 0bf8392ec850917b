# Analysis: the terramechanics models per cell, the response surfaces, the traction-control export.


rule predict_models:
    """Empirical (Bekker closed form), classical, theoretical (epsilon) and improved (DEM lambda)
    models per cell at the fitted snow; signed errors against the DEM means and against theory."""
    input:
        cells=f"{RDIR}/tire/steady_cells.csv",
        bekker=f"{RDIR}/calibration/bekker.json",
    output:
        predictions=f"{RDIR}/analysis/model_predictions.csv",
        errors_dem=f"{RDIR}/analysis/model_errors_vs_dem.csv",
        errors_theory=f"{RDIR}/analysis/model_errors_vs_theoretical.csv",
        summary=report(
            f"{RDIR}/analysis/error_summary.csv",
            caption="../report/error_summary.rst",
            category="Models",
        ),
        meta=f"{RDIR}/analysis/models.json",
    log:
        f"{LOGS}/predict_models.log",
    benchmark:
        f"{BENCH}/predict_models.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        models=config["models"],
        tire=tire_geometry(),
    conda:
        ENV
    script:
        "../scripts/predict_models.py"


rule fit_response_surface:
    """Steady sinkage on (load, slip): the paper's power law h = a Fz^b (1 - c s) and the full
    quadratic (statsmodels OLS; skipped with a reason when a factor has fewer than 3 levels)."""
    input:
        table=f"{RDIR}/tire/steady_state.csv",
    output:
        fit=f"{RDIR}/analysis/response_surface.json",
        text=f"{RDIR}/analysis/response_surface.txt",
    log:
        f"{LOGS}/fit_response_surface.log",
    benchmark:
        f"{BENCH}/fit_response_surface.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        confidence=config["analysis"]["confidence"],
    conda:
        ENV
    script:
        "../scripts/fit_response_surface.py"


rule export_model_card:
    """What an EV traction controller loads: model_card.json (fitted snow, sinkage surface,
    lambda(Fz, s), mu_eq(s), intervals, validity range, config hash) and a lookup table over (Fz, s)."""
    input:
        table=f"{RDIR}/tire/steady_state.csv",
        cells=f"{RDIR}/tire/steady_cells.csv",
        bekker=f"{RDIR}/calibration/bekker.json",
        **EXPORT_EXTRA,  # shear.smk: shear fit, saturation slips, rear-arc choice, k_u
    output:
        card=f"{RDIR}/export/model_card.json",
        lookup=report(
            f"{RDIR}/export/lookup_table.csv",
            caption="../report/lookup_table.rst",
            category="Traction-control export",
        ),
    log:
        f"{LOGS}/export_model_card.log",
    benchmark:
        f"{BENCH}/export_model_card.tsv"
    threads: 1
    resources:
        mem_mb=RES["analysis_mem_mb"],
    params:
        cfg=config,
        config_hash=CONFIG_HASH,
        tire=tire_geometry(),
        export=config["export"],
        confidence=config["analysis"]["confidence"],
    conda:
        ENV
    script:
        "../scripts/export_model_card.py"
