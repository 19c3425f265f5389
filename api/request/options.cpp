#include "api/request/options.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace gridsweep::api::request {

namespace {

constexpr long long kMaxSupplementalPaths = 64;
constexpr long long kMaxRefineIterations = 10'000'000;
constexpr double kMaxTurnCost = 1000.0;
constexpr long long kMaxDarpIterations = 1'000'000;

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

void read_threads(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                  Errors& errors) {
  if (auto n = integer_in(v, 1, kMaxThreads, path, " (threads the refinement may use)", errors))
    out.plan.threads = static_cast<int>(*n);
}

void read_pattern(const json& v, const std::string& path, const RequestLimits&, ParsedOptions& out,
                  Errors& errors) {
  for (auto pattern : {Pattern::kAuto, Pattern::kSpanningTree, Pattern::kLanes}) {
    if (v.is_string() && v.get_ref<const std::string&>() == to_string(pattern)) {
      out.plan.pattern = pattern;
      return;
    }
  }
  errors.add(path, "must be \"auto\", \"spanning_tree\" or \"lanes\", got " + describe(v));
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

constexpr std::array<FieldReader<ParsedOptions>, 14> kOptionFields{{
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
    {"threads", read_threads},
    {"pattern", read_pattern},
    {"darp", read_darp},
}};

}  // namespace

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

}  // namespace gridsweep::api::request
