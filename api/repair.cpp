#include "api/repair.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "api/request/fields.hpp"
#include "api/request/zones.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;
using request::describe;
using request::display_id;
using request::Errors;
using request::find_field;

/// A robot of the stored plan: its id, its path, and its request entry.
struct PlannedRobot {
  std::string id;
  std::vector<Cell> path;
  const json* entry = nullptr;  ///< the robot as the stored request gives it
};

/// What the repair body says of one robot of the plan.
struct Progress {
  int index = 0;     ///< in the repair body's robots
  int progress = 1;  ///< cells of its path swept
  bool failed = false;
};

struct Joining {
  int index = 0;  ///< in the repair body's robots
  json entry;
};

ProblemDetails invalid(Errors& errors) { return request::invalid(errors, "repair"); }

ProblemDetails unreadable_plan(const std::string& what) {
  return make_problem(ErrorCode::kInternal, "the stored plan cannot be read back (" + what + ")");
}

std::optional<std::vector<PlannedRobot>> planned_robots(const json& request, const json& response) {
  const json* robots = find_field(response, "robots");
  const json* given = find_field(request, "robots");
  if (robots == nullptr || given == nullptr || !robots->is_array() || !given->is_array() ||
      robots->size() != given->size())
    return std::nullopt;
  std::vector<PlannedRobot> out;
  for (std::size_t r = 0; r < robots->size(); ++r) {
    PlannedRobot robot;
    robot.id = (*robots)[r].at("id").get<std::string>();
    for (const json& cell : (*robots)[r].at("path"))
      robot.path.push_back({cell.at(0).get<int>(), cell.at(1).get<int>()});
    robot.entry = &(*given)[r];
    if (robot.path.empty()) return std::nullopt;
    out.push_back(std::move(robot));
  }
  return out;
}

std::optional<Progress> read_progress(const json& item, const std::string& path, const PlannedRobot& robot,
                                      int index, Errors& errors) {
  request::reject_unknown_fields(item, path, "a robot of the plan", {"id", "progress", "status"}, errors);
  Progress out;
  out.index = index;
  const long long length = static_cast<long long>(robot.path.size());
  if (const json* p = find_field(item, "progress")) {
    const auto value = request::as_integer(*p);
    if (!value || *value < 1 || *value > length) {
      errors.add(child(path, "progress"), "must be an integer from 1 (still at its start) to " +
                                              std::to_string(length) + " (the length of the path of robot " +
                                              display_id(robot.id) + "), got " + describe(*p));
      return std::nullopt;
    }
    out.progress = static_cast<int>(*value);
  } else {
    errors.add(child(path, "progress"), "is required: how many cells of its path robot " +
                                            display_id(robot.id) + " has swept (1 = still at its start)");
    return std::nullopt;
  }
  if (const json* s = find_field(item, "status")) {
    if (s->is_string() &&
        (s->get_ref<const std::string&>() == "failed" || s->get_ref<const std::string&>() == "active")) {
      out.failed = s->get_ref<const std::string&>() == "failed";
    } else {
      errors.add(child(path, "status"), "must be \"active\" or \"failed\", got " + describe(*s));
      return std::nullopt;
    }
  }
  return out;
}

/// The repair's robots: progress for each robot of the plan, by plan
/// index, and the robots that join.
struct RepairRobots {
  std::vector<std::optional<Progress>> progress;
  std::vector<Joining> joining;
};

RepairRobots read_robots(const json& list, const std::vector<PlannedRobot>& planned, Errors& errors) {
  RepairRobots out;
  out.progress.resize(planned.size());
  if (!list.is_array()) {
    errors.add("/robots",
               "must be an array: every robot of the plan with its progress, and robots that join");
    return out;
  }
  std::map<std::string, std::size_t> plan_index;
  for (std::size_t r = 0; r < planned.size(); ++r) plan_index[planned[r].id] = r;
  std::map<std::string, std::size_t> seen;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = child("/robots", k);
    const json& item = list[k];
    const json* id = item.is_object() ? find_field(item, "id") : nullptr;
    if (id == nullptr || !id->is_string() || id->get_ref<const std::string&>().empty()) {
      errors.add(item.is_object() ? child(path, "id") : path,
                 "must be an object with a non-empty string id, got " + describe(id == nullptr ? item : *id));
      continue;
    }
    const std::string& name = id->get_ref<const std::string&>();
    if (const auto [it, fresh] = seen.emplace(name, k); !fresh) {
      errors.add(child(path, "id"), "repeats robot " + display_id(name) + " of /robots/" +
                                        std::to_string(it->second) + "; each robot appears once");
      continue;
    }
    if (const auto it = plan_index.find(name); it != plan_index.end()) {
      out.progress[it->second] = read_progress(item, path, planned[it->second], static_cast<int>(k), errors);
      if (!out.progress[it->second]) out.progress[it->second] = Progress{static_cast<int>(k), 1, false};
    } else if (item.contains("start") || item.contains("position")) {
      out.joining.push_back({static_cast<int>(k), item});
    } else {
      std::vector<std::string> ids;
      ids.reserve(planned.size());
      for (const PlannedRobot& robot : planned) ids.push_back(display_id(robot.id));
      errors.add(child(path, "id"), "names robot " + display_id(name) + ", which is not in the plan (" +
                                        request::join(ids) + "); a robot that joins gives its start");
    }
  }
  for (std::size_t r = 0; r < planned.size(); ++r) {
    if (!seen.contains(planned[r].id)) {
      errors.add("/robots", "leaves out robot " + display_id(planned[r].id) +
                                " of the plan; every robot of the plan appears once with its progress");
    }
  }
  return out;
}

/// The swept cells as skip rectangles: runs along each row, a run merged
/// with the one below it when they span the same columns.
json swept_zones(const Grid& grid, const std::vector<bool>& swept) {
  struct Run {
    int row0, row1, col0, col1;
  };
  std::vector<Run> done;
  std::map<std::pair<int, int>, Run> open;  // by (col0, col1): runs that reached the previous row
  for (int r = 0; r < grid.rows(); ++r) {
    std::map<std::pair<int, int>, Run> next;
    for (int c = 0; c < grid.cols();) {
      if (!swept[static_cast<std::size_t>(grid.index({r, c}))]) {
        ++c;
        continue;
      }
      int end = c;
      while (end + 1 < grid.cols() && swept[static_cast<std::size_t>(grid.index({r, end + 1}))]) ++end;
      const auto key = std::make_pair(c, end);
      if (const auto it = open.find(key); it != open.end()) {
        next[key] = {it->second.row0, r, c, end};
        open.erase(it);
      } else {
        next[key] = {r, r, c, end};
      }
      c = end + 1;
    }
    for (const auto& [key, run] : open) done.push_back(run);
    open = std::move(next);
  }
  for (const auto& [key, run] : open) done.push_back(run);
  json zones = json::array();
  for (const Run& run : done) {
    zones.push_back(
        {{"kind", "skip"},
         {"cells", json::array({json::array({run.row0, run.col0}), json::array({run.row1, run.col1})})}});
  }
  return zones;
}

/// Where each robot and zone of the remainder came from in the repair
/// body, so that the remainder's errors point into the repair.
struct Origins {
  std::vector<int> robot;  ///< remainder robot -> /robots index of the repair
  std::size_t first_new_zone = 0;
  std::size_t new_zones = 0;
};

std::string translated(const std::string& path, const Origins& origins) {
  const auto index_after =
      [&](std::string_view prefix) -> std::optional<std::pair<std::size_t, std::size_t>> {
    if (path.rfind(prefix, 0) != 0) return std::nullopt;
    std::size_t end = prefix.size();
    while (end < path.size() && path[end] != '/') ++end;
    try {
      return std::make_pair(
          static_cast<std::size_t>(std::stoul(path.substr(prefix.size(), end - prefix.size()))), end);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  };
  if (const auto robot = index_after("/robots/"); robot && robot->first < origins.robot.size()) {
    return "/robots/" + std::to_string(origins.robot[robot->first]) + path.substr(robot->second);
  }
  if (const auto zone = index_after("/map/zones/");
      zone && zone->first >= origins.first_new_zone &&
      zone->first < origins.first_new_zone + origins.new_zones) {
    return "/zones/" + std::to_string(zone->first - origins.first_new_zone) + path.substr(zone->second);
  }
  if (path == "/map") return "";
  return path;
}

json merged_options(const json& original, const json* repair) {
  json options = original.is_object() ? original : json::object();
  if (repair != nullptr && repair->is_object()) {
    for (auto it = repair->begin(); it != repair->end(); ++it) options[it.key()] = it.value();
  } else if (repair != nullptr) {
    return *repair;  // not an object: the remainder's parser says so
  }
  return options;
}

class Builder {
 public:
  Builder(const json& request, const json& response, const json& repair, const RequestLimits& limits)
      : request_(request), response_(response), repair_(repair), limits_(limits) {}

  RepairResult run() {
    if (!repair_.is_object()) {
      errors_.add("", "must be a JSON object with robots, and optionally zones and options, got " +
                          describe(repair_));
      return invalid(errors_);
    }
    request::reject_unknown_fields(repair_, "", "a repair", {"robots", "zones", "options"}, errors_);
    auto original = parse_plan_request(request_, limits_);
    if (std::holds_alternative<ProblemDetails>(original))
      return unreadable_plan("its request is no longer valid");
    const PlanRequest& plan = std::get<PlanRequest>(original);
    const auto planned = planned_robots(request_, response_);
    if (!planned) return unreadable_plan("its robots");
    const json* robots = find_field(repair_, "robots");
    if (robots == nullptr) {
      errors_.add("/robots", "is required: every robot of the plan with its progress, and robots that join");
      return invalid(errors_);
    }
    const RepairRobots given = read_robots(*robots, *planned, errors_);
    if (!errors_.empty()) return invalid(errors_);
    return remainder(plan, *planned, given);
  }

 private:
  RepairResult remainder(const PlanRequest& plan, const std::vector<PlannedRobot>& planned,
                         const RepairRobots& given) {
    const Grid& grid = plan.problem.grid();
    std::vector<bool> swept(static_cast<std::size_t>(grid.size()), false);
    std::vector<Robot> carrying;
    std::vector<Cell> current;
    Origins origins;
    json robots = json::array();
    for (std::size_t r = 0; r < planned.size(); ++r) {
      const Progress& p = *given.progress[r];
      for (int s = 0; s < p.progress; ++s) {
        const Cell cell = planned[r].path[static_cast<std::size_t>(s)];
        if (!grid.contains(cell)) return unreadable_plan("a path leaves the map");
        swept[static_cast<std::size_t>(grid.index(cell))] = true;
      }
      if (p.failed) continue;
      const Cell at = planned[r].path[static_cast<std::size_t>(p.progress - 1)];
      json entry = *planned[r].entry;
      entry.erase("position");
      entry["start"] = json::array({at.row, at.col});
      robots.push_back(std::move(entry));
      carrying.push_back({planned[r].id, at});
      current.push_back(at);
      origins.robot.push_back(p.index);
    }
    std::vector<request::Zone> zones;
    json zone_list = json::array();
    if (const json* z = find_field(repair_, "zones")) {
      zones = request::parse_zones(*z, "/zones", grid, plan.frame, errors_);
      request::check_zones_clear(zones, grid, carrying, current, "current cell", errors_);
      if (z->is_array()) zone_list = *z;
    }
    for (const Joining& join : given.joining) {
      robots.push_back(join.entry);
      origins.robot.push_back(join.index);
    }
    if (robots.empty()) {
      const int left = cells_left(plan.problem, swept, zones);
      errors_.add("/robots",
                  left > 0 ? "leaves no robot to sweep the " + std::to_string(left) +
                                 " cells left: every robot failed and none joins"
                           : "leaves no robot: every robot failed and none joins (nothing is left to sweep)");
    }
    if (!errors_.empty()) return invalid(errors_);

    json body = request_;
    json& map = body["map"];
    json all_zones = map.contains("zones") ? map["zones"] : json::array();
    origins.first_new_zone = all_zones.size();
    origins.new_zones = zone_list.size();
    for (const json& zone : zone_list) all_zones.push_back(zone);
    for (const json& zone : swept_zones(grid, swept)) all_zones.push_back(zone);
    map["zones"] = std::move(all_zones);
    body["robots"] = std::move(robots);
    const json original_options = request_.contains("options") ? request_.at("options") : json::object();
    body["options"] = merged_options(original_options, find_field(repair_, "options"));
    auto parsed = parse_plan_request(body, limits_);
    if (auto* problem = std::get_if<ProblemDetails>(&parsed)) {
      for (FieldError& error : problem->errors) error.path = translated(error.path, origins);
      return std::move(*problem);
    }
    return RepairRequest{std::move(std::get<PlanRequest>(parsed)), body.dump()};
  }

  static int cells_left(const Problem& problem, const std::vector<bool>& swept,
                        const std::vector<request::Zone>& zones) {
    std::vector<bool> gone = swept;
    for (const request::Zone& zone : zones) {
      for (const int cell : zone.cells) gone[static_cast<std::size_t>(cell)] = true;
    }
    int left = 0;
    for (int i = 0; i < problem.grid().size(); ++i)
      left += problem.to_cover(i) && !gone[static_cast<std::size_t>(i)] ? 1 : 0;
    return left;
  }

  const json& request_;
  const json& response_;
  const json& repair_;
  const RequestLimits& limits_;
  Errors errors_;
};

}  // namespace

RepairResult build_repair(const json& original_request, const json& original_response, const json& repair,
                          const RequestLimits& limits) {
  try {
    return Builder(original_request, original_response, repair, limits).run();
  } catch (const json::exception& e) {
    return unreadable_plan(e.what());
  }
}

RepairResult build_repair(const json& original_request, const json& original_response,
                          std::string_view repair, const RequestLimits& limits) {
  auto document = parse_json_body(repair, limits);
  if (auto* problem = std::get_if<ProblemDetails>(&document)) return std::move(*problem);
  return build_repair(original_request, original_response, std::get<json>(document), limits);
}

void add_repair_figures(const Problem& remainder, const json& original_response,
                        const std::optional<std::string>& original_id, json& response) {
  const Grid& grid = remainder.grid();
  std::vector<std::string> old_ids;
  for (const json& robot : original_response.at("robots"))
    old_ids.push_back(robot.at("id").get<std::string>());
  std::set<std::string> carrying;
  for (const Robot& robot : remainder.robots()) carrying.insert(robot.id);
  const json& before = original_response.at("assignment");
  const json& after = response.at("assignment");
  int reassigned = 0;
  for (int i = 0; i < grid.size(); ++i) {
    if (!remainder.to_cover(i)) continue;
    const Cell cell = grid.cell(i);
    const int old_owner =
        before.at(static_cast<std::size_t>(cell.row)).at(static_cast<std::size_t>(cell.col)).get<int>();
    const int new_owner =
        after.at(static_cast<std::size_t>(cell.row)).at(static_cast<std::size_t>(cell.col)).get<int>();
    if (old_owner < 0 || static_cast<std::size_t>(old_owner) >= old_ids.size()) continue;
    const std::string& was = old_ids[static_cast<std::size_t>(old_owner)];
    if (!carrying.contains(was)) continue;
    if (new_owner < 0 || remainder.robots()[static_cast<std::size_t>(new_owner)].id != was) ++reassigned;
  }
  response["metrics"]["reassigned_cells"] = reassigned;
  if (original_id) response["repair_of"] = *original_id;
}

}  // namespace gridsweep::api
