#pragma once

#include <nlohmann/json_fwd.hpp>

#include "api/request.hpp"
#include "core/plan.hpp"

namespace gridsweep::api {

/// The response body of DESIGN.md: robots (request order), assignment,
/// metrics, algorithm. Deterministic: the same plan gives the same bytes,
/// timings aside.
nlohmann::json plan_to_json(const PlanRequest& request, const Plan& plan);

/// What a listing shows of a plan: the response's metrics and algorithm,
/// and its robots without "path" and "waypoints".
nlohmann::json plan_summary(const PlanRequest& request, const Plan& plan);

}  // namespace gridsweep::api
