#pragma once

#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace gridsweep::api {

/// The one error catalogue: every failure a client can see is one code with
/// one HTTP status and one title. Switches over it have no default, so a new
/// code cannot be forgotten anywhere.
enum class ErrorCode {
  kMalformedJson,         // 400
  kBadRequest,            // 400 (a malformed HTTP request: header, framing)
  kNotFound,              // 404
  kConflict,              // 409 (the resource is not in a state that allows it)
  kMethodNotAllowed,      // 405
  kLengthRequired,        // 411
  kBodyTooLarge,          // 413
  kUnsupportedMediaType,  // 415
  kInvalidRequest,        // 422
  kQueueFull,             // 503
  kNotReady,              // 503
  kDeadlineExceeded,      // 504
  kInternal,              // 500
};

int http_status(ErrorCode code);
std::string_view title(ErrorCode code);
/// A stable, machine-readable slug, used as the tail of the problem `type`
/// URI ("https://gridsweep.dev/problems/invalid-request").
std::string_view slug(ErrorCode code);

/// One thing wrong with the request: where (a JSON Pointer into it) and what.
struct FieldError {
  std::string path;     ///< "/robots/1/start"
  std::string message;  ///< "must be [row, col] inside the 40x40 map, got [40, 2]"
};

/// An RFC 9457 problem document.
struct ProblemDetails {
  ErrorCode code = ErrorCode::kInternal;
  std::string detail;              ///< one sentence for a person
  std::vector<FieldError> errors;  ///< empty unless the request body is at fault

  int status() const { return http_status(code); }
};

ProblemDetails make_problem(ErrorCode code, std::string detail, std::vector<FieldError> errors = {});

/// The problem `type` URIs are this prefix followed by slug(code).
inline constexpr std::string_view kProblemTypeBase = "https://gridsweep.dev/problems/";

/// {"type", "title", "status", "detail", "errors": [{"path", "message"}]}
nlohmann::json to_json(const ProblemDetails& problem);

/// The 504 of a plan not finished within its `timeout_ms`.
ProblemDetails deadline_exceeded(int timeout_ms);

/// Maps an exception thrown while planning a request with `timeout_ms`
/// (carried across threads as an exception_ptr) to its problem: the
/// client-caused DeadlineExceeded gives kDeadlineExceeded and
/// UnreachableCells kInvalidRequest with its message; anything else,
/// std::invalid_argument and std::logic_error from a bug included, gives
/// kInternal, and then the exception's text is never put into the document.
ProblemDetails problem_from_exception(const std::exception_ptr& error, int timeout_ms);

}  // namespace gridsweep::api
