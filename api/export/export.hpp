#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json_fwd.hpp>

#include "api/error.hpp"

namespace gridsweep::api {

/// The fleet formats a stored plan renders to (docs/exports.md).
enum class ExportFormat { kVda5050, kNavPath, kGeoJson, kCsv };

std::string_view to_string(ExportFormat format);
std::optional<ExportFormat> export_format_from(std::string_view name);

/// What a client asked for: `?format=...&max_nodes=N&manufacturer=NAME`,
/// and when the export is rendered.
struct ExportQuery {
  // A constructor, not an aggregate: callers name the format and max_nodes
  // and leave the rest to its defaults.
  explicit(false)
      ExportQuery(ExportFormat chosen = ExportFormat::kVda5050, std::optional<int> base_nodes = std::nullopt)
      : format(chosen), max_nodes(base_nodes) {}

  ExportFormat format = ExportFormat::kVda5050;
  std::optional<int> max_nodes;  ///< nodes in each order's base; other formats ignore it
  std::string manufacturer;      ///< VDA 5050 `manufacturer`; empty unless the client names one
  /// The VDA 5050 header `timestamp`; nullopt is the system clock's now.
  /// Fixed only where bytes must repeat (goldens, SOURCE_DATE_EPOCH).
  std::optional<std::chrono::system_clock::time_point> rendered_at;
};

/// Checks the query parameters as they came (absent = nullopt). A fault is
/// kBadRequest with a FieldError at "/query/format", "/query/max_nodes" or
/// "/query/manufacturer".
std::variant<ExportQuery, ProblemDetails> parse_export_query(
    const std::optional<std::string>& format, const std::optional<std::string>& max_nodes,
    const std::optional<std::string>& manufacturer = std::nullopt);

/// ISO 8601 UTC to the millisecond, as VDA 5050 headers carry it:
/// "2026-12-22T08:30:00.000Z".
std::string iso8601_utc(std::chrono::system_clock::time_point time);

/// A rendered export: the bytes, their media type, and the file extension a
/// download should carry.
struct Export {
  std::string body;
  std::string content_type;
  std::string extension;
};

/// Renders a plan response document (what plan_to_json gives, stored or
/// not) to the format; reads nothing but the document. A document without
/// `map_frame` (a `cells` map) is rendered in the unit frame: 1 m cells,
/// origin [0, 0, 0], frame_id "map". A document that is not a plan response
/// gives kInvalidRequest with a FieldError pointing into it. `pretty`
/// indents JSON formats as the CLI's --pretty does.
std::variant<Export, ProblemDetails> render_export(const nlohmann::json& response, const ExportQuery& query,
                                                   bool pretty = false);

}  // namespace gridsweep::api
