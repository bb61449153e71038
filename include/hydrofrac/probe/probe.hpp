// Monitoring points: the fluid pressure and the rock's displacement at named points, as series
// columns (-probe_points "NAME X Y; ..."). A physics that only reports: the worked example of
// docs/architecture.md for adding a physics (its own folder, one registration).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hydrofrac/couple/registry.hpp"

namespace hydrofrac {

struct ProbePoint {
  std::string name;
  double x = 0.0, y = 0.0;  // m
};

// Parses "NAME X Y; NAME X Y"; throws InputError naming -probe_points.
std::vector<ProbePoint> parse_probe_points(const std::string& text);

std::unique_ptr<PhysicsBuilder> make_probe_builder();

}  // namespace hydrofrac
