// A minimal std::thread pool for independent tasks (one clip per task).
#pragma once

#include <cstddef>
#include <functional>

namespace lgmd::eval {

/// The default worker count: std::thread::hardware_concurrency(), at least 1.
unsigned default_jobs();

/// Calls task(0) ... task(count - 1), each exactly once, on up to `jobs` threads (0 = default_jobs()).
/// Tasks take indices from a shared counter, so a slow task does not hold up the others; each task writes
/// only its own result slot, so the results do not depend on the number of threads. If tasks throw, the
/// remaining tasks still run and the first exception (by index) is rethrown after all threads joined.
void parallel_for(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task);

}  // namespace lgmd::eval
