# tiresnow study defaults. Every key carries its unit in its name (SI); dimensionless keys have none.
# Validated against config/schema.yaml before any job runs. Paper: Gu et al. 2025, WEVJ 16(8) 466.
run: default                      # outputs go to results/{run}/

snow:                             # the DEM snow (grains + sintered bonds)
  particle_radius_m: 0.007        # coarse-graining choice (paper: 0.002 m); see README "Resolution"
  radius_spread: 0.1              # radii uniform in r (1 +- spread)
  density_kg_m3: 600.0            # grain density (paper)
  young_modulus_Pa: 1.0e+7         # grain modulus (paper: 1e8; softened 10x for a 3.2x larger dt)
  poisson_ratio: 0.3
  restitution: 0.3
  friction: 0.5
  rolling_friction: 0.1
  rolling_model: epsd             # cdt | epsd | none (epsd has a true static state)
  rolling_damping: 0.3            # EPSD rolling dashpot ratio
  cohesion_energy_density_J_m3: 2.0e+4   # SJKR cohesion, active while the bed forms
  yield_pressure_Pa: 0.0          # contact yield pressure: crushed grains keep their flat (0: elastic)
  removed_fraction: 0.0           # grains removed before bonding: a porous skeleton (0: settled packing)
  sinter_strength_Pa: 0.0         # neck strength of a crushed contact (0, or < yield_pressure_Pa)
  bonds:                          # parallel (sintered) bonds glued when the bed is made
    enabled: true
    young_modulus_Pa: 1.2e+6       # as glued; pressed contacts then sinter (pressure_sintering below)
    stiffness_ratio: 2.5
    radius_ratio: 0.5
    tensile_strength_Pa: 5.0e+5
    shear_strength_Pa: 5.0e+5
    compressive_strength_Pa: 0.0  # crushing strength (0: bonds never fail in compression)
    damping: 0.2
    gap_tolerance: 0.05
  pressure_sintering:             # bonds formed during a run between pressed grains (docs/calibration.md section 6)
    pressure_Pa: 7.5e+5           # Hertz mean contact pressure at which a pair sinters (0: off); delta/R* ~ 0.1
    young_modulus_Pa: 4.0e+6
    radius_ratio: 0.8
    interval_s: 0.002             # how often pressed contacts are searched
  base:                           # how the bed is held on its floor at z = 0 (tiresnow/rigs/base.py; docs/calibration.md section 7)
    kind: frozen                  # frozen (grains on the floor bonded to it: a road snow cover) | rough (grains on the floor held fixed) | frictional (steel floor, contact.snow_steel)
    strength_Pa: 5.0e+5           # frozen: tensile = shear strength of the base bonds (law and stiffness as snow.bonds)

rubber:                           # tire tread (rigid body; its modulus enters the Hertz E*)
  young_modulus_Pa: 1.0e+7
  poisson_ratio: 0.45
steel:                            # the Bekker plate
  young_modulus_Pa: 2.0e+11
  poisson_ratio: 0.3

contact:                          # pair properties (override the geometric-mean mixing)
  snow_rubber: {restitution: 0.3, friction: 0.45, rolling_friction: 0.05, cohesion_energy_density_J_m3: 0.0}
  snow_steel:  {restitution: 0.3, friction: 0.3, rolling_friction: 0.05, cohesion_energy_density_J_m3: 0.0}

plate_test:                       # Bekker flat-plate test (paper §2.3.1)
  radii_m: [0.10, 0.15, 0.20]
  loads_N: [1000, 2000, 3000, 4000, 5000]
  bed_length_m: 1.0
  bed_width_m: 1.0
  bed_depth_m: 0.2
  plate_thickness_m: 0.02
  plate_mass_kg: 10.0
  symmetry: none                  # none | quarter (mirror walls bias the sinkage: README "Domain")
  damping_N_s_m: 3000.0            # load-frame damper on the plate (force -c v; zero at rest)
  load_ramp_s: 0.15
  max_time_s: 1.0
  equilibrium_speed_m_s: 0.002    # plate speed below this ...
  equilibrium_force_tolerance: 0.02   # ... and |F_contact - F_load| / F_load below this
  equilibrium_hold_s: 0.05        # for this long => equilibrium
  seed: 0
  control_deep_bed: true          # one extra run (largest load, smallest radius) on a bed twice as deep
  bed_repeats: 3                  # plate beds of the protocol series (seeds seed + k); >= 3: Bekker bootstrap over beds
  tire_depth_series: true         # the plate design once more on a bed of the tire bed's depth (like-for-like Bekker)
  unload:                         # after the plate is at rest: lower the load, measure the rebound (tiresnow/rigs/unload.py)
    enabled: true                 # gives Wong's unloading modulus k_u for the rear-arc model
    to_load_fraction: 0.5         # the load is lowered to this fraction of the dead load ...
    ramp_s: 0.05                  # ... over this
    max_time_s: 0.3               # rest criteria as for loading, at most this long after the ramp began

tire_test:                        # tire driven over the snow bed (paper §2.3.2)
  size_code: "205/55R16"
  shoulder_radius_m: 0.02
  loads_N: [3000, 4000, 5000]
  slips: [0.05, 0.08, 0.10, 0.12, 0.15]
  repeats: 15                     # one bed per repeat seed, shared by all cells
  speed_m_s: 3.0
  bed_length_m: 1.0               # paper 2.0 m: the 1.0 m bed gives the same steady state (README)
  bed_width_m: 0.4
  bed_depth_m: 0.12
  tire_mass_kg: 20.0
  symmetry: none                  # none | half (mirror wall biases the sinkage: README "Domain")
  damping_N_s_m: 3000.0            # vertical damper on the tire (force -c v_z)
  drop_time_s: 0.1                # settle under the dead load before driving (at rest after 0.06 s, measured)
  travel_m: 0.45                  # distance driven (steady window detected inside it)
  steady_window_s: 0.1
  steady_drift_fraction: 0.03     # steady: sinkage drift over the window <= max(3 % of its mean, ...
  steady_drift_grain_fraction: 0.1   # ... 0.1 grain radius): 0.7 mm here, below the paper's 2-3 mm slip effect
  inflation_pressure_Pa: 2.2e+5   # the tire's inflation pressure: Wong's rigid-mode check only
  carcass_pressure_Pa: 0.0        # carcass stiffness pressure (0: conservative)
  control_deep_bed: true          # one extra run (largest load, smallest slip, repeat 0) on a bed twice as deep
  seed: 100

shear_test:                       # direct-shear box on the same snow: Janosi-Hanamoto c, phi, K (tiresnow/rigs/shear.py)
  enabled: true                   # run the shear stage and the traction predictions (Wong-Reece, brush)
  normal_stresses_Pa: [25000, 50000, 100000, 150000]   # spans the tire's and the plates' mean contact pressures
  box_length_m: 0.2               # shear direction; >= 10 grain diameters (ASTM D3080)
  box_width_m: 0.2                # >= 10 grain diameters
  box_height_m: 0.1               # >= 6 grain diameters; the shear plane at half the bed's height
  shear_gap_m: 0.007              # between the lower and upper halves: one grain radius (<= 1.5)
  lid_thickness_m: 0.02
  lid_mass_kg: 5.0
  damping_N_s_m: 3000.0           # damper on the lid's vertical DOF (force -c v; zero at rest)
  load_ramp_s: 0.1                # normal load ramped on over this
  settle_s: 0.1                   # then held before shearing
  shear_speed_m_s: 0.05           # quasi-static: inertial number ~5e-4 at 25 kPa
  shear_displacement_m: 0.05      # travel (<= 0.25 box_length_m)
  seed: 200

dem:
  dt_fraction: 0.12               # of the Rayleigh step of the smallest grain (0.2 let the bonded bed boil, measured)
  skin_fraction: 0.2              # Verlet skin as a fraction of the mean radius
  output_interval_s: 0.002        # time-series sampling
  threads: 1                      # per DEM job (Snakemake runs jobs in parallel)
  sleep:                          # sleeping grains (tiresnow.dem.sleep): at rest, far from the bodies
    enabled: true                 # on: bias within 1 % or the repeat SD on the tire and plate cells (README)
    speed_m_s: 0.001              # a grain faster than this (or |omega| r) is moving
    rest_time_s: 0.005            # neither moving nor stirred this long -> asleep
    body_distance_m: 0.05         # a grain this close to a tire or plate surface stays awake

recording:
  enabled: true
  frame_interval_s: 0.01
  max_particles: 3000
  color_by: displacement_z        # displacement_z | speed

models:
  epsilon: paper                  # mean-pressure correction: "paper" (its definition at the DEM state), "consistent", or a number
  bekker_bed: tiredepth           # Bekker law the models use: tiredepth (like for like) | standard (paper's 0.2 m bed)
  rebound_ratio_source: dem       # dem (measured lambda) | a number in [0, 1]

analysis:
  confidence: 0.95                # level of every reported interval (fits, cell means, model card)
  bekker_bootstrap: 2000          # resamples of the Bekker bootstrap over plate beds
  plate_resolution_bias: 0.11     # plate sinkage +11 % at 6 mm grains (benchmarks/convergence.py): stated, not applied

export:                           # traction-control export (model_card.json + lookup_table.csv)
  lookup_n_loads: 11              # grid points over the studied load range (no extrapolation)
  lookup_n_slips: 11              # grid points over the studied slip range
  fit_for_use_max_rel_error: 0.25 # a model is fit for use when its largest |error| vs the DEM cells is below this

figures:
  dpi: 150                        # PNG resolution [dots per inch]

resources:                        # per-job requests for cluster executors (profiles/slurm) and --resources
  dem_mem_mb: 2000                # one DEM job (bed packing, plate or tire run) [MB]
  bed_runtime_min: 30             # wall-time request of one bed packing [min]
  plate_runtime_min: 30           # ... of one plate run [min]
  tire_runtime_min: 60            # ... of one tire run [min]
  analysis_mem_mb: 2000           # one analysis, figure or report job [MB]

calibration:                      # fit the snow to measured plate data: snakemake --cores 2 calibrate_snow (not in the default study)
  name: paper_protocol            # -> config/snow/calibrated_paper_protocol.yaml + results/{run}/snow_calibration/paper_protocol/
  target:                         # the measured snow
    bulk_density_kg_m3: 330.0     # the default bed's (packing 0.55 x 600 kg/m^3)
    depth_m: 0.2                  # the paper's plate bed
    source: bekker                # bekker | points
    bekker:                       # example: the default snow's Bekker law on the paper's protocol (docs/calibration.md section 6)
      k_c_N_m_n1: 4.3e+5
      k_phi_N_m_n2: 6.2e+6
      n: 1.18
      radii_m: [0.10, 0.15]       # plate sizes and load range the law holds over (the paper: 0.10-0.20 m, 1-5 kN)
      loads_N: [1000, 3000, 5000]
    points: []                    # or measured points: - {radius_m: 0.1, load_N: 1000, sinkage_m: 0.004}  (or pressure_Pa)
  parameters:                     # what moves (dotted snow.* keys), in [low, high]; the rest stays as configured;
                                  # tied: [keys] sets more keys to the same value (e.g. {key: snow.bonds.tensile_strength_Pa, ..., tied: [snow.bonds.shear_strength_Pa]})
    - {key: snow.bonds.young_modulus_Pa, low: 3.0e+5, high: 5.0e+6, scale: log}
    - {key: snow.pressure_sintering.pressure_Pa, low: 2.5e+5, high: 3.0e+6, scale: log}
  density_weight: 1.0             # bulk density's log error in the misfit beside the plates' (0: report only)
  max_settlement_fraction: 0.1    # a candidate's bed standing lower than (1 - this) x target depth (collapsed while packed) fails
  bed_length_m: 0.6               # the calibration bed (paper's 1.0 m: 2.5x the grains per run)
  bed_width_m: 0.6
  plate_symmetry: none            # none | quarter
  bed_seed: 0
  search:                         # Bayesian optimisation (bayesian-optimization: scikit-learn GP, EI, constant-liar batches)
    evaluations: 15               # each: a bed and every target plate run (6 here); 7 rounds of 2 + the polish
    batch: 2                      # evaluations per round (parallel jobs)
    initial: 6                    # Latin-hypercube points before the GP proposes
    seed: 0
    polish: true                  # last evaluation: Gauss-Newton step to the linearised optimum near the best
