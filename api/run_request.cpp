#include "api/run_request.hpp"

#include <chrono>
#include <exception>

#include "api/response.hpp"

namespace gridsweep::api {

namespace {

std::string log_text_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const DeadlineExceeded&) {
    return "";
  } catch (const UnreachableCells&) {
    return "";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception of unknown type";
  }
}

PlanFailure failure_of(const std::exception_ptr& error, int timeout_ms) {
  return {.problem = problem_from_exception(error, timeout_ms), .log_text = log_text_of(error)};
}

}  // namespace

RunOutcome run_plan_request(const PlanRequest& request, const Deadline& deadline, const Planner& planner) {
  try {
    // A job cancelled or out of time while it waited is not started.
    deadline.check();
    const Plan plan = planner(request.problem, request.options, deadline);
    return PlannedResponse{.response = plan_to_json(request, plan), .summary = plan_summary(request, plan)};
  } catch (...) {
    return failure_of(std::current_exception(), request.timeout_ms);
  }
}

RunOutcome run_plan_request(std::string_view body, const RequestLimits& limits, const Planner& planner) {
  try {
    ParseResult parsed = parse_plan_request(body, limits);
    if (auto* problem = std::get_if<ProblemDetails>(&parsed))
      return PlanFailure{.problem = std::move(*problem), .log_text = ""};
    const auto& request = std::get<PlanRequest>(parsed);
    return run_plan_request(request, Deadline::after(std::chrono::milliseconds(request.timeout_ms)), planner);
  } catch (...) {
    // Planning itself never throws, and the parser throws neither deadline
    // nor reachability failures: whatever comes here is a bug, a 500.
    return failure_of(std::current_exception(), 0);
  }
}

}  // namespace gridsweep::api
