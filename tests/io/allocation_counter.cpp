// Replaces the global operator new of the io test binary to count allocations. In a file of its own so
// the compiler cannot inline it into callers (GCC then warns falsely about mismatched new/delete).
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

namespace lgmd::io::test {
long allocations() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace lgmd::io::test

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
