"""Rule fit_bekker: Bekker k_c, k_phi, n with intervals from the plate runs (JSON + a readable
fit summary)."""

import pandas as pd

from _helpers import logged, write_json, write_text

RULE = "fit_bekker"


def report_text(cal, plates):
    f, c = cal["fit"], cal["checks"]
    lines = [
        "Bekker pressure-sinkage law p = (k_c/r + k_phi) z^n, fitted to plate sinkage (NLS in z)",
        f"runs used: {cal['n_used']} of {cal['n_runs']} standard-bed runs (equilibrium only)", "",
        f"{'param':<8}{'estimate':>14}{'std err':>14}{'ci low':>14}{'ci high':>14}  unit",
    ]
    for k in ("k_c", "k_phi", "n"):
        lo, hi = f["ci"][k]
        lines.append(f"{k:<8}{f[k]:>14.6g}{f['stderr'][k]:>14.4g}{lo:>14.6g}{hi:>14.6g}  {f['units'][k]}")
    lines += ["", f"R^2 = {f['r_squared']:.4f}, RMSE = {f['rmse_m'] * 1e3:.3f} mm, dof = {f['dof']}, "
              f"confidence = {f['confidence']}",
              f"max sinkage / bed depth = {c['max_relative_sinkage']:.3f} (below 1/2: {c['below_half_depth']})",
              f"rises with load: {c['rises_with_load']}", f"falls with radius: {c['falls_with_radius']}", ""]
    for d in cal["deep_control"]:
        lines.append(f"deep-bed control: {d}")
    used = plates[(plates["bed"] == "standard") & plates["equilibrium"]]
    lines += ["", "residuals (observed - fitted sinkage):"]
    for row, res in zip(used.itertuples(), f["residuals_m"]):
        lines.append(f"  r = {row.plate_radius_m:g} m  F = {row.load_N:g} N  z = {row.sinkage_m * 1e3:8.3f} mm"
                     f"  residual = {res * 1e3:+.3f} mm")
    return "\n".join(lines) + "\n"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis import study

        plates = pd.read_csv(snakemake.input.table)
        cal = study.calibrate_bekker(plates, confidence=snakemake.params.confidence)
        write_json(snakemake.output.fit, cal)
        write_text(snakemake.output.text, report_text(cal, plates))
        f = cal["fit"]
        log.info("k_c = %.4g, k_phi = %.4g, n = %.4g, R^2 = %.4f", f["k_c"], f["k_phi"], f["n"], f["r_squared"])


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
