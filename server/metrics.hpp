#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace gridsweep::server {

/// How a planning job ended, as counted by gridsweep_plans_total.
enum class PlanOutcome { kDone, kInvalid, kDeadlineExceeded, kQueueFull, kCancelled, kInternalError };

/// The service's Prometheus figures. Route labels are route patterns, never
/// raw paths, so a client cannot grow the label set.
class Metrics {
 public:
  void count_request(const std::string& method, const std::string& route, int status);
  void count_plan(PlanOutcome outcome);
  void observe_planning_seconds(double seconds);

  /// Gauges read at scrape time, so they can never drift from the pool.
  void set_gauge_sources(std::function<int()> queue_depth, std::function<int()> busy_workers, int workers);

  /// With a store shared by replicas: the plans queued in it for all of
  /// them, and whether it answers; rendered only once set.
  void set_shared_queue_source(std::function<int()> shared_queue_depth, std::function<bool()> store_up);

  /// Prometheus text exposition format 0.0.4.
  std::string render() const;

 private:
  static constexpr std::array<double, 14> kBuckets = {0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5,
                                                      1,     2.5,  5,     10,   30,  60,   300};
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::map<PlanOutcome, std::uint64_t> plans_;
  std::array<std::uint64_t, kBuckets.size()> bucket_counts_{};
  std::uint64_t planning_count_ = 0;
  double planning_sum_ = 0.0;
  std::function<int()> queue_depth_;
  std::function<int()> busy_workers_;
  int workers_ = 0;
  std::function<int()> shared_queue_depth_;
  std::function<bool()> store_up_;
};

}  // namespace gridsweep::server
