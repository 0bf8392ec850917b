"""Rule pack_shear_bed: pack, settle and bond the shear-box bed; save it (.npz) and its description (.json)."""

import time

from _helpers import atomic_path, logged, rig_cfg, set_threads, stamped, write_json

RULE = "pack_shear_bed"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.artifacts import provenance
        from tiresnow.rigs.shear import make_shear_bed
        from tiresnow.rigs.runlock import hold_file

        cfg = rig_cfg(snakemake)
        set_threads(snakemake.threads)
        # one writer per bed (.<name>.lock beside it), before the packing
        with hold_file(snakemake.output.bed):
            t0 = time.perf_counter()
            bed = make_shear_bed(cfg)
            wall = time.perf_counter() - t0
            with atomic_path(snakemake.output.bed) as tmp:
                bed.save(tmp, provenance=provenance("bed", cfg, rig="shear"))
            info = {"rig": "shear", "seed": int(bed.seed), "size_m": list(bed.size), "height_m": float(bed.height),
                    "n_particles": int(bed.n_particles), "n_bonds": int(len(bed.bond_pairs)),
                    "surface_height_m": bed.surface_height, "packing_fraction": bed.packing_fraction(),
                    "bulk_density_kg_m3": bed.bulk_density(), "settle_time_s": float(bed.settle_time),
                    "wall_time_s": wall}
            write_json(snakemake.output.info, stamped(info, snakemake, "bed_info", rig="shear"))
            log.info("shear bed: %d grains, %d bonds, bulk density %.0f kg/m^3, %.1f s",
                     info["n_particles"], info["n_bonds"], info["bulk_density_kg_m3"], wall)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
