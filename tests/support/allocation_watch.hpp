#pragma once
// What a piece of code allocates, for the tests of the parsers' allocation bounds: this header
// replaces the global operator new and delete of the test binary that includes it (include it
// from one source file of the binary only). A watch reports the largest single request and the
// peak of bytes live at once above those live when it started (the allocator's usable sizes,
// on every thread).
#include <malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace tecs::testing::allocation {

inline std::atomic<std::size_t> g_live_bytes{0};
inline std::atomic<std::size_t> g_peak_live_bytes{0};
inline std::atomic<std::size_t> g_largest_request_bytes{0};

inline void raise_to(std::atomic<std::size_t>& a, std::size_t v) {
  std::size_t seen = a.load();
  while (v > seen && !a.compare_exchange_weak(seen, v)) {
  }
}

inline void* take(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  const std::size_t usable = malloc_usable_size(p);
  raise_to(g_peak_live_bytes, g_live_bytes.fetch_add(usable) + usable);
  raise_to(g_largest_request_bytes, n);
  return p;
}

inline void give(void* p) {
  if (p == nullptr) return;
  g_live_bytes.fetch_sub(malloc_usable_size(p));
  std::free(p);
}

class AllocationWatch {
 public:
  AllocationWatch() : live_at_start_(g_live_bytes.load()) {
    g_peak_live_bytes = live_at_start_;
    g_largest_request_bytes = 0;
  }
  //! [byte] the most that was live at once beyond what was live at the start
  std::size_t peak_bytes() const { return g_peak_live_bytes.load() - live_at_start_; }
  //! [byte] the largest single request since the start
  std::size_t largest_request_bytes() const { return g_largest_request_bytes.load(); }

 private:
  std::size_t live_at_start_;
};

}  // namespace tecs::testing::allocation

void* operator new(std::size_t n) { return tecs::testing::allocation::take(n); }
void* operator new[](std::size_t n) { return tecs::testing::allocation::take(n); }
void operator delete(void* p) noexcept { tecs::testing::allocation::give(p); }
void operator delete[](void* p) noexcept { tecs::testing::allocation::give(p); }
void operator delete(void* p, std::size_t) noexcept { tecs::testing::allocation::give(p); }
void operator delete[](void* p, std::size_t) noexcept { tecs::testing::allocation::give(p); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return tecs::testing::allocation::take(n);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { tecs::testing::allocation::give(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { tecs::testing::allocation::give(p); }
