// The explicit-step benchmarks' problem: a rock held on one named curve, moving in a small smooth
// vibration (bench_explicit_throughput, bench_decomposed_step).
#pragma once
#include <algorithm>
#include <string>

#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mech/solver.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// E = 30 GPa, nu = 0.25, rho = 2500 kg/m3, fixed on `fixed_curve`; with the crack law strong enough
// that the vibration breaks nothing.
inline MechOptions vibrating_rock(const ContinuumMesh& mesh, const std::string& fixed_curve, bool fracturing,
                                  bool contact) {
  MechOptions o;
  Material rock;
  rock.youngs_modulus = 30e9;
  rock.poisson_ratio = 0.25;
  rock.density = 2500.0;
  rock.tensile_strength = 10e6;
  rock.cohesion = 30e6;
  rock.fracture_energy_mode1 = 100.0;
  rock.fracture_energy_mode2 = 1000.0;
  o.materials = {rock};
  o.fracturing = fracturing;
  o.contact_full = contact;
  o.softening.prepare();
  o.boundary_conditions.push_back(parse_boundary_condition(fixed_curve, "fixed", mesh));
  return o;
}

// A bending-plus-stretching field, 0.01 m/s at most (small enough to stay linear, large enough to be
// non-zero), that vanishes on the left of the whole mesh's box, in coordinates scaled to the box (the
// same on every rank's piece). It depends only on the reference position, so the FDEM copies of a
// vertex start together and the cracks closed.
inline void start_vibrating(const ContinuumMesh& mesh, NodeState& nodes) {
  constexpr double kSpeed = 0.01;  // m/s
  const auto [x_min, x_max] = std::minmax_element(mesh.vertex_x.begin(), mesh.vertex_x.end());
  const auto [y_min, y_max] = std::minmax_element(mesh.vertex_y.begin(), mesh.vertex_y.end());
  const double size = std::max(*x_max - *x_min, *y_max - *y_min);
  for (std::size_t i = 0; i < nodes.vx.size(); ++i) {
    const double x = (nodes.ref_x[i] - *x_min) / size, y = (nodes.ref_y[i] - *y_min) / size;
    nodes.vx[i] = 0.5 * kSpeed * x * (y - 0.5);
    nodes.vy[i] = kSpeed * x * x;
  }
}

}  // namespace hydrofrac
