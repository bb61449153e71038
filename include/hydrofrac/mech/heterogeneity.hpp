// Heterogeneity of the rock: grain-based minerals (after the heterogeneous-granite DEM study, "Hydraulic fracturing
// simulation for heterogeneous granite by discrete element method"), Weibull scatter of strength, and
// bedding anisotropy (Abuaisha et al. 2015, Fig. 9). Pure functions of the mesh and the options, seeded.
#pragma once
#include <vector>

#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

struct GrainSample {
  std::vector<int> triangle_grain;     // Voronoi grain of each triangle
  std::vector<int> triangle_material;  // index into MechOptions::materials
  std::vector<double> mineral_area;    // area per mineral, m2
};

// Seeds `count` grains uniformly in the mesh's bounding box, gives each triangle the grain whose
// seed is nearest its centroid, then assigns minerals to grains (in a seeded random order, each to
// the mineral furthest below its target area) so the area fractions come out right.
GrainSample make_grains(const ContinuumMesh& mesh, const MechOptions& options);

// Per-crack-element strength factors, mean 1: Weibull with modulus m (seeded).
std::vector<double> weibull_factors(int count, double modulus, unsigned long seed);

// Strength factor of an element at `edge_angle` (radians from x): `ratio` when parallel to the
// bedding, 1 when perpendicular, linear in the angle between them.
double bedding_factor(double edge_angle, double bedding_angle, double ratio);

}  // namespace hydrofrac
