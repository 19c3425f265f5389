#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gridsweep::server {

enum class PlanStatus { kQueued, kRunning, kDone, kFailed };
std::string_view to_string(PlanStatus status);
PlanStatus status_from(std::string_view text);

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

/// A queued plan a worker took from the store. `token` grows with every
/// claim of the row, so only the latest claimant can renew or finish it:
/// a worker whose lease expired and was taken over cannot report it done.
struct ClaimedPlan {
  StoredPlan plan;
  std::int64_t token = 0;
};

/// Thrown when the store cannot be reached at all (rather than refusing a
/// statement): the request may succeed on retry, so it is a 503.
class StoreUnreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where plans and idempotency keys live. Every method may throw
/// std::runtime_error when the store cannot be reached or refuses.
class PlanStore {
 public:
  virtual ~PlanStore() = default;

  /// True when other processes use the same store: async plans are then
  /// claimed from it rather than handed to this process's pool.
  virtual bool shared() const = 0;
  /// What the logs may say about the store: never a password.
  virtual std::string description() const = 0;
  /// Throws unless the store answers a trivial query.
  virtual void ping() = 0;

  virtual void insert(const StoredPlan& plan) = 0;
  virtual bool mark_running(const std::string& id) = 0;
  /// Sets a final status; false when the row is gone (deleted meanwhile).
  virtual bool finish(const StoredPlan& plan) = 0;
  virtual std::optional<StoredPlan> find(const std::string& id) = 0;
  virtual PlanPage page(const PlanFilter& filter) = 0;
  virtual bool remove(const std::string& id) = 0;
  /// Ids of the plans that repair plan `id`, oldest first.
  virtual std::vector<std::string> repairs_of(const std::string& id) = 0;
  /// Rows a dead process left running are queued again.
  virtual void requeue_running() = 0;
  /// Queued or running rows, oldest first: work to redo after a restart.
  virtual std::vector<StoredPlan> unfinished() = 0;
  /// Deletes finished rows beyond `max_count` or older than `oldest_ms`.
  /// Returns -1 when another process is pruning the store right now.
  virtual int prune(int max_count, std::int64_t oldest_ms) = 0;

  /// The job queue. claim takes the oldest queued plan, or a running one
  /// whose lease expired, marks it running for `owner` until `lease_ms`
  /// from now, and returns it; nothing when no plan waits.
  virtual std::optional<ClaimedPlan> claim(const std::string& owner, std::int64_t lease_ms) = 0;
  /// Extends a claim's lease; false when the plan was deleted, finished
  /// or claimed again since.
  virtual bool renew(const std::string& id, std::int64_t token, std::int64_t lease_ms) = 0;
  /// finish for a claimed plan: the result and the end of the job in one
  /// write, only while `token` still holds the claim.
  virtual bool finish_claimed(const StoredPlan& plan, std::int64_t token) = 0;
  /// Gives a claimed plan back to the queue (a drain), while `token` holds.
  virtual bool release(const std::string& id, std::int64_t token) = 0;
  /// Queued plans, and running ones whose lease expired, in the whole store.
  virtual int queue_depth() = 0;

  /// Idempotency keys: the plan a key was first used for, kept until
  /// forget_keys_before drops it; using a key again replaces its plan.
  virtual void remember_key(const std::string& key, const std::string& plan_id, std::int64_t at_ms) = 0;
  /// The plan id of a key used at or after `since_ms`.
  virtual std::optional<std::string> plan_of_key(const std::string& key, std::int64_t since_ms) = 0;
  virtual void forget_key(const std::string& key) = 0;
  virtual void forget_keys_before(std::int64_t oldest_ms) = 0;
};

}  // namespace gridsweep::server
