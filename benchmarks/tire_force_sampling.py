"""How well the tire rig's sampled vertical force measures the force the snow carries.

The rig's ``vertical_force_N`` is the mean of the tire's contact force *at* the probe instants
(every ``dem.output_interval_s``); ``vertical_force_balance_N`` is the time average over the same
window from the tire's momentum balance (load, damper, inertia; ``tiresnow.rigs.tire``). This
script runs one tire cell (the same simulation as ``run_tire_test``'s) with the contact force
recorded at *every* step and prints, over the last ``--window`` seconds of the drive:

* the step average (trapezoid of the per-step force: the impulse the tread received) beside the
  momentum balance and the load;
* the mean of the samples at the rig's probe steps, and at every other phase of the probe grid
  (min / median / max over the ``every`` possible offsets; their mean is the step average);
* the force averaged by phase inside the pressure-sintering cycle (``snow.pressure_sintering.interval_s``,
  the probe's interval by default): a force that rises and relaxes with each sintering search is
  read at one fixed phase of it by the probe.

    NUMBA_NUM_THREADS=1 python benchmarks/tire_force_sampling.py --set snow.young_modulus_Pa=1e8 ... \\
        --load 5000 --slip 0.05 [--bed-dir DIR] [--repeat 0]

Same ``--set`` and ``--bed-dir`` conventions as ``benchmarks/snow_scan.py`` (the same beds).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from snow_scan import cached_bed, parse_set  # noqa: E402

from tiresnow.config import ConfigError, merge
from tiresnow.checks import check_fidelity, load_config  # noqa: E402
from tiresnow.rigs import make_tire_bed  # noqa: E402
from tiresnow.rigs.snow import tire_geometry  # noqa: E402
from tiresnow.rigs.tire import RAMP_S, build_tire_simulation, interval_vertical_force  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", type=parse_set, action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--load", type=float, default=5000.0, help="dead load [N]")
    ap.add_argument("--slip", type=float, default=0.05)
    ap.add_argument("--repeat", type=int, default=0)
    ap.add_argument("--window", type=float, default=0.1, help="last seconds of the drive analysed")
    ap.add_argument("--bed-dir", metavar="DIR")
    ap.add_argument("--save", metavar="FILE", help="keep the per-step rows (time, Fz, sinkage, v_z) in this .npz")
    args = ap.parse_args(argv)
    overrides = {}
    for s in args.set:
        overrides = merge(overrides, s)
    try:
        cfg = load_config(overrides=overrides)
        check_fidelity(cfg)
    except ConfigError as err:
        sys.exit(f"tire_force_sampling: {err}")
    t_cfg = cfg["tire_test"]
    if not 0 < args.window <= t_cfg["travel_m"] / t_cfg["speed_m_s"]:
        sys.exit(f"tire_force_sampling: --window must be in (0, {t_cfg['travel_m'] / t_cfg['speed_m_s']:g}] s "
                 f"(the drive), got {args.window}")
    numba.set_num_threads(1)
    bed = cached_bed(args.bed_dir, cfg, f"tire{args.repeat}", lambda: make_tire_bed(cfg, args.repeat))
    sim, tire, share = build_tire_simulation(cfg, bed, args.load, args.slip)
    r, _ = tire_geometry(cfg)
    surface = bed.surface_height
    rows = []

    def every_step(s):
        b = s.body(tire)
        rows.append((s.time, share * b.contact_force[2], surface - (b.position[2] - r), b.velocity[2],
                     share * b.tangential_force[0], -share * b.normal_force[0]))

    sim.add_observer(every_step, every=1)
    duration = t_cfg["drop_time_s"] + RAMP_S + t_cfg["travel_m"] / t_cfg["speed_m_s"]
    wall = time.perf_counter()
    sim.run_steps(int(round(duration / sim.dt)))
    wall = time.perf_counter() - wall
    t, fc, h, v, tr, rx = map(np.asarray, zip(*rows))
    if args.save:
        np.savez(args.save, time_s=t, vertical_force_N=fc, sinkage_m=h, vertical_velocity_m_s=v, traction_N=tr,
                 motion_resistance_N=rx, dt_s=sim.dt)
    k_step = np.arange(1, len(t) + 1)  # the step each row ends
    probe_every = max(1, int(round(cfg["dem"]["output_interval_s"] / sim.dt)))
    ps = cfg["snow"]["pressure_sintering"]
    sinter_every = max(1, int(round(ps["interval_s"] / sim.dt))) if ps["pressure_Pa"] > 0 else None

    lo = int(np.searchsorted(t, t[-1] - args.window))
    lo += (-k_step[lo]) % probe_every  # start on a probe step: the window spans whole probe intervals
    w = slice(lo, len(t))
    step_avg = float(np.mean(0.5 * (fc[lo:-1] + fc[lo + 1:])))
    grid = np.arange(lo, len(t), probe_every)  # the rig's probe steps in the window
    bal = interval_vertical_force(cfg, args.load, {"time_s": t[grid], "sinkage_m": h[grid],
                                                   "vertical_velocity_m_s": v[grid]})
    phases = []
    for off in range(probe_every):
        sel = np.arange(lo + off, len(t), probe_every)
        phases.append(float(np.mean(fc[sel])))
    phases = np.asarray(phases)
    rig = fc[grid]
    print(f"tire Fz={args.load:g} N s={args.slip:g} repeat {args.repeat}: {len(t)} steps, dt {sim.dt:.3e} s, "
          f"{sim.bonds_sintered_total} sintered, {sim.bonds_broken_total} broken [{wall:.0f} s]")
    print(f"window: last {t[-1] - t[lo]:.4f} s ({len(t) - lo} steps, {len(rig)} probe samples)")
    print(f"  step average (impulse / time)       {step_avg:8.1f} N  ({100 * (step_avg / args.load - 1):+.2f} % of the load)")
    print(f"  momentum balance over the window     {np.nanmean(bal[1:]):8.1f} N")
    print(f"  probe samples (the rig's phase)      {rig.mean():8.1f} N  ({100 * (rig.mean() / args.load - 1):+.2f} %)")
    print(f"  samples at the other phases: min {phases.min():.1f}  median {np.median(phases):.1f}  "
          f"max {phases.max():.1f} N; {np.mean(phases < step_avg):.0%} of them below the step average")
    print(f"  per-step force: SD {fc[w].std():.0f} N, skewness "
          f"{float(np.mean((fc[w] - fc[w].mean()) ** 3) / fc[w].std() ** 3):+.2f}, "
          f"p1 / p50 / p99 {np.percentile(fc[w], 1):.0f} / {np.percentile(fc[w], 50):.0f} / "
          f"{np.percentile(fc[w], 99):.0f} N")
    for name, x in (("traction", tr), ("motion resistance", rx)):
        avg = float(np.mean(0.5 * (x[lo:-1] + x[lo + 1:])))
        print(f"  {name}: step average {avg:.1f} N, probe samples {x[grid].mean():.1f} N "
              f"({100 * (x[grid].mean() / avg - 1):+.2f} %)")
    print(f"  mu_eq = traction / Fz: step averages {np.mean(tr[w]) / np.mean(fc[w]):.4f}, probe samples "
          f"{tr[grid].mean() / fc[grid].mean():.4f}; Rx / Fz: {np.mean(rx[w]) / np.mean(fc[w]):.4f}, "
          f"{rx[grid].mean() / fc[grid].mean():.4f}")
    if sinter_every:
        ph = (k_step[w] % sinter_every) / sinter_every
        bins = np.minimum((ph * 10).astype(int), 9)
        for name, x in (("Fz", fc), ("traction", tr), ("Rx", rx)):
            means = [float(np.mean(x[w][bins == b])) for b in range(10)]
            print(f"  {name} by phase of the {ps['interval_s'] * 1e3:g} ms sintering cycle (0 = the search step, "
                  f"the probe's when the intervals agree), tenths: " + " ".join(f"{m:.0f}" for m in means))


if __name__ == "__main__":
    main()
