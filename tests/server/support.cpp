#include "support.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <csignal>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

#include "api/openapi.hpp"
#include "tests/support/map_regions.hpp"

namespace gridsweep::server::testing {

using nlohmann::json;

TempDir::TempDir() {
  std::random_device random;
  auto base =
      std::filesystem::temp_directory_path() / fmt::format("gridsweep-test-{:08x}{:08x}", random(), random());
  std::filesystem::create_directories(base);
  path_ = base.string();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

ServerConfig test_config(const std::string& data_dir) {
  ServerConfig config;
  config.host = "127.0.0.1";
  config.port = 0;
  config.workers = 2;
  config.queue = 16;
  config.data_dir = data_dir;
  config.grace_ms = 5000;
  config.web_dir = data_dir + "/web";
  spdlog::set_level(spdlog::level::warn);
  return resolve_defaults(config, "");
}

TestServer::TestServer(ServerConfig config, api::Planner planner) : config_(std::move(config)) {
  plans_ = std::make_unique<PlanService>(config_, metrics_, std::move(planner));
  http_ = std::make_unique<HttpService>(config_, *plans_, metrics_);
  port_ = http_->bind();
  if (port_ <= 0) throw std::runtime_error("test server cannot bind");
  listener_ = std::thread([this] { http_->listen(); });
  plans_->start();
}

TestServer::~TestServer() {
  if (!stopped_) drain(std::chrono::milliseconds(0));
}

void TestServer::drain(std::chrono::milliseconds grace) {
  stopped_ = true;
  plans_->drain(grace);
  http_->stop();
  listener_.join();
}

httplib::Client TestServer::client(int read_timeout_s) const {
  httplib::Client client("127.0.0.1", port_);
  client.set_read_timeout(read_timeout_s, 0);
  client.set_connection_timeout(5, 0);
  return client;
}

struct HeldPlanner::Latch {
  std::mutex mutex;
  std::condition_variable changed;
  int started = 0;
  bool released = false;
};

HeldPlanner::HeldPlanner() : latch_(std::make_shared<Latch>()) {}

api::Planner HeldPlanner::planner() const {
  return [latch = latch_](const Problem& problem, const PlanOptions& options, const Deadline& deadline) {
    std::unique_lock lock(latch->mutex);
    ++latch->started;
    latch->changed.notify_all();
    // A cancellation sets a flag and signals nothing, so the wait wakes
    // every millisecond to look at the deadline.
    while (!latch->released) {
      latch->changed.wait_for(lock, std::chrono::milliseconds(1));
      if (!latch->released) deadline.check();
    }
    lock.unlock();
    return gridsweep::plan(problem, options, deadline);
  };
}

bool HeldPlanner::wait_started(int count, std::chrono::milliseconds limit) const {
  std::unique_lock lock(latch_->mutex);
  return latch_->changed.wait_for(lock, limit, [&] { return latch_->started >= count; });
}

void HeldPlanner::release() const {
  std::lock_guard lock(latch_->mutex);
  latch_->released = true;
  latch_->changed.notify_all();
}

bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

json wait_finished(httplib::Client& client, const std::string& id, std::chrono::milliseconds limit) {
  json record;
  eventually(
      [&] {
        auto answer = client.Get("/v1/plans/" + id);
        if (!answer || answer->status != 200) return false;
        record = json::parse(answer->body);
        return record["status"] == "done" || record["status"] == "failed";
      },
      limit);
  return record;
}

std::string binary_path() {
#ifdef GRIDSWEEP_BINARY
  return GRIDSWEEP_BINARY;
#else
  return "";
#endif
}

bool have_binary() { return !binary_path().empty() && std::filesystem::exists(binary_path()); }

int free_port() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t length = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length);
  ::close(fd);
  return ntohs(addr.sin_port);
}

ChildServer::ChildServer(const std::string& data_dir, std::vector<std::string> extra_args) {
  port_ = free_port();
  std::vector<std::string> args = {binary_path(),         "serve",      "--host", "127.0.0.1", "--port",
                                   std::to_string(port_), "--data-dir", data_dir};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  pid_ = ::fork();
  if (pid_ == 0) {
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
}

ChildServer::~ChildServer() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

httplib::Client ChildServer::client(int read_timeout_s) const {
  httplib::Client client("127.0.0.1", port_);
  client.set_read_timeout(read_timeout_s, 0);
  client.set_connection_timeout(2, 0);
  return client;
}

void ChildServer::signal(int number) { ::kill(pid_, number); }

int ChildServer::wait_exit(std::chrono::milliseconds limit) {
  int status = 0;
  if (!eventually([&] { return ::waitpid(pid_, &status, WNOHANG) == pid_; }, limit)) return -1;
  pid_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

bool ChildServer::wait_healthy(std::chrono::milliseconds limit) const {
  return eventually(
      [this] {
        auto answer = client(2).Get("/readyz");
        return answer && answer->status == 200;
      },
      limit);
}

std::string plan_body(const std::vector<std::string>& rows, const std::vector<std::pair<int, int>>& starts,
                      const json& options) {
  json robots = json::array();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    robots.push_back({{"id", testing_support::numbered_robot_id(static_cast<int>(i) + 1)},
                      {"start", {starts[i].first, starts[i].second}}});
  }
  json body = {{"map", {{"rows", rows.size()}, {"cols", rows.front().size()}, {"cells", rows}}},
               {"robots", robots}};
  if (!options.empty()) body["options"] = options;
  return body.dump();
}

std::string small_plan_body() {
  return plan_body({"........", "..##....", "..##....", "........", "......#.", "........"},
                   {{0, 0}, {5, 7}});
}

std::string large_plan_body(int side, int robots, int timeout_ms) {
  std::vector<std::string> rows(static_cast<std::size_t>(side),
                                std::string(static_cast<std::size_t>(side), '.'));
  const std::vector<std::pair<int, int>> corners = {
      {0, 0}, {side - 1, side - 1}, {0, side - 1}, {side - 1, 0}};
  std::vector<std::pair<int, int>> starts(corners.begin(), corners.begin() + std::min(robots, 4));
  return plan_body(rows, starts, {{"timeout_ms", timeout_ms}});
}

int open_socket(int port) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::string raw_exchange(int port, const std::string& bytes, std::chrono::milliseconds limit) {
  int fd = open_socket(port);
  if (fd < 0) return "";
  ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  std::string reply;
  const auto until = std::chrono::steady_clock::now() + limit;
  char buffer[65536];
  for (;;) {
    auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd poll_fd{fd, POLLIN, 0};
    if (::poll(&poll_fd, 1, static_cast<int>(left.count())) <= 0) break;
    ssize_t got = ::recv(fd, buffer, sizeof buffer, 0);
    if (got <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return reply;
}

namespace {

const json& openapi() {
  static const json document = json::parse(api::openapi_document());
  return document;
}

bool has_type(const json& value, const std::string& type) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "integer") return value.is_number_integer();
  if (type == "number") return value.is_number();
  if (type == "boolean") return value.is_boolean();
  if (type == "null") return value.is_null();
  return false;
}

void check(const json& value, const json& schema, const std::string& where,
           std::vector<std::string>& errors) {
  if (schema.contains("$ref")) {
    const std::string ref = schema["$ref"];
    const std::string name = ref.substr(ref.rfind('/') + 1);
    return check(value, openapi()["components"]["schemas"][name], where, errors);
  }
  if (schema.contains("allOf")) {
    for (const auto& part : schema["allOf"]) check(value, part, where, errors);
  }
  if (schema.contains("type")) {
    std::vector<std::string> types;
    if (schema["type"].is_array()) {
      for (const auto& t : schema["type"]) types.push_back(t);
    } else {
      types.push_back(schema["type"]);
    }
    bool matches = false;
    for (const auto& t : types) matches = matches || has_type(value, t);
    if (!matches) {
      errors.push_back(where + ": expected " + schema["type"].dump() + ", got " + value.type_name());
      return;
    }
  }
  if (schema.contains("enum") &&
      std::find(schema["enum"].begin(), schema["enum"].end(), value) == schema["enum"].end()) {
    errors.push_back(where + ": " + value.dump() + " is not one of " + schema["enum"].dump());
  }
  if (value.is_object()) {
    const json required = schema.value("required", json::array());
    for (const auto& name : required) {
      if (!value.contains(name.get<std::string>()))
        errors.push_back(where + ": missing required " + name.dump());
    }
    const json properties = schema.value("properties", json::object());
    for (const auto& [name, property] : properties.items()) {
      if (value.contains(name)) check(value[name], property, where + "/" + name, errors);
    }
  }
  if (value.is_array() && schema.contains("items")) {
    for (std::size_t i = 0; i < value.size(); ++i)
      check(value[i], schema["items"], where + "/" + std::to_string(i), errors);
  }
}

}  // namespace

std::vector<std::string> schema_errors(const json& value, const std::string& schema_name) {
  std::vector<std::string> errors;
  if (!openapi()["components"]["schemas"].contains(schema_name)) return {"no schema " + schema_name};
  check(value, openapi()["components"]["schemas"][schema_name], "", errors);
  return errors;
}

std::string plan_response_violation(const std::string& request_body, const json& response) {
  const json request = json::parse(request_body);
  const auto& cells = request["map"]["cells"];
  const int rows = request["map"]["rows"];
  const int cols = request["map"]["cols"];
  auto is_free = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < rows && c < cols &&
           cells[static_cast<std::size_t>(r)].get<std::string>()[static_cast<std::size_t>(c)] == '.';
  };
  const auto& assignment = response.at("assignment");
  const auto& robots = response.at("robots");
  if (robots.size() != request["robots"].size()) return "robot count differs from the request";
  std::set<std::pair<int, int>> visited;
  int llp = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const auto& path = robots[i].at("path");
    if (path.empty() || path.front() != request["robots"][i]["start"])
      return "robot " + std::to_string(i) + " path does not begin at its start";
    if (robots[i].at("length").get<std::size_t>() != path.size())
      return "robot " + std::to_string(i) + " length differs from its path";
    llp = std::max(llp, static_cast<int>(path.size()));
    for (std::size_t s = 0; s < path.size(); ++s) {
      const int r = path[s][0];
      const int c = path[s][1];
      if (!is_free(r, c)) return fmt::format("robot {} step {} at [{}, {}] is not a free cell", i, s, r, c);
      if (assignment[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] != static_cast<int>(i)) {
        return fmt::format("robot {} step {} leaves its sub-area at [{}, {}]", i, s, r, c);
      }
      if (s > 0 && std::abs(r - path[s - 1][0].get<int>()) + std::abs(c - path[s - 1][1].get<int>()) != 1) {
        return fmt::format("robot {} jumps at step {}", i, s);
      }
      visited.insert({r, c});
    }
  }
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (is_free(r, c) && !visited.count({r, c}))
        return fmt::format("free cell [{}, {}] is never visited", r, c);
    }
  }
  if (response.at("metrics").at("llp") != llp) return "metrics.llp is not the longest path";
  return "";
}

void expect_conforms(const std::string& body, const std::string& schema_name) {
  const auto errors = schema_errors(nlohmann::json::parse(body), schema_name);
  EXPECT_TRUE(errors.empty()) << schema_name << ": " << (errors.empty() ? "" : errors.front()) << "\n"
                              << body.substr(0, 400);
}

void expect_problem_document(const httplib::Result& answer, int status) {
  ASSERT_TRUE(answer) << "no answer";
  EXPECT_EQ(answer->status, status) << answer->body;
  EXPECT_EQ(answer->get_header_value("Content-Type"), "application/problem+json");
  expect_conforms(answer->body, "Problem");
  EXPECT_EQ(nlohmann::json::parse(answer->body)["status"], status);
}

}  // namespace gridsweep::server::testing
