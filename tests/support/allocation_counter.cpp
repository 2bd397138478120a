#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> g_allocations{0};
std::atomic<int> g_counting{0};
// Per thread: the real-time loop's own allocations, while other threads (logger, operator
// socket) allocate as they like.
thread_local std::size_t t_allocations = 0;
thread_local std::size_t t_paused_allocations = 0;
thread_local bool t_paused = false;

[[maybe_unused]] void note_allocation() {
  ++(t_paused ? t_paused_allocations : t_allocations);
  if (g_counting.load(std::memory_order_relaxed) > 0) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
namespace pact::test {
bool allocation_counting_available() {
  return false;
}
}  // namespace pact::test
#else
namespace pact::test {
bool allocation_counting_available() {
  return true;
}
}  // namespace pact::test

// glibc's own entry points, so the hooks below can forward without recursion.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);
extern "C" void __libc_free(void*);

extern "C" void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
extern "C" void free(void* p) {
  __libc_free(p);
}

namespace {
void* checked(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) {
  return checked(malloc(n == 0 ? 1 : n));
}
void* operator new[](std::size_t n) {
  return checked(malloc(n == 0 ? 1 : n));
}
void* operator new(std::size_t n, std::align_val_t a) {
  note_allocation();
  return checked(__libc_memalign(static_cast<std::size_t>(a), n == 0 ? 1 : n));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  free(p);
}
void operator delete[](void* p) noexcept {
  free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  free(p);
}
#endif

namespace pact::test {

AllocationCounter::AllocationCounter() : start_(g_allocations.load()) {
  ++g_counting;
}
AllocationCounter::~AllocationCounter() {
  --g_counting;
}
std::size_t AllocationCounter::count() const {
  return g_allocations.load() - start_;
}

}  // namespace pact::test

namespace pact::test {

ThreadAllocationCounter::ThreadAllocationCounter()
    : start_(t_allocations), paused_start_(t_paused_allocations) {}
std::size_t ThreadAllocationCounter::count() const {
  return t_allocations - start_;
}
std::size_t ThreadAllocationCounter::paused_count() const {
  return t_paused_allocations - paused_start_;
}
void ThreadAllocationCounter::pause() {
  t_paused = true;
}
void ThreadAllocationCounter::resume() {
  t_paused = false;
}

}  // namespace pact::test
