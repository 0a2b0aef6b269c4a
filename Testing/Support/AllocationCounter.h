#pragma once

#include <cstddef>

namespace emtrust::testing {

// Number of global operator new calls so far in this program. Only counts in programs that
// link AllocationCounter.cc, which replaces the global operator new and delete.
std::size_t AllocationCount();

}  // namespace emtrust::testing
