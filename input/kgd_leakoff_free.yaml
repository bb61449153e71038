# KGD with Carter leak-off, K-tilde vertex, on a free path: kgd_leakoff's fluid (negligible viscosity,
# Q0 = 1e-3 m2/s into both wings, C_L = 2.1e-4 m/s^0.5 per face) on kgd_free's band of breakable
# unstructured triangles (2.6 m x 0.6 m, 1 cm, no path of weak crack elements). By 0.12-0.16 s about
# 6 % of the fluid is still in the fracture, and half the tip-to-tip extent approaches
# l = Q0 sqrt(t) / (pi C'), C' = 2 C_L. Measured in benchmarks/README.md ("Leak-off on free paths").
based_on: kgd_free.yaml
effects:
  leakoff: carter
flow:
  carter_coefficient: 2.1e-4    # m/s^0.5 per face
time:
  end: 0.16                     # s
output:
  dir: output/kgd_leakoff_free
  fields_interval: 0.04         # s
