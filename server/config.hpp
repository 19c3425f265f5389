#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "api/request.hpp"

namespace gridsweep::server {

enum class LogFormat { kPlain, kJson };

/// Everything `gridsweep serve` can be told, each with a safe default.
struct ServerConfig {
  std::string host = "0.0.0.0";
  int port = 8080;
  int workers = 0;  ///< planning threads; 0: one per core
  /// Threads one plan's refinement may use (options.threads is capped to
  /// it); 0: the cores left to each worker, so workers x threads never
  /// exceeds the cores.
  int max_threads = 0;
  int queue = 64;  ///< planning jobs waiting for a worker
  std::size_t max_body_bytes = 4 * 1024 * 1024;
  api::RequestLimits limits;  ///< max cells, robots, timeouts, JSON depth
  std::string data_dir = "gridsweep-data";
  /// Where plans live: a SQLite file path, or a postgresql:// URI shared by
  /// replicas; empty: data_dir/plans.sqlite3.
  std::string store;
  /// The PostgreSQL password, from GRIDSWEEP_STORE_PASSWORD or the file
  /// --store-password-file names; never logged.
  std::string store_password;
  int lease_ms = 30'000;      ///< how long a claimed async plan stays with a replica unrenewed
  int store_connections = 8;  ///< PostgreSQL connections a replica opens at most
  std::string web_dir;        ///< empty: the installed or source-tree web/
  int http_threads = 0;       ///< 0: enough for workers + queue + hostile sockets
  int backlog = 1024;
  int read_timeout_ms = 5000;
  int keep_alive_s = 2;
  int grace_ms = 10'000;  ///< how long a drain waits for in-flight plans
  int retention_count = 10'000;
  int retention_days = 30;
  LogFormat log_format = LogFormat::kPlain;
  bool behind_proxy = false;  ///< keep-alive only when a proxy normalises requests
  /// Origins a browser page may call the API from (CORS); empty: none, the
  /// default, as no header is then sent. "*" allows any origin.
  std::vector<std::string> cors_origins;
};

/// Reads a variable of the environment; empty optional when unset.
using EnvLookup = std::function<std::optional<std::string>(const std::string& name)>;
EnvLookup process_environment();

/// Flags (`--port 9000` or `--port=9000`) win over GRIDSWEEP_* variables,
/// which win over defaults. An error is one sentence naming the flag.
std::variant<ServerConfig, std::string> parse_serve_config(const std::vector<std::string>& args,
                                                           const EnvLookup& env);

/// True when `store` names a PostgreSQL database rather than a SQLite file.
bool is_postgres_uri(const std::string& store);

/// The worker count, HTTP threads and web dir after "0 / empty means auto".
ServerConfig resolve_defaults(ServerConfig config, const std::string& executable_path);

std::string serve_usage();

}  // namespace gridsweep::server
