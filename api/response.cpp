#include "api/response.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <nlohmann/json.hpp>

#include "api/rounding.hpp"
#include "core/world/waypoints.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

double ratio4(double value) { return rounded(value, 1e4); }
double ms3(double value) { return rounded(value, 1e3); }

json cell_json(Cell cell) { return json::array({cell.row, cell.col}); }

json path_json(const CoveragePath& path) {
  json cells = json::array();
  for (const Cell& cell : path.cells) cells.push_back(cell_json(cell));
  return cells;
}

json waypoints_json(const MapFrame& frame, const CoveragePath& path) {
  json points = json::array();
  for (const Cell& cell : turning_points(path.cells)) {
    const Point2D centre = cell_centre(frame, cell);
    points.push_back(json::array({round_metres(centre.x), round_metres(centre.y)}));
  }
  return points;
}

// Distance between the centres of the first and last cell along the path.
double path_length_m(const MapFrame& frame, int length) { return std::max(length - 1, 0) * frame.cell_m; }

/// A response's robots carry their paths; a summary's only their figures.
enum class RobotDetail { kWithPaths, kFiguresOnly };

void add_world_figures(const PlanRequest& request, const Plan& plan, std::size_t r, RobotDetail detail,
                       json& robot) {
  const MapFrame& frame = *request.frame;
  const RobotFigures& figures = plan.robots.at(r);
  const double length_m = path_length_m(frame, figures.length);
  if (detail == RobotDetail::kWithPaths) robot["waypoints"] = waypoints_json(frame, plan.paths.at(r));
  robot["path_length_m"] = round_metres(length_m);
  if (r < request.motion.size() && request.motion[r].speed_m_per_s) {
    const RobotMotion& motion = request.motion[r];
    robot["estimated_duration_s"] =
        round_seconds(length_m / *motion.speed_m_per_s + figures.turns * motion.turn_time_s);
  }
}

json robots_json(const PlanRequest& request, const Plan& plan, RobotDetail detail) {
  const Problem& problem = request.problem;
  json robots = json::array();
  for (std::size_t r = 0; r < problem.robots().size(); ++r) {
    const Robot& robot = problem.robots()[r];
    const RobotFigures& figures = plan.robots.at(r);
    json entry = {{"id", robot.id},
                  {"start", cell_json(robot.start)},
                  {"area_cells", figures.area_cells},
                  {"length", figures.length},
                  {"turns", figures.turns}};
    if (detail == RobotDetail::kWithPaths) entry["path"] = path_json(plan.paths.at(r));
    if (request.frame) add_world_figures(request, plan, r, detail, entry);
    robots.push_back(std::move(entry));
  }
  return robots;
}

json map_frame_json(const PlanRequest& request) {
  const MapFrame& frame = *request.frame;
  json out = {{"frame_id", request.frame_id},
              {"coverage_cell_m", frame.cell_m},
              {"origin", json::array({frame.origin.x, frame.origin.y, frame.origin.yaw})},
              {"rows", frame.rows},
              {"cols", frame.cols}};
  // Echoed so that the exports, which read the stored document alone, can
  // write WGS 84.
  if (const auto& geo = request.georeference) {
    out["georeference"] = {
        {"latitude", geo->latitude_deg}, {"longitude", geo->longitude_deg}, {"heading", geo->heading_deg}};
  }
  return out;
}

void add_world_metrics(const MapFrame& frame, const Metrics& m, json& metrics) {
  metrics["makespan_m"] = round_metres(path_length_m(frame, m.llp));
  metrics["lower_bound_m"] = round_metres(path_length_m(frame, m.lower_bound));
  metrics["area_m2"] = round_metres(m.free_cells * frame.cell_m * frame.cell_m);
}

// assignment[r][c]: the robot's index in request order, -1 for obstacles
// and for free cells left out as unreachable.
json assignment_json(const Grid& grid, const Partition& partition) {
  json rows = json::array();
  for (int r = 0; r < grid.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < grid.cols(); ++c) {
      const int owner = partition.owner_of(grid.index({r, c}));
      row.push_back(owner < 0 ? -1 : owner);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

bool any_speed_other_than_one(const Problem& problem) {
  return std::any_of(problem.robots().begin(), problem.robots().end(),
                     [](const Robot& robot) { return robot.speed != 1.0; });
}

std::string_view refine_stop_name(RefineStop stop) {
  switch (stop) {
    case RefineStop::kConverged: return "converged";
    case RefineStop::kIterationBudget: return "iteration_budget";
    case RefineStop::kTimeLimit: return "time_limit";
    case RefineStop::kDeadline: return "deadline";
  }
  return "converged";  // unreachable: the switch names every stop
}

json metrics_json(const PlanRequest& request, const Plan& plan) {
  const Problem& problem = request.problem;
  const Metrics& m = plan.metrics;
  const Timings& t = plan.timings;
  json metrics = {{"free_cells", m.free_cells},
                  {"robots", m.robots},
                  {"llp", m.llp},
                  {"tpt", m.tpt},
                  {"lower_bound", m.lower_bound},
                  {"llp_ratio", ratio4(m.llp_ratio)},
                  {"total_length", m.total_length},
                  {"unreachable_cells", m.unreachable_cells},
                  {"partition_ms", ms3(t.partition_ms)},
                  {"path_ms", ms3(t.path_ms)},
                  {"refine_ms", ms3(t.refine_ms)},
                  {"total_ms", ms3(t.total_ms)}};
  if (plan.options.turn_cost > 0.0) metrics["makespan_cost"] = ratio4(m.makespan_cost);
  if (any_speed_other_than_one(problem)) metrics["makespan_time"] = ratio4(m.makespan_time);
  if (request.frame) add_world_metrics(*request.frame, m, metrics);
  // Absent when the plan was not refined, as the other optional figures.
  if (m.refine_stopped_by) {
    metrics["refine_stopped_by"] = refine_stop_name(*m.refine_stopped_by);
    metrics["refine_iterations_run"] = m.refine_iterations_run;
    metrics["first_partition"] =
        m.compact_first ? std::string("compact") : to_string(plan.options.partitioner);
  }
  return metrics;
}

/// The path planner that made the plan: "istc" for spanning trees (as
/// every plan said before lanes existed, so their answers are unchanged),
/// "lanes" for lanes.
std::string_view path_planner_name(Pattern pattern) { return pattern == Pattern::kLanes ? "lanes" : "istc"; }

json algorithm_json(const Plan& plan) {
  const PlanOptions& options = plan.options;
  json algorithm = {{"partitioner", to_string(options.partitioner)},
                    {"path_planner", path_planner_name(plan.pattern)},
                    {"k1", options.k1},
                    {"k2", options.k2},
                    {"supplemental_paths", options.supplemental_paths},
                    {"seed", options.seed},
                    {"unreachable", to_string(options.unreachable)},
                    {"refine", options.refine},
                    {"refine_iterations", options.refine_iterations},
                    {"time_limit_ms", options.time_limit_ms},
                    {"turn_cost", options.turn_cost}};
  if (options.partitioner == PartitionerKind::kDarp) {
    algorithm["darp"] = {{"max_iter", options.darp.max_iter},
                         {"cc_variation", options.darp.cc_variation},
                         {"random_level", options.darp.random_level}};
  }
  // Echoed only when asked for, as the default leaves answers as they were.
  if (options.pattern != Pattern::kAuto) algorithm["pattern"] = to_string(options.pattern);
  return algorithm;
}

}  // namespace

nlohmann::json plan_to_json(const PlanRequest& request, const Plan& plan) {
  json response = {{"robots", robots_json(request, plan, RobotDetail::kWithPaths)},
                   {"assignment", assignment_json(request.problem.grid(), plan.partition)},
                   {"metrics", metrics_json(request, plan)},
                   {"algorithm", algorithm_json(plan)}};
  if (request.frame) response["map_frame"] = map_frame_json(request);
  return response;
}

nlohmann::json plan_summary(const PlanRequest& request, const Plan& plan) {
  return {{"robots", robots_json(request, plan, RobotDetail::kFiguresOnly)},
          {"metrics", metrics_json(request, plan)},
          {"algorithm", algorithm_json(plan)}};
}

}  // namespace gridsweep::api
