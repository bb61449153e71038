// What the coupling reports of the fracture: its length and tip-to-tip extent to sub-element precision,
// the crack volume the mechanics opened, and the opening at the well.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hydrofrac/couple/coupling.hpp"

namespace hydrofrac {

// Beyond a wet tip vertex the element ahead is intact, so the wet length moves in whole elements. The
// near-tip opening follows the LEFM asymptote w^2 ~ (l - x) (Rice 1968; the K vertex's tip, Detournay
// 2016): fitted to the midpoint openings of the last two wet elements, its zero is the tip of the
// equivalent sharp crack, kept between the start of the last wet element and the end of the one ahead.
// (A cohesive tip opens less than the sharp crack, so that tip often lies inside the last wet element.)
std::vector<CoupledLoop::WetTip> CoupledLoop::wet_tips() const {
  const FractureEdges& edges = flow_.fractures();
  std::vector<WetTip> tips;
  if (wet_.size() != static_cast<size_t>(edges.count())) return tips;
  std::unordered_map<int, std::vector<int>> wet_at, dry_at;  // fracture edges at each vertex of a wet edge
  for (int e = 0; e < edges.count(); ++e)
    if (wet_[e]) wet_at[edges.vertex0[e]].push_back(e), wet_at[edges.vertex1[e]].push_back(e);
  for (int e = 0; e < edges.count(); ++e)
    for (int v : {edges.vertex0[e], edges.vertex1[e]})
      if (!wet_[e] && wet_at.count(v)) dry_at[v].push_back(e);
  for (const auto& [tip, at_tip] : wet_at) {
    if (at_tip.size() != 1) continue;  // not a tip: the fracture goes on (or branches) here
    const int last = at_tip.front();
    const int behind_vertex = edges.vertex0[last] == tip ? edges.vertex1[last] : edges.vertex0[last];
    tips.push_back({tip, behind_vertex, 0.0});
    const std::vector<int>& at_behind = wet_at.at(behind_vertex);
    if (at_behind.size() != 2) continue;  // no second element to fit the profile on
    const int previous = at_behind[0] == last ? at_behind[1] : at_behind[0];
    double ahead = 0.0, w1, w2, slip;
    if (dry_at.count(tip))
      for (int e : dry_at.at(tip)) ahead = std::max(ahead, edges.length[e]);
    solid_.opening_slip(last, w1, slip);
    solid_.opening_slip(previous, w2, slip);
    const double s1 = 0.5 * edges.length[last], s2 = edges.length[last] + 0.5 * edges.length[previous];
    if (w1 <= 0.0 || w2 <= w1) continue;  // not a closing tip profile
    const double slope = (w2 * w2 - w1 * w1) / (s2 - s1);
    tips.back().extension = std::clamp(w1 * w1 / slope - s1, -edges.length[last], ahead);
  }
  return tips;
}

// Each sharp-crack tip lies on the line of its last wet element, extension beyond the tip vertex.
CoupledLoop::FractureSize CoupledLoop::fracture_size() const {
  FractureSize size{wet_length_, 0.0};
  std::vector<double> x, y;
  for (const WetTip& tip : wet_tips()) {
    size.length += tip.extension;
    const double tx = mesh_.vertex_x[tip.vertex], ty = mesh_.vertex_y[tip.vertex];
    const double dx = tx - mesh_.vertex_x[tip.behind], dy = ty - mesh_.vertex_y[tip.behind];
    const double scale = tip.extension / std::max(std::hypot(dx, dy), 1e-300);
    x.push_back(tx + scale * dx), y.push_back(ty + scale * dy);
  }
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j)
      size.extent = std::max(size.extent, std::hypot(x[i] - x[j], y[i] - y[j]));
  return size;
}

double CoupledLoop::crack_volume() const {
  const FractureEdges& edges = flow_.fractures();
  double volume = 0.0;
  for (int e = 0; e < edges.count(); ++e) volume += edges.length[e] * solid_.aperture(e);
  if (wall_well_ >= 0) volume += solid_.wall_volume();
  return volume;
}

// The wet edges at the vertex when there are any: where every mesh edge may break (-flow_fractures all)
// the well's vertex also touches intact edges, which would dilute the fracture's opening.
double CoupledLoop::vertex_opening(int vertex) const {
  const FractureEdges& edges = flow_.fractures();
  double sum = 0.0, wet_sum = 0.0;
  int count = 0, wet_count = 0;
  for (int e = 0; e < edges.count(); ++e)
    if (edges.vertex0[e] == vertex || edges.vertex1[e] == vertex) {
      double opening, slip;
      solid_.opening_slip(e, opening, slip);
      sum += std::max(opening, 0.0), ++count;
      if (static_cast<size_t>(e) < wet_.size() && wet_[e]) wet_sum += std::max(opening, 0.0), ++wet_count;
    }
  if (wet_count) return wet_sum / wet_count;
  return count ? sum / count : 0.0;
}

}  // namespace hydrofrac
