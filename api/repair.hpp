#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/request.hpp"
#include "core/plan.hpp"

namespace gridsweep::api {

/// The remainder of a running plan as a plan request of its own: the same
/// map with the swept cells as skip zones and the repair's zones added,
/// the robots that carry on starting from their current cells, the robots
/// that join, and the options merged. `body` is that request's text, so a
/// repaired plan is stored, replanned and repaired again as any plan is.
struct RepairRequest {
  PlanRequest request;
  std::string body;
};

using RepairResult = std::variant<RepairRequest, ProblemDetails>;

/// Builds the remainder from a stored plan (its request and its response)
/// and a repair body (DESIGN.md, "Missions that change"). Every fault of
/// the repair body is a 422 with a JSON Pointer into it; a stored plan that
/// cannot be read back is a kInternal problem.
RepairResult build_repair(const nlohmann::json& original_request, const nlohmann::json& original_response,
                          const nlohmann::json& repair, const RequestLimits& limits);
/// The same from the repair body's text (malformed JSON is a 400).
RepairResult build_repair(const nlohmann::json& original_request, const nlohmann::json& original_response,
                          std::string_view repair, const RequestLimits& limits);

/// Adds what a repaired plan's response has beyond a plan's: `repair_of`
/// (when `original_id` is given) and metrics.reassigned_cells, the cells
/// still to cover whose robot in the original plan carries on and that now
/// belong to another robot. `response` is the remainder's plan response.
void add_repair_figures(const Problem& remainder, const nlohmann::json& original_response,
                        const std::optional<std::string>& original_id, nlohmann::json& response);

}  // namespace gridsweep::api
