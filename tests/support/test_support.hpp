// Shared helpers for the tests: meshes through gmsh, solver options without a scene file.
#pragma once
#include <petscsys.h>

#include <string>

#include "hydrofrac/flow/solver.hpp"
#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac::test {

// Writes `geo` to a temporary .geo file and meshes it with gmsh at element size `size`.
ContinuumMesh mesh_from_geo(const std::string& geo, double size, const std::string& name = "test");

// A width x height rectangle with physical curves left, right, bottom, top and surface "rock".
ContinuumMesh rectangle(double width, double height, double size);

// A 2 W x 2 W square (physical curve "outer") with a hole of radius R at its centre (curve "wall"),
// refined to 0.15 R at the wall; surface "rock".
ContinuumMesh borehole(double half_width, double radius);

MechOptions elastic_options(double youngs_modulus, double poisson_ratio, double density);

// Crack strength of the default material, fracturing on (the softening curve prepared).
struct Strength {
  double tensile, cohesion, friction_angle, residual_friction_angle, mode1, mode2;  // Pa, Pa, deg, deg, J/m2, J/m2
};
void enable_fracture(MechOptions& options, const Strength& strength);

// The P1 pressure of a flow solution at a point (linear in the triangle that holds it); a point outside
// the mesh is a test failure.
double probe_pressure(const ContinuumMesh& mesh, const FlowSolver& flow, double x, double y);

// The crack elements on embedded physical curves (pre-existing fractures), in order.
std::vector<int> preexisting_cracks(const FdemTopology& topology);

// Sum of opening x reference length over the listed crack elements, m2 per unit thickness.
double crack_volume(const FdemSolver& solver, const std::vector<int>& cracks);

// Adds -mech_bc_<boundary> "<text>".
void add_bc(MechOptions& options, const ContinuumMesh& mesh, const std::string& boundary, const std::string& text);

}  // namespace hydrofrac::test
