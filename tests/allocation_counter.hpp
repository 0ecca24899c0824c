// Counts the heap allocations of the process it is linked into: allocation_counter.cpp replaces
// the global operator new / delete. It is linked into hb_allocation_tests only (the test files
// that assert "no allocation", tests/CMakeLists.txt), so that the other tests keep the
// sanitizers' own operator new with its new/delete mismatch checks.
// Read allocationCount() before and after the code that must not allocate.
#pragma once

namespace hb::testing {

long allocationCount();

}  // namespace hb::testing
