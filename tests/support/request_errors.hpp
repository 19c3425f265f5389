#pragma once

// The one way the tests say "this request is refused with exactly this field
// error": status 422 (invalid request), one error, at this JSON Pointer, with
// this sentence. Header-only, since it needs the api library, which
// gridsweep_test_support (core only) does not link.

#include <string_view>
#include <variant>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/request.hpp"

namespace gridsweep::testing_support {

inline ::testing::AssertionResult only_field_error(const nlohmann::json& request, std::string_view path,
                                                   std::string_view message,
                                                   const api::RequestLimits& limits = {}) {
  const auto result = api::parse_plan_request(request, limits);
  const auto* problem = std::get_if<api::ProblemDetails>(&result);
  if (problem == nullptr) return ::testing::AssertionFailure() << "the request was accepted";
  if (problem->code != api::ErrorCode::kInvalidRequest || problem->status() != 422) {
    return ::testing::AssertionFailure() << "refused with status " << problem->status() << ", not 422";
  }
  const auto& errors = problem->errors;
  if (errors.size() == 1 && errors[0].path == path && errors[0].message == message) {
    return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure()
                 << "expected only " << path << ": " << message << "\ngot " << errors.size() << " errors:";
  for (const auto& e : errors) failure << "\n  " << e.path << ": " << e.message;
  return failure;
}

}  // namespace gridsweep::testing_support
