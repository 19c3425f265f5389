#pragma once

#include <functional>

namespace gridsweep::refine_detail {

/// Runs task(0), task(1), ... task(n - 1) on up to `threads` threads, the
/// calling one among them, each task taken in index order by the next
/// free thread; no task is started once `stop()` is true. Returns how many
/// tasks from the first one were all done: the ones a loop that checks
/// stop() before each task would have run. Tasks must write only their
/// own outputs; which thread ran one must not matter. Rethrows the
/// exception of the lowest-indexed task that threw, after all have ended.
int run_in_order(int threads, int n, const std::function<void(int)>& task, const std::function<bool()>& stop);

/// run_in_order that never stops early.
void run_all(int threads, int n, const std::function<void(int)>& task);

}  // namespace gridsweep::refine_detail
