#include "api/request.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "api/json_pointer.hpp"

namespace gridsweep::api {

namespace {

using nlohmann::json;

// A hostile body can hold millions of faults; past this many the list says
// how many more there were instead of growing with the input.
constexpr std::size_t kMaxErrors = 100;
constexpr std::size_t kMaxIdBytes = 100;
constexpr std::size_t kUnreachableExamples = 5;
constexpr long long kMaxSupplementalPaths = 64;
constexpr long long kMaxRefineIterations = 10'000'000;
constexpr double kMaxTurnCost = 1000.0;
constexpr long long kMaxDarpIterations = 1'000'000;

class Errors {
 public:
  void add(std::string path, std::string message) {
    if (list_.size() < kMaxErrors) {
      list_.push_back({std::move(path), std::move(message)});
    } else {
      ++dropped_;
    }
  }
  std::size_t count() const { return list_.size() + dropped_; }
  bool empty() const { return count() == 0; }

  std::vector<FieldError> take() {
    if (dropped_ > 0) list_.push_back({"", "and " + std::to_string(dropped_) + " more errors not listed"});
    return std::move(list_);
  }

 private:
  std::vector<FieldError> list_;
  std::size_t dropped_ = 0;
};

// ---- how values appear in messages -----------------------------------

// Text that nlohmann parsed is valid UTF-8, but a document built in code
// need not be; a message must never throw while it is being written.
std::string safe_dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string quote_clipped(std::string_view text) {
  return safe_dump(json(std::string(clip_utf8(text, 40)))) + (text.size() > 40 ? "..." : "");
}

// Names a value the way a person would, without echoing large parts of the
// client's document back.
std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return value.dump();
    case json::value_t::string: return "the string " + quote_clipped(value.get_ref<const std::string&>());
    case json::value_t::array:
      return value.empty() ? "an empty array" : "an array of " + std::to_string(value.size()) + " items";
    case json::value_t::object: return "an object";
    case json::value_t::binary:
    case json::value_t::discarded: return "a value of another kind";
  }
  return "a value of another kind";
}

std::string display_id(const std::string& id) {
  return "'" + std::string(clip_utf8(id, 40)) + (id.size() > 40 ? "...'" : "'");
}

std::string robot_label(const std::optional<std::string>& id, const std::string& path) {
  return id ? "robot " + display_id(*id) : "the robot at " + path;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
    out += parts[i];
  }
  return out;
}

// ---- reading scalars ---------------------------------------------------

// An integer only when the JSON holds one: 8.0 and "8" are not integers.
std::optional<long long> as_integer(const json& value) {
  if (value.is_number_unsigned()) {
    const auto u = value.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(LLONG_MAX)) return std::nullopt;
    return static_cast<long long>(u);
  }
  if (value.is_number_integer()) return value.get<long long>();
  return std::nullopt;
}

std::optional<long long> integer_in(const json& value, long long lo, long long hi, const std::string& path,
                                    std::string_view unit, Errors& errors) {
  const auto n = as_integer(value);
  if (n && *n >= lo && *n <= hi) return n;
  errors.add(path, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                       std::string(unit) + ", got " + describe(value));
  return std::nullopt;
}

std::string format_number(double x) { return json(x).dump(); }

std::optional<double> number_in(const json& value, double lo, double hi, const std::string& path,
                                Errors& errors) {
  if (value.is_number()) {
    const auto x = value.get<double>();
    if (x >= lo && x <= hi) return x;
  }
  errors.add(path, "must be a number from " + format_number(lo) + " to " + format_number(hi) + ", got " +
                       describe(value));
  return std::nullopt;
}

std::optional<bool> boolean(const json& value, const std::string& path, Errors& errors) {
  if (value.is_boolean()) return value.get<bool>();
  errors.add(path, "must be true or false, got " + describe(value));
  return std::nullopt;
}

// ---- unknown fields ----------------------------------------------------

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Key names over this length are not echoed into paths or messages.
constexpr std::size_t kMaxEchoedKey = 64;

void unknown_field(const std::string& parent, const std::string& key, std::string_view what,
                   const std::vector<std::string_view>& known, Errors& errors) {
  if (key.size() > kMaxEchoedKey) {
    errors.add(parent, "has a field with a " + std::to_string(key.size()) +
                           "-byte name, which is not a field of " + std::string(what));
    return;
  }
  std::string_view closest;
  std::size_t best = 3;  // suggest only names within two edits
  for (std::string_view name : known) {
    const std::size_t d = edit_distance(key, name);
    if (d < best) {
      best = d;
      closest = name;
    }
  }
  std::string message = "is not a field of " + std::string(what);
  if (!closest.empty()) {
    message += "; did you mean \"" + std::string(closest) + "\"?";
  } else {
    std::vector<std::string> names(known.begin(), known.end());
    message += ", which has " + join(names);
  }
  errors.add(child(parent, key), message);
}

void reject_unknown_fields(const json& object, const std::string& path, std::string_view what,
                           const std::vector<std::string_view>& known, Errors& errors) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end())
      unknown_field(path, key, what, known, errors);
  }
}

// A table of fields read one small function each, for objects whose fields
// do not depend on one another (options, options.darp).
template <typename Target>
struct FieldReader {
  std::string_view name;
  void (*read)(const json& value, const std::string& path, const RequestLimits& limits, Target& out,
               Errors& errors);
};

template <typename Target, std::size_t N>
void read_fields(const json& object, const std::string& path, std::string_view what,
                 const std::array<FieldReader<Target>, N>& readers, const RequestLimits& limits, Target& out,
                 Errors& errors) {
  std::vector<std::string_view> known;
  known.reserve(N);
  for (const auto& reader : readers) known.push_back(reader.name);
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    const auto* reader =
        std::find_if(readers.begin(), readers.end(), [&](const auto& r) { return r.name == key; });
    if (reader == readers.end()) {
      unknown_field(path, key, what, known, errors);
    } else {
      reader->read(*it, child(path, key), limits, out, errors);
    }
  }
}

// ---- options -----------------------------------------------------------

struct ParsedOptions {
  PlanOptions plan;
  int timeout_ms = 0;
  bool unreachable_valid = true;
};

void read_partitioner(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                      Errors& errors) {
  for (auto kind : {PartitionerKind::kRpep, PartitionerKind::kDarp, PartitionerKind::kVoronoi}) {
    if (v.is_string() && v.get_ref<const std::string&>() == to_string(kind)) {
      out.plan.partitioner = kind;
      return;
    }
  }
  errors.add(path, "must be \"rpep\", \"darp\" or \"voronoi\", got " + describe(v));
}

void read_k1(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
             Errors& errors) {
  if (auto k = number_in(v, 0.0, 1.0, path, errors)) out.plan.k1 = *k;
}

void read_k2(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
             Errors& errors) {
  if (auto k = number_in(v, 0.0, 1.0, path, errors)) out.plan.k2 = *k;
}

void read_supplemental_paths(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                             Errors& errors) {
  if (auto n = integer_in(v, 1, kMaxSupplementalPaths, path, "", errors))
    out.plan.supplemental_paths = static_cast<int>(*n);
}

void read_seed(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
               Errors& errors) {
  if (v.is_number_unsigned()) {
    out.plan.seed = v.get<std::uint64_t>();
    return;
  }
  errors.add(path, "must be a non-negative integer, got " + describe(v));
}

void read_timeout_ms(const json& v, const std::string& path, const RequestLimits& limits, ParsedOptions& out,
                     Errors& errors) {
  if (auto n = integer_in(v, 1, limits.max_timeout_ms, path, " (milliseconds)", errors))
    out.timeout_ms = static_cast<int>(*n);
}

void read_unreachable(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                      Errors& errors) {
  for (auto policy : {UnreachablePolicy::kReject, UnreachablePolicy::kIgnore}) {
    if (v.is_string() && v.get_ref<const std::string&>() == to_string(policy)) {
      out.plan.unreachable = policy;
      return;
    }
  }
  out.unreachable_valid = false;
  errors.add(path, "must be \"reject\" or \"ignore\", got " + describe(v));
}

void read_refine(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                 Errors& errors) {
  if (auto b = boolean(v, path, errors)) out.plan.refine = *b;
}

void read_time_limit_ms(const json& v, const std::string& path, const RequestLimits& limits,
                        ParsedOptions& out, Errors& errors) {
  if (auto n = integer_in(v, 0, limits.max_timeout_ms, path, " (milliseconds; 0 for the planner's default)",
                          errors)) {
    out.plan.time_limit_ms = static_cast<int>(*n);
  }
}

void read_refine_iterations(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                            Errors& errors) {
  if (auto n = integer_in(v, 0, kMaxRefineIterations, path, " (0 for as many as time allows)", errors)) {
    out.plan.refine_iterations = static_cast<int>(*n);
  }
}

void read_turn_cost(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                    Errors& errors) {
  if (auto c = number_in(v, 0.0, kMaxTurnCost, path, errors)) out.plan.turn_cost = *c;
}

void read_max_iter(const json& v, const std::string& path, const RequestLimits&, DarpParams& out,
                   Errors& errors) {
  if (auto n = integer_in(v, 1, kMaxDarpIterations, path, "", errors)) out.max_iter = static_cast<int>(*n);
}

void read_cc_variation(const json& v, const std::string& path, const RequestLimits&, DarpParams& out,
                       Errors& errors) {
  if (auto x = number_in(v, 0.0, 1.0, path, errors)) out.cc_variation = *x;
}

void read_random_level(const json& v, const std::string& path, const RequestLimits&, DarpParams& out,
                       Errors& errors) {
  if (auto x = number_in(v, 0.0, 1.0, path, errors)) out.random_level = *x;
}

constexpr std::array<FieldReader<DarpParams>, 3> kDarpFields{{
    {"max_iter", read_max_iter},
    {"cc_variation", read_cc_variation},
    {"random_level", read_random_level},
}};

void read_darp(const json& v, const std::string& path, const RequestLimits& limits, ParsedOptions& out,
               Errors& errors) {
  if (!v.is_object()) {
    errors.add(path, "must be an object with max_iter, cc_variation and random_level, got " + describe(v));
    return;
  }
  read_fields(v, path, "options.darp", kDarpFields, limits, out.plan.darp, errors);
}

constexpr std::array<FieldReader<ParsedOptions>, 12> kOptionFields{{
    {"partitioner", read_partitioner},
    {"k1", read_k1},
    {"k2", read_k2},
    {"supplemental_paths", read_supplemental_paths},
    {"seed", read_seed},
    {"timeout_ms", read_timeout_ms},
    {"unreachable", read_unreachable},
    {"refine", read_refine},
    {"time_limit_ms", read_time_limit_ms},
    {"refine_iterations", read_refine_iterations},
    {"turn_cost", read_turn_cost},
    {"darp", read_darp},
}};

ParsedOptions parse_options(const json* options, const RequestLimits& limits, Errors& errors) {
  ParsedOptions out;
  out.timeout_ms = std::clamp(limits.default_timeout_ms, 1, std::max(1, limits.max_timeout_ms));
  if (options == nullptr) return out;
  if (!options->is_object()) {
    errors.add("/options", "must be an object, got " + describe(*options));
    return out;
  }
  read_fields(*options, "/options", "options", kOptionFields, limits, out, errors);
  return out;
}

// ---- map ---------------------------------------------------------------

std::optional<long long> read_dimension(const json& map, const char* name, std::string_view meaning,
                                        Errors& errors) {
  const std::string path = child("/map", name);
  const auto it = map.find(name);
  if (it == map.end()) {
    errors.add(path, "is required: " + std::string(meaning));
    return std::nullopt;
  }
  const auto n = as_integer(*it);
  if (n && *n >= 1) return n;
  errors.add(path, "must be a positive integer, got " + describe(*it));
  return std::nullopt;
}

// The length of the UTF-8 sequence a byte begins, so that a bad character
// is quoted whole.
std::size_t utf8_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  return 4;
}

// Checks one row of `cells`; true when it holds only '.' and '#' and has
// the expected length (when that is known).
bool check_row(const json& row, const std::string& path, std::optional<long long> cols, Errors& errors) {
  if (!row.is_string()) {
    errors.add(path, "must be a string of '.' (free) and '#' (obstacle), got " + describe(row));
    return false;
  }
  const auto& text = row.get_ref<const std::string&>();
  const auto bad = text.find_first_not_of(".#");
  if (bad != std::string::npos) {
    const auto length = std::min(utf8_length(static_cast<unsigned char>(text[bad])), text.size() - bad);
    // Every byte before `bad` is '.' or '#', so its byte offset is its column.
    errors.add(path, "has " + safe_dump(json(text.substr(bad, length))) + " at column " +
                         std::to_string(bad) + "; a row holds only '.' (free) and '#' (obstacle)");
    return false;
  }
  if (cols && static_cast<long long>(text.size()) != *cols) {
    errors.add(path,
               "has " + std::to_string(text.size()) + " cells, but /map/cols is " + std::to_string(*cols));
    return false;
  }
  return true;
}

std::optional<Grid> parse_cells_map(const json& map, const RequestLimits& limits, Errors& errors) {
  reject_unknown_fields(map, "/map", "map", {"rows", "cols", "cells"}, errors);
  const auto rows = read_dimension(map, "rows", "the number of rows of cells", errors);
  const auto cols = read_dimension(map, "cols", "the number of cells in each row", errors);
  if (rows && cols &&
      (*rows > limits.max_cells || *cols > limits.max_cells || *rows * *cols > limits.max_cells)) {
    errors.add("/map", "has " + std::to_string(*rows) + "x" + std::to_string(*cols) +
                           " cells, more than the limit of " + std::to_string(limits.max_cells));
    return std::nullopt;
  }
  const json& cells = map.at("cells");
  if (!cells.is_array()) {
    errors.add("/map/cells", "must be an array of strings, one per row, got " + describe(cells));
    return std::nullopt;
  }
  bool ok = rows && cols;
  if (rows && static_cast<long long>(cells.size()) != *rows) {
    errors.add("/map/cells",
               "has " + std::to_string(cells.size()) + " rows, but /map/rows is " + std::to_string(*rows));
    ok = false;
  }
  for (std::size_t r = 0; r < cells.size(); ++r) {
    ok = check_row(cells[r], child("/map/cells", r), cols, errors) && ok;
  }
  if (!ok) return std::nullopt;
  std::vector<bool> blocked;
  blocked.reserve(static_cast<std::size_t>(*rows * *cols));
  for (const json& row : cells) {
    for (char ch : row.get_ref<const std::string&>()) blocked.push_back(ch == '#');
  }
  return Grid(static_cast<int>(*rows), static_cast<int>(*cols), std::move(blocked));
}

// The one place that decides which form of map a request uses.
std::optional<Grid> parse_map(const json& map, const RequestLimits& limits, Errors& errors) {
  if (!map.is_object()) {
    errors.add("/map", "must be an object with rows, cols and cells, got " + describe(map));
    return std::nullopt;
  }
  if (map.contains("cells")) return parse_cells_map(map, limits, errors);
  errors.add("/map/cells", "is required: one string per row, '.' for a free cell and '#' for an obstacle");
  return std::nullopt;
}

// ---- robots ------------------------------------------------------------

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

std::optional<double> read_robot_speed(const json& robot, const std::string& path, Errors& errors) {
  const auto it = robot.find("speed");
  if (it == robot.end()) return 1.0;
  if (it->is_number() && it->get<double>() > 0.0) return it->get<double>();
  errors.add(child(path, "speed"),
             "must be a number greater than 0 (cells per unit time), got " + describe(*it));
  return std::nullopt;
}

// Each robot on its own; ids and starts shared between robots are checked
// by parse_robots. Returns the robot only when every field is valid, and
// the id and start it could read either way.
struct RobotFields {
  std::optional<std::string> id;
  std::optional<Cell> start;
  std::optional<Robot> robot;
};

RobotFields parse_robot(const json& item, const std::string& path, const Grid* grid, Errors& errors) {
  RobotFields out;
  if (!item.is_object()) {
    errors.add(path, "must be an object with id and start, got " + describe(item));
    return out;
  }
  reject_unknown_fields(item, path, "a robot", {"id", "start", "speed"}, errors);
  out.id = read_robot_id(item, path, errors);
  out.start = read_robot_start(item, path, grid, robot_label(out.id, path), errors);
  const auto speed = read_robot_speed(item, path, errors);
  if (out.id && out.start && speed) out.robot = Robot{*out.id, *out.start, *speed};
  return out;
}

// The robots in request order; empty when any of them is invalid.
std::vector<Robot> parse_robots(const json& list, const Grid* grid, const RequestLimits& limits,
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
  std::vector<Robot> robots;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = child("/robots", i);
    RobotFields fields = parse_robot(list[i], path, grid, errors);
    const std::string label = robot_label(fields.id, path);
    if (fields.id && !id_owner.emplace(*fields.id, i).second) {
      errors.add(child(path, "id"), "id " + display_id(*fields.id) + " is already used by " +
                                        child("/robots", id_owner[*fields.id]) + "; ids must be unique");
    }
    if (fields.start) {
      const auto [it, fresh] = start_owner.emplace(*fields.start, std::make_pair(i, label));
      if (!fresh) {
        errors.add(child(path, "start"), label + " starts at " + to_string(*fields.start) + ", where " +
                                             it->second.second + " (" + child("/robots", it->second.first) +
                                             ") starts too; starts must be distinct");
      }
    }
    if (fields.robot) robots.push_back(std::move(*fields.robot));
  }
  if (grid != nullptr && static_cast<long long>(list.size()) > grid->free_count()) {
    errors.add("/robots", "lists " + std::to_string(list.size()) + " robots, but the map has only " +
                              std::to_string(grid->free_count()) + " free cells");
  }
  if (errors.count() != errors_before) return {};
  return robots;
}

// ---- the whole request ---------------------------------------------------

void check_reachability(const Problem& problem, Errors& errors) {
  const std::vector<int> unreachable = problem.unreachable_cells();
  if (unreachable.empty()) return;
  std::vector<std::string> examples;
  for (std::size_t i = 0; i < std::min(unreachable.size(), kUnreachableExamples); ++i) {
    examples.push_back(to_string(problem.grid().cell(unreachable[i])));
  }
  const bool one = unreachable.size() == 1;
  errors.add("/map", std::to_string(unreachable.size()) + (one ? " free cell cannot" : " free cells cannot") +
                         " be reached from any robot start" + (one ? ": " : ", e.g. ") + join(examples) +
                         (one ? "; give it a robot, block it" : "; give them a robot, block them") +
                         " with '#', or set options.unreachable to \"ignore\"");
}

ProblemDetails invalid_request(Errors& errors) {
  const std::size_t count = errors.count();
  std::vector<FieldError> list = errors.take();
  std::string detail = count == 1
                           ? "The request has 1 error: " +
                                 (list.front().path.empty() ? std::string("the body") : list.front().path) +
                                 " " + list.front().message + "."
                           : "The request has " + std::to_string(count) + " errors, listed in errors.";
  return make_problem(ErrorCode::kInvalidRequest, std::move(detail), std::move(list));
}

}  // namespace

ParseResult parse_plan_request(const json& body, const RequestLimits& limits) {
  Errors errors;
  if (!body.is_object()) {
    errors.add("", "must be a JSON object with map, robots and options, got " + describe(body));
    return invalid_request(errors);
  }
  reject_unknown_fields(body, "", "a plan request", {"map", "robots", "options"}, errors);

  std::optional<Grid> grid;
  if (const auto it = body.find("map"); it != body.end()) {
    grid = parse_map(*it, limits, errors);
  } else {
    errors.add("/map", "is required: the grid to cover, as rows, cols and cells");
  }
  std::vector<Robot> robots;
  if (const auto it = body.find("robots"); it != body.end()) {
    robots = parse_robots(*it, grid ? &*grid : nullptr, limits, errors);
  } else {
    errors.add("/robots", "is required: the robots, each with an id and a start [row, col]");
  }
  const auto options_it = body.find("options");
  const ParsedOptions options =
      parse_options(options_it == body.end() ? nullptr : &*options_it, limits, errors);

  if (!grid || robots.empty()) return invalid_request(errors);
  Problem problem(std::move(*grid), std::move(robots));
  if (options.unreachable_valid && options.plan.unreachable == UnreachablePolicy::kReject) {
    check_reachability(problem, errors);
  }
  if (!errors.empty()) return invalid_request(errors);
  std::vector<RobotMotion> motion(static_cast<std::size_t>(problem.robot_count()));
  return PlanRequest{std::move(problem), options.plan, options.timeout_ms,
                     std::nullopt,       "map",        std::move(motion)};
}

namespace {

struct TooDeep {};

// The byte offset nlohmann reports is one-based and may point one past the
// end; people read lines and columns.
std::string position_text(std::string_view body, std::size_t byte) {
  const std::size_t offset = std::min(byte == 0 ? 0 : byte - 1, body.size());
  const auto line = 1 + std::count(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  const auto last_newline = body.rfind('\n', offset == 0 ? std::string_view::npos : offset - 1);
  const auto column =
      offset - (last_newline == std::string_view::npos || offset == 0 ? 0 : last_newline + 1) + 1;
  return "byte " + std::to_string(byte) + " (line " + std::to_string(line) + ", column " +
         std::to_string(column) + ")";
}

// nlohmann's own wording for what it expected, without the "last read"
// token, which can be a long stretch of the client's document.
std::string syntax_reason(const json::parse_error& error) {
  std::string_view what = error.what();
  const auto start = what.find(": syntax error");
  if (start == std::string_view::npos) return "syntax error";
  what.remove_prefix(start + 2);
  what = what.substr(0, what.find("; last read"));
  return std::string(what.substr(0, 160));
}

ProblemDetails malformed(std::string message) {
  std::string detail = "The request body is not valid JSON: " + message + ".";
  return make_problem(ErrorCode::kMalformedJson, std::move(detail), {{"", std::move(message)}});
}

}  // namespace

ParseResult parse_plan_request(std::string_view body, const RequestLimits& limits) {
  // nlohmann builds the document as it parses; the callback refuses a
  // container that would nest deeper than the limit before it is opened,
  // so hostile nesting costs nothing.
  const int max_depth = limits.max_depth;
  const auto refuse_deep = [max_depth](int depth, json::parse_event_t event, json&) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= max_depth) {
      throw TooDeep{};
    }
    return true;
  };
  json document;
  try {
    document = json::parse(body.begin(), body.end(), refuse_deep);
  } catch (const TooDeep&) {
    return malformed("it nests deeper than the limit of " + std::to_string(max_depth) + " levels");
  } catch (const json::parse_error& error) {
    if (body.find_first_not_of(" \t\r\n") == std::string_view::npos) return malformed("the body is empty");
    return malformed(syntax_reason(error) + " at " + position_text(body, error.byte));
  } catch (const json::exception&) {
    return malformed("it holds a number too large to represent");
  }
  return parse_plan_request(document, limits);
}

}  // namespace gridsweep::api
