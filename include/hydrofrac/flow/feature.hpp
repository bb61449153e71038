// A feature of the flow beyond matrix Darcy and cubic-law fractures (perforated wells, borehole wells,
// cavitation, leak-off sinks): an object that owns its state, its operator and source terms, its share
// of the volumes, its saved states and its checkpoint items. The solver asks every feature in turn, so
// a new one joins by overriding what it needs, and nothing else lists its state.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/flow/fractures.hpp"
#include "hydrofrac/flow/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"

namespace hydrofrac {

// Cumulative volumes per unit thickness (m2) since the start, and the mass balance.
struct FlowVolumes {
  double injected = 0.0;  // wells and flux conditions (net, into the domain)
  double fracture = 0.0;  // change of fluid stored in the fractures and boreholes: opening and compression
  double matrix = 0.0;    // change of fluid stored in the matrix
  double leaked = 0.0;    // uniform/carter: removed by the sink; darcy: passed from fractures into the matrix
  double outflow = 0.0;   // out through pressure conditions and pressure wells
  double vapour = 0.0;    // void in the fractures that the fluid has not filled (cavitation), held at the end
  double expanded = 0.0;  // made by the fluid's thermal expansion (-heat_fluid_thermal_expansion, -heat_porosity)
  // poroelastic: the sum of |alpha eps_v| and |S dp| changes, the balance's measure where the two cancel
  // (undrained: the strain's fluid content is the pressure's)
  double moved = 0.0;
  double balance_error = 0.0;  // |injected + vapour - fracture - matrix - sink - outflow| / the larger side
};

// What the features may read of the solve. It refers to the solver's own members, so it follows them.
struct FlowView {
  const ContinuumMesh& mesh;
  const FlowOptions& options;
  const FractureEdges& edges;
  const int& dof_count;  // unknowns; this rank owns [first, last)
  const int& first;
  const int& last;
  const std::vector<int>& dof_of_vertex;     // -1: not in the solve
  const std::vector<int>& vertex_of_dof;
  const std::vector<int>& dirichlet_source;  // per dof: != -1 where a pressure condition holds it
  const std::vector<std::vector<int>>& well_dofs;      // per well: the unknowns it acts on
  const std::vector<std::vector<double>>& well_shares;  // ... and the share of its rate each takes
  const std::vector<double>& pressure;      // per dof, gathered: now
  const std::vector<double>& pressure_old;  // ... at the step start
  const std::vector<char>& edge_open;       // per fracture edge: open with fluid at some time
  // Per dof: storage of the matrix, the fractures (and holes), a coupling's split (or empty), and
  // what holds an unknown that nothing else does (m2/Pa); the sources of the last evaluation (m2/s).
  const std::vector<double>& matrix_storage;
  const std::vector<double>& fracture_storage;
  const std::vector<double>& split_storage;
  const std::vector<double>& regularised;
  const std::vector<double>& sources;
  const double& time;        // s, the end of the last step solved
  const double& step_start;  // s
  const double& dirichlet_scale;  // the operator's diagonal on a pressure-condition row
  const double& theta;            // weight of the step-end pressure in the scheme's fluxes (beuler 1)
  const bool& one_step_scheme;    // the TS keeps no earlier steps: a step can be solved again
  const bool& deformable_fractures;  // the apertures come from the mechanics, not the scene
  const double& fracture_fluid_start;  // m2, fluid in the fractures when the bookkeeping started
  const FlowVolumes& volumes;
  // Pressure in the middle of a fracture edge.
  double edge_pressure(int e) const {
    return 0.5 * (pressure[dof_of_vertex[edges.vertex0[e]]] + pressure[dof_of_vertex[edges.vertex1[e]]]);
  }
  bool owned(int dof) const { return dof >= first && dof < last; }
};

// A per-unknown array in a checkpoint, stored in the order of the unknowns' vertices (each unknown's
// own vertex, vertex_of_dof), which is the same however the ranks split the unknowns: so the flow's
// checkpoint restarts on any number of ranks. An empty array (a state that is off) stays empty.
template <class T>
void archive_per_unknown(StateArchive& a, const std::string& name, std::vector<T>& values, const FlowView& view,
                         bool sized = false) {
  std::vector<int> order;  // the unknowns by their vertices
  for (int v = 0; v < view.mesh.vertex_count(); ++v) {
    const int d = view.dof_of_vertex[v];
    if (d >= 0 && view.vertex_of_dof[d] == v) order.push_back(d);
  }
  std::vector<T> stored;
  if (!a.loading() || sized) stored.resize(values.size());
  if (!a.loading())
    for (size_t k = 0; k < order.size() && !values.empty(); ++k) stored[k] = values[order[k]];
  a.item(name, stored, sized);
  if (!a.loading()) return;
  values.resize(stored.size());
  for (size_t k = 0; k < order.size() && !stored.empty(); ++k) values[order[k]] = stored[k];
}

struct MatrixEntry {
  int row, column;
  double value;
};

// What a feature sees of the operator being assembled (every rank holds every row: O(fractures)).
struct OperatorTerms {
  const std::vector<double>& edge_conductance;      // per fracture edge, m2/(Pa s)
  const std::vector<double>& conductance_diagonal;  // per dof: triangles and edges
  std::vector<MatrixEntry>& entries;  // the features' terms so far, every row; the solver adds the owned
  double time_step;                   // s, the step the operator serves
  std::function<void(int triangle, double k[3][3])> triangle_conductance;  // darcy
};

// The solver, as a feature that settles a step sees it.
class StepRedo {
 public:
  virtual void solve_again() = 0;  // the step from its start, with every feature's terms as they are now

 protected:
  ~StepRedo() = default;
};

// The states a feature keeps to go back to: a coupling's fixed-point pass, and a step solved again.
enum StateSlot { kCouplingPass = 0, kStepStart = 1, kStateSlots = 2 };

class FlowFeature {
 public:
  explicit FlowFeature(const FlowView& view) : view_(view) {}
  virtual ~FlowFeature() = default;
  FlowFeature(const FlowFeature&) = delete;
  FlowFeature& operator=(const FlowFeature&) = delete;

  // Set-up: pairs of unknowns its operator joins (the sparsity and the connected parts); the initial
  // pressure is in place; the volumes are counted from now on (a new aperture source).
  virtual void couple_dofs(std::vector<std::pair<int, int>>& /*pairs*/) const {}
  virtual void start() {}
  virtual void restart_accounting() {}

  // Each fetch of the apertures (span: time since the step start); then the operator is assembled
  // again if the apertures or any feature's operator terms moved.
  virtual void fetch(const ApertureSource& /*source*/, double /*span*/) {}
  virtual bool operator_moved() const { return moved_; }
  void assembled() { moved_ = false; }
  virtual void add_storage(std::vector<double>& /*storage_per_dof*/) const {}
  virtual void add_operator(OperatorTerms& /*terms*/) {}
  virtual void mark_held(std::vector<char>& /*held_per_dof*/) const {}  // pressures it holds
  // The step averages over [t0, t1] it adds to the sources (m2/s per dof); what each end of a fracture
  // edge loses (m2/s); terms of the owned rows kept out of the sources.
  virtual void add_sources(double /*t0*/, double /*t1*/, std::vector<double>& /*sources*/) const {}
  virtual void add_edge_sinks(double /*t0*/, double /*t1*/, std::vector<double>& /*at_vertex0*/,
                              std::vector<double>& /*at_vertex1*/) {}
  virtual void add_owned_rhs(double* /*rhs*/) const {}

  // A step: once before its start is saved; before each solve of it; after a solve, it may change its
  // terms and solve the step again (then the step start must be saved); its share of the volumes, after
  // the sources of the same span were computed.
  virtual void new_step() {}
  virtual void begin_solve() {}
  virtual bool settles_steps() const { return false; }
  virtual void settle(StepRedo& /*redo*/) {}
  virtual void account(double /*t0*/, double /*t1*/, FlowVolumes& /*volumes*/) {}

  virtual void save_state(StateSlot /*slot*/) {}
  virtual void restore_state(StateSlot /*slot*/) {}
  virtual void archive(StateArchive& /*a*/, FlowVolumes& /*volumes*/) {}
  // The preconditioner is built now: keep the terms it takes from this feature. A restart swaps them
  // in, builds it as it was, and swaps them back.
  virtual void remember_preconditioner_terms() {}
  virtual void swap_preconditioner_terms() {}

 protected:
  const FlowView& view_;
  bool moved_ = false;  // the operator terms changed since the last assembly
};

}  // namespace hydrofrac
