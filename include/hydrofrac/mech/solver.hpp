// The FDEM mechanics (Munjiza 2004): co-rotational CST triangles, crack elements with the Y-Geo law,
// lumped masses, viscous damping C = mu I, explicit central differences with a computed stable step,
// and the implicit quasi-static solve on the same elements (quasistatic.cpp).
#pragma once
#include <petscksp.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydrofrac/mech/contact.hpp"

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/log.hpp"
#include "hydrofrac/mech/options.hpp"
#include "hydrofrac/mesh/mesh.hpp"
#include "hydrofrac/mesh/topology.hpp"

namespace hydrofrac {

enum class CrackState : int { Intact = 0, Yielded = 1, Broken = 2 };  // yielded: damaged, not broken

struct EnergyTerms {
  double time = 0.0;                 // s, the step at which they were evaluated
  double kinetic = 0.0;              // J/m (per unit thickness)
  double elastic = 0.0;              // triangles + crack-element penalty springs
  double external_work = 0.0;        // boundary loads, prescribed velocities, gravity, fluid pressure
  double fluid_work = 0.0;           // the part of external_work done by fluid pressure on crack faces and walls
  double damping_dissipation = 0.0;
  double fracture_dissipation = 0.0;  // energy released by crack softening and breakage
  double friction_dissipation = 0.0;  // energy dissipated by sliding joints
  double max_velocity = 0.0;         // m/s
  // Energy created by the integrator: (K + U + D - W) - (K0 + U0), relative to the energy input.
  double balance_error = 0.0;
};

struct StableStep {
  double lanczos = 0.0;        // 2/omega_max of the assembled system (the one used)
  double triangle_cfl = 0.0;   // min altitude / c_p over the triangles (classical estimate)
  double penalty_limit = 0.0;  // sqrt(2 m / k) of the stiffest crack spring (classical estimate)
  double used = 0.0;           // safety * lanczos, capped by -mech_dt_max
};

// Positions, velocities and forces per FDEM node (structure of arrays).
struct NodeState {
  std::vector<double> x, y;          // current position, m
  std::vector<double> ref_x, ref_y;  // reference position, m
  std::vector<double> vx, vy;        // velocity at the half step, m/s
  std::vector<double> fx, fy;        // force, N/m
  std::vector<double> inv_mass;      // 1 / lumped mass, m/kg
};

// A rank's share of a decomposed run (mech/decomposition.hpp builds it): the solver steps a piece of
// the mesh with a ghost layer, books only what the rank owns (its triangles and their nodes, and each
// crack element once over all ranks) and reduces energies, reactions and the stable step over `comm`.
struct PieceShare {
  MPI_Comm comm = MPI_COMM_NULL;
  std::vector<char> owned;                  // per piece triangle
  bool owns_node(int node) const { return owned[node / 3]; }  // FDEM node 3 t + k is triangle t's
  std::vector<std::uint8_t> crack_booked;   // per crack element: this rank books it
  std::vector<int> global_triangle;         // per piece triangle
  std::vector<int> global_crack;            // per crack element
  int global_triangle_count = 0, global_crack_count = 0;
  double mean_edge_length = 0.0, min_edge_length = 0.0;  // of the whole mesh, m
  const ContinuumMesh* whole_mesh = nullptr;  // grains are drawn on it (their seeds, areas and minerals)
  // x, y, vx, vy of the ghosts from their owners, in two halves: the step begins the exchange once its
  // nodes have moved and ends it after the next step's triangle forces (which read no ghost), so the
  // messages travel while the triangles are evaluated.
  std::function<void(NodeState&)> begin_exchange;
  std::function<void()> end_exchange;
};

class FdemSolver {
 public:
  // share: this rank's part of a decomposed run (kept by the caller); null on one piece.
  FdemSolver(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology, MechOptions options,
             const PieceShare* share = nullptr);
  ~FdemSolver() { settled(); }  // no exchange left in flight
  FdemSolver(FdemSolver&&) = default;  // (a set-up's return; never with an exchange in flight)

  void step();                      // one central-difference step of size dt()
  double time() const { return time_; }
  long step_count() const { return step_count_; }
  double dt() const { return dt_; }
  const StableStep& stable_step() const { return stable_; }
  double damping() const { return damping_; }
  void set_damping(double mu);  // kg/(m s), in place of the options' (a coupling's default)
  void use_time_step(double dt);  // s, in place of its own estimate (one step for all ranks' pieces)
  double stiffest_impedance() const;  // sqrt(rho E) of the stiffest material: critical damping 2 h sqrt(rho E)
  double penalty_normal() const { return penalty_normal_; }
  // Mass added by -mech_mass_scaling(_dt), as a fraction of the true mass (0 without scaling).
  double added_mass_fraction() const { return added_mass_fraction_; }

  // Energies at the last step that evaluated them: every guard interval, and after request_energy().
  const EnergyTerms& energies() const { return last_; }
  void request_energy() { energy_requested_ = true; }
  bool energy_evaluated() const { return energy_evaluated_; }  // by the last step
  // Throws InstabilityError naming the step and quantity when the state is NaN/Inf, energy blew up, or
  // the scheme created more than -mech_max_energy_error of the energy put in.
  void check_stability();
  // What the energy-creation stop suggests; a coupling names its own remedies.
  void set_energy_hint(std::string hint) { energy_hint_ = std::move(hint); }

  // Internal forces at the current positions (triangles and/or crack elements, with prestress), N/m.
  void internal_forces(bool triangles, bool cracks, std::vector<double>& fx, std::vector<double>& fy) const;
  const NodeState& nodes() const { return settled(); }
  NodeState& nodes_mutable() { settled(); return nodes_; }
  // Co-rotated stress of triangle t: sxx, syy, sxy, and szz (plane strain), Pa.
  void triangle_stress(int t, double stress[4]) const;
  // Opening (normal) and slip (tangential) at the crack element's midpoint, m.
  void crack_opening_slip(int c, double& opening, double& slip) const;
  // Crack-element state (its number is what fields.h5 stores); damage = the larger of its two ends.
  CrackState crack_state(int c) const;
  double crack_damage(int c) const;
  // Hydraulic aperture, m: opening (never negative) plus the residual aperture on broken elements
  // (and yielded ones with -mech_aperture_on_yield); 0 on intact rock. The coupling hands it to the flow.
  double crack_aperture(int c) const;
  // Broken crack elements so far: count and length by mode (0 tensile, 1 shear, 2 mixed), m. In a
  // decomposed run, over all ranks as of the last energy evaluation.
  long broken_count() const { return share_ ? booked_.broken_count : fracture_.broken_count; }
  // Elements this solver has seen break, its ghost layer's included (on one piece: broken_count()): a
  // decomposed run's per-step sign that something broke here.
  long piece_breaks() const { return fracture_.piece_breaks; }
  // Decomposed: the broken counts and lengths and the reactions summed over the ranks now, not at the
  // next energy evaluation (collective; nothing on one piece).
  void reduce_totals() {
    if (share_) reduce_booked_totals();
  }
  double broken_length(int mode) const { return share_ ? booked_.broken_length[mode] : fracture_.broken_length[mode]; }
  double crack_length(int c) const { return crack_.length[c]; }  // reference length, m
  bool fracturing() const { return options_.fracturing; }
  const ContactTotals* contact() const { return contact_ ? &last_contact_ : nullptr; }
  // Process-zone sizes of Abuaisha et al. 2015, Eq. 7.15 (short crack, E dc / 4 ft) and 7.16 (long crack,
  // pi E dc / 32 ft) of the material with the lowest ft, with dc on an element of length h.
  void process_zone(double h, double& short_crack, double& long_crack) const;
  // Total reaction force on a boundary with a displacement condition, N/m (decomposed: over all ranks,
  // as of the last energy evaluation).
  void boundary_reaction(int condition, double& rx, double& ry) const;
  std::size_t state_bytes() const;
  // Checkpoints: stores (or restores) everything the steps change; the setup rebuilds the rest.
  void archive(StateArchive& a);
  int triangle_material(int t) const { return tri_.material[t]; }
  const std::vector<int>& triangle_grain() const { return triangle_grain_; }  // empty without grains
  const MechOptions& options() const { return options_; }
  const FdemTopology& topology() const { return topology_; }

  // Fluid pressure on the faces of crack elements: two values per listed element (Pa, at its a0/b0 and
  // a1/b1 ends), varying linearly between; the explicit step and the quasi-static solve apply it.
  // An empty list is no fluid load and costs nothing.
  void set_crack_pressure(std::vector<int> cracks, std::vector<double> end_pressures);
  // New end pressures for the same list of elements (cheap: within explicit sub-steps).
  void update_crack_pressure(const std::vector<double>& end_pressures);
  // Matrix pore pressure (poroelastic): p at every mesh vertex, acting on the triangles through Biot's
  // alpha as total stress = effective stress - alpha p I (nodal forces alpha p_t A grad N on the reference
  // geometry, p_t the triangle's mean). An empty list removes it.
  void set_pore_pressure(const std::vector<double>& vertex_pressure, double biot);
  // Thermal strain as its stress (the thermal effect): per triangle K alpha_s (T - T0) (Pa, K the bulk
  // modulus), total stress = C eps - K alpha_s (T - T0) I, applied as the pore pressure is. Empty: none.
  void set_thermal_stress(const std::vector<double>& triangle_stress);
  // Volumetric strain of every triangle (small strain on the reference geometry), -, less the thermal
  // strain alpha_s (T - T0): what the pores see when the pore fluid expands as the rock does.
  void volumetric_strain(std::vector<double>& strain) const;
  // Fluid pressure on boundary edges (a borehole wall), Pa, following the current edge normal.
  void set_boundary_pressure(std::vector<int> boundary_edges, double pressure);
  // Quasi-static equilibrium at the current loads by one implicit linear-elastic solve (KSP prefix
  // mech_, default LU/MUMPS) on the same elements, small strain about the reference: intact crack
  // elements are their penalty springs, open joints carry nothing, closed ones the normal penalty
  // (active set). For states where nothing breaks. Sets the positions, zeroes the velocities.
  // Returns the number of active-set passes.
  int solve_quasistatic();

 private:
  struct Triangles {
    std::vector<double> dinv00, dinv01, dinv10, dinv11, area;
    std::vector<int> material;
    std::vector<double> s0xx, s0yy, s0xy;  // in-situ stress, allocated only when on
  };
  struct Cracks {
    std::vector<double> length;  // reference length, m
    std::vector<double> t0n, t0t;  // in-situ traction, allocated only when on
  };
  struct Fracture {  // allocated only with fracturing
    std::vector<double> tensile, cohesion, tan_internal, tan_residual, residual_cohesion;  // per crack
    std::vector<double> opening_softening, slip_softening;                                 // per crack, m
    std::vector<double> inv_length;                                                        // per crack, 1/m
    // The pre-peak branches in force units (traction x L/2): 1/(8 ft L) in 1/(Pa m), and c L in Pa m.
    std::vector<double> inv_8_tensile_length, cohesion_length;
    std::vector<double> damage, plastic_slip;  // per crack end (2 per crack)
    std::vector<std::uint8_t> broken;          // per crack end
    std::vector<std::uint8_t> pristine;        // per crack: neither end has yielded (fast path)
    std::vector<int> active;                   // the other elements, in element order (capacity: every crack)
    int active_count = 0;
    std::vector<double> opening0, slip0;       // gap that carries the in-situ traction, per crack (when on)
    std::vector<double> joint_gap;             // -mech_joint_aperture of the pre-existing joints (when on)
    double initial_energy = 0.0;               // stored in the crack elements at t = 0
    double dissipated = 0.0, friction = 0.0;
    double broken_length[3] = {0.0, 0.0, 0.0};
    long broken_count = 0;
    long piece_breaks = 0;                     // booked or not
    std::vector<int> newly_broken;             // since the last step, for the contact surface
  };
  struct CrackTotals {  // what one crack-force pass adds up
    double energy = 0.0, dissipated = 0.0, friction = 0.0;
  };
  struct Loads {  // boundary edges with a traction, a pressure or the in-situ traction
    std::vector<int> node0, node1, condition;  // condition -1: in-situ traction only
    std::vector<double> length, nx, ny;        // reference length and outward normal
    std::vector<double> force;                 // 4 per edge: last applied nodal forces
  };
  struct Constraints {  // nodes with a prescribed velocity component (fixed = zero velocity)
    std::vector<int> node, condition_x, condition_y;  // condition per component, -1 = free
    std::vector<double> v_prev_x, v_prev_y;           // velocity before the update
    std::vector<double> reaction_x, reaction_y;       // per condition, N/m
  };
  struct MaterialConstants {
    std::vector<double> lambda, shear;
  };

  void setup_triangles();
  void setup_cracks();
  void setup_fracture();
  void setup_fracture_prestress();
  void setup_joint_gap();
  void add_joint_gap_load(const std::vector<char>& closed, PetscScalar* b) const;
  bool assign_crack_strength(int c, double scatter);
  CrackStrength crack_strength(int c) const;
  bool pristine_response(int c, const double opening[2], const double slip[2], double sigma[2],
                         double tau[2]) const;
  void setup_loads();
  void setup_constraints();
  void setup_damping();
  void scale_masses(double target);
  void rescale_to_target();
  double node_weight_mass(int i) const { return true_mass_.empty() ? 1.0 / nodes_.inv_mass[i] : true_mass_[i]; }
  void compute_stable_step();
  double lanczos_highest_eigenvalue();
  void lanczos_iterations(const std::vector<unsigned char>& free_axes, std::vector<double>& alpha,
                          std::vector<double>& beta, std::vector<double>& px, std::vector<double>& py);

  template <bool Energy>
  double triangle_forces(const double* x, const double* y, double* fx, double* fy, bool initial_stress) const;
  template <bool Energy>
  double crack_forces(const double* x, const double* y, double* fx, double* fy, bool initial_traction) const;
  template <bool Energy>
  CrackTotals fracture_forces(const double* __restrict x, const double* __restrict y, double* __restrict fx,
                              double* __restrict fy);
  double boundary_forces(double t);
  template <bool Energy, bool Damped>
  void update(double& kinetic, double& dissipation, double& cross, double& vmax);
  void apply_constraints(double t_mid, double& reaction_power_before, double& reaction_power_after, double& kinetic,
                         double& dissipation, double& cross);
  double gravity_work() const;
  double internal_forces_at_n(bool energy_step);
  double energy_floor() const;
  void add_crack_pressure_forces(const double* x, const double* y, double* fx, double* fy, double* stored = nullptr) const;
  double crack_pressure_power() const;  // sum f . v of the stored fluid forces
  double thermal_power() const;         // sum f . v of the thermal strain's forces
  // Nodal forces s_t A grad N of an isotropic stress s_t per triangle on the reference geometry.
  void isotropic_stress_forces(const std::vector<double>& triangle_stress, std::vector<double>& force) const;
  void add_thermal_forces(const double* x, const double* y, double* fx, double* fy) const;
  void add_spring(Mat matrix, PetscInt a, PetscInt b, double kn, double kt, double nx, double ny) const;
  void assemble_quasistatic(Mat matrix, const std::vector<char>& closed) const;
  void create_quasistatic();
  void take_quasistatic_solution();
  void archive_closed_joints(StateArchive& a, std::vector<char>& closed) const;
  int number_quasistatic_dofs();  // returns the rank's owned nodes
  int quasistatic_sum(int value, MPI_Op op) const;  // over the ranks (decomposed)
  void quasistatic_load(std::vector<double>& load);
  void record_energies(double kinetic, double elastic, double vmax, double work_at_n, double dissipated_before,
                       double cross);
  // Decomposed runs: sums (or maxima) over the ranks, in place; nothing on one piece.
  void reduce(double* values, int count, MPI_Op op) const;
  // Decomposed: the ghosts' exchange that the last step began, ended before anything reads them.
  const NodeState& settled() const {
    if (exchange_pending_) share_->end_exchange(), exchange_pending_ = false;
    return nodes_;
  }
  void exchange_now();  // begun and ended (set-up)
  void reduce_booked_totals();
  void archive_totals(StateArchive& a);
  void archive_pieces(StateArchive& a);
  double booked_weight(int c) const { return share_ ? share_->crack_booked[c] : 1.0; }
  bool node_owned(int i) const { return !share_ || share_->owns_node(i); }  // all of them on one piece
  std::uint64_t global_node(int i) const {
    return share_ ? 3ull * static_cast<std::uint64_t>(share_->global_triangle[i / 3]) + i % 3 : i;
  }

  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  const FdemTopology& topology_;
  MechOptions options_;
  const PieceShare* share_ = nullptr;
  mutable bool exchange_pending_ = false;
  // [first, last) runs of the triangles this rank steps: all of them on one piece, the owned ones of a
  // piece (the ghosts' nodes take their owners' motion, so their own forces and update are not needed).
  std::vector<std::pair<int, int>> triangle_runs_;
  struct Booked {  // a decomposed run's totals over all ranks, at the last energy evaluation
    long broken_count = 0;
    double broken_length[3] = {0.0, 0.0, 0.0};
    std::vector<double> reaction_x, reaction_y;
  } booked_;
  LogEvents events_;
  NodeState nodes_;
  Triangles tri_;
  std::vector<int> triangle_grain_;  // grain of each triangle (-mech_grains or -mesh_grains), -1 outside; empty = none
  Cracks crack_;
  Fracture fracture_;
  std::unique_ptr<Contact> contact_;  // only with -effects_contact full
  double contact_friction_ = 0.0;     // J/m dissipated by sliding contacts
  ContactTotals last_contact_;
  Loads loads_;
  Constraints constraints_;
  MaterialConstants constants_;
  std::vector<double> damping_factor_;  // mu dt / (2 m) per node, only when damped
  struct CrackPressure {
    std::vector<int> crack;
    std::vector<double> end;  // 2 per listed crack, Pa
    std::vector<int> boundary;  // boundary edges under the fluid pressure boundary_pressure
    double boundary_pressure = 0.0;
    // The last applied forces: 8 per listed crack ((x, y) on a0, b0, a1, b1), then 4 per boundary edge.
    std::vector<double> force;
    std::vector<double> pore_force;  // 2 per node: the matrix pore pressure through Biot's alpha (poroelastic)
    std::vector<double> thermal_stress;  // per triangle, K alpha_s (T - T0) (Pa): in the stress reported
    mutable std::vector<double> thermal_force;  // 2 per node: its forces at the last evaluation
    bool empty() const { return crack.empty() && boundary.empty() && pore_force.empty() && thermal_stress.empty(); }
  } pressure_;
  struct QuasiStatic {  // built on the first quasi-static solve
    Mat matrix = nullptr;
    KSP ksp = nullptr;
    Vec solution = nullptr, rhs = nullptr;
    std::vector<char> closed, joints;  // the closed and the broken elements the factored matrix was built with
    // Per node: its first dof's row / 2 (decomposed: owned nodes in one range per rank, ghosts their owners').
    std::vector<PetscInt> node_dof;
    PetscInt first_node = 0;
    bool ready = false;        // the matrix (with its held rows) is factored and still valid
    long factorisations = 0;
    ~QuasiStatic();
  };
  std::unique_ptr<QuasiStatic> quasistatic_;
  double penalty_normal_ = 0.0, penalty_tangential_ = 0.0, damping_ = 0.0;
  // The pristine loop's shear branch (kernels.cpp): reach of the peak in fs / kt, and the curvature term.
  double pristine_shear_reach_ = 2.0, pristine_shear_curvature_ = 0.125;
  StableStep stable_;
  std::vector<double> true_mass_;  // node masses before mass scaling (for gravity), only when scaled
  double added_mass_fraction_ = 0.0;
  std::vector<double> mass_factor_;  // per triangle, only with mass scaling
  double dt_ = 0.0, time_ = 0.0;
  long step_count_ = 0;
  bool energy_requested_ = false, energy_evaluated_ = false;
  EnergyTerms last_;
  double initial_energy_ = 0.0, energy_floor_ = 0.0, max_abs_work_ = 0.0;
  double guard_work_ = 0.0;  // the work through the end of the last energy step (the guard's input), J/m
  std::string energy_hint_ = "lower -mech_dt_safety, or raise the damping (-mech_damping_critical)";
  double fluid_work_ = 0.0;
  double kinetic_plus_ = 0.0, external_work_ = 0.0, damping_dissipation_ = 0.0, initial_cross_ = 0.0, initial_half_work_ = 0.0;
};

}  // namespace hydrofrac
