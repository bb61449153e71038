// Conforming grains through gmsh's OpenCASCADE kernel: the Voronoi edges cut to the surface and
// fragmented into it, so that each grain is a surface of its own and the mesh follows its edges.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gmsh_grains.hpp"
#include "gmsh_model.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

namespace {
struct PhysicalGroup {
  int dim, tag;
  std::string name;
  std::vector<int> entities;
};

std::vector<PhysicalGroup> physical_groups() {
  std::vector<PhysicalGroup> groups;
  gmsh::vectorpair tags;
  gmsh::model::getPhysicalGroups(tags);
  for (auto [dim, tag] : tags) {
    PhysicalGroup g{dim, tag, "", {}};
    gmsh::model::getPhysicalName(dim, tag, g.name);
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, g.entities);
    groups.push_back(std::move(g));
  }
  return groups;
}

bool is_occ_surface(int surface) {
  gmsh::vectorpair surfaces;
  gmsh::model::occ::getEntities(surfaces, 2);
  return std::any_of(surfaces.begin(), surfaces.end(), [&](const auto& s) { return s.second == surface; });
}

// Lines along the Voronoi edges, kept where they lie in the surface.
gmsh::vectorpair edges_in_surface(const VoronoiEdges& edges, int surface) {
  std::vector<int> point(edges.vertex_x.size());
  for (size_t v = 0; v < point.size(); ++v) point[v] = gmsh::model::occ::addPoint(edges.vertex_x[v], edges.vertex_y[v], 0.0);
  gmsh::vectorpair lines, pieces;
  for (int k = 0; k < edges.edge_count(); ++k)
    lines.emplace_back(1, gmsh::model::occ::addLine(point[edges.edge_vertices[2 * k]], point[edges.edge_vertices[2 * k + 1]]));
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::intersect(lines, {{2, surface}}, pieces, map, -1, true, false);
  return pieces;
}

// Fragments every surface and every curve and point of a physical group with the pieces, and gives
// the physical groups the fragments of their entities. Returns the new surfaces of `surface`.
std::vector<int> fragment_into_model(const gmsh::vectorpair& pieces, int surface) {
  const std::vector<PhysicalGroup> groups = physical_groups();
  gmsh::vectorpair objects;
  gmsh::model::occ::getEntities(objects, 2);
  std::set<std::pair<int, int>> listed(objects.begin(), objects.end());
  for (const PhysicalGroup& g : groups)
    for (int e : g.entities)
      if (g.dim < 2 && listed.emplace(g.dim, e).second) objects.emplace_back(g.dim, e);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> children;
  gmsh::model::occ::fragment(objects, pieces, out, children);
  gmsh::model::occ::synchronize();
  std::map<std::pair<int, int>, gmsh::vectorpair> new_of_old;
  for (size_t i = 0; i < objects.size(); ++i) new_of_old[objects[i]] = children[i];
  gmsh::model::removePhysicalGroups();
  for (const PhysicalGroup& g : groups) {
    std::vector<int> entities;
    for (int e : g.entities)
      for (auto [dim, tag] : new_of_old[{g.dim, e}])
        if (dim == g.dim) entities.push_back(tag);
    std::sort(entities.begin(), entities.end());
    entities.erase(std::unique(entities.begin(), entities.end()), entities.end());
    gmsh::model::addPhysicalGroup(g.dim, entities, g.tag);
    gmsh::model::setPhysicalName(g.dim, g.tag, g.name);
  }
  std::vector<int> grains;
  for (auto [dim, tag] : new_of_old[{2, surface}])
    if (dim == 2) grains.push_back(tag);
  return grains;
}

// The grain of each piece: the seed nearest its centre (a Voronoi cell holds its seed's points); a
// piece cut off by the boundary narrower than the seed spacing joins the neighbour it shares most
// boundary with, so no grain is less than the spacing across. Returns how many joined.
int assign_pieces(const std::vector<int>& pieces, const std::vector<double>& seeds, double spacing,
                  std::unordered_map<int, int>& grain_of) {
  std::map<int, std::vector<int>> pieces_of_curve;
  std::vector<int> small;
  for (int piece : pieces) {
    double x, y, z, area;
    gmsh::model::occ::getCenterOfMass(2, piece, x, y, z);
    gmsh::model::occ::getMass(2, piece, area);
    int nearest = 0;
    for (size_t s = 1; s < seeds.size() / 2; ++s)
      if (std::hypot(seeds[2 * s] - x, seeds[2 * s + 1] - y) <
          std::hypot(seeds[2 * nearest] - x, seeds[2 * nearest + 1] - y))
        nearest = static_cast<int>(s);
    grain_of[piece] = nearest;
    if (std::sqrt(4.0 * area / M_PI) < spacing) small.push_back(piece);
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{2, piece}}, boundary, false, false, false);
    for (auto [dim, curve] : boundary) pieces_of_curve[std::abs(curve)].push_back(piece);
  }
  for (int piece : small) {
    double longest = 0.0;
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{2, piece}}, boundary, false, false, false);
    for (auto [dim, curve] : boundary) {
      double length;
      gmsh::model::occ::getMass(1, std::abs(curve), length);
      for (int other : pieces_of_curve[std::abs(curve)])
        if (other != piece && length > longest) longest = length, grain_of[piece] = grain_of[other];
    }
  }
  return static_cast<int>(small.size());
}
}  // namespace

GrainPieces add_grains(const GrainTessellationOptions& o, const std::string& file) {
  const int surface = model_surface(o.surface, "mesh_grain_surface", file);
  if (!is_occ_surface(surface))
    throw InputError("option -mesh_grains: " + file + " is built with gmsh's built-in kernel; conforming grains "
                     "are cut into it by OpenCASCADE: put SetFactory(\"OpenCASCADE\"); at its top");
  double area = 0.0, x0, y0, z0, x1, y1, z1;
  gmsh::model::occ::getMass(2, surface, area);
  gmsh::model::getBoundingBox(2, surface, x0, y0, z0, x1, y1, z1);
  GrainPieces result;
  result.spacing = grain_seed_spacing(area, o.count);
  result.element_size = result.spacing / o.elements_across;
  const BoundaryPolyline boundary = sample_boundary(surface);
  const std::vector<double> seeds = sample_grain_seeds(o.count, o.seed, result.spacing, boundary);
  const double margin = 2.0 * std::sqrt(area / o.count);
  VoronoiEdges edges = voronoi_edges(seeds, x0 - margin, y0 - margin, x1 + margin, y1 + margin);
  collapse_short_edges(edges, result.element_size);
  push_vertices_off_boundary(edges, result.element_size, boundary);
  snap_crossings_to_corners(edges, result.element_size, boundary);
  const gmsh::vectorpair pieces = edges_in_surface(edges, surface);
  result.surfaces = fragment_into_model(pieces, surface);
  result.joined = assign_pieces(result.surfaces, seeds, result.spacing, result.grain_of_surface);
  std::map<int, int> compact;  // grain numbers 0 .. count - 1 in seed order
  for (auto& [piece, grain] : result.grain_of_surface) compact.emplace(grain, 0);
  int next = 0;
  for (auto& [grain, index] : compact) index = next++;
  for (auto& [piece, grain] : result.grain_of_surface) grain = compact[grain];
  result.count = next;
  return result;
}

}  // namespace hydrofrac
