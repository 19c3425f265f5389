// Concurrency, back-pressure and deadlines of the planning pool, over HTTP.
#include <gtest/gtest.h>

#include <atomic>
#include <future>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

TEST(Load, ThirtyTwoConcurrentPlansAreAllValid) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.queue = 32;
  TestServer server(config);
  const std::vector<std::string> maps = {
      small_plan_body(), plan_body({"..........", "...##.....", "...##..#..", "..........", ".#......#.",
                                    "..........", "....###...", ".........."},
                                   {{0, 0}, {7, 9}})};
  std::vector<std::future<std::pair<int, std::string>>> answers;
  for (int i = 0; i < 32; ++i) {
    answers.push_back(std::async(std::launch::async, [&server, &maps, i] {
      auto answer = server.client().Post("/v1/plans", maps[static_cast<std::size_t>(i) % maps.size()],
                                         "application/json");
      if (!answer) return std::pair<int, std::string>{-1, ""};
      return std::pair<int, std::string>{answer->status, answer->body};
    }));
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    auto [status, body] = answers[i].get();
    ASSERT_EQ(status, 200) << body;
    const json plan = json::parse(body);
    EXPECT_EQ(plan_response_violation(maps[i % maps.size()], plan), "") << "request " << i;
    ids.insert(plan["id"]);
  }
  EXPECT_EQ(ids.size(), 32u) << "every plan gets its own id";
}

TEST(Load, FullQueueAnswers503WithRetryAfter) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.workers = 1;
  config.queue = 1;
  const HeldPlanner held;
  TestServer server(config, held.planner());
  auto client = server.client();
  auto post_async = [&] {
    return client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  };
  auto running = post_async();
  ASSERT_TRUE(running && running->status == 202);
  ASSERT_TRUE(held.wait_started());
  auto queued = post_async();
  ASSERT_TRUE(queued && queued->status == 202) << "one plan may wait while the worker is busy";
  for (int i = 0; i < 4; ++i) {
    auto answer = post_async();
    ASSERT_TRUE(answer);
    ASSERT_EQ(answer->status, 503) << answer->body;
    EXPECT_FALSE(answer->get_header_value("Retry-After").empty());
    EXPECT_EQ(json::parse(answer->body)["status"], 503);
  }
  // A synchronous plan is refused the same way while the queue is full.
  auto sync = client.Post("/v1/plans", small_plan_body(), "application/json");
  ASSERT_TRUE(sync);
  EXPECT_EQ(sync->status, 503);
}

// A held plan runs until its deadline passes, so a 1 ms budget misses it.
TEST(Load, MissedDeadlineAnswers504) {
  TempDir dir;
  const HeldPlanner held;
  TestServer server(test_config(dir.path()), held.planner());
  auto client = server.client();
  const std::string body = plan_body({"...."}, {{0, 0}}, {{"timeout_ms", 1}});
  auto answer = client.Post("/v1/plans", body, "application/json");
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 504) << answer->body.substr(0, 300);
  EXPECT_EQ(json::parse(answer->body)["status"], 504);

  auto accepted = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, body, "application/json");
  ASSERT_TRUE(accepted && accepted->status == 202);
  const json record = wait_finished(client, json::parse(accepted->body)["id"]);
  ASSERT_EQ(record["status"], "failed");
  EXPECT_EQ(record["error"]["status"], 504);
  // The outcome is counted right after it is stored, so the count may trail the GET by a moment.
  std::string metrics;
  EXPECT_TRUE(eventually([&] {
    metrics = client.Get("/metrics")->body;
    return metrics.find("gridsweep_plans_total{outcome=\"deadline_exceeded\"} 2") != std::string::npos;
  })) << metrics;
}

TEST(Load, HealthAnswersWhileEveryWorkerIsBusy) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.workers = 1;
  const HeldPlanner held;
  TestServer server(config, held.planner());
  auto client = server.client();
  auto accepted =
      client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_TRUE(accepted && accepted->status == 202);
  ASSERT_TRUE(held.wait_started());
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto metrics = client.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("gridsweep_workers_busy 1"), std::string::npos);
}

}  // namespace
}  // namespace gridsweep::server::testing
