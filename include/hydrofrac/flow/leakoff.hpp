// Leak-off as a sink (uniform and Carter): what a fracture edge can lose over a step, and the
// complementarity that keeps a sink from pulling a vertex below the formation pressure.
#pragma once
#include <array>
#include <vector>

#include "hydrofrac/flow/feature.hpp"

namespace hydrofrac {

class LeakoffSinks : public FlowFeature {
 public:
  explicit LeakoffSinks(const FlowView& view);
  static bool wanted(const FlowOptions& options);
  const std::vector<double>& rates() const { return sink_rate_; }  // per fracture edge, m/s

  void start() override;
  void add_edge_sinks(double t0, double t1, std::vector<double>& at_vertex0,
                      std::vector<double>& at_vertex1) override;
  void new_step() override;
  bool settles_steps() const override { return view_.one_step_scheme; }
  void settle(StepRedo& redo) override;
  void account(double t0, double t1, FlowVolumes& volumes) override;
  void save_state(StateSlot slot) override { saved_exposure_[slot] = carter_exposure_; }
  void restore_state(StateSlot slot) override { carter_exposure_ = saved_exposure_[slot]; }
  void archive(StateArchive& a, FlowVolumes& volumes) override;

 private:
  double sink_volume(int edge, double t0, double t1) const;  // both faces, m2
  double sink_share(int edge) const;  // of that volume, what its ends' active sinks take: 0, 1/2, 1
  double limit(double t0, double t1) const;  // factor on the sinks, <= 1
  std::vector<int> undriven(const std::vector<double>& pressure, const std::vector<int>& held) const;
  std::vector<double> response_without_sink(int dof, const std::vector<double>& base, StepRedo& redo);
  void hold_at_formation(const std::vector<int>& held, const std::vector<std::vector<double>>& rise,
                         const std::vector<double>& base, std::vector<double>& predicted);

  // Per fracture edge: the time it has leaked for (Carter), s. A face has lost 2 C_L sqrt of it; the
  // clock runs only while the fluid pushes and as far as the supply lets it, so leak-off is delayed, not lost.
  std::vector<double> carter_exposure_;
  std::array<std::vector<double>, kStateSlots> saved_exposure_;
  std::vector<double> sink_rate_;  // per fracture edge: what the sink took in the last step, m/s
  // A sink needs the fluid to push: a vertex takes at most what keeps its step-end pressure at the
  // formation's (the initial pressure); the fraction of its full sink it takes, per dof.
  std::vector<double> sink_fraction_;
  std::vector<double> formation_pressure_;  // per dof
  double cap_ = 1.0;  // limit() as the last sources took it: the volumes are booked with it
};

}  // namespace hydrofrac
