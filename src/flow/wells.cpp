// Wells beyond a plain rate or pressure: perforations with friction, and boreholes.
//
// Perforation friction of a shared well (limited entry): between the wellbore, at one pressure p_w,
// and the fracture at perforation i the fluid loses dp = K q_i |q_i|. Per step the law is linearised
// about the rate of the step before (Newton's tangent, so a slowly changing split is followed to
// second order in the step): q_i = G_i (p_w - p_i) + c_i, G_i = 1 / (2 K |q_i|), c_i = q_i / 2. With
// sum q_i = Q the wellbore pressure is p_w = (Q - sum c + sum G p) / sum G; eliminated, each
// perforation row gets the symmetric term G_i p_i - G_i sum_j G_j p_j / sum G and the source
// G_i (Q - sum c) / sum G + c_i. The rates always add up to Q: the mass balance is exact, and only
// the entry law lags by one step.
//
// A borehole well: its curve walls in a hole full of fluid, one pressure. The hole stores V c_f per
// unit pressure, and the change of its volume (the mechanics', coupled; rigid otherwise) is a source.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/flow/solver.hpp"

namespace hydrofrac {

namespace {
// Rates below this share of the well's largest scheduled rate per perforation are taken as it: a
// perforation that takes nothing would otherwise have no loss and an unbounded conductance.
constexpr double kRateFloor = 1e-3;

double largest_rate(const FlowWell& well) {
  double q = 0.0;
  for (double r : well.schedule_rate) q = std::max(q, std::abs(r));
  return q;
}
}  // namespace

void FlowSolver::linearise_perforations() {
  for (PerforatedWell& p : perforated_) {
    const FlowWell& well = options_.wells[p.well];
    const double floor = std::max(kRateFloor * largest_rate(well) / p.rate.size(), 1e-300);
    for (size_t i = 0; i < p.rate.size(); ++i) {
      const double magnitude = std::max(std::abs(p.rate[i]), floor);
      p.conductance[i] = 1.0 / (2.0 * well.perforation_friction * magnitude);
      p.offset[i] = 0.5 * p.rate[i] * std::abs(p.rate[i]) / magnitude;  // q/2 above the floor
    }
    operator_terms_moved_ = true;
  }
}

void FlowSolver::add_perforation_operator() {
  for (const PerforatedWell& p : perforated_) {
    const std::vector<int>& dofs = well_dofs_[p.well];
    const double total = std::accumulate(p.conductance.begin(), p.conductance.end(), 0.0);
    for (size_t i = 0; i < dofs.size(); ++i) {
      if (dofs[i] < first_ || dofs[i] >= last_) continue;
      HF_PETSC(MatSetValue(operator_, dofs[i], dofs[i], p.conductance[i], ADD_VALUES));
      for (size_t j = 0; j < dofs.size(); ++j)
        HF_PETSC(MatSetValue(operator_, dofs[i], dofs[j], -p.conductance[i] * p.conductance[j] / total, ADD_VALUES));
    }
  }
}

void FlowSolver::add_perforation_sources(double t0, double t1) {
  for (const PerforatedWell& p : perforated_) {
    const FlowWell& well = options_.wells[p.well];
    const double rate = well.mean_rate(t0, t1);
    const double total = std::accumulate(p.conductance.begin(), p.conductance.end(), 0.0);
    const double offsets = std::accumulate(p.offset.begin(), p.offset.end(), 0.0);
    for (size_t i = 0; i < p.rate.size(); ++i)
      sources_[well_dofs_[p.well][i]] += p.conductance[i] * (rate - offsets) / total + p.offset[i];
  }
}

// The rates with the pressures as the scheme weighted them (they add up to what was pumped), and the
// wellbore pressure at the step end.
void FlowSolver::account_perforations(double t0, double t1) {
  const double theta = flux_weight();
  for (PerforatedWell& p : perforated_) {
    const FlowWell& well = options_.wells[p.well];
    const std::vector<int>& dofs = well_dofs_[p.well];
    const double rate = well.mean_rate(t0, t1);
    const double total = std::accumulate(p.conductance.begin(), p.conductance.end(), 0.0);
    const double offsets = std::accumulate(p.offset.begin(), p.offset.end(), 0.0);
    double weighted = 0.0, end = 0.0;
    for (size_t i = 0; i < dofs.size(); ++i) {
      weighted += p.conductance[i] * (theta * pressure_[dofs[i]] + (1.0 - theta) * pressure_old_[dofs[i]]);
      end += p.conductance[i] * pressure_[dofs[i]];
    }
    const double step_well_pressure = (rate - offsets + weighted) / total;
    for (size_t i = 0; i < dofs.size(); ++i) {
      const double step_pressure = theta * pressure_[dofs[i]] + (1.0 - theta) * pressure_old_[dofs[i]];
      p.rate[i] = p.conductance[i] * (step_well_pressure - step_pressure) + p.offset[i];
    }
    p.pressure = (rate - offsets + end) / total;
  }
}

double FlowSolver::injection_pressure() const {
  for (size_t w = 0; w < options_.wells.size(); ++w) {
    if (options_.wells[w].kind != FlowWell::Kind::Rate) continue;
    for (const PerforatedWell& p : perforated_)
      if (p.well == static_cast<int>(w)) return p.pressure;
    return pressure_[well_dofs_[w].front()];
  }
  return 0.0;
}

void FlowSolver::fetch_hole_volumes(double span) {
  for (Borehole& b : boreholes_) {
    const double fetched = aperture_source_ ? aperture_source_->hole_volume(b.well) : -1.0;
    b.volume = fetched >= 0.0 ? fetched : options_.wells[b.well].hole_area;
    if (!(b.volume > 0.0) || !std::isfinite(b.volume))
      throw InstabilityError("the hole of -flow_well_" + options_.wells[b.well].name + " has volume " +
                             format_number(b.volume) + " m2: the wall has folded in");
    b.rate = span > 0.0 ? (b.volume - b.volume_old) / span : 0.0;
  }
}

std::vector<double> FlowSolver::hole_volumes() const {
  std::vector<double> volumes;
  for (const Borehole& b : boreholes_) volumes.push_back(b.volume);
  return volumes;
}

std::vector<double> FlowSolver::perforation_conductances() const {
  std::vector<double> conductances;
  for (const PerforatedWell& p : perforated_)
    conductances.insert(conductances.end(), p.conductance.begin(), p.conductance.end());
  return conductances;
}

// The wells' terms of the operator and storage (a preconditioner rebuilt as it stood): the holes'
// volumes and the perforations' conductances, in the orders above.
void FlowSolver::set_well_terms(const std::vector<double>& hole_volume, const std::vector<double>& conductance) {
  for (size_t k = 0; k < boreholes_.size() && k < hole_volume.size(); ++k) boreholes_[k].volume = hole_volume[k];
  size_t k = 0;
  for (PerforatedWell& p : perforated_)
    for (double& g : p.conductance)
      if (k < conductance.size()) g = conductance[k++];
}

std::vector<int> FlowSolver::borehole_wells() const {
  std::vector<int> wells;
  for (const Borehole& b : boreholes_) wells.push_back(b.well);
  return wells;
}

std::vector<double> FlowSolver::perforation_rates() const {
  std::vector<double> rates;
  for (const PerforatedWell& p : perforated_) rates.insert(rates.end(), p.rate.begin(), p.rate.end());
  return rates;
}

}  // namespace hydrofrac
