// The physics that join two others: the staggered hydro-mechanical loop (it keeps the run's clock)
// and the Y-Geo cavity model (it loads the mechanics before each of its steps).
#pragma once
#include <memory>

#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/couple/cavity.hpp"
#include "hydrofrac/couple/coupling.hpp"

namespace hydrofrac {

class CoupledPhysics : public Physics, public Stepper {
 public:
  CoupledPhysics(FdemSolver& mechanics, FlowSolver& flow, const ContinuumMesh& mesh, const FdemTopology& topology,
                 CouplingOptions options, int injection_vertex, double time_end,
                 const DecomposedFdem* pieces = nullptr);  // pieces: the mechanics' when decomposed
  Stepper* stepper() override { return this; }
  void series(const Stepper& clock, SeriesRow& row) const override;
  void start_lines(const Stepper& clock, Lines& lines) const override;
  void end_lines(const Stepper& clock, Lines& lines) const override;
  void archive(StateArchive& a) override { loop_->archive(a); }

  void step() override;
  double time() const override { return loop_->time(); }
  long step_count() const override { return loop_->step_count(); }
  double next_dt() const override { return loop_->dt(); }
  bool reached_end() const override { return loop_->time() >= time_end_ * (1 - 1e-12); }
  // Frames carry the time of the state they show: the mechanics' clock after its explicit sub-steps; the
  // quasi-static solve does not advance that clock, so there the coupling's.
  double frame_time() const override { return dynamic() ? mechanics_.time() : loop_->time(); }
  bool initial_row() const override { return true; }
  bool row_due(double /*next_row*/) const override { return true; }  // every coupling step
  const char* step_name() const override { return "coupling step"; }
  void wall_split(double steps_s, JsonObject& wall, std::string& line) const override;

 private:
  bool dynamic() const { return options_.mode == CouplingMode::Dynamic; }
  FdemSolver& mechanics_;
  CouplingOptions options_;
  std::unique_ptr<CoupledLoop> loop_;
  int injection_vertex_;
  double time_end_;
};

class CavityPhysics : public Physics {
 public:
  CavityPhysics(FdemSolver& mechanics, const ContinuumMesh& mesh, const FdemTopology& topology,
                CavityOptions options, CavityPiece piece = {});
  void before_step(double dt) override { model_.update(dt); }
  void series(const Stepper& clock, SeriesRow& row) const override;
  void end_lines(const Stepper& clock, Lines& lines) const override;
  void archive(StateArchive& a) override { model_.archive(a); }
  bool watched_pressure(double& pressure, std::string& what) const override;

 private:
  const FdemSolver& mechanics_;
  CavityModel model_;
};

}  // namespace hydrofrac
