// The counting allocator of allocation_count.hpp: the executable's own malloc family, which glibc's dynamic
// linker puts before libc's for every library of the process, forwarding to glibc's __libc_* functions.
// Eigen allocates with malloc and the standard library's operator new calls it, so both are counted.
// Relaxed atomics: the counts are read between forecasts of one thread, not to order anything.
#include "allocation_count.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GAZECAST_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define GAZECAST_SANITIZED 1
#endif

#if defined(GAZECAST_SANITIZED) || defined(GAZECAST_ALLOCATIONS_UNCOUNTED)

std::optional<gazecast::bench::AllocationCount> gazecast::bench::AllocationsSoFar() {
  return std::nullopt;
}

#else

#include <atomic>
#include <cerrno>
#include <cstddef>

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

namespace {

std::atomic<uint64_t> g_allocations{0};
std::atomic<uint64_t> g_bytes{0};

void Count(size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(size, std::memory_order_relaxed);
}

}  // namespace

namespace gazecast::bench {

std::optional<AllocationCount> AllocationsSoFar() {
  return AllocationCount{g_allocations.load(std::memory_order_relaxed),
                         g_bytes.load(std::memory_order_relaxed)};
}

}  // namespace gazecast::bench

extern "C" {

void* malloc(size_t size) {
  Count(size);
  return __libc_malloc(size);
}

void* calloc(size_t count, size_t size) {
  Count(count * size);
  return __libc_calloc(count, size);
}

void* realloc(void* p, size_t size) {
  Count(size);
  return __libc_realloc(p, size);
}

void* memalign(size_t alignment, size_t size) {
  Count(size);
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(size_t alignment, size_t size) {
  return memalign(alignment, size);
}

int posix_memalign(void** out, size_t alignment, size_t size) {
  void* p = memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void free(void* p) {
  __libc_free(p);
}
}

#endif  // GAZECAST_SANITIZED
