# Water injected at 1e-5 m2/s into the centre of a pre-existing 2 m crack in a 40 m block, staggered
# every second: flow (cubic law along the crack) -> crack-face pressure -> quasi-static mechanics ->
# apertures. The pressure rises as Q t / C, C the crack's compliance (Sneddon: 2 pi a^2 / E').
mesh:
  file: pressurised_crack.geo
  size: 2                       # m away from the crack (the .geo refines it to 0.1 m)
effects:
  mechanics: fdem
  fluid: lubrication
  leakoff: none
mech:
  youngs_modulus: 25e9          # Pa
  poisson_ratio: 0.25
  density: 2700                 # kg/m3
  tensile_strength: 1e8         # Pa: nothing but the crack opens
  cohesion: 3e8                 # Pa
  fracture_energy_mode1: 1e5    # J/m2
  fracture_energy_mode2: 1e6    # J/m2
  residual_aperture: 1e-5       # m: the closed crack still conducts
  bc:
    outer: fixed
flow:
  viscosity: 1e-3               # Pa s
  fluid_compressibility: 5e-10  # 1/Pa (water)
  fractures: crack
  aperture: 1e-5                # m, until the mechanics supplies it
  well_well: rate 1e-5          # m2/s per unit thickness
couple:
  dt: 1                         # s
  mode: quasistatic
time:
  end: 10                       # s
output:
  dir: output/pressurised_crack
  fields_interval: 2            # s
