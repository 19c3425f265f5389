#include <algorithm>
#include <cmath>
#include <numbers>

#include "api/maps/map_server.hpp"
#include "api/maps/pgm.hpp"
#include "api/request/map.hpp"

namespace gridsweep::api::request {

namespace {

constexpr double kMinMetres = 0.0001;  // the smallest pixel or coverage cell, 0.1 mm
constexpr double kMaxMetres = 1000.0;  // the largest
constexpr std::size_t kMaxFrameIdBytes = 100;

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

// One angle of map.georeference; `fallback` stands in when it is left out,
// and nullopt (with an error) when it is wrong or required and missing.
std::optional<double> read_degrees(const json& object, const char* name, double lo, double hi,
                                   std::optional<double> fallback, Errors& errors) {
  const std::string path = std::string("/map/georeference/") + name;
  const json* value = find_field(object, name);
  if (value != nullptr) return number_in(*value, lo, hi, path, errors);
  if (!fallback) errors.add(path, "is required, in degrees");
  return fallback;
}

// map.georeference: the map frame's origin on the Earth. Latitudes stop at
// 85 degrees because the local tangent plane the exports use grows too
// coarse nearer the poles.
std::optional<Georeference> read_georeference(const json& map, Errors& errors) {
  const json* value = find_field(map, "georeference");
  if (value == nullptr) return std::nullopt;
  if (!value->is_object()) {
    errors.add("/map/georeference",
               "must be an object {latitude, longitude, heading} in degrees, got " + describe(*value));
    return std::nullopt;
  }
  reject_unknown_fields(*value, "/map/georeference", "map.georeference", {"latitude", "longitude", "heading"},
                        errors);
  const auto latitude = read_degrees(*value, "latitude", -85.0, 85.0, std::nullopt, errors);
  const auto longitude = read_degrees(*value, "longitude", -180.0, 180.0, std::nullopt, errors);
  const auto heading = read_degrees(*value, "heading", -360.0, 360.0, Georeference{}.heading_deg, errors);
  if (!latitude || !longitude || !heading) return std::nullopt;
  return Georeference{*latitude, *longitude, *heading};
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

}  // namespace

ParsedMap parse_world_map(const json& map, const RequestLimits& limits, Errors& errors) {
  ParsedMap out;
  out.world = true;
  reject_unknown_fields(
      map, "/map", "map",
      {"occupancy", "image", "coverage_cell_m", "unknown_is", "frame_id", "zones", "georeference"}, errors);
  const auto frame_id = read_frame_id(map, errors);
  out.georeference = read_georeference(map, errors);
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

}  // namespace gridsweep::api::request
