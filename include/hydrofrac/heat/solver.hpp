// Temperature on the continuum mesh's vertices (P1, the pressure's unknowns): conduction in the rock
// with a lumped heat capacity, integrated by PETSc TS (prefix heat_) with the linear solve by KSP.
// Fixed temperatures are held rows; what enters through them is booked from their own rows, so the heat
// balance (stored against what came in) closes to the linear solver's tolerance.
#pragma once
#include <petscts.h>

#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/heat/advection.hpp"
#include "hydrofrac/heat/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// Heat per metre of thickness (J/m) since the start, and the relative balance error.
struct HeatBalance {
  double stored = 0.0;          // sum of C (T - T_initial)
  double through_held = 0.0;    // in through the fixed temperatures
  double through_flux = 0.0;    // in through flux conditions
  double through_fluid = 0.0;   // brought by the fluid's advection
  double scale = 0.0;           // sum of |what each step moved|, the error's measure
  double balance_error = 0.0;   // |stored - in| / scale
};

// On several MPI ranks every rank solves the whole field (its objects on PETSC_COMM_SELF, its inputs,
// the flow's results, the same on every rank), so each has the temperature of every vertex and the
// fields are the one-rank run's; its cost does not shrink with the ranks.
class HeatSolver {
 public:
  HeatSolver(MPI_Comm comm, const ContinuumMesh& mesh, HeatOptions options);
  ~HeatSolver();
  HeatSolver(const HeatSolver&) = delete;
  HeatSolver& operator=(const HeatSolver&) = delete;

  // What the fluid carries (fetched before each step); nullptr: conduction only. With one, the solve is
  // GMRES (the upwind operator is not symmetric) unless -heat_ksp_type says otherwise.
  void set_advection_source(const AdvectionSource* source);
  void step_to(double time);  // one TS step from time() to time
  double time() const { return time_; }
  long step_count() const { return steps_; }
  double last_dt() const { return last_dt_; }
  const std::vector<double>& temperature() const { return temperature_; }  // K, per vertex
  const std::vector<double>& initial_temperature() const { return initial_; }  // K, per vertex
  const HeatBalance& balance() const { return balance_; }
  const HeatOptions& options() const { return options_; }
  long linear_iterations() const { return linear_iterations_; }
  int held_count() const;
  const char* scheme() const;  // the TS type in use
  void archive(StateArchive& a);
  struct RowEntry {  // one entry of a sparse row
    int column;
    double value;
  };

 private:
  friend PetscErrorCode heat_ifunction(TS, PetscReal, Vec, Vec, Vec, void*);
  friend PetscErrorCode heat_ijacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void*);
  void assemble();
  void add_advection(const Advection& a, std::vector<std::vector<RowEntry>>& rows) const;
  void update_advection();
  void set_operator(const std::vector<std::vector<RowEntry>>& rows);
  void set_held();
  void set_flux_loads();
  void create_time_stepper();
  void flux_load(double t, std::vector<double>& load) const;  // W/m per vertex at t
  double held_value(int vertex, double t) const;
  void book_step(const std::vector<double>& before, double t0, double t1);
  double scheme_theta() const;  // weight of the step's end in the scheme (1 beuler, 1/2 cn)
  PetscErrorCode destroy();

  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  HeatOptions options_;
  std::vector<double> rock_capacity_, capacity_;  // lumped, J/(m K) per vertex: the rock's; with the fluid's
  std::vector<std::vector<RowEntry>> conduction_rows_, advection_rows_;  // full rows per vertex
  const AdvectionSource* source_ = nullptr;
  Advection advection_;
  std::vector<int> held_condition_;  // per vertex: index into options_.boundaries, or -1
  std::vector<std::vector<RowEntry>> held_rows_;  // the conduction rows of held vertices, unconstrained
  std::vector<std::vector<RowEntry>> free_into_held_;  // per vertex: its couplings to held vertices
  std::vector<int> flux_edges_;      // boundary edges with a flux condition, and their condition
  std::vector<int> flux_condition_;
  double held_scale_ = 1.0;          // the held rows' diagonal, W/(m K)
  std::vector<double> temperature_, initial_;
  double time_ = 0.0, last_dt_ = 0.0;
  long steps_ = 0, linear_iterations_ = 0;
  HeatBalance balance_;
  Mat operator_ = nullptr, jacobian_ = nullptr;  // held rows and columns replaced by held_scale_
  Vec solution_ = nullptr, capacity_vec_ = nullptr, load_ = nullptr;
  TS ts_ = nullptr;
  double jacobian_shift_ = -1.0;
};

}  // namespace hydrofrac
