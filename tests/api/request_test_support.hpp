#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/request.hpp"
#include "tests/support/request_errors.hpp"

namespace gridsweep::api::testing {

/// Rows of a map drawn as an ASCII raw string; a leading newline (the one
/// after R"( ) is skipped, so maps line up in the source.
inline std::vector<std::string> map_rows(std::string_view ascii) {
  std::vector<std::string> rows;
  std::string row;
  for (char ch : ascii) {
    if (ch == '\n') {
      if (!row.empty() || !rows.empty()) rows.push_back(row);
      row.clear();
    } else {
      row += ch;
    }
  }
  if (!row.empty()) rows.push_back(row);
  return rows;
}

inline nlohmann::json map_json(std::string_view ascii) {
  const auto rows = map_rows(ascii);
  return {{"rows", rows.size()}, {"cols", rows.empty() ? 0 : rows.front().size()}, {"cells", rows}};
}

inline nlohmann::json robot_json(std::string id, int row, int col) {
  return {{"id", std::move(id)}, {"start", {row, col}}};
}

inline nlohmann::json request_json(std::string_view ascii, nlohmann::json robots) {
  return {{"map", map_json(ascii)}, {"robots", std::move(robots)}};
}

/// The field errors of a request that must be refused as kInvalidRequest.
inline std::vector<FieldError> field_errors(const nlohmann::json& request, const RequestLimits& limits = {}) {
  const ParseResult result = parse_plan_request(request, limits);
  const auto* problem = std::get_if<ProblemDetails>(&result);
  if (problem == nullptr) {
    ADD_FAILURE() << "the request was accepted";
    return {};
  }
  EXPECT_EQ(problem->code, ErrorCode::kInvalidRequest);
  return problem->errors;
}

using testing_support::only_field_error;

}  // namespace gridsweep::api::testing
