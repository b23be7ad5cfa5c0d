// The benchmark's allocation count: the counting allocation functions of the tests
// (tests/common/counting_new.hpp), whose count is per thread.
#include "alloc_counter.hpp"

#include "counting_new.hpp"

namespace lanegeo::bench {
std::uint64_t threadAllocations() { return counting::allocations(); }
}  // namespace lanegeo::bench
