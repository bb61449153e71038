#include "hydrofrac/couple/coupling.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hydrofrac/core/choice.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/walls.hpp"

namespace hydrofrac {

namespace {
const Choice<CouplingMode> kModes[] = {{"quasistatic", CouplingMode::Quasistatic}, {"dynamic", CouplingMode::Dynamic}};

PetscErrorCode read_block(MPI_Comm comm, CouplingOptions& o, char* mode, size_t length) {
  PetscBool stabilise = o.stabilise ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "couple_", "Hydro-mechanical coupling (staggered)", "couple");
  PetscCall(PetscOptionsReal("-dt", "Coupling step (s)", "", o.dt, &o.dt, nullptr));
  PetscCall(PetscOptionsString("-mode", "Mechanics per coupling step: quasistatic | dynamic", "", mode, mode, length,
                               nullptr));
  PetscCall(PetscOptionsBool("-stabilise", "Fixed-stress-style fracture storage dw/dp", "", stabilise, &stabilise,
                             nullptr));
  PetscCall(PetscOptionsReal("-stabilisation_factor", "Factor on the estimated dw/dp (-)", "", o.stabilisation_factor,
                             &o.stabilisation_factor, nullptr));
  PetscCall(PetscOptionsInt("-iterations", "Fixed-point passes per coupling step, at most (quasistatic) (-)", "",
                            o.iterations, &o.iterations, nullptr));
  PetscCall(PetscOptionsReal("-tolerance", "Fixed-point tolerance: relative change of the pressure (-)", "",
                             o.tolerance, &o.tolerance, nullptr));
  PetscBool adapt = o.adapt ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-adapt", "Adapt the coupling step to the pressure change and crack growth", "", adapt,
                             &adapt, nullptr));
  o.adapt = adapt;
  PetscCall(PetscOptionsReal("-pressure_change", "Adaptive step: target relative pressure change per step (-)", "",
                             o.pressure_change, &o.pressure_change, nullptr));
  PetscCall(PetscOptionsReal("-dt_min", "Adaptive step: smallest coupling step (s); 0 = dt/1000", "", o.dt_min,
                             &o.dt_min, nullptr));
  PetscCall(PetscOptionsReal("-dt_max", "Adaptive step: largest coupling step (s); 0 = 1000 dt", "", o.dt_max,
                             &o.dt_max, nullptr));
  PetscBool wet = o.wet_on_break ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-wet_on_break",
                             "Dynamic mode: a crack element that breaks next to the fluid carries its pressure at once "
                             "(else from the next coupling step)", "", wet, &wet, nullptr));
  o.wet_on_break = wet;
  PetscBool follow = o.substep_pressure ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-substep_pressure",
                             "Dynamic mode: within the explicit sub-steps the pressure follows the crack volume "
                             "(stiffness of the stabilisation's dw/dp)", "", follow, &follow, nullptr));
  o.substep_pressure = follow;
  PetscBool faces = o.face_pressure ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscOptionsBool("-face_pressure",
                             "The fracture pressure loads the crack faces; off: the in-situ stress holds the fractures "
                             "open against their fluid and only the pore pressure deforms the rock (the induced-stress "
                             "model of Ghassemi et al. 2008; no fixed-stress term, as dw/dp = 0)",
                             "", faces, &faces, nullptr));
  o.face_pressure = faces;
  PetscCall(PetscOptionsReal("-biot_coefficient", "Biot's alpha of the rock (-), in [0, 1] (-effects_poroelastic on)", "",
                             o.biot, &o.biot, nullptr));
  PetscCall(PetscOptionsReal("-max_volume_mismatch",
                             "Stop when the crack volume and the fluid the flow holds differ by more and part "
                             "further (relative; 0 = never)",
                             "", o.max_volume_mismatch, &o.max_volume_mismatch, nullptr));
  PetscOptionsEnd();
  o.stabilise = stabilise && o.face_pressure;
  PetscFunctionReturn(PETSC_SUCCESS);
}
}  // namespace

const char* coupling_mode_name(CouplingMode mode) { return choice_name(mode, kModes); }

CouplingOptions read_coupling_options(MPI_Comm comm) {
  CouplingOptions o;
  char mode[64] = "quasistatic";
  HF_PETSC(read_block(comm, o, mode, sizeof mode));
  o.mode = parse_choice("couple_mode", mode, kModes, "mode");
  require_positive("couple_dt", o.dt, "s");
  require_positive("couple_stabilisation_factor", o.stabilisation_factor, "");
  if (o.iterations < 1) throw InputError("option -couple_iterations = " + std::to_string(o.iterations) + " must be >= 1");
  if (o.iterations > 1 && o.mode == CouplingMode::Dynamic)
    throw InputError("option -couple_iterations = " + std::to_string(o.iterations) +
                     ": fixed-point passes need -couple_mode quasistatic (the explicit mechanics cannot step back)");
  require_positive("couple_tolerance", o.tolerance, "");
  require_range("couple_pressure_change", o.pressure_change, 0.0, 1.0, false, true, "");
  require_nonnegative("couple_dt_min", o.dt_min, "s");
  require_nonnegative("couple_max_volume_mismatch", o.max_volume_mismatch, "");
  require_range("couple_biot_coefficient", o.biot, 0.0, 1.0, true, true, "");  // 0: no coupling, for checks
  require_nonnegative("couple_dt_max", o.dt_max, "s");
  if (o.dt_min == 0.0) o.dt_min = o.dt / 1000.0;
  if (o.dt_max == 0.0) o.dt_max = o.dt * 1000.0;
  if (o.dt_min > o.dt || o.dt > o.dt_max)
    throw InputError("options -couple_dt_min <= -couple_dt <= -couple_dt_max do not hold (" + format_number(o.dt_min) +
                     ", " + format_number(o.dt) + ", " + format_number(o.dt_max) + " s)");
  return o;
}

void CoupledLoop::MechanicsApertures::apertures(double, const FractureEdges& edges, double* w) const {
  for (int e = 0; e < edges.count(); ++e) w[e] = solid_.aperture(e);
}

double CoupledLoop::MechanicsApertures::hole_volume(int well) const {
  return well == wall_well_ ? solid_.wall_volume() : -1.0;
}

// A borehole well's wall is a boundary of the solid: its fluid loads it, and its volume feeds the flow.
void CoupledLoop::find_borehole_walls() {
  for (int well : flow_.borehole_wells()) {
    const std::string& name = flow_.options().wells[well].name;
    if (wall_well_ >= 0)
      throw InputError("option -flow_well_" + name + ": one borehole well per coupled run (the mechanics holds one "
                       "wall pressure); -flow_well_" + flow_.options().wells[wall_well_].name + " is one already");
    if (solid_.set_wall(mesh_, topology_, mesh_.curve_group_index(name, ("flow_well_" + name).c_str())) == 0)
      throw InputError("option -flow_well_" + name + ": 'borehole' needs the curve '" + name + "' to be the wall "
                       "of a hole in the mesh (a boundary); it has no boundary edge");
    wall_well_ = well;
  }
}

void CoupledLoop::load_borehole_walls() {
  if (wall_well_ >= 0) solid_.load_wall(flow_.vertex_pressure(solid_.wall_vertex()));
}

CoupledLoop::CoupledLoop(FdemSolver& mechanics, FlowSolver& flow, const ContinuumMesh& mesh,
                         const FdemTopology& topology, CouplingOptions options, const DecomposedFdem* pieces)
    : mechanics_(mechanics),
      flow_(flow),
      mesh_(mesh),
      topology_(topology),
      options_(options),
      solid_(mechanics, flow.fractures(), mesh, topology, pieces),
      apertures_(solid_, wall_well_),
      split_(flow) {
  find_borehole_walls();
  solid_.refresh();
  flow_.set_aperture_source(&apertures_);
  load_borehole_walls();
  dt_ = options_.dt;
  if (options_.dt_min == 0.0) options_.dt_min = dt_ / 1000.0;  // options built in code, not read
  if (options_.dt_max == 0.0) options_.dt_max = dt_ * 1000.0;
  if (options_.mode == CouplingMode::Dynamic) {
    derive_damping();
    // Energy the coupled mechanics creates comes from the split's lag. Measured once, on a chaotic run
    // (ft = 0.5 MPa on a free path, before edges joining the fluid got their dw/dp, restarted at 0.026 s):
    // half the coupling step held it, and so did a damping near the derived one, so neither is proven.
    mechanics_.set_energy_hint("halve -couple_dt (" + format_number(options_.dt) +
                               " s now), or raise the damping (-mech_damping_critical; the coupling uses " +
                               format_number(mechanics_.damping()) + " kg/(m s))");
  }
  update_compliance();
  initial_volume_ = crack_volume();
  if (options_.iterations > 1 && !flow_.one_step_scheme())
    throw InputError("option -couple_iterations = " + std::to_string(options_.iterations) +
                     " restarts each flow step, which -flow_ts_type bdf cannot (it keeps earlier steps); use beuler or "
                     "cn, or -couple_iterations 1");
  if (options_.poroelastic) {
    if (!flow_.has_matrix_flow())
      throw InputError("poroelastic coupling needs the matrix flow: -effects_leakoff darcy");
    const Material& m = mechanics_.options().materials[0];
    const double drained_bulk = m.lame_lambda() + 2.0 * m.shear_modulus() / 3.0;
    split_.set_matrix(mesh_, options_.biot, drained_bulk);
    initial_pore_pressure_.resize(mesh_.vertex_count());
    for (int v = 0; v < mesh_.vertex_count(); ++v) initial_pore_pressure_[v] = flow_.vertex_pressure(v);
  }
}

// Dynamic mode without a damping of the user's: mu = rho h^2 / dt_c, h the median fracture edge. The
// nodal damping rate mu / m (m = rho A / 3 per triangle node) is then about 7 / dt_c: within each
// coupling step the rock relaxes to the equilibrium the fluid pressure asks for, which is what a
// quasi-static propagation needs from the explicit sub-steps. Measured on the free-path KGD (h = 2 cm, a
// Frontal-Delaunay band with its notch at 5 cm):
// mu = 2700, 5400, 10800, 21600 kg/(m s) give pressure swings of 1.2, 0.7, 0.7, 0.5 % a step and
// crack volumes within 11, 8, 9, 8 % of the fluid (within 2 % after breakdown at 5400), while the
// pressure climbs with the heavier ones (1.66, 1.72, 1.75, 1.98e5 Pa at 0.04 s); the path scenes'
// 0.001 of element-critical, which scales with the whole mesh's mean edge, stopped the free path.
// A long coupling step would take the damping below what the element-scale waves of a break need: it
// keeps at least 1 % of the critical 2 h sqrt(rho E) (Munjiza 2004) of the fracture's elements. The kgd
// scene at 100 x its step (2e-2 s) measured energy balances of 24, 1.1, 8.7e-2 and 9.2e-3 at 0.013, 0.29,
// 0.59 and 1.1 % of it.
constexpr double kElementDampingFloor = 0.01;

namespace {
bool damping_is_users(const MechOptions& m) { return m.damping > 0.0 || m.damping_critical >= 0.0; }
}  // namespace

void CoupledLoop::derive_damping() {
  const MechOptions& m = mechanics_.options();
  if (damping_is_users(m)) return;
  std::vector<double> lengths = flow_.fractures().length;
  if (lengths.empty()) return;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  double density = 0.0;
  for (const Material& material : m.materials) density = std::max(density, material.density);
  const double h = derived_damping_length_ = lengths[lengths.size() / 2];
  mechanics_.set_damping(
      std::max(density * h * h / options_.dt, kElementDampingFloor * 2.0 * h * mechanics_.stiffest_impedance()));
}

// dw/dp of each open edge from its faces' E' (per material): broken crack elements, and the ones the
// next flow step will find wet (open in the mechanics now and joined to the fluid), process-zone
// elements with -mech_aperture_on_yield among them. Without a dw/dp the sub-step pressure following
// has no stiffness on them, and an edge that joins the fluid without one stores its fluid only by its
// compressibility: an opening of 1e-4 of its residual aperture then costs it 0.2 MPa (1 / c_f), and
// with the conductance of that aperture the suction stays (free paths at ft = 0.5 MPa, 1 cm: wet
// process-zone edges at -1 to -9 MPa and a mechanics that went unstable). The last step's wet set
// misses each edge for the step it joins. Intact, dry edges get none. Fixed-stress splits stay stable
// with any value above about half the true one.
void CoupledLoop::update_compliance() {
  if (!options_.stabilise || !options_.face_pressure) return;  // unloaded faces: dw/dp = 0
  const int count = flow_.fractures().count();
  std::vector<char> open(count), wet_next;
  for (int e = 0; e < count; ++e) open[e] = solid_.aperture(e) > 0.0;
  flow_.wet_edges(open, wet_next);
  std::vector<double> modulus(count, 0.0);
  for (int e = 0; e < count; ++e)
    if (solid_.broken(e) || wet_next[e]) modulus[e] = solid_.face_modulus(e);
  split_.update_compliance(modulus, wet_next, options_.stabilisation_factor);
}

// The fluid loads only the wet crack elements: open and joined to the fluid's source. A broken element
// ahead of the fluid front is dry (fluid lag), and an intact one carries no fracture pressure.
void CoupledLoop::apply_pressure() {
  const FractureEdges& edges = flow_.fractures();
  flow_.wet_edges(wet_);
  loaded_edges_.clear(), loaded_ends_.clear();
  wet_vertex_.assign(mesh_.vertex_count(), 0);
  front_pressure_.resize(mesh_.vertex_count());
  if (applied_pressure_.empty()) applied_pressure_.assign(edges.count(), 0.0);
  wet_length_ = volume_start_ = substep_compliance_ = 0.0;
  open_at_load_.resize(edges.count());
  for (int e = 0; e < edges.count(); ++e) open_at_load_[e] = solid_.aperture(e) > 0.0;
  double anticipated = 0.0;  // what the flow expects the mechanics to open: b (p - p_m) on the wet edges
  for (int e = 0; e < edges.count(); ++e) {
    if (!wet_[e]) {
      applied_pressure_[e] = 0.0;
      continue;
    }
    const int v0 = edges.vertex0[e], v1 = edges.vertex1[e];
    const double p0 = flow_.vertex_pressure(v0), p1 = flow_.vertex_pressure(v1), p = 0.5 * (p0 + p1);
    loaded_edges_.push_back(e);
    loaded_ends_.push_back(p0), loaded_ends_.push_back(p1);
    wet_vertex_[v0] = wet_vertex_[v1] = 1;
    front_pressure_[v0] = p0, front_pressure_[v1] = p1;
    wet_length_ += edges.length[e];
    volume_start_ += solid_.aperture(e) * solid_.length(e);
    if (!split_.compliance().empty()) {
      anticipated += split_.compliance()[e] * edges.length[e] * (p - applied_pressure_[e]);
      substep_compliance_ += split_.compliance()[e] * edges.length[e];
    }
    applied_pressure_[e] = p;  // the pressure the mechanics answers from now on
  }
  volume_expected_ = volume_start_ + anticipated;
  load_faces();
  load_borehole_walls();
  load_pore_pressure();
  solid_.mark_breaks_seen();
  split_.mechanics_followed();
}

// Poroelastic: the change from the in-situ pore pressure loads the rock.
void CoupledLoop::load_pore_pressure() {
  if (!options_.poroelastic) return;
  std::vector<double> change(mesh_.vertex_count());
  for (int v = 0; v < mesh_.vertex_count(); ++v) change[v] = flow_.vertex_pressure(v) - initial_pore_pressure_[v];
  solid_.set_pore_pressure(change, options_.biot);
}

// The wet crack elements carry the fracture pressure, unless -couple_face_pressure is off.
void CoupledLoop::load_faces() {
  if (options_.face_pressure) {
    std::vector<double> ends = loaded_ends_;
    felt_pressure(ends);
    solid_.load(loaded_edges_, ends);
  } else
    solid_.load({}, {});
}

double CoupledLoop::wet_volume() const { return solid_.volume_now(loaded_edges_); }

// The explicit sub-steps hold the fluid volume: a crack that opens (or grows) more than the flow expected
// loses pressure at once, one that lags gains it, with the stiffness 1/B the flow assumed. Without it, a
// pressure held for a whole coupling step drives an unstable crack as far as it can run.
void CoupledLoop::correct_substep_pressure(double t0, double t1) {
  if (substep_compliance_ <= 0.0 || loaded_edges_.empty()) return;
  const double fraction = std::min(1.0, (mechanics_.time() - t0) / (t1 - t0));
  const double expected = volume_start_ + fraction * (volume_expected_ - volume_start_);
  const double correction = (expected - wet_volume()) / substep_compliance_;
  substep_ends_.resize(loaded_ends_.size());
  for (size_t k = 0; k < loaded_ends_.size(); ++k) substep_ends_[k] = loaded_ends_[k] + correction;
  felt_pressure(substep_ends_);
  solid_.update_load(substep_ends_);
}

void CoupledLoop::felt_pressure(std::vector<double>& ends) const {
  const double floor = flow_.options().cavitation_pressure;
  if (std::isinf(floor)) return;
  for (double& p : ends) p = std::max(p, floor);
}

// Within the explicit sub-steps: an element that breaks next to a wet one fills at once (a fluid much
// faster than the tip), at the pressure of the vertex they share; the flow books its volume at the next
// step. Without this, the tip stays dry for up to one coupling step.
void CoupledLoop::wet_new_breaks() {
  if (!solid_.broke()) return;
  solid_.refresh();
  const FractureEdges& edges = flow_.fractures();
  bool grew = true, changed = false;
  while (grew) {
    grew = false;
    for (int e = 0; e < edges.count(); ++e) {
      const int v0 = edges.vertex0[e], v1 = edges.vertex1[e];
      if (wet_[e] || open_at_load_[e] || !(wet_vertex_[v0] || wet_vertex_[v1]) ||
          solid_.aperture(e) <= 0.0)
        continue;
      const double p = wet_vertex_[v0] ? front_pressure_[v0] : front_pressure_[v1];
      wet_[e] = 1, grew = changed = true;
      for (int v : {v0, v1})
        if (!wet_vertex_[v]) wet_vertex_[v] = 1, front_pressure_[v] = p;
      loaded_edges_.push_back(e);
      loaded_ends_.insert(loaded_ends_.end(), {front_pressure_[v0], front_pressure_[v1]});
      wet_length_ += edges.length[e];
      applied_pressure_[e] = p;
    }
  }
  if (changed) load_faces();
}

void CoupledLoop::advance_mechanics(double t_end) {
  if (options_.mode == CouplingMode::Quasistatic) {
    mechanics_.solve_quasistatic();
    solid_.refresh();
    pass_strain();
    return;
  }
  const double t0 = mechanics_.time();
  while (mechanics_.time() < t_end * (1.0 - 1e-12)) {
    mechanics_.step();
    if (options_.wet_on_break) wet_new_breaks();
    if (options_.substep_pressure) correct_substep_pressure(t0, t_end);
  }
  solid_.refresh();
  pass_strain();
}

void CoupledLoop::pass_strain() {
  if (!options_.poroelastic) return;
  std::vector<double> strain;
  solid_.volumetric_strain(strain);
  flow_.set_volumetric_strain(strain);
}

// Flow with the current apertures, then the mechanics under the new pressure; with -couple_iterations,
// the flow step is repeated from the same start against the mechanics' answer until the pressure settles.
// The next step keeps the largest relative change of the fracture pressure near the target, and
// halves when elements broke during the step (the fracture is growing).
void CoupledLoop::adapt_step(const std::vector<double>& before, long broken_before) {
  if (!options_.adapt) return;
  std::vector<double> now;
  flow_.fracture_pressure(now);
  double change = 0.0, scale = 0.0;
  for (size_t e = 0; e < now.size(); ++e) scale = std::max(scale, std::abs(now[e]));
  for (size_t e = 0; e < now.size() && !before.empty(); ++e) change = std::max(change, std::abs(now[e] - before[e]));
  const double relative = scale > 0.0 ? change / scale : 0.0;
  double factor = relative > 0.0 ? options_.pressure_change / relative : 2.0;
  factor = std::min(2.0, std::max(0.5, factor));  // at most doubling or halving per step
  if (mechanics_.broken_count() > broken_before) factor = std::min(factor, 0.5);
  dt_ = std::min(options_.dt_max, std::max(options_.dt_min, dt_ * factor));
}

void CoupledLoop::step() {
  const double t_end = std::min(time_ + dt_, end_time_);
  std::vector<double> before;
  if (options_.adapt) flow_.fracture_pressure(before);
  const long broken_before = mechanics_.broken_count();
  flow_.set_time_step(t_end - time_);
  const bool iterate = options_.iterations > 1;
  if (iterate) flow_.save_checkpoint();
  std::vector<double> previous;
  last_iterations_ = 0;
  update_compliance();
  for (int pass = 0; pass < options_.iterations; ++pass) {
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    const auto start = Clock::now();
    if (pass > 0) flow_.restore_checkpoint();
    flow_.set_stop_time(t_end);
    while (flow_.time() < t_end * (1.0 - 1e-12) && !flow_.finished()) {
      const double before_step = flow_.time();
      flow_.step();
      if (!(flow_.time() > before_step))
        throw Error("coupling step " + std::to_string(steps_ + 1) + ": the flow did not advance from t = " +
                    format_number(before_step) + " s");
    }
    const auto flowed = Clock::now();
    apply_pressure();
    const auto exchanged = Clock::now();
    advance_mechanics(t_end);
    const auto moved = Clock::now();
    timings_.flow += seconds(start, flowed), timings_.exchange += seconds(flowed, exchanged);
    timings_.mechanics += seconds(exchanged, moved);
    ++last_iterations_;
    if (!iterate) break;
    std::vector<double> now;
    flow_.fracture_pressure(now);
    if (options_.poroelastic)  // the matrix pressure settles too
      for (int v = 0; v < mesh_.vertex_count(); ++v) now.push_back(flow_.vertex_pressure(v));
    double change = 0.0, scale = 0.0;
    for (size_t e = 0; e < now.size(); ++e) {
      scale = std::max(scale, std::abs(now[e]));
      if (!previous.empty()) change = std::max(change, std::abs(now[e] - previous[e]));
    }
    if (!previous.empty() && change <= options_.tolerance * scale) break;
    previous = std::move(now);
  }
  time_ = t_end;
  ++steps_;
  check_volumes();
  adapt_step(before, broken_before);
}

// The split needs the rock to settle within a coupling step: where the damping is the user's, that comes
// first (the kgd scene at 100 x its rate with no damping fails at step 5; with the derived damping, or
// 0.01 of critical, it runs with the volumes 3.7 % and 0.8 % apart, median; a 2 or 4 x shorter step
// only fails later).
// Where the fractures hold more than the rock opened, the likelier cause is a fracture the confinement
// held shut that lags as it opens (check_volumes lets it be while most of it is still shut). Measured on
// kgd_turning with 1.25 mm tips jittered by 0.3 (stops at step 9): 0.01 of critical damping runs through,
// a 2 x longer coupling step stops at step 6, and with the guard off the volumes stay about 33 % apart.
std::string CoupledLoop::split_hint(bool fluid_ahead) const {
  const MechOptions& m = mechanics_.options();
  if (fluid_ahead && options_.mode == CouplingMode::Dynamic)
    return "-mech_damping_critical 0.01 if a fracture the confinement held shut (a notch under in-situ stress) lags "
           "as it opens, or -couple_max_volume_mismatch 0 to let the run go on; then compare crack_volume with "
           "fracture_volume in series.csv, which may stay apart";
  const std::string rest = "a smaller -couple_dt, -couple_substep_pressure, or a gentler start of the injection";
  if (options_.mode == CouplingMode::Dynamic && derived_damping_length_ == 0.0 && damping_is_users(m))
    return "more damping: the run's " + format_number(mechanics_.damping()) +
           " kg/(m s) is the user's (without -mech_damping and -mech_damping_critical the coupling derives it from the "
           "mesh and the step, or raise -mech_damping_critical, e.g. 0.01); then " + rest;
  return rest + ", or a larger -mech_damping_critical";
}

}  // namespace hydrofrac
