"""tiresnow.dem — a verified, fast Hertz–Mindlin DEM of snow in numba.

Modules, each one idea (read top to bottom):

- :mod:`~tiresnow.dem.materials`   Material, pair mixing, Rayleigh time step
- :mod:`~tiresnow.dem.contact`     Hertz–Mindlin + rolling (CDT / EPSD) + SJKR cohesion, one contact
- :mod:`~tiresnow.dem.bonds`       parallel bonds (sintered necks), creation and breakage
- :mod:`~tiresnow.dem.geometry`    planes and rounded cylinders: distances and normals
- :mod:`~tiresnow.dem.bodies`      rigid bodies (disk, wheel) with prescribed or free DOFs
- :mod:`~tiresnow.dem.neighbors`   cell grid + Verlet lists with skin and history transfer
- :mod:`~tiresnow.dem.forces`      the force loops (pairs, walls, bodies, bonds), per-chunk buffers
- :mod:`~tiresnow.dem.integrator`  velocity Verlet, list upkeep, health checks (compiled loop)
- :mod:`~tiresnow.dem.simulation`  the Simulation object and its run loop with updaters and observers
- :mod:`~tiresnow.dem.timestep`    the time-step policy (stable limit, default, check)
- :mod:`~tiresnow.dem.sintering`   pressure sintering, an updater (it adds bonds during a run)
- :mod:`~tiresnow.dem.checkpoint`  the whole engine state saved and restored to the bit
- :mod:`~tiresnow.dem.observers`   time-series probe, progress line
- :mod:`~tiresnow.dem.quantities`  energies and other measurements
- :mod:`~tiresnow.dem.packing`     settled, bonded snow beds; save/load (npz)

Quick use (SI units)::

    import tiresnow.dem as dem
    snow = dem.Material(young_modulus=1e8, poisson_ratio=0.3, density=600.0, restitution=0.3,
                        friction=0.5, rolling_friction=0.1, cohesion_energy_density=0.0)
    sim = dem.Simulation(materials=[snow], gravity=(0, 0, -9.81), dt=None)
    idx = sim.add_spheres(positions, radii, material=0)
    sim.add_plane(point=(0, 0, 0), normal=(0, 0, 1), material=0)
    plate = sim.add_body(dem.disk(0.1, 0.02, material=0, free=(False, False, True, False, False, False),
                                  load=(0, 0, -1000.0, 0, 0, 0), mass=5.0))
    sim.add_observer(dem.ProgressLine(), every=1000)
    sim.run(0.1)
    sim.positions, sim.body(plate).contact_force, sim.dt, sim.time
"""

from . import _numba  # noqa: F401  (sets the threading layer before any kernel runs)
from .bodies import RigidBody, disk, wheel
from .bonds import BondModel
from .materials import ContactTable, Material, contact_table, rayleigh_timestep
from .observers import ProgressLine, TimeSeriesProbe
from .simulation import BodyView, HealthError, Simulation

__all__ = ["Material", "ContactTable", "contact_table", "rayleigh_timestep", "BondModel",
           "RigidBody", "disk", "wheel", "Simulation", "BodyView", "HealthError", "ProgressLine",
           "TimeSeriesProbe"]
