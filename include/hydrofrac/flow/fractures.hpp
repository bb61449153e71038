// The fracture edges the flow runs along, and where their apertures come from.
#pragma once
#include <utility>
#include <vector>

#include "hydrofrac/core/expression.hpp"

namespace hydrofrac {

// The fracture edges (structure of arrays). faces = 2 for an embedded edge, 1 on the boundary.
struct FractureEdges {
  std::vector<int> mesh_edge, vertex0, vertex1;
  std::vector<double> length, mid_x, mid_y, tangent_x, tangent_y, faces;
  int count() const { return static_cast<int>(mesh_edge.size()); }
};

// Hydraulic apertures of the fracture edges: from the scene's expression, or from the mechanics.
class ApertureSource {
 public:
  virtual ~ApertureSource() = default;
  // w (m) of every fracture edge at time t (before the minimum aperture is applied).
  virtual void apertures(double t, const FractureEdges& edges, double* w) const = 0;
  // Volume (m2) of the hole of borehole well number `well`; negative: the mesh's, a rigid hole.
  virtual double hole_volume(int /*well*/) const { return -1.0; }
};

// w(x, y, t) from an expression, evaluated at the edge midpoints.
class ExpressionAperture : public ApertureSource {
 public:
  explicit ExpressionAperture(Expression w) : w_(std::move(w)) {}
  void apertures(double t, const FractureEdges& edges, double* w) const override;

 private:
  Expression w_;
};

}  // namespace hydrofrac
