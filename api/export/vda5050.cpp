// VDA 5050 2.0 order messages, one a robot; api/export/VDA5050.md lists the
// fields and who fills them.
#include <nlohmann/json.hpp>

#include "api/export/formats.hpp"
#include "api/rounding.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

constexpr const char* kProtocolVersion = "2.0.0";

std::string node_id(const ExportRobot& robot, std::size_t i) { return robot.id + "-n" + std::to_string(i); }
std::string edge_id(const ExportRobot& robot, std::size_t i) { return robot.id + "-e" + std::to_string(i); }

json node_json(const ExportPlan& plan, const ExportRobot& robot, std::size_t i, bool released) {
  const Waypoint& point = robot.waypoints[i];
  return {{"nodeId", node_id(robot, i)},
          {"sequenceId", 2 * i},
          {"released", released},
          {"nodePosition",
           {{"x", round_metres(point.at.x)},
            {"y", round_metres(point.at.y)},
            {"theta", round_radians(point.heading)},
            {"mapId", plan.frame_id}}},
          {"actions", json::array()}};
}

// Legs are straight runs of cells, so a leg's length is its cell count.
double leg_length_m(const ExportPlan& plan, const Waypoint& from, const Waypoint& to) {
  return (std::abs(to.cell.row - from.cell.row) + std::abs(to.cell.col - from.cell.col)) * plan.frame.cell_m;
}

json edge_json(const ExportPlan& plan, const ExportRobot& robot, std::size_t i, bool released) {
  return {{"edgeId", edge_id(robot, i)},
          {"sequenceId", 2 * i + 1},
          {"released", released},
          {"startNodeId", node_id(robot, i)},
          {"endNodeId", node_id(robot, i + 1)},
          {"length", round_metres(leg_length_m(plan, robot.waypoints[i], robot.waypoints[i + 1]))},
          {"actions", json::array()}};
}

std::string order_id(const ExportPlan& plan, const ExportRobot& robot) {
  return plan.plan_id.empty() ? robot.id : plan.plan_id + ":" + robot.id;
}

struct OrderHeader {
  std::string timestamp;
  std::string manufacturer;
};

// The base is the first `max_nodes` nodes and the edges between them; the
// rest is the horizon, which a fleet manager releases with order updates.
json order_json(const ExportPlan& plan, const ExportRobot& robot, const OrderHeader& header,
                std::optional<int> max_nodes) {
  const std::size_t count = robot.waypoints.size();
  const std::size_t base = max_nodes ? std::min(count, static_cast<std::size_t>(*max_nodes)) : count;
  json nodes = json::array();
  json edges = json::array();
  for (std::size_t i = 0; i < count; ++i) {
    nodes.push_back(node_json(plan, robot, i, i < base));
    if (i + 1 < count) edges.push_back(edge_json(plan, robot, i, i + 1 < base));
  }
  return {{"headerId", 0},
          {"timestamp", header.timestamp},
          {"version", kProtocolVersion},
          {"manufacturer", header.manufacturer},
          {"serialNumber", robot.id},
          {"orderId", order_id(plan, robot)},
          {"orderUpdateId", 0},
          {"nodes", std::move(nodes)},
          {"edges", std::move(edges)}};
}

}  // namespace

Export render_vda5050(const ExportPlan& plan, const ExportQuery& query, bool pretty) {
  // One time for every order of the export: they are sent together.
  const OrderHeader header{iso8601_utc(query.rendered_at.value_or(std::chrono::system_clock::now())),
                           query.manufacturer};
  json orders = json::array();
  for (const ExportRobot& robot : plan.robots)
    orders.push_back(order_json(plan, robot, header, query.max_nodes));
  return {json_body({{"orders", std::move(orders)}}, pretty), "application/json", "json"};
}

}  // namespace gridsweep::api
