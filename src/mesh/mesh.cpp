#include "hydrofrac/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

namespace {
std::uint64_t edge_key(int a, int b) {
  auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

template <class Group>
std::string name_list(const std::vector<Group>& groups) {
  std::string list;
  for (const auto& g : groups) list += (list.empty() ? "" : ", ") + g.name;
  return list.empty() ? "(none)" : list;
}

std::string where(const ContinuumMesh& mesh, int t) {
  double cx = 0, cy = 0;
  for (int k = 0; k < 3; ++k) {
    cx += mesh.vertex_x[mesh.triangle_vertices[3 * t + k]] / 3.0;
    cy += mesh.vertex_y[mesh.triangle_vertices[3 * t + k]] / 3.0;
  }
  return "triangle " + std::to_string(t) + " at (" + format_number(cx) + ", " + format_number(cy) + ") m";
}

void check_triangles(const ContinuumMesh& mesh) {
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const int* v = &mesh.triangle_vertices[3 * t];
    double ax = mesh.vertex_x[v[1]] - mesh.vertex_x[v[0]], ay = mesh.vertex_y[v[1]] - mesh.vertex_y[v[0]];
    double bx = mesh.vertex_x[v[2]] - mesh.vertex_x[v[0]], by = mesh.vertex_y[v[2]] - mesh.vertex_y[v[0]];
    double cx = bx - ax, cy = by - ay;
    double twice_area = ax * by - ay * bx;
    double longest_sq = std::max({ax * ax + ay * ay, bx * bx + by * by, cx * cx + cy * cy});
    if (!(longest_sq > 0) || std::abs(twice_area) < 1e-10 * longest_sq)
      throw InputError("mesh " + mesh.source + ": " + where(mesh, t) +
                       " is degenerate (area " + format_number(0.5 * twice_area) + " m2); remesh it");
    if (twice_area < 0)
      throw InputError("mesh " + mesh.source + ": " + where(mesh, t) +
                       " is inverted (clockwise while its surface is counter-clockwise)");
  }
}

void build_edges(ContinuumMesh& mesh) {
  std::unordered_map<std::uint64_t, int> edge_of;
  edge_of.reserve(static_cast<size_t>(mesh.triangle_count()) * 2);
  mesh.edge_vertices.clear();
  mesh.edge_triangles.clear();
  mesh.triangle_edges.assign(3 * mesh.triangle_count(), -1);
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangle_vertices[3 * t + k], b = mesh.triangle_vertices[3 * t + (k + 1) % 3];
      auto [it, inserted] = edge_of.emplace(edge_key(a, b), mesh.edge_count());
      if (inserted) {
        mesh.edge_vertices.insert(mesh.edge_vertices.end(), {a, b});
        mesh.edge_triangles.insert(mesh.edge_triangles.end(), {t, -1});
      } else if (mesh.edge_triangles[2 * it->second + 1] < 0) {
        mesh.edge_triangles[2 * it->second + 1] = t;
      } else {
        throw InputError("mesh " + mesh.source + ": edge (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") is shared by more than two triangles (overlapping surfaces?)");
      }
      mesh.triangle_edges[3 * t + k] = it->second;
    }
  mesh.edge_curve_group.assign(mesh.edge_count(), -1);
  for (size_t g = 0; g < mesh.curve_groups.size(); ++g) {
    CurveGroup& group = mesh.curve_groups[g];
    group.edges.clear();
    group.boundary_edge_count = group.embedded_edge_count = 0;
    for (size_t s = 0; s + 1 < group.segment_vertices.size(); s += 2) {
      auto it = edge_of.find(edge_key(group.segment_vertices[s], group.segment_vertices[s + 1]));
      if (it == edge_of.end())
        throw InputError("mesh " + mesh.source + ": a segment of physical curve '" + group.name +
                         "' is not an edge of any triangle (curve not embedded in a surface?)");
      int e = it->second;
      if (mesh.edge_curve_group[e] >= 0 && mesh.edge_curve_group[e] != static_cast<int>(g))
        throw InputError("mesh " + mesh.source + ": an edge belongs to two physical curves, '" +
                         mesh.curve_groups[mesh.edge_curve_group[e]].name + "' and '" + group.name + "'");
      mesh.edge_curve_group[e] = static_cast<int>(g);
      group.edges.push_back(e);
      (mesh.is_boundary_edge(e) ? group.boundary_edge_count : group.embedded_edge_count)++;
    }
  }
}
}  // namespace

void finish_mesh(ContinuumMesh& mesh) {
  if (mesh.triangle_count() == 0) throw InputError("mesh " + mesh.source + ": it has no triangles");
  if (mesh.region_names.empty()) mesh.region_names.push_back("rock");
  check_triangles(mesh);
  build_edges(mesh);
}

int ContinuumMesh::curve_group_index(const std::string& name, const char* option) const {
  for (size_t g = 0; g < curve_groups.size(); ++g)
    if (curve_groups[g].name == name) return static_cast<int>(g);
  throw InputError("option -" + std::string(option) + ": unknown boundary or curve '" + name + "' in mesh " +
                   source + "; its physical curves are: " + name_list(curve_groups));
}

int ContinuumMesh::point_group_index(const std::string& name, const char* option) const {
  for (size_t g = 0; g < point_groups.size(); ++g)
    if (point_groups[g].name == name) return static_cast<int>(g);
  throw InputError("option -" + std::string(option) + ": unknown physical point '" + name + "' in mesh " + source +
                   "; its physical points are: " + name_list(point_groups));
}

int ContinuumMesh::region_index(const std::string& name, const char* option) const {
  for (size_t r = 0; r < region_names.size(); ++r)
    if (region_names[r] == name) return static_cast<int>(r);
  std::string list;
  for (const auto& r : region_names) list += (list.empty() ? "" : ", ") + r;
  throw InputError("option -" + std::string(option) + ": unknown region '" + name + "' in mesh " + source +
                   "; its physical surfaces are: " + list);
}

std::string ContinuumMesh::curve_group_list() const { return name_list(curve_groups); }

double ContinuumMesh::min_edge_length() const {
  double shortest = INFINITY;
  for (int e = 0; e < edge_count(); ++e) {
    int a = edge_vertices[2 * e], b = edge_vertices[2 * e + 1];
    shortest = std::min(shortest, std::hypot(vertex_x[b] - vertex_x[a], vertex_y[b] - vertex_y[a]));
  }
  return shortest;
}

double ContinuumMesh::mean_edge_length() const {
  double sum = 0;
  for (int e = 0; e < edge_count(); ++e) {
    int a = edge_vertices[2 * e], b = edge_vertices[2 * e + 1];
    sum += std::hypot(vertex_x[b] - vertex_x[a], vertex_y[b] - vertex_y[a]);
  }
  return edge_count() ? sum / edge_count() : 0.0;
}

}  // namespace hydrofrac
