// Counts heap allocations of the whole test executable by interposing
// glibc's malloc family and operator new.  With HALLUX_ALLOC_TRACE set in the
// environment each counted allocation also prints its call stack to stderr
// (addresses: addr2line or gdb name them).
#include "hallux/test/alloc_counter.hpp"

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_count{0};
bool g_trace = false;
thread_local bool t_inside = false;  // in note(): backtrace() must not count itself

void note() {
  if (!g_counting.load(std::memory_order_relaxed) || t_inside) return;
  t_inside = true;
  g_count.fetch_add(1, std::memory_order_relaxed);
  if (g_trace) {
    void* frames[32];
    const int n = backtrace(frames, 32);
    static const char kLine[] = "-- allocation:\n";
    (void)!write(2, kLine, sizeof kLine - 1);
    backtrace_symbols_fd(frames, n, 2);
  }
  t_inside = false;
}

}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) noexcept {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  note();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  note();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) noexcept { __libc_free(ptr); }
}

namespace {
void* allocate(std::size_t size) {
  note();
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace hallux::test {

AllocationCounter::AllocationCounter() {
  g_trace = std::getenv("HALLUX_ALLOC_TRACE") != nullptr;
  if (g_trace) {  // the first backtrace() loads libgcc: not while counting
    void* frame[1];
    backtrace(frame, 1);
  }
  g_count.store(0);
  g_counting.store(true);
}

AllocationCounter::~AllocationCounter() { g_counting.store(false); }

long AllocationCounter::count() const { return g_count.load(); }

}  // namespace hallux::test
