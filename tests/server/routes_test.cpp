// Every route and status of issue 3 over real loopback HTTP, each response
// checked against the schema /openapi.json gives for it.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <fstream>

#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

class Routes : public ::testing::Test {
 protected:
  Routes() : server_(test_config(dir_.path())) {}
  TempDir dir_;
  TestServer server_;
};

// A plan asks for more threads than --max-threads: the planner gets the cap.
TEST(PlanThreads, ARequestsThreadsAreCappedAtMaxThreads) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.max_threads = 2;
  std::atomic<int> seen{0};
  TestServer server(config,
                    [&seen](const Problem& problem, const PlanOptions& options, const Deadline& deadline) {
                      seen = options.threads;
                      return gridsweep::plan(problem, options, deadline);
                    });
  auto client = server.client();
  const std::string body = plan_body({"....", "...."}, {{0, 0}, {1, 3}}, {{"threads", 8}});
  auto answer = client.Post("/v1/plans", body, "application/json");
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 200) << answer->body;
  EXPECT_EQ(seen.load(), 2);
}

TEST_F(Routes, HealthAndReadiness) {
  auto client = server_.client();
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  expect_conforms(health->body, "Health");
  auto ready = client.Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  expect_conforms(ready->body, "Readiness");
}

TEST_F(Routes, SyncPlanIsAnsweredStoredAndListed) {
  auto client = server_.client();
  const std::string body = small_plan_body();
  auto answer = client.Post("/v1/plans", {{"X-Request-Id", "test-123"}}, body, "application/json");
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 200) << answer->body;
  EXPECT_EQ(answer->get_header_value("X-Request-Id"), "test-123");
  expect_conforms(answer->body, "PlanResponse");
  const json plan = json::parse(answer->body);
  EXPECT_EQ(plan_response_violation(body, plan), "");
  const std::string id = plan["id"];
  EXPECT_EQ(answer->get_header_value("Location"), "/v1/plans/" + id);

  auto stored = client.Get("/v1/plans/" + id);
  ASSERT_TRUE(stored);
  ASSERT_EQ(stored->status, 200);
  expect_conforms(stored->body, "PlanRecord");
  const json record = json::parse(stored->body);
  EXPECT_EQ(record["status"], "done");
  EXPECT_EQ(record["request"], json::parse(body));
  EXPECT_EQ(record["result"]["robots"], plan["robots"]);
  EXPECT_TRUE(record["finished_at"].is_string());

  auto listed = client.Get("/v1/plans?limit=5");
  ASSERT_TRUE(listed);
  ASSERT_EQ(listed->status, 200);
  expect_conforms(listed->body, "PlanList");
  const json list = json::parse(listed->body);
  ASSERT_EQ(list["plans"].size(), 1u);
  EXPECT_EQ(list["plans"][0]["id"], id);
  EXPECT_EQ(listed->body.find("\"path\""), std::string::npos) << "listings carry no paths";
}

TEST_F(Routes, ListIsNewestFirstAndHonoursLimit) {
  auto client = server_.client();
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) {
    auto answer = client.Post("/v1/plans", small_plan_body(), "application/json");
    ASSERT_TRUE(answer && answer->status == 200);
    ids.push_back(json::parse(answer->body)["id"]);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto listed = client.Get("/v1/plans?limit=2");
  ASSERT_TRUE(listed && listed->status == 200);
  const json list = json::parse(listed->body)["plans"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["id"], ids[2]);
  EXPECT_EQ(list[1]["id"], ids[1]);
  expect_problem_document(client.Get("/v1/plans?limit=0"), 400);
  expect_problem_document(client.Get("/v1/plans?limit=abc"), 400);
}

TEST_F(Routes, AsyncPlanIsAcceptedThenDone) {
  auto client = server_.client();
  const std::string body = small_plan_body();
  auto answer = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, body, "application/json");
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 202) << answer->body;
  expect_conforms(answer->body, "Accepted");
  const std::string id = json::parse(answer->body)["id"];
  EXPECT_EQ(answer->get_header_value("Location"), "/v1/plans/" + id);
  const json record = wait_finished(client, id);
  expect_conforms(record.dump(), "PlanRecord");
  ASSERT_EQ(record["status"], "done") << record.dump();
  EXPECT_EQ(plan_response_violation(body, record["result"]), "");
}

TEST_F(Routes, DeleteRemovesAPlan) {
  auto client = server_.client();
  auto answer = client.Post("/v1/plans", small_plan_body(), "application/json");
  ASSERT_TRUE(answer && answer->status == 200);
  const std::string id = json::parse(answer->body)["id"];
  auto deleted = client.Delete("/v1/plans/" + id);
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 204);
  expect_problem_document(client.Get("/v1/plans/" + id), 404);
  expect_problem_document(client.Delete("/v1/plans/" + id), 404);
}

TEST_F(Routes, ClientErrorsAreProblems) {
  auto client = server_.client();
  expect_problem_document(client.Post("/v1/plans", small_plan_body(), "text/plain"), 415);
  expect_problem_document(client.Post("/v1/plans", "{\"map\": ", "application/json"), 400);
  // A start on an obstacle: semantically invalid.
  auto invalid = client.Post("/v1/plans", plan_body({"..", ".#"}, {{1, 1}}), "application/json");
  expect_problem_document(invalid, 422);
  EXPECT_FALSE(json::parse(invalid->body)["errors"].empty());
  expect_problem_document(client.Get("/v1/plans/no-such-plan"), 404);
  expect_problem_document(client.Get("/v1/nothing"), 404);
  expect_problem_document(client.Get("/no-such-file.html"), 404);
  auto put = client.Put("/v1/plans", "{}", "application/json");
  expect_problem_document(put, 405);
  EXPECT_EQ(put->get_header_value("Allow"), "GET, HEAD, POST, OPTIONS");
}

TEST(RoutesLimits, BodyBeyondTheLimitIs413) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  config.max_body_bytes = 2048;
  TestServer server(config);
  auto answer = server.client().Post("/v1/plans", large_plan_body(64, 2, 1000), "application/json");
  expect_problem_document(answer, 413);
}

TEST_F(Routes, MetricsAreNamedAndCount) {
  auto client = server_.client();
  ASSERT_TRUE(client.Post("/v1/plans", small_plan_body(), "application/json"));
  ASSERT_TRUE(client.Get("/v1/plans/unknown"));
  const std::vector<std::string> needles = {
      "gridsweep_http_requests_total{method=\"POST\",route=\"/v1/plans\",status=\"200\"} 1",
      "gridsweep_http_requests_total{method=\"GET\",route=\"/v1/plans/{id}\",status=\"404\"} 1",
      "gridsweep_planning_duration_seconds_count 1",
      "gridsweep_planning_duration_seconds_bucket{le=\"+Inf\"} 1",
      "gridsweep_plans_total{outcome=\"done\"} 1",
      "gridsweep_queue_depth 0",
      "gridsweep_workers_busy 0",
      "gridsweep_workers 2"};
  // httplib logs (and so counts) a request just after its answer is sent,
  // so a scrape may trail the previous answer by a moment.
  std::string text;
  auto all_found = [&] {
    return std::all_of(needles.begin(), needles.end(),
                       [&](const auto& n) { return text.find(n) != std::string::npos; });
  };
  eventually([&] {
    auto metrics = client.Get("/metrics");
    if (!metrics || metrics->status != 200) return false;
    EXPECT_EQ(metrics->get_header_value("Content-Type").rfind("text/plain", 0), 0u);
    text = metrics->body;
    return all_found();
  });
  for (const auto& needle : needles)
    EXPECT_NE(text.find(needle), std::string::npos) << needle << "\n" << text;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    EXPECT_EQ(line.rfind("gridsweep_", 0), 0u) << line;
  }
}

TEST_F(Routes, OpenApiDocumentsEveryRoute) {
  auto answer = server_.client().Get("/openapi.json");
  ASSERT_TRUE(answer && answer->status == 200);
  const json document = json::parse(answer->body);
  EXPECT_EQ(document["openapi"].get<std::string>().rfind("3.", 0), 0u);
  for (const char* route : {"/v1/plans", "/v1/plans/{id}", "/v1/plans/{id}/repair", "/healthz", "/readyz",
                            "/metrics", "/openapi.json", "/"}) {
    EXPECT_TRUE(document["paths"].contains(route)) << route;
  }
}

TEST(RoutesWeb, ServesTheWebDirectorySafely) {
  TempDir dir;
  ServerConfig config = test_config(dir.path());
  std::filesystem::create_directories(config.web_dir + "/examples");
  std::ofstream(config.web_dir + "/index.html") << "<!doctype html><title>gridsweep</title>";
  std::ofstream(config.web_dir + "/app.js") << "console.log('hi');";
  std::ofstream(config.web_dir + "/style.css") << "body{}";
  std::ofstream(config.web_dir + "/examples/a.json") << "{}";
  std::ofstream(config.web_dir + "/.secret") << "token";
  std::ofstream(dir.path() + "/outside.txt") << "outside";
  TestServer server(config);
  auto client = server.client();
  auto index = client.Get("/");
  ASSERT_TRUE(index && index->status == 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("gridsweep"), std::string::npos);
  auto script = client.Get("/app.js");
  ASSERT_TRUE(script && script->status == 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(script->get_header_value("X-Content-Type-Options"), "nosniff");
  auto style = client.Get("/style.css");
  ASSERT_TRUE(style && style->status == 200);
  EXPECT_EQ(style->get_header_value("Content-Type"), "text/css; charset=utf-8");
  auto example = client.Get("/examples/a.json");
  ASSERT_TRUE(example && example->status == 200);
  EXPECT_EQ(example->get_header_value("Content-Type"), "application/json");
  expect_problem_document(client.Get("/.secret"), 404);
  // Traversal, raw and percent-encoded, never leaves the web directory.
  for (const char* target : {"/../outside.txt", "/%2e%2e/outside.txt", "/examples/../../outside.txt",
                             "/..%2foutside.txt", "/.secret"}) {
    const std::string reply =
        raw_exchange(server.port(), std::string("GET ") + target + " HTTP/1.1\r\nHost: x\r\n\r\n");
    EXPECT_EQ(reply.find("outside"), std::string::npos) << target;
    EXPECT_EQ(reply.find("token"), std::string::npos) << target;
    EXPECT_EQ(reply.find(" 200 "), std::string::npos) << target << "\n" << reply;
  }
}

TEST_F(Routes, InternalErrorsLeakNothing) {
  // Break the store under the running service: every handler that reads it
  // now throws, and the answer must be a bare problem document.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir_.path() + "/plans.sqlite3").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DROP TABLE plans", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  auto answer = server_.client().Get("/v1/plans/anything");
  expect_problem_document(answer, 500);
  EXPECT_EQ(answer->body.find("sqlite"), std::string::npos);
  EXPECT_EQ(answer->body.find("no such table"), std::string::npos);
  EXPECT_FALSE(answer->has_header("EXCEPTION_WHAT"));
}

}  // namespace
}  // namespace gridsweep::server::testing
