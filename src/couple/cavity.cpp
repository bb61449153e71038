#include "hydrofrac/couple/cavity.hpp"

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mech/walls.hpp"

namespace hydrofrac {

namespace {
PetscErrorCode read_block(MPI_Comm comm, CavityOptions& o, char* borehole, size_t length) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "cavity_", "Cavity (pump) fluid model of Y-Geo", "couple");
  PetscCall(PetscOptionsString("-borehole", "Physical curve of the borehole wall", "", borehole, borehole, length,
                               nullptr));
  PetscCall(PetscOptionsReal("-mass_rate", "Injected mass rate (kg/s per m of thickness)", "", o.mass_rate,
                             &o.mass_rate, nullptr));
  PetscCall(PetscOptionsReal("-bulk_modulus", "Fluid bulk modulus Kf (Pa)", "", o.bulk_modulus, &o.bulk_modulus,
                             nullptr));
  PetscCall(PetscOptionsReal("-density", "Fluid density rho0 at p0 (kg/m3)", "", o.density, &o.density, nullptr));
  PetscCall(PetscOptionsReal("-initial_pressure", "Initial cavity pressure p0 (Pa)", "", o.initial_pressure,
                             &o.initial_pressure, nullptr));
  PetscCall(PetscOptionsReal("-cavitation_pressure",
                             "Lowest cavity pressure (Pa): a cavity that outgrows its fluid holds vapour at it", "",
                             o.cavitation_pressure, &o.cavitation_pressure, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

double polygon_area(const double* x, const double* y, const int* node, int count) {
  double twice = 0.0;
  for (int k = 0; k < count; ++k) {
    const int a = node[k], b = node[(k + 1) % count];
    twice += x[a] * y[b] - x[b] * y[a];
  }
  return 0.5 * twice;
}
}  // namespace

CavityOptions read_cavity_options(MPI_Comm comm) {
  CavityOptions o;
  char borehole[256] = "";
  HF_PETSC(read_block(comm, o, borehole, sizeof borehole));
  o.borehole = borehole;
  if (o.borehole.empty()) throw InputError("-effects_fluid cavity needs -cavity_borehole: the physical curve of the wall");
  require_nonnegative("cavity_mass_rate", o.mass_rate, "kg/(s m)");
  require_positive("cavity_bulk_modulus", o.bulk_modulus, "Pa");
  require_positive("cavity_density", o.density, "kg/m3");
  if (!(o.cavitation_pressure <= o.initial_pressure))
    throw InputError("option -cavity_cavitation_pressure = " + format_number(o.cavitation_pressure) +
                     " Pa is out of range: it must not exceed -cavity_initial_pressure = " +
                     format_number(o.initial_pressure) + " Pa");
  return o;
}

CavityModel::CavityModel(FdemSolver& mechanics, const ContinuumMesh& mesh, const FdemTopology& topology,
                         CavityOptions options)
    : mechanics_(mechanics), mesh_(mesh), topology_(topology), options_(std::move(options)) {
  const int group = mesh.curve_group_index(options_.borehole, "cavity_borehole");
  wet_vertex_.assign(mesh.vertex_count(), 0);
  wall_ = wall_edges(topology, group);
  for (int b : wall_) {
    wet_vertex_[mesh.triangle_vertices[topology.boundary_node0[b]]] = 1;
    wet_vertex_[mesh.triangle_vertices[topology.boundary_node1[b]]] = 1;
  }
  if (wall_.empty())
    throw InputError("option -cavity_borehole = " + options_.borehole + ": the curve has no boundary edge (it must be "
                     "the wall of a hole in the mesh)");
  is_wet_.assign(topology.crack_count(), 0);
  volume_ = current_volume();
  if (!(volume_ > 0.0))
    throw InputError("option -cavity_borehole = " + options_.borehole + ": the curve encloses no hole (volume " +
                     format_number(volume_) + " m2); it must be the wall of a hole in the mesh");
  mass_ = options_.density * volume_;  // full at p0
  pressure_ = options_.initial_pressure;
  mechanics_.set_boundary_pressure(wall_, pressure_);
}

// A broken crack element touching a wet vertex fills, and wets its other end (Abuaisha et al. 2015, §7.6).
void CavityModel::grow_wet_region() {
  if (mechanics_.broken_count() == broken_seen_) return;
  broken_seen_ = mechanics_.broken_count();
  for (bool grown = true; grown;) {
    grown = false;
    for (int c = 0; c < topology_.crack_count(); ++c) {
      if (is_wet_[c] || mechanics_.crack_state(c) != CrackState::Broken) continue;
      const int v0 = mesh_.triangle_vertices[topology_.crack_a0[c]], v1 = mesh_.triangle_vertices[topology_.crack_a1[c]];
      if (!wet_vertex_[v0] && !wet_vertex_[v1]) continue;
      is_wet_[c] = 1;
      wet_.push_back(c);
      wet_vertex_[v0] = wet_vertex_[v1] = 1;
      wet_length_ += std::hypot(mesh_.vertex_x[v1] - mesh_.vertex_x[v0], mesh_.vertex_y[v1] - mesh_.vertex_y[v0]);
      grown = true;
    }
  }
}

// Green's theorem on the current positions (7.20-7.21): the hole, whose wall runs clockwise around it
// (the solid's boundary is counter-clockwise), plus the gap between the two faces of each wet crack element.
double CavityModel::current_volume() const {
  const NodeState& n = mechanics_.nodes();
  double volume = hole_volume(n, topology_, wall_);
  for (int c : wet_) {  // a0 -> a1 -> b1 -> b0 runs clockwise around an open gap
    const int gap[4] = {topology_.crack_a0[c], topology_.crack_a1[c], topology_.crack_b1[c], topology_.crack_b0[c]};
    volume += std::max(0.0, -polygon_area(n.x.data(), n.y.data(), gap, 4));
  }
  return volume;
}

void CavityModel::update(double dt) {
  grow_wet_region();
  mass_ += options_.mass_rate * dt;
  volume_ = current_volume();
  pressure_ = std::max(options_.cavitation_pressure,
                       options_.initial_pressure + options_.bulk_modulus * std::log(mass_ / (volume_ * options_.density)));
  if (!std::isfinite(pressure_))
    throw InstabilityError("cavity pressure is not finite (mass " + format_number(mass_) + " kg/m, volume " +
                           format_number(volume_) + " m2); lower -mech_dt_safety or the injection rate");
  mechanics_.set_boundary_pressure(wall_, pressure_);
  mechanics_.set_crack_pressure(wet_, std::vector<double>(2 * wet_.size(), pressure_));
}

}  // namespace hydrofrac
