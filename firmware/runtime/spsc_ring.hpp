// A lock-free single-producer, single-consumer ring of fixed capacity: the one path by which
// data leaves the real-time thread (log records, loop statistics). The producer never waits:
// when the ring is full, push() drops the record and counts it. No allocation, no syscall.
//
// Each index is written by one side only; acquire/release on the other side's index is all the
// synchronization needed. Capacity is a power of two so that wrapping is a mask.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace pact::firmware {

template <typename T, std::size_t kCapacity>
class SpscRing {
  static_assert(kCapacity >= 2 && (kCapacity & (kCapacity - 1)) == 0, "capacity is a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "records are plain data");

 public:
  static constexpr std::size_t capacity() noexcept { return kCapacity; }

  // Producer side. Returns false (and counts a drop) when full; never blocks.
  bool push(const T& value) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ >= kCapacity) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ >= kCapacity) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[head & kMask] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when empty.
  bool pop(T& out) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Either side: counters (monotonic).
  std::uint64_t pushed() const noexcept { return head_.load(std::memory_order_acquire); }
  std::uint64_t popped() const noexcept { return tail_.load(std::memory_order_acquire); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint64_t kMask = kCapacity - 1;
  // The producer's and the consumer's indices on their own cache lines, so that they do not
  // invalidate each other on every push.
  alignas(64) std::atomic<std::uint64_t> head_{0};
  std::uint64_t tail_cache_ = 0;  // producer's last view of tail_
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  std::uint64_t head_cache_ = 0;  // consumer's last view of head_
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
  std::array<T, kCapacity> slots_{};
};

}  // namespace pact::firmware
