// The explicit FDEM mechanics as a physics of the driver: its report, and its clock when it runs alone.
#pragma once
#include <memory>

#include "hydrofrac/core/physics.hpp"
#include "hydrofrac/mech/decomposition.hpp"
#include "hydrofrac/mech/solver.hpp"

namespace hydrofrac {

// On several ranks each steps its piece of the mesh (DecomposedFdem); the reports are the whole
// mesh's: reduced energies, and the fields gathered onto rank 0 in the whole mesh's numbering.
class MechanicsPhysics : public Physics, public Stepper {
 public:
  MechanicsPhysics(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology, MechOptions options,
                   double time_end);
  FdemSolver& solver() { return *solver_; }  // decomposed: the rank's piece's
  const DecomposedFdem* decomposed() const { return decomposed_.get(); }  // null on one rank
  const FdemSolver& solver() const { return *solver_; }

  Stepper* stepper() override { return this; }
  bool output_mesh(OutputMesh& mesh, OutputLayout& layout) const override;
  void frame_fields(const OutputLayout& layout, FieldFrame& frame) const override;
  void series(const Stepper& clock, SeriesRow& row) const override;
  void start_lines(const Stepper& clock, Lines& lines) const override;
  void end_lines(const Stepper& clock, Lines& lines) const override;
  void summary(JsonObject& top, JsonObject& mesh) const override;
  void archive(StateArchive& a) override { solver_->archive(a); }
  bool rock_broken() const override { return solver_->broken_count() > 0; }

  void step() override;
  double time() const override { return solver_->time(); }
  long step_count() const override { return solver_->step_count(); }
  double next_dt() const override { return solver_->dt(); }
  bool reached_end() const override { return solver_->time() >= time_end_ * (1 - 1e-12); }
  // Rows follow the energy evaluations (every guard interval): the time and step they were made at.
  bool initial_row() const override { return false; }
  bool row_due(double next_row) const override;
  double row_time() const override { return solver_->energies().time; }
  long row_step() const override { return solver_->step_count() - 1; }
  const char* step_name() const override { return "step"; }
  void wall_split(double steps_s, JsonObject& wall, std::string& line) const override;

 private:
  void process_zone_lines(Lines& lines) const;
  void gather_materials();
  void decomposed_frame_fields(FieldFrame& frame) const;
  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  const FdemTopology& topology_;  // the whole mesh's
  std::unique_ptr<DecomposedFdem> decomposed_;  // several ranks: this rank's piece
  std::unique_ptr<FdemSolver> solver_;
  double time_end_;
  std::vector<int> triangle_material_, triangle_grain_;  // decomposed: the whole mesh's (rank 0)
  double state_bytes_ = 0.0;            // over all ranks
};

}  // namespace hydrofrac
