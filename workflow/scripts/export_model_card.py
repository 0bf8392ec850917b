"""Rule export_model_card: lookup_table.csv (DEM cells first, models beside them with their errors
and fit-for-use flags), lookup_grid.csv and model_card.json for an EV traction controller. Reads the
fitted surfaces and the model errors; refits nothing but the grid's trends."""

import pandas as pd

from _helpers import logged, read_fit, read_json, read_table, write_csv, write_json

RULE = "export_model_card"


def main(snakemake):
    with logged(snakemake) as log:
        import tiresnow
        from tiresnow.analysis import study

        p, i = snakemake.params, snakemake.input
        runs = read_table(snakemake, i.table, "steady_state")
        cells = read_table(snakemake, i.cells, "steady_cells")
        cal = read_fit(snakemake, i.bekker, "bekker_fit")
        soil = study.bekker_params(cal)
        surf = study.surfaces_from_dict(read_fit(snakemake, i.surface, "surface_fit"))
        errors = pd.read_csv(i.errors_dem)
        threshold = p.export["fit_for_use_max_rel_error"]
        fitness = study.model_fitness(errors, threshold)
        table = study.lookup_table(cells, pd.read_csv(i.predictions), errors, threshold)
        grid, trends = study.lookup_grid(runs, surf, soil, width=p.tire["width_m"], fitness=fitness,
                                         n_loads=p.export["lookup_n_loads"], n_slips=p.export["lookup_n_slips"],
                                         confidence=p.confidence)
        protocol = read_fit(snakemake, i.bekker_protocol, "bekker_fit") if str(i.bekker_protocol) != str(i.bekker) else None
        card = study.model_card(cfg=p.cfg, config_hash=p.config_hash, calibration=cal, surfaces=surf, trends=trends,
                                cells=cells, tire=p.tire, version=tiresnow.__version__, fitness=fitness,
                                rigid_mode=pd.read_csv(i.rigid_mode), calibration_protocol=protocol)
        if "shear" in i.keys():  # the shear stage (workflow/rules/shear.smk)
            jh = read_fit(snakemake, i.shear, "shear_fit")["janosi_hanamoto"]
            card["shear"] = {"janosi_hanamoto": {k: jh[k] for k in ("cohesion_Pa", "friction_angle_rad", "shear_modulus_m",
                                                                     "ci", "r2", "at_bound")},
                             "traction_curves_file": "../analysis/traction_curves.csv",
                             "saturation": pd.read_csv(i.saturation).to_dict("records")}
        if "rear_arc" in i.keys():  # the rear-arc model the comparison supports, with k_u
            card["rear_arc"] = {**read_json(i.rear_arc), "unloading_modulus": read_fit(snakemake, i.unloading, "unloading_fit")}
        write_csv(snakemake.output.lookup, table)
        write_csv(snakemake.output.grid, grid)
        write_json(snakemake.output.card, card)
        bad = card["models"]["not_fit_for_use"]
        log.info("model card for run %s (config %s), lookup %d cells, grid %d rows; not fit for use: %s",
                 card["run"], p.config_hash[:12], len(table), len(grid), ", ".join(bad) or "none")


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
