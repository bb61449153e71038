#include "hydrofrac/mech/physics.hpp"

#include <cmath>

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

MechanicsPhysics::MechanicsPhysics(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology,
                                   MechOptions options, double time_end)
    : comm_(comm), mesh_(mesh), topology_(topology),
      solver_(std::make_unique<FdemSolver>(comm, mesh, topology, std::move(options))), time_end_(time_end) {}

void MechanicsPhysics::step() {
  LogStageScope stage(log_stages().mechanics);
  if (solver_->time() + solver_->dt() >= time_end_ * (1 - 1e-12)) solver_->request_energy();  // the last row
  solver_->step();
}

bool MechanicsPhysics::row_due(double next_row) const {
  return solver_->energy_evaluated() && solver_->energies().time >= next_row - 1e-15;
}

void MechanicsPhysics::wall_split(double steps_s, JsonObject& wall, std::string& line) const {
  wall.add("mechanics_s", steps_s);
  line = formatted("mechanics %.2f s", steps_s);
}

// The FDEM mesh: every triangle has its own three nodes, every interior edge a crack element.
bool MechanicsPhysics::output_mesh(OutputMesh& out, OutputLayout& layout) const {
  const NodeState& nodes = solver_->nodes();
  const int n = topology_.node_count();
  for (int i = 0; i < n; ++i) out.node_xy.insert(out.node_xy.end(), {nodes.ref_x[i], nodes.ref_y[i]});
  out.triangle_nodes.resize(n);
  for (int i = 0; i < n; ++i) out.triangle_nodes[i] = i;
  for (int c = 0; c < topology_.crack_count(); ++c)
    out.crack_nodes.insert(out.crack_nodes.end(), {topology_.crack_a0[c], topology_.crack_a1[c]});
  out.triangle_region = mesh_.triangle_region;
  for (int t = 0; t < topology_.triangle_count; ++t) out.triangle_material.push_back(solver_->triangle_material(t));
  out.triangle_grain = solver_->triangle_grain();
  out.crack_preexisting.assign(topology_.crack_preexisting.begin(), topology_.crack_preexisting.end());
  layout.fdem = true;
  layout.node_vertex = topology_.node_vertex;
  layout.crack_of_edge = topology_.edge_crack;
  return true;
}

void MechanicsPhysics::frame_fields(const OutputLayout& /*layout*/, FieldFrame& frame) const {
  const NodeState& nodes = solver_->nodes();
  const int n = topology_.node_count();
  Field displacement{"displacement", 3, std::vector<double>(3 * n, 0.0)};
  Field velocity{"velocity", 3, std::vector<double>(3 * n, 0.0)};
  for (int i = 0; i < n; ++i) {
    displacement.values[3 * i] = nodes.x[i] - nodes.ref_x[i];
    displacement.values[3 * i + 1] = nodes.y[i] - nodes.ref_y[i];
    velocity.values[3 * i] = nodes.vx[i];
    velocity.values[3 * i + 1] = nodes.vy[i];
  }
  Field stress{"stress", 6, std::vector<double>(6 * topology_.triangle_count, 0.0)};
  for (int t = 0; t < topology_.triangle_count; ++t) {
    double s[4];
    solver_->triangle_stress(t, s);
    double* out = &stress.values[6 * t];
    out[0] = s[0], out[1] = s[1], out[2] = s[3], out[3] = s[2];  // xx yy zz xy yz xz
  }
  const int nc = topology_.crack_count();
  Field state{"crack_state", 1, std::vector<double>(nc, 0.0)};  // CrackState: 0 intact, 1 yielded, 2 broken
  Field damage{"crack_damage", 1, std::vector<double>(nc, 0.0)};
  Field opening{"crack_opening", 1, std::vector<double>(nc)}, slip{"crack_slip", 1, std::vector<double>(nc)};
  Field aperture{"crack_aperture", 1, std::vector<double>(nc)};
  for (int c = 0; c < nc; ++c) {
    solver_->crack_opening_slip(c, opening.values[c], slip.values[c]);
    state.values[c] = static_cast<int>(solver_->crack_state(c));
    damage.values[c] = solver_->crack_damage(c);
    aperture.values[c] = solver_->crack_aperture(c);
  }
  frame.node_fields.push_back(std::move(displacement));
  frame.node_fields.push_back(std::move(velocity));
  frame.triangle_fields.push_back(std::move(stress));
  for (Field* f : {&state, &damage, &opening, &slip, &aperture}) frame.crack_fields.push_back(std::move(*f));
}

// Alone, the energy balance, the fracture and the reaction on each support (N/m); driven by a
// coupling, the coupling reports what it needs of the mechanics.
void MechanicsPhysics::series(const Stepper& clock, SeriesRow& row) const {
  if (&clock != this) return;
  const EnergyTerms& e = solver_->energies();
  row.add("kinetic_energy", e.kinetic);
  row.add("elastic_energy", e.elastic);
  row.add("external_work", e.external_work);
  row.add("damping_dissipation", e.damping_dissipation);
  row.add("energy_balance_error", e.balance_error);
  row.add("max_velocity", e.max_velocity);
  if (solver_->fracturing()) {
    row.add("fracture_energy", e.fracture_dissipation);
    row.add("friction_energy", e.friction_dissipation);
    row.add("broken_count", static_cast<double>(solver_->broken_count()));
    row.add("broken_length_tensile", solver_->broken_length(0));
    row.add("broken_length_shear", solver_->broken_length(1));
    row.add("broken_length_mixed", solver_->broken_length(2));
  }
  const auto& conditions = solver_->options().boundary_conditions;
  for (size_t k = 0; k < conditions.size(); ++k)
    if (conditions[k].is_displacement()) {
      double rx, ry;
      solver_->boundary_reaction(static_cast<int>(k), rx, ry);
      row.add("reaction_" + conditions[k].boundary + "_x", rx);
      row.add("reaction_" + conditions[k].boundary + "_y", ry);
    }
}

void MechanicsPhysics::start_lines(const Stepper& clock, Lines& lines) const {
  lines.push_back(formatted("FDEM topology: %d nodes, %d crack elements, %d boundary edges", topology_.node_count(),
                            topology_.crack_count(), topology_.boundary_edge_count()));
  const StableStep& s = solver_->stable_step();
  lines.push_back(formatted("stable step: %.4e s (Lanczos 2/omega_max); classical estimates: CST h/c_p %.4e s, "
                            "penalty spring %.4e s; using %.4e s (safety %.3g)", s.lanczos, s.triangle_cfl,
                            s.penalty_limit, s.used, solver_->options().dt_safety));
  if (solver_->fracturing()) process_zone_lines(lines);
  std::string line = formatted("penalty pn = %.4g Pa, damping mu = %.4g kg/(m s)", solver_->penalty_normal(),
                               solver_->damping());
  if (&clock == this) line += formatted(", %.0f steps to t_end = %.4g s", std::ceil(time_end_ / s.used), time_end_);
  lines.push_back(line);
}

// The process zone against the mesh (Abuaisha et al. 2015, Eqs. 7.15/7.16), with the hint that helps.
void MechanicsPhysics::process_zone_lines(Lines& lines) const {
  double short_crack, long_crack;
  const double h = mesh_.mean_edge_length(), smallest = mesh_.min_edge_length();
  solver_->process_zone(h, short_crack, long_crack);
  lines.push_back(formatted("process zone (Abuaisha et al. 2015, Eqs. 7.15/7.16): %.4g m (short crack), %.4g m "
                            "(long crack); mean h = %.4g m gives %.1f elements across the smaller, the smallest "
                            "h = %.4g m %.1f", short_crack, long_crack, h, long_crack / h, smallest,
                            long_crack / smallest));
  if (smallest > long_crack / 3.0)  // nowhere fine enough (a graded mesh is judged by its refined part)
    lines.push_back(formatted("warning: the mesh is too coarse for the process zone: aim for 3-5 elements across "
                              "%.4g m (-mesh_size or -mesh_refine_size <= %.3g m)", long_crack, long_crack / 3.0));
}

void MechanicsPhysics::end_lines(const Stepper& clock, Lines& lines) const {
  const EnergyTerms& e = solver_->energies();
  if (&clock == this)
    lines.push_back(formatted("final energies (J/m): kinetic %.4e, elastic %.4e, external work %.4e, damping %.4e; "
                              "balance error %.2e", e.kinetic, e.elastic, e.external_work, e.damping_dissipation,
                              e.balance_error));
  if (solver_->fracturing())
    lines.push_back(formatted("fracture: %ld broken crack elements, length %.4g m tensile, %.4g m shear, %.4g m "
                              "mixed; fracture energy %.4e J/m, friction %.4e J/m", solver_->broken_count(),
                              solver_->broken_length(0), solver_->broken_length(1), solver_->broken_length(2),
                              e.fracture_dissipation, e.friction_dissipation));
}

void MechanicsPhysics::summary(JsonObject& top, JsonObject& mesh) const {
  mesh.add("fdem_nodes", static_cast<long>(topology_.node_count()))
      .add("crack_elements", static_cast<long>(topology_.crack_count()))
      .add("boundary_edges", static_cast<long>(topology_.boundary_edge_count()));
  JsonObject step;
  const StableStep& s = solver_->stable_step();
  step.add("dt_s", s.used).add("lanczos_s", s.lanczos).add("triangle_cfl_s", s.triangle_cfl)
      .add("penalty_limit_s", s.penalty_limit).add("safety", solver_->options().dt_safety);
  top.add_raw("time_step", step.str(2)).add("steps", solver_->step_count())
      .add("broken_crack_elements", solver_->broken_count()).add("simulated_time_s", solver_->time())
      .add("state_bytes_per_triangle",
           static_cast<double>(solver_->state_bytes()) / std::max(1, mesh_.triangle_count()));
  if (solver_->fracturing()) {
    JsonObject broken;
    broken.add("tensile", solver_->broken_length(0)).add("shear", solver_->broken_length(1))
        .add("mixed", solver_->broken_length(2));
    top.add_raw("broken_length_m", broken.str(2));
  }
}

}  // namespace hydrofrac
