// The coupled loop's and the cavity model's state for checkpoints.
#include <utility>

#include <string>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/couple/cavity.hpp"
#include "hydrofrac/couple/coupling.hpp"
#include "hydrofrac/mech/decomposition.hpp"

namespace hydrofrac {

void CoupledLoop::archive(StateArchive& a) {
  using Named = std::pair<const char*, std::vector<double>*>;
  for (auto [name, values] : {Named{"couple.loaded_ends", &loaded_ends_}, Named{"couple.front_pressure", &front_pressure_},
                              Named{"couple.initial_pore_pressure", &initial_pore_pressure_},
                              Named{"couple.substep_ends", &substep_ends_},
                              Named{"couple.applied_pressure", &applied_pressure_}})
    a.item(name, *values);
  a.item("couple.wet", wet_);
  a.item("couple.wet_vertex", wet_vertex_);
  a.item("couple.loaded_edges", loaded_edges_);
  // The split archives its own state with the flow's; the second scalar is its largest compliance.
  double scalars[8] = {time_, split_.max_compliance(), dt_, wet_length_, initial_volume_, volume_start_, volume_expected_,
                        substep_compliance_};
  a.item("couple.scalars", scalars, 8);
  time_ = scalars[0], dt_ = scalars[2], wet_length_ = scalars[3];
  initial_volume_ = scalars[4], volume_start_ = scalars[5], volume_expected_ = scalars[6];
  substep_compliance_ = scalars[7];
  double wall[3] = {timings_.flow, timings_.mechanics, timings_.exchange};
  a.item("couple.wall_time", wall, 3);
  timings_ = {wall[0], wall[1], wall[2]};
  solid_.archive(a);
  a.item("couple.steps", steps_);
  a.item("couple.volume_mismatch", last_mismatch_);
  a.item("couple.last_iterations", last_iterations_);
  if (!a.loading()) return;
  solid_.refresh();
  if (!solid_.decomposed()) return;
  // A piece's fluid loads are not in the mechanics' checkpoint (its lists are the piece's): the ones it held.
  load_faces();
  const bool followed = options_.mode == CouplingMode::Dynamic && options_.substep_pressure && substep_compliance_ > 0.0;
  if (followed && !loaded_edges_.empty() && substep_ends_.size() == loaded_ends_.size()) solid_.update_load(substep_ends_);
  load_borehole_walls();
  load_pore_pressure();
}

// Decomposed, in the layout of one rank (the wet vertices are kept in it; the wet elements are gathered
// by their whole-mesh numbers), so that the checkpoint restarts on any number of ranks.
void CavityModel::archive(StateArchive& a) {
  a.item("cavity.wet_vertex", wet_vertex_, true);
  double scalars[5] = {mass_, volume_, pressure_, wet_length_, static_cast<double>(wet_count_)};
  a.item("cavity.scalars", scalars, 5);
  mass_ = scalars[0], volume_ = scalars[1], pressure_ = scalars[2], wet_length_ = scalars[3];
  wet_count_ = static_cast<int>(scalars[4]);
  if (!piece_.share) {
    a.item("cavity.is_wet", is_wet_, true);
    a.item("cavity.wet", wet_);
    a.item("cavity.broken_seen", broken_seen_);
    return;
  }
  const PieceShare& share = *piece_.share;
  std::vector<int> booked_global;
  std::vector<double> flags;
  for (int c = 0; c < topology_.crack_count(); ++c)
    if (share.crack_booked[c]) booked_global.push_back(share.global_crack[c]), flags.push_back(is_wet_[c]);
  std::vector<char> whole;
  std::vector<int> wet;
  if (!a.loading())
    for (double flag : gather_on_root(share.comm, booked_global, flags, 1, share.global_crack_count))
      whole.push_back(static_cast<char>(flag));
  for (int c = 0; c < static_cast<int>(whole.size()); ++c)
    if (whole[c]) wet.push_back(c);
  long seen = mechanics_.broken_count();
  a.item("cavity.is_wet", whole);
  a.item("cavity.wet", wet);
  a.item("cavity.broken_seen", seen);
  if (!a.loading()) return;
  if (whole.size() != static_cast<size_t>(share.global_crack_count))
    throw InputError("option -restart: the checkpoint's cavity.is_wet holds " + std::to_string(whole.size()) +
                     " values, the mesh needs " + std::to_string(share.global_crack_count));
  wet_.clear();
  for (int c = 0; c < topology_.crack_count(); ++c)
    if ((is_wet_[c] = whole[share.global_crack[c]])) wet_.push_back(c);
  broken_seen_ = mechanics_.piece_breaks();
}

}  // namespace hydrofrac
