// Borehole wells: a well's curve walls in a hole full of fluid at one pressure (one unknown). The
// hole stores V c_f per unit pressure, and what it grows by (the mechanics' volume, coupled; rigid
// otherwise) takes fluid.
#pragma once
#include <array>
#include <vector>

#include "hydrofrac/flow/feature.hpp"

namespace hydrofrac {

class BoreholeWells : public FlowFeature {
 public:
  explicit BoreholeWells(const FlowView& view);  // every borehole well
  static bool wanted(const FlowOptions& options);
  std::vector<int> wells() const;  // index into the options' wells

  void restart_accounting() override;
  void fetch(const ApertureSource& source, double span) override;
  bool operator_moved() const override;
  void add_storage(std::vector<double>& storage) const override;
  void add_sources(double t0, double t1, std::vector<double>& sources) const override;
  void begin_solve() override;
  void account(double t0, double t1, FlowVolumes& volumes) override;
  void save_state(StateSlot slot) override { saved_[slot] = holes_; }
  void restore_state(StateSlot slot) override { holes_ = saved_[slot]; }
  void archive(StateArchive& a, FlowVolumes& volumes) override;
  void remember_preconditioner_terms() override;
  void swap_preconditioner_terms() override;

 private:
  struct Hole {
    int well = -1, dof = -1;
    double volume = 0.0, volume_old = 0.0, rate = 0.0;  // m2 at the last fetch, at the step start; m2/s
  };
  std::vector<Hole> holes_;
  std::array<std::vector<Hole>, kStateSlots> saved_;
  std::vector<double> preconditioner_volume_;  // per hole
};

}  // namespace hydrofrac
