#pragma once

// The job PlanService runs for one plan, apart so that the shared-queue
// loop (shared_queue.cpp) builds the same jobs as the service.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <optional>
#include <string>

#include "server/plan_service.hpp"

namespace gridsweep::server {

struct PlanService::JobOutcome {
  PlanOutcome outcome = PlanOutcome::kInternalError;
  std::string result;   ///< serialised response, when done
  std::string summary;  ///< the result without paths
  std::optional<api::ProblemDetails> problem;
  bool keep_for_restart = false;  ///< cancelled by a shutdown: rerun later
};

struct PlanService::Job {
  Job(std::string job_id, api::PlanRequest parsed, std::string request_body, std::int64_t submitted,
      bool is_async)
      : id(std::move(job_id)),
        request(std::move(parsed)),
        body(std::move(request_body)),
        submitted_ms(submitted),
        async(is_async) {}

  std::string id;
  api::PlanRequest request;
  std::string body;
  std::int64_t submitted_ms;
  bool async;
  std::string repair_of;         ///< the plan this job repairs; empty for a plan of its own
  std::int64_t claim_token = 0;  ///< > 0: claimed from a shared store, which holds it under this token
  std::chrono::steady_clock::time_point deadline_at{};
  std::atomic<bool> cancelled{false};
  std::atomic<CancelReason> reason{CancelReason::kNone};
  std::promise<JobOutcome> done;

  void cancel(CancelReason why) {
    CancelReason none = CancelReason::kNone;
    reason.compare_exchange_strong(none, why);
    cancelled.store(true);
  }
};

}  // namespace gridsweep::server
