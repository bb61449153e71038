// The coupling's volume guard: the crack volume the mechanics opened against the fluid the fractures
// hold, each coupling step.
#include <algorithm>
#include <cmath>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/couple/coupling.hpp"

namespace hydrofrac {

// The fluid the fractures hold and the crack volume the mechanics opened differ only by the split's lag;
// when they part by more than -couple_max_volume_mismatch and keep parting, the split has failed (the
// fluid would be in deep tension, or the crack far fuller than the fluid in it), and the run stops with
// a hint. A failing split diverges: a burst that outran the fluid on a free path went 20 -> 117 % in four
// steps. A lag being made up shrinks every step: where the confinement holds a notch shut, the fluid
// sits in the split's storage until its pressure passes the closure stress and the notch opens (an
// inclined notch under in-situ stress, kgd_turning: 1000, 1138, 410, 172, 118, 63 % over its first six
// steps), which the guard must not read as a failure.
void CoupledLoop::check_volumes() {
  if (options_.max_volume_mismatch <= 0.0) return;
  const double held = initial_volume_ + flow_.volumes().fracture, opened = crack_volume();
  if (held == 0.0 && opened == 0.0) return;
  // Relative to the smaller of the two, but not below 1 % of the fluid pumped in: where leak-off takes
  // nearly all of it (a notch exposed at t = 0), what the fractures hold is within the split's lag of
  // zero. Fluid the fractures hold cannot be negative.
  const double scale = std::max(std::min(held, std::max(opened, 1e-300)), 0.01 * flow_.volumes().injected);
  const double mismatch = held > 0.0 ? std::abs(opened - held) / scale : INFINITY;
  const bool shrinking = mismatch < last_mismatch_;
  last_mismatch_ = mismatch;
  if (steps_ < 3 || (shrinking && std::isfinite(opened))) return;
  // Fluid ahead of a fracture the confinement still holds shut (most of its wet length in contact)
  // is the closure lag, not a failed split: shale_multistage's notches stay shut 0.24 s (six steps)
  // while the split stores 37 x what the rock has opened, and then the two converge.
  if (held > opened && std::isfinite(opened) && shut_share() > 0.5) return;
  if (mismatch > options_.max_volume_mismatch || !std::isfinite(opened))
    throw InstabilityError(
        "coupling step " + std::to_string(steps_) + " at t = " + format_number(time_) + " s: the crack volume the " +
        "mechanics opened (" + format_number(opened) + " m2) and the fluid the fractures hold (" +
        format_number(held) + " m2) " +
        (held > 0.0 ? "differ by " + format_number(100.0 * mismatch) + " %" : "(negative)") +
        ": the staggered split failed; try " + split_hint(held > opened));
}

double CoupledLoop::shut_share() const {
  double shut = 0.0, wet = 0.0;
  for (int e : loaded_edges_) {
    double opening, slip;
    solid_.opening_slip(e, opening, slip);
    wet += solid_.length(e);
    if (opening <= 0.0) shut += solid_.length(e);
  }
  return wet > 0.0 ? shut / wet : 0.0;
}

}  // namespace hydrofrac
