#include "api/request.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "api/json_pointer.hpp"
#include "api/maps/map_server.hpp"
#include "api/maps/pgm.hpp"
#include "core/world/occupancy.hpp"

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
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + str.
  std::string out = "'";
  out.append(clip_utf8(id, 40)).append(id.size() > 40 ? "...'" : "'");
  return out;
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

std::optional<long long> read_dimension(const json& object, const std::string& parent, const char* name,
                                        std::string_view meaning, Errors& errors) {
  const std::string path = child(parent, name);
  const auto it = object.find(name);
  if (it == object.end()) {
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
  const auto rows = read_dimension(map, "/map", "rows", "the number of rows of cells", errors);
  const auto cols = read_dimension(map, "/map", "cols", "the number of cells in each row", errors);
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

// ---- maps in world units -----------------------------------------------

constexpr double kMinMetres = 0.0001;   // the smallest pixel or coverage cell, 0.1 mm
constexpr double kMaxMetres = 1000.0;   // the largest
constexpr double kMaxCoordinate = 1e9;  // metres from the map frame's origin
constexpr std::size_t kMaxFrameIdBytes = 100;

// A map as the rest of the request sees it. `world` is set for occupancy
// and image maps even when they are invalid, so that robots are read by
// the rules of that kind of map; frame and raster are set once the
// coverage grid is built.
struct ParsedMap {
  std::optional<Grid> grid;
  bool world = false;
  std::optional<MapFrame> frame;
  std::string frame_id = "map";
  std::optional<OccupancyRaster> raster;
  bool unknown_is_free = false;
};

const json* find_field(const json& object, const char* name) {
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

std::optional<double> required_number(const json& object, const std::string& parent, const char* name,
                                      double lo, double hi, std::string_view meaning, Errors& errors) {
  const json* value = find_field(object, name);
  if (value == nullptr) {
    errors.add(child(parent, name), "is required: " + std::string(meaning));
    return std::nullopt;
  }
  return number_in(*value, lo, hi, child(parent, name), errors);
}

std::optional<Pose2D> read_origin(const json& object, const std::string& parent, Errors& errors) {
  const std::string path = child(parent, "origin");
  const json* value = find_field(object, "origin");
  if (value == nullptr) {
    errors.add(path, "is required: [x, y, yaw] of the map's lower-left corner, in metres and radians");
    return std::nullopt;
  }
  const auto in_range = [](const json& v, double limit) {
    return v.is_number() && std::abs(v.get<double>()) <= limit;
  };
  if (value->is_array() && value->size() == 3 && in_range((*value)[0], kMaxCoordinate) &&
      in_range((*value)[1], kMaxCoordinate) && in_range((*value)[2], 2.0 * std::numbers::pi)) {
    return Pose2D{(*value)[0].get<double>(), (*value)[1].get<double>(), (*value)[2].get<double>()};
  }
  errors.add(path,
             "must be [x, y, yaw]: metres within 1e9 of the frame's origin and a yaw from -2pi to 2pi "
             "radians, got " +
                 describe(*value));
  return std::nullopt;
}

struct Thresholds {
  double occupied = 0.65;
  double free = 0.25;
};

// Both thresholds default as map_server's map_saver writes them; a free
// threshold above the occupied one would make the rules contradict.
std::optional<Thresholds> read_thresholds(const json& object, const std::string& parent, Errors& errors) {
  Thresholds out;
  bool ok = true;
  if (const json* v = find_field(object, "occupied_thresh")) {
    const auto x = number_in(*v, 0.0, 1.0, child(parent, "occupied_thresh"), errors);
    ok = x.has_value();
    if (x) out.occupied = *x;
  }
  if (const json* v = find_field(object, "free_thresh")) {
    const auto x = number_in(*v, 0.0, 1.0, child(parent, "free_thresh"), errors);
    ok = x.has_value() && ok;
    if (x) out.free = *x;
  }
  if (ok && out.free > out.occupied) {
    errors.add(child(parent, "free_thresh"), "is " + format_number(out.free) + ", above occupied_thresh (" +
                                                 format_number(out.occupied) +
                                                 "); a pixel cannot be both free and occupied");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<long long> checked_pixel_count(const json& occupancy, const RequestLimits& limits,
                                             Errors& errors) {
  const std::string parent = "/map/occupancy";
  const auto width = read_dimension(occupancy, parent, "width", "the number of pixels in each row", errors);
  const auto height = read_dimension(occupancy, parent, "height", "the number of rows of pixels", errors);
  if (!width || !height) return std::nullopt;
  if (*width > limits.max_map_pixels / *height) {
    errors.add(parent, "is " + std::to_string(*width) + "x" + std::to_string(*height) +
                           " pixels, more than the limit of " + std::to_string(limits.max_map_pixels));
    return std::nullopt;
  }
  return *width * *height;
}

// The OccupancyGrid values, row 0 at the bottom as the raster keeps them.
// Only the first bad value is named: a map holds millions of them.
bool read_occupancy_data(const json& occupancy, long long count, const Thresholds& thresholds,
                         OccupancyRaster& raster, Errors& errors) {
  const std::string path = "/map/occupancy/data";
  const json* data = find_field(occupancy, "data");
  if (data == nullptr) {
    errors.add(path, "is required: width * height values, row 0 at the bottom, -1 unknown, 0 to 100");
    return false;
  }
  if (!data->is_array()) {
    errors.add(path, "must be an array of integers from -1 to 100, got " + describe(*data));
    return false;
  }
  if (static_cast<long long>(data->size()) != count) {
    errors.add(path, "has " + std::to_string(data->size()) + " values, but width * height is " +
                         std::to_string(count));
    return false;
  }
  raster.pixels.reserve(static_cast<std::size_t>(count));
  std::optional<std::size_t> first_bad;
  std::size_t bad_count = 0;
  for (std::size_t i = 0; i < data->size(); ++i) {
    const auto value = as_integer((*data)[i]);
    if (!value || *value < -1 || *value > 100) {
      if (!first_bad) first_bad = i;
      ++bad_count;
      continue;
    }
    raster.pixels.push_back(
        occupancy_value_state(static_cast<int>(*value), thresholds.occupied, thresholds.free));
  }
  if (!first_bad) return true;
  std::string message =
      "must be an integer from -1 (unknown) to 100 (occupied), got " + describe((*data)[*first_bad]);
  if (bad_count > 1) message += "; " + std::to_string(bad_count - 1) + " later values are out of range too";
  errors.add(child(path, *first_bad), message);
  return false;
}

std::optional<OccupancyRaster> parse_occupancy(const json& occupancy, const RequestLimits& limits,
                                               Errors& errors) {
  const std::string parent = "/map/occupancy";
  if (!occupancy.is_object()) {
    errors.add(parent, "must be an object with width, height, resolution, origin and data, got " +
                           describe(occupancy));
    return std::nullopt;
  }
  reject_unknown_fields(occupancy, parent, "map.occupancy",
                        {"width", "height", "resolution", "origin", "data", "occupied_thresh", "free_thresh"},
                        errors);
  const auto count = checked_pixel_count(occupancy, limits, errors);
  const auto resolution = required_number(occupancy, parent, "resolution", kMinMetres, kMaxMetres,
                                          "the side of a pixel in metres", errors);
  const auto origin = read_origin(occupancy, parent, errors);
  const auto thresholds = read_thresholds(occupancy, parent, errors);
  if (!count || !resolution || !origin || !thresholds) return std::nullopt;
  OccupancyRaster raster{static_cast<int>(occupancy["width"].get<long long>()),
                         static_cast<int>(occupancy["height"].get<long long>()),
                         *resolution,
                         *origin,
                         {}};
  if (!read_occupancy_data(occupancy, *count, *thresholds, raster, errors)) return std::nullopt;
  return raster;
}

std::optional<bool> read_negate(const json& image, Errors& errors) {
  const json* value = find_field(image, "negate");
  if (value == nullptr) return false;
  if (value->is_boolean()) return value->get<bool>();
  const auto n = as_integer(*value);
  if (n && (*n == 0 || *n == 1)) return *n == 1;
  errors.add("/map/image/negate", "must be 0, 1, true or false, got " + describe(*value));
  return std::nullopt;
}

std::optional<ImageMode> read_mode(const json& image, Errors& errors) {
  const json* value = find_field(image, "mode");
  if (value == nullptr) return ImageMode::kTrinary;
  if (value->is_string()) {
    const auto& text = value->get_ref<const std::string&>();
    if (text == "trinary") return ImageMode::kTrinary;
    if (text == "scale") return ImageMode::kScale;
    if (text == "raw") return ImageMode::kRaw;
  }
  errors.add("/map/image/mode", "must be \"trinary\", \"scale\" or \"raw\", got " + describe(*value));
  return std::nullopt;
}

std::optional<PgmImage> read_pgm(const json& image, const RequestLimits& limits, Errors& errors) {
  const std::string path = "/map/image/pgm_base64";
  const json* value = find_field(image, "pgm_base64");
  if (value == nullptr) {
    errors.add(path, "is required: the map's PGM file (P5 or P2), base64-encoded");
    return std::nullopt;
  }
  if (!value->is_string()) {
    errors.add(path, "must be a string of base64, got " + describe(*value));
    return std::nullopt;
  }
  auto bytes = decode_base64(value->get_ref<const std::string&>());
  if (const auto* error = std::get_if<DecodeError>(&bytes)) {
    errors.add(path, error->message);
    return std::nullopt;
  }
  auto pgm = decode_pgm(std::get<std::string>(bytes), limits.max_map_pixels);
  if (const auto* error = std::get_if<DecodeError>(&pgm)) {
    errors.add(path, "decodes to an image that " + error->message);
    return std::nullopt;
  }
  return std::move(std::get<PgmImage>(pgm));
}

std::optional<OccupancyRaster> parse_image(const json& image, const RequestLimits& limits, Errors& errors) {
  const std::string parent = "/map/image";
  if (!image.is_object()) {
    errors.add(parent, "must be an object with pgm_base64, resolution and origin, got " + describe(image));
    return std::nullopt;
  }
  reject_unknown_fields(
      image, parent, "map.image",
      {"pgm_base64", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}, errors);
  const auto resolution = required_number(image, parent, "resolution", kMinMetres, kMaxMetres,
                                          "the side of a pixel in metres", errors);
  const auto origin = read_origin(image, parent, errors);
  const auto thresholds = read_thresholds(image, parent, errors);
  const auto negate = read_negate(image, errors);
  const auto mode = read_mode(image, errors);
  const auto pgm = read_pgm(image, limits, errors);
  if (!resolution || !origin || !thresholds || !negate || !mode || !pgm) return std::nullopt;
  return raster_from_image(*pgm, *resolution, *origin,
                           ImageThresholds{*negate, thresholds->occupied, thresholds->free, *mode});
}

std::optional<bool> read_unknown_is_free(const json& map, Errors& errors) {
  const json* value = find_field(map, "unknown_is");
  if (value == nullptr) return false;
  if (value->is_string()) {
    const auto& text = value->get_ref<const std::string&>();
    if (text == "obstacle") return false;
    if (text == "free") return true;
  }
  errors.add("/map/unknown_is", "must be \"obstacle\" or \"free\", got " + describe(*value));
  return std::nullopt;
}

// Names end up in exports (ROS frame_id, VDA 5050 mapId) and file names:
// a short, plain alphabet keeps them safe in every format.
bool is_frame_id_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
         ch == '-' || ch == '.' || ch == '/' || ch == ':';
}

std::optional<std::string> read_frame_id(const json& map, Errors& errors) {
  const json* value = find_field(map, "frame_id");
  if (value == nullptr) return std::string("map");
  if (value->is_string()) {
    const auto& text = value->get_ref<const std::string&>();
    if (!text.empty() && text.size() <= kMaxFrameIdBytes &&
        std::all_of(text.begin(), text.end(), is_frame_id_char))
      return text;
  }
  errors.add("/map/frame_id", "must be 1 to " + std::to_string(kMaxFrameIdBytes) +
                                  " letters, digits or _ - . / :, got " + describe(*value));
  return std::nullopt;
}

std::optional<double> read_coverage_cell(const json& map, const OccupancyRaster* raster, Errors& errors) {
  const json* value = find_field(map, "coverage_cell_m");
  if (value == nullptr) {
    if (raster == nullptr) return std::nullopt;
    return raster->resolution;
  }
  return number_in(*value, kMinMetres, kMaxMetres, "/map/coverage_cell_m", errors);
}

// A whole count held in a double, which can be far beyond any integer type.
std::string count_text(double count) {
  return count < 1e15 ? std::to_string(static_cast<long long>(count)) : "more than 10^15";
}

ParsedMap parse_world_map(const json& map, const RequestLimits& limits, Errors& errors) {
  ParsedMap out;
  out.world = true;
  reject_unknown_fields(map, "/map", "map",
                        {"occupancy", "image", "coverage_cell_m", "unknown_is", "frame_id"}, errors);
  const auto frame_id = read_frame_id(map, errors);
  const auto unknown_is_free = read_unknown_is_free(map, errors);
  std::optional<OccupancyRaster> raster = map.contains("occupancy")
                                              ? parse_occupancy(map["occupancy"], limits, errors)
                                              : parse_image(map["image"], limits, errors);
  const auto cell_m = read_coverage_cell(map, raster ? &*raster : nullptr, errors);
  if (frame_id) out.frame_id = *frame_id;
  if (!raster || !cell_m || !unknown_is_free || !frame_id) return out;
  const CoverageSize size = coverage_size(*raster, *cell_m);
  if (size.rows < 1 || size.cols < 1) {
    errors.add("/map/coverage_cell_m", "makes a coverage grid of " + count_text(size.rows) + "x" +
                                           count_text(size.cols) +
                                           " cells: the whole map spans less than a millionth of one "
                                           "cell; use a smaller coverage_cell_m");
    return out;
  }
  if (size.rows * size.cols > static_cast<double>(limits.max_cells)) {
    errors.add("/map/coverage_cell_m", "makes a coverage grid of " + count_text(size.rows) + "x" +
                                           count_text(size.cols) + " cells, more than the limit of " +
                                           std::to_string(limits.max_cells) + "; use larger cells");
    return out;
  }
  CoverageMap coverage = resample(*raster, *cell_m, *unknown_is_free);
  out.grid = std::move(coverage.grid);
  out.frame = coverage.frame;
  out.raster = std::move(raster);
  out.unknown_is_free = *unknown_is_free;
  return out;
}

// The one place that decides which form of map a request uses.
ParsedMap parse_map(const json& map, const RequestLimits& limits, Errors& errors) {
  ParsedMap out;
  if (!map.is_object()) {
    errors.add("/map", "must be an object with rows, cols and cells, got " + describe(map));
    return out;
  }
  std::vector<std::string> forms;
  for (const char* form : {"cells", "occupancy", "image"}) {
    if (map.contains(form)) forms.emplace_back(form);
  }
  if (forms.size() > 1) {
    errors.add("/map", "gives " + join(forms) + "; a map is one of cells, occupancy or image");
    out.world = true;
    return out;
  }
  if (map.contains("cells")) {
    out.grid = parse_cells_map(map, limits, errors);
    return out;
  }
  if (!forms.empty()) return parse_world_map(map, limits, errors);
  errors.add("/map/cells", "is required: one string per row, '.' for a free cell and '#' for an obstacle");
  return out;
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

struct ParsedRobots {
  std::vector<Robot> robots;
  std::vector<RobotMotion> motion;
};

// The robots in request order; empty when any of them is invalid.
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

// ---- the whole request ---------------------------------------------------

void check_reachability(const Problem& problem, bool world, Errors& errors) {
  const std::vector<int> unreachable = problem.unreachable_cells();
  if (unreachable.empty()) return;
  std::vector<std::string> examples;
  for (std::size_t i = 0; i < std::min(unreachable.size(), kUnreachableExamples); ++i) {
    examples.push_back(to_string(problem.grid().cell(unreachable[i])));
  }
  const bool one = unreachable.size() == 1;
  // A map in metres cannot be edited cell by cell in the request.
  const std::string remedy =
      world ? (one ? "; give it a robot" : "; give them a robot")
            : (one ? "; give it a robot, block it with '#'" : "; give them a robot, block them with '#'");
  errors.add("/map", std::to_string(unreachable.size()) + (one ? " free cell cannot" : " free cells cannot") +
                         " be reached from any robot start" + (one ? ": " : ", e.g. ") + join(examples) +
                         remedy + ", or set options.unreachable to \"ignore\"");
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

  ParsedMap map;
  if (const auto it = body.find("map"); it != body.end()) {
    map = parse_map(*it, limits, errors);
  } else {
    errors.add("/map", "is required: the grid to cover, as rows, cols and cells");
  }
  ParsedRobots robots;
  if (const auto it = body.find("robots"); it != body.end()) {
    robots = parse_robots(*it, map, limits, errors);
  } else {
    errors.add("/robots", "is required: the robots, each with an id and a start [row, col]");
  }
  const auto options_it = body.find("options");
  const ParsedOptions options =
      parse_options(options_it == body.end() ? nullptr : &*options_it, limits, errors);

  if (!map.grid || robots.robots.empty()) return invalid_request(errors);
  Problem problem(std::move(*map.grid), std::move(robots.robots));
  if (options.unreachable_valid && options.plan.unreachable == UnreachablePolicy::kReject) {
    check_reachability(problem, map.world, errors);
  }
  if (!errors.empty()) return invalid_request(errors);
  return PlanRequest{std::move(problem),      options.plan,
                     options.timeout_ms,      map.frame,
                     std::move(map.frame_id), std::move(robots.motion)};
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
