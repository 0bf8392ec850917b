"""Rule export_model_card: model_card.json and lookup_table.csv for an EV traction controller."""

import pandas as pd

from _helpers import logged, read_json, write_csv, write_json

RULE = "export_model_card"


def main(snakemake):
    with logged(snakemake) as log:
        import tiresnow
        from tiresnow.analysis import study

        p = snakemake.params
        runs = pd.read_csv(snakemake.input.table)
        cells = pd.read_csv(snakemake.input.cells)
        cal = read_json(snakemake.input.bekker)
        soil = study.bekker_params(cal)
        surf = study.fit_surfaces(runs, confidence=p.confidence)
        table, trends = study.lookup_table(runs, surf, soil, radius=p.tire["radius_m"], width=p.tire["width_m"],
                                           n_loads=p.export["lookup_n_loads"], n_slips=p.export["lookup_n_slips"],
                                           confidence=p.confidence)
        card = study.model_card(cfg=p.cfg, config_hash=p.config_hash, calibration=cal, surfaces=surf, trends=trends,
                                cells=cells, tire=p.tire, version=tiresnow.__version__)
        i = snakemake.input
        if "shear" in i.keys():  # the shear stage (workflow/rules/shear.smk)
            jh = read_json(i.shear)["janosi_hanamoto"]
            card["shear"] = {"janosi_hanamoto": {k: jh[k] for k in ("cohesion_Pa", "friction_angle_rad", "shear_modulus_m",
                                                                     "ci", "r2", "at_bound")},
                             "traction_curves_file": "../analysis/traction_curves.csv",
                             "saturation": pd.read_csv(i.saturation).to_dict("records")}
        if "rear_arc" in i.keys():  # the rear-arc model the comparison supports, with k_u
            card["rear_arc"] = {**read_json(i.rear_arc), "unloading_modulus": read_json(i.unloading)}
        write_csv(snakemake.output.lookup, table)
        write_json(snakemake.output.card, card)
        log.info("model card for run %s (config %s), lookup %d rows", card["run"], p.config_hash[:12], len(table))


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
