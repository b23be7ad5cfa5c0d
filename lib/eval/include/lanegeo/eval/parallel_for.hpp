// Independent tasks on a few threads: each index runs once, on whichever thread takes it
// next; results go to per-index slots, so they do not depend on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace lanegeo::eval {

/// Calls task(i) for every i in [0, n) on up to `threads` threads (the calling one
/// included; 0 counts as 1). An exception of a task is rethrown after all threads have
/// ended (that of the lowest index).
void parallelFor(std::size_t n, std::size_t threads, const std::function<void(std::size_t)>& task);

}  // namespace lanegeo::eval
