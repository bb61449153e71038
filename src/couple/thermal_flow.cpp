#include "hydrofrac/couple/thermal_flow.hpp"

#include "hydrofrac/core/log.hpp"
#include "hydrofrac/mesh/geometry.hpp"

namespace hydrofrac {

// The temperature before the first heat step is the initial field where conditions hold other values
// too: they are changes at t = 0+, which the fluid feels as the rock's thermal strain does.
ThermalFlowPhysics::ThermalFlowPhysics(FlowSolver& flow, HeatSolver& heat)
    : flow_(flow), heat_(heat), fluid_capacity_(heat.options().fluid_heat_capacity) {
  heat.set_advection_source(this);
  before_heat_step_ = heat.initial_temperature();
  if (!flow.has_matrix_flow()) return;
  const ContinuumMesh& mesh = flow.view().mesh;
  const double beta = heat.options().fluid_thermal_expansion;
  std::vector<double> lumped(mesh.vertex_count(), 0.0);
  bool any = false;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const ThermalProperties& rock = heat.options().properties_of(t);
    if (rock.porosity == 0.0) continue;
    any = true;
    const double share = rock.porosity * (beta - rock.thermal_expansion) * triangle_geometry(mesh, t).area / 3.0;
    for (int a = 0; a < 3; ++a) lumped[mesh.triangle_vertices[3 * t + a]] += share;
  }
  if (any) pore_expansion_ = std::move(lumped);
}

void ThermalFlowPhysics::before_step(double /*dt*/) {
  if (heat_.options().vogel && heat_.step_count() != heat_steps_seen_) pass_viscosity();
  heat_steps_seen_ = heat_.step_count();
}

// Right after the heat's step (built before this, it steps first), with the fluxes it was carried by: a
// checkpoint written after the step holds the sources made of it.
void ThermalFlowPhysics::after_step(const Stepper& /*clock*/) {
  if (expands() && heat_.step_count() != expansion_steps_seen_) pass_expansion();
}

// What the fluid makes as it warms, from the heat's last step, a source in the flow until the next heat
// step (one heat step behind, as the viscosity). The heat's clock is this run's clock or follows it, so
// the flow has not stepped since the heat did.
void ThermalFlowPhysics::pass_expansion() {
  expansion_steps_seen_ = heat_.step_count();
  const std::vector<double>& now = heat_.temperature();
  const double dt = heat_.last_dt();
  if (heat_.options().fluid_thermal_expansion > 0.0) flow_.set_fracture_expansion(fracture_expansion(now, dt));
  if (!pore_expansion_.empty()) flow_.set_matrix_expansion(matrix_expansion(now, dt));
  before_heat_step_ = now;
}

// A fluid parcel that warms by DT/Dt swells at beta_f w DT/Dt per unit length; along a fracture edge
// w L dT/dt + q (T1 - T0) (q the cubic-law flux from end 0 to end 1), m2/s per edge.
std::vector<double> ThermalFlowPhysics::fracture_expansion(const std::vector<double>& now, double dt) const {
  const FractureEdges& edges = flow_.fractures();
  const std::vector<double>& aperture = flow_.aperture();
  std::vector<double> flux;
  flow_.fracture_flux(flux);
  std::vector<double> rate(edges.count());
  const double beta = heat_.options().fluid_thermal_expansion;
  for (int e = 0; e < edges.count(); ++e) {
    const int v0 = edges.vertex0[e], v1 = edges.vertex1[e];
    const double warming = 0.5 * (now[v0] + now[v1] - before_heat_step_[v0] - before_heat_step_[v1]) / dt;
    rate[e] = beta * (aperture[e] * edges.length[e] * warming + flux[e] * (now[v1] - now[v0]));
  }
  return rate;
}

// In the pores (McTigue 1986): the fluid swells by beta_f dT and the pore space, with the grains, by
// alpha_s dT, so that phi (beta_f - alpha_s) dT/dt of fluid per volume is made where it warms in place
// (lumped, as the storage), and beta_f q . grad T where the Darcy flux q carries it into warmer rock.
// The frame's own strain is the mechanics' (alpha (eps_v - alpha_s theta) with Biot), else free.
std::vector<double> ThermalFlowPhysics::matrix_expansion(const std::vector<double>& now, double dt) const {
  std::vector<double> rate(now.size());
  for (size_t v = 0; v < now.size(); ++v) rate[v] = pore_expansion_[v] * (now[v] - before_heat_step_[v]) / dt;
  const double beta = heat_.options().fluid_thermal_expansion;
  if (beta == 0.0) return rate;
  const ContinuumMesh& mesh = flow_.view().mesh;
  std::vector<double> velocity;
  flow_.darcy_flux(velocity);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const int* vertex = &mesh.triangle_vertices[3 * t];
    const TriangleGeometry g = triangle_geometry(mesh, t);
    const double temperature[3] = {now[vertex[0]], now[vertex[1]], now[vertex[2]]};
    double gx = 0.0, gy = 0.0;
    g.gradient(temperature, gx, gy);
    const double share = beta * (velocity[2 * t] * gx + velocity[2 * t + 1] * gy) * g.area / 3.0;
    for (int a = 0; a < 3; ++a) rate[vertex[a]] += share;
  }
  return rate;
}

// Vogel's law at each fracture edge's mean temperature, renewed when the heat has stepped.
void ThermalFlowPhysics::pass_viscosity() {
  const FractureEdges& edges = flow_.fractures();
  const std::vector<double>& t = heat_.temperature();
  std::vector<double> viscosity(edges.count());
  for (int e = 0; e < edges.count(); ++e)
    viscosity[e] = heat_.options().viscosity(0.5 * (t[edges.vertex0[e]] + t[edges.vertex1[e]]));
  flow_.set_edge_viscosity(std::move(viscosity));
}

// At the flow's last step: what it moved along each fracture edge and through the matrix, and the
// fluid each fracture edge holds (half to each end).
void ThermalFlowPhysics::advection(Advection& into) const {
  const FractureEdges& edges = flow_.fractures();
  std::vector<double> flux;
  flow_.fracture_flux(flux);
  into.edge_vertex0 = edges.vertex0, into.edge_vertex1 = edges.vertex1;
  into.edge_flow.resize(edges.count());
  const std::vector<double>& aperture = flow_.aperture();
  into.vertex_capacity.assign(flow_.view().mesh.vertex_count(), 0.0);
  for (int e = 0; e < edges.count(); ++e) {
    into.edge_flow[e] = fluid_capacity_ * flux[e];
    const double half = 0.5 * fluid_capacity_ * aperture[e] * edges.length[e];
    into.vertex_capacity[edges.vertex0[e]] += half, into.vertex_capacity[edges.vertex1[e]] += half;
  }
  into.triangle_velocity.clear();
  if (!flow_.has_matrix_flow()) return;
  flow_.darcy_flux(into.triangle_velocity);
  for (double& v : into.triangle_velocity) v *= fluid_capacity_;
}

void ThermalFlowPhysics::series(const Stepper& /*clock*/, SeriesRow& row) const {
  if (expands()) row.add("fluid_expansion_volume", flow_.volumes().expanded);
}

void ThermalFlowPhysics::archive(StateArchive& a) {
  a.item("thermal_flow.before_heat_step", before_heat_step_, true);
  a.item("thermal_flow.expansion_steps_seen", expansion_steps_seen_);
}

void ThermalFlowPhysics::start_lines(const Stepper& /*clock*/, Lines& lines) const {
  lines.push_back(formatted("heat carried by the fluid: rho_f c_f = %.4g J/(m3 K), upwind along %d fracture edges%s",
                            fluid_capacity_, flow_.fractures().count(),
                            flow_.has_matrix_flow() ? ", Galerkin with the matrix Darcy flux" : ""));
  const HeatOptions& o = heat_.options();
  if (o.vogel)
    lines.push_back(formatted("fracture fluid viscosity of temperature (Vogel): mu = %.4g x 10^(%.4g / (T - %.4g)) "
                              "Pa s, renewed after each heat step (the matrix keeps -flow_viscosity)", o.vogel_a,
                              o.vogel_b, o.vogel_c));
  if (o.fluid_thermal_expansion > 0.0)
    lines.push_back(formatted("fracture fluid density of temperature: rho0 exp(-%.4g (T - T_ref)); the volume it "
                              "makes as it warms is a source in the fractures, renewed after each heat step",
                              o.fluid_thermal_expansion));
  if (!pore_expansion_.empty())
    lines.push_back(formatted("matrix pore fluid of temperature: phi (beta_f - alpha_s) dT/dt + beta_f q . grad T "
                              "per volume, a source in the matrix, renewed after each heat step (beta_f = %.4g 1/K)",
                              o.fluid_thermal_expansion));
  else if (o.fluid_thermal_expansion > 0.0 && flow_.has_matrix_flow())
    lines.push_back("matrix pore fluid: no thermal expansion (-heat_porosity 0)");
  bool porous = o.rock.porosity > 0.0;
  for (const auto& region : o.region_rock) porous = porous || region.second.porosity > 0.0;
  if (porous && !flow_.has_matrix_flow())
    lines.push_back("-heat_porosity has no pore fluid to expand without matrix flow (-effects_leakoff darcy)");
}

}  // namespace hydrofrac
