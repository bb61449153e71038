// The flow as a physics of the driver: its report, and its clock when it runs alone.
#pragma once
#include <memory>

#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

// The vertex where the first rate well injects, or -1.
int injection_vertex(const FlowOptions& options, const ContinuumMesh& mesh);

class FlowPhysics : public Physics, public Stepper {
 public:
  FlowPhysics(MPI_Comm comm, const ContinuumMesh& mesh, FlowOptions options, double time_end,
              std::vector<int> vertex_part = {});  // see FlowSolver
  FlowSolver& solver() { return *solver_; }
  const FlowSolver& solver() const { return *solver_; }
  int injection_vertex() const { return injection_vertex_; }

  Stepper* stepper() override { return this; }
  void ready() override { solver_->check_well_posed(); }  // the aperture source is in place now
  bool output_mesh(OutputMesh& mesh, OutputLayout& layout) const override;
  void frame_fields(const OutputLayout& layout, FieldFrame& frame) const override;
  void series(const Stepper& clock, SeriesRow& row) const override;
  void start_lines(const Stepper& clock, Lines& lines) const override;
  void end_lines(const Stepper& clock, Lines& lines) const override;
  void summary(JsonObject& top, JsonObject& mesh) const override;
  void archive(StateArchive& a) override { solver_->archive(a); }
  bool watched_pressure(double& pressure, std::string& what) const override;

  void step() override;
  double time() const override { return solver_->time(); }
  long step_count() const override { return solver_->step_count(); }
  double next_dt() const override { return solver_->last_dt(); }
  bool reached_end() const override { return solver_->finished(); }
  bool initial_row() const override { return true; }
  bool row_due(double next_row) const override;
  const char* step_name() const override { return "flow step"; }
  void wall_split(double steps_s, JsonObject& wall, std::string& line) const override;

 private:
  void fdem_frame_fields(const OutputLayout& layout, FieldFrame& frame) const;
  void well_lines(Lines& lines) const;
  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  std::unique_ptr<FlowSolver> solver_;
  int injection_vertex_ = -1;
};

}  // namespace hydrofrac
