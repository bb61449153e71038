// A discrete fracture network: N straight segments with lengths and orientations from distributions,
// seeded, placed inside one surface and meshed conformingly through gmsh (as embedded curves, split
// where they cross), so that their crack elements become pre-existing joints.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace hydrofrac {

struct DfnOptions {
  int count = 0;                    // -mesh_dfn_count; 0 = none
  std::string surface;              // -mesh_dfn_surface: physical surface to place them in ("" = the first)
  std::string name = "dfn";         // -mesh_dfn_name: the physical curve they form
  double length_mean = 0.0;         // -mesh_dfn_length_mean, m (log-normal lengths)
  double length_std = 0.0;          // -mesh_dfn_length_std, m; 0 = all the same
  double orientation_mean = 0.0;    // -mesh_dfn_orientation_mean, degrees from the x axis
  double orientation_std = 0.0;     // -mesh_dfn_orientation_std, degrees (normal); 0 = all parallel
  long seed = 1;                    // -mesh_dfn_seed
  double clearance = 0.0;           // minimum gap between segments that do not cross, and from a
                                    // crossing to a segment's end, m (set to half the mesh size)
};

struct DfnSegment {
  double x0, y0, x1, y1;
  double length() const;
  double angle() const;  // radians in (-pi/2, pi/2]
};

// Draws segments until `count` are accepted: both ends inside (the predicate), and no near-miss,
// shallow crossing (< 10 degrees) or crossing closer than `clearance` to an end, which would make
// slivers. Throws InputError naming -mesh_dfn_count when the domain cannot hold them.
std::vector<DfnSegment> sample_dfn(const DfnOptions& options, double x_min, double y_min, double x_max, double y_max,
                                   const std::function<bool(double, double)>& inside);

// The pieces of the segments between their crossings: 4 numbers per piece (x0 y0 x1 y1); crossing
// points are shared exactly between the pieces that meet there.
std::vector<double> split_at_crossings(const std::vector<DfnSegment>& segments);

}  // namespace hydrofrac
