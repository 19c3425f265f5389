// nav_msgs/Path as rosbridge writes it in JSON, one a robot.
#include <cmath>

#include <nlohmann/json.hpp>

#include "api/export/formats.hpp"
#include "api/rounding.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

// Stamps are left at zero: the time a path is valid from is the fleet's.
json header_json(const ExportPlan& plan) {
  return {{"frame_id", plan.frame_id}, {"stamp", {{"sec", 0}, {"nanosec", 0}}}};
}

// A rotation about z by yaw; w >= 0 because headings lie in [-pi, pi].
json orientation_json(double yaw) {
  return {
      {"x", 0.0}, {"y", 0.0}, {"z", round_unit(std::sin(yaw / 2.0))}, {"w", round_unit(std::cos(yaw / 2.0))}};
}

json pose_json(const ExportPlan& plan, const Waypoint& point) {
  return {{"header", header_json(plan)},
          {"pose",
           {{"position", {{"x", round_metres(point.at.x)}, {"y", round_metres(point.at.y)}, {"z", 0.0}}},
            {"orientation", orientation_json(point.heading)}}}};
}

json path_json(const ExportPlan& plan, const ExportRobot& robot) {
  json poses = json::array();
  for (const Waypoint& point : robot.waypoints) poses.push_back(pose_json(plan, point));
  return {{"header", header_json(plan)}, {"poses", std::move(poses)}};
}

}  // namespace

Export render_nav_path(const ExportPlan& plan, bool pretty) {
  json paths = json::array();
  for (const ExportRobot& robot : plan.robots) {
    paths.push_back({{"robot_id", robot.id}, {"path", path_json(plan, robot)}});
  }
  return {json_body({{"paths", std::move(paths)}}, pretty), "application/json", "json"};
}

}  // namespace gridsweep::api
