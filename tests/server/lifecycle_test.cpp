// Restarts, crashes and signals: a plan that was answered or accepted is
// never lost, and unfinished jobs finish after a restart.
#include <gtest/gtest.h>

#include <csignal>
#include <future>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

TEST(Lifecycle, StoredPlansSurviveARestart) {
  TempDir dir;
  std::string id;
  const std::string body = small_plan_body();
  {
    TestServer server(test_config(dir.path()));
    auto answer = server.client().Post("/v1/plans", body, "application/json");
    ASSERT_TRUE(answer && answer->status == 200);
    id = json::parse(answer->body)["id"];
  }
  TestServer again(test_config(dir.path()));
  auto stored = again.client().Get("/v1/plans/" + id);
  ASSERT_TRUE(stored);
  ASSERT_EQ(stored->status, 200);
  const json record = json::parse(stored->body);
  EXPECT_EQ(record["status"], "done");
  EXPECT_EQ(plan_response_violation(body, record["result"]), "");
}

TEST(Lifecycle, QueuedJobsLeftByADrainFinishAfterRestart) {
  TempDir dir;
  std::vector<std::string> ids;
  {
    ServerConfig config = test_config(dir.path());
    config.workers = 1;
    const HeldPlanner held;
    TestServer server(config, held.planner());
    auto client = server.client();
    for (int i = 0; i < 3; ++i) {
      auto answer =
          client.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
      ASSERT_TRUE(answer && answer->status == 202);
      ids.push_back(json::parse(answer->body)["id"]);
    }
    ASSERT_TRUE(held.wait_started());
    server.drain(std::chrono::milliseconds(0));
  }
  TestServer again(test_config(dir.path()));
  auto client = again.client();
  for (const auto& id : ids) {
    const json record = wait_finished(client, id);
    EXPECT_EQ(record["status"], "done") << id << " " << record.dump().substr(0, 300);
  }
}

TEST(Lifecycle, ReadinessFailsWhileDraining) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.workers = 1;
  const HeldPlanner held;
  TestServer server(config, held.planner());
  auto client = server.client();
  auto running = std::async(std::launch::async, [&server] {
    return server.client().Post("/v1/plans", small_plan_body(), "application/json");
  });
  ASSERT_TRUE(held.wait_started());
  auto draining =
      std::async(std::launch::async, [&server] { server.drain(std::chrono::milliseconds(60'000)); });
  EXPECT_TRUE(eventually([&] {
    auto ready = client.Get("/readyz");
    return ready && ready->status == 503;
  }));
  auto refused = client.Post("/v1/plans", small_plan_body(), "application/json");
  if (refused) {
    EXPECT_EQ(refused->status, 503);
  }
  held.release();
  auto answer = running.get();
  ASSERT_TRUE(answer);
  EXPECT_EQ(answer->status, 200) << "an in-flight plan finishes during the grace period";
  draining.get();
}

class Child : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_binary()) GTEST_SKIP() << "the gridsweep binary is not built";
  }
};

TEST_F(Child, JobKilledWhileRunningFinishesAfterRestart) {
  TempDir dir;
  std::string id;
  const std::string body = large_plan_body(150, 2, 120'000);
  {
    ChildServer server(dir.path(), {"--workers", "1"});
    ASSERT_TRUE(server.wait_healthy(std::chrono::seconds(20)));
    auto client = server.client();
    auto answer = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, body, "application/json");
    ASSERT_TRUE(answer && answer->status == 202);
    id = json::parse(answer->body)["id"];
    std::string status;
    eventually([&] {
      status = json::parse(client.Get("/v1/plans/" + id)->body)["status"];
      return status == "running" || status == "done";
    });
    ASSERT_EQ(status, "running") << "the job must be caught while it runs";
    server.signal(SIGKILL);
    EXPECT_EQ(server.wait_exit(std::chrono::seconds(10)), 128 + SIGKILL);
  }
  ChildServer restarted(dir.path(), {"--workers", "1"});
  ASSERT_TRUE(restarted.wait_healthy(std::chrono::seconds(20)));
  auto client = restarted.client();
  const json record = wait_finished(client, id, std::chrono::seconds(150));
  ASSERT_EQ(record["status"], "done") << record.dump().substr(0, 300);
  EXPECT_EQ(plan_response_violation(body, record["result"]), "");
}

TEST_F(Child, SigtermDrainsInFlightWorkAndExitsZero) {
  TempDir dir;
  ChildServer server(dir.path(), {"--workers", "1", "--grace-ms", "60000"});
  ASSERT_TRUE(server.wait_healthy(std::chrono::seconds(20)));
  const std::string body = large_plan_body(300, 2, 60'000);
  auto in_flight = std::async(std::launch::async, [&server, &body] {
    return server.client(120).Post("/v1/plans", body, "application/json");
  });
  // A child process plans for real, so the plan must be large enough to be
  // still running; signal only once it is on the worker.
  auto probe = server.client(5);
  eventually([&] {
    auto metrics = probe.Get("/metrics");
    return metrics && metrics->body.find("gridsweep_workers_busy 1") != std::string::npos;
  });
  server.signal(SIGTERM);
  auto answer = in_flight.get();
  ASSERT_TRUE(answer) << "the in-flight plan is answered, not dropped";
  EXPECT_EQ(answer->status, 200);
  EXPECT_EQ(server.wait_exit(std::chrono::seconds(30)), 0);
}

TEST_F(Child, BadOptionExitsTwo) {
  TempDir dir;
  ChildServer server(dir.path(), {"--workers", "lots"});
  EXPECT_EQ(server.wait_exit(std::chrono::seconds(10)), 2);
}

}  // namespace
}  // namespace gridsweep::server::testing
