"""Rule predict_traction: Wong-Reece and brush traction against the DEM, controller curves,
saturation slips, the rear-arc comparison and the summary.md section."""

import pandas as pd

from _helpers import logged, read_fit, read_table, write_csv, write_json, write_text

RULE = "predict_traction"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.analysis import study, traction

        i, p = snakemake.input, snakemake.params
        cells = read_table(snakemake, i.cells, "steady_cells")
        soil = study.bekker_params(read_fit(snakemake, i.bekker, "bekker_fit"))
        shear = read_fit(snakemake, i.shear, "shear_fit")
        fit = traction.shear_fit_from_dict(shear["janosi_hanamoto"])
        r, b, mu_i = p.tire["radius_m"], p.tire["width_m"], p.interface_friction
        pred = traction.predict_traction(cells, soil, fit.params(), radius=r, width=b, interface_friction=mu_i)
        err = traction.traction_errors(pred, cells)
        curves = traction.traction_curves(cells, soil, fit, radius=r, width=b, confidence=p.confidence,
                                          interface_friction=mu_i)
        sat = traction.saturation_slips(curves, cells, fit, radius=r, width=b, interface_friction=mu_i)
        write_csv(snakemake.output.predictions, pred)
        write_csv(snakemake.output.errors, err)
        write_csv(snakemake.output.summary, traction.traction_error_summary(err))
        write_csv(snakemake.output.curves, curves)
        write_csv(snakemake.output.saturation, sat)
        rear = choice = ku = None
        if "unloading" in i.keys():
            ku = read_fit(snakemake, i.unloading, "unloading_fit")
            comp = traction.rear_arc_comparison(cells, soil, ku, radius=r, width=b)
            choice = traction.rear_arc_choice(comp)
            rear = comp
            write_csv(snakemake.output.rear, comp)
        else:
            write_csv(snakemake.output.rear, pd.DataFrame(columns=["model"]))
            choice = {"supported_model": None, "reason": "plate_test.unload.enabled is false: no k_u measured"}
        write_json(snakemake.output.choice, choice)
        write_text(snakemake.output.section, traction.traction_markdown(
            shear=shear, errors=err, saturation=sat, rear=choice if rear is not None else None, ku_fit=ku) + "\n")
        log.info("traction errors: %s", traction.traction_error_summary(err).to_dict(orient="records"))
        log.info("rear arc: %s", choice)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
