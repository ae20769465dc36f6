// Counts heap allocations of the whole test executable by interposing
// glibc's malloc family and operator new.  Each allocation is told apart by
// its direct caller (the return address, against the address ranges of the
// exempt libraries' loaded segments).  With HALLUX_ALLOC_TRACE set in the environment
// each counted (not exempt) allocation also prints its call stack to stderr
// (addresses: addr2line or gdb name them).
#include "hallux/test/alloc_counter.hpp"

#include <execinfo.h>
#include <link.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_count{0}, g_exempt{0};
bool g_trace = false;
// Address ranges of the exempt libraries' loadable segments.
struct Range {
  std::uintptr_t begin = 0, end = 0;
};
Range g_exempt_ranges[64];
int g_exempt_count = 0;

int add_ranges(dl_phdr_info* info, std::size_t, void* name) {
  if (!info->dlpi_name || !std::strstr(info->dlpi_name, static_cast<const char*>(name))) return 0;
  for (int i = 0; i < info->dlpi_phnum && g_exempt_count < 64; ++i)
    if (info->dlpi_phdr[i].p_type == PT_LOAD) {
      const std::uintptr_t begin = info->dlpi_addr + info->dlpi_phdr[i].p_vaddr;
      g_exempt_ranges[g_exempt_count++] = {begin, begin + info->dlpi_phdr[i].p_memsz};
    }
  return 0;
}

bool exempt(void* caller) {
  const auto a = reinterpret_cast<std::uintptr_t>(caller);
  for (int i = 0; i < g_exempt_count; ++i)
    if (a >= g_exempt_ranges[i].begin && a < g_exempt_ranges[i].end) return true;
  return false;
}
thread_local bool t_inside = false;  // in note(): backtrace() must not count itself

void note(void* caller) {
  if (!g_counting.load(std::memory_order_relaxed) || t_inside) return;
  t_inside = true;
  if (exempt(caller)) {
    g_exempt.fetch_add(1, std::memory_order_relaxed);
  } else {
    g_count.fetch_add(1, std::memory_order_relaxed);
    if (g_trace) {
      void* frames[32];
      const int n = backtrace(frames, 32);
      static const char kLine[] = "-- allocation:\n";
      (void)!write(2, kLine, sizeof kLine - 1);
      backtrace_symbols_fd(frames, n, 2);
    }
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
  note(__builtin_return_address(0));
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  note(__builtin_return_address(0));
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  note(__builtin_return_address(0));
  return __libc_realloc(ptr, size);
}
void free(void* ptr) noexcept { __libc_free(ptr); }
}

namespace {
void* allocate(std::size_t size, void* caller) {
  note(caller);
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// operator new is replaced so that the allocation's caller is the code that
// asked (a library's own new lands in its own object).
void* operator new(std::size_t size) { return allocate(size, __builtin_return_address(0)); }
void* operator new[](std::size_t size) { return allocate(size, __builtin_return_address(0)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note(__builtin_return_address(0));
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  note(__builtin_return_address(0));
  return __libc_malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace hallux::test {

AllocationCounter::AllocationCounter(const char* exempt) {
  g_trace = std::getenv("HALLUX_ALLOC_TRACE") != nullptr;
  g_exempt_count = 0;
  if (exempt) dl_iterate_phdr(add_ranges, const_cast<char*>(exempt));
  if (g_trace) {  // the first backtrace() loads libgcc: not while counting
    void* frame[1];
    backtrace(frame, 1);
  }
  g_count.store(0);
  g_exempt.store(0);
  g_counting.store(true);
}

AllocationCounter::~AllocationCounter() {
  g_counting.store(false);
  g_exempt_count = 0;
}

long AllocationCounter::count() const { return g_count.load(); }

long AllocationCounter::exempt_count() const { return g_exempt.load(); }

}  // namespace hallux::test
