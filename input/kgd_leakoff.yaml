# KGD with Carter leak-off, leak-off-dominated (K-tilde vertex): the kgd scene (a fluid of negligible
# viscosity pumped at Q0 = 1e-3 m2/s into both wings, toughness-dominated storage) losing its fluid
# through both faces at q_L = C_L / sqrt(t - t_exposed), C_L = 2.1e-4 m/s^0.5 (C' = 2 C_L). The
# transition time t_kk~ = K'^4 Q0^2 / (E'^4 C'^6) is 1.3e-3 s; by 0.12-0.16 s (t / t_kk~ = 90-120)
# about 6 % of the fluid is still in the fracture, and the half-length approaches
# l = Q0 sqrt(t) / (pi C'). Measured at t = 0.12-0.16 s (tests/verification/kgd_leakoff.py).
mesh:
  file: kgd.geo
  size: 0.5                     # m far from the path
  refine: path,notch
  refine_size: 0.01             # m along the path
  refine_distance: 2.5          # m over which the size grows back
effects:
  mechanics: fdem
  fluid: lubrication
  leakoff: carter
mech:
  youngs_modulus: 10e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  tensile_strength: 1e9         # Pa: the rock off the path does not break
  cohesion: 1e9                 # Pa
  fracture_energy_mode1: 1e6    # J/m2
  fracture_energy_mode2: 1e6    # J/m2
  curve_path_tensile_strength: 1e6       # Pa
  curve_path_cohesion: 1e7               # Pa
  curve_path_fracture_energy_mode1: 2.81 # J/m2
  curve_path_fracture_energy_mode2: 28.1 # J/m2
  residual_aperture: 1e-7       # m
  aperture_on_yield: true       # the fluid fills the process zone too (no lag)
  mass_scaling_dt: 7e-7         # s: quasi-static propagation (inertia only)
  dt_safety: 0.8                # every mass-scaled element runs at its limit: keep a margin
  bc:
    outer: fixed
flow:
  viscosity: 1e-9               # Pa s: toughness-dominated storage
  carter_coefficient: 2.1e-4    # m/s^0.5 per face
  fluid_compressibility: 5e-10  # 1/Pa
  fractures: notch,path
  aperture: 0                   # m, until the mechanics supplies it
  well_well: rate 1e-3          # m2/s, both wings
couple:
  dt: 2e-4                      # s
  mode: dynamic
time:
  end: 0.16                     # s
output:
  dir: output/kgd_leakoff
  fields_interval: 0.04         # s
