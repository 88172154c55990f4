// Counts heap allocations while a scope is active (Drake's LimitMalloc idea):
// the test binary replaces global operator new with a counting one.
#pragma once

#include <cstddef>

namespace eom::test {

/// False under AddressSanitizer, which replaces malloc itself.
bool allocation_counting_available();

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  std::size_t count() const;
};

}  // namespace eom::test
