# The granite disc of granite_disc.yaml with the fluid flowing: water (or any viscosity) pumped into
# the central hole, which stores it by compression and whose pressure loads its wall (a borehole
# well), and from there along the cubic-law fractures the breaking contacts open, instead of the
# cavity model's inviscid fluid that fills every broken element at once. This is the fluid of seed
# 001's viscosity and permeability factors: vary -flow_viscosity (Pa s), the rate in -flow_well_hole,
# and, for the permeability, -effects_leakoff darcy -flow_permeability k (m2) -flow_storage S (1/Pa)
# -flow_bc_rim "pressure 0". Everything else (grains, strengths, the variants by mesh) is the base's.
based_on: granite_disc.yaml
effects:
  fluid: lubrication
flow:
  viscosity: 1e-3               # Pa s, water
  fluid_compressibility: 4.5e-10  # 1/Pa: the hole's storage V c_f, as the cavity's Kf = 2.2 GPa
  fractures: all                # every contact between elements can carry flow once it opens
  aperture: 0                   # m, until the mechanics supplies it
  well_hole: rate 5e-4 borehole # m2/s per m of thickness: the cavity's 0.5 kg/s of water
  # Pressures are counted over the atmosphere: where a contact opens faster than the fluid follows, the
  # void holds vapour at -0.1 MPa. Without the limit the flow pulled suctions to -1100 MPa after the
  # breakdown, and held on the opening faces they pumped 8 times the pump's work into the rock.
  cavitation_pressure: -1e5     # Pa
couple:
  dt: 1e-6                      # s: 50 mass-scaled mechanics steps
  mode: dynamic
output:
  dir: output/granite_disc_lubrication
