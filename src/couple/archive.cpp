// The coupled loop's and the cavity model's state for checkpoints.
#include <utility>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/couple/cavity.hpp"
#include "hydrofrac/couple/coupling.hpp"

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
  a.item("couple.loaded_cracks", loaded_cracks_);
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
  a.item("couple.broken_seen", broken_seen_);
  a.item("couple.steps", steps_);
  a.item("couple.volume_mismatch", last_mismatch_);
  a.item("couple.last_iterations", last_iterations_);
}

void CavityModel::archive(StateArchive& a) {
  a.item("cavity.wet_vertex", wet_vertex_, true);
  a.item("cavity.is_wet", is_wet_, true);
  a.item("cavity.wet", wet_);
  a.item("cavity.broken_seen", broken_seen_);
  double scalars[4] = {mass_, volume_, pressure_, wet_length_};
  a.item("cavity.scalars", scalars, 4);
  mass_ = scalars[0], volume_ = scalars[1], pressure_ = scalars[2], wet_length_ = scalars[3];
}

}  // namespace hydrofrac
