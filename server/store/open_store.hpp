#pragma once

#include <memory>

#include "server/config.hpp"
#include "server/store/plan_store.hpp"

namespace gridsweep::server {

/// The store `config.store` names: PostgreSQL for a postgresql:// URI,
/// else the SQLite file (data_dir/plans.sqlite3 when none is given).
/// Throws std::runtime_error when it cannot be opened.
std::unique_ptr<PlanStore> open_store(const ServerConfig& config);

}  // namespace gridsweep::server
