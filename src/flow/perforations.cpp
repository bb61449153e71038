// Perforation friction of a shared well (limited entry): between the wellbore, at one pressure p_w,
// and the fracture at perforation i the fluid loses dp = K q_i |q_i|. Per step the law is linearised
// about the rate of the step before (Newton's tangent, so a slowly changing split is followed to
// second order in the step): q_i = G_i (p_w - p_i) + c_i, G_i = 1 / (2 K |q_i|), c_i = q_i / 2. With
// sum q_i = Q the wellbore pressure is p_w = (Q - sum c + sum G p) / sum G; eliminated, each
// perforation row gets the symmetric term G_i p_i - G_i sum_j G_j p_j / sum G and the source
// G_i (Q - sum c) / sum G + c_i. The rates always add up to Q: the mass balance is exact, and only
// the entry law lags by one step.
#include "hydrofrac/flow/perforations.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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

double sum(const std::vector<double>& values) { return std::accumulate(values.begin(), values.end(), 0.0); }
}  // namespace

bool PerforatedWells::wanted(const FlowOptions& options) {
  for (const FlowWell& well : options.wells)
    if (well.shared && well.perforation_friction > 0.0) return true;
  return false;
}

PerforatedWells::PerforatedWells(const FlowView& view) : FlowFeature(view) {
  const std::vector<FlowWell>& wells = view_.options.wells;
  for (size_t w = 0; w < wells.size(); ++w) {
    if (!(wells[w].shared && wells[w].perforation_friction > 0.0)) continue;
    Well perforated;
    perforated.well = static_cast<int>(w);
    for (double share : view_.well_shares[w]) perforated.rate.push_back(share * wells[w].rate(0.0));
    perforated.conductance.assign(view_.well_shares[w].size(), 0.0);
    perforated.offset = perforated.conductance;
    wells_.push_back(perforated);
  }
}

void PerforatedWells::couple_dofs(std::vector<std::pair<int, int>>& pairs) const {
  for (const Well& p : wells_)  // every pair of perforations of a well
    for (int a : view_.well_dofs[p.well])
      for (int b : view_.well_dofs[p.well])
        if (a != b) pairs.emplace_back(a, b);
}

void PerforatedWells::start() {
  for (Well& well : wells_) well.pressure = view_.pressure[view_.well_dofs[well.well].front()];
}

void PerforatedWells::begin_solve() {
  for (Well& p : wells_) {
    const FlowWell& well = view_.options.wells[p.well];
    const double floor = std::max(kRateFloor * largest_rate(well) / p.rate.size(), 1e-300);
    for (size_t i = 0; i < p.rate.size(); ++i) {
      const double magnitude = std::max(std::abs(p.rate[i]), floor);
      p.conductance[i] = 1.0 / (2.0 * well.perforation_friction * magnitude);
      p.offset[i] = 0.5 * p.rate[i] * std::abs(p.rate[i]) / magnitude;  // q/2 above the floor
    }
    moved_ = true;
  }
}

// G_i delta_ij - G_i G_j / sum G
void PerforatedWells::add_operator(OperatorTerms& terms) {
  for (const Well& p : wells_) {
    const std::vector<int>& dofs = view_.well_dofs[p.well];
    const double total = sum(p.conductance);
    for (size_t i = 0; i < dofs.size(); ++i) {
      terms.entries.push_back({dofs[i], dofs[i], p.conductance[i]});
      for (size_t j = 0; j < dofs.size(); ++j)
        terms.entries.push_back({dofs[i], dofs[j], -p.conductance[i] * p.conductance[j] / total});
    }
  }
}

// G_i / sum G (Q - sum c) + c_i
void PerforatedWells::add_sources(double t0, double t1, std::vector<double>& sources) const {
  for (const Well& p : wells_) {
    const double rate = view_.options.wells[p.well].mean_rate(t0, t1);
    const double total = sum(p.conductance), offsets = sum(p.offset);
    for (size_t i = 0; i < p.rate.size(); ++i)
      sources[view_.well_dofs[p.well][i]] += p.conductance[i] * (rate - offsets) / total + p.offset[i];
  }
}

// The rates with the pressures as the scheme weighted them (they add up to what was pumped), and the
// wellbore pressure at the step end.
void PerforatedWells::account(double t0, double t1, FlowVolumes&) {
  const double theta = view_.theta;
  const std::vector<double>&pressure = view_.pressure, &pressure_old = view_.pressure_old;
  for (Well& p : wells_) {
    const std::vector<int>& dofs = view_.well_dofs[p.well];
    const double rate = view_.options.wells[p.well].mean_rate(t0, t1);
    const double total = sum(p.conductance), offsets = sum(p.offset);
    double weighted = 0.0, end = 0.0;
    for (size_t i = 0; i < dofs.size(); ++i) {
      weighted += p.conductance[i] * (theta * pressure[dofs[i]] + (1.0 - theta) * pressure_old[dofs[i]]);
      end += p.conductance[i] * pressure[dofs[i]];
    }
    const double step_well_pressure = (rate - offsets + weighted) / total;
    for (size_t i = 0; i < dofs.size(); ++i) {
      const double step_pressure = theta * pressure[dofs[i]] + (1.0 - theta) * pressure_old[dofs[i]];
      p.rate[i] = p.conductance[i] * (step_well_pressure - step_pressure) + p.offset[i];
    }
    p.pressure = (rate - offsets + end) / total;
  }
}

bool PerforatedWells::wellbore_pressure(int well, double& pressure) const {
  for (const Well& p : wells_)
    if (p.well == well) return pressure = p.pressure, true;
  return false;
}

std::vector<double> PerforatedWells::rates() const {
  std::vector<double> rates;
  for (const Well& p : wells_) rates.insert(rates.end(), p.rate.begin(), p.rate.end());
  return rates;
}

void PerforatedWells::archive(StateArchive& a, FlowVolumes&) {
  for (Well& p : wells_) {
    const std::string name = "flow.perforations." + view_.options.wells[p.well].name;
    a.item(name + ".rate", p.rate, true);
    a.item(name + ".conductance", p.conductance, true);
    a.item(name + ".offset", p.offset, true);
    a.item(name + ".pressure", p.pressure);
  }
  a.item("flow.pc_perforation_conductance", preconditioner_conductance_);
}

void PerforatedWells::remember_preconditioner_terms() {
  preconditioner_conductance_.clear();
  for (const Well& p : wells_)
    preconditioner_conductance_.insert(preconditioner_conductance_.end(), p.conductance.begin(), p.conductance.end());
}

void PerforatedWells::swap_preconditioner_terms() {
  size_t k = 0;
  for (Well& p : wells_)
    for (double& g : p.conductance)
      if (k < preconditioner_conductance_.size()) std::swap(g, preconditioner_conductance_[k++]);
}

}  // namespace hydrofrac
