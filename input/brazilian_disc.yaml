# Brazilian disc: a 50 mm granite-like disc squeezed between two 10-degree platens until it splits.
# Explicit FDEM with the Y-Geo crack law; a tensile crack opens along the loaded diameter.
# Closed form for a brittle disc (D >> E G / ft^2): sigma_t = 2P/(pi D) = ft. Here D is only 2.8
# characteristic lengths, so the measured nominal strength is higher (a size effect).
mesh:
  file: brazilian_disc.geo      # relative to this scene file
  size: 0.001                   # m; the process zone (Eq. 7.16) is 4.6 mm: 4-5 elements across
effects:
  mechanics: fdem
  fluid: none
mech:
  youngs_modulus: 30e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  tensile_strength: 10e6        # Pa
  cohesion: 30e6                # Pa
  friction_angle: 30            # degrees
  residual_friction_angle: 30   # degrees
  fracture_energy_mode1: 60     # J/m2
  fracture_energy_mode2: 600    # J/m2
  damping_critical: 0.01        # x 2 h sqrt(rho E) (element-critical, Xue and Zhao Eq. 3): ~critical for the disc
  bc:
    top_platen: velocity 0 -0.1 ramp 1e-4     # m/s
    bottom_platen: velocity 0 0.1 ramp 1e-4
time:
  end: 1.2e-3                   # s
output:
  dir: output/brazilian_disc
  fields_interval: 1e-4         # s
  series_interval: 5e-6         # s
