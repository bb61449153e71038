// Perforation friction of a shared well (limited entry): each perforation keeps its own unknown, and
// the entry law dp = K q|q| between the wellbore and the fracture couples them.
#pragma once
#include <array>
#include <vector>

#include "hydrofrac/flow/feature.hpp"

namespace hydrofrac {

class PerforatedWells : public FlowFeature {
 public:
  explicit PerforatedWells(const FlowView& view);  // every shared well with friction
  static bool wanted(const FlowOptions& options);

  // Pressure in the wellbore of well `well` (an index into the options' wells), or false if it has no friction.
  bool wellbore_pressure(int well, double& pressure) const;
  std::vector<double> rates() const;  // per perforation, in well order: the last step's (m2/s)

  void couple_dofs(std::vector<std::pair<int, int>>& pairs) const override;
  void start() override;
  void begin_solve() override;
  void add_operator(OperatorTerms& terms) override;
  void add_sources(double t0, double t1, std::vector<double>& sources) const override;
  void account(double t0, double t1, FlowVolumes& volumes) override;
  void save_state(StateSlot slot) override { saved_[slot] = wells_; }
  void restore_state(StateSlot slot) override { wells_ = saved_[slot]; }
  void archive(StateArchive& a, FlowVolumes& volumes) override;
  void remember_preconditioner_terms() override;
  void swap_preconditioner_terms() override;

 private:
  struct Well {
    int well = -1;                                  // index into the options' wells
    std::vector<double> rate, conductance, offset;  // per perforation: m2/s; m2/(Pa s); m2/s
    double pressure = 0.0;                          // in the wellbore at the end of the last step, Pa
  };
  std::vector<Well> wells_;
  std::array<std::vector<Well>, kStateSlots> saved_;
  std::vector<double> preconditioner_conductance_;  // per perforation, in well order
};

}  // namespace hydrofrac
