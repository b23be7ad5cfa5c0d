// Heap allocations of the benchmark process (the global allocation functions replaced by
// tests/common/counting_new.hpp, included in alloc_counter.cpp): per thread.
#pragma once

#include <cstdint>

namespace lanegeo::bench {

/// operator new calls made by the calling thread since it started.
std::uint64_t threadAllocations();

}  // namespace lanegeo::bench
