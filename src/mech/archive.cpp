// The mechanics' state for checkpoints: everything a step changes (the setup rebuilds the rest).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/solver.hpp"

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
  settled();
  if (share_) {
    archive_pieces(a);
  } else {
    using Named = std::pair<const char*, std::vector<double>*>;
    for (auto [name, values] :
         {Named{"mech.x", &nodes_.x}, Named{"mech.y", &nodes_.y}, Named{"mech.vx", &nodes_.vx},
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
    }
    if (contact_) contact_->archive(a);
  }
  archive_totals(a);
  // The boundary loads' last forces are not stored: the next step sets them before it reads them.
  // Decomposed, the fluid loads are the cavity's, which loads the faces again before every step: the
  // lists are stored empty (they are a piece's).
  CrackPressure none;
  CrackPressure& fluid = share_ ? none : pressure_;
  a.item("mech.pressure_cracks", fluid.crack);
  a.item("mech.pressure_ends", fluid.end);
  a.item("mech.pressure_boundary", fluid.boundary);
  a.item("mech.boundary_pressure", fluid.boundary_pressure);
  a.item("mech.pressure_force", fluid.force);
  a.item("mech.pore_force", fluid.pore_force);
  std::vector<char> closed = quasistatic_ ? quasistatic_->closed : std::vector<char>();
  archive_closed_joints(a, closed);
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
}

// Sums that each rank of a decomposed run books for its own part (work, dissipation, breakage, reactions):
// stored summed over the ranks; restored on rank 0, the others starting from 0 (only their sums are read).
void FdemSolver::archive_totals(StateArchive& a) {
  int rank = 0;
  if (share_) MPI_Comm_rank(share_->comm, &rank);
  Fracture& f = fracture_;
  double booked[10] = {fluid_work_, external_work_, damping_dissipation_, f.dissipated, f.friction, contact_friction_,
                       static_cast<double>(f.broken_count), f.broken_length[0], f.broken_length[1], f.broken_length[2]};
  std::vector<double> reaction_x = constraints_.reaction_x, reaction_y = constraints_.reaction_y;
  if (share_ && !a.loading()) {
    reduce(booked, 10, MPI_SUM);
    reduce(reaction_x.data(), static_cast<int>(reaction_x.size()), MPI_SUM);
    reduce(reaction_y.data(), static_cast<int>(reaction_y.size()), MPI_SUM);
  }
  double totals[9] = {initial_energy_, energy_floor_, max_abs_work_, booked[0], kinetic_plus_,
                      booked[1], booked[2], initial_cross_, initial_half_work_};
  a.item("mech.energy_totals", totals, 9);
  booked[0] = totals[3], booked[1] = totals[5], booked[2] = totals[6];
  initial_energy_ = totals[0], energy_floor_ = totals[1], max_abs_work_ = totals[2];
  kinetic_plus_ = totals[4], initial_cross_ = totals[7], initial_half_work_ = totals[8];
  if (options_.fracturing) {
    a.item("mech.fracture_dissipated", booked[3]);
    a.item("mech.fracture_friction", booked[4]);
    a.item("mech.broken_length", &booked[7], 3);
    long count = std::lround(booked[6]);
    a.item("mech.broken_count", count);
    booked[6] = static_cast<double>(count);
  }
  a.item("mech.contact_friction", booked[5]);
  double contact_totals[4] = {last_contact_.energy, last_contact_.friction, static_cast<double>(last_contact_.contacts),
                              last_contact_.max_penetration};
  a.item("mech.contact_totals", contact_totals, 4);
  last_contact_ = {contact_totals[0], contact_totals[1], static_cast<int>(contact_totals[2]), contact_totals[3]};
  a.item("mech.reaction_x", reaction_x, true);
  a.item("mech.reaction_y", reaction_y, true);
  if (!a.loading()) return;
  if (share_) {  // every rank reports the totals; rank 0 carries them on
    booked_.broken_count = std::lround(booked[6]);
    for (int mode = 0; mode < 3; ++mode) booked_.broken_length[mode] = booked[7 + mode];
    booked_.reaction_x = reaction_x, booked_.reaction_y = reaction_y;
    if (rank != 0) {
      std::fill(std::begin(booked), std::end(booked), 0.0);
      std::fill(reaction_x.begin(), reaction_x.end(), 0.0);
      std::fill(reaction_y.begin(), reaction_y.end(), 0.0);
    }
  }
  fluid_work_ = booked[0], external_work_ = booked[1], damping_dissipation_ = booked[2];
  f.dissipated = booked[3], f.friction = booked[4], contact_friction_ = booked[5];
  f.broken_count = std::lround(booked[6]);
  for (int mode = 0; mode < 3; ++mode) f.broken_length[mode] = booked[7 + mode];
  constraints_.reaction_x = reaction_x, constraints_.reaction_y = reaction_y;
}

namespace {
// An array of the whole mesh's layout (per node or per crack element, `per` values each) in a decomposed
// run's checkpoint: gathered from the ranks' own entries onto rank 0 to store; on loading, each rank
// takes its piece's entries (ghosts included) by their global numbers. Returns the whole array (on
// rank 0 when storing, on every rank when loading; empty elsewhere). optional: an empty array (a state
// that is off, on every rank) is stored and loaded empty.
template <class T>
std::vector<T> whole_mesh_item(StateArchive& a, const char* name, std::vector<T>& values, int per, MPI_Comm comm,
                     const std::vector<int>& mine_local, const std::vector<int>& mine_global,
                     const std::vector<int>& global_of_local, int global_count, bool optional = false) {
  std::vector<T> whole;
  if (!a.loading() && !(optional && values.empty())) {
    std::vector<double> mine;
    for (int e : mine_local)
      for (int k = 0; k < per; ++k) mine.push_back(static_cast<double>(values[per * e + k]));
    const std::vector<double> gathered = gather_on_root(comm, mine_global, mine, per, global_count);
    for (double v : gathered) whole.push_back(static_cast<T>(v));
  }
  a.item(name, whole);
  if (!a.loading()) return whole;
  if (optional && whole.empty()) {
    values.clear();
    return whole;
  }
  values.resize(static_cast<size_t>(per) * global_of_local.size());
  if (whole.size() != static_cast<size_t>(per) * global_count)
    throw InputError(std::string("option -restart: the checkpoint's ") + name + " holds " +
                     std::to_string(whole.size()) + " values, the mesh needs " + std::to_string(per * global_count));
  for (size_t e = 0; e < global_of_local.size(); ++e)
    for (int k = 0; k < per; ++k) values[per * e + k] = whole[static_cast<size_t>(per) * global_of_local[e] + k];
  return whole;
}
}  // namespace

// The quasi-static solve's closed joints (its active set to start from; empty where none ran): decomposed,
// in the one-rank layout, each element's flag from the rank that books it.
void FdemSolver::archive_closed_joints(StateArchive& a, std::vector<char>& closed) const {
  if (!share_) return a.item("mech.quasistatic_closed", closed);
  std::vector<int> booked_local, booked_global;
  for (int c = 0; c < topology_.crack_count(); ++c)
    if (share_->crack_booked[c]) booked_local.push_back(c), booked_global.push_back(share_->global_crack[c]);
  whole_mesh_item(a, "mech.quasistatic_closed", closed, 1, share_->comm, booked_local, booked_global,
                  share_->global_crack, share_->global_crack_count, true);
}

// A decomposed run's checkpoint in the layout a run on one rank writes, so that it restarts on any
// number of ranks: the owned nodes and the booked crack elements of every piece, in the whole mesh's
// numbering. The list of elements off the pristine branches is rebuilt from their flags (it is kept in
// element order, so the forces add up as they did).
void FdemSolver::archive_pieces(StateArchive& a) {
  if (contact_) throw Error("internal: a decomposed run's checkpoint with contact is not written in this version");
  std::vector<int> owned_local, owned_global, node_global(topology_.node_count());
  for (int i = 0; i < topology_.node_count(); ++i) {
    node_global[i] = static_cast<int>(global_node(i));
    if (share_->owns_node(i)) owned_local.push_back(i), owned_global.push_back(node_global[i]);
  }
  const int nodes = 3 * share_->global_triangle_count;
  for (auto [name, values] : {std::pair{"mech.x", &nodes_.x}, std::pair{"mech.y", &nodes_.y},
                              std::pair{"mech.vx", &nodes_.vx}, std::pair{"mech.vy", &nodes_.vy},
                              std::pair{"mech.fx", &nodes_.fx}, std::pair{"mech.fy", &nodes_.fy}})
    whole_mesh_item(a, name, *values, 1, share_->comm, owned_local, owned_global, node_global, nodes);
  if (!options_.fracturing) return;
  std::vector<int> booked_local, booked_global;
  for (int c = 0; c < topology_.crack_count(); ++c)
    if (share_->crack_booked[c]) booked_local.push_back(c), booked_global.push_back(share_->global_crack[c]);
  const int cracks = share_->global_crack_count;
  Fracture& f = fracture_;
  for (auto [name, values] : {std::pair{"mech.damage", &f.damage}, std::pair{"mech.plastic_slip", &f.plastic_slip}})
    whole_mesh_item(a, name, *values, 2, share_->comm, booked_local, booked_global, share_->global_crack, cracks);
  whole_mesh_item(a, "mech.broken", f.broken, 2, share_->comm, booked_local, booked_global, share_->global_crack,
                  cracks);
  const std::vector<std::uint8_t> pristine =
      whole_mesh_item(a, "mech.pristine", f.pristine, 1, share_->comm, booked_local, booked_global, share_->global_crack,
                      cracks);
  // The one-rank layout's list (its capacity every element): rank 0 makes it from the gathered flags.
  std::vector<int> active;
  int active_count = 0;
  if (!a.loading()) {
    active.assign(pristine.empty() ? 0 : cracks, 0);
    for (int c = 0; c < static_cast<int>(pristine.size()); ++c)
      if (!pristine[c]) active[active_count++] = c;
  }
  std::vector<int> newly_broken;  // emptied by every step
  a.item("mech.active", active);
  a.item("mech.active_count", active_count);
  a.item("mech.newly_broken", newly_broken);
  if (!a.loading()) return;
  f.active_count = 0;
  for (int c = 0; c < topology_.crack_count(); ++c)
    if (!f.pristine[c]) f.active[f.active_count++] = c;
}

}  // namespace hydrofrac
