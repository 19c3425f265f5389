#include "core/refine/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace gridsweep::refine_detail {

namespace {

/// What the threads of one run_in_order share: the next task to take,
/// and per task whether it was done and what it threw.
struct Batch {
  const std::function<void(int)>& task;
  const std::function<bool()>& stop;
  int n;
  std::atomic<int> next{0};
  std::vector<char> done;
  std::vector<std::exception_ptr> thrown;

  void work() {
    for (;;) {
      if (stop()) return;
      const int k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= n) return;
      const auto i = static_cast<std::size_t>(k);
      try {
        task(k);
        done[i] = 1;
      } catch (...) {
        thrown[i] = std::current_exception();
      }
    }
  }
};

}  // namespace

int run_in_order(int threads, int n, const std::function<void(int)>& task,
                 const std::function<bool()>& stop) {
  if (n <= 0) return 0;
  Batch batch{.task = task,
              .stop = stop,
              .n = n,
              .done = std::vector<char>(static_cast<std::size_t>(n), 0),
              .thrown = std::vector<std::exception_ptr>(static_cast<std::size_t>(n))};
  std::vector<std::thread> helpers;
  const int helper_count = std::min(threads, n) - 1;
  try {
    for (int t = 0; t < helper_count; ++t) helpers.emplace_back([&batch] { batch.work(); });
  } catch (const std::system_error&) {
    // No thread to spare: the threads started, the calling one among
    // them, do every task all the same.
  }
  batch.work();
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& e : batch.thrown) {
    if (e) std::rethrow_exception(e);
  }
  const auto first_undone = std::find(batch.done.begin(), batch.done.end(), 0);
  return static_cast<int>(first_undone - batch.done.begin());
}

void run_all(int threads, int n, const std::function<void(int)>& task) {
  run_in_order(threads, n, task, [] { return false; });
}

}  // namespace gridsweep::refine_detail
