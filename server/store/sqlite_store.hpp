#pragma once

#include <mutex>
#include <string>

#include "server/store/plan_store.hpp"

struct sqlite3;

namespace gridsweep::server {

/// The embedded plan store, one SQLite file (WAL, synchronous=FULL): a row
/// committed before a client hears of it survives a crash of the process
/// or of the machine. One process owns it.
class SqliteStore final : public PlanStore {
 public:
  /// Opens or creates the file at `path` and its folder; throws
  /// std::runtime_error.
  explicit SqliteStore(const std::string& path);
  ~SqliteStore() override;
  SqliteStore(const SqliteStore&) = delete;
  SqliteStore& operator=(const SqliteStore&) = delete;

  bool shared() const override { return false; }
  std::string description() const override { return path_; }
  void ping() override;

  void insert(const StoredPlan& plan) override;
  bool mark_running(const std::string& id) override;
  bool finish(const StoredPlan& plan) override;
  std::optional<StoredPlan> find(const std::string& id) override;
  PlanPage page(const PlanFilter& filter) override;
  bool remove(const std::string& id) override;
  std::vector<std::string> repairs_of(const std::string& id) override;
  void requeue_running() override;
  std::vector<StoredPlan> unfinished() override;
  int prune(int max_count, std::int64_t oldest_ms) override;

  std::optional<ClaimedPlan> claim(const std::string& owner, std::int64_t lease_ms) override;
  bool renew(const std::string& id, std::int64_t token, std::int64_t lease_ms) override;
  bool finish_claimed(const StoredPlan& plan, std::int64_t token) override;
  bool release(const std::string& id, std::int64_t token) override;
  int queue_depth() override;

  void remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms) override;
  std::optional<std::string> plan_of_key(const std::string& key, std::int64_t since_ms) override;
  void forget_key(const std::string& key) override;
  void forget_keys_before(std::int64_t oldest_ms) override;

 private:
  void exec(const char* sql);
  void add_column(const char* name, const char* definition);
  const std::string path_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace gridsweep::server
