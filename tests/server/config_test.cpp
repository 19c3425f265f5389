#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <thread>

#include "server/config.hpp"

namespace gridsweep::server {
namespace {

EnvLookup env_of(std::map<std::string, std::string> values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}

TEST(ServeConfig, DefaultsAreSafe) {
  auto parsed = parse_serve_config({}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(parsed));
  const auto& config = std::get<ServerConfig>(parsed);
  EXPECT_EQ(config.port, 8080);
  EXPECT_EQ(config.host, "0.0.0.0");
  EXPECT_FALSE(config.behind_proxy);
  EXPECT_GT(config.max_body_bytes, 0u);
  EXPECT_LE(config.limits.default_timeout_ms, config.limits.max_timeout_ms);
}

TEST(ServeConfig, FlagWinsOverEnvironmentWhichWinsOverDefault) {
  auto parsed =
      parse_serve_config({"--port", "9001", "--workers=3"}, env_of({{"GRIDSWEEP_PORT", "9000"},
                                                                    {"GRIDSWEEP_QUEUE", "7"},
                                                                    {"GRIDSWEEP_DATA_DIR", "/tmp/x"},
                                                                    {"GRIDSWEEP_BEHIND_PROXY", "true"}}));
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(parsed)) << std::get<std::string>(parsed);
  const auto& config = std::get<ServerConfig>(parsed);
  EXPECT_EQ(config.port, 9001);
  EXPECT_EQ(config.workers, 3);
  EXPECT_EQ(config.queue, 7);
  EXPECT_EQ(config.data_dir, "/tmp/x");
  EXPECT_TRUE(config.behind_proxy);
}

TEST(ServeConfig, EveryLimitHasAFlag) {
  auto parsed = parse_serve_config(
      {"--max-body-bytes", "2048", "--max-cells", "100", "--max-map-pixels", "4096", "--max-robots", "5",
       "--timeout-ms", "10", "--max-timeout-ms", "20", "--max-json-depth", "8", "--host", "127.0.0.1",
       "--log-format", "json", "--behind-proxy"},
      env_of({}));
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(parsed)) << std::get<std::string>(parsed);
  const auto& config = std::get<ServerConfig>(parsed);
  EXPECT_EQ(config.max_body_bytes, 2048u);
  EXPECT_EQ(config.limits.max_cells, 100);
  EXPECT_EQ(config.limits.max_map_pixels, 4096);
  EXPECT_EQ(config.limits.max_robots, 5);
  EXPECT_EQ(config.limits.default_timeout_ms, 10);
  EXPECT_EQ(config.limits.max_timeout_ms, 20);
  EXPECT_EQ(config.limits.max_depth, 8);
  EXPECT_EQ(config.log_format, LogFormat::kJson);
  EXPECT_TRUE(config.behind_proxy);
}

TEST(ServeConfig, BadValuesNameTheFlag) {
  auto port = parse_serve_config({"--port", "99999"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<std::string>(port));
  EXPECT_NE(std::get<std::string>(port).find("--port"), std::string::npos);
  auto env = parse_serve_config({}, env_of({{"GRIDSWEEP_WORKERS", "many"}}));
  ASSERT_TRUE(std::holds_alternative<std::string>(env));
  EXPECT_NE(std::get<std::string>(env).find("GRIDSWEEP_WORKERS"), std::string::npos);
  auto unknown = parse_serve_config({"--prot", "1"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<std::string>(unknown));
  EXPECT_NE(std::get<std::string>(unknown).find("--prot"), std::string::npos);
  auto missing = parse_serve_config({"--port"}, env_of({}));
  EXPECT_TRUE(std::holds_alternative<std::string>(missing));
  auto inverted = parse_serve_config({"--timeout-ms", "50", "--max-timeout-ms", "10"}, env_of({}));
  EXPECT_TRUE(std::holds_alternative<std::string>(inverted));
}

TEST(ServeConfig, AutoValuesAreResolved) {
  ServerConfig config;
  config.web_dir = "";
  ServerConfig resolved = resolve_defaults(config, "/nonexistent/bin/gridsweep");
  EXPECT_GE(resolved.workers, 1);
  EXPECT_GT(resolved.http_threads, resolved.workers + resolved.queue);
  EXPECT_EQ(resolved.web_dir, GRIDSWEEP_SOURCE_WEB_DIR);
}

// Workers x threads a plan may use never exceeds the cores unless the
// operator says so: one worker a core leaves each plan one thread.
TEST(ServeConfig, ThreadsAPlanMayUseFollowTheWorkers) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ServerConfig one_a_core;
  EXPECT_EQ(resolve_defaults(one_a_core, "/nonexistent/bin/gridsweep").max_threads, 1);
  ServerConfig one_worker;
  one_worker.workers = 1;
  EXPECT_EQ(resolve_defaults(one_worker, "/nonexistent/bin/gridsweep").max_threads, cores);
  auto parsed = parse_serve_config({"--max-threads", "4"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<ServerConfig>(parsed)) << std::get<std::string>(parsed);
  EXPECT_EQ(std::get<ServerConfig>(parsed).max_threads, 4);
  auto too_many = parse_serve_config({"--max-threads", "65"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<std::string>(too_many));
  EXPECT_NE(std::get<std::string>(too_many).find("--max-threads"), std::string::npos);
}

}  // namespace
}  // namespace gridsweep::server
