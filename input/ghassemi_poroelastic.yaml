# Ghassemi et al. (2008) Table 1 with the rock (as in Abuaisha et al. 2015, §7.7.2.2): water injected at q0 = 1e-4
# m2/s into
# each wing of an open 2000 m fracture of aperture w0 = 1 mm, drawn off at the tips (p = 0); it leaks
# into the matrix (Darcy, cD = 2.2e-5 m2/s), and the pore pressure it raises swells the rock, which
# closes the fracture (Biot alpha = 1, G = 27.5 GPa, nu = 0.185). The fracture is held open by the
# in-situ stress against its own fluid (-couple_face_pressure 0, Ghassemi's induced-stress model):
# only the pore pressure deforms the rock. Half model (x >= 0); quasi-static mechanics, fixed-point
# passes for the two-way coupling. The constant-aperture answer with the same leak-off:
# -effects_poroelastic off. Run to 0.05 yr (18.3 days): the two-way coupling closes the fracture at
# the well between 55 and 73 days (-time_end 1.5778e7 shows it), so six months lie outside the model.
mesh:
  file: ghassemi_poroelastic.geo
  size: 250                     # m far away (the .geo sets the band around the fracture)
effects:
  mechanics: fdem
  fluid: lubrication
  leakoff: darcy
  poroelastic: on
mech:
  youngs_modulus: 65.175e9      # Pa: G = 27.5 GPa
  poisson_ratio: 0.185
  density: 2700                 # kg/m3
  tensile_strength: 1e8         # Pa: the rock does not break here
  cohesion: 3e8                 # Pa
  fracture_energy_mode1: 1e7    # J/m2
  fracture_energy_mode2: 1e8    # J/m2
  joint_aperture: 1e-3          # m: the fracture starts open by w0
  bc:
    symmetry: fixed_x
    outer: fixed
flow:
  viscosity: 1e-3               # Pa s
  fractures: fracture
  aperture: 1e-3                # m, until the mechanics supplies it
  permeability: 1e-15           # m2
  storage: 4.5441e-8            # 1/Pa: with alpha^2 / (lambda + 2G), k / (mu cD) = 4.5455e-8
  well_injection: rate 1e-4     # m2/s per unit thickness, into this wing
  well_extraction: pressure 0   # Pa
couple:
  dt: 98617.5                   # s: sixteen steps
  mode: quasistatic
  face_pressure: 0
  iterations: 30
  tolerance: 1e-6
time:
  end: 1.57788e6                # s, 0.05 yr
output:
  dir: output/ghassemi_poroelastic
  fields_interval: 394470       # s
