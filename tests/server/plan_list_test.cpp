// GET /v1/plans a page at a time: next_cursor walks every stored plan once,
// newest first, status filters, and a bad query is a 400 at its parameter.
#include <gtest/gtest.h>

#include <set>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

class PlanList : public ::testing::Test {
 protected:
  PlanList() : server_(test_config(dir_.path())) {}

  std::string stored_plan(const std::string& body) {
    auto answer = server_.client().Post("/v1/plans", body, "application/json");
    EXPECT_TRUE(answer && answer->status == 200) << (answer ? answer->body : "no answer");
    return answer ? json::parse(answer->body)["id"].get<std::string>() : "";
  }

  json get(const std::string& target) {
    auto answer = server_.client().Get(target);
    EXPECT_TRUE(answer && answer->status == 200) << target << ": " << (answer ? answer->body : "no answer");
    json page = answer ? json::parse(answer->body) : json::object();
    EXPECT_TRUE(schema_errors(page, "PlanList").empty()) << answer->body.substr(0, 300);
    return page;
  }

  TempDir dir_;
  TestServer server_;
};

TEST_F(PlanList, TheCursorWalksEveryPlanOnceNewestFirst) {
  std::vector<std::string> ids;
  ids.reserve(7);
  for (int i = 0; i < 7; ++i) ids.push_back(stored_plan(small_plan_body()));
  std::vector<std::string> seen;
  std::string target = "/v1/plans?limit=3";
  int pages = 0;
  for (;;) {
    const json page = get(target);
    ++pages;
    EXPECT_LE(page["plans"].size(), 3U);
    for (const auto& plan : page["plans"]) seen.push_back(plan["id"]);
    if (!page.contains("next_cursor")) break;
    target = "/v1/plans?limit=3&cursor=" + page["next_cursor"].get<std::string>();
    ASSERT_LT(pages, 10);
  }
  EXPECT_EQ(pages, 3);
  const std::vector<std::string> newest_first(ids.rbegin(), ids.rend());
  EXPECT_EQ(seen, newest_first);
}

TEST_F(PlanList, AFullLastPageHasNoCursorAfterIt) {
  for (int i = 0; i < 2; ++i) stored_plan(small_plan_body());
  const json first = get("/v1/plans?limit=2");
  EXPECT_EQ(first["plans"].size(), 2U);
  EXPECT_FALSE(first.contains("next_cursor"));
}

TEST_F(PlanList, StatusFilters) {
  stored_plan(small_plan_body());
  auto invalid = server_.client().Post("/v1/plans", large_plan_body(120, 2, 1), "application/json");
  ASSERT_TRUE(invalid);
  ASSERT_EQ(invalid->status, 504) << invalid->body;
  auto accepted = server_.client().Post("/v1/plans", {{"Prefer", "respond-async"}},
                                        large_plan_body(120, 2, 1), "application/json");
  ASSERT_TRUE(accepted && accepted->status == 202);
  auto client = server_.client();
  wait_finished(client, json::parse(accepted->body)["id"]);
  const json failed = get("/v1/plans?status=failed");
  ASSERT_EQ(failed["plans"].size(), 1U);
  EXPECT_EQ(failed["plans"][0]["status"], "failed");
  const json done = get("/v1/plans?status=done");
  ASSERT_EQ(done["plans"].size(), 1U);
  EXPECT_EQ(done["plans"][0]["status"], "done");
  EXPECT_TRUE(get("/v1/plans?status=queued")["plans"].empty());
}

TEST_F(PlanList, ABadQueryIs400AtItsParameter) {
  auto client = server_.client();
  for (const auto& [target, pointer] :
       std::vector<std::pair<std::string, std::string>>{{"/v1/plans?limit=0", "/query/limit"},
                                                        {"/v1/plans?limit=1001", "/query/limit"},
                                                        {"/v1/plans?cursor=abc", "/query/cursor"},
                                                        {"/v1/plans?cursor=12-", "/query/cursor"},
                                                        {"/v1/plans?status=lost", "/query/status"}}) {
    auto answer = client.Get(target);
    ASSERT_TRUE(answer) << target;
    EXPECT_EQ(answer->status, 400) << target;
    const json problem = json::parse(answer->body);
    ASSERT_FALSE(problem["errors"].empty()) << target;
    EXPECT_EQ(problem["errors"][0]["path"], pointer) << target;
  }
}

}  // namespace
}  // namespace gridsweep::server::testing
