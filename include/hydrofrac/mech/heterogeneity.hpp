// Heterogeneity of the rock: grain-based minerals (after the heterogeneous-granite DEM study, "Hydraulic fracturing
// simulation for heterogeneous granite by discrete element method"), Weibull scatter of strength, and
// bedding anisotropy (Abuaisha et al. 2015, Fig. 9). Pure functions of the mesh and the options, seeded.
#pragma once
#include <vector>

#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

struct GrainSample {
  std::vector<int> triangle_grain;     // Voronoi grain of each triangle, -1 outside the grains
  std::vector<int> triangle_material;  // index into MechOptions::materials
  std::vector<double> mineral_area;    // area per mineral, m2
};

// The grains: the mesh's conforming ones when it has them (-mesh_grains; -1 outside their surface),
// else `count` seeds uniform in the mesh's bounding box, each triangle the grain whose seed is nearest
// its centroid. Then minerals go to grains (in a seeded random order, each to the mineral furthest
// below its target area) so the area fractions come out right; triangle_material is -1 outside.
GrainSample make_grains(const ContinuumMesh& mesh, const MechOptions& options);

// The -mech_grains, -mech_grain_*, Weibull, bedding and interface-strength options: InputError naming
// the option when out of range.
void validate_heterogeneity(const MechOptions& options);

// Grains come from -mech_grains (nearest seed per triangle) or the mesh's conforming ones
// (-mesh_grains), not both; the mesh's need their minerals.
void check_grain_source(const MechOptions& options, const ContinuumMesh& mesh);

// Per-crack-element strength factors, mean 1: Weibull with modulus m (seeded).
std::vector<double> weibull_factors(int count, double modulus, unsigned long seed);

// Strength factor of an element at `edge_angle` (radians from x): `ratio` when parallel to the
// bedding, 1 when perpendicular, linear in the angle between them.
double bedding_factor(double edge_angle, double bedding_angle, double ratio);

}  // namespace hydrofrac
