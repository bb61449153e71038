# Y-Geo style breakdown (Abuaisha et al. 2015, §7.6): a borehole in impermeable rock under sigma_H = 10 MPa (x)
# and sigma_h = 5 MPa (y), pressurised through the cavity model until it breaks. Hubbert-Willis:
# p_b = 3 sigma_h - sigma_H + T = 10 MPa for T = 5 MPa; the cracks run along x, parallel to sigma_H.
mesh:
  file: borehole_breakdown.geo
  size: 0.08                    # m far from the hole (0.005 m at the wall)
effects:
  mechanics: fdem
  fluid: cavity
mech:
  youngs_modulus: 30e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  tensile_strength: 5e6         # Pa
  cohesion: 30e6                # Pa
  friction_angle: 30            # degrees
  residual_friction_angle: 30   # degrees
  fracture_energy_mode1: 40     # J/m2
  fracture_energy_mode2: 400    # J/m2
  insitu_stress: -10e6,-5e6,0   # Pa, tension positive: sigma_H along x, sigma_h along y
  damping_critical: 0.02
  bc:
    wall: free                  # the cavity pressure acts here
cavity:
  borehole: wall
  mass_rate: 10                 # kg/s per m: about 10 MPa after 17 ms
  bulk_modulus: 2.2e9           # Pa
  density: 1000                 # kg/m3
time:
  end: 0.025                    # s
output:
  dir: output/borehole_breakdown
  fields_interval: 0.005        # s
  series_interval: 5e-5         # s
