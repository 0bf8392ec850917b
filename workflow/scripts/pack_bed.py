"""Rules pack_plate_bed / pack_tire_bed: pack, settle and bond one snow bed; save it (.npz) and
its description (.json: particle count, surface height, packing fraction, bulk density)."""

import time

from _helpers import atomic_path, logged, rig_cfg, set_threads, stamped, write_json

RULE = "pack_plate_bed"


def main(snakemake):
    with logged(snakemake) as log:
        from tiresnow.artifacts import provenance
        from tiresnow.rigs import make_plate_bed, make_tire_bed
        from tiresnow.rigs.runlock import hold_file

        cfg = rig_cfg(snakemake)
        set_threads(snakemake.threads)
        p = snakemake.params
        # one writer per bed (.<name>.lock beside it), before the packing
        with hold_file(snakemake.output.bed):
            t0 = time.perf_counter()
            depth = getattr(p, "depth_m", None)
            if p.rig == "plate":
                bed = make_plate_bed(cfg, deep=bool(p.deep), depth_m=depth,
                                     repeat=int(getattr(p, "bed_repeat", 0) or 0))
            else:
                bed = make_tire_bed(cfg, int(p.repeat), depth_m=depth)
            wall = time.perf_counter() - t0
            with atomic_path(snakemake.output.bed) as tmp:
                bed.save(tmp, provenance=provenance("bed", cfg, rig=p.rig))
            info = {
                "rig": p.rig, "deep": bool(p.deep), "repeat": p.repeat, "seed": int(bed.seed),
                "bed": getattr(p, "bed_name", None),
                "size_m": list(bed.size), "height_m": float(bed.height), "n_particles": int(bed.n_particles),
                "n_bonds": int(len(bed.bond_pairs)), "surface_height_m": bed.surface_height,
                "packing_fraction": bed.packing_fraction(), "bulk_density_kg_m3": bed.bulk_density(),
                "settle_time_s": float(bed.settle_time), "wall_time_s": wall,
            }
            write_json(snakemake.output.info, stamped(info, snakemake, "bed_info", rig=p.rig))
            log.info("bed %s: %d grains, %d bonds, bulk density %.0f kg/m^3, %.1f s",
                     snakemake.output.bed, info["n_particles"], info["n_bonds"], info["bulk_density_kg_m3"], wall)


if "snakemake" not in globals():
    from _helpers import standalone

    snakemake = standalone(RULE)
main(snakemake)
