// --store and its password: where they come from and what wins.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "server/config.hpp"
#include "support.hpp"

namespace gridsweep::server::testing {
namespace {

EnvLookup env_of(const std::map<std::string, std::string>& values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}

ServerConfig parsed_or_fail(const std::vector<std::string>& args, const EnvLookup& env) {
  auto parsed = parse_serve_config(args, env);
  if (auto* error = std::get_if<std::string>(&parsed)) ADD_FAILURE() << *error;
  return std::holds_alternative<ServerConfig>(parsed) ? std::get<ServerConfig>(parsed) : ServerConfig{};
}

TEST(StoreConfig, TheDefaultIsTheSqliteFileInTheDataDir) {
  const ServerConfig config = parsed_or_fail({}, env_of({}));
  EXPECT_EQ(config.store, "");
  EXPECT_EQ(config.store_password, "");
  EXPECT_EQ(config.lease_ms, 30'000);
  EXPECT_FALSE(is_postgres_uri(config.store));
}

TEST(StoreConfig, TheUriAndPasswordComeFromTheEnvironmentAndTheFlagWins) {
  const ServerConfig config = parsed_or_fail(
      {"--store", "postgresql://app@db/plans", "--lease-ms", "1500"},
      env_of({{"GRIDSWEEP_STORE", "/var/lib/other.sqlite3"}, {"GRIDSWEEP_STORE_PASSWORD", "from-env"}}));
  EXPECT_EQ(config.store, "postgresql://app@db/plans");
  EXPECT_EQ(config.store_password, "from-env");
  EXPECT_EQ(config.lease_ms, 1500);
}

TEST(StoreConfig, APasswordFileGivesThePasswordWithoutItsNewline) {
  TempDir dir;
  const std::string file = dir.path() + "/password";
  std::ofstream(file) << "from-file\n";
  const ServerConfig config = parsed_or_fail(
      {}, env_of({{"GRIDSWEEP_STORE_PASSWORD_FILE", file}, {"GRIDSWEEP_STORE_PASSWORD", "env"}}));
  EXPECT_EQ(config.store_password, "from-file");
}

TEST(StoreConfig, BadValuesNameTheirFlag) {
  auto missing = parse_serve_config({"--store-password-file", "/nonexistent/password"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<std::string>(missing));
  EXPECT_NE(std::get<std::string>(missing).find("--store-password-file"), std::string::npos);
  auto short_lease = parse_serve_config({"--lease-ms", "10"}, env_of({}));
  ASSERT_TRUE(std::holds_alternative<std::string>(short_lease));
  EXPECT_NE(std::get<std::string>(short_lease).find("--lease-ms"), std::string::npos);
  auto empty = parse_serve_config({"--store", ""}, env_of({}));
  EXPECT_TRUE(std::holds_alternative<std::string>(empty));
}

}  // namespace
}  // namespace gridsweep::server::testing
