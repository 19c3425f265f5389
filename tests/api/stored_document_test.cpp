// The envelope of a stored document and the summary of a plan.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <variant>

#include "tests/support/golden_files.hpp"

#include "api/request.hpp"
#include "api/response.hpp"
#include "api/stored_document.hpp"
#include "core/planner.hpp"

namespace gridsweep::api {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

TEST(StoredDocument, EmbedsStoredTextByteForByteAfterTheFieldsInOrder) {
  const std::string request = "{ \"map\" : {\"rows\": 1.50} }";
  EXPECT_EQ(
      object_with_stored({{"id", "a"}, {"finished_at", nullptr}}, {{"request", request}, {"error", ""}}),
      R"({"id":"a","finished_at":null,"request":{ "map" : {"rows": 1.50} }})");
}

TEST(StoredDocument, NeedsNoFields) {
  EXPECT_EQ(object_with_stored(ordered_json::object(), {{"plans", array_of_texts({"{}", "[1]"})}}),
            R"({"plans":[{},[1]]})");
  EXPECT_EQ(object_with_stored(ordered_json::object(), {{"plans", array_of_texts({})}}), R"({"plans":[]})");
}

// A map in metres, so that its robots have waypoints to leave out too.
TEST(PlanSummary, IsTheResponseWithoutAssignmentFrameOrPaths) {
  const std::string body =
      testing_support::read_text(std::string(GRIDSWEEP_EXAMPLES_DIR) + "/warehouse-metres.request.json");
  auto parsed = parse_plan_request(body, RequestLimits{});
  ASSERT_TRUE(std::holds_alternative<PlanRequest>(parsed));
  const auto& request = std::get<PlanRequest>(parsed);
  const Plan plan = gridsweep::plan(request.problem, request.options);
  json expected = plan_to_json(request, plan);
  expected.erase("assignment");
  expected.erase("map_frame");
  for (json& robot : expected["robots"]) {
    ASSERT_TRUE(robot.contains("waypoints"));
    robot.erase("path");
    robot.erase("waypoints");
  }
  EXPECT_EQ(plan_summary(request, plan), expected);
}

}  // namespace
}  // namespace gridsweep::api
