#include "hydrofrac/mesh/geometry.hpp"

#include <cmath>

namespace hydrofrac {

void TriangleGeometry::gradient(const double value[3], double& gx, double& gy) const {
  gx = 0.0, gy = 0.0;
  for (int a = 0; a < 3; ++a) gx += dndx[a] * value[a], gy += dndy[a] * value[a];
}

TriangleGeometry triangle_geometry(const ContinuumMesh& mesh, int t) {
  const int* v = &mesh.triangle_vertices[3 * t];
  const double x0 = mesh.vertex_x[v[0]], y0 = mesh.vertex_y[v[0]];
  const double x1 = mesh.vertex_x[v[1]], y1 = mesh.vertex_y[v[1]];
  const double x2 = mesh.vertex_x[v[2]], y2 = mesh.vertex_y[v[2]];
  const double twice_area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  TriangleGeometry g;
  g.area = 0.5 * twice_area;
  g.dndx[0] = (y1 - y2) / twice_area, g.dndy[0] = (x2 - x1) / twice_area;
  g.dndx[1] = (y2 - y0) / twice_area, g.dndy[1] = (x0 - x2) / twice_area;
  g.dndx[2] = (y0 - y1) / twice_area, g.dndy[2] = (x1 - x0) / twice_area;
  return g;
}

namespace {
// Left of (or on) each edge of the counter-clockwise triangle, up to the tolerance (m2).
bool inside_triangle(const ContinuumMesh& mesh, int t, double x, double y, double tolerance) {
  const int* v = &mesh.triangle_vertices[3 * t];
  for (int k = 0; k < 3; ++k) {
    int a = v[k], b = v[(k + 1) % 3];
    double cross = (mesh.vertex_x[b] - mesh.vertex_x[a]) * (y - mesh.vertex_y[a]) -
                   (mesh.vertex_y[b] - mesh.vertex_y[a]) * (x - mesh.vertex_x[a]);
    if (cross < -tolerance) return false;
  }
  return true;
}
}  // namespace

int triangle_containing(const ContinuumMesh& mesh, double x, double y) {
  const double h = mesh.mean_edge_length(), tolerance = 1e-12 * h * h;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    if (inside_triangle(mesh, t, x, y, tolerance)) return t;
  return -1;
}

int vertex_near(const ContinuumMesh& mesh, double x, double y) {
  const int t = triangle_containing(mesh, x, y);
  if (t < 0) return -1;
  int best = mesh.triangle_vertices[3 * t];
  for (int k = 1; k < 3; ++k) {
    int v = mesh.triangle_vertices[3 * t + k];
    if (std::hypot(mesh.vertex_x[v] - x, mesh.vertex_y[v] - y) <
        std::hypot(mesh.vertex_x[best] - x, mesh.vertex_y[best] - y))
      best = v;
  }
  return best;
}

}  // namespace hydrofrac
