// What makes retries safe (issue 23): an Idempotency-Key on POST /v1/plans
// answers a repeated request with its first plan instead of planning again,
// and stored plans and exports carry an ETag that If-None-Match turns into
// a 304.
#include <gtest/gtest.h>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

class Retries : public ::testing::Test {
 protected:
  Retries() : server_(test_config(dir_.path())) {}

  httplib::Result post(const std::string& body, const httplib::Headers& headers) {
    return server_.client().Post("/v1/plans", headers, body, "application/json");
  }

  int stored_plans() {
    auto answer = server_.client().Get("/v1/plans?limit=1000");
    return answer ? static_cast<int>(json::parse(answer->body)["plans"].size()) : -1;
  }

  TempDir dir_;
  TestServer server_;
};

TEST_F(Retries, TheSameKeyAndBodyGiveTheSamePlanOnce) {
  const std::string body = small_plan_body();
  auto first = post(body, {{"Idempotency-Key", "order-17"}});
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_FALSE(first->has_header("Idempotent-Replayed"));
  auto again = post(body, {{"Idempotency-Key", "order-17"}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(again->body, first->body);
  EXPECT_EQ(again->get_header_value("Location"), first->get_header_value("Location"));
  EXPECT_EQ(again->get_header_value("Idempotent-Replayed"), "true");
  EXPECT_EQ(stored_plans(), 1);
  // The quoted form of the draft standard is the same key.
  auto quoted = post(body, {{"Idempotency-Key", "\"order-17\""}});
  ASSERT_TRUE(quoted);
  EXPECT_EQ(quoted->body, first->body);
  // Without a key, or with another, it is a new plan.
  ASSERT_EQ(post(body, {})->status, 200);
  ASSERT_EQ(post(body, {{"Idempotency-Key", "order-18"}})->status, 200);
  EXPECT_EQ(stored_plans(), 3);
}

TEST_F(Retries, TheSameKeyWithAnotherBodyIs422) {
  ASSERT_EQ(post(small_plan_body(), {{"Idempotency-Key", "k1"}})->status, 200);
  auto other = post(plan_body({"...", "..."}, {{0, 0}}), {{"Idempotency-Key", "k1"}});
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 422) << other->body;
  EXPECT_TRUE(schema_errors(json::parse(other->body), "Problem").empty());
  EXPECT_EQ(stored_plans(), 1);
}

TEST_F(Retries, AnAsynchronousRetryNamesTheSamePlan) {
  const std::string body = small_plan_body();
  auto first = post(body, {{"Idempotency-Key", "async-1"}, {"Prefer", "respond-async"}});
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 202);
  const std::string id = json::parse(first->body)["id"];
  auto client = server_.client();
  wait_finished(client, id);
  auto again = post(body, {{"Idempotency-Key", "async-1"}, {"Prefer", "respond-async"}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 202);
  EXPECT_EQ(json::parse(again->body)["id"], id);
  EXPECT_EQ(json::parse(again->body)["status"], "done");
  EXPECT_TRUE(schema_errors(json::parse(again->body), "Accepted").empty());
  // Asked synchronously, the done plan is the answer.
  auto sync = post(body, {{"Idempotency-Key", "async-1"}});
  ASSERT_TRUE(sync);
  EXPECT_EQ(sync->status, 200);
  EXPECT_EQ(json::parse(sync->body)["id"], id);
  EXPECT_EQ(stored_plans(), 1);
}

TEST_F(Retries, AFailedSynchronousPlanLeavesTheKeyFree) {
  const std::string slow = large_plan_body(120, 2, 1);
  auto first = post(slow, {{"Idempotency-Key", "retry-me"}});
  ASSERT_TRUE(first);
  ASSERT_EQ(first->status, 504);
  auto second = post(slow, {{"Idempotency-Key", "retry-me"}});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 504);
  EXPECT_FALSE(second->has_header("Idempotent-Replayed"));
}

TEST_F(Retries, ADeletedPlanFreesItsKey) {
  const std::string body = small_plan_body();
  auto first = post(body, {{"Idempotency-Key", "k"}});
  ASSERT_EQ(first->status, 200);
  ASSERT_EQ(server_.client().Delete(first->get_header_value("Location"))->status, 204);
  auto again = post(body, {{"Idempotency-Key", "k"}});
  ASSERT_EQ(again->status, 200);
  EXPECT_NE(again->get_header_value("Location"), first->get_header_value("Location"));
}

TEST_F(Retries, AnInvalidKeyIs400) {
  for (const std::string& key : {std::string(256, 'k'), std::string("two words"), std::string("\"\"")}) {
    auto answer = post(small_plan_body(), {{"Idempotency-Key", key}});
    ASSERT_TRUE(answer);
    EXPECT_EQ(answer->status, 400) << key;
    EXPECT_EQ(json::parse(answer->body)["errors"][0]["path"], "/header/Idempotency-Key");
  }
  auto twice = post(small_plan_body(), {{"Idempotency-Key", "a"}, {"Idempotency-Key", "b"}});
  ASSERT_TRUE(twice);
  EXPECT_EQ(twice->status, 400);
  EXPECT_EQ(stored_plans(), 0);
}

TEST(RetriesAcrossServers, AKeyOutlivesARestart) {
  const std::string body = small_plan_body();
  std::string first_body;
  {
    TempDir dir;
    auto config = test_config(dir.path());
    {
      TestServer server(config);
      auto first =
          server.client().Post("/v1/plans", {{"Idempotency-Key", "durable"}}, body, "application/json");
      ASSERT_EQ(first->status, 200);
      first_body = first->body;
    }
    TestServer restarted(config);
    auto again =
        restarted.client().Post("/v1/plans", {{"Idempotency-Key", "durable"}}, body, "application/json");
    ASSERT_EQ(again->status, 200);
    EXPECT_EQ(again->body, first_body);
  }
}

TEST_F(Retries, StoredPlansAndExportsAre304WhenCurrent) {
  auto stored = post(small_plan_body(), {});
  ASSERT_EQ(stored->status, 200);
  const std::string location = stored->get_header_value("Location");
  for (const std::string& target :
       {location, location + "/export?format=geojson", location + "/export?format=csv"}) {
    auto client = server_.client();
    auto full = client.Get(target);
    ASSERT_TRUE(full);
    ASSERT_EQ(full->status, 200) << target;
    const std::string tag = full->get_header_value("ETag");
    ASSERT_FALSE(tag.empty()) << target;
    EXPECT_EQ(tag.front(), '"');
    auto current = client.Get(target, {{"If-None-Match", tag}});
    ASSERT_TRUE(current);
    EXPECT_EQ(current->status, 304) << target;
    EXPECT_TRUE(current->body.empty());
    EXPECT_EQ(current->get_header_value("ETag"), tag);
    auto weak = client.Get(target, {{"If-None-Match", "\"other\", W/" + tag}});
    ASSERT_TRUE(weak);
    EXPECT_EQ(weak->status, 304) << target;
    auto stale = client.Get(target, {{"If-None-Match", "\"0000\""}});
    ASSERT_TRUE(stale);
    EXPECT_EQ(stale->status, 200) << target;
    EXPECT_EQ(stale->body, full->body);
  }
}

TEST(RetriesAcrossServers, ARecordsTagChangesWhenItsPlanFinishes) {
  HeldPlanner held;
  TempDir dir;
  TestServer server(test_config(dir.path()), held.planner());
  auto accepted =
      server.client().Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_EQ(accepted->status, 202);
  const std::string id = json::parse(accepted->body)["id"];
  ASSERT_TRUE(held.wait_started());
  auto running = server.client().Get("/v1/plans/" + id);
  const std::string running_tag = running->get_header_value("ETag");
  held.release();
  auto client = server.client();
  wait_finished(client, id);
  auto done = client.Get("/v1/plans/" + id, {{"If-None-Match", running_tag}});
  ASSERT_TRUE(done);
  EXPECT_EQ(done->status, 200);
  EXPECT_NE(done->get_header_value("ETag"), running_tag);
}

TEST(RetriesAcrossServers, ARetryWhileTheFirstIsPlannedIs409) {
  HeldPlanner held;
  TempDir dir;
  TestServer server(test_config(dir.path()), held.planner());
  const std::string body = small_plan_body();
  std::thread first([&] {
    auto answer = server.client().Post("/v1/plans", {{"Idempotency-Key", "slow"}}, body, "application/json");
    EXPECT_TRUE(answer && answer->status == 200);
  });
  ASSERT_TRUE(held.wait_started());
  auto retry = server.client().Post("/v1/plans", {{"Idempotency-Key", "slow"}}, body, "application/json");
  ASSERT_TRUE(retry);
  EXPECT_EQ(retry->status, 409) << retry->body;
  EXPECT_EQ(retry->get_header_value("Retry-After"), "1");
  held.release();
  first.join();
  auto after = server.client().Post("/v1/plans", {{"Idempotency-Key", "slow"}}, body, "application/json");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
  EXPECT_EQ(after->get_header_value("Idempotent-Replayed"), "true");
}

}  // namespace
}  // namespace gridsweep::server::testing
