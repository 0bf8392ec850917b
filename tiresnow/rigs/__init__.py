"""tiresnow.rigs — the study's virtual test rigs on the DEM engine.

- :func:`run_plate_test`  plate-sinkage test (Bekker calibration), :mod:`~tiresnow.rigs.plate`
- :func:`run_plate_staircase`  the plate through its loads in one run, :mod:`~tiresnow.rigs.staircase`
- :func:`run_tire_test`   tire driven over snow at a load and slip (from a shared :func:`drop_tire`
  checkpoint or dropping it itself), :mod:`~tiresnow.rigs.tire`
- :func:`~tiresnow.rigs.oedometer.run_oedometer_test`  confined compression of the snow (not a study
  rule), :mod:`~tiresnow.rigs.oedometer`
- :func:`make_plate_bed`, :func:`make_tire_bed`  the configured snow beds, :mod:`~tiresnow.rigs.snow`
- :func:`~tiresnow.rigs.snowspec.snow_spec`  the snow resolved once: grain and body materials, pair
  overrides, the bed's bond, the frozen base's, the sintered necks', :mod:`~tiresnow.rigs.snowspec`
- the bed's base on its floor (``snow.base``: frictional, rough, frozen), :mod:`~tiresnow.rigs.base`
- :class:`RunRecorder`    rerun recording of a run (writer), :mod:`~tiresnow.rigs.recording`; read back by
  :mod:`~tiresnow.rigs.rrd`, opened by :mod:`~tiresnow.rigs.viewer`, coloured by :mod:`~tiresnow.rigs.colors`
- :func:`warmup`          compile every DEM kernel once (numba on-disk cache)

Each run writes ``timeseries.csv``, ``summary.json`` and ``recording.rrd`` into its directory;
each file appears under its final name only once complete.
"""

from .plate import run_plate_test
from .recording import RunRecorder
from .rrd import summarize_rrd
from .snow import check_fidelity, make_plate_bed, make_tire_bed
from .staircase import run_plate_staircase
from .tire import drop_tire, run_tire_test
from .viewer import view

__all__ = ["run_plate_test", "run_plate_staircase", "run_tire_test", "drop_tire", "make_plate_bed", "make_tire_bed", "check_fidelity",
           "RunRecorder", "summarize_rrd", "view", "warmup"]


def warmup():
    """Compile (or load from cache) every kernel the rigs use, with a tiny bonded bed, a wall and
    a body, for each rolling law. Run once before parallel jobs share the cache."""
    import tiresnow.dem as dem
    from tiresnow.dem.quantities import hertz_energy
    from tiresnow.terramechanics import fast

    for rolling in ("cdt", "epsd", "none"):
        sim = dem.Simulation([dem.Material(cohesion_energy_density=1e3)], rolling_model=rolling,
                             domain=((-1, -1, -1), (1, 1, 1)))
        sim.add_spheres([[0, 0, 0.005], [0.0099, 0, 0.005]], 0.005)
        sim.add_plane((0, 0, 0), (0, 0, 1))
        sim.add_bonds(dem.BondModel())
        sim.add_body(dem.wheel(0.05, 0.02, position=(0, 0, 0.07), velocity=(0, 0, -0.1, 0, 0, 0)))
        sim.run_steps(3)
        hertz_energy(sim)
    fast.improved_forces_fast(0.02, 0.3, 1e5, 1e6, 1.0, 0.3, 0.2)
    fast.improved_sinkage_fast(3000.0, 0.3, 1e5, 1e6, 1.0, 0.3, 0.2)
