#include "server/cli_plan.hpp"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/export/export.hpp"
#include "api/json_text.hpp"
#include "api/run_request.hpp"

namespace gridsweep::server {

namespace {

constexpr std::string_view kUsage =
    "usage: gridsweep plan FILE|- [--pretty] [--format FORMAT] [--max-nodes N]\n"
    "                      [--manufacturer NAME] [--threads N]\n"
    "\n"
    "Plans the request in FILE (- reads standard input) and prints the response\n"
    "JSON on standard output; --pretty indents it (a path one cell a line).\n"
    "\n"
    "--format json        the response (the default)\n"
    "--format vda5050     VDA 5050 2.0 orders, one a robot (docs/exports.md)\n"
    "--format nav_path    nav_msgs/Path poses, one path a robot\n"
    "--format geojson     paths and sub-areas as GeoJSON: WGS 84 with a\n"
    "                     map.georeference, else map-frame metres\n"
    "--format csv         robot,seq,x,y: one row a waypoint\n"
    "--max-nodes N        vda5050 only: release the first N nodes of each order\n"
    "                     (the base) and send the rest as its horizon\n"
    "--manufacturer NAME  vda5050 only: the orders' manufacturer (default empty)\n"
    "--threads N          threads the refinement may use (1 to 64), in place of\n"
    "                     options.threads; the plan is the same whatever N\n"
    "\n"
    "exit status:\n"
    "  0  planned; the response is on standard output\n"
    "  1  internal error: a problem document (status 500) on standard error\n"
    "  2  bad input: usage, an unreadable FILE, or a malformed or invalid\n"
    "     request (a problem document, status 400 or 422, on standard error)\n"
    "  3  the plan missed options.timeout_ms: a problem document (status 504)\n"
    "\n"
    "environment:\n"
    "  SOURCE_DATE_EPOCH  seconds since 1970: the vda5050 timestamp, in place of\n"
    "                     the clock's now, for exports that repeat byte for byte\n";

struct PlanArgs {
  std::string file;
  bool pretty = false;
  std::optional<api::ExportQuery> export_query;  ///< unset for --format json
  std::optional<int> threads;                    ///< --threads, over options.threads
};

constexpr std::string_view kFormats = "json, vda5050, nav_path, geojson, csv";

bool usage_error(std::ostream& err, const std::string& message) {
  err << "gridsweep plan: " << message << "\n" << kUsage;
  return false;
}

struct ExportFlags {
  std::optional<std::string> format;
  std::optional<std::string> max_nodes;
  std::optional<std::string> manufacturer;
};

// SOURCE_DATE_EPOCH (the reproducible-builds convention): whole seconds
// since 1970, for exports whose bytes must repeat; a malformed value is an
// error rather than a silent fall back to the clock.
bool read_source_date_epoch(api::ExportQuery& query, std::ostream& err) {
  const char* value = std::getenv("SOURCE_DATE_EPOCH");
  if (value == nullptr) return true;
  const std::string_view text(value);
  long long seconds = -1;
  const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), seconds);
  if (text.empty() || error != std::errc() || stop != text.data() + text.size() || seconds < 0) {
    return usage_error(err,
                       "SOURCE_DATE_EPOCH must be whole seconds since 1970, got '" + std::string(text) + "'");
  }
  query.rendered_at = std::chrono::system_clock::time_point(std::chrono::seconds(seconds));
  return true;
}

// --format, --max-nodes and --manufacturer together; the export query's own
// checks give the messages, named by flag instead of query parameter.
bool read_export_flags(const ExportFlags& flags, PlanArgs& out, std::ostream& err) {
  const auto& format = flags.format;
  if (format && *format != "json" && !api::export_format_from(*format)) {
    return usage_error(err, "--format must be one of " + std::string(kFormats) + ", got '" + *format + "'");
  }
  if (flags.max_nodes && format != "vda5050")
    return usage_error(err, "--max-nodes applies to --format vda5050 only");
  if (flags.manufacturer && format != "vda5050")
    return usage_error(err, "--manufacturer applies to --format vda5050 only");
  if (!format || *format == "json") return true;
  auto query = api::parse_export_query(format, flags.max_nodes, flags.manufacturer);
  if (const auto* problem = std::get_if<api::ProblemDetails>(&query)) {
    const api::FieldError fault = problem->errors.empty() ? api::FieldError{} : problem->errors.front();
    const std::string flag = fault.path == "/query/manufacturer" ? "--manufacturer " : "--max-nodes ";
    return usage_error(err, flag + (problem->errors.empty() ? problem->detail : fault.message));
  }
  out.export_query = std::get<api::ExportQuery>(query);
  return read_source_date_epoch(*out.export_query, err);
}

// --threads N: an integer from 1 to kMaxThreads.
bool read_threads_flag(const std::string& value, PlanArgs& out, std::ostream& err) {
  int n = 0;
  const char* end = value.data() + value.size();
  const auto [stop, error] = std::from_chars(value.data(), end, n);
  if (error != std::errc() || stop != end || n < 1 || n > kMaxThreads) {
    return usage_error(
        err, "--threads must be an integer in [1, " + std::to_string(kMaxThreads) + "], got '" + value + "'");
  }
  out.threads = n;
  return true;
}

std::optional<PlanArgs> parse_args(const std::vector<std::string>& args, std::ostream& err) {
  PlanArgs out;
  bool have_file = false;
  ExportFlags flags;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--pretty") {
      out.pretty = true;
    } else if (arg == "--format" || arg == "--max-nodes" || arg == "--manufacturer" || arg == "--threads") {
      if (i + 1 == args.size()) {
        usage_error(err, arg + " needs a value");
        return std::nullopt;
      }
      const std::string& value = args[++i];
      if (arg == "--threads") {
        if (!read_threads_flag(value, out, err)) return std::nullopt;
      } else {
        (arg == "--format"      ? flags.format
         : arg == "--max-nodes" ? flags.max_nodes
                                : flags.manufacturer) = value;
      }
    } else if (arg != "-" && arg.starts_with("-")) {
      err << "gridsweep plan: unknown option " << arg << "\n" << kUsage;
      return std::nullopt;
    } else if (have_file) {
      err << "gridsweep plan: one FILE only\n" << kUsage;
      return std::nullopt;
    } else {
      out.file = arg;
      have_file = true;
    }
  }
  if (!have_file) {
    err << "gridsweep plan: FILE is required (- for standard input)\n" << kUsage;
    return std::nullopt;
  }
  if (!read_export_flags(flags, out, err)) return std::nullopt;
  return out;
}

std::optional<std::string> read_all(std::istream& stream) {
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad()) return std::nullopt;
  return std::move(text).str();
}

std::optional<std::string> read_input(const std::string& file, std::istream& in, std::ostream& err) {
  if (file == "-") {
    auto text = read_all(in);
    if (!text) err << "gridsweep plan: cannot read standard input\n";
    return text;
  }
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    err << "gridsweep plan: cannot open " << file << ": " << std::strerror(errno) << "\n";
    return std::nullopt;
  }
  auto text = read_all(stream);
  if (!text) err << "gridsweep plan: cannot read " << file << "\n";
  return text;
}

std::string as_text(const nlohmann::json& document, bool pretty) {
  return pretty ? api::to_pretty_text(document) : api::to_compact_text(document) + "\n";
}

int exit_status(api::ErrorCode code) {
  switch (code) {
    case api::ErrorCode::kDeadlineExceeded: return kExitDeadline;
    case api::ErrorCode::kInternal:
    case api::ErrorCode::kQueueFull:
    case api::ErrorCode::kNotReady: return kExitInternalError;
    case api::ErrorCode::kMalformedJson:
    case api::ErrorCode::kBadRequest:
    case api::ErrorCode::kNotFound:
    case api::ErrorCode::kConflict:
    case api::ErrorCode::kMethodNotAllowed:
    case api::ErrorCode::kLengthRequired:
    case api::ErrorCode::kBodyTooLarge:
    case api::ErrorCode::kUnsupportedMediaType:
    case api::ErrorCode::kInvalidRequest: return kExitBadInput;
  }
  return kExitInternalError;
}

int report(const api::ProblemDetails& problem, bool pretty, std::ostream& err) {
  err << as_text(api::to_json(problem), pretty);
  return exit_status(problem.code);
}

// The response, or its export. A plan of ours that cannot be exported is
// a bug: an internal error.
int print_result(const nlohmann::json& response, const PlanArgs& args, std::ostream& out, std::ostream& err) {
  if (!args.export_query) {
    out << as_text(response, args.pretty);
    return kExitPlanned;
  }
  const auto not_exported = [&] {
    return report(api::make_problem(api::ErrorCode::kInternal, "the plan could not be exported"), args.pretty,
                  err);
  };
  std::variant<api::Export, api::ProblemDetails> rendered;
  try {
    rendered = api::render_export(response, *args.export_query, args.pretty);
  } catch (...) {
    return not_exported();
  }
  if (std::get_if<api::ProblemDetails>(&rendered)) return not_exported();
  const std::string& body = std::get<api::Export>(rendered).body;
  out << body;
  if (!body.ends_with('\n')) out << '\n';
  return kExitPlanned;
}

}  // namespace

std::string_view plan_usage() { return kUsage; }

int run_plan(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  const auto plan_args = parse_args(args, err);
  if (!plan_args) return kExitBadInput;
  const auto body = read_input(plan_args->file, in, err);
  if (!body) return kExitBadInput;

  api::ParseResult parsed = api::parse_plan_request(std::string_view(*body), api::RequestLimits{});
  if (const auto* problem = std::get_if<api::ProblemDetails>(&parsed))
    return report(*problem, plan_args->pretty, err);
  auto& request = std::get<api::PlanRequest>(parsed);
  if (plan_args->threads) request.options.threads = *plan_args->threads;
  const Deadline deadline = Deadline::after(std::chrono::milliseconds(request.timeout_ms));
  api::RunOutcome ran = api::run_plan_request(request, deadline);
  if (const auto* failure = std::get_if<api::PlanFailure>(&ran))
    return report(failure->problem, plan_args->pretty, err);
  const int status = print_result(std::get<api::PlannedResponse>(ran).response, *plan_args, out, err);
  if (status != kExitPlanned) return status;
  out.flush();
  return out ? kExitPlanned : kExitInternalError;
}

int run_plan(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return run_plan(args, std::cin, std::cout, std::cerr);
}

}  // namespace gridsweep::server
