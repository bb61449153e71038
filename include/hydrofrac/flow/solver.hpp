// One pressure field for the rock matrix (P1 Darcy on the triangles) and the fractures (cubic-law
// line elements on mesh edges), integrated in time by PETSc TS with the linear solve by KSP.
#pragma once
#include <petscts.h>

#include <memory>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/flow/feature.hpp"
#include "hydrofrac/flow/fractures.hpp"
#include "hydrofrac/flow/options.hpp"
#include "hydrofrac/flow/split.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

class BoreholeWells;
class Cavitation;
class LeakoffSinks;
class PerforatedWells;

class FlowSolver : private StepRedo {
 public:
  // vertex_part: per mesh vertex the rank whose unknowns hold it (a decomposed mechanics' split, so that
  // a rank's pressures are its pieces' vertices); empty: the flow splits its unknowns itself (PT-Scotch).
  FlowSolver(MPI_Comm comm, const ContinuumMesh& mesh, FlowOptions options, double t_end,
             std::vector<int> vertex_part = {});
  ~FlowSolver();
  FlowSolver(const FlowSolver&) = delete;
  FlowSolver& operator=(const FlowSolver&) = delete;

  void set_aperture_source(const ApertureSource* source);  // nullptr: the scene's -flow_aperture
  // A staggered coupling's split (see split.hpp): extra storage per fracture edge (m/Pa) and per
  // unknown (m2/Pa); the split tells the flow, at each fetch, how much of the openings and strains
  // that storage already holds. Empty storage: none.
  void set_split(StorageSplit* split) { split_ = split; }
  void set_fracture_storage(std::vector<double> storage);
  // Poroelastic coupling (darcy matrix flow): the matrix fluid content is S p + alpha eps_v, with eps_v
  // the mechanics' volumetric strain; the split's storage per unknown holds its answer to the pressure.
  void set_poroelastic(double biot, std::vector<double> split_storage);
  // The mechanics' volumetric strain per triangle after its latest solve (poroelastic), -.
  void set_volumetric_strain(const std::vector<double>& strain);
  // The fluid's viscosity per fracture edge (Pa s), e.g. of its temperature; empty: -flow_viscosity.
  void set_edge_viscosity(std::vector<double> viscosity);
  // Per fracture edge: the volume its fluid makes by expanding with the temperature (m2/s, negative as it
  // contracts), a source at its two ends until replaced; empty: none.
  void set_fracture_expansion(std::vector<double> rate);
  // Per vertex: the volume the matrix pore fluid makes by expanding (m2/s), a source until replaced; empty: none.
  void set_matrix_expansion(const std::vector<double>& vertex_rate);
  bool poroelastic() const { return !strain_given_.empty(); }
  const FlowView& view() const { return view_; }
  // Throws InputError when fluid is injected into a part with no storage and no pressure condition
  // (checked again before every step; call it once the aperture source is in place).
  void check_well_posed() const;
  // Fixed-point iterations of a coupling step: keep the state at the start, and go back to it.
  void save_checkpoint();
  void restore_checkpoint();
  // Run checkpoints: stores (or restores) the state the steps change; the setup rebuilds the rest.
  void archive(StateArchive& a);
  void step();  // one TS step (clipped to the stop time and the end time), then the volume bookkeeping
  void set_stop_time(double t) { stop_time_ = t; }  // a step will end exactly here
  void set_time_step(double dt);                     // the next TS step, s
  bool finished() const;
  double time() const { return time_; }
  double last_dt() const { return last_dt_; }
  long step_count() const { return steps_; }

  // Results gathered on every rank.
  int unknowns() const { return dof_count_; }
  bool split_as_given() const { return !vertex_part_.empty(); }  // the unknowns follow the given vertex_part
  bool has_matrix_flow() const { return options_.leakoff == Leakoff::Darcy; }
  bool one_step_scheme() const;  // the TS keeps no earlier steps (not bdf): a step can be restarted
  double vertex_pressure(int vertex) const;  // Pa; only for vertices in the solve
  // Pressure in the first rate well: in its wellbore when its perforations have friction (Pa).
  double injection_pressure() const;
  // Wells with perforation friction, in well order: what each perforation took in the last step (m2/s).
  std::vector<double> perforation_rates() const;
  // Borehole wells (index into options().wells).
  std::vector<int> borehole_wells() const;
  bool in_solve(int vertex) const { return dof_of_vertex_[vertex] >= 0; }
  void darcy_flux(std::vector<double>& flux) const;         // 2 per triangle (m/s)
  void fracture_pressure(std::vector<double>& p) const;     // per fracture edge, mean of its ends (Pa)
  // Per fracture edge: the cubic-law flux from vertex0 to vertex1 at the last step's end (m2/s).
  void fracture_flux(std::vector<double>& q) const;
  void leakoff_rate(std::vector<double>& rate) const;       // per fracture edge, both faces (m/s = m2/s per m)
  void vertex_inflow(std::vector<double>& inflow) const;    // per vertex: what pressure conditions inject (m2/s)
  const FractureEdges& fractures() const { return edges_; }
  // Per fracture edge: open now (the source's aperture > 0) and joined through open edges (or through
  // the permeable matrix, with darcy leak-off) to a well, a flux or a pressure condition. An open edge
  // that is not wet is dry: fluid has not reached it (fluid lag).
  void wet_edges(std::vector<char>& wet) const;
  // The same for the given open flags (the mechanics' openings now: what the next step will fetch).
  void wet_edges(const std::vector<char>& open, std::vector<char>& wet) const;
  const std::vector<double>& aperture() const { return aperture_; }
  // Per vertex: void the fluid has not filled (cavitation), m2; empty when -flow_cavitation_pressure is off.
  void vapour(std::vector<double>& per_vertex) const;
  const FlowVolumes& volumes() const { return volumes_; }
  const FlowOptions& options() const { return options_; }
  long linear_iterations() const { return linear_iterations_; }
  long preconditioner_setups() const { return pc_setups_; }

 private:
  friend PetscErrorCode flow_ifunction(TS, PetscReal, Vec, Vec, Vec, void*);
  friend PetscErrorCode flow_ijacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void*);
  friend PetscErrorCode flow_prestage(TS, PetscReal);
  friend PetscErrorCode flow_ksp_converged(KSP, PetscInt, PetscReal, KSPConvergedReason*, void*);
  friend PetscErrorCode flow_snes_converged(SNES, PetscInt, PetscReal, PetscReal, PetscReal, SNESConvergedReason*,
                                            void*);
  static constexpr int kRefinementPasses = 3;  // Newton passes at most in one step (the first and refinements)
  static constexpr double kMassShare = 1e-12;  // of the pumped volume a linear solve may leave unbalanced
  using Coupling = MatrixEntry;

  // Set-up (setup.cpp)
  void build_fractures();
  void build_dofs();
  std::vector<int> hold_pressure_conditions(const std::vector<char>& active);  // per vertex: the dirichlet source
  void place_wells(const std::vector<char>& active, std::vector<int>& vertex_dirichlet,
                   std::vector<std::vector<int>>& well_vertices_of);
  std::vector<int> merge_shared_wells(std::vector<std::vector<int>>& well_vertices_of);  // per vertex: its dof's vertex
  void lump_flux_conditions(const std::vector<char>& active);
  void partition_dofs();
  void renumber_dofs(const std::vector<int>& new_of_old);
  void create_features();
  void build_element_lists();
  void create_petsc_objects();
  void create_operator();
  void build_matrix_terms();     // storage and gravity of the triangles: constant in time
  void set_initial_pressure();
  void create_time_stepper();
  void configure_linear_solver();
  void configure_refinement();
  PetscErrorCode destroy_petsc_objects();

  // Assembly (assembly.cpp, operator.cpp)
  void update_apertures(double t);
  void anticipate_opening(const std::vector<char>& wet);  // the split's share; dry edges held
  void pass_matrix_strain(double span);                   // poroelastic
  bool clip_apertures(double t, double span, const std::vector<char>& wet);  // true: not as assembled
  void assemble_operator();
  std::vector<double> conductance_diagonal(std::vector<double>& edge_conductance);  // and the fracture storage
  void set_dirichlet_scale(const std::vector<double>& diagonal);
  void add_conductances(const std::vector<double>& edge_conductance);
  void add_fracture_fluxes(double t, Vec pressure, Vec residual);  // owned rows of the residual
  void add_fracture_jacobian(Mat jacobian);
  void add_feature_terms(const std::vector<double>& edge_conductance, const std::vector<double>& diagonal);
  void set_storage_vector();
  double feature_time_step() const;  // the step the operator serves
  bool operator_moved() const;  // a feature's terms moved since the assembly
  void find_floating_parts(const std::vector<double>& edge_conductance);
  std::vector<int> connected_parts(const std::vector<char>& edge_joins) const;  // union-find parents
  void assemble_rhs(double t, Vec rhs);
  void compute_sources(double t0, double t1);  // fills sources_ with step averages over [t0, t1]
  void add_fracture_sources(double t0, double t1);
  void triangle_conductance_of(int triangle, double k[3][3]) const;
  double dirichlet_value(int dof, double t) const;

  // A step (solver.cpp) and its bookkeeping (balance.cpp)
  void begin_and_solve();  // one TS step from the state at hand
  void solve_step();       // the TS step itself, checked
  void solve_again() override;  // StepRedo: the step from its saved start
  void gather_pressure();
  void account_step(double t_old, double t_new);
  double balance_scale(const FlowVolumes& v) const;  // m2: what the balance error is relative to
  void update_mass_target();                         // mass_residual_ where no well has a given rate
  PetscErrorCode unbalanced_rate(Vec residual, bool& above_target) const;
  void account_storage(FlowVolumes& v);
  void account_outflow(double dt, FlowVolumes& v);
  void account_matrix_leakoff(double dt, FlowVolumes& v);
  double flux_weight() const;  // weight of the new pressure in the fluxes of the TS scheme
  void save_state(StateSlot slot);
  void restore_state(StateSlot slot);
  void resume(double next_dt);    // after loading a checkpoint
  void rebuild_preconditioner();  // after a restart: from pc_source_ and the features' terms
  void swap_preconditioner_terms();

  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  FlowOptions options_;
  double t_end_;
  int rank_ = 0;
  const ApertureSource* aperture_source_ = nullptr;
  std::unique_ptr<ExpressionAperture> scene_aperture_;
  bool deformable_fractures_ = false;  // the aperture source is not the scene's expression

  FractureEdges edges_;
  std::vector<double> aperture_, aperture_old_, aperture_rate_;  // per fracture edge
  std::vector<double> cubic_pc_;  // w^3 when the preconditioner was last built
  std::vector<double> fracture_conductance_;  // per fracture edge, as assembled, m2/(Pa s)
  std::vector<double> edge_viscosity_;        // per fracture edge (Pa s); empty: options_.viscosity
  std::vector<double> expansion_;             // per fracture edge (m2/s); empty: none
  std::vector<double> matrix_expansion_;      // per dof (m2/s); empty: none
  double edge_viscosity(int e) const { return edge_viscosity_.empty() ? options_.viscosity : edge_viscosity_[e]; }
  double dt_pc_ = -1.0;  // time step when the preconditioner was last built
  // What the preconditioner in use was built from (the Jacobian's inputs at that step), so that a
  // restart can build the same one: a kept preconditioner otherwise differs by the solver tolerance.
  // The features keep their own terms of it.
  struct PreconditionerSource {
    std::vector<double> aperture, compliance;
    double dirichlet_scale = 0.0, shift = 0.0;  // shift 0: none built yet
    bool pending = false;                       // the next Jacobian rebuilds it
  } pc_source_;

  // Unknowns: one per vertex in the solve, numbered after partitioning; owned range [first_, last_).
  int dof_count_ = 0, first_ = 0, last_ = 0;
  std::vector<int> dof_of_vertex_, vertex_of_dof_;
  std::vector<int> vertex_part_;  // the rank of each vertex's unknown, given; empty: the flow's own split
  std::vector<int> dirichlet_source_;       // per dof: boundary (>= 0), well (-2 - w) or -1
  std::vector<int> local_triangles_, local_edges_;  // elements with at least one owned dof
  std::vector<std::vector<int>> well_dofs_;
  std::vector<std::vector<double>> well_shares_;
  std::vector<int> flux_vertex_;            // flux conditions, lumped on vertices
  std::vector<double> flux_weight_;         // m of curve per vertex
  std::vector<int> flux_condition_;
  std::vector<Coupling> lift_;           // free row, Dirichlet column, K entry (owned rows)
  std::vector<Coupling> dirichlet_rows_;  // every K entry of a Dirichlet row (all ranks, for the outflow)
  std::vector<double> matrix_storage_, fracture_storage_, gravity_source_;  // per dof (all dofs)
  std::vector<double> regularised_;        // per dof: storage added where nothing else holds the pressure
  std::vector<int> dirichlet_triangles_, fracture_triangles_;  // triangles touching a Dirichlet / fracture dof
  std::vector<double> sources_;            // per dof, scratch: every source but the Dirichlet lift
  std::vector<double> edge_sink0_, edge_sink1_;  // per fracture edge, scratch: what its ends lose (m2/s)
  std::vector<double> leakoff_vertex_;     // per dof: flow from the fracture into the matrix (m2/s), darcy
  std::vector<double> dirichlet_inflow_;   // per dof: what a pressure condition injects (m2/s)
  std::vector<char> edge_open_;            // per fracture edge: the scene's aperture has been > 0
  std::vector<char> edge_open_now_;        // per fracture edge: ... and is > 0 at the last fetch
  std::vector<double> assembled_aperture_;  // apertures in the assembled operator
  StorageSplit* split_ = nullptr;              // a coupling's split, or none
  std::vector<double> split_fracture_storage_;  // per fracture edge, m/Pa, or empty
  std::vector<double> anticipated_;             // per fracture edge: opening already stored through it, m
  struct Checkpoint {  // the solver's own state at the start of a step; the features keep theirs
    Vec solution = nullptr;
    double time = 0.0, last_dt = 0.0, step_start = 0.0, ts_dt = 0.0;
    long steps = 0;
    FlowVolumes volumes;
    std::vector<double> pressure, pressure_old, aperture, aperture_old, anticipated;
    std::vector<char> open, open_now;
    std::vector<double> strain_fetched;
  };
  Checkpoint saved_[kStateSlots];  // a coupling's fixed-point pass; the step's own, to solve it again
  std::vector<double> matrix_diagonal_;   // per dof: conductance diagonal of the triangles (darcy)
  // Poroelastic, per dof (empty when off): the split's storage; alpha eps_v A/3 given, fetched, at the
  // step start; the source this step; the share of the strain the split's storage already holds.
  std::vector<double> split_matrix_storage_, strain_given_, strain_fetched_, strain_old_, strain_rate_;
  std::vector<double> matrix_anticipated_;
  double biot_ = 0.0;
  double first_dt_ = 0.0;
  double fracture_fluid_start_ = 0.0;  // m2, at the aperture source's first fetch
  std::string closed_and_fed_;  // why the current operator is singular, or empty
  LogEvents events_{};
  double dirichlet_scale_ = 1.0;

  Mat operator_ = nullptr, jacobian_ = nullptr;
  Vec solution_ = nullptr, storage_ = nullptr, work_ = nullptr;
  VecScatter to_all_ = nullptr;
  Vec pressure_all_ = nullptr;
  TS ts_ = nullptr;
  std::vector<double> pressure_, pressure_old_;  // per dof, gathered

  double time_ = 0.0, last_dt_ = 0.0, step_start_ = 0.0, stop_time_ = 0.0;
  double theta_ = 1.0;      // flux_weight() of the TS, once it is set up
  double mass_residual_ = 0.0, first_residual_ = 0.0;  // m2/s: the KSP's mass-balance target; its first residual
  Vec residual_work_[2] = {nullptr, nullptr};           // KSPBuildResidual's work and result
  double pumped_rate_ = 0.0;  // m2/s: the largest total rate the wells pump (0: none at a given rate)
  void* default_convergence_ = nullptr;                // PETSc's default test, which flow_ksp_converged extends
  double pass_residual_ = 0.0;  // |F| after the step's previous Newton pass, m2/s
  bool short_of_target_ = false;  // the last linear solve stopped at round-off, its |sum r| above mass_residual_
  bool one_step_ = true;    // one_step_scheme() of the TS, once it is set up
  long steps_ = 0, linear_iterations_ = 0, pc_setups_ = 0;
  bool operator_dirty_ = true;
  bool operator_terms_moved_ = false;  // a restored state may differ from what is assembled
  FlowVolumes volumes_;

  // The features, in the order their terms are added; the typed ones serve the accessors above.
  FlowView view_;
  std::unique_ptr<LeakoffSinks> sinks_;
  std::unique_ptr<PerforatedWells> perforations_;
  std::unique_ptr<Cavitation> cavitation_;
  std::unique_ptr<BoreholeWells> boreholes_;
  std::vector<FlowFeature*> features_;
};

}  // namespace hydrofrac
