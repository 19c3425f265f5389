#include "api/error.hpp"

#include <nlohmann/json.hpp>

#include "core/deadline.hpp"
#include "core/planner.hpp"

namespace gridsweep::api {

int http_status(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson:
    case ErrorCode::kBadRequest: return 400;
    case ErrorCode::kNotFound: return 404;
    case ErrorCode::kConflict: return 409;
    case ErrorCode::kMethodNotAllowed: return 405;
    case ErrorCode::kLengthRequired: return 411;
    case ErrorCode::kBodyTooLarge: return 413;
    case ErrorCode::kUnsupportedMediaType: return 415;
    case ErrorCode::kInvalidRequest: return 422;
    case ErrorCode::kQueueFull:
    case ErrorCode::kNotReady: return 503;
    case ErrorCode::kDeadlineExceeded: return 504;
    case ErrorCode::kInternal: return 500;
  }
  return 500;
}

std::string_view title(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return "Malformed JSON";
    case ErrorCode::kBadRequest: return "Bad request";
    case ErrorCode::kNotFound: return "Not found";
    case ErrorCode::kConflict: return "Conflict";
    case ErrorCode::kMethodNotAllowed: return "Method not allowed";
    case ErrorCode::kLengthRequired: return "Length required";
    case ErrorCode::kBodyTooLarge: return "Request body too large";
    case ErrorCode::kUnsupportedMediaType: return "Unsupported media type";
    case ErrorCode::kInvalidRequest: return "Invalid plan request";
    case ErrorCode::kQueueFull: return "Too many plans queued";
    case ErrorCode::kNotReady: return "Service not ready";
    case ErrorCode::kDeadlineExceeded: return "Planning deadline exceeded";
    case ErrorCode::kInternal: return "Internal error";
  }
  return "Internal error";
}

std::string_view slug(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return "malformed-json";
    case ErrorCode::kBadRequest: return "bad-request";
    case ErrorCode::kNotFound: return "not-found";
    case ErrorCode::kConflict: return "conflict";
    case ErrorCode::kMethodNotAllowed: return "method-not-allowed";
    case ErrorCode::kLengthRequired: return "length-required";
    case ErrorCode::kBodyTooLarge: return "body-too-large";
    case ErrorCode::kUnsupportedMediaType: return "unsupported-media-type";
    case ErrorCode::kInvalidRequest: return "invalid-request";
    case ErrorCode::kQueueFull: return "queue-full";
    case ErrorCode::kNotReady: return "not-ready";
    case ErrorCode::kDeadlineExceeded: return "deadline-exceeded";
    case ErrorCode::kInternal: return "internal";
  }
  return "internal";
}

ProblemDetails make_problem(ErrorCode code, std::string detail, std::vector<FieldError> errors) {
  return ProblemDetails{code, std::move(detail), std::move(errors)};
}

nlohmann::json to_json(const ProblemDetails& problem) {
  nlohmann::json errors = nlohmann::json::array();
  for (const FieldError& error : problem.errors) {
    errors.push_back({{"path", error.path}, {"message", error.message}});
  }
  return {{"type", std::string(kProblemTypeBase) + std::string(slug(problem.code))},
          {"title", title(problem.code)},
          {"status", problem.status()},
          {"detail", problem.detail},
          {"errors", std::move(errors)}};
}

ProblemDetails deadline_exceeded(int timeout_ms) {
  return make_problem(ErrorCode::kDeadlineExceeded,
                      "planning took longer than " + std::to_string(timeout_ms) + " ms");
}

ProblemDetails problem_from_exception(const std::exception_ptr& error, int timeout_ms) {
  // Only a client-caused failure's own type lets its text through: any other
  // text may name files, internals or memory figures, and a 500 says only
  // that it is our fault.
  try {
    std::rethrow_exception(error);
  } catch (const DeadlineExceeded&) {
    return deadline_exceeded(timeout_ms);
  } catch (const UnreachableCells& unreachable) {
    return make_problem(ErrorCode::kInvalidRequest, unreachable.what());
  } catch (const InvalidPlan&) {
    return make_problem(ErrorCode::kInternal,
                        "The planner produced a plan that failed its own checks; this is a bug in "
                        "gridsweep, not a fault of the request.");
  } catch (const std::bad_alloc&) {
    return make_problem(ErrorCode::kInternal, "The planner ran out of memory on this request.");
  } catch (...) {
    return make_problem(ErrorCode::kInternal,
                        "The planner failed on this request; this is a bug in gridsweep.");
  }
}

}  // namespace gridsweep::api
