// Several `gridsweep serve` processes on one PostgreSQL database, as
// replicas behind a load balancer: any replica answers any route, async
// plans are one queue, and a replica killed with SIGKILL loses no plan.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <random>
#include <regex>

#include "postgres_instance.hpp"
#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

using nlohmann::json;

// Short, so that a killed replica's plan comes back within the test.
constexpr const char* kLeaseMs = "1500";

long metric(httplib::Client& client, const std::string& name) {
  auto answer = client.Get("/metrics");
  if (!answer || answer->status != 200) return -1;
  const std::regex line("(^|\n)" + std::regex_replace(name, std::regex(R"([{}"])"), R"(\$&)") + R"( (\d+))");
  std::smatch match;
  if (!std::regex_search(answer->body, match, line)) return -1;
  return std::stol(match[2]);
}

class Replicas : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_binary()) GTEST_SKIP() << "the gridsweep binary is not built";
    server_ = PostgresInstance::get();
    if (server_ == nullptr) GTEST_SKIP() << "SKIPPED, NOT TESTED: " << PostgresInstance::skip_reason();
    uri_ = server_->create_database();
    // The children inherit it: the password never appears in an argument.
    setenv("GRIDSWEEP_STORE_PASSWORD", server_->password().c_str(), 1);
  }

  std::unique_ptr<ChildServer> replica(const std::string& workers = "1") {
    auto child = std::make_unique<ChildServer>(
        dir_.path(), std::vector<std::string>{"--store", uri_, "--lease-ms", kLeaseMs, "--workers", workers});
    EXPECT_TRUE(child->wait_healthy(std::chrono::seconds(30))) << "a replica did not become ready";
    return child;
  }

  std::string submit_async(httplib::Client& client, const std::string& body) {
    auto answer = client.Post("/v1/plans", {{"Prefer", "respond-async"}}, body, "application/json");
    if (!answer || answer->status != 202) return "";
    return json::parse(answer->body)["id"];
  }

  std::string status_of(httplib::Client& client, const std::string& id) {
    auto answer = client.Get("/v1/plans/" + id);
    if (!answer) return "unreachable";
    if (answer->status == 404) return "gone";
    return json::parse(answer->body)["status"];
  }

  PostgresInstance* server_ = nullptr;
  std::string uri_;
  TempDir dir_;
};

TEST_F(Replicas, APlanMadeOnOneIsReadListedExportedAndDeletedOnTheOthers) {
  auto a = replica();
  auto b = replica();
  auto c = replica();
  auto on_a = a->client();
  auto on_b = b->client();
  auto on_c = c->client();
  const std::string body = small_plan_body();
  auto made = on_a.Post("/v1/plans", body, "application/json");
  ASSERT_TRUE(made && made->status == 200);
  const std::string id = json::parse(made->body)["id"];
  auto read = on_b.Get("/v1/plans/" + id);
  ASSERT_TRUE(read && read->status == 200);
  const json record = json::parse(read->body);
  EXPECT_EQ(record["status"], "done");
  EXPECT_EQ(plan_response_violation(body, record["result"]), "");
  auto listed = on_c.Get("/v1/plans?limit=5");
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_EQ(json::parse(listed->body)["plans"][0]["id"], id);
  auto exported = on_c.Get("/v1/plans/" + id + "/export?format=csv");
  ASSERT_TRUE(exported);
  EXPECT_EQ(exported->status, 200) << exported->body.substr(0, 300);
  auto deleted = on_b.Delete("/v1/plans/" + id);
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 204);
  EXPECT_EQ(status_of(on_a, id), "gone");
  EXPECT_EQ(status_of(on_c, id), "gone");
  EXPECT_NE(metric(on_a, "gridsweep_shared_queue_depth"), -1) << "the shared queue depth is exported";
}

TEST_F(Replicas, AnAsyncPlanSubmittedToOneIsDoneForAll) {
  auto a = replica();
  auto b = replica();
  auto on_a = a->client();
  auto on_b = b->client();
  std::vector<std::string> ids;
  for (int i = 0; i < 10; ++i) {
    const std::string id = submit_async(i % 2 == 0 ? on_a : on_b, small_plan_body());
    ASSERT_FALSE(id.empty());
    ids.push_back(id);
  }
  for (const auto& id : ids) {
    const json record = wait_finished(on_b, id);
    EXPECT_EQ(record["status"], "done") << record.dump().substr(0, 300);
    EXPECT_EQ(plan_response_violation(small_plan_body(), record["result"]), "");
  }
}

TEST_F(Replicas, ADeleteOnOneCancelsThePlanAnotherRuns) {
  auto a = replica();
  auto on_a = a->client();
  const std::string id = submit_async(on_a, large_plan_body(400, 2, 120'000));
  ASSERT_FALSE(id.empty());
  ASSERT_TRUE(eventually([&] { return status_of(on_a, id) == "running"; })) << status_of(on_a, id);
  auto b = replica();
  auto on_b = b->client();
  auto deleted = on_b.Delete("/v1/plans/" + id);
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 204);
  EXPECT_TRUE(eventually([&] { return metric(on_a, R"(gridsweep_plans_total{outcome="cancelled"})") == 1; },
                         std::chrono::seconds(10)))
      << "the replica running it stops planning: " << on_a.Get("/metrics")->body;
  EXPECT_TRUE(eventually([&] { return metric(on_a, "gridsweep_workers_busy") == 0; }));
  EXPECT_EQ(status_of(on_a, id), "gone");
}

TEST_F(Replicas, AKilledReplicasPlanIsPlannedByAnotherOnceItsLeaseExpires) {
  const std::string body = large_plan_body(400, 2, 120'000);
  std::string id;
  {
    auto a = replica();
    auto on_a = a->client();
    id = submit_async(on_a, body);
    ASSERT_FALSE(id.empty());
    ASSERT_TRUE(eventually([&] { return status_of(on_a, id) == "running"; })) << "caught while it runs";
    a->signal(SIGKILL);
    EXPECT_EQ(a->wait_exit(std::chrono::seconds(10)), 128 + SIGKILL);
  }
  auto b = replica();
  auto on_b = b->client();
  const json record = wait_finished(on_b, id, std::chrono::seconds(150));
  ASSERT_EQ(record["status"], "done") << record.dump().substr(0, 300);
  EXPECT_EQ(plan_response_violation(body, record["result"]), "");
  EXPECT_EQ(metric(on_b, R"(gridsweep_plans_total{outcome="done"})"), 1);
}

TEST_F(Replicas, PlansSurviveReplicasKilledAtRandom) {
  constexpr int kPlans = 500;
  std::vector<std::unique_ptr<ChildServer>> replicas;
  replicas.reserve(3);
  for (int i = 0; i < 3; ++i) replicas.push_back(replica());
  std::vector<std::string> ids;
  ids.reserve(kPlans);
  std::mt19937 random(21);
  // Submissions go to a random replica; every 40 plans one replica, chosen
  // at random, is killed and started again, while plans run on all three.
  for (int i = 0; i < kPlans; ++i) {
    if (i % 40 == 39) {
      const std::size_t victim = random() % replicas.size();
      replicas[victim]->signal(SIGKILL);
      replicas[victim]->wait_exit(std::chrono::seconds(10));
      replicas[victim] = replica();
    }
    const auto& target = replicas[random() % replicas.size()];
    auto client = target->client();
    const std::string id = submit_async(client, small_plan_body());
    ASSERT_FALSE(id.empty()) << "plan " << i << " was refused";
    ids.push_back(id);
  }
  auto client = replicas[0]->client();
  int done = 0;
  for (const auto& id : ids) {
    const json record = wait_finished(client, id, std::chrono::seconds(60));
    EXPECT_EQ(record["status"], "done") << id << " " << record.dump().substr(0, 200);
    EXPECT_EQ(record["result"]["id"], id);
    if (record["status"] == "done") ++done;
  }
  EXPECT_EQ(done, kPlans) << "every acknowledged plan ends done, none lost";
  // The gauge is refreshed once a second.
  EXPECT_TRUE(eventually([&] { return metric(client, "gridsweep_shared_queue_depth") == 0; }));
}

TEST_F(Replicas, ReadinessFollowsTheDatabaseAndComesBackByItself) {
  auto a = replica();
  auto on_a = a->client(5);
  const std::string before = submit_async(on_a, small_plan_body());
  ASSERT_FALSE(before.empty());
  ASSERT_EQ(wait_finished(on_a, before)["status"], "done");
  // A plan running while the database goes away cannot be stored; its
  // lease runs out and it is planned again once the database is back.
  const std::string body = large_plan_body(400, 2, 120'000);
  const std::string running = submit_async(on_a, body);
  ASSERT_FALSE(running.empty());
  ASSERT_TRUE(eventually([&] { return status_of(on_a, running) == "running"; }));
  ASSERT_TRUE(server_->stop());
  EXPECT_TRUE(eventually([&] {
    auto ready = on_a.Get("/readyz");
    return ready && ready->status == 503;
  })) << "not ready while the database is down";
  auto healthy = on_a.Get("/healthz");
  ASSERT_TRUE(healthy);
  EXPECT_EQ(healthy->status, 200) << "the process itself is healthy";
  auto refused = on_a.Post("/v1/plans", {{"Prefer", "respond-async"}}, small_plan_body(), "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503);
  auto unreadable = on_a.Get("/v1/plans/" + before);
  ASSERT_TRUE(unreadable);
  EXPECT_EQ(unreadable->status, 503) << "a read waits for the store too, with Retry-After";
  EXPECT_EQ(unreadable->get_header_value("Retry-After"), "1");
  ASSERT_TRUE(server_->start());
  EXPECT_TRUE(eventually([&] {
    auto ready = on_a.Get("/readyz");
    return ready && ready->status == 200;
  })) << "ready again without a restart";
  EXPECT_EQ(status_of(on_a, before), "done") << "no plan lost";
  const json replanned = wait_finished(on_a, running, std::chrono::seconds(120));
  EXPECT_EQ(replanned["status"], "done") << replanned.dump().substr(0, 300);
  EXPECT_EQ(plan_response_violation(body, replanned["result"]), "");
  const std::string after = submit_async(on_a, small_plan_body());
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(wait_finished(on_a, after)["status"], "done");
}

TEST_F(Replicas, AReplicaStartedBeforeTheDatabaseWaitsForIt) {
  ASSERT_TRUE(server_->stop());
  ChildServer early(dir_.path(), {"--store", uri_, "--lease-ms", kLeaseMs, "--workers", "1"});
  auto client = early.client(5);
  EXPECT_TRUE(eventually([&] {
    auto healthy = client.Get("/healthz");
    return healthy && healthy->status == 200;
  })) << "it listens and is healthy";
  auto ready = client.Get("/readyz");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 503);
  ASSERT_TRUE(server_->start());
  EXPECT_TRUE(early.wait_healthy(std::chrono::seconds(30))) << "ready once the database is up";
  const std::string id = submit_async(client, small_plan_body());
  ASSERT_FALSE(id.empty());
  EXPECT_EQ(wait_finished(client, id)["status"], "done");
}

TEST_F(Replicas, ThePasswordCanComeFromAFileAndIsNeverLogged) {
  unsetenv("GRIDSWEEP_STORE_PASSWORD");
  const std::string file = dir_.path() + "/password";
  std::ofstream(file) << server_->password() << "\n";
  const std::string log = dir_.path() + "/log";
  // The URI carries a wrong password too: the file's one wins, and neither
  // is shown.
  std::string with_secret = uri_;
  with_secret.replace(with_secret.find("gridsweep@"), 10, "gridsweep:in-uri-secret@");
  pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string port = std::to_string(free_port());
    execl(binary_path().c_str(), binary_path().c_str(), "serve", "--host", "127.0.0.1", "--port",
          port.c_str(), "--store", with_secret.c_str(), "--store-password-file", file.c_str(), nullptr);
    _exit(127);
  }
  std::string text;
  EXPECT_TRUE(eventually([&] {
    std::ifstream in(log);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return text.find("listening") != std::string::npos;
  })) << text;
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);
  std::ifstream in(log);
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find(server_->password()), std::string::npos) << text;
  EXPECT_EQ(text.find("in-uri-secret"), std::string::npos) << text;
  EXPECT_NE(text.find("gridsweep:***@"), std::string::npos) << text;
}

}  // namespace
}  // namespace gridsweep::server::testing
