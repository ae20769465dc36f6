#pragma once

namespace hallux::test {

// Counts malloc/calloc/realloc calls and operator new made while an instance
// is alive.
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
};

}  // namespace hallux::test
