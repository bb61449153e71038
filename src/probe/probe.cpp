#include "hydrofrac/probe/probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/options.hpp"
#include "hydrofrac/mesh/geometry.hpp"
#include "hydrofrac/flow/physics.hpp"
#include "hydrofrac/mech/physics.hpp"

namespace hydrofrac {

namespace {
// The vertex nearest to (x, y) among those `allowed` accepts, or -1 (vertex_near, without the filter).
template <class Allowed>
int nearest_vertex(const ContinuumMesh& mesh, double x, double y, Allowed&& allowed) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    const double d = std::hypot(mesh.vertex_x[v] - x, mesh.vertex_y[v] - y);
    if (allowed(v) && d < best_distance) best = v, best_distance = d;
  }
  return best;
}

// What a probe reads: the pressure at the nearest vertex in the flow's solve (a fracture vertex when
// the matrix is not solved), the displacement at the nearest vertex (the mean of its FDEM nodes).
class ProbePhysics : public Physics {
 public:
  // pieces: a decomposed mechanics (its solver and topology are the rank's piece's), or null.
  ProbePhysics(MPI_Comm comm, const ContinuumMesh& mesh, std::vector<ProbePoint> points, const FlowSolver* flow,
               const FdemSolver* mechanics, const FdemTopology* topology, const DecomposedFdem* pieces)
      : comm_(comm), mesh_(mesh), points_(std::move(points)), flow_(flow), mechanics_(mechanics), topology_(topology),
        pieces_(pieces) {
    for (const ProbePoint& p : points_) {
      rock_vertex_.push_back(vertex_near(mesh_, p.x, p.y));
      if (rock_vertex_.back() < 0)
        throw InputError("option -probe_points: " + p.name + " at (" + format_number(p.x) + ", " + format_number(p.y) +
                         ") m lies outside the mesh");
      fluid_vertex_.push_back(flow_ ? nearest_vertex(mesh_, p.x, p.y, [&](int v) { return flow_->in_solve(v); }) : -1);
      piece_vertex_.push_back(pieces_ ? piece_vertex(rock_vertex_.back()) : rock_vertex_.back());
    }
  }
  void series(const Stepper& /*clock*/, SeriesRow& row) const override {
    for (size_t k = 0; k < points_.size(); ++k) {
      const std::string column = "probe_" + points_[k].name;
      if (fluid_vertex_[k] >= 0) row.add(column + "_pressure", flow_->vertex_pressure(fluid_vertex_[k]));
      if (!mechanics_) continue;
      double ux, uy;
      displacement(static_cast<int>(k), ux, uy);
      row.add(column + "_ux", ux);
      row.add(column + "_uy", uy);
    }
  }
  void start_lines(const Stepper& /*clock*/, Lines& lines) const override {
    for (size_t k = 0; k < points_.size(); ++k) {
      const ProbePoint& p = points_[k];
      std::string line = formatted("probe %s at (%.4g, %.4g) m:", p.name.c_str(), p.x, p.y);
      if (fluid_vertex_[k] >= 0) line += " pressure" + at(fluid_vertex_[k]);
      if (mechanics_) line += " displacement" + at(rock_vertex_[k]);
      lines.push_back(line);
    }
  }

 private:
  std::string at(int v) const {
    return formatted(" at vertex %d (%.4g, %.4g) m", v, mesh_.vertex_x[v], mesh_.vertex_y[v]);
  }
  // The vertex in this rank's piece, or -1 where the piece does not hold it.
  int piece_vertex(int vertex) const {
    const std::vector<int>& global = pieces_->piece().global_vertex;
    const auto found = std::find(global.begin(), global.end(), vertex);
    return found == global.end() ? -1 : static_cast<int>(found - global.begin());
  }
  // The mean over the vertex's FDEM nodes; decomposed, over the nodes each rank owns, summed over the ranks
  // (every rank calls it: the rows are built on all).
  void displacement(int k, double& ux, double& uy) const {
    const NodeState& nodes = mechanics_->nodes();
    const int vertex = piece_vertex_[k];
    double sums[3] = {0.0, 0.0, 0.0};  // ux, uy, nodes
    if (vertex >= 0)
      for (int j = topology_->vertex_node_offset[vertex]; j < topology_->vertex_node_offset[vertex + 1]; ++j) {
        const int n = topology_->vertex_nodes[j];
        if (pieces_ && !pieces_->share().owns_node(n)) continue;
        sums[0] += nodes.x[n] - nodes.ref_x[n], sums[1] += nodes.y[n] - nodes.ref_y[n], sums[2] += 1.0;
      }
    if (pieces_) MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, comm_);
    ux = sums[0] / std::max(1.0, sums[2]), uy = sums[1] / std::max(1.0, sums[2]);
  }
  MPI_Comm comm_;
  const ContinuumMesh& mesh_;
  std::vector<ProbePoint> points_;
  const FlowSolver* flow_;
  const FdemSolver* mechanics_;
  const FdemTopology* topology_;
  const DecomposedFdem* pieces_;
  std::vector<int> rock_vertex_, fluid_vertex_, piece_vertex_;
};

PetscErrorCode read_block(MPI_Comm comm, char* points, size_t length) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "probe_", "Monitoring points (series columns probe_<name>_pressure, _ux, _uy)", "probe");
  PetscCall(PetscOptionsString("-points", "Named points \"NAME X Y; ...\" (m): the pressure (Pa) and displacement (m) "
                               "at the nearest vertex", "", points, points, length, nullptr));
  PetscOptionsEnd();
  PetscFunctionReturn(PETSC_SUCCESS);
}

class ProbeBuilder : public PhysicsBuilder {
 public:
  bool wanted(const Effects& /*effects*/) const override { return true; }  // builds nothing without points
  void help(MPI_Comm comm) override { read_options_of(comm); }
  void read_options(SceneSetup& scene) override { points_ = parse_probe_points(read_options_of(scene.comm)); }
  std::unique_ptr<Physics> build(SceneSetup& scene) override {
    if (points_.empty()) return nullptr;
    const auto* flow = scene.find<FlowPhysics>();
    const auto* mechanics = scene.find<MechanicsPhysics>();
    const DecomposedFdem* pieces = mechanics ? mechanics->decomposed() : nullptr;
    return std::make_unique<ProbePhysics>(scene.comm, *scene.mesh, points_, flow ? &flow->solver() : nullptr,
                                          mechanics ? &mechanics->solver() : nullptr,
                                          pieces ? &pieces->topology() : scene.topology, pieces);
  }

 private:
  static std::string read_options_of(MPI_Comm comm) {
    char points[4096] = "";
    HF_PETSC(read_block(comm, points, sizeof points));
    return points;
  }
  std::vector<ProbePoint> points_;
};
}  // namespace

std::vector<ProbePoint> parse_probe_points(const std::string& text) {
  std::vector<ProbePoint> points;
  std::istringstream list(text);
  std::string item;
  while (std::getline(list, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream words(item);
    ProbePoint p;
    std::string rest;
    if (!(words >> p.name >> p.x >> p.y) || (words >> rest))
      throw InputError("option -probe_points = \"" + text + "\": '" + item + "' is not NAME X Y (m)");
    for (const ProbePoint& other : points)
      if (other.name == p.name) throw InputError("option -probe_points: the name " + p.name + " is given twice");
    points.push_back(p);
  }
  return points;
}

std::unique_ptr<PhysicsBuilder> make_probe_builder() { return std::make_unique<ProbeBuilder>(); }

}  // namespace hydrofrac
