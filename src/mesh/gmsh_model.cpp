#include "gmsh_model.hpp"

#include <gmsh.h>

#include <cstdlib>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

int model_surface(const std::string& name, const std::string& option, const std::string& file) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  for (auto [dim, tag] : groups) {
    std::string group;
    gmsh::model::getPhysicalName(dim, tag, group);
    if (!name.empty() && group != name) continue;
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    if (!entities.empty()) return entities.front();
    break;
  }
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  if (!name.empty() || surfaces.empty())
    throw InputError("option -" + option + " = " + name + ": no such physical surface in " + file);
  return surfaces.front().second;
}

BoundaryPolyline sample_boundary(int surface) {
  BoundaryPolyline polyline;
  gmsh::vectorpair boundary;
  gmsh::model::getBoundary({{2, surface}}, boundary, false, false, false);
  for (auto [dim, curve] : boundary) {
    std::vector<double> low, high, coord, params;
    gmsh::model::getParametrizationBounds(1, std::abs(curve), low, high);
    for (int k = 0; k <= 128; ++k) params.push_back(low[0] + (high[0] - low[0]) * k / 128.0);
    gmsh::model::getValue(1, std::abs(curve), params, coord);
    for (int k = 0; k < 128; ++k)
      polyline.segments.insert(polyline.segments.end(),
                               {coord[3 * k], coord[3 * k + 1], coord[3 * k + 3], coord[3 * k + 4]});
  }
  gmsh::vectorpair points;
  gmsh::model::getBoundary({{2, surface}}, points, false, false, true);
  for (auto [dim, point] : points) {
    if (dim != 0) continue;
    std::vector<double> coord;
    gmsh::model::getValue(0, point, {}, coord);
    polyline.corners.insert(polyline.corners.end(), {coord[0], coord[1]});
  }
  return polyline;
}

}  // namespace hydrofrac
