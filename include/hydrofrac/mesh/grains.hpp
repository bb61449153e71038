// A conforming grain tessellation: Voronoi cells of seeds with a minimum spacing, their edges straight
// lines that the mesh follows (embedded through gmsh), so that a grain boundary is a straight run of
// crack elements, as the Voronoi blocks of a grain-based model are (UDEC's, Lan et al. 2010). Pure
// geometry here; gmsh_grains.cpp puts the edges into the model.
#pragma once
#include <string>
#include <vector>

namespace hydrofrac {

struct GrainTessellationOptions {
  int count = 0;                 // -mesh_grains; 0 = none
  std::string surface;           // -mesh_grain_surface: the physical surface to fill ("" = the first)
  long seed = 1;                 // -mesh_grain_seed
  double elements_across = 5.0;  // -mesh_grain_elements_across: the element size is the seed spacing over this
};

// Seed spacing of `count` grains over `area`: 0.7 of the mean spacing sqrt(area / count). Each cell
// then holds a disc of this diameter round its seed (half the spacing to every neighbour), and random
// sequential placement reaches it easily (0.38 of the plane covered; it jams at 0.55).
double grain_seed_spacing(double area, int count);

// Boundary polyline of a domain (its curves sampled; holes included), for the seed and vertex placement.
struct BoundaryPolyline {
  std::vector<double> segments;  // x0 y0 x1 y1 per segment
  std::vector<double> corners;   // x y of the geometry's points on it (where its curves meet)
  bool inside(double x, double y) const;  // even-odd: holes are outside
  int nearest_segment(double x, double y, double& distance) const;
};

// Seeds (x y pairs) by random sequential placement in the domain's bounding box: inside it, at least
// `spacing` apart and half of it from the boundary. Throws InputError naming -mesh_grains when the
// domain cannot hold them.
std::vector<double> sample_grain_seeds(int count, long seed, double spacing, const BoundaryPolyline& boundary);

// The Voronoi edges of the seeds, cut at a box (the box's own sides are not edges).
struct VoronoiEdges {
  std::vector<double> vertex_x, vertex_y;  // shared by the edges that meet there
  std::vector<int> edge_vertices;          // 2 per edge
  std::vector<int> edge_seeds;             // 2 per edge: the seeds it lies between
  int edge_count() const { return static_cast<int>(edge_seeds.size() / 2); }
};

// Half-plane clipping per seed, each cell vertex named by the three generators that meet there, so a
// vertex shared by three cells has one position (the circumcentre of the three seeds).
VoronoiEdges voronoi_edges(const std::vector<double>& seeds, double x_min, double y_min, double x_max, double y_max);

// Merges the ends of edges shorter than `min_length` (repeatedly, at the mean position) and drops the
// edges that vanish: no boundary of a grain shorter than an element.
void collapse_short_edges(VoronoiEdges& edges, double min_length);

// Moves every vertex closer than `clearance` to the domain's boundary (either side) out of the domain
// to that distance, so that edges cross the boundary instead of ending at it or just short of it (no
// slivers where a cell is cut).
void push_vertices_off_boundary(VoronoiEdges& edges, double clearance, const BoundaryPolyline& boundary);

// An edge that crosses the boundary within `clearance` of one of its corners is turned about its end
// inside (its outer end moved) to pass through the corner: the boundary curve is not cut a hair's
// breadth from its own end point.
void snap_crossings_to_corners(VoronoiEdges& edges, double clearance, const BoundaryPolyline& boundary);

}  // namespace hydrofrac
