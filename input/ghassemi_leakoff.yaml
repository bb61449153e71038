# Ghassemi et al. (2008), as in Abuaisha et al. 2015, §7.7.2.2, Table 1: injection q0 = 1e-4 m2/s into a 1000 m fracture
# of aperture 1 mm, extraction well at p = 0, uniform leak-off qL0 = m q0 / (2L) with m = 0.5.
# Closed form: p/p0 = (1 - x/L)(1 - m(1 + x/L)/2), p0 = 12 mu L q0 / w0^3 = 1.2 MPa.
# Variants: -effects_leakoff darcy (the matrix solve itself, cD = 2.2e-5 m2/s) with
# -flow_leakoff_rate 0; the poroelastic aperture of Eq. 7.42 through -flow_aperture (docs/verification.md, Ghassemi (B)).
mesh:
  file: ghassemi_leakoff.geo
  size: 50                      # m away from the fracture
  refine: fracture
  refine_size: 10               # m along the fracture
  refine_distance: 100          # m
effects:
  mechanics: none
  fluid: lubrication
  leakoff: uniform
flow:
  viscosity: 1e-3               # Pa s
  fractures: fracture
  aperture: 1e-3                # m
  leakoff_rate: 2.5e-8          # m/s per face: m = 0.5
  well_injection: rate 1e-4     # m2/s per unit thickness
  well_extraction: pressure 0   # Pa
  dt: 1.5778e6                  # s: ten steps to six months
time:
  end: 1.5778e7                 # s, six months
output:
  dir: output/ghassemi_leakoff
  fields_interval: 1.5778e6     # s
