#include "hydrofrac/flow/boreholes.hpp"

#include <cmath>
#include <utility>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"

namespace hydrofrac {

bool BoreholeWells::wanted(const FlowOptions& options) {
  for (const FlowWell& well : options.wells)
    if (well.borehole) return true;
  return false;
}

BoreholeWells::BoreholeWells(const FlowView& view) : FlowFeature(view) {
  const std::vector<FlowWell>& wells = view_.options.wells;
  for (size_t w = 0; w < wells.size(); ++w)
    if (wells[w].borehole) {
      const double area = wells[w].hole_area;
      holes_.push_back({static_cast<int>(w), view_.well_dofs[w].front(), area, area, 0.0});
    }
}

std::vector<int> BoreholeWells::wells() const {
  std::vector<int> wells;
  for (const Hole& b : holes_) wells.push_back(b.well);
  return wells;
}

void BoreholeWells::restart_accounting() {
  for (Hole& b : holes_) b.volume_old = b.volume, b.rate = 0.0;
}

void BoreholeWells::fetch(const ApertureSource& source, double span) {
  for (Hole& b : holes_) {
    const double fetched = source.hole_volume(b.well);
    const FlowWell& well = view_.options.wells[b.well];
    b.volume = fetched >= 0.0 ? fetched : well.hole_area;
    if (!(b.volume > 0.0) || !std::isfinite(b.volume))
      throw InstabilityError("the hole of -flow_well_" + well.name + " has volume " + format_number(b.volume) +
                             " m2: the wall has folded in");
    b.rate = span > 0.0 ? (b.volume - b.volume_old) / span : 0.0;
  }
}

bool BoreholeWells::operator_moved() const {
  bool moved = moved_;
  for (const Hole& b : holes_) moved |= b.volume != b.volume_old;  // its storage V c_f
  return moved;
}

void BoreholeWells::add_storage(std::vector<double>& storage) const {
  for (const Hole& b : holes_) storage[b.dof] += b.volume * view_.options.fluid_compressibility;
}

void BoreholeWells::add_sources(double, double, std::vector<double>& sources) const {
  for (const Hole& b : holes_) sources[b.dof] -= b.rate;  // a hole that grows takes fluid
}

void BoreholeWells::begin_solve() {
  for (Hole& b : holes_) b.volume_old = b.volume;
}

void BoreholeWells::account(double, double, FlowVolumes& volumes) {
  for (const Hole& b : holes_) volumes.fracture += b.volume - b.volume_old;
}

void BoreholeWells::archive(StateArchive& a, FlowVolumes&) {
  for (Hole& b : holes_) {
    double volumes[3] = {b.volume, b.volume_old, b.rate};
    a.item("flow.borehole." + view_.options.wells[b.well].name, volumes, 3);
    b.volume = volumes[0], b.volume_old = volumes[1], b.rate = volumes[2];
  }
  a.item("flow.pc_hole_volume", preconditioner_volume_);
}

void BoreholeWells::remember_preconditioner_terms() {
  preconditioner_volume_.clear();
  for (const Hole& b : holes_) preconditioner_volume_.push_back(b.volume);
}

void BoreholeWells::swap_preconditioner_terms() {
  for (size_t k = 0; k < holes_.size() && k < preconditioner_volume_.size(); ++k)
    std::swap(holes_[k].volume, preconditioner_volume_[k]);
}

}  // namespace hydrofrac
