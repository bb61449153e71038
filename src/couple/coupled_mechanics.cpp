#include "hydrofrac/couple/coupled_mechanics.hpp"

#include <mpi.h>

#include <algorithm>

#include "hydrofrac/core/carried_sum.hpp"
#include "hydrofrac/core/error.hpp"
#include "hydrofrac/mech/walls.hpp"

namespace hydrofrac {

namespace {
// E' = E / (1 - nu^2) of the faces of crack c: of its material, or between two materials (grains) the
// harmonic mean, as each face opens by its own 1/E'.
double faces_modulus(const FdemSolver& mechanics, const FdemTopology& topology, int c) {
  const auto modulus = [&](int node) {
    const Material& m = mechanics.options().materials[mechanics.triangle_material(node / 3)];
    return m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
  };
  const int side_a = mechanics.triangle_material(topology.crack_a0[c] / 3);
  const int side_b = mechanics.triangle_material(topology.crack_b0[c] / 3);
  const double a = modulus(topology.crack_a0[c]);
  return side_a == side_b ? a : 2.0 / (1.0 / a + 1.0 / modulus(topology.crack_b0[c]));
}
}  // namespace

CoupledMechanics::CoupledMechanics(FdemSolver& mechanics, const FractureEdges& edges, const ContinuumMesh& mesh,
                               const FdemTopology& topology, const DecomposedFdem* pieces)
    : mechanics_(mechanics), pieces_(pieces) {
  const int count = edges.count();
  std::vector<int> local_of_global;
  if (pieces_) {
    local_of_global.assign(pieces_->share().global_crack_count, -1);
    for (int c = 0; c < pieces_->topology().crack_count(); ++c) local_of_global[pieces_->share().global_crack[c]] = c;
  }
  crack_.resize(count), booked_.resize(count), a0_at_vertex0_.resize(count);
  length_.assign(count, 0.0), modulus_.assign(count, 0.0);
  for (int e = 0; e < count; ++e) {
    const int whole = topology.edge_crack[edges.mesh_edge[e]];
    if (whole < 0)
      throw InputError("a flow fracture edge lies on the boundary, not on a crack element: couple only embedded curves");
    const int c = crack_[e] = pieces_ ? local_of_global[whole] : whole;
    booked_[e] = !pieces_ || (c >= 0 && pieces_->share().crack_booked[c]);
    if (c < 0) continue;
    const FdemTopology& own = pieces_ ? pieces_->topology() : topology;
    const int a0 = (pieces_ ? pieces_->piece().mesh : mesh).triangle_vertices[own.crack_a0[c]];
    a0_at_vertex0_[e] = (pieces_ ? pieces_->piece().global_vertex[a0] : a0) == edges.vertex0[e];
    if (booked_[e]) length_[e] = mechanics_.crack_length(c), modulus_[e] = faces_modulus(mechanics_, own, c);
  }
  if (pieces_) {  // each edge's values from the rank that books it
    const MPI_Comm comm = pieces_->share().comm;
    MPI_Allreduce(MPI_IN_PLACE, length_.data(), count, MPI_DOUBLE, MPI_SUM, comm);
    MPI_Allreduce(MPI_IN_PLACE, modulus_.data(), count, MPI_DOUBLE, MPI_SUM, comm);
    snapshot_.assign(kFields * static_cast<size_t>(count), 0.0);
  }
  mark_breaks_seen();
}

// The piece keeps the whole mesh's curve groups (restricted to it), so `group` names the wall in both.
int CoupledMechanics::set_wall(const ContinuumMesh& mesh, const FdemTopology& topology, int group) {
  const std::vector<int> whole = wall_edges(topology, group);
  wall_ = pieces_ ? wall_edges(pieces_->topology(), group) : whole;
  wall_vertex_ = whole.empty() ? -1 : mesh.triangle_vertices[topology.boundary_node0[whole[0]]];
  return static_cast<int>(whole.size());
}

void CoupledMechanics::refresh() {
  if (!pieces_) return;
  const int count = static_cast<int>(crack_.size());
  std::fill(snapshot_.begin(), snapshot_.end(), 0.0);
  for (int e = 0; e < count; ++e) {
    if (!booked_[e]) continue;
    double* values = &snapshot_[kFields * e];
    values[0] = mechanics_.crack_aperture(crack_[e]);
    mechanics_.crack_opening_slip(crack_[e], values[1], values[2]);
    values[3] = mechanics_.crack_state(crack_[e]) == CrackState::Broken;
  }
  const MPI_Comm comm = pieces_->share().comm;
  MPI_Allreduce(MPI_IN_PLACE, snapshot_.data(), kFields * count, MPI_DOUBLE, MPI_SUM, comm);
  if (wall_vertex_ >= 0) {  // the same on every rank
    CarriedSum volume;
    for (int b : wall_)
      if (pieces_->share().owns_node(pieces_->topology().boundary_node0[b]))
        volume.add(wall_edge_area(mechanics_.nodes(), pieces_->topology(), b));
    wall_volume_ = total_over_ranks(volume, comm);
  }
  mechanics_.reduce_totals();
}

void CoupledMechanics::opening_slip(int e, double& opening, double& slip) const {
  if (!pieces_) return mechanics_.crack_opening_slip(crack_[e], opening, slip);
  opening = snapshot_[kFields * e + 1], slip = snapshot_[kFields * e + 2];
}

bool CoupledMechanics::broken(int e) const {
  return pieces_ ? snapshot_[kFields * e + 3] != 0.0 : mechanics_.crack_state(crack_[e]) == CrackState::Broken;
}

double CoupledMechanics::wall_volume() const {
  return pieces_ ? wall_volume_ : hole_volume(mechanics_.nodes(), mechanics_.topology(), wall_);
}

double CoupledMechanics::volume_now(const std::vector<int>& edges) const {
  CarriedSum volume;
  for (int e : edges)
    if (booked_[e]) volume.add(mechanics_.crack_aperture(crack_[e]) * length_[e]);
  return total_over_ranks(volume, pieces_ ? pieces_->share().comm : MPI_COMM_NULL);
}

// On a piece, the break of a crack element on the cut is seen by both pieces that hold it.
bool CoupledMechanics::broke() {
  const long now = breaks_now();
  int any = now != breaks_seen_;
  breaks_seen_ = now;
  if (pieces_) MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, pieces_->share().comm);
  return any;
}

void CoupledMechanics::mark_breaks_seen() { breaks_seen_ = breaks_now(); }

void CoupledMechanics::ends_of_crack(const std::vector<double>& ends, std::vector<double>& crack_ends) const {
  crack_ends.resize(2 * loaded_.size());
  for (size_t k = 0; k < loaded_.size(); ++k) {
    const double* p = &ends[2 * loaded_[k]];
    const bool same = a0_at_vertex0_[loaded_edge_[k]];
    crack_ends[2 * k] = same ? p[0] : p[1], crack_ends[2 * k + 1] = same ? p[1] : p[0];
  }
}

void CoupledMechanics::load(const std::vector<int>& edges, const std::vector<double>& ends) {
  loaded_.clear(), loaded_edge_.clear(), loaded_cracks_.clear();
  for (size_t k = 0; k < edges.size(); ++k)
    if (crack_[edges[k]] >= 0)
      loaded_.push_back(static_cast<int>(k)), loaded_edge_.push_back(edges[k]), loaded_cracks_.push_back(crack_[edges[k]]);
  ends_of_crack(ends, crack_ends_);
  mechanics_.set_crack_pressure(loaded_cracks_, crack_ends_);
}

void CoupledMechanics::update_load(const std::vector<double>& ends) {
  ends_of_crack(ends, crack_ends_);
  mechanics_.update_crack_pressure(crack_ends_);
}

void CoupledMechanics::load_wall(double pressure) {
  if (wall_vertex_ >= 0) mechanics_.set_boundary_pressure(wall_, pressure);
}

void CoupledMechanics::set_pore_pressure(const std::vector<double>& vertex_pressure, double biot) {
  if (!pieces_) return mechanics_.set_pore_pressure(vertex_pressure, biot);
  const std::vector<int>& global = pieces_->piece().global_vertex;
  std::vector<double> piece(global.size());
  for (size_t v = 0; v < global.size(); ++v) piece[v] = vertex_pressure[global[v]];
  mechanics_.set_pore_pressure(piece, biot);
}

void CoupledMechanics::volumetric_strain(std::vector<double>& strain) const {
  if (!pieces_) return mechanics_.volumetric_strain(strain);
  std::vector<double> piece;
  mechanics_.volumetric_strain(piece);
  const PieceShare& share = pieces_->share();
  strain.assign(share.global_triangle_count, 0.0);
  for (size_t t = 0; t < piece.size(); ++t)
    if (share.owned[t]) strain[share.global_triangle[t]] = piece[t];
  MPI_Allreduce(MPI_IN_PLACE, strain.data(), share.global_triangle_count, MPI_DOUBLE, MPI_SUM, share.comm);
}

// Decomposed, the count of the piece's own breaks (its ghosts' included) is the piece's: a restart on
// other ranks starts from its solver's.
void CoupledMechanics::archive(StateArchive& a) {
  long seen = pieces_ ? mechanics_.broken_count() : breaks_seen_;
  a.item("couple.broken_seen", seen);
  if (a.loading()) breaks_seen_ = pieces_ ? breaks_now() : seen;
}

}  // namespace hydrofrac
