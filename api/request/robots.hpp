#pragma once

#include <vector>

#include "api/request/map.hpp"
#include "core/problem.hpp"

namespace gridsweep::api::request {

struct ParsedRobots {
  std::vector<Robot> robots;
  std::vector<RobotMotion> motion;
};

/// The robots in request order; empty when any of them is invalid.
ParsedRobots parse_robots(const json& list, const ParsedMap& map, const RequestLimits& limits,
                          Errors& errors);

}  // namespace gridsweep::api::request
