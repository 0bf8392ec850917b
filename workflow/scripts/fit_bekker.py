"""Rule fit_bekker: Bekker k_c, k_phi, n with intervals from the plate runs: the paper-protocol
beds (bekker.json, bootstrapped over beds when there are >= 3) and, when the study has it, the bed of
the tire bed's depth (bekker_tiredepth.json); plus a readable fit summary."""

import pandas as pd

from _helpers import logged, read_table, stamped, write_json, write_text

RULE = "fit_bekker"


def report_text(cal, plates):
    f, c = cal["fit"], cal["checks"]
    lines = [
        f"Bekker pressure-sinkage law p = (k_c/r + k_phi) z^n, fitted to plate sinkage (NLS in z): {cal['kind']} "
        f"bed(s) {cal['beds']}, {cal['bed_depth_m']:g} m deep",
        f"runs used: {cal['n_used']} of {cal['n_runs']} (equilibrium only); intervals: {f['interval_source']}", "",
        f"{'param':<8}{'estimate':>14}{'std err':>14}{'ci low':>14}{'ci high':>14}  unit",
    ]
    ci = f["between_beds"]["ci"] if f.get("between_beds") else f["ci"]
    se = f["between_beds"]["stderr"] if f.get("between_beds") else f["stderr"]
    for k in ("k_c", "k_phi", "n"):
        lo, hi = ci[k]
        lines.append(f"{k:<8}{f[k]:>14.6g}{se[k]:>14.4g}{lo:>14.6g}{hi:>14.6g}  {f['units'][k]}")
    lines += ["", f"R^2 = {f['r_squared']:.4f}, RMSE = {f['rmse_m'] * 1e3:.3f} mm, dof = {f['dof']}, "
              f"confidence = {f['confidence']}",
              f"max sinkage / bed depth = {c['max_relative_sinkage']:.3f} (below 1/2: {c['below_half_depth']})",
              f"rises with load: {c['rises_with_load']}", f"falls with radius: {c['falls_with_radius']}",
              f"bootstrap over beds: {f.get('bootstrap')}",
              f"per-bed fits: {(f.get('between_beds') or {}).get('per_bed')}",
              f"systematics (not in the intervals): {cal['systematics']}", ""]
    for d in cal["deep_control"]:
        lines.append(f"deep-bed control: {d}")
    used = plates[(plates["bed_kind"] == cal["kind"]) & plates["equilibrium"]]
    lines += ["", "residuals (observed - fitted sinkage):"]
    for row, res in zip(used.itertuples(), f["residuals_m"]):
        lines.append(f"  {row.bed:<12} r = {row.plate_radius_m:g} m  F = {row.load_N:g} N  z = {row.sinkage_m * 1e3:8.3f} mm"
                     f"  residual = {res * 1e3:+.3f} mm")
    return "\n".join(lines) + "\n"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis import study

        p = snakemake.params
        plates = study.plate_table(read_table(snakemake, snakemake.input.table, "plate_runs").to_dict("records"))
        kw = dict(confidence=p.confidence, bootstrap=p.bootstrap, resolution_bias=p.resolution_bias)
        cal = study.calibrate_bekker(plates, kind="standard", **kw)
        write_json(snakemake.output.fit, stamped(cal, snakemake, "bekker_fit"))
        text = report_text(cal, plates)
        if "tiredepth" in snakemake.output.keys():
            like = study.calibrate_bekker(plates, kind="tiredepth", **kw)
            write_json(snakemake.output.tiredepth, stamped(like, snakemake, "bekker_fit"))
            text += "\n" + report_text(like, plates)
            log.info("tire-depth bed: k_c = %.4g, k_phi = %.4g, n = %.4g", like["fit"]["k_c"], like["fit"]["k_phi"],
                     like["fit"]["n"])
        write_text(snakemake.output.text, text)
        f = cal["fit"]
        log.info("k_c = %.4g, k_phi = %.4g, n = %.4g, R^2 = %.4f", f["k_c"], f["k_phi"], f["n"], f["r_squared"])


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
