"""Rule fit_response_surface: the power-law and coded quadratic response surfaces of steady sinkage,
fitted once (JSON, read by the export, the figures and the summary) + the statsmodels summaries as text."""

import pandas as pd

from _helpers import logged, read_table, stamped, write_json, write_text

RULE = "fit_response_surface"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis import study

        runs = read_table(snakemake, snakemake.input.table, "steady_state")
        surf = study.fit_surfaces(runs, confidence=snakemake.params.confidence)
        p, q = surf["power_law"], surf["quadratic"]
        write_json(snakemake.output.fit, stamped(study.surfaces_to_dict(surf), snakemake, "surface_fit"))
        lines = ["Power law h = a Fz^b (1 - c s)   [h in m, Fz in N]  (scipy curve_fit, t intervals, "
                 f"{p.covariance_type} covariance over {surf['n_clusters']} repeat(s))", "",
                 f"{'param':<6}{'estimate':>14}{'std err':>12}{'ci low':>14}{'ci high':>14}{'p':>12}"]
        for k in ("a", "b", "c"):
            lo, hi = p.ci[k]
            lines.append(f"{k:<6}{getattr(p, k):>14.6g}{p.stderr[k]:>12.4g}{lo:>14.6g}{hi:>14.6g}{p.p_values[k]:>12.3g}")
        lines += [f"R^2 = {p.r_squared:.4f}, adjusted {p.adj_r_squared:.4f}, RMSE = {p.rmse * 1e3:.3f} mm, "
                  f"n = {p.n_obs}", f"paper: {study.PAPER['power_law']} (units of h not stated)", "",
                  "Quadratic response surface (statsmodels OLS on factors coded to [-1, 1])", ""]
        if q is None:
            lines.append(f"skipped: {surf['quadratic_skipped']}")
        else:
            lines += [f"coding (centre, half-range): load {q.load_coding}, slip {q.slip_coding}; "
                      f"covariance {q.covariance_type}; condition number {q.condition_number:.3g}", "",
                      q.summary, "", "Type-II ANOVA (coded fit)", q.anova.to_string(), "",
                      "Physical coefficients (h [m], load [N], slip [-]) and standard errors:",
                      pd.DataFrame({"coef": q.physical_params, "std err": q.physical_stderr}).to_string()]
        write_text(snakemake.output.text, "\n".join(lines) + "\n")
        log.info("power law a = %.4g, b = %.4f, c = %.4f, R^2 = %.4f", p.a, p.b, p.c, p.r_squared)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
