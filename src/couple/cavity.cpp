#include "hydrofrac/couple/cavity.hpp"

#include <algorithm>
#include <cmath>

#include "hydrofrac/core/carried_sum.hpp"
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
                         CavityOptions options, CavityPiece piece)
    : mechanics_(mechanics), mesh_(mesh), topology_(topology), options_(std::move(options)), piece_(piece) {
  const int group = mesh.curve_group_index(options_.borehole, "cavity_borehole");
  wet_vertex_.assign(piece_.share ? piece_.global_vertex_count : mesh.vertex_count(), 0);
  wall_ = wall_edges(topology, group);
  for (int b : wall_) {
    wet_vertex_[vertex(mesh.triangle_vertices[topology.boundary_node0[b]])] = 1;
    wet_vertex_[vertex(mesh.triangle_vertices[topology.boundary_node1[b]])] = 1;
  }
  if (piece_.share)  // the whole wall's vertices, from every piece
    MPI_Allreduce(MPI_IN_PLACE, wet_vertex_.data(), static_cast<int>(wet_vertex_.size()), MPI_SIGNED_CHAR, MPI_MAX,
                  piece_.share->comm);
  const double wall_count = reduced(static_cast<double>(wall_.size()));
  if (wall_count == 0.0)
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
// Decomposed: each piece grows its part, the wet vertices are joined over the ranks, until none grows.
void CavityModel::grow_wet_region() {
  const long seen = piece_.share ? mechanics_.piece_breaks() : mechanics_.broken_count();
  double changed = seen != broken_seen_;
  broken_seen_ = seen;
  if (piece_.share) MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_DOUBLE, MPI_MAX, piece_.share->comm);
  if (changed == 0.0) return;
  for (bool grown = true; grown;) {
    grown = grow_here();
    if (!piece_.share) break;
    int any = grown;
    MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, piece_.share->comm);
    if (!any) break;
    MPI_Allreduce(MPI_IN_PLACE, wet_vertex_.data(), static_cast<int>(wet_vertex_.size()), MPI_SIGNED_CHAR, MPI_MAX,
                  piece_.share->comm);
    grown = true;
  }
  std::sort(wet_.begin(), wet_.end());  // element order: the forces add up alike on any ranks
  count_wet();
}

bool CavityModel::grow_here() {
  bool any = false;
  for (bool grown = true; grown;) {
    grown = false;
    for (int c = 0; c < topology_.crack_count(); ++c) {
      if (is_wet_[c] || mechanics_.crack_state(c) != CrackState::Broken) continue;
      const int v0 = mesh_.triangle_vertices[topology_.crack_a0[c]];
      const int v1 = mesh_.triangle_vertices[topology_.crack_a1[c]];
      if (!wet_vertex_[vertex(v0)] && !wet_vertex_[vertex(v1)]) continue;
      is_wet_[c] = 1;
      wet_.push_back(c);
      wet_vertex_[vertex(v0)] = wet_vertex_[vertex(v1)] = 1;
      grown = any = true;
    }
  }
  return any;
}

// The wet elements' count and length, each booked once over the ranks.
void CavityModel::count_wet() {
  double sums[2] = {0.0, 0.0};
  for (int c : wet_) {
    if (!booked(c)) continue;
    const int v0 = mesh_.triangle_vertices[topology_.crack_a0[c]], v1 = mesh_.triangle_vertices[topology_.crack_a1[c]];
    sums[0] += 1.0;
    sums[1] += std::hypot(mesh_.vertex_x[v1] - mesh_.vertex_x[v0], mesh_.vertex_y[v1] - mesh_.vertex_y[v0]);
  }
  if (piece_.share) MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, piece_.share->comm);
  wet_count_ = static_cast<int>(std::lround(sums[0]));
  wet_length_ = sums[1];
}

double CavityModel::reduced(double value) const {
  if (piece_.share) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_SUM, piece_.share->comm);
  return value;
}

// Green's theorem on the current positions (7.20-7.21): the hole, whose wall runs clockwise around it
// (the solid's boundary is counter-clockwise), plus the gap between the two faces of each wet crack element.
// Decomposed, each rank adds its wall edges and wet elements; the sum is carried (core/carried_sum.hpp),
// since the pressure magnifies its round-off Kf / p times: so every split gives the one-rank volume.
double CavityModel::current_volume() const {
  const NodeState& n = mechanics_.nodes();
  CarriedSum volume;
  for (int b : wall_)
    if (owned_edge(b)) volume.add(wall_edge_area(n, topology_, b));
  for (int c : wet_) {  // a0 -> a1 -> b1 -> b0 runs clockwise around an open gap
    if (!booked(c)) continue;
    const int gap[4] = {topology_.crack_a0[c], topology_.crack_a1[c], topology_.crack_b1[c], topology_.crack_b0[c]};
    volume.add(std::max(0.0, -polygon_area(n.x.data(), n.y.data(), gap, 4)));
  }
  return total_over_ranks(volume, piece_.share ? piece_.share->comm : MPI_COMM_NULL);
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
