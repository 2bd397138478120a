#include "pact/hal/posix/monotonic_clock.hpp"

#include <cerrno>
#include <ctime>

namespace pact::hal::posix {

namespace {

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

MonotonicClock::MonotonicClock() noexcept : origin_ns_(monotonic_ns()) {}

std::int64_t MonotonicClock::now_ns() const noexcept {
  return monotonic_ns() - origin_ns_;
}

Status MonotonicClock::sleep_until_ns(std::int64_t t_ns) noexcept {
  const std::int64_t abs_ns = origin_ns_ + t_ns;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(abs_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(abs_ns % 1'000'000'000);
  int rc = 0;
  while ((rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr)) == EINTR) {
  }
  return rc == 0 ? Status::kOk : Status::kOsError;
}

}  // namespace pact::hal::posix
