# Brazilian disc (mechanics only): a 50 mm granite-like disc squeezed between two platens.
# Quasi-static elastic loading with critical damping; the centre is in tension, sigma_xx ~ 2P/(pi D).
mesh:
  file: brazilian_disc.geo      # relative to this scene file
  size: 0.0008                  # m
effects:
  mechanics: elastic
  fluid: none
mech:
  youngs_modulus: 30e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  damping_critical: 0.01        # x 2 h sqrt(rho E) (element-critical, seed 002): ~critical for the disc
  bc:
    top_platen: velocity 0 -0.01 ramp 1e-4      # m/s, ramped over 0.1 ms
    bottom_platen: velocity 0 0.01 ramp 1e-4
time:
  end: 4e-4                     # s
output:
  dir: output/brazilian_disc
  fields_interval: 5e-5         # s
  series_interval: 2e-6         # s
