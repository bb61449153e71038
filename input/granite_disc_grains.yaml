# The granite disc with grains whose boundaries are real (issue 17 item 7): the Voronoi edges cut into
# the geometry as straight curves the mesh follows (-mesh_grains, granite_disc_grains.geo), each grain
# at least 5 elements across, so that a grain boundary is a straight run of crack elements, as the
# Voronoi blocks of the heterogeneous-granite study's UDEC model are. The six mineral-pair strengths
# act on the grain boundaries only; a crack element inside a grain has its mineral's own strength,
# here that of the same-mineral contact, so that every crack element is as strong as in
# granite_disc.yaml (whose grains are nearest-seed sets of triangles) and only the shape of the grain
# boundaries differs. Fewer, larger grains (about 5.5 mm) than granite_disc.yaml's 2000 (about
# 1.5 mm): at 5 elements across, 2000 grains take 0.27 M triangles (150: 19 k). Compared with the
# per-triangle grains on the same disc by benchmarks/granite_grains.py.
based_on: granite_disc.yaml
unset: mech_grains
mesh:
  file: granite_disc_grains.geo
  grains: 150                   # seed spacing 3.8 mm (0.7 of the mean), elements 0.76 mm inside them
  grain_seed: 1
mech:
  region_biotite_tensile_strength: 4e6    # Pa: inside a grain, as the same-mineral contact
  region_quartz_tensile_strength: 12e6
  region_feldspar_tensile_strength: 9e6
  region_biotite_cohesion: 12e6
  region_quartz_cohesion: 36e6
  region_feldspar_cohesion: 27e6
output:
  dir: output/granite_disc_grains
