# KGD (plane strain, toughness-dominated) on a free path: the kgd scene's block, rock and fluid, but no
# path of weak crack elements. The rock can break anywhere in a 2.6 m x 0.6 m band round the notch
# (kgd_free.geo), meshed with unstructured triangles of one size all through, with the path's strength
# (ft = 1 MPa, G = 2.81 J/m2); outside the band it does not break. Every mesh edge is a fracture edge
# the fluid may enter. Where the fracture goes from the notch is the rock's (and the mesh's) choice.
# Compared with the K vertex by half the tip-to-tip extent: benchmarks/free_path_kgd.py (issue 17).
# The coupling derives its damping from the fracture's elements and the step, as in kgd.yaml.
mesh:
  file: kgd_free.geo
  size: 0.5                     # m far from the band
  refine: band
  refine_size: 0.01             # m all through the band
  refine_distance: 2.5          # m over which the size grows back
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
  end: 0.04                     # s
output:
  dir: output/kgd_free
  fields_interval: 0.01         # s
