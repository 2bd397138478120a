// Operator commands reach the real-time thread through a mailbox of atomics: the operator
// thread posts one request, the tick takes it at its start (so an e-stop makes that tick's
// commands safe) and posts the outcome. Neither side waits on the other inside the tick.
#pragma once

#include <atomic>
#include <cstdint>

namespace pact::firmware {

enum class OperatorCommand : std::uint8_t {
  kNone = 0,
  kStart = 1,     // enable control from the measured state (not after a fault: see kReset)
  kStop = 2,      // controlled stop: the safe state, re-enabled by kStart or kReset
  kReset = 3,     // clear latched faults and re-enable, seeded from the measured state
  kEStop = 4,     // emergency stop: the safe state, latched until kReset
  kShutdown = 5,  // leave the loop (the backend drives its devices to their safe mode)
};

enum class OperatorResult : std::uint8_t {
  kPending = 0,
  kDone = 1,
  kRefusedFaultLatched = 2,  // start while a fault is latched: reset first
  kFailed = 3,               // reset or start found the sensors unusable; still safe
};

class OperatorMailbox {
 public:
  // Operator side: post a request; returns its sequence number (> 0).
  std::uint32_t post(OperatorCommand c) noexcept {
    const std::uint32_t seq = next_seq_.fetch_add(1, std::memory_order_relaxed) + 1;
    request_.store(pack(seq, c), std::memory_order_release);
    return seq;
  }
  // Operator side: the outcome of request `seq`, kPending until the tick has taken it.
  OperatorResult result(std::uint32_t seq, std::uint64_t* tick = nullptr) const noexcept {
    const std::uint64_t r = result_.load(std::memory_order_acquire);
    if (static_cast<std::uint32_t>(r >> 32) != seq) return OperatorResult::kPending;
    if (tick) *tick = result_tick_.load(std::memory_order_relaxed);
    return static_cast<OperatorResult>(r & 0xff);
  }

  // Real-time side: the request not taken yet, if any.
  bool take(std::uint32_t& seq, OperatorCommand& c) noexcept {
    const std::uint64_t r = request_.load(std::memory_order_acquire);
    seq = static_cast<std::uint32_t>(r >> 32);
    if (seq == taken_seq_) return false;
    taken_seq_ = seq;
    c = static_cast<OperatorCommand>(r & 0xff);
    return true;
  }
  void answer(std::uint32_t seq, OperatorResult res, std::uint64_t tick) noexcept {
    result_tick_.store(tick, std::memory_order_relaxed);
    result_.store(pack(seq, static_cast<OperatorCommand>(res)), std::memory_order_release);
  }

 private:
  template <typename E>
  static std::uint64_t pack(std::uint32_t seq, E e) noexcept {
    return (static_cast<std::uint64_t>(seq) << 32) | static_cast<std::uint8_t>(e);
  }
  std::atomic<std::uint32_t> next_seq_{0};
  std::atomic<std::uint64_t> request_{0};
  std::atomic<std::uint64_t> result_{0};
  std::atomic<std::uint64_t> result_tick_{0};
  std::uint32_t taken_seq_ = 0;  // real-time side only
};

}  // namespace pact::firmware
