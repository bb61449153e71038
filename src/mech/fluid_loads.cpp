// The loads a fluid puts on the rock: pressure on crack faces (linear along each face) and on a
// borehole wall, and the matrix pore pressure through Biot's alpha; both mechanics modes apply them.
#include <algorithm>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {
void FdemSolver::set_crack_pressure(std::vector<int> cracks, std::vector<double> end_pressures) {
  if (end_pressures.size() != 2 * cracks.size())
    throw Error("set_crack_pressure: two pressures per crack element are needed");
  pressure_.crack = std::move(cracks);
  pressure_.end = std::move(end_pressures);
  pressure_.force.assign(8 * pressure_.crack.size() + 4 * pressure_.boundary.size(), 0.0);
}

void FdemSolver::update_crack_pressure(const std::vector<double>& end_pressures) {
  if (end_pressures.size() != pressure_.end.size())
    throw Error("update_crack_pressure: the list of loaded crack elements changed");
  std::copy(end_pressures.begin(), end_pressures.end(), pressure_.end.begin());
}

void FdemSolver::set_pore_pressure(const std::vector<double>& vertex_pressure, double biot) {
  if (vertex_pressure.empty()) {
    pressure_.pore_force.clear();
    return;
  }
  std::vector<double> stress(topology_.triangle_count);
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    stress[t] = biot * (vertex_pressure[topology_.node_vertex[i]] + vertex_pressure[topology_.node_vertex[i + 1]] +
                        vertex_pressure[topology_.node_vertex[i + 2]]) / 3.0;
  }
  isotropic_stress_forces(stress, pressure_.pore_force);
}

void FdemSolver::set_thermal_stress(const std::vector<double>& triangle_stress) {
  if (!triangle_stress.empty() && triangle_stress.size() != static_cast<size_t>(topology_.triangle_count))
    throw Error("set_thermal_stress: one value per triangle is needed");
  pressure_.thermal_stress = triangle_stress;
}

// Forces s A grad N of an isotropic stress s per triangle, on the reference geometry.
void FdemSolver::isotropic_stress_forces(const std::vector<double>& triangle_stress, std::vector<double>& force) const {
  force.assign(2 * topology_.node_count(), 0.0);
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    const double scale = triangle_stress[t] * tri_.area[t];
    const double gx[3] = {-(tri_.dinv00[t] + tri_.dinv10[t]), tri_.dinv00[t], tri_.dinv10[t]};
    const double gy[3] = {-(tri_.dinv01[t] + tri_.dinv11[t]), tri_.dinv01[t], tri_.dinv11[t]};
    for (int k = 0; k < 3; ++k) force[2 * (i + k)] = scale * gx[k], force[2 * (i + k) + 1] = scale * gy[k];
  }
}

void FdemSolver::volumetric_strain(std::vector<double>& strain) const {
  settled();
  strain.resize(topology_.triangle_count);
  for (int t = 0; t < topology_.triangle_count; ++t) {
    const int i = 3 * t;
    double ux[3], uy[3];
    for (int k = 0; k < 3; ++k) ux[k] = nodes_.x[i + k] - nodes_.ref_x[i + k], uy[k] = nodes_.y[i + k] - nodes_.ref_y[i + k];
    const double dudx = tri_.dinv00[t] * (ux[1] - ux[0]) + tri_.dinv10[t] * (ux[2] - ux[0]);
    const double dvdy = tri_.dinv01[t] * (uy[1] - uy[0]) + tri_.dinv11[t] * (uy[2] - uy[0]);
    strain[t] = dudx + dvdy;
    if (!pressure_.thermal_stress.empty()) {  // K alpha_s theta over K
      const Material& m = options_.materials[tri_.material[t]];
      strain[t] -= pressure_.thermal_stress[t] * 3.0 * (1.0 - 2.0 * m.poisson_ratio) / m.youngs_modulus;
    }
  }
}

void FdemSolver::set_boundary_pressure(std::vector<int> boundary_edges, double pressure) {
  pressure_.boundary = std::move(boundary_edges);
  pressure_.boundary_pressure = pressure;
  pressure_.force.assign(8 * pressure_.crack.size() + 4 * pressure_.boundary.size(), 0.0);
}

// Consistent nodal forces of a pressure varying linearly along a face (Abuaisha et al. 2015, Eq. 7.24): with p0, p1
// at the ends, L (2 p0 + p1) / 6 and L (p0 + 2 p1) / 6, pushing the two faces apart along the normal.
void FdemSolver::add_crack_pressure_forces(const double* x, const double* y, double* fx, double* fy,
                                               double* stored) const {
  for (size_t k = 0; k < pressure_.crack.size(); ++k) {
    const int c = pressure_.crack[k];
    const int a0 = topology_.crack_a0[c], a1 = topology_.crack_a1[c], b0 = topology_.crack_b0[c], b1 = topology_.crack_b1[c];
    const double tx = 0.5 * ((x[a1] + x[b1]) - (x[a0] + x[b0])), ty = 0.5 * ((y[a1] + y[b1]) - (y[a0] + y[b0]));
    const double length = std::hypot(tx, ty), nx = ty / length, ny = -tx / length;  // from A towards B
    const double p0 = pressure_.end[2 * k], p1 = pressure_.end[2 * k + 1];
    const double f0 = length * (2.0 * p0 + p1) / 6.0, f1 = length * (p0 + 2.0 * p1) / 6.0;
    fx[a0] -= f0 * nx, fy[a0] -= f0 * ny, fx[b0] += f0 * nx, fy[b0] += f0 * ny;
    fx[a1] -= f1 * nx, fy[a1] -= f1 * ny, fx[b1] += f1 * nx, fy[b1] += f1 * ny;
    if (stored) {
      double* s = stored + 8 * k;
      s[0] = -f0 * nx, s[1] = -f0 * ny, s[2] = f0 * nx, s[3] = f0 * ny;
      s[4] = -f1 * nx, s[5] = -f1 * ny, s[6] = f1 * nx, s[7] = f1 * ny;
    }
  }
  for (size_t i = 0; i < pressure_.pore_force.size() / 2; ++i)
    fx[i] += pressure_.pore_force[2 * i], fy[i] += pressure_.pore_force[2 * i + 1];
  if (!pressure_.thermal_stress.empty()) add_thermal_forces(x, y, fx, fy);
  const double half_p = 0.5 * pressure_.boundary_pressure;  // -p n |edge| / 2 on each node, n outward
  for (size_t k = 0; k < pressure_.boundary.size(); ++k) {
    const int b = pressure_.boundary[k], n0 = topology_.boundary_node0[b], n1 = topology_.boundary_node1[b];
    const double fx_edge = -half_p * (y[n1] - y[n0]), fy_edge = half_p * (x[n1] - x[n0]);
    fx[n0] += fx_edge, fy[n0] += fy_edge, fx[n1] += fx_edge, fy[n1] += fy_edge;
    if (stored) {
      double* s = stored + 8 * pressure_.crack.size() + 4 * k;
      s[0] = s[2] = fx_edge, s[1] = s[3] = fy_edge;
    }
  }
}

// The thermal strain's stress is external work, but not the fluid's: its forces at x_n (kept by
// add_thermal_forces) against the velocities.
double FdemSolver::thermal_power() const {
  const std::vector<double>& force = pressure_.thermal_force;
  double power = 0.0;
  for (size_t i = 0; i < force.size() / 2; ++i)
    if (node_owned(static_cast<int>(i))) power += force[2 * i] * nodes_.vx[i] + force[2 * i + 1] * nodes_.vy[i];
  return power;
}

// Decomposed, each node's power is booked by the rank that owns it: a crack element between ranks is
// loaded on both, and a ghost's velocity is its owner's only until the step moves the owned nodes.
double FdemSolver::crack_pressure_power() const {
  double power = 0.0;
  for (size_t k = 0; k < pressure_.crack.size(); ++k) {
    const int c = pressure_.crack[k];
    const int node[4] = {topology_.crack_a0[c], topology_.crack_b0[c], topology_.crack_a1[c], topology_.crack_b1[c]};
    const double* f = &pressure_.force[8 * k];
    for (int j = 0; j < 4; ++j)
      if (node_owned(node[j])) power += f[2 * j] * nodes_.vx[node[j]] + f[2 * j + 1] * nodes_.vy[node[j]];
  }
  for (size_t i = 0; i < pressure_.pore_force.size() / 2; ++i)
    if (node_owned(static_cast<int>(i)))
      power += pressure_.pore_force[2 * i] * nodes_.vx[i] + pressure_.pore_force[2 * i + 1] * nodes_.vy[i];
  for (size_t k = 0; k < pressure_.boundary.size(); ++k) {
    const int b = pressure_.boundary[k], n0 = topology_.boundary_node0[b], n1 = topology_.boundary_node1[b];
    if (!node_owned(n0)) continue;  // both nodes are one triangle's
    const double* f = &pressure_.force[8 * pressure_.crack.size() + 4 * k];
    power += f[0] * nodes_.vx[n0] + f[1] * nodes_.vy[n0] + f[2] * nodes_.vx[n1] + f[3] * nodes_.vy[n1];
  }
  return power;
}

}  // namespace hydrofrac
