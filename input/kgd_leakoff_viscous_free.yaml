# KGD with Carter leak-off, M-tilde vertex, on a free path: kgd_leakoff_viscous's fluid (50 mPa s,
# Q0 = 0.02 m2/s into both wings, C_L = 5.3e-3 m/s^0.5 per face), confinement (20 MPa) and fluid lag on
# kgd_free's band of breakable unstructured triangles (kgd_viscous_free). By 0.12-0.16 s about 7 % of
# the fluid is still in the fracture, and half the tip-to-tip extent approaches l = Q0 sqrt(t) / (pi C').
# Measured in benchmarks/README.md ("Leak-off on free paths").
based_on: kgd_viscous_free.yaml
effects:
  leakoff: carter
flow:
  carter_coefficient: 5.3e-3    # m/s^0.5 per face
time:
  end: 0.16                     # s
output:
  dir: output/kgd_leakoff_viscous_free
  fields_interval: 0.04         # s
