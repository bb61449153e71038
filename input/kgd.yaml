# KGD (plane strain, toughness-dominated): water-like fluid of negligible viscosity injected at
# Q0 = 1e-3 m2/s (both wings) into a 0.2 m notch; the fracture runs along a path of crack elements with
# K_Ic = sqrt(E' G) = 1.73e5 Pa m^0.5 (ft = 1 MPa, l_ch = E' G / ft^2 = 3 cm). Closed form (K vertex):
# l = 0.9324 (E' Q0 t / K')^(2/3), w0 = 0.6828 (K'^2 Q0 t / E'^2)^(1/3), K' = 4 sqrt(2/pi) K_Ic.
# Explicit FDEM sub-cycled in each coupling step, with selective mass scaling and the damping the coupling
# derives from the mesh and its step (rho h^2 / dt_c).
# Measured at t = 0.03-0.04 s (h = 1 cm, l / l_ch = 22-26): l within 0.8 %, w0 within 3.9 % of the K
# vertex (tests/verification/kgd_toughness.py); about 25 s on one core.
mesh:
  file: kgd.geo
  size: 0.5                     # m far from the path
  refine: path,notch
  refine_size: 0.01             # m along the path
  refine_distance: 2.5          # m over which the size grows back
effects:
  mechanics: fdem
  fluid: lubrication
  leakoff: none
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
  viscosity: 1e-9               # Pa s: K-vertex (dimensionless toughness >> 1)
  fluid_compressibility: 5e-10  # 1/Pa
  fractures: notch,path
  aperture: 0                   # m, until the mechanics supplies it
  well_well: rate 1e-3          # m2/s, both wings
couple:
  dt: 2e-4                      # s
  mode: dynamic
time:
  end: 0.04                     # s
output:
  dir: output/kgd
  fields_interval: 0.01         # s
