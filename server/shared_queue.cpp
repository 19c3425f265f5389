// PlanService's side of a shared store: the async plans of every replica
// are one queue in the database, and this loop is how a replica takes its
// share, keeps it, and notices when the database is gone.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "server/plan_job.hpp"
#include "server/plan_service.hpp"

namespace gridsweep::server {
namespace {

// A claim is looked for this often when no submission wakes the loop.
constexpr auto kClaimPoll = std::chrono::milliseconds(200);
constexpr auto kHealthPoll = std::chrono::milliseconds(1000);

}  // namespace

void PlanService::store_loop() {
  using Clock = std::chrono::steady_clock;
  // Renewing well inside the lease survives a slow round trip; at least once
  // a second, as a renewal is also how a DELETE on another replica arrives.
  const auto renew_every =
      std::min<std::chrono::milliseconds>(std::chrono::milliseconds(config_.lease_ms / 3), kHealthPoll);
  auto next_health = Clock::now();
  auto next_renew = Clock::now() + renew_every;
  std::unique_lock lock(loop_mutex_);
  while (!loop_stopping_) {
    lock.unlock();
    const auto now = Clock::now();
    if (now >= next_health) {
      check_store();
      next_health = now + kHealthPoll;
    }
    if (now >= next_renew) {
      renew_claims();
      next_renew = now + renew_every;
    }
    if (readiness() == Readiness::kReady) claim_plans();
    lock.lock();
    loop_wake_.wait_for(lock, kClaimPoll, [this] { return loop_stopping_; });
  }
}

void PlanService::check_store() {
  try {
    store_->ping();
    shared_queue_depth_ = store_->queue_depth();
    if (!store_reachable_.exchange(true)) spdlog::info("the plan store answers again: ready");
  } catch (const std::exception& e) {
    if (store_reachable_.exchange(false))
      spdlog::error("the plan store is unreachable, not ready: {}", e.what());
  }
}

void PlanService::claim_plans() {
  // Only as many plans as there are idle workers: a claimed plan waiting
  // in this replica's pool would be one another replica could be running.
  while (pool_.busy() + pool_.queue_depth() < pool_.workers()) {
    std::optional<ClaimedPlan> claimed;
    try {
      claimed = store_->claim(replica_id_, config_.lease_ms);
    } catch (const std::exception& e) {
      if (store_reachable_.exchange(false))
        spdlog::error("the plan store is unreachable, not ready: {}", e.what());
      return;
    }
    if (!claimed) return;
    dispatch(std::move(*claimed));
  }
}

void PlanService::dispatch(ClaimedPlan claimed) {
  StoredPlan& row = claimed.plan;
  auto parsed = api::parse_plan_request(row.request, config_.limits);
  if (auto* problem = std::get_if<api::ProblemDetails>(&parsed)) {
    // This replica's limits refuse what another one accepted; say so in
    // the plan rather than hand it round the replicas for ever.
    row.status = PlanStatus::kFailed;
    row.finished_ms = now_epoch_ms();
    row.error = api::to_json(*problem).dump();
    try {
      store_->finish_claimed(row, claimed.token);
    } catch (const std::exception& e) {
      spdlog::warn("plan {}: cannot store its failure: {}", row.id, e.what());
    }
    return;
  }
  auto job = std::make_shared<Job>(row.id, std::move(std::get<api::PlanRequest>(parsed)), row.request,
                                   row.submitted_ms, true);
  job->repair_of = row.repair_of;
  job->claim_token = claimed.token;
  {
    std::lock_guard lock(jobs_mutex_);
    jobs_[job->id] = job;
  }
  std::weak_ptr<Job> weak = job;
  PoolTask task{
      [this, job] { run(job); },
      [this, weak] {
        auto abandoned = weak.lock();
        if (!abandoned) return;
        try {
          store_->release(abandoned->id, abandoned->claim_token);
        } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): the lease expires instead
        }
      }};
  if (pool_.submit(std::move(task), true) != Admission::kAccepted) {
    forget(job->id);
    try {
      store_->release(job->id, job->claim_token);
    } catch (const std::exception&) {  // NOLINT(bugprone-empty-catch): the lease expires instead
    }
  }
}

void PlanService::renew_claims() {
  std::vector<std::shared_ptr<Job>> claimed;
  {
    std::lock_guard lock(jobs_mutex_);
    for (const auto& [id, job] : jobs_) {
      if (job->claim_token > 0) claimed.push_back(job);
    }
  }
  for (const auto& job : claimed) {
    try {
      // False: deleted, or (after this replica lost the database for longer
      // than a lease) claimed by another replica; either way it is not ours.
      if (!store_->renew(job->id, job->claim_token, config_.lease_ms)) {
        spdlog::info("plan {}: deleted or claimed by another replica; stopping it", job->id);
        job->cancel(CancelReason::kDeleted);
      }
    } catch (const std::exception&) {
      return;  // the health check says so; the lease may still hold when the store is back
    }
  }
}

void PlanService::stop_store_loop() {
  {
    std::lock_guard lock(loop_mutex_);
    loop_stopping_ = true;
  }
  loop_wake_.notify_all();
  if (store_thread_.joinable()) store_thread_.join();
}

}  // namespace gridsweep::server
