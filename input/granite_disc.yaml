# Granite disc of the heterogeneous-granite DEM study ("Hydraulic fracturing simulation for heterogeneous granite by
# discrete element method"): 75 mm across, about 2000 Voronoi grains of biotite (10 %), quartz (35 %)
# and feldspar (55 %), six mineral contact types with their own strengths (the biotite contacts the
# weakest, quartz/quartz the strongest), pressurised from a central 6 mm hole through the cavity model
# until it breaks. Variants by options: confining stress -mech_insitu_stress sxx,syy,0 (with
# -mech_bc_rim free the rim carries it); injection rate -cavity_mass_rate; fewer or more grains
# -mech_grains with -mesh_size; a pre-existing crack -mesh_file granite_disc_precrack.geo; a weak
# layer -mesh_file granite_disc_layer.geo -mech_curve_layer_tensile_strength 2e6
# -mech_curve_layer_cohesion 6e6 -mech_curve_layer_fracture_energy_mode1 2 (..._mode2 20).
mesh:
  file: granite_disc.geo
  size: 0.0008                  # m: about 2 elements across a 1.5 mm grain
effects:
  mechanics: fdem
  fluid: cavity
mech:
  youngs_modulus: 60e9          # Pa: the default material (every triangle belongs to a mineral)
  poisson_ratio: 0.2
  density: 2650                 # kg/m3
  tensile_strength: 10e6        # Pa
  cohesion: 30e6                # Pa
  friction_angle: 40            # degrees
  residual_friction_angle: 30   # degrees
  fracture_energy_mode1: 20     # J/m2
  fracture_energy_mode2: 200    # J/m2
  grains: 2000
  grain_minerals: biotite,quartz,feldspar
  grain_fractions: 0.10,0.35,0.55
  grain_seed: 1
  region_biotite_youngs_modulus: 35e9
  region_biotite_poisson_ratio: 0.25
  region_biotite_density: 3000
  region_quartz_youngs_modulus: 90e9
  region_quartz_poisson_ratio: 0.1
  region_quartz_density: 2650
  region_feldspar_youngs_modulus: 65e9
  region_feldspar_poisson_ratio: 0.25
  region_feldspar_density: 2600
  pair_biotite_biotite_tensile_strength: 4e6
  pair_biotite_quartz_tensile_strength: 5e6
  pair_biotite_feldspar_tensile_strength: 5e6
  pair_quartz_feldspar_tensile_strength: 8e6
  pair_feldspar_feldspar_tensile_strength: 9e6
  pair_quartz_quartz_tensile_strength: 12e6
  pair_biotite_biotite_cohesion: 12e6
  pair_biotite_quartz_cohesion: 15e6
  pair_biotite_feldspar_cohesion: 15e6
  pair_quartz_feldspar_cohesion: 24e6
  pair_feldspar_feldspar_cohesion: 27e6
  pair_quartz_quartz_cohesion: 36e6
  damping_critical: 0.05
  mass_scaling_dt: 2e-8         # s: the energy balance holds to 3e-3 (4e-8: 5e-2, the softening booked per step)
  dt_safety: 0.8
  bc:
    rim: free
cavity:
  borehole: hole
  mass_rate: 0.5                # kg/s per m: about 30 MPa after 1 ms
  bulk_modulus: 2.2e9           # Pa
  density: 1000                 # kg/m3
time:
  end: 0.003                    # s
output:
  dir: output/granite_disc
  fields_interval: 0.001        # s
  series_interval: 2e-5         # s
