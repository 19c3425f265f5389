#pragma once

#include <httplib.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "api/run_request.hpp"
#include "server/config.hpp"
#include "server/http_server.hpp"
#include "server/metrics.hpp"
#include "server/plan_service.hpp"

namespace gridsweep::server::testing {

/// A fresh directory under the system temp dir, removed at the end.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The whole service in this process, on a free loopback port.
class TestServer {
 public:
  explicit TestServer(ServerConfig config, api::Planner planner = gridsweep::plan);
  ~TestServer();
  int port() const { return port_; }
  httplib::Client client(int read_timeout_s = 60) const;
  /// What SIGTERM does: drain, then stop listening.
  void drain(std::chrono::milliseconds grace);
  PlanService& plans() { return *plans_; }

 private:
  ServerConfig config_;
  Metrics metrics_;
  std::unique_ptr<PlanService> plans_;
  std::unique_ptr<HttpService> http_;
  std::thread listener_;
  int port_ = -1;
  bool stopped_ = false;
};

/// A planner that holds every plan it is given until release(), so a test
/// has a plan still running for as long as it needs one, whatever the
/// machine's speed. A held plan stops as the real planner does when its
/// deadline passes or it is cancelled (DeadlineExceeded); released plans
/// run on the real planner. Copies share one latch.
class HeldPlanner {
 public:
  HeldPlanner();
  api::Planner planner() const;
  /// True once `count` plans have reached the planner, false after `limit`.
  bool wait_started(int count = 1, std::chrono::milliseconds limit = std::chrono::seconds(30)) const;
  void release() const;

 private:
  struct Latch;
  std::shared_ptr<Latch> latch_;
};

/// Asks `condition` every few milliseconds until it holds (true) or
/// `limit` passes (false): for what the service does just after an answer.
bool eventually(const std::function<bool()>& condition,
                std::chrono::milliseconds limit = std::chrono::seconds(30));

/// The record of plan `id` once it is done or failed; the last one seen
/// when `limit` passes first.
nlohmann::json wait_finished(httplib::Client& client, const std::string& id,
                             std::chrono::milliseconds limit = std::chrono::seconds(30));

/// Defaults for tests: loopback, a free port, small pools, quiet logs.
ServerConfig test_config(const std::string& data_dir);

/// The `gridsweep serve` binary as a child process.
class ChildServer {
 public:
  ChildServer(const std::string& data_dir, std::vector<std::string> extra_args = {});
  ~ChildServer();
  int port() const { return port_; }
  httplib::Client client(int read_timeout_s = 60) const;
  void signal(int number);
  /// The exit status after a signal or exit; -1 when it did not end in time.
  int wait_exit(std::chrono::milliseconds limit);
  bool wait_healthy(std::chrono::milliseconds limit) const;

 private:
  pid_t pid_ = -1;
  int port_ = -1;
};
/// A loopback port nothing listens on right now.
int free_port();
bool have_binary();
std::string binary_path();

/// A request body: a map drawn in ASCII ('.' free, '#' obstacle) and robot
/// starts.
std::string plan_body(const std::vector<std::string>& rows, const std::vector<std::pair<int, int>>& starts,
                      const nlohmann::json& options = nlohmann::json::object());
/// A small map every plan test can use.
std::string small_plan_body();
/// An open square map with up to 4 robots in its corners; planning it
/// takes a while when `side` is large.
std::string large_plan_body(int side, int robots, int timeout_ms);

/// Sends raw bytes to the port and reads what comes back until the peer
/// closes or `limit` passes.
std::string raw_exchange(int port, const std::string& bytes,
                         std::chrono::milliseconds limit = std::chrono::seconds(5));
/// An open TCP connection to the port (-1 on failure).
int open_socket(int port);

/// Checks a JSON value against a schema of the OpenAPI document: $ref,
/// allOf, type, enum, required, properties, items. Empty means it conforms.
std::vector<std::string> schema_errors(const nlohmann::json& value, const std::string& schema_name);

/// Expects the JSON text `body` to conform to the schema `schema_name`.
void expect_conforms(const std::string& body, const std::string& schema_name);
/// Expects a problem document (application/problem+json, schema Problem)
/// with this status.
void expect_problem_document(const httplib::Result& answer, int status);

/// The reason a plan response breaks a rule of DESIGN.md, empty when valid.
std::string plan_response_violation(const std::string& request_body, const nlohmann::json& response);

}  // namespace gridsweep::server::testing
