#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "api/export/export.hpp"
#include "api/request.hpp"
#include "api/run_request.hpp"
#include "server/config.hpp"
#include "server/metrics.hpp"
#include "server/store/plan_store.hpp"
#include "server/worker_pool.hpp"

namespace gridsweep::server {

/// kStoreUnreachable: a shared store stopped answering; the service comes
/// back to kReady by itself once it answers again.
enum class Readiness { kStarting, kReady, kDraining, kStoreUnreachable };

/// What a caller hears back: a JSON document (already serialised) with its
/// status, or a problem.
struct ServiceAnswer {
  int status = 200;
  std::string body;  ///< application/json unless content_type says otherwise, when no problem
  std::string content_type = "application/json";
  std::string filename;  ///< set for a download (an export)
  std::optional<api::ProblemDetails> problem;
  std::string plan_id;    ///< set when a plan was stored or accepted
  int retry_after_s = 0;  ///< > 0 with 503
  bool replayed = false;  ///< the answer of an earlier request with the same Idempotency-Key
};

/// The planning service behind the HTTP routes: it owns the pool and the
/// store, runs jobs under their deadlines and keeps every accepted plan.
class PlanService {
 public:
  /// `planner` is what every job runs; tests pass a stand-in.
  PlanService(const ServerConfig& config, Metrics& metrics, api::Planner planner = gridsweep::plan);
  ~PlanService();

  /// Opens the store, prunes it and requeues work left by a previous process.
  void start();
  Readiness readiness() const;
  /// The store as the logs may name it (no password).
  std::string store_description() const;

  ServiceAnswer plan_now(api::PlanRequest request, std::string body);
  ServiceAnswer plan_later(api::PlanRequest request, std::string body);
  /// plan_now or plan_later under an Idempotency-Key: a key first used in
  /// the last 24 hours answers with its plan instead of planning again (422
  /// when the body differs, 409 while that plan is still being made).
  ServiceAnswer plan_with_key(const std::string& key, api::PlanRequest request, std::string body, bool async);
  /// Repairs the done plan `id` with the repair body `body`: a new stored
  /// plan (answered now, or queued when `async`) whose result has
  /// repair_of. 404 for an unknown id, 409 unless the plan is done, 422 for
  /// a bad repair; nothing stored changes on a refusal. Under an
  /// Idempotency-Key (`key`) it is answered as plan_with_key answers: the
  /// same repair of the same plan again gives the plan it made.
  ServiceAnswer repair(const std::string& id, std::string_view body, bool async,
                       const std::optional<std::string>& key = std::nullopt);
  ServiceAnswer find(const std::string& id);
  /// A page of plans, newest first; next_cursor when more follow.
  ServiceAnswer list(const PlanFilter& filter);
  ServiceAnswer remove(const std::string& id);
  /// A done plan rendered to a fleet format from its stored result; 404
  /// for an unknown id, 409 while it is queued or running or when it failed.
  ServiceAnswer export_plan(const std::string& id, const api::ExportQuery& query);

  /// Stops taking plans, lets in-flight work finish until `grace` ends, then
  /// cancels what still runs; unfinished async jobs stay queued in the store.
  void drain(std::chrono::milliseconds grace);

  const WorkerPool& pool() const { return pool_; }

 private:
  struct Job;
  struct JobOutcome;
  enum class CancelReason : int { kNone, kDeleted, kShutdown, kDeadline };

  /// The stored plan `id` when it is done; else nothing, and `refusal`
  /// is the 404 or the 409 that says it cannot be `use`d ("exported").
  std::optional<StoredPlan> done_plan(const std::string& id, std::string_view use, ServiceAnswer& refusal);
  ServiceAnswer submit(std::shared_ptr<Job> job);
  ServiceAnswer answer_now(const std::shared_ptr<Job>& job);
  ServiceAnswer answer_later(const std::shared_ptr<Job>& job);
  void add_repair_figures(const Job& job, nlohmann::json& result, nlohmann::json& summary);
  void run(const std::shared_ptr<Job>& job);
  JobOutcome execute(Job& job);
  JobOutcome failed(const Job& job, api::PlanFailure failure);
  /// Stores the outcome; false when the plan was deleted (or, in a shared
  /// store, claimed by another replica) meanwhile and nothing was stored.
  bool persist(const Job& job, const JobOutcome& outcome);
  void forget(const std::string& id);
  void cancel_all(CancelReason reason);
  void maybe_prune();
  /// The shared store's side: claims queued plans while workers are free,
  /// renews the leases of the plans this replica runs and watches that the
  /// store answers, until stop_store_loop.
  void store_loop();
  void check_store();
  void claim_plans();
  void dispatch(ClaimedPlan claimed);
  void renew_claims();
  void stop_store_loop();
  /// `answer_first` (a plan or a repair of `body`) under an Idempotency-Key:
  /// the answer of the key's plan when the key was used in the last 24
  /// hours (replay), else answer_first's, which binds the key when it stores
  /// or accepts a plan.
  ServiceAnswer under_key(const std::string& key, const std::string& body, bool async,
                          const std::function<ServiceAnswer()>& answer_first);
  std::optional<ServiceAnswer> replay(const std::string& key, const std::string& body, bool async);

  const ServerConfig config_;
  Metrics& metrics_;
  const api::Planner planner_;
  std::unique_ptr<PlanStore> store_;
  WorkerPool pool_;
  std::atomic<Readiness> readiness_{Readiness::kStarting};
  std::atomic<std::uint64_t> finished_since_prune_{0};
  std::mutex jobs_mutex_;
  std::unordered_map<std::string, std::shared_ptr<Job>> jobs_;
  std::mutex keys_mutex_;
  std::unordered_set<std::string> keys_in_flight_;  ///< Idempotency-Keys whose first plan is not answered yet
  const std::string replica_id_;                    ///< names this process's leases in a shared store
  std::atomic<bool> store_reachable_{true};
  std::atomic<int> shared_queue_depth_{0};
  std::mutex loop_mutex_;
  std::condition_variable loop_wake_;
  bool loop_stopping_ = false;
  std::thread store_thread_;
};

/// RFC 3339 UTC with milliseconds: "2026-12-13T23:04:39.123Z".
std::string format_timestamp(std::int64_t epoch_ms);
std::int64_t now_epoch_ms();

}  // namespace gridsweep::server
