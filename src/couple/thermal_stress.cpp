#include "hydrofrac/couple/thermal_stress.hpp"

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

// Plane strain with the thermal strain in all three directions: sigma = C eps - (3 lambda + 2 mu)
// (alpha_s / 3) theta I = C eps - K alpha_s theta I.
// Decomposed, the mechanics' triangles are its piece's: each takes the heat of its whole-mesh vertices.
ThermalStressPhysics::ThermalStressPhysics(FdemSolver& mechanics, const HeatSolver& heat, const ContinuumMesh& mesh,
                                           const FdemPiece* piece)
    : mechanics_(mechanics), heat_(heat), mesh_(mesh), piece_(piece),
      modulus_(mechanics.topology().triangle_count), reference_(mesh.vertex_count()) {
  for (int v = 0; v < mesh.vertex_count(); ++v)
    reference_[v] = heat.options().reference_temperature(mesh.vertex_x[v], mesh.vertex_y[v], 0.0);
  const std::vector<Material>& materials = mechanics_.options().materials;
  for (int t = 0; t < static_cast<int>(modulus_.size()); ++t) {
    const Material& m = materials[mechanics_.triangle_material(t)];
    modulus_[t] = m.youngs_modulus / (3.0 * (1.0 - 2.0 * m.poisson_ratio)) *
                  heat_.options().properties_of(piece_ ? piece_->global_triangle[t] : t).thermal_expansion;
  }
}

void ThermalStressPhysics::before_step(double /*dt*/) {
  if (heat_.step_count() == heat_steps_seen_) return;  // the temperature has not moved
  heat_steps_seen_ = heat_.step_count();
  const std::vector<double>& now = heat_.temperature();
  const std::vector<double>& start = reference_;
  std::vector<double> stress(modulus_.size());
  for (int t = 0; t < static_cast<int>(stress.size()); ++t) {
    const int* node_vertex = &mechanics_.topology().node_vertex[3 * t];  // FDEM triangle t is its mesh's t
    int v[3];
    for (int k = 0; k < 3; ++k) v[k] = piece_ ? piece_->global_vertex[node_vertex[k]] : node_vertex[k];
    const double change = (now[v[0]] - start[v[0]] + now[v[1]] - start[v[1]] + now[v[2]] - start[v[2]]) / 3.0;
    stress[t] = modulus_[t] * change;
  }
  mechanics_.set_thermal_stress(stress);
}

void ThermalStressPhysics::start_lines(const Stepper& /*clock*/, Lines& lines) const {
  lines.push_back(std::string("thermal stress: K alpha_s (T - T0) on every triangle, T0 ") +
                  (heat_.options().reference_given ? "-heat_reference_temperature" : "the initial field") +
                  " (the in-situ stress is the stress at T0), renewed after each heat step");
}

}  // namespace hydrofrac
