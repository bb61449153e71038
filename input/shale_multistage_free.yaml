# shale_multistage on free paths (issue 17): the same quarter model, stresses, perforations, leak-off,
# natural fracture and fluid, but no path of weak crack elements. The shale breaks anywhere in a band
# round both clusters (shale_multistage_free.geo: 50 m along the wellbore by 32 m, 0.5 m unstructured
# triangles all through, with the paths' strength and toughness), so each fracture chooses its way
# from its notch and may curve away from the other, as simultaneous fractures do in the FDEM study of
# Xue and Zhao. shale_multistage_free_tight.geo: 10 m apart. Every mesh edge in the band is a fracture
# edge the fluid may enter once it breaks. Measured by benchmarks/shale_free_shadow.py.
based_on: shale_multistage.yaml
unset: mech_curve_path_tensile_strength,mech_curve_path_cohesion,mech_curve_path_fracture_energy_mode1,mech_curve_path_fracture_energy_mode2
mesh:
  file: shale_multistage_free.geo
  refine: band,notch,natural
  algorithm: 5                  # Delaunay: no rows of edges laid along the notches' lines
mech:
  # The shear branch elastic-plastic: with Y-Geo's pre-peak curve, whose strength c + sigma_n tan(phi)
  # moves with the compression, slip-compression cycles in the elements beside the zig-zag path under
  # 25-34 MPa returned more work than they took: the kinetic energy grew tenfold a second from 5 s and
  # the run stopped at 8.3 s with half the energy put in created (docs/architecture.md, "Crack law").
  shear_plastic: true
  region_band_tensile_strength: 25e6      # Pa, as the paths of shale_multistage
  region_band_cohesion: 1e8               # Pa
  region_band_fracture_energy_mode1: 8.9e4  # J/m2: K_Ic = 61 MPa m^0.5
  region_band_fracture_energy_mode2: 8.9e5  # J/m2
flow:
  fractures: all
output:
  dir: output/shale_multistage_free
