#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;

namespace gridsweep::server {

enum class PlanStatus { kQueued, kRunning, kDone, kFailed };
std::string_view to_string(PlanStatus status);

/// One row of the store; JSON columns hold serialised documents.
struct StoredPlan {
  std::string id;
  PlanStatus status = PlanStatus::kQueued;
  std::int64_t submitted_ms = 0;  ///< Unix epoch milliseconds
  std::int64_t finished_ms = 0;   ///< 0 while not finished
  std::string request;            ///< the request body as received
  std::string result;             ///< response document, when done
  std::string error;              ///< problem document, when failed
  std::string summary;            ///< the result without paths, for listings
  std::string repair_of;          ///< the id of the plan this one repairs; empty for a plan of its own
};

/// Where a page of plans ends: the newest-first order is by submission
/// time, then by insertion, so a page never skips or repeats a plan.
struct PageKey {
  std::int64_t submitted_ms = 0;
  std::int64_t rowid = 0;
};

/// Which plans a listing wants: newest first, at most `limit`, after `after`
/// (the key of the previous page's last plan), only `status` when given.
struct PlanFilter {
  int limit = 20;
  std::optional<PageKey> after;
  std::optional<PlanStatus> status;
};

/// One page of plans, without request and result; `next` is set when more
/// plans follow.
struct PlanPage {
  std::vector<StoredPlan> plans;
  std::optional<PageKey> next;
};

/// The SQLite plan store (WAL, synchronous=FULL): a row committed before a
/// client hears of it survives a crash of the process or of the machine.
class PlanStore {
 public:
  /// Opens or creates `data_dir`/plans.sqlite3; throws std::runtime_error.
  explicit PlanStore(const std::string& data_dir);
  ~PlanStore();
  PlanStore(const PlanStore&) = delete;
  PlanStore& operator=(const PlanStore&) = delete;

  void insert(const StoredPlan& plan);
  bool mark_running(const std::string& id);
  /// Sets a final status; false when the row is gone (deleted meanwhile).
  bool finish(const StoredPlan& plan);
  std::optional<StoredPlan> find(const std::string& id);
  PlanPage page(const PlanFilter& filter);
  bool remove(const std::string& id);
  /// Ids of the plans that repair plan `id`, oldest first.
  std::vector<std::string> repairs_of(const std::string& id);
  /// Rows a dead process left running are queued again.
  void requeue_running();
  /// Queued or running rows, oldest first: work to redo after a restart.
  std::vector<StoredPlan> unfinished();
  /// Deletes finished rows beyond `max_count` or older than `oldest_ms`.
  int prune(int max_count, std::int64_t oldest_ms);

  /// Idempotency keys: the plan a key was first used for, kept until
  /// forget_keys_before drops it. A key already kept is not changed.
  void remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms);
  /// The plan id of a key used at or after `since_ms`.
  std::optional<std::string> plan_of_key(const std::string& key, std::int64_t since_ms);
  void forget_key(const std::string& key);
  void forget_keys_before(std::int64_t oldest_ms);

 private:
  void exec(const char* sql);
  void add_repair_column();
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

}  // namespace gridsweep::server
