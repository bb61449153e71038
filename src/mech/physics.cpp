#include "hydrofrac/mech/physics.hpp"

#include <cmath>

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

MechanicsPhysics::MechanicsPhysics(MPI_Comm comm, const ContinuumMesh& mesh, const FdemTopology& topology,
                                   MechOptions options, double time_end)
    : comm_(comm), mesh_(mesh), topology_(topology), time_end_(time_end) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    solver_ = std::make_unique<FdemSolver>(comm, mesh, topology, std::move(options));
    state_bytes_ = static_cast<double>(solver_->state_bytes());
    return;
  }
  decomposed_ = std::make_unique<DecomposedFdem>(comm, mesh, topology);
  solver_ = std::make_unique<FdemSolver>(comm, decomposed_->piece().mesh, decomposed_->topology(), std::move(options),
                                         &decomposed_->share());
  state_bytes_ = static_cast<double>(solver_->state_bytes());
  MPI_Allreduce(MPI_IN_PLACE, &state_bytes_, 1, MPI_DOUBLE, MPI_SUM, comm);
  gather_materials();
}

void MechanicsPhysics::gather_materials() {
  std::vector<int> index;
  std::vector<double> material;
  const FdemPiece& piece = decomposed_->piece();
  for (size_t t = 0; t < piece.global_triangle.size(); ++t)
    if (piece.owned[t])
      index.push_back(piece.global_triangle[t]), material.push_back(solver_->triangle_material(static_cast<int>(t)));
  for (double m : gather_on_root(comm_, index, material, 1, mesh_.triangle_count()))
    triangle_material_.push_back(static_cast<int>(m));
  if (solver_->triangle_grain().empty()) return;
  std::vector<double> grain;
  for (size_t t = 0; t < piece.global_triangle.size(); ++t)
    if (piece.owned[t]) grain.push_back(solver_->triangle_grain()[t]);
  for (double g : gather_on_root(comm_, index, grain, 1, mesh_.triangle_count()))
    triangle_grain_.push_back(static_cast<int>(g));
}

void MechanicsPhysics::step() {
  LogStageScope stage(log_stages().mechanics);
  if (solver_->time() + solver_->dt() >= time_end_ * (1 - 1e-12)) solver_->request_energy();  // the last row
  solver_->step();
}

bool MechanicsPhysics::row_due(double next_row) const {
  return solver_->energy_evaluated() && solver_->energies().time >= next_row - 1e-15;
}

void MechanicsPhysics::wall_split(double steps_s, JsonObject& wall, std::string& line) const {
  wall.add("mechanics_s", steps_s);
  line = formatted("mechanics %.2f s", steps_s);
}

// The FDEM mesh: every triangle has its own three nodes, every interior edge a crack element.
bool MechanicsPhysics::output_mesh(OutputMesh& out, OutputLayout& layout) const {
  const int n = topology_.node_count();
  for (int i = 0; i < n; ++i)  // each node's reference position: its vertex's
    out.node_xy.insert(out.node_xy.end(), {mesh_.vertex_x[topology_.node_vertex[i]], mesh_.vertex_y[topology_.node_vertex[i]]});
  out.triangle_nodes.resize(n);
  for (int i = 0; i < n; ++i) out.triangle_nodes[i] = i;
  for (int c = 0; c < topology_.crack_count(); ++c)
    out.crack_nodes.insert(out.crack_nodes.end(), {topology_.crack_a0[c], topology_.crack_a1[c]});
  out.triangle_region = mesh_.triangle_region;
  if (decomposed_)
    out.triangle_material = triangle_material_;
  else
    for (int t = 0; t < topology_.triangle_count; ++t) out.triangle_material.push_back(solver_->triangle_material(t));
  out.triangle_grain = decomposed_ ? triangle_grain_ : solver_->triangle_grain();
  out.crack_preexisting.assign(topology_.crack_preexisting.begin(), topology_.crack_preexisting.end());
  layout.fdem = true;
  layout.node_vertex = topology_.node_vertex;
  layout.crack_of_edge = topology_.edge_crack;
  return true;
}

namespace {
// The frame's values per entity: a node's displacement and velocity, a triangle's stress (xx yy zz xy),
// a crack element's state, damage, opening, slip and aperture.
constexpr int kNodeValues = 4, kTriangleValues = 4, kCrackValues = 5;
const char* const kCrackFieldNames[kCrackValues] = {"crack_state", "crack_damage", "crack_opening", "crack_slip",
                                                    "crack_aperture"};

void node_values(const NodeState& nodes, int i, double* out) {
  out[0] = nodes.x[i] - nodes.ref_x[i], out[1] = nodes.y[i] - nodes.ref_y[i];
  out[2] = nodes.vx[i], out[3] = nodes.vy[i];
}

void triangle_values(const FdemSolver& solver, int t, double* out) {
  double s[4];
  solver.triangle_stress(t, s);
  out[0] = s[0], out[1] = s[1], out[2] = s[3], out[3] = s[2];
}

void crack_values(const FdemSolver& solver, int c, double* out) {
  out[0] = static_cast<int>(solver.crack_state(c));  // CrackState: 0 intact, 1 yielded, 2 broken
  out[1] = solver.crack_damage(c);
  solver.crack_opening_slip(c, out[2], out[3]);
  out[4] = solver.crack_aperture(c);
}

// A field of `components` (3 or 6) from `values` (`stride` per entity, the first `taken` of them).
Field padded_field(const char* name, const std::vector<double>& values, int stride, int first, int taken,
                   int components) {
  const size_t count = values.size() / stride;
  Field field{name, components, std::vector<double>(components * count, 0.0)};
  for (size_t e = 0; e < count; ++e)
    for (int k = 0; k < taken; ++k) field.values[components * e + k] = values[stride * e + first + k];
  return field;
}
}  // namespace

// The frame on one rank: straight into the fields (no copy of the values: frames come at the peak).
void MechanicsPhysics::frame_fields(const OutputLayout& /*layout*/, FieldFrame& frame) const {
  if (decomposed_) return decomposed_frame_fields(frame);
  const int nodes = topology_.node_count(), triangles = topology_.triangle_count, cracks = topology_.crack_count();
  Field displacement{"displacement", 3, std::vector<double>(3 * size_t(nodes), 0.0)};
  Field velocity{"velocity", 3, std::vector<double>(3 * size_t(nodes), 0.0)};
  Field stress{"stress", 6, std::vector<double>(6 * size_t(triangles), 0.0)};
  double v[kCrackValues];
  for (int i = 0; i < nodes; ++i) {
    node_values(solver_->nodes(), i, v);
    displacement.values[3 * i] = v[0], displacement.values[3 * i + 1] = v[1];
    velocity.values[3 * i] = v[2], velocity.values[3 * i + 1] = v[3];
  }
  for (int t = 0; t < triangles; ++t) triangle_values(*solver_, t, &stress.values[6 * t]);
  std::vector<Field> crack_fields;
  for (const char* name : kCrackFieldNames) crack_fields.push_back(Field{name, 1, std::vector<double>(cracks)});
  for (int c = 0; c < cracks; ++c) {
    crack_values(*solver_, c, v);
    for (int k = 0; k < kCrackValues; ++k) crack_fields[k].values[c] = v[k];
  }
  frame.node_fields.push_back(std::move(displacement));
  frame.node_fields.push_back(std::move(velocity));
  frame.triangle_fields.push_back(std::move(stress));
  for (Field& f : crack_fields) frame.crack_fields.push_back(std::move(f));
}

// Decomposed: the owned nodes and triangles and the booked crack elements of every piece, gathered
// onto rank 0 (which writes) in the whole mesh's numbering.
void MechanicsPhysics::decomposed_frame_fields(FieldFrame& frame) const {
  const FdemTopology& local = solver_->topology();
  const PieceShare& share = decomposed_->share();
  std::vector<int> node_index, triangle_index, crack_index;
  std::vector<double> node_local, triangle_local, crack_local;
  double v[kCrackValues];
  for (int t = 0; t < local.triangle_count; ++t) {
    if (!share.owned[t]) continue;
    triangle_index.push_back(share.global_triangle[t]);
    triangle_values(*solver_, t, v), triangle_local.insert(triangle_local.end(), v, v + kTriangleValues);
    for (int k = 0; k < 3; ++k) {
      node_index.push_back(3 * share.global_triangle[t] + k);
      node_values(solver_->nodes(), 3 * t + k, v), node_local.insert(node_local.end(), v, v + kNodeValues);
    }
  }
  for (int c = 0; c < local.crack_count(); ++c) {
    if (!share.crack_booked[c]) continue;
    crack_index.push_back(share.global_crack[c]);
    crack_values(*solver_, c, v), crack_local.insert(crack_local.end(), v, v + kCrackValues);
  }
  const std::vector<double> node = gather_on_root(comm_, node_index, node_local, kNodeValues, topology_.node_count());
  const std::vector<double> triangle =
      gather_on_root(comm_, triangle_index, triangle_local, kTriangleValues, topology_.triangle_count);
  const std::vector<double> crack = gather_on_root(comm_, crack_index, crack_local, kCrackValues, topology_.crack_count());
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank != 0) return;
  frame.node_fields.push_back(padded_field("displacement", node, kNodeValues, 0, 2, 3));
  frame.node_fields.push_back(padded_field("velocity", node, kNodeValues, 2, 2, 3));
  frame.triangle_fields.push_back(padded_field("stress", triangle, kTriangleValues, 0, 4, 6));
  for (int k = 0; k < kCrackValues; ++k)
    frame.crack_fields.push_back(padded_field(kCrackFieldNames[k], crack, kCrackValues, k, 1, 1));
}

// Alone, the energy balance, the fracture and the reaction on each support (N/m); driven by a
// coupling, the coupling reports what it needs of the mechanics.
void MechanicsPhysics::series(const Stepper& clock, SeriesRow& row) const {
  if (&clock != this) return;
  const EnergyTerms& e = solver_->energies();
  row.add("kinetic_energy", e.kinetic);
  row.add("elastic_energy", e.elastic);
  row.add("external_work", e.external_work);
  row.add("damping_dissipation", e.damping_dissipation);
  row.add("energy_balance_error", e.balance_error);
  row.add("max_velocity", e.max_velocity);
  if (solver_->fracturing()) {
    row.add("fracture_energy", e.fracture_dissipation);
    row.add("friction_energy", e.friction_dissipation);
    row.add("broken_count", static_cast<double>(solver_->broken_count()));
    row.add("broken_length_tensile", solver_->broken_length(0));
    row.add("broken_length_shear", solver_->broken_length(1));
    row.add("broken_length_mixed", solver_->broken_length(2));
  }
  const auto& conditions = solver_->options().boundary_conditions;
  for (size_t k = 0; k < conditions.size(); ++k)
    if (conditions[k].is_displacement()) {
      double rx, ry;
      solver_->boundary_reaction(static_cast<int>(k), rx, ry);
      row.add("reaction_" + conditions[k].boundary + "_x", rx);
      row.add("reaction_" + conditions[k].boundary + "_y", ry);
    }
}

void MechanicsPhysics::start_lines(const Stepper& clock, Lines& lines) const {
  lines.push_back(formatted("FDEM topology: %d nodes, %d crack elements, %d boundary edges", topology_.node_count(),
                            topology_.crack_count(), topology_.boundary_edge_count()));
  const StableStep& s = solver_->stable_step();
  lines.push_back(formatted("stable step: %.4e s (Lanczos 2/omega_max); classical estimates: CST h/c_p %.4e s, "
                            "penalty spring %.4e s; using %.4e s (safety %.3g)", s.lanczos, s.triangle_cfl,
                            s.penalty_limit, s.used, solver_->options().dt_safety));
  if (decomposed_) {
    const TrianglePartition& partition = decomposed_->partition();
    int ranks = 1;
    MPI_Comm_size(comm_, &ranks);
    lines.push_back(formatted("decomposed on %d ranks: triangles split through their dual graph, imbalance %.3f, "
                              "%d crack elements between ranks, rank 0 exchanges %ld ghost nodes a step (%.0f bytes)",
                              ranks, partition.imbalance(), partition.cut_cracks, decomposed_->halo().ghost_nodes(),
                              decomposed_->halo().bytes_per_exchange()));
  }
  if (solver_->fracturing()) process_zone_lines(lines);
  std::string line = formatted("penalty pn = %.4g Pa, damping mu = %.4g kg/(m s)", solver_->penalty_normal(),
                               solver_->damping());
  if (&clock == this) line += formatted(", %.0f steps to t_end = %.4g s", std::ceil(time_end_ / s.used), time_end_);
  lines.push_back(line);
}

// The process zone against the mesh (Abuaisha et al. 2015, Eqs. 7.15/7.16), with the hint that helps.
void MechanicsPhysics::process_zone_lines(Lines& lines) const {
  double short_crack, long_crack;
  const double h = mesh_.mean_edge_length(), smallest = mesh_.min_edge_length();
  solver_->process_zone(h, short_crack, long_crack);
  lines.push_back(formatted("process zone (Abuaisha et al. 2015, Eqs. 7.15/7.16): %.4g m (short crack), %.4g m "
                            "(long crack); mean h = %.4g m gives %.1f elements across the smaller, the smallest "
                            "h = %.4g m %.1f", short_crack, long_crack, h, long_crack / h, smallest,
                            long_crack / smallest));
  if (smallest > long_crack / 3.0)  // nowhere fine enough (a graded mesh is judged by its refined part)
    lines.push_back(formatted("warning: the mesh is too coarse for the process zone: aim for 3-5 elements across "
                              "%.4g m (-mesh_size or -mesh_refine_size <= %.3g m)", long_crack, long_crack / 3.0));
}

void MechanicsPhysics::end_lines(const Stepper& clock, Lines& lines) const {
  const EnergyTerms& e = solver_->energies();
  if (&clock == this)
    lines.push_back(formatted("final energies (J/m): kinetic %.4e, elastic %.4e, external work %.4e, damping %.4e; "
                              "balance error %.2e", e.kinetic, e.elastic, e.external_work, e.damping_dissipation,
                              e.balance_error));
  if (solver_->fracturing())
    lines.push_back(formatted("fracture: %ld broken crack elements, length %.4g m tensile, %.4g m shear, %.4g m "
                              "mixed; fracture energy %.4e J/m, friction %.4e J/m", solver_->broken_count(),
                              solver_->broken_length(0), solver_->broken_length(1), solver_->broken_length(2),
                              e.fracture_dissipation, e.friction_dissipation));
}

void MechanicsPhysics::summary(JsonObject& top, JsonObject& mesh) const {
  mesh.add("fdem_nodes", static_cast<long>(topology_.node_count()))
      .add("crack_elements", static_cast<long>(topology_.crack_count()))
      .add("boundary_edges", static_cast<long>(topology_.boundary_edge_count()));
  JsonObject step;
  const StableStep& s = solver_->stable_step();
  step.add("dt_s", s.used).add("lanczos_s", s.lanczos).add("triangle_cfl_s", s.triangle_cfl)
      .add("penalty_limit_s", s.penalty_limit).add("safety", solver_->options().dt_safety);
  top.add_raw("time_step", step.str(2)).add("steps", solver_->step_count())
      .add("broken_crack_elements", solver_->broken_count()).add("simulated_time_s", solver_->time())
      .add("state_bytes_per_triangle", state_bytes_ / std::max(1, mesh_.triangle_count()));
  if (solver_->fracturing()) {
    JsonObject broken;
    broken.add("tensile", solver_->broken_length(0)).add("shear", solver_->broken_length(1))
        .add("mixed", solver_->broken_length(2));
    top.add_raw("broken_length_m", broken.str(2));
  }
}

}  // namespace hydrofrac
