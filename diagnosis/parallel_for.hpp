#pragma once
// A loop over independent tasks shared among OpenMP threads: the diagnosis's candidates, and
// within one its held-out folds and null experiments, each a whole fit (coarse tasks: few waits, so an oversubscribed machine
// does not spin them away).
// Each task writes only its own results, so the outcome does not depend on the thread count or
// the order the tasks run in. An exception thrown by a task is caught in its thread (none may
// leave an OpenMP region) and, after the loop, the one of the lowest-numbered failing task is
// rethrown: the same error whatever the threads did. Nested inside another such loop it runs in
// its thread (OpenMP's default of one active level); a single task opens no parallel region, so
// the loops inside it can still share the threads.
#include <exception>
#include <vector>

namespace hydrobem::diagnosis {

template <class Task>
void parallel_for(int count, const Task& task) {
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(count > 0 ? count : 0));
#pragma omp parallel for schedule(dynamic, 1) if (count > 1)
  for (int i = 0; i < count; ++i) {
    try {
      task(i);
    } catch (...) {
      failures[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace hydrobem::diagnosis
