#include "api/export/export.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <ctime>
#include <limits>

#include <nlohmann/json.hpp>

#include "api/export/formats.hpp"
#include "api/json_text.hpp"

namespace gridsweep::api {

namespace {

struct FormatName {
  ExportFormat format;
  std::string_view name;
};

constexpr std::array kFormats{
    FormatName{ExportFormat::kVda5050, "vda5050"}, FormatName{ExportFormat::kNavPath, "nav_path"},
    FormatName{ExportFormat::kGeoJson, "geojson"}, FormatName{ExportFormat::kCsv, "csv"}};

constexpr std::string_view kFormatList = "vda5050, nav_path, geojson, csv";

ProblemDetails query_problem(std::string path, std::string message) {
  return make_problem(ErrorCode::kBadRequest, "the export query is invalid",
                      {{std::move(path), std::move(message)}});
}

std::optional<int> positive_int(const std::string& text) {
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < 1) return std::nullopt;
  return value;
}

// The name is an MQTT topic level of the order's route
// (uagv/v2/<manufacturer>/<serialNumber>/order), so it may not hold the
// level separator or the wildcards, nor control characters.
std::optional<std::string> manufacturer_fault(const std::string& name) {
  constexpr std::size_t kMaxLength = 100;
  if (name.empty()) return "must not be empty (leave it out for the default, an empty manufacturer)";
  if (name.size() > kMaxLength) return "must be at most " + std::to_string(kMaxLength) + " bytes";
  for (const char c : name) {
    if (c == '/' || c == '+' || c == '#') return "must not hold '/', '+' or '#' (MQTT topic characters)";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return std::string("must not hold control characters");
  }
  return std::nullopt;
}

}  // namespace

std::string iso8601_utc(std::chrono::system_clock::time_point time) {
  const auto since_epoch = std::chrono::duration_cast<std::chrono::milliseconds>(time.time_since_epoch());
  const auto seconds = std::chrono::floor<std::chrono::seconds>(since_epoch);
  const std::time_t whole = seconds.count();
  std::tm utc{};
  gmtime_r(&whole, &utc);
  std::array<char, 32> text{};
  const std::size_t length = std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%S", &utc);
  std::array<char, 8> millis{};
  std::snprintf(millis.data(), millis.size(), ".%03dZ", static_cast<int>((since_epoch - seconds).count()));
  return std::string(text.data(), length) + millis.data();
}

std::string_view to_string(ExportFormat format) {
  for (const FormatName& entry : kFormats) {
    if (entry.format == format) return entry.name;
  }
  return "vda5050";
}

std::optional<ExportFormat> export_format_from(std::string_view name) {
  for (const FormatName& entry : kFormats) {
    if (entry.name == name) return entry.format;
  }
  return std::nullopt;
}

std::variant<ExportQuery, ProblemDetails> parse_export_query(const std::optional<std::string>& format,
                                                             const std::optional<std::string>& max_nodes,
                                                             const std::optional<std::string>& manufacturer) {
  if (!format) return query_problem("/query/format", "is required: one of " + std::string(kFormatList));
  const auto parsed = export_format_from(*format);
  if (!parsed) {
    return query_problem("/query/format", "must be one of " + std::string(kFormatList) + ", got '" +
                                              echo_ascii(*format) + "'");
  }
  ExportQuery query;
  query.format = *parsed;
  if (manufacturer) {
    if (auto fault = manufacturer_fault(*manufacturer)) return query_problem("/query/manufacturer", *fault);
    query.manufacturer = *manufacturer;
  }
  if (!max_nodes) return query;
  // Checked for every format, used by vda5050 only: a download form keeps
  // its field filled while the format changes.
  query.max_nodes = positive_int(*max_nodes);
  if (!query.max_nodes) {
    return query_problem("/query/max_nodes", "must be an integer in [1, " +
                                                 std::to_string(std::numeric_limits<int>::max()) +
                                                 "], got '" + echo_ascii(*max_nodes) + "'");
  }
  return query;
}

std::variant<Export, ProblemDetails> render_export(const nlohmann::json& response, const ExportQuery& query,
                                                   bool pretty) {
  auto read = read_plan_document(response);
  if (auto* problem = std::get_if<ProblemDetails>(&read)) return std::move(*problem);
  const ExportPlan& plan = std::get<ExportPlan>(read);
  switch (query.format) {
    case ExportFormat::kVda5050: return render_vda5050(plan, query, pretty);
    case ExportFormat::kNavPath: return render_nav_path(plan, pretty);
    case ExportFormat::kGeoJson: return render_geojson(plan, pretty);
    case ExportFormat::kCsv: return render_csv(plan);
  }
  return render_csv(plan);
}

}  // namespace gridsweep::api
