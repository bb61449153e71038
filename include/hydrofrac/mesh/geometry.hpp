// Geometry of the continuum mesh's P1 triangles: area, shape-function gradients, point location.
#pragma once
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

struct TriangleGeometry {
  double area;              // m2 (positive: the mesh's counter-clockwise order)
  double dndx[3], dndy[3];  // gradients of the three P1 shape functions, 1/m
  // Gradient of the P1 field with these vertex values.
  void gradient(const double value[3], double& gx, double& gy) const;
};

TriangleGeometry triangle_geometry(const ContinuumMesh& mesh, int triangle);

// The triangle that holds (x, y), edges included (within 1e-12 h^2), or -1 outside the mesh.
int triangle_containing(const ContinuumMesh& mesh, double x, double y);
// The vertex of the triangle that holds (x, y) nearest to it, or -1 outside the mesh.
int vertex_near(const ContinuumMesh& mesh, double x, double y);

}  // namespace hydrofrac
