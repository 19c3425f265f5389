#pragma once

#include "api/request/fields.hpp"
#include "core/options.hpp"

namespace gridsweep::api::request {

/// The options with every default filled in; unreachable_valid is false
/// when options.unreachable could not be read, so that the reachability
/// check does not add a second error.
struct ParsedOptions {
  PlanOptions plan;
  int timeout_ms = 0;
  bool unreachable_valid = true;
};

/// Reads /options; `options` is nullptr when the request has none.
ParsedOptions parse_options(const json* options, const RequestLimits& limits, Errors& errors);

}  // namespace gridsweep::api::request
