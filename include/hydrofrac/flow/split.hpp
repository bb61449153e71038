// What a staggered coupling's split gives the flow: extra storage (set through FlowSolver) and, at each
// fetch of the mechanics' state, the volumes already stored through it, which the new openings and
// strains include and the flow must not count again. The flow calls it; the coupling owns it.
#pragma once
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/flow/feature.hpp"

namespace hydrofrac {

class StorageSplit {
 public:
  virtual ~StorageSplit() = default;
  // A fetch: per fracture edge the opening (m), per unknown the matrix volume (m2), already stored
  // since the step start; matrix is left alone when the split has no matrix storage.
  virtual void anticipate(std::vector<double>& fracture, std::vector<double>& matrix) = 0;
  virtual void begin_step() = 0;  // the state fetched last is the step's start
  virtual void save_state(StateSlot slot) = 0;
  virtual void restore_state(StateSlot slot) = 0;
  virtual void archive(StateArchive& a) = 0;
};

}  // namespace hydrofrac
