#include "server/store/open_store.hpp"

#include <filesystem>

#include "server/store/postgres_store.hpp"
#include "server/store/sqlite_store.hpp"

namespace gridsweep::server {

std::unique_ptr<PlanStore> open_store(const ServerConfig& config) {
  if (is_postgres_uri(config.store)) {
    return std::make_unique<PostgresStore>(config.store, config.store_password, config.store_connections);
  }
  const std::string path = config.store.empty()
                               ? (std::filesystem::path(config.data_dir) / "plans.sqlite3").string()
                               : config.store;
  return std::make_unique<SqliteStore>(path);
}

}  // namespace gridsweep::server
