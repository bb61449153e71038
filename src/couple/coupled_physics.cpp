#include "hydrofrac/couple/coupled_physics.hpp"

#include "hydrofrac/core/log.hpp"

namespace hydrofrac {

CoupledPhysics::CoupledPhysics(FdemSolver& mechanics, FlowSolver& flow, const ContinuumMesh& mesh,
                               const FdemTopology& topology, CouplingOptions options, int injection_vertex,
                               double time_end, const DecomposedFdem* pieces)
    : mechanics_(mechanics), options_(options),
      loop_(std::make_unique<CoupledLoop>(mechanics, flow, mesh, topology, options, pieces)),
      injection_vertex_(injection_vertex), time_end_(time_end) {
  loop_->set_end_time(time_end);
}

void CoupledPhysics::step() {
  LogStageScope stage(log_stages().coupling);
  if (dynamic()) mechanics_.request_energy();  // every row has the energy balance
  loop_->step();
}

void CoupledPhysics::wall_split(double steps_s, JsonObject& wall, std::string& line) const {
  const CoupledLoop::Timings& split = loop_->timings();
  wall.add("flow_s", split.flow).add("mechanics_s", split.mechanics).add("exchange_s", split.exchange)
      .add("coupling_other_s", steps_s - split.flow - split.mechanics - split.exchange);
  line = formatted("flow %.2f s, mechanics %.2f s, exchange %.3f s", split.flow, split.mechanics, split.exchange);
}

void CoupledPhysics::series(const Stepper& /*clock*/, SeriesRow& row) const {
  row.add("crack_volume", loop_->crack_volume());
  row.add("broken_count", static_cast<double>(mechanics_.broken_count()));
  row.add("broken_length", mechanics_.broken_length(0) + mechanics_.broken_length(1) + mechanics_.broken_length(2));
  const CoupledLoop::FractureSize size = loop_->fracture_size();
  row.add("fracture_length", size.length);  // sub-element: the near-tip profile
  row.add("fracture_extent", size.extent);  // tip to tip
  row.add("wet_length", loop_->wet_length());             // whole wet elements
  if (injection_vertex_ >= 0) row.add("well_opening", loop_->vertex_opening(injection_vertex_));
  if (!dynamic()) return;
  const EnergyTerms& e = mechanics_.energies();
  row.add("kinetic_energy", e.kinetic);
  row.add("elastic_energy", e.elastic);
  row.add("external_work", e.external_work);
  row.add("fluid_work", e.fluid_work);
  row.add("damping_dissipation", e.damping_dissipation);
  row.add("fracture_energy", e.fracture_dissipation);  // J/m: per unit broken length, the effective G
  row.add("friction_energy", e.friction_dissipation);
  row.add("energy_balance_error", e.balance_error);
}

void CoupledPhysics::start_lines(const Stepper& /*clock*/, Lines& lines) const {
  lines.push_back(formatted("coupling: staggered, step %.4g s, mechanics %s%s, stabilisation %s (dw/dp = %.4g m/Pa)",
                            options_.dt, coupling_mode_name(options_.mode),
                            dynamic() ? " (explicit sub-steps)" : " (one implicit solve per step, KSP prefix mech_)",
                            options_.stabilise ? "on" : "off", loop_->compliance()));
  if (loop_->derived_damping_length() > 0.0)
    lines.push_back(formatted("coupling: mechanics damping from the step, mu = max(rho h^2 / dt_c, 0.01 x 2 h sqrt(rho E)) "
                              "= %.4g kg/(m s) (h = %.4g m, the median fracture edge; -mech_damping or "
                              "-mech_damping_critical to set it)",
                              mechanics_.damping(), loop_->derived_damping_length()));
}

void CoupledPhysics::end_lines(const Stepper& /*clock*/, Lines& lines) const {
  if (!dynamic()) return;
  const EnergyTerms& e = mechanics_.energies();
  lines.push_back(formatted("final energies (J/m): kinetic %.4e, elastic %.4e, external work %.4e (fluid %.4e), "
                            "damping %.4e; balance error %.2e", e.kinetic, e.elastic, e.external_work, e.fluid_work,
                            e.damping_dissipation, e.balance_error));
}

CavityPhysics::CavityPhysics(FdemSolver& mechanics, const ContinuumMesh& mesh, const FdemTopology& topology,
                             CavityOptions options, CavityPiece piece)
    : mechanics_(mechanics), model_(mechanics, mesh, topology, std::move(options), piece) {}

void CavityPhysics::series(const Stepper& /*clock*/, SeriesRow& row) const {
  row.add("cavity_pressure", model_.pressure());
  row.add("cavity_volume", model_.volume());
  row.add("injected_mass", model_.mass());
  row.add("wet_crack_count", static_cast<double>(model_.wet_cracks()));
  row.add("wet_length", model_.wet_length());
  row.add("fluid_work", mechanics_.energies().fluid_work);
}

void CavityPhysics::end_lines(const Stepper& /*clock*/, Lines& lines) const {
  lines.push_back(formatted("cavity: pressure %.4g MPa, volume %.4e m2, injected mass %.4e kg/m, %d wet crack "
                            "elements (%.4g m)", model_.pressure() / 1e6, model_.volume(), model_.mass(),
                            model_.wet_cracks(), model_.wet_length()));
}

bool CavityPhysics::watched_pressure(double& pressure, std::string& what) const {
  pressure = model_.pressure(), what = "cavity";
  return true;
}

}  // namespace hydrofrac
