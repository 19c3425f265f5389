// POST /v1/plans/{id}/repair over real loopback HTTP: a repaired plan is a
// new stored plan that names the one it repairs, which lists it; every
// refusal leaves the store as it was.
#include <gtest/gtest.h>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

const std::vector<std::string> kMap{"......", "..##..", "......"};

std::string plan_of_two(httplib::Client& client) {
  auto answer = client.Post("/v1/plans", plan_body(kMap, {{0, 0}, {2, 5}}), "application/json");
  EXPECT_TRUE(answer && answer->status == 200);
  return json::parse(answer->body)["id"];
}

const std::string kRepair =
    R"({"robots": [{"id": "r1", "progress": 3}, {"id": "r2", "progress": 2, "status": "failed"}]})";

class Repairs : public ::testing::Test {
 protected:
  Repairs() : server_(test_config(dir_.path())) {}
  TempDir dir_;
  TestServer server_;
};

TEST_F(Repairs, TheSameRepairUnderOneIdempotencyKeyIsOnePlan) {
  auto client = server_.client();
  const std::string id = plan_of_two(client);
  const httplib::Headers key{{"Idempotency-Key", "repair-1"}};
  auto first = client.Post("/v1/plans/" + id + "/repair", key, kRepair, "application/json");
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200) << first->body;
  auto again = client.Post("/v1/plans/" + id + "/repair", key, kRepair, "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(again->body, first->body);
  EXPECT_EQ(again->get_header_value("Idempotent-Replayed"), "true");
  // Another repair, or a plan, under the same key is refused, not planned.
  const std::string other = R"({"robots": [{"id": "r1", "progress": 1}, {"id": "r2", "progress": 1}]})";
  auto refused = client.Post("/v1/plans/" + id + "/repair", key, other, "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 422) << refused->body;
  auto plan = client.Post("/v1/plans", key, plan_body(kMap, {{0, 0}}), "application/json");
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->status, 422) << plan->body;
  auto original = client.Get("/v1/plans/" + id);
  ASSERT_TRUE(original);
  EXPECT_EQ(json::parse(original->body)["repairs"].size(), 1U) << original->body;
}

TEST_F(Repairs, ARepairIsANewPlanThatTheOriginalLists) {
  auto client = server_.client();
  const std::string id = plan_of_two(client);
  auto answer = client.Post("/v1/plans/" + id + "/repair", kRepair, "application/json");
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 200) << answer->body;
  expect_conforms(answer->body, "PlanResponse");
  const json repaired = json::parse(answer->body);
  const std::string repair_id = repaired["id"];
  EXPECT_NE(repair_id, id);
  EXPECT_EQ(answer->get_header_value("Location"), "/v1/plans/" + repair_id);
  EXPECT_EQ(repaired["repair_of"], id);
  ASSERT_EQ(repaired["robots"].size(), 1U);
  EXPECT_TRUE(repaired["metrics"]["reassigned_cells"].is_number_integer());

  const json original = json::parse(client.Get("/v1/plans/" + id)->body);
  expect_conforms(original.dump(), "PlanRecord");
  EXPECT_EQ(original["repairs"], json::array({repair_id}));
  const json record = json::parse(client.Get("/v1/plans/" + repair_id)->body);
  expect_conforms(record.dump(), "PlanRecord");
  EXPECT_EQ(record["repair_of"], id);
  // The stored request is the remainder: a plan request of its own, from
  // r1's current cell.
  EXPECT_EQ(record["request"]["robots"][0]["start"], original["result"]["robots"][0]["path"][2]);

  // Repairs chain.
  auto again = client.Post("/v1/plans/" + repair_id + "/repair",
                           R"({"robots": [{"id": "r1", "progress": 2}]})", "application/json");
  ASSERT_TRUE(again && again->status == 200) << again->body;
  EXPECT_EQ(json::parse(again->body)["repair_of"], repair_id);
}

TEST_F(Repairs, AnAsyncRepairIsAcceptedThenDone) {
  auto client = server_.client();
  const std::string id = plan_of_two(client);
  auto answer =
      client.Post("/v1/plans/" + id + "/repair", {{"Prefer", "respond-async"}}, kRepair, "application/json");
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 202) << answer->body;
  EXPECT_EQ(answer->get_header_value("Preference-Applied"), "respond-async");
  const std::string repair_id = json::parse(answer->body)["id"];
  const json record = wait_finished(client, repair_id);
  ASSERT_EQ(record["status"], "done") << record.dump();
  EXPECT_EQ(record["result"]["repair_of"], id);
  EXPECT_EQ(record["repair_of"], id);
}

TEST_F(Repairs, RefusalsChangeNothingStored) {
  auto client = server_.client();
  const std::string id = plan_of_two(client);
  const std::string before = client.Get("/v1/plans/" + id)->body;
  expect_problem_document(client.Post("/v1/plans/no-such-plan/repair", kRepair, "application/json"), 404);
  expect_problem_document(client.Post("/v1/plans/" + id + "/repair", kRepair, "text/plain"), 415);
  expect_problem_document(client.Post("/v1/plans/" + id + "/repair", "{\"robots\": ", "application/json"),
                          400);
  auto invalid = client.Post("/v1/plans/" + id + "/repair", R"({"robots": [{"id": "r1", "progress": 0}]})",
                             "application/json");
  expect_problem_document(invalid, 422);
  const json errors = json::parse(invalid->body)["errors"];
  ASSERT_EQ(errors.size(), 2U) << invalid->body;
  EXPECT_EQ(errors[0]["path"], "/robots/0/progress");
  EXPECT_EQ(errors[1]["path"], "/robots");
  auto everyone_failed = client.Post(
      "/v1/plans/" + id + "/repair",
      R"({"robots": [{"id": "r1", "progress": 1, "status": "failed"}, {"id": "r2", "progress": 1, "status": "failed"}]})",
      "application/json");
  expect_problem_document(everyone_failed, 422);
  EXPECT_NE(everyone_failed->body.find("leaves no robot to sweep the 14 cells left"), std::string::npos)
      << everyone_failed->body;
  expect_problem_document(client.Get("/v1/plans/" + id + "/repair"), 405);
  EXPECT_EQ(client.Get("/v1/plans/" + id)->body, before);
  EXPECT_EQ(json::parse(client.Get("/v1/plans")->body)["plans"].size(), 1U);
}

TEST(RepairsWhileBusy, APlanThatIsNotDoneIs409) {
  TempDir dir;
  const HeldPlanner held;
  TestServer server(test_config(dir.path()), held.planner());
  auto client = server.client();
  auto running = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, plan_body(kMap, {{0, 0}, {2, 5}}),
                             "application/json");
  ASSERT_TRUE(running && running->status == 202);
  ASSERT_TRUE(held.wait_started());
  const std::string id = json::parse(running->body)["id"];
  auto answer = client.Post("/v1/plans/" + id + "/repair", kRepair, "application/json");
  expect_problem_document(answer, 409);
  EXPECT_NE(json::parse(answer->body)["detail"].get<std::string>().find("only a done plan can be repaired"),
            std::string::npos);
  held.release();
}

}  // namespace
}  // namespace gridsweep::server::testing
