#include "api/request/robots.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>

namespace gridsweep::api::request {

namespace {

constexpr std::size_t kMaxIdBytes = 100;

std::optional<std::string> read_robot_id(const json& robot, const std::string& path, Errors& errors) {
  const std::string id_path = child(path, "id");
  const auto it = robot.find("id");
  if (it == robot.end()) {
    errors.add(id_path, "is required: a unique, non-empty name for the robot");
    return std::nullopt;
  }
  if (!it->is_string()) {
    errors.add(id_path, "must be a non-empty string, got " + describe(*it));
    return std::nullopt;
  }
  const auto& id = it->get_ref<const std::string&>();
  if (id.empty()) {
    errors.add(id_path, "must not be empty");
    return std::nullopt;
  }
  if (id.size() > kMaxIdBytes) {
    errors.add(id_path, "is " + std::to_string(id.size()) + " bytes long; an id holds at most " +
                            std::to_string(kMaxIdBytes));
    return std::nullopt;
  }
  return id;
}

struct RowCol {
  long long row = 0;
  long long col = 0;
};

std::optional<RowCol> as_row_col(const json& value) {
  if (!value.is_array() || value.size() != 2) return std::nullopt;
  const auto row = as_integer(value[0]);
  const auto col = as_integer(value[1]);
  if (!row || !col) return std::nullopt;
  return RowCol{*row, *col};
}

std::optional<Cell> read_robot_start(const json& robot, const std::string& path, const Grid* grid,
                                     const std::string& label, Errors& errors) {
  const std::string start_path = child(path, "start");
  const auto it = robot.find("start");
  if (it == robot.end()) {
    errors.add(start_path, "is required: [row, col] of the cell the robot starts on");
    return std::nullopt;
  }
  const auto rc = as_row_col(*it);
  if (!rc) {
    errors.add(start_path, "must be [row, col], two integers, got " + describe(*it));
    return std::nullopt;
  }
  const std::string given = "[" + std::to_string(rc->row) + ", " + std::to_string(rc->col) + "]";
  if (grid == nullptr) {
    if (rc->row >= 0 && rc->col >= 0 && rc->row <= INT_MAX && rc->col <= INT_MAX) {
      return Cell{static_cast<int>(rc->row), static_cast<int>(rc->col)};
    }
    errors.add(start_path, "must be [row, col] of a cell of the map, got " + given);
    return std::nullopt;
  }
  if (rc->row < 0 || rc->col < 0 || rc->row >= grid->rows() || rc->col >= grid->cols()) {
    errors.add(start_path, "must be [row, col] inside the " + std::to_string(grid->rows()) + "x" +
                               std::to_string(grid->cols()) + " map, got " + given);
    return std::nullopt;
  }
  const Cell cell{static_cast<int>(rc->row), static_cast<int>(rc->col)};
  if (!grid->is_free(cell)) {
    errors.add(start_path, label + " starts on an obstacle at " + to_string(cell));
    return std::nullopt;
  }
  return cell;
}

constexpr double kMinSpeed = 0.001;
constexpr double kMaxSpeed = 1000.0;

std::optional<double> read_robot_speed(const json& robot, const std::string& path, Errors& errors) {
  const auto it = robot.find("speed");
  if (it == robot.end()) return 1.0;
  // Bounded, not only positive: a speed of 1e-300 makes every time a plan
  // reports infinite, which JSON cannot carry.
  if (it->is_number() && it->get<double>() >= kMinSpeed && it->get<double>() <= kMaxSpeed)
    return it->get<double>();
  errors.add(child(path, "speed"),
             "must be a number from 0.001 to 1000 (cells per unit time), got " + describe(*it));
  return std::nullopt;
}

constexpr double kMinSpeedMPerS = 0.001;
constexpr double kMaxSpeedMPerS = 100.0;
constexpr double kMaxTurnTimeS = 86'400.0;

// Speed and turn time in world units; nothing is given on cells maps.
std::optional<RobotMotion> read_robot_motion(const json& robot, const std::string& path, Errors& errors) {
  RobotMotion motion;
  bool ok = true;
  if (const json* v = find_field(robot, "speed_m_per_s")) {
    if (v->is_number() && v->get<double>() >= kMinSpeedMPerS && v->get<double>() <= kMaxSpeedMPerS) {
      motion.speed_m_per_s = v->get<double>();
    } else {
      errors.add(child(path, "speed_m_per_s"),
                 "must be a number of metres per second from 0.001 to 100, got " + describe(*v));
      ok = false;
    }
  }
  if (const json* v = find_field(robot, "turn_time_s")) {
    if (v->is_number() && v->get<double>() >= 0.0 && v->get<double>() <= kMaxTurnTimeS) {
      motion.turn_time_s = v->get<double>();
    } else {
      errors.add(
          child(path, "turn_time_s"),
          "must be a number of seconds from 0 to 86400 (the time one turn takes), got " + describe(*v));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return motion;
}

const std::vector<std::string_view> kCellsRobotFields{"id", "start", "speed"};
const std::vector<std::string_view> kWorldRobotFields{"id",    "start",         "position",
                                                      "speed", "speed_m_per_s", "turn_time_s"};

// Fields in metres mean nothing on a map of cells; saying so beats calling
// them unknown.
void check_robot_fields(const json& robot, const std::string& path, bool world, Errors& errors) {
  const auto& known = world ? kWorldRobotFields : kCellsRobotFields;
  for (const auto& [key, value] : robot.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    if (std::find(kWorldRobotFields.begin(), kWorldRobotFields.end(), key) != kWorldRobotFields.end()) {
      errors.add(child(path, key), "is only for maps in world units (map.occupancy or map.image)");
    } else {
      unknown_field(path, key, "a robot", known, errors);
    }
  }
}

std::optional<double> read_coordinate(const json& position, const std::string& parent, const char* axis,
                                      Errors& errors) {
  const std::string path = child(parent, axis);
  const json* value = find_field(position, axis);
  if (value == nullptr) {
    errors.add(path, "is required: metres along the map frame's " + std::string(axis) + " axis");
    return std::nullopt;
  }
  if (value->is_number() && std::abs(value->get<double>()) <= kMaxCoordinate) return value->get<double>();
  errors.add(path, "must be a number of metres within 1e9 of the frame's origin, got " + describe(*value));
  return std::nullopt;
}

std::string blocked_reason(CellVerdict verdict) {
  switch (verdict) {
    case CellVerdict::kFree: return "it is free";
    case CellVerdict::kPastEdge: return "it reaches past the map's edge";
    case CellVerdict::kOccupied: return "a map pixel under it is occupied";
    case CellVerdict::kUnknown: return "a map pixel under it is unknown, and map.unknown_is is \"obstacle\"";
  }
  return "it is blocked";
}

std::string cell_text(double row, double col) {
  return "[" + std::to_string(static_cast<long long>(row)) + ", " +
         std::to_string(static_cast<long long>(col)) + "]";
}

// A position in metres snapped to its coverage cell, which must be free.
std::optional<Cell> read_robot_position(const json& robot, const std::string& path, const ParsedMap& map,
                                        const std::string& label, std::string& shown, Errors& errors) {
  const std::string position_path = child(path, "position");
  const json& position = robot.at("position");
  if (!position.is_object()) {
    errors.add(position_path, "must be {x, y}, in metres in the map frame, got " + describe(position));
    return std::nullopt;
  }
  reject_unknown_fields(position, position_path, "a position", {"x", "y"}, errors);
  const auto x = read_coordinate(position, position_path, "x", errors);
  const auto y = read_coordinate(position, position_path, "y", errors);
  if (!x || !y || !map.frame) return std::nullopt;
  shown = "(" + format_number(*x) + ", " + format_number(*y) + ")";
  const auto cell = cell_at(*map.frame, {*x, *y});
  if (!cell) {
    const UnboundedCell outside = unbounded_cell(*map.frame, {*x, *y});
    errors.add(position_path, label + " at " + shown + " lands on cell " +
                                  cell_text(outside.row, outside.col) + ", outside the map's " +
                                  std::to_string(map.frame->rows) + "x" + std::to_string(map.frame->cols) +
                                  " coverage grid");
    return std::nullopt;
  }
  if (!map.grid->is_free(*cell)) {
    const CellVerdict verdict = cell_verdict(*map.raster, *map.frame, *cell, map.unknown_is_free);
    errors.add(position_path, label + " at " + shown + " lands on coverage cell " + to_string(*cell) +
                                  ", which is blocked: " + blocked_reason(verdict));
    return std::nullopt;
  }
  return cell;
}

// Each robot on its own; ids and starts shared between robots are checked
// by parse_robots. Returns the robot only when every field is valid, and
// the id and start it could read either way.
struct RobotFields {
  std::optional<std::string> id;
  std::optional<Cell> start;
  std::string start_key = "start";  ///< the field the start came from
  std::string position_shown;       ///< "(x, y)" when it came from position
  bool gives_speed = false;
  std::optional<RobotMotion> motion;
  std::optional<Robot> robot;
};

std::optional<Cell> read_robot_place(const json& item, const std::string& path, const ParsedMap& map,
                                     const std::string& label, RobotFields& out, Errors& errors) {
  const bool has_start = item.contains("start");
  const bool has_position = map.world && item.contains("position");
  if (has_start && has_position) {
    errors.add(path, label + " gives both start and position; give one of them");
    return std::nullopt;
  }
  if (has_position) {
    out.start_key = "position";
    return read_robot_position(item, path, map, label, out.position_shown, errors);
  }
  if (!has_start && map.world) {
    errors.add(child(path, "position"),
               "is required: {x, y} in metres, or start [row, col] of a coverage cell");
    return std::nullopt;
  }
  return read_robot_start(item, path, map.grid ? &*map.grid : nullptr, label, errors);
}

RobotFields parse_robot(const json& item, const std::string& path, const ParsedMap& map, Errors& errors) {
  RobotFields out;
  if (!item.is_object()) {
    errors.add(path, "must be an object with id and start, got " + describe(item));
    return out;
  }
  check_robot_fields(item, path, map.world, errors);
  out.id = read_robot_id(item, path, errors);
  out.start = read_robot_place(item, path, map, robot_label(out.id, path), out, errors);
  const auto speed = read_robot_speed(item, path, errors);
  out.gives_speed = item.contains("speed");
  out.motion = map.world ? read_robot_motion(item, path, errors) : RobotMotion{};
  if (out.id && out.start && speed && out.motion) out.robot = Robot{*out.id, *out.start, *speed};
  return out;
}

std::string duplicate_start_message(const RobotFields& fields, const std::string& label,
                                    const std::string& owner_label, std::size_t owner) {
  const std::string where = ", where " + owner_label + " (" + child("/robots", owner) + ") starts too";
  if (fields.start_key == "position") {
    return label + " at " + fields.position_shown + " snaps to cell " + to_string(*fields.start) + where +
           "; starts must be distinct";
  }
  return label + " starts at " + to_string(*fields.start) + where + "; starts must be distinct";
}

// The core plans with relative speeds; a fleet that gives every robot a
// speed in metres per second (and no speed in cells) has given exactly that.
void apply_world_speeds(const std::vector<RobotFields>& fields, std::vector<Robot>& robots) {
  const bool all_in_metres = std::all_of(fields.begin(), fields.end(), [](const RobotFields& f) {
    return !f.gives_speed && f.motion && f.motion->speed_m_per_s;
  });
  if (!all_in_metres) return;
  for (std::size_t i = 0; i < robots.size(); ++i) robots[i].speed = *fields[i].motion->speed_m_per_s;
}

}  // namespace

ParsedRobots parse_robots(const json& list, const ParsedMap& map, const RequestLimits& limits,
                          Errors& errors) {
  if (!list.is_array()) {
    errors.add("/robots", "must be an array of robots, got " + describe(list));
    return {};
  }
  if (list.empty()) {
    errors.add("/robots", "must list at least one robot");
    return {};
  }
  if (list.size() > static_cast<std::size_t>(limits.max_robots)) {
    errors.add("/robots", "lists " + std::to_string(list.size()) + " robots, more than the limit of " +
                              std::to_string(limits.max_robots));
    return {};
  }
  const std::size_t errors_before = errors.count();
  std::map<std::string, std::size_t> id_owner;
  std::map<Cell, std::pair<std::size_t, std::string>> start_owner;
  std::vector<RobotFields> all;
  ParsedRobots out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = child("/robots", i);
    RobotFields fields = parse_robot(list[i], path, map, errors);
    const std::string label = robot_label(fields.id, path);
    if (fields.id && !id_owner.emplace(*fields.id, i).second) {
      errors.add(child(path, "id"), "id " + display_id(*fields.id) + " is already used by " +
                                        child("/robots", id_owner[*fields.id]) + "; ids must be unique");
    }
    if (fields.start) {
      const auto [it, fresh] = start_owner.emplace(*fields.start, std::make_pair(i, label));
      if (!fresh) {
        errors.add(child(path, fields.start_key),
                   duplicate_start_message(fields, label, it->second.second, it->second.first));
      }
    }
    if (fields.robot) out.robots.push_back(std::move(*fields.robot));
    all.push_back(std::move(fields));
  }
  const Grid* grid = map.grid ? &*map.grid : nullptr;
  if (grid != nullptr && static_cast<long long>(list.size()) > grid->free_count()) {
    errors.add("/robots", "lists " + std::to_string(list.size()) + " robots, but the map has only " +
                              std::to_string(grid->free_count()) + " free cells");
  }
  if (errors.count() != errors_before) return {};
  apply_world_speeds(all, out.robots);
  for (const auto& fields : all) out.motion.push_back(*fields.motion);
  return out;
}

}  // namespace gridsweep::api::request
