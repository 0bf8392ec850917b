"""Rule plot_traction: shear curves, traction against slip, the tire's forces against slip, its
kinematics and (with the unload steps) the rear arc and the unloading modulus."""

import pandas as pd

from _helpers import logged, read_fit, read_series, read_summary, read_table, save_figure

RULE = "plot_traction"


def main(snakemake):
    with logged(snakemake):
        from tiresnow.analysis import traction
        from tiresnow.analysis import traction_figures as tf

        i, o, p = snakemake.input, snakemake.output, snakemake.params
        dpi = p.dpi
        shear = read_fit(snakemake, i.shear, "shear_fit")
        save_figure(tf.shear_curves([read_series(snakemake, f, "shear_run") for f in i.shear_series],
                                    [read_summary(snakemake, f, "shear_run") for f in i.shear_summaries],
                                    shear["janosi_hanamoto"]), o.shear_curves, dpi)
        curves = pd.read_csv(i.curves)
        save_figure(tf.traction_vs_slip(curves, pd.read_csv(i.saturation)), o.traction_vs_slip, dpi)
        save_figure(tf.tire_forces_vs_slip(read_table(snakemake, i.cells, "steady_cells"), pd.read_csv(i.predictions)), o.tire_forces_vs_slip, dpi)
        series = {}
        for (load, slip), path in zip(p.cells, i.tire_series):
            series[(load, slip)] = traction.tire_kinematics(read_series(snakemake, path, "tire_run"), slip, p.tire_test, p.tire["radius_m"])
        save_figure(tf.kinematics(series, p.tire["radius_m"]), o.kinematics, dpi)
        if "rear" in i.keys():
            save_figure(tf.rear_arc(pd.read_csv(i.rear)), o.rear_arc, dpi)
            save_figure(tf.unloading_modulus(read_table(snakemake, i.plates, "plate_runs"),
                                                       read_fit(snakemake, i.unloading, "unloading_fit")), o.unloading_modulus, dpi)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
