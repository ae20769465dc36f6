#pragma once

namespace hallux::test {

// Counts malloc/calloc/realloc calls made while an instance is alive.  With
// an `exempt` library name (e.g. "libSimTK"), allocations whose call stack
// passes through that shared library are counted apart (exempt_count()), so
// a test can hold its own code to zero around a library that allocates its
// own temporaries.
class AllocationCounter {
 public:
  explicit AllocationCounter(const char* exempt = nullptr);
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
  long exempt_count() const;
};

}  // namespace hallux::test
