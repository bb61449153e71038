// Cavitation: the fluid pulls no lower than -flow_cavitation_pressure. A primal-dual active set per
// step: a vertex the fluid would pull below it is held there by a stiff penalty; what the penalty
// injects is void, not fluid (vapour, m2 per dof). A held vertex whose vapour the step would more
// than fill is filling: free, with its vapour as a sink over the step.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "hydrofrac/flow/feature.hpp"

namespace hydrofrac {

class Cavitation : public FlowFeature {
 public:
  explicit Cavitation(const FlowView& view);
  static bool wanted(const FlowOptions& options) { return std::isfinite(options.cavitation_pressure); }
  void vapour(std::vector<double>& per_vertex) const;  // m2

  void add_operator(OperatorTerms& terms) override;
  void mark_held(std::vector<char>& held) const override;
  void add_sources(double t0, double t1, std::vector<double>& sources) const override;
  void add_owned_rhs(double* rhs) const override;
  bool settles_steps() const override { return true; }
  void settle(StepRedo& redo) override;
  void account(double t0, double t1, FlowVolumes& volumes) override;
  void save_state(StateSlot slot) override { saved_vapour_[slot] = vapour_; }
  void restore_state(StateSlot slot) override { vapour_ = saved_vapour_[slot]; }
  void archive(StateArchive& a, FlowVolumes& volumes) override;

 private:
  enum State : char { kFree = 0, kHeld = 1, kFilling = 2 };
  void collect_held_rows(const OperatorTerms& terms);
  void set_penalty(const OperatorTerms& terms);
  double storage(int dof) const;  // matrix, fractures, poroelastic (m2/Pa)

  std::vector<char> state_;            // per dof, this step
  std::vector<double> vapour_;         // per dof: void the fluid has not filled, m2
  std::array<std::vector<double>, kStateSlots> saved_vapour_;
  std::vector<double> vapour_rate_;    // per dof: void made in the last step, m2/s (negative: filled)
  // Per dof, set at each assembly: a thousand times the row's own conductance and storage over the step.
  std::vector<double> penalty_;
  std::vector<double> penalty_boost_;  // per dof: the factor a held vertex needed to stay within the tolerance
  std::vector<MatrixEntry> held_rows_;  // every conductance entry of a held row (all ranks)
};

}  // namespace hydrofrac
