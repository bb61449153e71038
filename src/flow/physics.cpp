#include "hydrofrac/flow/physics.hpp"

#include <cmath>

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

int injection_vertex(const FlowOptions& options, const ContinuumMesh& mesh) {
  for (const FlowWell& well : options.wells)
    if (well.kind == FlowWell::Kind::Rate) {
      std::vector<int> vertices;
      std::vector<double> shares;
      well_vertices(well, mesh, vertices, shares);
      return vertices.front();
    }
  return -1;
}

FlowPhysics::FlowPhysics(MPI_Comm comm, const ContinuumMesh& mesh, FlowOptions options, double time_end,
                         std::vector<int> vertex_part)
    : comm_(comm), mesh_(mesh),
      solver_(std::make_unique<FlowSolver>(comm, mesh, std::move(options), time_end, std::move(vertex_part))) {
  injection_vertex_ = hydrofrac::injection_vertex(solver_->options(), mesh_);
}

void FlowPhysics::step() {
  LogStageScope stage(log_stages().flow);
  solver_->step();
}

bool FlowPhysics::row_due(double next_row) const {
  return solver_->time() >= next_row * (1 - 1e-12) || solver_->finished();
}

void FlowPhysics::wall_split(double steps_s, JsonObject& wall, std::string& line) const {
  wall.add("flow_s", steps_s);
  line = formatted("flow %.2f s", steps_s);
}

// Without mechanics the output is the continuum mesh, the fracture edges its line grid.
bool FlowPhysics::output_mesh(OutputMesh& out, OutputLayout& layout) const {
  continuum_output_mesh(mesh_, out, layout);
  const FractureEdges& edges = solver_->fractures();
  for (int e = 0; e < edges.count(); ++e) out.crack_nodes.insert(out.crack_nodes.end(), {edges.vertex0[e], edges.vertex1[e]});
  out.crack_preexisting.assign(edges.count(), 1);
  return true;
}

void FlowPhysics::frame_fields(const OutputLayout& layout, FieldFrame& frame) const {
  if (layout.fdem) return fdem_frame_fields(layout, frame);
  if (solver_->has_matrix_flow()) {
    Field pressure{"pressure", 1, std::vector<double>(mesh_.vertex_count())};
    for (int v = 0; v < mesh_.vertex_count(); ++v) pressure.values[v] = solver_->vertex_pressure(v);
    std::vector<double> flux;
    solver_->darcy_flux(flux);
    Field darcy{"darcy_flux", 3, std::vector<double>(3 * mesh_.triangle_count(), 0.0)};
    for (int t = 0; t < mesh_.triangle_count(); ++t)
      darcy.values[3 * t] = flux[2 * t], darcy.values[3 * t + 1] = flux[2 * t + 1];
    frame.node_fields.push_back(std::move(pressure));
    frame.triangle_fields.push_back(std::move(darcy));
  }
  if (std::isfinite(solver_->options().cavitation_pressure)) {
    Field vapour{"vapour", 1, {}};
    solver_->vapour(vapour.values);
    frame.node_fields.push_back(std::move(vapour));
  }
  Field fracture_pressure{"fracture_pressure", 1, {}}, aperture{"aperture", 1, solver_->aperture()};
  Field leakoff{"leakoff_rate", 1, {}};
  solver_->fracture_pressure(fracture_pressure.values);
  solver_->leakoff_rate(leakoff.values);
  for (Field* f : {&fracture_pressure, &aperture, &leakoff}) frame.crack_fields.push_back(std::move(*f));
}

// On the FDEM mesh: the pressure of the crack elements that carry flow (0 elsewhere: dry), and on the
// nodes through the vertex each copies (when every vertex is in the solve).
void FlowPhysics::fdem_frame_fields(const OutputLayout& layout, FieldFrame& frame) const {
  const int nodes = static_cast<int>(layout.node_vertex.size());
  int cracks = 0;
  for (int c : layout.crack_of_edge) cracks = std::max(cracks, c + 1);
  Field pressure{"fracture_pressure", 1, std::vector<double>(cracks, 0.0)};
  std::vector<double> edge_pressure;
  solver_->fracture_pressure(edge_pressure);
  const FractureEdges& edges = solver_->fractures();
  for (int e = 0; e < edges.count(); ++e)
    if (layout.crack_of_edge[edges.mesh_edge[e]] >= 0) pressure.values[layout.crack_of_edge[edges.mesh_edge[e]]] = edge_pressure[e];
  frame.crack_fields.push_back(std::move(pressure));
  bool everywhere = true;
  for (int v = 0; v < mesh_.vertex_count() && everywhere; ++v) everywhere = solver_->in_solve(v);
  if (everywhere) {
    Field node_pressure{"pressure", 1, std::vector<double>(nodes)};
    for (int i = 0; i < nodes; ++i) node_pressure.values[i] = solver_->vertex_pressure(layout.node_vertex[i]);
    frame.node_fields.push_back(std::move(node_pressure));
  }
  if (std::isfinite(solver_->options().cavitation_pressure)) {  // the void the fluid has not filled
    std::vector<double> per_vertex;
    solver_->vapour(per_vertex);
    Field vapour{"vapour", 1, std::vector<double>(nodes)};
    for (int i = 0; i < nodes; ++i) vapour.values[i] = per_vertex[layout.node_vertex[i]];
    frame.node_fields.push_back(std::move(vapour));
  }
}

void FlowPhysics::series(const Stepper& /*clock*/, SeriesRow& row) const {
  const FlowVolumes& v = solver_->volumes();
  row.add("dt", solver_->last_dt());
  if (injection_vertex_ >= 0) row.add("injection_pressure", solver_->injection_pressure());
  row.add("injected_volume", v.injected);
  row.add("fracture_volume", v.fracture);
  row.add("matrix_volume", v.matrix);
  row.add("leaked_volume", v.leaked);
  row.add("outflow_volume", v.outflow);
  row.add("mass_balance_error", v.balance_error);
  row.add("linear_iterations", static_cast<double>(solver_->linear_iterations()));
  if (std::isfinite(solver_->options().cavitation_pressure)) row.add("vapour_volume", v.vapour);
  const std::vector<double> perforations = solver_->perforation_rates();  // wells with friction, in order
  for (size_t k = 0; k < perforations.size(); ++k) row.add("perforation_rate_" + std::to_string(k + 1), perforations[k]);
}

bool FlowPhysics::watched_pressure(double& pressure, std::string& what) const {
  if (injection_vertex_ < 0) return false;
  pressure = solver_->injection_pressure(), what = "injection";
  return true;
}

void FlowPhysics::start_lines(const Stepper& /*clock*/, Lines& lines) const {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  lines.push_back(formatted("flow: %d pressure unknowns on %d rank(s)%s, %d fracture edges, leak-off %s",
                            solver_->unknowns(), size,
                            solver_->split_as_given() ? " (each on its vertex's mechanics piece)" : "",
                            solver_->fractures().count(), leakoff_name(solver_->options().leakoff)));
  well_lines(lines);
}

// Each well with perforation friction: where each of its perforation_rate_<k> columns is.
void FlowPhysics::well_lines(Lines& lines) const {
  int column = 0;
  for (const FlowWell& well : solver_->options().wells) {
    if (well.perforation_friction <= 0.0) continue;
    std::vector<int> vertices;
    std::vector<double> shares;
    well_vertices(well, mesh_, vertices, shares);
    std::string line = formatted("well %s: perforation friction %.4g Pa s2/m4;", well.name.c_str(),
                                 well.perforation_friction);
    for (int v : vertices)
      line += formatted(" perforation_rate_%d at (%.4g, %.4g) m", ++column, mesh_.vertex_x[v], mesh_.vertex_y[v]);
    lines.push_back(line);
  }
}

void FlowPhysics::end_lines(const Stepper& /*clock*/, Lines& lines) const {
  const FlowVolumes& v = solver_->volumes();
  lines.push_back(formatted("flow: %ld steps, %ld linear iterations, %ld preconditioner set-ups", solver_->step_count(),
                            solver_->linear_iterations(), solver_->preconditioner_setups()));
  lines.push_back(formatted("volumes (m2 per unit thickness): injected %.4e, fractures %.4e, matrix %.4e, leaked "
                            "%.4e, outflow %.4e; mass balance error %.2e", v.injected, v.fracture, v.matrix, v.leaked,
                            v.outflow, v.balance_error));
}

void FlowPhysics::summary(JsonObject& top, JsonObject& /*mesh*/) const {
  JsonObject flow;
  const FlowVolumes& v = solver_->volumes();
  flow.add("unknowns", static_cast<long>(solver_->unknowns()))
      .add("fracture_edges", static_cast<long>(solver_->fractures().count())).add("steps", solver_->step_count())
      .add("simulated_time_s", solver_->time()).add("linear_iterations", solver_->linear_iterations())
      .add("preconditioner_setups", solver_->preconditioner_setups()).add("injected_volume_m2", v.injected)
      .add("fracture_volume_m2", v.fracture).add("matrix_volume_m2", v.matrix).add("leaked_volume_m2", v.leaked)
      .add("outflow_volume_m2", v.outflow).add("mass_balance_error", v.balance_error);
  top.add_raw("flow", flow.str(2));
}

}  // namespace hydrofrac
