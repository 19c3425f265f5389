#include "server/metrics.hpp"

#include <fmt/format.h>

namespace gridsweep::server {
namespace {

const char* outcome_label(PlanOutcome outcome) {
  switch (outcome) {
    case PlanOutcome::kDone: return "done";
    case PlanOutcome::kInvalid: return "invalid";
    case PlanOutcome::kDeadlineExceeded: return "deadline_exceeded";
    case PlanOutcome::kQueueFull: return "queue_full";
    case PlanOutcome::kCancelled: return "cancelled";
    case PlanOutcome::kInternalError: return "internal_error";
  }
  return "unknown";
}

constexpr PlanOutcome kAllOutcomes[] = {
    PlanOutcome::kDone,      PlanOutcome::kInvalid,   PlanOutcome::kDeadlineExceeded,
    PlanOutcome::kQueueFull, PlanOutcome::kCancelled, PlanOutcome::kInternalError};

}  // namespace

void Metrics::count_request(const std::string& method, const std::string& route, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{method, route, status}];
}

void Metrics::count_plan(PlanOutcome outcome) {
  std::lock_guard lock(mutex_);
  ++plans_[outcome];
}

void Metrics::observe_planning_seconds(double seconds) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < kBuckets.size(); ++i) {
    if (seconds <= kBuckets[i]) ++bucket_counts_[i];
  }
  ++planning_count_;
  planning_sum_ += seconds;
}

void Metrics::set_gauge_sources(std::function<int()> queue_depth, std::function<int()> busy_workers,
                                int workers) {
  std::lock_guard lock(mutex_);
  queue_depth_ = std::move(queue_depth);
  busy_workers_ = std::move(busy_workers);
  workers_ = workers;
}

void Metrics::set_shared_queue_source(std::function<int()> shared_queue_depth,
                                      std::function<bool()> store_up) {
  std::lock_guard lock(mutex_);
  shared_queue_depth_ = std::move(shared_queue_depth);
  store_up_ = std::move(store_up);
}

std::string Metrics::render() const {
  std::lock_guard lock(mutex_);
  std::string out;
  out += "# HELP gridsweep_http_requests_total HTTP requests answered, by method, route and status.\n";
  out += "# TYPE gridsweep_http_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    const auto& [method, route, status] = key;
    out += fmt::format("gridsweep_http_requests_total{{method=\"{}\",route=\"{}\",status=\"{}\"}} {}\n",
                       method, route, status, count);
  }
  out += "# HELP gridsweep_planning_duration_seconds Time a worker spent on one plan.\n";
  out += "# TYPE gridsweep_planning_duration_seconds histogram\n";
  for (std::size_t i = 0; i < kBuckets.size(); ++i) {
    out += fmt::format("gridsweep_planning_duration_seconds_bucket{{le=\"{}\"}} {}\n", kBuckets[i],
                       bucket_counts_[i]);
  }
  out += fmt::format("gridsweep_planning_duration_seconds_bucket{{le=\"+Inf\"}} {}\n", planning_count_);
  out += fmt::format("gridsweep_planning_duration_seconds_sum {}\n", planning_sum_);
  out += fmt::format("gridsweep_planning_duration_seconds_count {}\n", planning_count_);
  out += "# HELP gridsweep_plans_total Planning jobs by outcome.\n";
  out += "# TYPE gridsweep_plans_total counter\n";
  for (PlanOutcome outcome : kAllOutcomes) {
    auto it = plans_.find(outcome);
    out += fmt::format("gridsweep_plans_total{{outcome=\"{}\"}} {}\n", outcome_label(outcome),
                       it == plans_.end() ? 0 : it->second);
  }
  out += "# HELP gridsweep_queue_depth Planning jobs waiting for a worker.\n";
  out += "# TYPE gridsweep_queue_depth gauge\n";
  out += fmt::format("gridsweep_queue_depth {}\n", queue_depth_ ? queue_depth_() : 0);
  out += "# HELP gridsweep_workers_busy Planning workers running a job.\n";
  out += "# TYPE gridsweep_workers_busy gauge\n";
  out += fmt::format("gridsweep_workers_busy {}\n", busy_workers_ ? busy_workers_() : 0);
  out += "# HELP gridsweep_workers Planning workers in the pool.\n";
  out += "# TYPE gridsweep_workers gauge\n";
  out += fmt::format("gridsweep_workers {}\n", workers_);
  if (shared_queue_depth_) {
    out +=
        "# HELP gridsweep_shared_queue_depth Async plans waiting in the shared store, for every replica.\n";
    out += "# TYPE gridsweep_shared_queue_depth gauge\n";
    out += fmt::format("gridsweep_shared_queue_depth {}\n", shared_queue_depth_());
    out += "# HELP gridsweep_store_up Whether the shared store answered its last check (1) or not (0).\n";
    out += "# TYPE gridsweep_store_up gauge\n";
    out += fmt::format("gridsweep_store_up {}\n", store_up_ && store_up_() ? 1 : 0);
  }
  return out;
}

}  // namespace gridsweep::server
