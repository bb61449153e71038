// The mechanics' state for checkpoints: everything a step changes (the setup rebuilds the rest).
#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/mech/solver.hpp"

#include <utility>

namespace hydrofrac {

void Contact::archive(StateArchive& a) {
  std::vector<int> edges = edges_;
  a.item("contact.surface_edges", edges);
  if (!a.loading()) return;
  // Replay the marks in their order: the boundary edges (marked by the constructor) come first, and the
  // order of the lists decides the order of the force sums.
  for (int edge : edges) mark_surface(edge / 3, edge % 3);
}

void FdemSolver::archive(StateArchive& a) {
  using Named = std::pair<const char*, std::vector<double>*>;
  for (auto [name, values] : {Named{"mech.x", &nodes_.x}, Named{"mech.y", &nodes_.y}, Named{"mech.vx", &nodes_.vx},
                              Named{"mech.vy", &nodes_.vy}, Named{"mech.fx", &nodes_.fx}, Named{"mech.fy", &nodes_.fy}})
    a.item(name, *values, true);
  if (options_.fracturing) {
    Fracture& f = fracture_;
    a.item("mech.damage", f.damage, true);
    a.item("mech.plastic_slip", f.plastic_slip, true);
    a.item("mech.broken", f.broken, true);
    a.item("mech.pristine", f.pristine, true);
    a.item("mech.active", f.active, true);
    a.item("mech.active_count", f.active_count);
    a.item("mech.newly_broken", f.newly_broken);
    a.item("mech.fracture_dissipated", f.dissipated);
    a.item("mech.fracture_friction", f.friction);
    a.item("mech.broken_length", f.broken_length, 3);
    a.item("mech.broken_count", f.broken_count);
  }
  if (contact_) contact_->archive(a);
  a.item("mech.contact_friction", contact_friction_);
  double contact_totals[4] = {last_contact_.energy, last_contact_.friction, static_cast<double>(last_contact_.contacts),
                              last_contact_.max_penetration};
  a.item("mech.contact_totals", contact_totals, 4);
  last_contact_ = {contact_totals[0], contact_totals[1], static_cast<int>(contact_totals[2]), contact_totals[3]};
  a.item("mech.load_force", loads_.force, true);
  a.item("mech.reaction_x", constraints_.reaction_x, true);
  a.item("mech.reaction_y", constraints_.reaction_y, true);
  a.item("mech.pressure_cracks", pressure_.crack);
  a.item("mech.pressure_ends", pressure_.end);
  a.item("mech.pressure_boundary", pressure_.boundary);
  a.item("mech.boundary_pressure", pressure_.boundary_pressure);
  a.item("mech.pressure_force", pressure_.force);
  a.item("mech.pore_force", pressure_.pore_force);
  std::vector<char> closed = quasistatic_ ? quasistatic_->closed : std::vector<char>();
  a.item("mech.quasistatic_closed", closed);
  if (a.loading() && !closed.empty()) {  // the active set to start from; the factorisation is redone
    if (!quasistatic_) quasistatic_ = std::make_unique<QuasiStatic>();
    quasistatic_->closed = closed;
    quasistatic_->ready = false;
  }
  a.item("mech.time", time_);
  a.item("mech.step_count", step_count_);
  a.item("mech.energy_requested", energy_requested_);
  a.item("mech.energy_evaluated", energy_evaluated_);
  double energies[10] = {last_.time, last_.kinetic, last_.elastic, last_.external_work, last_.fluid_work,
                         last_.damping_dissipation, last_.fracture_dissipation, last_.friction_dissipation,
                         last_.max_velocity, last_.balance_error};
  a.item("mech.energies", energies, 10);
  last_ = {energies[0], energies[1], energies[2], energies[3], energies[4], energies[5],
           energies[6], energies[7], energies[8], energies[9]};
  double totals[9] = {initial_energy_, energy_floor_, max_abs_work_, fluid_work_, kinetic_plus_,
                       external_work_, damping_dissipation_, initial_cross_, initial_half_work_};
  a.item("mech.energy_totals", totals, 9);
  initial_energy_ = totals[0], energy_floor_ = totals[1], max_abs_work_ = totals[2], fluid_work_ = totals[3];
  kinetic_plus_ = totals[4], external_work_ = totals[5], damping_dissipation_ = totals[6];
  initial_cross_ = totals[7], initial_half_work_ = totals[8];
}

}  // namespace hydrofrac
