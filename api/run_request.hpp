#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/request.hpp"
#include "core/planner.hpp"

namespace gridsweep::api {

/// What a request is planned with: gridsweep::plan, or a stand-in in tests.
using Planner = std::function<Plan(const Problem&, const PlanOptions&, const Deadline&)>;

/// A planned request.
struct PlannedResponse {
  nlohmann::json response;  ///< the response document of DESIGN.md
  nlohmann::json summary;   ///< what a listing shows of it (plan_summary)
};

/// A request that was not planned.
struct PlanFailure {
  ProblemDetails problem;  ///< what the client gets
  std::string log_text;    ///< for the operator's log only: what a bug said; empty for a client's fault
};

using RunOutcome = std::variant<PlannedResponse, PlanFailure>;

/// Plans a parsed request under `deadline` and builds its response. Never
/// throws: every failure ends as its problem (problem_from_exception).
RunOutcome run_plan_request(const PlanRequest& request, const Deadline& deadline,
                            const Planner& planner = gridsweep::plan);

/// Parses `body` under `limits`, then plans it under its own
/// options.timeout_ms, for a caller that holds the request's text.
RunOutcome run_plan_request(std::string_view body, const RequestLimits& limits,
                            const Planner& planner = gridsweep::plan);

}  // namespace gridsweep::api
