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

// Position along a Hilbert curve on a 2^16 x 2^16 grid.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  const std::uint32_t n = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = n - 1 - x, y = n - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}

// Renumbers triangles along a Hilbert curve through their centroids, and vertices in the order
// the triangles first use them, so that neighbours sit close in memory. gmsh's own order scatters
// them: at 1e6 triangles most crack elements joined triangles > 4096 indices apart, and the crack
// loop ran from cache misses (measured 3x slower, benchmarks/README.md).
void reorder_for_locality(ContinuumMesh& mesh) {
  const int n_tri = mesh.triangle_count(), n_vertex = mesh.vertex_count();
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  for (int v = 0; v < n_vertex; ++v) {
    x_min = std::min(x_min, mesh.vertex_x[v]), x_max = std::max(x_max, mesh.vertex_x[v]);
    y_min = std::min(y_min, mesh.vertex_y[v]), y_max = std::max(y_max, mesh.vertex_y[v]);
  }
  const double scale = 65535.0 / std::max({x_max - x_min, y_max - y_min, 1e-300});
  std::vector<std::pair<std::uint64_t, int>> keyed(n_tri);
  for (int t = 0; t < n_tri; ++t) {
    double cx = 0, cy = 0;
    for (int k = 0; k < 3; ++k)
      cx += mesh.vertex_x[mesh.triangle_vertices[3 * t + k]], cy += mesh.vertex_y[mesh.triangle_vertices[3 * t + k]];
    keyed[t] = {hilbert_index(static_cast<std::uint32_t>((cx / 3 - x_min) * scale),
                              static_cast<std::uint32_t>((cy / 3 - y_min) * scale)),
                t};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> new_vertex(n_vertex, -1), triangles(3 * n_tri), regions(n_tri), grains(mesh.triangle_grain.size());
  std::vector<double> x(n_vertex), y(n_vertex);
  int next = 0;
  for (int t = 0; t < n_tri; ++t) {
    const int old = keyed[t].second;
    regions[t] = mesh.triangle_region[old];
    if (!grains.empty()) grains[t] = mesh.triangle_grain[old];
    for (int k = 0; k < 3; ++k) {
      int& v = new_vertex[mesh.triangle_vertices[3 * old + k]];
      if (v < 0) v = next++, x[v] = mesh.vertex_x[mesh.triangle_vertices[3 * old + k]],
                  y[v] = mesh.vertex_y[mesh.triangle_vertices[3 * old + k]];
      triangles[3 * t + k] = v;
    }
  }
  if (next != n_vertex)
    throw InputError("mesh " + mesh.source + ": " + std::to_string(n_vertex - next) + " vertices belong to no triangle (a physical point or curve not embedded in a surface?)");
  mesh.vertex_x = std::move(x), mesh.vertex_y = std::move(y);
  mesh.triangle_vertices = std::move(triangles), mesh.triangle_region = std::move(regions);
  mesh.triangle_grain = std::move(grains);
  for (CurveGroup& g : mesh.curve_groups)
    for (int& v : g.segment_vertices) v = new_vertex[v];
  for (PointGroup& g : mesh.point_groups)
    for (int& v : g.vertices) v = new_vertex[v];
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
  mesh.edge_vertices.shrink_to_fit();  // grown by insertion: up to twice their size
  mesh.edge_triangles.shrink_to_fit();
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

void finish_mesh(ContinuumMesh& mesh, bool reorder) {
  if (mesh.triangle_count() == 0) throw InputError("mesh " + mesh.source + ": it has no triangles");
  if (mesh.region_names.empty()) mesh.region_names.push_back("rock");
  check_triangles(mesh);
  if (reorder) reorder_for_locality(mesh);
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

void continuum_output_mesh(const ContinuumMesh& mesh, OutputMesh& out, OutputLayout& layout) {
  for (int v = 0; v < mesh.vertex_count(); ++v)
    out.node_xy.insert(out.node_xy.end(), {mesh.vertex_x[v], mesh.vertex_y[v]});
  out.triangle_nodes = mesh.triangle_vertices;
  out.triangle_region = mesh.triangle_region;
  out.triangle_material = mesh.triangle_region;
  layout.fdem = false;
  layout.node_vertex.resize(mesh.vertex_count());
  for (int v = 0; v < mesh.vertex_count(); ++v) layout.node_vertex[v] = v;
}

}  // namespace hydrofrac
