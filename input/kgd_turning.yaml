# Turning toward sigma_H (issue 17, item 2): the kgd_free scene's rock and fluid (K vertex) with its notch
# (2 a0 = 0.2 m) inclined at 60 degrees to sigma_H, under a differential in-situ stress (sigma_H/sigma_h =
# 1.6), in a 1.4 m x 0.9 m region of breakable unstructured triangles (kgd_turning.geo: 1 cm, 2.5 mm at
# the notch tips). Each wing kinks at its tip as the maximum-tangential-stress criterion says for the
# notch's K_I and K_II (Erdogan and Sih 1963) and curves until it runs parallel to sigma_H. The
# confinement holds the notch shut until the fluid passes its normal stress (0.73 MPa). Measured over
# three stress ratios by benchmarks/turning_kgd.py; tested by verification.kgd_turning.
mesh:
  file: kgd_turning.geo
  size: 0.5                     # m at most (the .geo sets 1 cm in the band, 2.5 mm at the tips)
  algorithm: 5                  # Delaunay: Frontal-Delaunay lays rows of edges along the notch's line
effects:
  mechanics: fdem
  fluid: lubrication
  leakoff: none
mech:
  youngs_modulus: 10e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  tensile_strength: 1e9         # Pa: the rock outside the band does not break
  cohesion: 1e9                 # Pa
  fracture_energy_mode1: 1e6    # J/m2
  fracture_energy_mode2: 1e6    # J/m2
  region_band_tensile_strength: 1e6       # Pa
  region_band_cohesion: 1e7               # Pa
  region_band_fracture_energy_mode1: 2.81 # J/m2
  region_band_fracture_energy_mode2: 28.1 # J/m2
  residual_aperture: 1e-7       # m
  aperture_on_yield: true       # the fluid fills the process zone too (no lag)
  mass_scaling_dt: 7e-7         # s: quasi-static propagation (inertia only)
  dt_safety: 0.8                # every mass-scaled element runs at its limit: keep a margin
  insitu_stress: -0.8e6,-0.5e6,0  # Pa, tension positive: sigma_H = 0.8 MPa along x, sigma_h = 0.5 MPa
  bc:
    outer: fixed
flow:
  viscosity: 1e-9               # Pa s: K-vertex (dimensionless toughness >> 1)
  fluid_compressibility: 5e-10  # 1/Pa
  fractures: all
  aperture: 0                   # m, until the mechanics supplies it
  well_well: rate 1e-3          # m2/s, both wings
couple:
  dt: 2e-4                      # s
  mode: dynamic
time:
  end: 0.02                     # s
output:
  dir: output/kgd_turning
  fields_interval: 0.005        # s
