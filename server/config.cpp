#include "server/config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/options.hpp"

namespace gridsweep::server {
namespace {

struct IntOption {
  const char* name;
  long long min;
  long long max;
  std::function<void(ServerConfig&, long long)> set;
};

struct TextOption {
  const char* name;
  std::function<std::optional<std::string>(ServerConfig&, const std::string&)> set;
};

std::vector<IntOption> int_options() {
  return {
      {"port", 0, 65535, [](ServerConfig& c, long long v) { c.port = static_cast<int>(v); }},
      {"workers", 0, 1024, [](ServerConfig& c, long long v) { c.workers = static_cast<int>(v); }},
      {"max-threads", 0, kMaxThreads,
       [](ServerConfig& c, long long v) { c.max_threads = static_cast<int>(v); }},
      {"queue", 0, 100'000, [](ServerConfig& c, long long v) { c.queue = static_cast<int>(v); }},
      {"max-body-bytes", 1024, 1LL << 30,
       [](ServerConfig& c, long long v) { c.max_body_bytes = static_cast<std::size_t>(v); }},
      {"max-cells", 1, 1LL << 26,
       [](ServerConfig& c, long long v) { c.limits.max_cells = static_cast<int>(v); }},
      {"max-map-pixels", 1, 1LL << 30,
       [](ServerConfig& c, long long v) { c.limits.max_map_pixels = static_cast<int>(v); }},
      {"max-robots", 1, 100'000,
       [](ServerConfig& c, long long v) { c.limits.max_robots = static_cast<int>(v); }},
      {"timeout-ms", 1, 86'400'000,
       [](ServerConfig& c, long long v) { c.limits.default_timeout_ms = static_cast<int>(v); }},
      {"max-timeout-ms", 1, 86'400'000,
       [](ServerConfig& c, long long v) { c.limits.max_timeout_ms = static_cast<int>(v); }},
      {"max-json-depth", 4, 10'000,
       [](ServerConfig& c, long long v) { c.limits.max_depth = static_cast<int>(v); }},
      {"http-threads", 0, 10'000, [](ServerConfig& c, long long v) { c.http_threads = static_cast<int>(v); }},
      {"backlog", 1, 65'535, [](ServerConfig& c, long long v) { c.backlog = static_cast<int>(v); }},
      {"read-timeout-ms", 100, 600'000,
       [](ServerConfig& c, long long v) { c.read_timeout_ms = static_cast<int>(v); }},
      {"keep-alive-s", 1, 600, [](ServerConfig& c, long long v) { c.keep_alive_s = static_cast<int>(v); }},
      {"grace-ms", 0, 3'600'000, [](ServerConfig& c, long long v) { c.grace_ms = static_cast<int>(v); }},
      {"retention-count", 1, 100'000'000,
       [](ServerConfig& c, long long v) { c.retention_count = static_cast<int>(v); }},
      {"retention-days", 1, 36'500,
       [](ServerConfig& c, long long v) { c.retention_days = static_cast<int>(v); }},
      {"lease-ms", 100, 3'600'000, [](ServerConfig& c, long long v) { c.lease_ms = static_cast<int>(v); }},
      {"store-connections", 1, 1000,
       [](ServerConfig& c, long long v) { c.store_connections = static_cast<int>(v); }},
  };
}

// An origin as a browser sends it: scheme://host[:port], nothing after.
bool is_origin(const std::string& text) {
  const std::size_t scheme_end = text.find("://");
  if (scheme_end == std::string::npos || scheme_end == 0) return false;
  const std::string scheme = text.substr(0, scheme_end);
  const std::string host = text.substr(scheme_end + 3);
  auto host_char = [](unsigned char ch) {
    return std::isalnum(ch) || ch == '.' || ch == '-' || ch == ':' || ch == '[' || ch == ']';
  };
  return (scheme == "http" || scheme == "https") && !host.empty() &&
         std::all_of(host.begin(), host.end(), host_char);
}

std::optional<std::string> set_cors_origins(ServerConfig& config, const std::string& value) {
  std::vector<std::string> origins;
  std::size_t begin = 0;
  while (begin <= value.size()) {
    const std::size_t end = std::min(value.find(',', begin), value.size());
    std::string origin = value.substr(begin, end - begin);
    origin.erase(0, origin.find_first_not_of(' '));
    origin.erase(origin.find_last_not_of(' ') + 1);
    if (!origin.empty()) {
      if (origin != "*" && !is_origin(origin)) {
        return "takes origins such as https://fleet.example.com:8443 or *, comma-separated, got '" + origin +
               "'";
      }
      origins.push_back(origin);
    }
    begin = end + 1;
  }
  config.cors_origins = std::move(origins);
  return std::nullopt;
}

// The file holds the password alone; a final newline, as editors and
// `kubectl create secret --from-file` leave it, is not part of it.
std::optional<std::string> read_password_file(ServerConfig& config, const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return "cannot read the file '" + path + "'";
  std::string password((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  while (!password.empty() && (password.back() == '\n' || password.back() == '\r')) password.pop_back();
  config.store_password = std::move(password);
  return std::nullopt;
}

std::vector<TextOption> text_options() {
  return {
      {"host",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         if (v.empty()) return "must not be empty";
         c.host = v;
         return std::nullopt;
       }},
      {"data-dir",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         if (v.empty()) return "must not be empty";
         c.data_dir = v;
         return std::nullopt;
       }},
      {"store",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         if (v.empty()) return "must not be empty";
         c.store = v;
         return std::nullopt;
       }},
      {"store-password-file", read_password_file},
      {"web-dir",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         c.web_dir = v;
         return std::nullopt;
       }},
      {"log-format",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         if (v == "plain")
           c.log_format = LogFormat::kPlain;
         else if (v == "json")
           c.log_format = LogFormat::kJson;
         else
           return "must be plain or json, got '" + v + "'";
         return std::nullopt;
       }},
      {"cors-origins", set_cors_origins},
      {"behind-proxy",
       [](ServerConfig& c, const std::string& v) -> std::optional<std::string> {
         if (v == "1" || v == "true" || v == "yes")
           c.behind_proxy = true;
         else if (v == "0" || v == "false" || v == "no")
           c.behind_proxy = false;
         else
           return "must be true or false, got '" + v + "'";
         return std::nullopt;
       }},
  };
}

std::string env_name(const std::string& flag) {
  std::string name = "GRIDSWEEP_";
  for (char ch : flag)
    name += ch == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return name;
}

std::optional<std::string> apply(ServerConfig& config, const std::string& name, const std::string& value) {
  for (const auto& option : int_options()) {
    if (name != option.name) continue;
    long long parsed = 0;
    const char* end = value.data() + value.size();
    auto [ptr, ec] = std::from_chars(value.data(), end, parsed);
    if (value.empty() || ec != std::errc() || ptr != end || parsed < option.min || parsed > option.max) {
      return "must be an integer in [" + std::to_string(option.min) + ", " + std::to_string(option.max) +
             "], got '" + value + "'";
    }
    option.set(config, parsed);
    return std::nullopt;
  }
  for (const auto& option : text_options()) {
    if (name == option.name) return option.set(config, value);
  }
  return "is not a known option";
}

bool is_known(const std::string& name) {
  for (const auto& option : int_options())
    if (name == option.name) return true;
  for (const auto& option : text_options())
    if (name == option.name) return true;
  return false;
}

std::vector<std::string> known_names() {
  std::vector<std::string> names;
  for (const auto& option : int_options()) names.emplace_back(option.name);
  for (const auto& option : text_options()) names.emplace_back(option.name);
  return names;
}

}  // namespace

EnvLookup process_environment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

std::variant<ServerConfig, std::string> parse_serve_config(const std::vector<std::string>& args,
                                                           const EnvLookup& env) {
  ServerConfig config;
  // Not a flag: a command line is visible to every user of the machine.
  if (auto password = env("GRIDSWEEP_STORE_PASSWORD")) config.store_password = *password;
  for (const auto& name : known_names()) {
    auto value = env(env_name(name));
    if (!value) continue;
    if (auto error = apply(config, name, *value)) return env_name(name) + " " + *error;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) return "unexpected argument '" + arg + "'";
    std::string name = arg.substr(2);
    std::optional<std::string> value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
    }
    if (!is_known(name)) return "--" + name + " is not a known option (see gridsweep serve --help)";
    if (!value && name == "behind-proxy") value = "true";
    if (!value) {
      if (i + 1 >= args.size()) return "--" + name + " needs a value";
      value = args[++i];
    }
    if (auto error = apply(config, name, *value)) return "--" + name + " " + *error;
  }
  if (config.limits.default_timeout_ms > config.limits.max_timeout_ms) {
    return "--timeout-ms must not exceed --max-timeout-ms";
  }
  return config;
}

bool is_postgres_uri(const std::string& store) {
  return store.rfind("postgresql://", 0) == 0 || store.rfind("postgres://", 0) == 0;
}

ServerConfig resolve_defaults(ServerConfig config, const std::string& executable_path) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (config.workers == 0) config.workers = cores;
  if (config.max_threads == 0) config.max_threads = std::max(1, cores / config.workers);
  // Every sync request waiting on the pool holds an HTTP thread, and idle or
  // slow sockets hold one each until their timeout: size for both, with room.
  if (config.http_threads == 0) config.http_threads = config.workers + config.queue + 128;
  if (config.web_dir.empty()) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path installed = fs::path(executable_path).parent_path() / ".." / "share" / "gridsweep" / "web";
    config.web_dir = fs::is_directory(installed, ec) ? installed.lexically_normal().string()
                                                     : std::string(GRIDSWEEP_SOURCE_WEB_DIR);
  }
  return config;
}

std::string serve_usage() {
  std::string text =
      "usage: gridsweep serve [--OPTION VALUE]...\n"
      "Each option can also be set as GRIDSWEEP_<OPTION> (upper case, '-' as '_'); a flag wins.\n"
      "  --host ADDR            listen address (0.0.0.0)\n"
      "  --port N               listen port (8080)\n"
      "  --data-dir DIR         folder of the default SQLite plan store (gridsweep-data)\n"
      "  --store PATH|URI       a SQLite file (DATA_DIR/plans.sqlite3) or a postgresql:// URI\n"
      "                         shared by replicas; the password comes from\n"
      "                         GRIDSWEEP_STORE_PASSWORD or --store-password-file\n"
      "  --store-password-file FILE  the PostgreSQL password, alone in the file\n"
      "  --store-connections N  PostgreSQL connections per replica (8)\n"
      "  --lease-ms N           PostgreSQL: an async plan's lease; a replica that stops renewing\n"
      "                         it loses the plan to another after this long (30000)\n"
      "  --web-dir DIR          static viewer (installed share/gridsweep/web, else the source tree)\n"
      "  --workers N            planning threads (one per core)\n"
      "  --max-threads N        threads one plan may use, options.threads capped to it\n"
      "                         (cores / workers, at least 1)\n"
      "  --queue N              planning jobs waiting for a worker (64); beyond: 503\n"
      "  --max-body-bytes N     largest request body (4194304); beyond: 413\n"
      "  --max-cells N          largest map, rows * cols (4194304)\n"
      "  --max-map-pixels N     largest occupancy grid or PGM, width * height (67108864)\n"
      "  --max-robots N         most robots in a request (1024)\n"
      "  --timeout-ms N         default planning deadline (30000)\n"
      "  --max-timeout-ms N     largest deadline a client may ask for (300000)\n"
      "  --max-json-depth N     deepest JSON nesting accepted (64)\n"
      "  --http-threads N       connection threads (workers + queue + 128)\n"
      "  --backlog N            listen backlog (1024)\n"
      "  --read-timeout-ms N    per-read socket timeout (5000)\n"
      "  --keep-alive-s N       idle connection timeout (2)\n"
      "  --grace-ms N           drain period on SIGTERM/SIGINT (10000)\n"
      "  --retention-count N    plans kept in the store (10000)\n"
      "  --retention-days N     days a plan is kept (30)\n"
      "  --log-format plain|json  access log format (plain)\n"
      "  --behind-proxy         allow keep-alive: a proxy in front normalises requests\n"
      "  --cors-origins LIST    origins browser pages may call from, comma-separated, or * (none)\n";
  return text;
}

}  // namespace gridsweep::server
